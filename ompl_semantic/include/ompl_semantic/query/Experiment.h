#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/InputError.h"

namespace YAML
{
    class Node;
}

namespace ompl_semantic
{
    /** \brief A spatial constraint assigned by the user to a primitive action (paper 3.4), e.g.
        shape_aligned(o3, o1) or point_to(pen1, penbox1). */
    struct SpatialConstraintSpec
    {
        std::string relation;  ///< shape_aligned, point_to, ...
        std::string subject;   ///< defaults to the action's object
        std::string target;    ///< defaults to the action's reference geometry
        FileLocation where;
    };

    /** \brief The goal of a `move`: a pose of the object (of its body frame, or of its mesh's vertex centroid). */
    struct MoveTarget
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        bool atCentroid = false;  ///< `origin: centroid`: the pose is the one of the mesh's vertex centroid
        FileLocation where;
    };

    /** \brief A primitive action specification: identity, manipulated object, reference geometry and the
        spatial constraints. Identities (docs/tasks.md): insert (into a hole of the reference body, or the reference
        hole place), extract (out of the hole the object is in, along its axis), put (into the reference region
        place), move (to \a target, or into the reference place). */
    struct ActionSpec
    {
        std::string id;
        std::string identity;   ///< insert, extract, put, move
        std::string object;     ///< the manipulated rigid body
        std::string reference;  ///< a body or a place; empty for an extract (any hole) or a move to a pose
        std::vector<SpatialConstraintSpec> constraints;
        /** \brief put: the object's pointing direction down (`upright: true`), or this body-frame vector down
            (`face_down`); neither: the body keeps the vector that points down at its start. */
        bool upright = false;
        std::optional<Eigen::Vector3d> faceDown;
        /** \brief put: resting on the region's floor (default), or anywhere in the region (`rest: false`). */
        bool rest = true;
        /** \brief move: the goal pose (`pose`), when the action has no reference place. */
        std::optional<MoveTarget> target;
        /** \brief Ids of the actions of the same file that must be done before this one (`depends_on`). */
        std::vector<std::string> dependsOn;
        FileLocation dependsWhere;
        /** \brief When the rules give several goal places: "union" (the goal is all of them, tried in rank order)
            or "refuse" (an error asking for a constraint that selects one). Action key several_goals. */
        std::string severalGoals = "union";
        /** \brief insert: how deep the leading point (a peg's tip) goes (`depth`, docs/experiment-format.md):
            "seated" (as far as the part goes: the hole's floor or the part's shoulder against the socket's face,
            0.1 mm short), "full" (the peg's whole length, or seated when that is less), "metres" (\a depthMetres);
            empty: the default range (between 50 % and 90 % of the shorter of the peg and the hole). */
        std::string depth;
        double depthMetres = 0.0;
        FileLocation depthWhere;
        FileLocation where;
    };

    /** \brief An experiment file: a scene and its primitive actions, plus planning defaults. */
    struct Experiment
    {
        std::string file;
        std::string scenePath;  ///< resolved against the experiment file's directory
        std::vector<ActionSpec> actions;
        std::vector<std::string> knowledge;  ///< extra knowledge files (the shipped ones are always loaded)
        std::string strategy = "GTO";
        std::string planner = "RRTConnect";
        double time = 60.0;
        std::uint32_t seed = 1;
    };

    /** \brief Reads action \a index (0-based) of an experiment or task file from its YAML node.
        \throws InputError with file:line:col on any problem. */
    ActionSpec readAction(const std::string &file, const YAML::Node &node, std::size_t index);

    /** \brief Loads an experiment file. \throws InputError with file:line:col on any problem. */
    Experiment loadExperiment(const std::string &path);
}  // namespace ompl_semantic
