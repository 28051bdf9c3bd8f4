#pragma once
// Internal to the planners room: what MultiLevelPlanner's steps carry from one to the next, shared by
// MultiLevelPlanner.cpp and ChainSteps.cpp (issue 22). Not installed.

#include <algorithm>
#include <memory>
#include <optional>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_semantic/planners/MultiLevelPlanner.h"

namespace ompl_semantic
{
    namespace planner_detail
    {
        /** A through hole entered aligned at a border, until it is crossed. */
        struct ThroughHoleEntry
        {
            InsertionRegion region;  ///< its axis from the opening entered, aligned as the passage's constraints say
            const PassageSpec *passage = nullptr;
        };

        /** Entering the through hole \a next (\a passage) across \a border, along the direction of travel whichever of
            its openings that is; the leading point is the goal region's. */
        inline ThroughHoleEntry throughHoleEntry(const Border &border, int next, const PassageSpec &passage,
                                                 const InsertionRegion &goalRegion)
        {
            ThroughHoleEntry in;
            in.passage = &passage;
            in.region.openingCenter = border.center;
            in.region.into = border.placeB == next ? border.normal : Eigen::Vector3d(-border.normal);
            in.region.leadBody = goalRegion.leadBody;
            in.region.pointingBody = goalRegion.pointingBody;
            in.region.orientation = passage.orientation;
            in.region.orientation.primary.worldTarget = in.region.into;
            return in;
        }
    }  // namespace planner_detail

    /** What the steps of the plan to one goal place carry from one to the next. */
    struct MultiLevelPlanner::CandidateRun
    {
        CandidateRun(const ompl::base::SpaceInformationPtr &si, const PathPlanningQuery &query,
                     const GoalCandidate &goalPlace, ompl::base::GoalPtr goal, const RigidBody &body)
          : q(query), target(goalPlace), targetGoal(std::move(goal)), object(body),
            path(std::make_shared<ompl::geometric::PathGeometric>(si, query.getStartState(0))),
            current(si->getStateSpace())
        {
            const Eigen::Vector3d pointing = target.region.pointing();
            objectLength = object.extentAlong(pointing) + object.extentAlong(-pointing);
            clearance = std::max(target.clearance, 1e-5);
            si->getStateSpace()->copyState(current.get(), query.getStartState(0));
        }

        const PathPlanningQuery &q;
        const GoalCandidate &target;
        const ompl::base::GoalPtr targetGoal;  ///< the goal of the last step
        const RigidBody &object;
        double objectLength = 0.0;  ///< along its pointing direction
        double clearance = 0.0;     ///< in the goal place, at least 10 um
        std::shared_ptr<ompl::geometric::PathGeometric> path;  ///< from the start to where the steps so far got
        ompl::base::ScopedState<> current;                      ///< the end of path
        std::optional<planner_detail::ThroughHoleEntry> entry;  ///< the through hole entered aligned at the last border
        int keysFound = 0, innerSteps = 0;
    };
}  // namespace ompl_semantic
