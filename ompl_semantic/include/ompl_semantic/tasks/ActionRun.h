#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <ompl/base/Planner.h>

#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/query/Experiment.h"

namespace ompl_semantic::tasks
{
    /** \brief How every action of a task is planned (the file's `planning` section). */
    struct PlanSettings
    {
        std::string strategy = "GTO";
        std::string planner = "RRTConnect";
        double time = 60.0;
        std::vector<std::string> knowledge;  ///< extra knowledge files
        /** \brief Makes the planner of each action instead of \a strategy with \a planner inside (a campaign's
            entry: a strategy with parameters, or a stock planner); its time limit is set to \a time. */
        std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &,
                                             const std::shared_ptr<const Environment> &)>
            makePlanner;
    };

    /** \brief What planning one action gave: what a task planner needs to decide what to do next. */
    struct ActionOutcome
    {
        std::string action, identity, object;
        std::uint32_t seed = 0;
        bool solved = false;
        /** \brief "solved", "not solved" (the strategy's PlannerStatus follows), "refused" (no query could be built:
            the rules deny the action, or its goal region holds no collision-free configuration), "not re-validated". */
        std::string status;
        std::string failure;  ///< why not: the failed step, its border and the reason; or the rules' message
        std::string proof;    ///< the rules' explanation of the goal place, or of the refusal
        std::string goalPlace;
        std::vector<std::string> steps;    ///< the strategy's step reports
        std::vector<std::string> borders;  ///< the borders of the topological path taken
        double knowledgeTime = 0.0, queryTime = 0.0, solveTime = 0.0, revalidationTime = 0.0;
        double pathLength = 0.0;
        /** \brief Smallest FCL distance from the object to the other bodies over the path's states and the midpoints
            of its motions (metres); NaN if no path. */
        double minClearance = std::numeric_limits<double>::quiet_NaN();
        std::vector<Eigen::Isometry3d> path;  ///< the object's poses, from its start to its final pose
        std::map<std::string, std::string> properties;  ///< the planner's run properties
    };

    /** \brief Plans \a action on \a env as `plan` does: the shipped knowledge with the scene's and this action's facts,
        the query, the strategy, the re-validation at ten times the planning resolution. The seed \a seed is set
        as OMPL's seed before anything random is made. Never throws for a planning outcome: a refused query is an
        outcome; only a misconfigured planner (unknown name) throws InputError. */
    ActionOutcome planAction(const std::shared_ptr<const Environment> &env, const ActionSpec &action,
                             const PlanSettings &settings, std::uint32_t seed);
}  // namespace ompl_semantic::tasks
