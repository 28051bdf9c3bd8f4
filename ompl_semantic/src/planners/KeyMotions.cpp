#include "ompl_semantic/planners/KeyMotions.h"

#include <algorithm>

#include <ompl/base/ScopedState.h>

#include "ompl_semantic/environment/CollisionWorld.h"

namespace ompl_semantic
{
    namespace ob = ompl::base;

    void KeyMotions::at(const Eigen::Vector3d &position, const Eigen::Quaterniond &orientation, ob::State *state)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = orientation.toRotationMatrix();
        pose.translation() = position;
        poseToState(pose, state);
    }

    bool KeyMotions::turnOnTheSpot(const ob::State *current, const Eigen::Quaterniond &orientation,
                                   ob::State *turned) const
    {
        // Turned on the spot when that is free, every later motion is a translation, checked exactly and cheaply
        // (SweptMotionValidator); a motion that turns on the way is checked by conservative advancement, in steps
        // as short as the clearance near the opening.
        Eigen::Isometry3d pose = stateToPose(current);
        const double angle = Eigen::Quaterniond(pose.linear()).angularDistance(orientation);
        pose.linear() = orientation.toRotationMatrix();
        poseToState(pose, turned);
        // Already so turned (an extraction starts aligned with its hole): no motion to check, and the motion
        // validator's advancement inside a tight hole would cost more than the rest of the step.
        if (angle < 1e-12)
            return si_->isValid(turned);
        return si_->isValid(turned) && si_->checkMotion(current, turned);
    }

    KeyMotions::Turn KeyMotions::turnAtAFreeCell(const ob::PlannerTerminationCondition &ptc,
                                                 const corridor::PlaceCellGraph &graph, const ob::State *current,
                                                 const Eigen::Quaterniond &orientation, ob::State *moved,
                                                 ob::State *turned) const
    {
        const Eigen::Isometry3d from = stateToPose(current);
        Eigen::Isometry3d pose = from;
        pose.linear() = orientation.toRotationMatrix();
        for (int c : corridor::nearestCells(freeSpace_, graph, from.translation(), turnCells))
        {
            if (ptc)
                return Turn::Stopped;
            Eigen::Isometry3d there = from;
            there.translation() = freeSpace_.cells()[static_cast<std::size_t>(c)].box.center();
            poseToState(there, moved);
            pose.translation() = there.translation();
            poseToState(pose, turned);
            if (si_->isValid(moved) && si_->isValid(turned) && si_->checkMotion(current, moved) &&
                si_->checkMotion(moved, turned))
                return Turn::AtAFreeCell;
        }
        return Turn::None;
    }

    bool KeyMotions::pastFarOpening(const InsertionRegion &entry, const PassageSpec &passage, double objectLength,
                                    const Eigen::Quaterniond &rotation, ob::State *exit) const
    {
        const double margin = std::max(2.0 * std::max(passage.clearance, 1e-5), 1e-3);
        for (double m : {margin, 0.5 * margin, 0.25 * margin})
        {
            poseToState(entry.pose(passage.length + objectLength + m, rotation), exit);
            if (si_->isValid(exit))
                return true;
        }
        return false;
    }

    bool KeyMotions::withdrawalKey(const ompl::base::State *current, const InsertionRegion &region, double margin,
                                   ompl::base::State *key) const
    {
        Eigen::Isometry3d pose = stateToPose(current);
        const double along = (pose * region.leadBody - region.openingCenter).dot(region.into);
        pose.translation() += region.into * (-margin - along);
        poseToState(pose, key);
        return si_->isValid(key);
    }

    bool KeyMotions::straightInsertion(const ob::PlannerTerminationCondition &ptc, const ob::State *current,
                                       const InsertionRegion &region, const ob::Goal &goal, ob::State *end) const
    {
        const Eigen::Quaterniond rotation(stateToPose(current).linear());
        for (double f : {0.9, 0.7, 0.5})
        {
            const double depth = region.minDepth + f * (region.maxDepth - region.minDepth);
            poseToState(region.pose(depth, rotation), end);
            if (goal.isSatisfied(end) && si_->isValid(end) && si_->checkMotion(current, end))
                return true;
            if (ptc)
                break;
        }
        return false;
    }

    std::vector<Eigen::Vector3d> KeyMotions::corridor(const ob::PlannerTerminationCondition &ptc,
                                                      const corridor::PlaceCellGraph &graph, const RigidBody &object,
                                                      const ob::State *start, const ob::State *key,
                                                      corridor::CorridorStats &stats) const
    {
        const ob::StateSpacePtr space = si_->getStateSpace();
        const Eigen::Isometry3d keyPose = stateToPose(key);
        const Eigen::Quaterniond turned(keyPose.linear());
        ob::ScopedState<> a(space), b(space);
        corridor::CorridorRequest request;
        request.from = stateToPose(start).translation();
        request.to = keyPose.translation();
        request.pointValid = [&](const Eigen::Vector3d &p) {
            at(p, turned, a.get());
            return si_->isValid(a.get());
        };
        request.segmentValid = [&](const Eigen::Vector3d &p, const Eigen::Vector3d &q, bool fromStart) {
            if (fromStart)
                space->copyState(a.get(), start);
            else
                at(p, turned, a.get());
            at(q, turned, b.get());
            return si_->checkMotion(a.get(), b.get());
        };
        request.stop = [&ptc] { return static_cast<bool>(ptc); };
        for (const Eigen::Vector3d &v : object.mesh.vertices)
            request.bodyBox.extend(turned * v);
        return corridor::findCorridor(freeSpace_, graph, request, &stats);
    }
}  // namespace ompl_semantic
