#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/Section2D.h"

namespace ompl_semantic
{
    struct RigidBody;

    /** \brief The mating feature of a movable part: a prism that goes into a hole, anywhere on the part and along
        any axis (a cap's spigot, a bolt's shank), or the whole body when the body is the prism. In the body frame.

        The section lies in the peg's frame (frame()): origin at the centre of the tip face, z against the peg's
        direction, which is the frame of the hole it enters once it is in (a hole's frame points out of the hole),
        and x the body's x projected onto the section plane (the body's y when the axis is near x). */
    struct PegInfo
    {
        std::string name;
        Eigen::Vector3d tip = Eigen::Vector3d::Zero();              ///< centre of the tip face
        Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();      ///< unit, out of the tip: the way it goes in
        Eigen::Vector3d symmetricVector = Eigen::Vector3d::UnitX(); ///< unit, across the axis, towards the section's first vertex
        Section2D section;             ///< in the peg frame's xy plane, centred, its rotation applied
        double rotation = 0.0;         ///< roll of the symmetric vector about the frame's z, from the frame's x
        double length = 0.0;           ///< from the tip back to the base (a shoulder, or the end of the body)
        bool shoulder = false;         ///< the part is wider than the section behind the base: it stops at a socket's face
        bool ofWholeBody = false;      ///< the body is the prism (no `pegs:` declared)
        std::string summary;           ///< for `check`: axis, tip, section, length, shoulder as verified

        /** \brief The peg frame in the body frame. */
        Eigen::Isometry3d frame() const;
        /** \brief The section turned so that its symmetric vector is the x axis: how fits compare it with a hole's. */
        Section2D canonicalSection() const { return section.rotated(-rotation); }
        std::string shape() const { return section.shapeName(); }
    };

    /** \brief The peg by which \a body mates with a hole: its first declared or detected peg, else, for a prism-like
        body whose section lies in its xy plane (the generated prisms, a mesh inferred along z), the body itself,
        leading with its pointing end (default -z). None for a body without either. */
    std::optional<PegInfo> matingPeg(const RigidBody &body);
}  // namespace ompl_semantic
