#pragma once
// An analytic peg-in-hole world for the samplers' tests (no FCL): a square peg (a box) and a slab
// with a square through-hole. A state is valid if no sample point of the peg's surface lies in the
// slab's solid material and no sample point of the hole's rim edges lies inside the peg.

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_semantic/samplers/FunnelSpec.h"
#include "ompl_semantic/samplers/OrientationFunnelSampler.h"

namespace peg_in_hole
{
    namespace ss = ompl_semantic::samplers;

    struct World
    {
        double slabHalf = 0.1;       // slab spans |x|, |y| <= slabHalf
        double slabTop = 0.1;        // and 0 <= z <= slabTop
        double holeHalf = 0.0105;    // square hole |x|, |y| < holeHalf: 5 % clearance
        Eigen::Vector3d pegHalf{0.01, 0.01, 0.05};  // body frame, long axis z
        Eigen::Vector3d goal{0.0, 0.0, 0.06};
        std::vector<Eigen::Vector3d> pegPoints;     // body frame
        std::vector<Eigen::Vector3d> rimPoints;     // world frame

        World()
        {
            // Peg surface grid, spacing about 5 mm (corners included).
            const int n[3] = {5, 5, 21};
            for (int i = 0; i < n[0]; ++i)
                for (int j = 0; j < n[1]; ++j)
                    for (int k = 0; k < n[2]; ++k)
                    {
                        const bool surface = i == 0 || j == 0 || k == 0 || i == n[0] - 1 || j == n[1] - 1 || k == n[2] - 1;
                        if (!surface)
                            continue;
                        pegPoints.emplace_back(pegHalf.x() * (2.0 * i / (n[0] - 1) - 1.0),
                                               pegHalf.y() * (2.0 * j / (n[1] - 1) - 1.0),
                                               pegHalf.z() * (2.0 * k / (n[2] - 1) - 1.0));
                    }
            // Hole rim: 4 vertical edges and the top and bottom squares.
            for (double sx : {-1.0, 1.0})
                for (double sy : {-1.0, 1.0})
                    for (int k = 0; k <= 40; ++k)
                        rimPoints.emplace_back(sx * holeHalf, sy * holeHalf, slabTop * k / 40.0);
            for (double z : {0.0, slabTop})
                for (int k = 0; k <= 8; ++k)
                {
                    const double t = holeHalf * (2.0 * k / 8.0 - 1.0);
                    for (double s : {-1.0, 1.0})
                    {
                        rimPoints.emplace_back(t, s * holeHalf, z);
                        rimPoints.emplace_back(s * holeHalf, t, z);
                    }
                }
        }

        bool inSolid(const Eigen::Vector3d &w) const
        {
            if (std::abs(w.x()) > slabHalf || std::abs(w.y()) > slabHalf || w.z() < 0.0 || w.z() > slabTop)
                return false;
            return !(std::abs(w.x()) < holeHalf && std::abs(w.y()) < holeHalf);
        }

        bool valid(const Eigen::Vector3d &p, const Eigen::Quaterniond &q) const
        {
            const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
            // Far above the slab nothing can touch.
            if (p.z() - pegHalf.norm() > slabTop)
                return true;
            for (const Eigen::Vector3d &b : pegPoints)
                if (inSolid(p + r * b))
                    return false;
            for (const Eigen::Vector3d &w : rimPoints)
            {
                const Eigen::Vector3d local = r.transpose() * (w - p);
                if ((local.cwiseAbs().array() < pegHalf.array()).all())
                    return false;
            }
            return true;
        }

        // The inserted pose's orientation constraints: tip (body -z) against the hole's opening (+z),
        // body x along world x, square section (4-fold).
        ss::GoalOrientationSpec orientation() const
        {
            ss::GoalOrientationSpec o;
            o.primary = {-Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
            o.secondary = ss::AxisConstraint{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX()};
            o.symmetryOrder = 4;
            return o;
        }

        ss::FunnelSpec funnel() const
        {
            ss::FunnelSpec f;
            f.goalPosition = goal;
            f.orientation = orientation();
            f.radius = 0.15;
            f.angleAtRadius = 0.3;  // a tighter funnel than uniform-at-R: connects PRM's roadmap through the mouth
            f.angleAtGoal = 0.003;
            f.profile = ss::FunnelSpec::Profile::Exponential;
            f.uniformProbability = 0.05;
            f.approachAxis = -Eigen::Vector3d::UnitZ();
            f.approachLength = 0.15;
            f.axisProbability = 0.7;
            f.axisRadialSlope = 0.01;
            f.axisRadialFloor = 1e-4;
            return f;
        }

        std::shared_ptr<ompl::base::SE3StateSpace> space() const
        {
            auto s = std::make_shared<ompl::base::SE3StateSpace>();
            ompl::base::RealVectorBounds b(3);
            b.setLow(0, -0.1);
            b.setHigh(0, 0.1);
            b.setLow(1, -0.1);
            b.setHigh(1, 0.1);
            b.setLow(2, 0.0);
            b.setHigh(2, 0.3);
            s->setBounds(b);
            return s;
        }

        // A validity checker capturing a copy of the world.
        ompl::base::StateValidityCheckerFn checker() const
        {
            auto w = std::make_shared<World>(*this);
            return [w](const ompl::base::State *s) { return w->valid(ss::se3Position(s), ss::se3Rotation(s)); };
        }
    };
}
