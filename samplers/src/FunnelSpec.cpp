#include "ompl_semantic/samplers/FunnelSpec.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_semantic
{
    namespace samplers
    {
        namespace
        {
            constexpr double pi = 3.14159265358979323846;

            void require(bool ok, const std::string &field, double value, const char *expected)
            {
                if (!ok)
                    throw std::invalid_argument("FunnelSpec: " + field + " = " + std::to_string(value) + " (expected " +
                                                expected + ")");
            }

            Eigen::Vector3d unitVector(ompl::RNG &rng)
            {
                Eigen::Vector3d v;
                do
                    v = Eigen::Vector3d(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
                while (v.squaredNorm() < 1e-12);
                return v.normalized();
            }

            Eigen::Vector3d unitPerpendicular(const Eigen::Vector3d &n, ompl::RNG &rng)
            {
                Eigen::Vector3d v;
                do
                {
                    v = unitVector(rng);
                    v -= v.dot(n) * n;
                } while (v.squaredNorm() < 1e-12);
                return v.normalized();
            }
        }

        double FunnelSpec::halfAngle(double distance) const
        {
            if (distance >= radius)
                return pi;
            const double s = std::max(0.0, distance) / radius;
            double angle = angleAtGoal;
            switch (profile)
            {
                case Profile::Linear:
                    angle = angleAtGoal + (angleAtRadius - angleAtGoal) * s;
                    break;
                case Profile::Quadratic:
                    angle = angleAtGoal + (angleAtRadius - angleAtGoal) * s * s;
                    break;
                case Profile::Exponential:
                    angle = angleAtGoal * std::pow(angleAtRadius / angleAtGoal, s);
                    break;
            }
            return std::min(pi, std::max(angleAtGoal, angle));
        }

        void FunnelSpec::validate() const
        {
            if (!goalPosition.allFinite())
                throw std::invalid_argument("FunnelSpec: goalPosition is not finite");
            require(radius > 0.0 && std::isfinite(radius), "radius", radius, "> 0");
            require(angleAtGoal >= 0.0 && angleAtGoal <= pi, "angleAtGoal", angleAtGoal, "in [0, pi]");
            require(angleAtRadius >= angleAtGoal && angleAtRadius <= pi, "angleAtRadius", angleAtRadius,
                    "in [angleAtGoal, pi]");
            if (profile == Profile::Exponential)
                require(angleAtGoal > 0.0, "angleAtGoal", angleAtGoal, "> 0 for the exponential profile");
            require(uniformProbability >= 0.0 && uniformProbability <= 1.0, "uniformProbability", uniformProbability,
                    "in [0, 1]");
            require(axisProbability >= 0.0 && axisProbability <= 1.0, "axisProbability", axisProbability, "in [0, 1]");
            require(approachLength >= 0.0 && std::isfinite(approachLength), "approachLength", approachLength, ">= 0");
            require(axisRadialSlope >= 0.0, "axisRadialSlope", axisRadialSlope, ">= 0");
            require(axisRadialFloor >= 0.0, "axisRadialFloor", axisRadialFloor, ">= 0");
            if (approachLength > 0.0)
                require(approachAxis.allFinite() && approachAxis.norm() > 1e-9, "|approachAxis|", approachAxis.norm(),
                        "> 0 when approachLength > 0");
            orientation.validate();
        }

        Eigen::Quaterniond uniformRotation(ompl::RNG &rng)
        {
            double q[4];
            rng.quaternion(q);  // (x, y, z, w)
            return Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
        }

        Eigen::Quaterniond rotationInBall(const Eigen::Quaterniond &center, double maxAngle, ompl::RNG &rng)
        {
            if (maxAngle >= pi)
                return uniformRotation(rng);
            maxAngle = std::max(0.0, maxAngle);
            // The Haar measure in axis-angle form has angle density proportional to 1 - cos(angle).
            double angle;
            if (maxAngle < 1e-4)
                angle = maxAngle * std::cbrt(rng.uniform01());  // small-angle limit of that density
            else
            {
                const double top = 1.0 - std::cos(maxAngle);
                do
                    angle = maxAngle * rng.uniform01();
                while (rng.uniform01() * top > 1.0 - std::cos(angle));
            }
            const Eigen::Quaterniond delta(Eigen::AngleAxisd(angle, unitVector(rng)));
            return (delta * center).normalized();
        }

        Eigen::Quaterniond sampleFunnelOrientation(const FunnelSpec &spec, const Eigen::Vector3d &position,
                                                   ompl::RNG &rng)
        {
            return sampleFunnelOrientation(spec, spec.orientation.targetRotations(), position, rng);
        }

        Eigen::Quaterniond sampleFunnelOrientation(const FunnelSpec &spec, const std::vector<Eigen::Quaterniond> &targets,
                                                   const Eigen::Vector3d &position, ompl::RNG &rng)
        {
            const double theta = spec.halfAngle((position - spec.goalPosition).norm());
            if (theta >= pi || targets.empty())
                return uniformRotation(rng);
            const Eigen::Quaterniond &target =
                targets[targets.size() == 1 ? 0 : rng.uniformInt(0, static_cast<int>(targets.size()) - 1)];
            if (spec.orientation.rollConstrained())
                return rotationInBall(target, theta, rng);

            // Free roll: primary axis uniform on the spherical cap of half-angle theta around its target
            // (tilt density proportional to sin), roll about it uniform.
            const Eigen::Vector3d t1 = spec.orientation.primary.worldTarget.normalized();
            const double tilt = 2.0 * std::asin(std::min(1.0, std::sqrt(rng.uniform01()) * std::sin(0.5 * theta)));
            const double roll = rng.uniformReal(-pi, pi);
            const Eigen::Quaterniond q = Eigen::AngleAxisd(tilt, unitPerpendicular(t1, rng)) *
                                         Eigen::AngleAxisd(roll, t1) * target;
            return q.normalized();
        }
    }
}
