#include "ompl_semantic/query/PathPlanningQuery.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_semantic/environment/CollisionWorld.h"

namespace ompl_semantic
{
    Eigen::Isometry3d InsertionRegion::pose(double depth, const Eigen::Quaterniond &q) const
    {
        Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
        p.linear() = q.toRotationMatrix();
        p.translation() = openingCenter + into * depth - p.linear() * leadBody;
        return p;
    }

    double InsertionRegion::radialExcess(const Eigen::Vector3d &acrossAxis) const
    {
        if (lateral.isZero())
            return acrossAxis.norm();
        const Eigen::Vector3d v = into.cross(lateralAxis);
        return std::hypot(std::max(0.0, std::abs(acrossAxis.dot(lateralAxis)) - lateral.x()),
                          std::max(0.0, std::abs(acrossAxis.dot(v)) - lateral.y()));
    }

    InsertionGoal::InsertionGoal(const ompl::base::SpaceInformationPtr &si, InsertionRegion region, std::uint_fast32_t seed)
      : ompl::base::GoalSampleableRegion(si), region_(std::move(region)), targets_(region_.orientation.targetRotations())
    {
        rng_.setLocalSeed(seed);
        setThreshold(1.0);
    }

    double InsertionGoal::distanceGoal(const ompl::base::State *st) const
    {
        const Eigen::Isometry3d pose = stateToPose(st);
        const Eigen::Quaterniond q(pose.linear());
        const Eigen::Vector3d lead = pose * region_.leadBody;
        const Eigen::Vector3d rel = lead - region_.openingCenter;
        const double along = rel.dot(region_.into);
        const double radial = region_.radialExcess(rel - along * region_.into);
        const double outside = std::max({0.0, region_.minDepth - along, along - region_.maxDepth});
        const double pos = std::hypot(radial, outside) / region_.tolerance;
        const double ang = region_.orientation.angularError(q) / region_.angleTolerance;
        // <= 1 (the threshold) exactly when both errors are within their tolerances.
        return std::max(pos, ang);
    }

    void InsertionGoal::draw(ompl::base::State *st) const
    {
        const double depth = rng_.uniformReal(region_.minDepth, region_.maxDepth);
        Eigen::Quaterniond q = targets_[rng_.uniformInt(0, static_cast<int>(targets_.size()) - 1)];
        if (!region_.orientation.rollConstrained())
        {
            const Eigen::AngleAxisd roll(rng_.uniformReal(-M_PI, M_PI), region_.orientation.primary.worldTarget);
            q = Eigen::Quaterniond(roll) * q;
        }
        Eigen::Isometry3d pose = region_.pose(depth, q.normalized());
        if (!region_.lateral.isZero())
            pose.translation() += rng_.uniformReal(-region_.lateral.x(), region_.lateral.x()) * region_.lateralAxis +
                                  rng_.uniformReal(-region_.lateral.y(), region_.lateral.y()) *
                                      region_.into.cross(region_.lateralAxis);
        poseToState(pose, st);
    }

    void InsertionGoal::sampleGoal(ompl::base::State *st) const
    {
        // Nothing valid in 100 tries: the last, unverified sample is handed out; planners check validity themselves.
        sampleValid(st, 100);
    }

    bool InsertionGoal::sampleValid(ompl::base::State *st, unsigned attempts) const
    {
        for (unsigned i = 0; i < attempts; ++i)
        {
            draw(st);
            if (si_->isValid(st))
                return true;
        }
        return false;
    }

    UnionGoal::UnionGoal(const ompl::base::SpaceInformationPtr &si, std::vector<std::shared_ptr<InsertionGoal>> members,
                         std::uint_fast32_t seed)
      : ompl::base::GoalSampleableRegion(si), members_(std::move(members))
    {
        rng_.setLocalSeed(seed);
        setThreshold(1.0);
    }

    double UnionGoal::distanceGoal(const ompl::base::State *st) const
    {
        double d = std::numeric_limits<double>::infinity();
        for (const auto &m : members_)
            d = std::min(d, m->distanceGoal(st));
        return d;
    }

    void UnionGoal::sampleGoal(ompl::base::State *st) const
    {
        members_[rng_.uniformInt(0, static_cast<int>(members_.size()) - 1)]->sampleGoal(st);
    }

    unsigned int UnionGoal::maxSampleCount() const
    {
        unsigned int n = 0;
        for (const auto &m : members_)
            n += m->maxSampleCount();
        return n;
    }

    int UnionGoal::memberSatisfiedBy(const ompl::base::State *st) const
    {
        for (std::size_t i = 0; i < members_.size(); ++i)
            if (members_[i]->isSatisfied(st))
                return static_cast<int>(i);
        return -1;
    }

    int PathPlanningQuery::candidateSatisfiedBy(const ompl::base::State *st) const
    {
        for (std::size_t i = 0; i < candidates.size(); ++i)
            if (candidates[i].goal && candidates[i].goal->isSatisfied(st))
                return static_cast<int>(i);
        return -1;
    }
}  // namespace ompl_semantic
