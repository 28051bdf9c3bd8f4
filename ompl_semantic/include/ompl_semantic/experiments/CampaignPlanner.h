#pragma once

#include <map>
#include <memory>
#include <string>

#include <ompl/base/Planner.h>

#include "ompl_semantic/environment/InputError.h"

namespace ompl_semantic
{
    class Environment;

    /** \brief One planner of a campaign: a strategy (G, GT, GTS, GO, GTO) or a stock OMPL planner, with its
        parameters, the way MoveIt's planner_configs name a planner type and its parameters. */
    struct CampaignPlanner
    {
        std::string name;              ///< unique; the name the benchmark logs
        std::string strategy;          ///< one of G, GT, GTS, GO, GTO; empty for a stock planner
        std::string planner;           ///< the stock planner (or the strategy's inner planner)
        std::string validStateSampler; ///< for the PRM family: uniform, gaussian, obstacle_based, bridge_test
        std::map<std::string, std::string> params;
        std::map<std::string, FileLocation> paramLocations;
        FileLocation where;
    };

    /** \brief The planner a campaign entry names, with its parameters set and held to OMPL's range suggestion
        ("lo:step:hi" is advice to OMPL; a campaign holds to it). Used to check a campaign file before any run and
        to make the planner of each run.
        \throws InputError at the parameter's location for an unknown parameter or a rejected value. */
    ompl::base::PlannerPtr makeCampaignPlanner(const CampaignPlanner &p, const ompl::base::SpaceInformationPtr &si,
                                               const std::shared_ptr<const Environment> &env);
} // namespace ompl_semantic
