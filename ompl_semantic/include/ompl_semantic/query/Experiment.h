#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ompl_semantic/environment/InputError.h"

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

    /** \brief A primitive action specification: identity, manipulated object, reference geometry and the
        spatial constraints. */
    struct ActionSpec
    {
        std::string id;
        std::string identity;   ///< insert, put
        std::string object;     ///< the manipulated rigid body
        std::string reference;  ///< a body or a place
        std::vector<SpatialConstraintSpec> constraints;
        /** \brief When the rules give several goal places: "union" (the goal is all of them, tried in rank order)
            or "refuse" (an error asking for a constraint that selects one). Action key several_goals. */
        std::string severalGoals = "union";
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

    /** \brief Loads an experiment file. \throws InputError with file:line:col on any problem. */
    Experiment loadExperiment(const std::string &path);
}  // namespace ompl_semantic
