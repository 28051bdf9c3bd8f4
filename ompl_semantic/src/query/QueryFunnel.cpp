#include "ompl_semantic/query/QueryFunnel.h"

#include <algorithm>
#include <stdexcept>

#include "ompl_semantic/samplers/OrientationFunnelSampler.h"

namespace ompl_semantic
{
    Eigen::Vector3d goalPosition(const InsertionRegion &r)
    {
        return r.pose(0.5 * (r.minDepth + r.maxDepth), r.orientation.targetRotations().front()).translation();
    }

    Eigen::Vector3d goalPosition(const PathPlanningQuery &query)
    {
        return goalPosition(query.region);
    }

    namespace
    {
        samplers::FunnelSpec funnelTowards(const PathPlanningQuery &query, const InsertionRegion &region,
                                           double goalClearance, const Environment &env, const FunnelOptions &options)
        {
            const RigidBody *body = env.scene().body(query.object);
            if (!body)
                throw std::invalid_argument("funnelSpecFor: the query's object '" + query.object +
                                            "' is not a body of scene '" + env.scene().name + "'");
            const double bodyRadius = std::max(body->mesh.radius(), 1e-3);
            const double clearance = std::max(goalClearance, 1e-5);
            samplers::FunnelSpec spec;
            spec.goalPosition = goalPosition(region);
            spec.orientation = region.orientation;
            spec.radius = options.radius > 0 ? options.radius : 4.0 * bodyRadius;
            spec.angleAtRadius = options.angleAtRadius;
            spec.profile = options.profile;
            // At the goal no point of the body may swing by more than half the clearance.
            spec.angleAtGoal = options.angleAtGoal > 0 ? options.angleAtGoal : 0.5 * clearance / bodyRadius;
            spec.uniformProbability = options.uniformProbability;
            spec.approachAxis = region.into;
            spec.approachLength = spec.radius;
            spec.axisProbability = options.axisProbability;
            spec.axisRadialFloor = 0.3 * clearance;
            spec.axisRadialSlope = options.axisSlope;
            return spec;
        }
    }  // namespace

    samplers::FunnelSpec funnelSpecFor(const PathPlanningQuery &query, const Environment &env,
                                       const FunnelOptions &options)
    {
        return funnelTowards(query, query.region, query.clearance, env, options);
    }

    samplers::FunnelSpec funnelSpecFor(const PathPlanningQuery &query, const GoalCandidate &goal, const Environment &env,
                                       const FunnelOptions &options)
    {
        return funnelTowards(query, goal.region, goal.clearance, env, options);
    }

    ompl::base::StateSamplerAllocator funnelSamplerAllocator(const PathPlanningQuery &query, const Environment &env,
                                                             std::uint_fast32_t seed, const FunnelOptions &options)
    {
        return samplers::OrientationFunnelSampler::allocator(funnelSpecFor(query, env, options), seed);
    }
}  // namespace ompl_semantic
