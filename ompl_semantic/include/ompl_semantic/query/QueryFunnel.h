#pragma once

#include <cstdint>

#include <ompl/base/StateSampler.h>

#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/query/PathPlanningQuery.h"
#include "ompl_semantic/samplers/FunnelSpec.h"

namespace ompl_semantic
{
    /** \brief The knobs of the funnel that a query does not decide; 0 means "derive it from the query". */
    struct FunnelOptions
    {
        double radius = 0.0;                        ///< 0: four times the object's radius
        double angleAtRadius = 1.5707963267948966;  ///< half-angle (rad) at the radius
        double angleAtGoal = 0.0;                   ///< 0: no point of the object swings by more than half the clearance
        samplers::FunnelSpec::Profile profile = samplers::FunnelSpec::Profile::Exponential;
        double axisProbability = 0.6;
        double axisSlope = 0.02;
        double uniformProbability = 0.05;
    };

    /** \brief The object's origin in the middle of the query's goal region, at the first target orientation. */
    Eigen::Vector3d goalPosition(const PathPlanningQuery &query);
    /** \brief The same for one goal region (one candidate of a query with several goal places). */
    Eigen::Vector3d goalPosition(const InsertionRegion &region);

    /** \brief The orientation funnel and approach-axis bias toward the query's goal region (paper 3.5): centred
        on goalPosition(), constrained axes and symmetry from the query's goal orientation, approach along the
        hole's axis. \a env supplies the object's radius. \throws std::invalid_argument if the query's object is
        not a body of \a env. */
    samplers::FunnelSpec funnelSpecFor(const PathPlanningQuery &query, const Environment &env,
                                       const FunnelOptions &options = {});
    /** \brief The funnel toward one goal candidate of \a query (its region and clearance) instead of the first. */
    samplers::FunnelSpec funnelSpecFor(const PathPlanningQuery &query, const GoalCandidate &goal, const Environment &env,
                                       const FunnelOptions &options = {});

    /** \brief One call for a stock OMPL program: an allocator for StateSpace::setStateSamplerAllocator that
        draws from funnelSpecFor(query, env, options), seeded with \a seed. The allocator captures the spec by
        value, so neither the query nor the environment needs to outlive it. */
    ompl::base::StateSamplerAllocator funnelSamplerAllocator(const PathPlanningQuery &query, const Environment &env,
                                                             std::uint_fast32_t seed, const FunnelOptions &options = {});
}  // namespace ompl_semantic
