// The five strategies of the paper (2.4.2, 3.6) as options of MultiLevelPlanner, and their allocator.
#include "ompl_semantic/planners/MultiLevelPlanner.h"

#include <stdexcept>

namespace ompl_semantic
{
    namespace ob = ompl::base;

    StrategyOptions strategyOptions(const std::string &strategy)
    {
        if (strategy == "G")
            return {};
        if (strategy == "GT")
            return {true, false, false, false};
        if (strategy == "GTS")
            return {true, true, false, false};
        if (strategy == "GO")
            return {false, false, true, false};
        if (strategy == "GTO")
            return {true, true, true, true};
        throw std::invalid_argument("unknown strategy '" + strategy + "' (known: G, GT, GTS, GO, GTO)");
    }

    ob::PlannerPtr allocateStrategy(const std::string &strategy, const ob::SpaceInformationPtr &si,
                                    std::shared_ptr<const Environment> env)
    {
        return std::make_shared<MultiLevelPlanner>(si, std::move(env), strategy, strategyOptions(strategy));
    }
}  // namespace ompl_semantic
