#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_semantic/query/Experiment.h"
#include "ompl_semantic/samplers/GoalOrientationSpec.h"

namespace ompl_semantic
{
    /** \brief A geometric constraint of the query, in world coordinates: R * bodyVector must equal
        worldVector (Against: worldVector = minus the target's vector; SameDirection: the target's vector). */
    struct GeometricConstraint
    {
        std::string relation;     ///< against, same_direction
        std::string element;      ///< the object's element: pointing_direction, symmetric_vector
        Eigen::Vector3d bodyVector;
        Eigen::Vector3d targetVector;  ///< the target's vector as the rule gave it (world)
        Eigen::Vector3d worldVector;   ///< what R * bodyVector must equal
    };

    /** \brief Where the goal configurations lie: on the hole's axis, with the object's leading point
        between minDepth and maxDepth below the opening, oriented by \a orientation. */
    struct InsertionRegion
    {
        Eigen::Vector3d openingCenter;
        Eigen::Vector3d into;  ///< unit, world: from the opening into the hole
        double minDepth = 0.0, maxDepth = 0.0;
        Eigen::Vector3d leadBody;  ///< the object's leading point (body frame)
        /** \brief The object's pointing direction (body frame) when its leading point is not on it through the body's
            origin (the tip of a peg on the side of a part); zero: the direction of leadBody. */
        Eigen::Vector3d pointingBody = Eigen::Vector3d::Zero();
        samplers::GoalOrientationSpec orientation;
        /** \brief Half-widths of the region across the axis (metres), along lateralAxis and along into x
            lateralAxis: the leading point may be anywhere in that rectangle around the axis (a `put` into a box
            region). Zero (an insertion): on the axis. */
        Eigen::Vector2d lateral = Eigen::Vector2d::Zero();
        Eigen::Vector3d lateralAxis = Eigen::Vector3d::UnitX();  ///< unit, orthogonal to into
        double tolerance = 1e-3;  ///< position tolerance of isSatisfied (metres)
        double angleTolerance = 0.01;

        /** \brief The object's pointing direction in the body frame (unit). */
        Eigen::Vector3d pointing() const { return pointingBody.isZero() ? leadBody.normalized() : pointingBody; }
        /** \brief Pose of the object with its leading point at \a depth and rotation \a q. */
        Eigen::Isometry3d pose(double depth, const Eigen::Quaterniond &q) const;
        /** \brief Distance (metres) of a world point from the region's axis, beyond its lateral half-widths. */
        double radialExcess(const Eigen::Vector3d &acrossAxis) const;
    };

    /** \brief The goal of an insertion: a GoalSampleableRegion that draws goal states at once (sample on the
        axis, then verify with the validity checker), so that RRT's goal bias works and RRTConnect can use it.
        distanceGoal() = distance to the axis segment plus the angular error up to symmetry. */
    class InsertionGoal : public ompl::base::GoalSampleableRegion
    {
    public:
        InsertionGoal(const ompl::base::SpaceInformationPtr &si, InsertionRegion region, std::uint_fast32_t seed);
        double distanceGoal(const ompl::base::State *st) const override;
        void sampleGoal(ompl::base::State *st) const override;
        /** \brief Bounded, because planners such as BIT* draw every goal sample the goal offers while they set up. */
        unsigned int maxSampleCount() const override { return 100u; }
        bool couldSample() const override { return true; }
        const InsertionRegion &region() const { return region_; }
        /** \brief A valid goal state drawn with up to \a attempts tries; false if none was valid. */
        bool sampleValid(ompl::base::State *st, unsigned attempts) const;

    private:
        /** One goal pose on the axis at a random depth and symmetric (or, for a free roll, random) orientation. */
        void draw(ompl::base::State *st) const;
        InsertionRegion region_;
        std::vector<Eigen::Quaterniond> targets_;
        mutable ompl::RNG rng_;
    };

