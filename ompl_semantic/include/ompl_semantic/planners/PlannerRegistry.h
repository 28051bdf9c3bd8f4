#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

namespace ompl_semantic
{
    using PlannerFactory = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)>;

    /** \brief The OMPL geometric planners that can be chosen by name (as inner planner of a strategy or as a
        stock planner in a campaign), filled in one place. */
    const std::map<std::string, PlannerFactory> &plannerRegistry();

    /** \brief Allocates a planner by name. \throws std::invalid_argument naming the known planners. */
    ompl::base::PlannerPtr allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    std::vector<std::string> plannerNames();
}  // namespace ompl_semantic
