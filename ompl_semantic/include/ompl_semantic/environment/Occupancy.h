#pragma once

#include <string>
#include <vector>

#include "ompl_semantic/environment/Scene.h"

namespace ompl_semantic
{
    /** \brief A body that occupies a hole place. */
    struct HoleOccupant
    {
        std::string body, place;
    };

    /** \brief True if \a body (at its scene pose) takes up part of hole place \a hole: a vertex of its mesh lies
        strictly inside the hole's region, or a point of the hole's axis (five depths between its floor and its
        opening) lies inside the body's solid, as when an assembled peg, fixed or movable, stands in the hole with
        its end faces at or beyond the hole's floor and opening. The hole's own body never occupies it.
        A shaft's place (Place::onto) is occupied by a body around the shaft: one of the body's bores is parallel
        to the shaft (within 5 degrees) and holds the shaft's axis somewhere along the shaft, as a part that
        `mount` left there does (a body merely next to the shaft does not). */
    bool occupiesHole(const RigidBody &body, const Place &hole);

    /** \brief Every (body, hole place) pair of the scene where the body occupies the hole, in place order, then
        body order. */
    std::vector<HoleOccupant> holeOccupants(const Scene &scene);
}  // namespace ompl_semantic
