#pragma once

#include <optional>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/Scene.h"
#include "ompl_semantic/query/Experiment.h"
#include "ompl_semantic/query/PathPlanningQuery.h"

namespace ompl_semantic
{
    /** \brief The goal regions of the primitive actions other than insert (docs/tasks.md), in the one form every
        strategy plans to: a segment along an axis on which a leading point of the object lies, with an orientation.
        An insertion's region is on its hole's axis below the opening (QueryConstructor); these are the others. */

    /** \brief How the object stands when it is put into a box place: \a down (body frame, unit) points down; \a lead
        is its lowest point below the centre of its bounding box; \a footprintRadius the largest distance of a vertex
        from the vertical line through \a lead, \a height its extent along down. When it cannot turn freely about the
        vertical in the box, it keeps \a keptRotation (world), the turn about the vertical of the ones tried every 5
        degrees that leaves the most room, where it takes \a keptHalfExtents along the box's x and y. */
    struct PutPosture
    {
        Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
        Eigen::Vector3d lead = Eigen::Vector3d::Zero();
        double footprintRadius = 0.0;
        double height = 0.0;
        Eigen::Matrix3d keptRotation = Eigen::Matrix3d::Identity();
        Eigen::Vector2d keptHalfExtents = Eigen::Vector2d::Zero();
    };

    /** \brief The posture of a put into \a region: down is the pointing direction (`upright`), `face_down`, or the
        body vector that points down (along minus the region's z) at the object's current pose. */
    PutPosture putPosture(const RigidBody &object, const ActionSpec &action, const Place &region);

    /** \brief extract: the object keeps its current orientation and its leading point (the one an insertion leads
        with) ends between \a margin and margin + max(margin, a quarter of the object's length) beyond the hole's
        top opening, on the line through its current position parallel to the hole's axis: a straight withdrawal
        ends in it. Off a shaft's place (Place::onto), the leading point is the part's end nearest the shaft's
        base, and the region lies beyond the shaft's tip. */
    InsertionRegion extractRegion(const RigidBody &object, const Place &hole, double clearance);

    /** \brief put into a box place: down along the box's -z, the lowest point \a gap to 3 gap above the box's floor
        (`rest`, the default) or anywhere with the whole object inside the box, anywhere in the box's footprint shrunk
        by the object's footprint radius and \a gap, with any turn about the vertical; where that does not fit, with
        the posture's kept rotation and the footprint shrunk by its extents. nullopt when neither fits (the rules deny
        that first, with their reason). */
    std::optional<InsertionRegion> putRegion(const RigidBody &object, const Place &region, const ActionSpec &action,
                                             double gap);

    /** \brief move to a pose: that pose alone (orientation exact, position within \a tolerance). */
    InsertionRegion moveRegion(const RigidBody &object, const Eigen::Isometry3d &goal, double tolerance);

    /** \brief The body-frame pose a move target means: its pose, or for `origin: centroid` the pose that puts the
        mesh's vertex centroid there. */
    Eigen::Isometry3d moveTargetPose(const RigidBody &object, const MoveTarget &target);
}  // namespace ompl_semantic

#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/ontology_rules/KnowledgeBase.h"

namespace ompl_semantic
{
    /** \brief Scene facts the rules of extract, put and move need (knowledge/manipulation.yaml): top_opening of
        every hole place, region_size and region_up of every box place. */
    void emitPlaceFacts(const Environment &env, datalog::KnowledgeBase &kb);

    /** \brief Facts of one action of those identities: a put's put_extent and upright; a move to a pose's
        reference_geometry (the place at the pose). */
    void emitTaskActionFacts(const Environment &env, const ActionSpec &action, datalog::KnowledgeBase &kb);

    /** \brief The goal region of a goal place of an action that is not an insert, and the clearance its strategy
        plans with (the hole's, for an extract; the motion resolution otherwise).
        \throws InputError located at the action (or at a move's pose) when the place cannot hold the object, or
        the pose is outside the workspace or in collision. */
    /** \brief The name of the body of the scene that \a object touches at \a pose ("" if none, or if the object lies
        inside a solid without touching a surface). */
    std::string collidingBody(const Environment &env, const std::string &object, const Eigen::Isometry3d &pose);

    /** \brief A move's goal pose must put the object inside the workspace and clear of the other bodies; with
        \a fixedBodiesOnly, of the fixed ones (a task checks before planning, when the movable ones may be elsewhere
        by then). \throws InputError located at the pose when it does not. */
    void checkMoveTarget(const Environment &env, const ActionSpec &action, bool fixedBodiesOnly);

    struct ActionGoal
    {
        InsertionRegion region;
        double clearance = 0.0;
    };
    ActionGoal actionGoal(const Environment &env, const datalog::KnowledgeBase &kb, const ActionSpec &action,
                          const Place &goal);
}  // namespace ompl_semantic
