#include "ompl_semantic/planners/PlannerRegistry.h"

#include <stdexcept>

#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>

namespace ompl_semantic
{
    const std::map<std::string, PlannerFactory> &plannerRegistry()
    {
        namespace og = ompl::geometric;
        static const std::map<std::string, PlannerFactory> registry = {
            {"RRT", [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<og::RRT>(si); }},
            {"RRTConnect", [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<og::RRTConnect>(si); }},
            {"RRTstar", [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<og::RRTstar>(si); }},
            {"KPIECE1", [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<og::KPIECE1>(si); }},
            {"BKPIECE1", [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<og::BKPIECE1>(si); }},
            {"BITstar", [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<og::BITstar>(si); }},
            {"PRM", [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<og::PRM>(si); }},
            {"LazyPRM", [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<og::LazyPRM>(si); }},
            {"EST", [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<og::EST>(si); }},
            {"SBL", [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<og::SBL>(si); }},
        };
        return registry;
    }

    std::vector<std::string> plannerNames()
    {
        std::vector<std::string> out;
        for (const auto &kv : plannerRegistry())
            out.push_back(kv.first);
        return out;
    }

    ompl::base::PlannerPtr allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si)
    {
        auto it = plannerRegistry().find(name);
        if (it == plannerRegistry().end())
        {
            std::string known;
            for (const auto &n : plannerNames())
                known += (known.empty() ? "" : ", ") + n;
            throw std::invalid_argument("unknown planner '" + name + "' (known: " + known + ")");
        }
        return it->second(si);
    }
}  // namespace ompl_semantic