    /** \brief The union of several insertion goals (the rules gave several goal places): satisfied where any member
        is, distanceGoal() = the smallest member distance (members share the normalisation: <= 1 inside the
        tolerances). sampleGoal() picks a member with equal probability, whatever its rank: the rank is for the
        topological strategies, which try the members in order; a sampling planner's goal tree should grow in every
        hole. Not thread-safe (one RNG). */
    class UnionGoal : public ompl::base::GoalSampleableRegion
    {
    public:
        UnionGoal(const ompl::base::SpaceInformationPtr &si, std::vector<std::shared_ptr<InsertionGoal>> members,
                  std::uint_fast32_t seed);
        double distanceGoal(const ompl::base::State *st) const override;
        void sampleGoal(ompl::base::State *st) const override;
        unsigned int maxSampleCount() const override;
        bool couldSample() const override { return !members_.empty(); }
        const std::vector<std::shared_ptr<InsertionGoal>> &members() const { return members_; }
        /** \brief Index of the first member that \a st satisfies, -1 if none. */
        int memberSatisfiedBy(const ompl::base::State *st) const;

    private:
        std::vector<std::shared_ptr<InsertionGoal>> members_;
        mutable ompl::RNG rng_;
    };

    /** \brief One goal place of the query with everything needed to plan into it alone. */
    struct GoalCandidate
    {
        std::string place;
        int placeIndex = -1;
        /** \brief goal_rank's cost (smaller first); NaN when the rules gave this place no rank. */
        double rankCost = 0.0;
        std::vector<GeometricConstraint> constraints;
        InsertionRegion region;
        double clearance = 0.0;               ///< of the object in this place
        std::vector<int> topologicalPath;     ///< border indices from the start, unit place costs
        std::string proof;                    ///< the Datalog explanation of goal_place(action, place)
        std::shared_ptr<InsertionGoal> goal;  ///< this place's goal region alone
    };

    /** \brief A through hole the object must cross aligned when its topological path goes through the hole (the
        rules' passage_constraint), in world coordinates. The planner enters it through the opening on the side it
        comes from: the pointing direction then points along the direction of travel. */
    struct PassageSpec
    {
        std::string place;
        int placeIndex = -1;
        std::vector<GeometricConstraint> constraints;
        /** \brief For entering through the top opening (travel along -axis); the planner sets primary.worldTarget
            to the direction of travel. */
        samplers::GoalOrientationSpec orientation;
        Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, world: out of the top opening
        Eigen::Vector3d topCenter = Eigen::Vector3d::Zero(), bottomCenter = Eigen::Vector3d::Zero();
        double length = 0.0;     ///< between the two openings
        double clearance = 0.0;  ///< radial clearance of the object's section in the hole's, at the best roll
    };

    /** \brief The path planning query description (paper 3.4, Fig. 5) as an OMPL problem definition: a stock
        planner sees an ordinary ProblemDefinition; the semantic planners read the extra data. */
    class PathPlanningQuery : public ompl::base::ProblemDefinition
    {
    public:
        explicit PathPlanningQuery(const ompl::base::SpaceInformationPtr &si) : ompl::base::ProblemDefinition(si) {}

        ActionSpec action;
        std::string object;
        /** \brief Every goal place, in rank order (goal_rank; ties and unranked places by name). With one, the goal
            is its InsertionGoal; with several, a UnionGoal over all of them. The single-place fields below
            (goalPlace ... clearance, topologicalPath, goalPlaceProof) are those of candidates.front(). */
        std::vector<GoalCandidate> candidates;
        /** \brief Goal places of the rules left out, with why (e.g. no collision-free goal configuration). */
        std::vector<std::string> droppedCandidates;
        /** \brief The candidate whose goal region \a st lies in (the first in rank order), -1 if none. */
        int candidateSatisfiedBy(const ompl::base::State *st) const;
        std::string goalPlace;
        int goalPlaceIndex = -1;
        int startPlaceIndex = 0;
        Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
        std::vector<GeometricConstraint> constraints;
        InsertionRegion region;
        std::vector<int> topologicalPath;  ///< border indices, in order
        double clearance = 0.0;            ///< of the object in the goal place
        /** \brief Complexity (free, narrow) and congestion of each place, as the rules concluded. */
        std::map<std::string, std::string> placeComplexity, placeCongestion;
        /** \brief Through holes the object may have to cross on its way, with their alignment constraints. */
        std::vector<PassageSpec> passages;
        /** \brief The passage of place \a placeIndex, or null. */
        const PassageSpec *passage(int placeIndex) const
        {
            for (const auto &p : passages)
                if (p.placeIndex == placeIndex)
                    return &p;
            return nullptr;
        }
        /** \brief The Datalog explanation of the goal place, for users who wonder why. */
        std::string goalPlaceProof;
    };
    using PathPlanningQueryPtr = std::shared_ptr<PathPlanningQuery>;
}  // namespace ompl_semantic
