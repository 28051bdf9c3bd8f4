#include "ompl_semantic/planners/OmplQuirks.h"

#include <algorithm>

#include <ompl/geometric/planners/informedtrees/BITstar.h>

namespace ompl_semantic
{
    namespace ob = ompl::base;

    BoundedInformedPathLength::BoundedInformedPathLength(const ob::SpaceInformationPtr &si, unsigned int maxDraws)
      : ob::PathLengthOptimizationObjective(si), maxDraws_(std::max(1u, maxDraws))
    {
        setCostThreshold(infiniteCost());  // the first solution is enough, as for the other planners
    }

    ob::InformedSamplerPtr BoundedInformedPathLength::allocInformedStateSampler(const ob::ProblemDefinitionPtr &probDefn,
                                                                                unsigned int maxNumberCalls) const
    {
        return ob::PathLengthOptimizationObjective::allocInformedStateSampler(probDefn,
                                                                              std::min(maxNumberCalls, maxDraws_));
    }

    bool drawsUntilValid(const ob::Planner &planner)
    {
        return dynamic_cast<const ompl::geometric::BITstar *>(&planner) != nullptr;
    }

    void prepareForOmpl152(const ob::Planner &planner, const ob::ProblemDefinitionPtr &pdef)
    {
        if (pdef && drawsUntilValid(planner) && !pdef->hasOptimizationObjective())
            pdef->setOptimizationObjective(std::make_shared<BoundedInformedPathLength>(planner.getSpaceInformation()));
    }
}  // namespace ompl_semantic
