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
        samplers::GoalOrientationSpec orientation;
        double tolerance = 1e-3;  ///< position tolerance of isSatisfied (metres)
        double angleTolerance = 0.01;

        /** \brief Pose of the object with its leading point at \a depth and rotation \a q. */
        Eigen::Isometry3d pose(double depth, const Eigen::Quaterniond &q) const;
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
