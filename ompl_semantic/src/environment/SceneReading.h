#pragma once
// Internal: the steps of loadScene (SceneLoader.cpp), one room each: the geometry of a body (BodyGeometry.cpp),
// what a mesh body's features give the model, its holes and its peg (MeshFeatures.cpp), and the places
// (ScenePlaces.cpp). Every step reads its block with a MapReader and throws InputError at the bad value.

#include <set>
#include <string>

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include "ompl_semantic/environment/Scene.h"
#include "ompl_semantic/environment/YamlReader.h"

namespace ompl_semantic::detail
{
    /** \brief The largest length or coordinate a scene may give, in metres (10 km). A larger one is a unit
        mistake, and past it the octree and the mesh welding lose the precision they work at. */
    constexpr double kLargestLength = 1e4;

    /** \brief Throws InputError at \a node when a coordinate of \a v exceeds kLargestLength in magnitude;
        \a what names the value in the message ("'size'"). */
    void checkMagnitude(const MapReader &r, const YAML::Node &node, const std::string &what, const Eigen::Vector3d &v);

    /** \brief A length that a solid is built from: at least 1e-6 m (below that the welding tolerance cannot
        resolve it) and at most kLargestLength; the error points at the key's value. */
    double feature(MapReader &r, const std::string &key);

    /** \brief `size: [x, y, z]` of a box, a block or a box region: positive and at most kLargestLength in
        every axis. */
    Eigen::Vector3d readSize(MapReader &r);

    /** \brief A cross-section (`shape: circle | regular | rectangle | polygon` and its sizes); \a what names the
        block in the messages of its vertices. */
    Section2D readSection(MapReader &r, const std::string &what);

    /** \brief The section of a hole, turned by its `rotation` (the roll of its symmetric vector) when it is not a
        regular polygon (a regular one takes the rotation itself). With \a convexOnly (a block's hole), a
        non-convex section is an error. */
    Section2D readHoleSection(MapReader &sec, double &rotation, bool convexOnly);

    /** \brief The `name` of list entry \a r (a body or a place), which must not be in \a names yet; \a plural
        names the list's entries in the error ("two bodies are named 'x'"). */
    std::string readUniqueName(MapReader &r, std::set<std::string> &names, const std::string &plural);

    /** \brief `pose: {position, orientation}` of a body or a region. */
    Eigen::Isometry3d readPose(const std::string &file, const YAML::Node &node, const std::string &what);

    /** \brief `geometry:` of body \a b: its mesh, and for a parametric solid its section, length and a block's holes.
        \throws InputError at the bad value, or at the geometry block for a solid that cannot be built. */
    void readGeometry(const std::string &file, const YAML::Node &node, RigidBody &b, const MeshLimits &limits);

    /** \brief `holes:` of a non-block body: `detect`, or a list of declared holes verified against the mesh. */
    void readMeshHoles(const std::string &file, MapReader &r, RigidBody &b);

    /** \brief `pegs:` of a movable mesh: `detect`, or a list of declared pegs verified against the mesh (MeshPegs.cpp). */
    void readMeshPegs(const std::string &file, MapReader &r, RigidBody &b);

    /** \brief A part with pegs points as its first peg does: its pointing direction and symmetric vector are the
        peg's. \throws InputError at `elements` when they are given too. */
    void pegElements(MapReader &r, RigidBody &b);

    /** \brief Elements, section and shape of a movable mesh without `elements`, inferred from its mesh. */
    void inferMeshPeg(const FileLocation &where, RigidBody &b);

    /** \brief `places:` (after the default place, scene.places[0]), whose holes name the bodies already read. */
    void readPlaces(MapReader &top, Scene &scene);

    /** \brief `shaft: {body}`: the place is the free space around that fixed prism body, up to its tip (ShaftPlaces.cpp). */
    void readShaftPlace(MapReader &r, const Scene &scene, Place &p);

    /** \brief The semantic attributes of a place: complexity, congestion, shape. */
    void readAttributes(MapReader &r, Place &p);
}  // namespace ompl_semantic::detail
