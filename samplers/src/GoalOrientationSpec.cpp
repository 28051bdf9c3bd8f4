#include "ompl_semantic/samplers/GoalOrientationSpec.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ompl_semantic
{
    namespace samplers
    {
        namespace
        {
            std::string str(const Eigen::Vector3d &v)
            {
                std::ostringstream out;
                out << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
                return out.str();
            }

            void checkAxis(const Eigen::Vector3d &v, const char *what)
            {
                if (!v.allFinite() || v.norm() < 1e-9)
                    throw std::invalid_argument(std::string("GoalOrientationSpec: ") + what +
                                                " must be a non-zero finite vector, got " + str(v));
            }

            // Orthonormal frame whose first column is a and whose second lies in span(a, b).
            Eigen::Matrix3d frame(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
            {
                Eigen::Vector3d e1 = a.normalized();
                Eigen::Vector3d e2 = (b - b.dot(e1) * e1).normalized();
                Eigen::Matrix3d m;
                m.col(0) = e1;
                m.col(1) = e2;
                m.col(2) = e1.cross(e2);
                return m;
            }

            constexpr double pi = 3.14159265358979323846;
        }

        double angleBetween(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
        {
            // atan2 of cross and dot stays accurate near 0 and pi, unlike acos of the dot.
            return std::atan2(a.cross(b).norm(), a.dot(b));
        }

        void GoalOrientationSpec::validate() const
        {
            checkAxis(primary.bodyAxis, "primary.bodyAxis");
            checkAxis(primary.worldTarget, "primary.worldTarget");
            if (secondary && symmetryOrder != 0)
            {
                checkAxis(secondary->bodyAxis, "secondary.bodyAxis");
                checkAxis(secondary->worldTarget, "secondary.worldTarget");
                if (primary.bodyAxis.normalized().cross(secondary->bodyAxis.normalized()).norm() < 1e-6)
                    throw std::invalid_argument("GoalOrientationSpec: secondary.bodyAxis " +
                                                str(secondary->bodyAxis) + " is parallel to primary.bodyAxis " +
                                                str(primary.bodyAxis));
                if (primary.worldTarget.normalized().cross(secondary->worldTarget.normalized()).norm() < 1e-6)
                    throw std::invalid_argument("GoalOrientationSpec: secondary.worldTarget " +
                                                str(secondary->worldTarget) + " is parallel to primary.worldTarget " +
                                                str(primary.worldTarget));
            }
        }

        std::vector<Eigen::Quaterniond> GoalOrientationSpec::targetRotations() const
        {
            validate();
            const Eigen::Vector3d a1 = primary.bodyAxis.normalized();
            const Eigen::Vector3d t1 = primary.worldTarget.normalized();
            if (!rollConstrained())
                return {Eigen::Quaterniond::FromTwoVectors(a1, t1).normalized()};

            const Eigen::Matrix3d body = frame(a1, secondary->bodyAxis);
            const Eigen::Matrix3d world = frame(t1, secondary->worldTarget);
            const Eigen::Quaterniond r0(Eigen::Matrix3d(world * body.transpose()));
            std::vector<Eigen::Quaterniond> targets;
            targets.reserve(symmetryOrder);
            for (unsigned k = 0; k < symmetryOrder; ++k)
                targets.push_back((r0 * Eigen::AngleAxisd(2.0 * pi * k / symmetryOrder, a1)).normalized());
            return targets;
        }

        double GoalOrientationSpec::primaryError(const Eigen::Quaterniond &q) const
        {
            return angleBetween(q * primary.bodyAxis, primary.worldTarget);
        }

        double GoalOrientationSpec::angularError(const Eigen::Quaterniond &q) const
        {
            const double e1 = primaryError(q);
            if (!rollConstrained())
                return e1;
            // The primary error does not depend on the roll about the primary body axis.
            const Eigen::Vector3d a1 = primary.bodyAxis.normalized();
            double best = pi;
            for (unsigned k = 0; k < symmetryOrder; ++k)
            {
                const Eigen::Quaterniond qk = q * Eigen::AngleAxisd(2.0 * pi * k / symmetryOrder, a1);
                best = std::min(best, angleBetween(qk * secondary->bodyAxis, secondary->worldTarget));
            }
            return std::max(e1, best);
        }
    }
}
