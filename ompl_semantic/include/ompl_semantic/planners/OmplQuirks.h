#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

namespace ompl_semantic
{
    /** \brief OMPL's path-length objective, except that its informed sampler gives up after a bounded number of
        draws (returning the last, uniformly drawn, state) instead of the unbounded number BIT* asks for.

        In OMPL 1.5.2, BIT* allocates its informed sampler with an unlimited number of calls and asks it for states
        whose heuristic cost lies in [c_sampled, c_max). On SE(3), PathLengthDirectInfSampler measures that cost
        in R^3 alone, while BIT*'s lower bound c_sampled comes from the full SE(3) distance (translation plus
        rotation), so the shell can hold no state of the workspace and the rejection loop never ends, whatever the
        termination condition (seen in gdb on the pen: heuristicSolnCost inside sampleUniform(min, max)). With the
        bound, a batch costs at most maxDraws draws per sample and BIT* asks its termination condition again. */
    class BoundedInformedPathLength : public ompl::base::PathLengthOptimizationObjective
    {
    public:
        explicit BoundedInformedPathLength(const ompl::base::SpaceInformationPtr &si, unsigned int maxDraws = 100u);
        ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr &probDefn,
                                                                 unsigned int maxNumberCalls) const override;

    private:
        unsigned int maxDraws_;
    };

    /** \brief Whether \a planner draws states until it holds a given number of valid ones without asking its
        termination condition (OMPL 1.5.2's BIT*, ImplicitGraph::updateSamples). Under such a planner, validity
        checks must not give up at the time limit (InterruptibleChecks), or it never returns. */
    bool drawsUntilValid(const ompl::base::Planner &planner);

    /** \brief Makes \a planner safe to run on \a pdef under OMPL 1.5.2: for a planner that drawsUntilValid(),
        gives \a pdef a BoundedInformedPathLength objective when it has none (the objective BIT* would otherwise
        install itself, with the unbounded sampler). An objective the caller set is left alone. */
    void prepareForOmpl152(const ompl::base::Planner &planner, const ompl::base::ProblemDefinitionPtr &pdef);
}  // namespace ompl_semantic
