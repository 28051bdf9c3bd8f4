#include "ompl_semantic/experiments/CampaignPlanner.h"

#include <cstdlib>
#include <sstream>

#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/planners/PlannerRegistry.h"
#include "ompl_semantic/planners/StockPlanner.h"

namespace ompl_semantic
{
    namespace
    {
        std::string knownParameters(const ompl::base::Planner &planner)
        {
            std::vector<std::string> names;
            planner.params().getParamNames(names);
            std::string known;
            for (const auto &n : names)
                known += (known.empty() ? "" : ", ") + n;
            return known;
        }

        /** OMPL's range suggestion "lo:step:hi" is advice only; a campaign holds to it. True when \a range is
            not of that form. */
        bool withinRange(const std::string &range, const std::string &value)
        {
            double lo = 0, step = 0, hi = 0;
            char c1 = 0, c2 = 0;
            std::istringstream in(range);
            if (!(in >> lo >> c1 >> step >> c2 >> hi && c1 == ':' && c2 == ':'))
                return true;
            const double v = std::strtod(value.c_str(), nullptr);
            return v >= lo && v <= hi;
        }

        /** Sets one parameter of the entry \a p. \throws InputError at the parameter's location. */
        void setParameter(ompl::base::Planner &planner, const CampaignPlanner &p, const std::string &key,
                          const std::string &value)
        {
            const FileLocation &at = p.paramLocations.at(key);
            if (!planner.params().hasParam(key))
                throw InputError(at, "planner '" + p.name + "': unknown parameter '" + key +
                                         "' (known: " + knownParameters(planner) + ")");
            const std::string range = planner.params()[key].getRangeSuggestion();
            bool ok = false;
            try
            {
                ok = planner.params().setParam(key, value);
            }
            catch (const std::exception &)
            {
                ok = false;
            }
            if (ok && !range.empty())
                ok = withinRange(range, value);
            if (!ok)
                throw InputError(at, "planner '" + p.name + "': parameter '" + key + "' rejects '" + value + "'" +
                                         (range.empty() ? std::string() : " (range " + range + ")"));
        }
    } // namespace

    ompl::base::PlannerPtr makeCampaignPlanner(const CampaignPlanner &p, const ompl::base::SpaceInformationPtr &si,
                                               const std::shared_ptr<const Environment> &env)
    {
        ompl::base::PlannerPtr planner;
        if (!p.strategy.empty())
        {
            auto ml = std::make_shared<MultiLevelPlanner>(si, env, p.name, strategyOptions(p.strategy));
            if (!p.planner.empty())
                ml->setInnerPlanner(p.planner);
            planner = ml;
        }
        else
            planner = std::make_shared<StockPlanner>(si, p.name, allocatePlanner(p.planner, si), p.validStateSampler);
        for (const auto &[key, value] : p.params)
            setParameter(*planner, p, key, value);
        return planner;
    }
} // namespace ompl_semantic
