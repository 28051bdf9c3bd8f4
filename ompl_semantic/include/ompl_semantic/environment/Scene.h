#pragma once

#include <algorithm>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/environment/Mesh.h"
#include "ompl_semantic/environment/Peg.h"

namespace ompl_semantic
{
    /** \brief Named geometric elements of a body or place (paper Fig. 3), as unit vectors / points in the
        frame of their owner. */
    struct GeometricElements
    {
        std::optional<Eigen::Vector3d> origin;
        std::optional<Eigen::Vector3d> centralAxis;
        std::optional<Eigen::Vector3d> pointingDirection;
        std::optional<Eigen::Vector3d> openingDirection;
        std::optional<Eigen::Vector3d> symmetricVector;
    };

    /** \brief A hole of a body, in the hole frame \a frame (body frame): it opens towards the frame's +z.
        A block's holes have the identity frame (they open on its +z face); a mesh's declared or detected holes
        have their origin at the opening centre, so that cut.center = 0 and top = 0. */
    struct HoleInfo
    {
        HoleCut cut;
        double top = 0.0;    ///< z of the opening in the hole frame
        double floor = 0.0;  ///< z of the bottom (the block's bottom face for a through hole)
        double rotation = 0.0;  ///< roll of the section's first vertex about z (its symmetric vector)
        Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();  ///< hole frame in the body frame
        bool detected = false;  ///< found by `holes: detect` rather than declared
        std::string summary;    ///< for a mesh hole: axis, section, size and depth as measured (for `check`)
    };

    /** \brief The rigid-body model (paper 2.4.1): geometric layer (mesh in the body frame) and semantic layer. */
    struct RigidBody
    {
        std::string name;
        std::string className;       ///< ontology class: Pen, Penbox, ShapeSorter, ...
        FileLocation where;
        TriangleMesh mesh;           ///< body frame
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        bool movable = false;
        std::string shape;           ///< cylinder, cuboid, triangular_prism, ..., mesh
        std::string colour, function;
        GeometricElements elements;  ///< body frame
        /** Cross-section and length of a prism-like body (prism axis = body z), when the geometry has one. */
        std::optional<Section2D> section;
        double length = 0.0;
        double sectionRotation = 0.0;
        std::vector<HoleInfo> holes;  ///< a block's holes, a mesh's declared or detected holes
        /** \brief A movable mesh's declared or detected pegs (`pegs:`); empty for a body that is its own peg
            (matingPeg() derives that one). */
        std::vector<PegInfo> pegs;
        /** \brief Features found in the mesh that the model cannot use (a hole whose outline is not a simple
            polygon), and how the body's elements were inferred; listed by `check`. */
        std::vector<std::string> featureNotes;
        bool inferredElements = false;  ///< elements and shape inferred from the mesh (no `elements` given)
        std::string geometryType;    ///< box, cylinder, prism, polygon_prism, tipped_cylinder, block, mesh
        std::string meshFile;

        /** \brief How far the body reaches along the body-frame direction \a dir: max over vertices of v . dir
            (the leading point of an insertion along its pointing direction). */
        double extentAlong(const Eigen::Vector3d &dir) const
        {
            double lead = -std::numeric_limits<double>::infinity();
            for (const auto &v : mesh.vertices)
                lead = std::max(lead, v.dot(dir));
            return lead;
        }
    };

    /** \brief A named region of free space (topological layer), with its semantic attributes. */
    struct Place
    {
        enum class Kind
        {
            Default,  ///< the rest of the workspace (P1 in the paper)
            Box,
            Cylinder,
            Prism,
            Hole  ///< the inside of a hole of a parametric block
        };
        std::string name;
        FileLocation where;
        Kind kind = Kind::Default;
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< region frame (body frame for a hole)
        Eigen::Vector3d size = Eigen::Vector3d::Zero();           ///< box
        std::optional<Section2D> section;                          ///< cylinder, prism, hole (axis = z)
        Eigen::Vector2d sectionCenter{0, 0};
        double zMin = 0.0, zMax = 0.0;                             ///< extent along the region's z
        std::string body, hole;                                    ///< for a hole place
        bool throughHole = false;
        /** \brief The free space around fixed shaft \a body (`shaft:` in the scene, docs/onto.md): a hole-like place
            whose axis is the shaft's and whose opening is the shaft's tip (+z end), where a bore lines up to go on. */
        bool onto = false;
        std::optional<std::string> complexity;  ///< as annotated in the scene (free, narrow)
        std::optional<std::string> congestion;
        std::string shape;
        double sectionRotation = 0.0;

        /** \brief True if the world point lies in the region (never for the default place). */
        bool contains(const Eigen::Vector3d &p) const;
        /** \brief Volume of the region (0 for the default place). */
        double regionVolume() const;
        /** \brief World-frame unit vector out of the hole through its (top) opening, for a hole place. */
        Eigen::Vector3d openingDirection() const { return pose.linear().col(2); }
        /** \brief World-frame symmetric vector of the section (its first vertex direction). */
        Eigen::Vector3d symmetricVector() const
        {
            return pose.linear() * Eigen::Vector3d(std::cos(sectionRotation), std::sin(sectionRotation), 0.0);
        }
        Eigen::Vector3d openingCenter() const
        {
            return pose * Eigen::Vector3d(sectionCenter.x(), sectionCenter.y(), zMax);
        }
        Eigen::Vector3d floorCenter() const
        {
            return pose * Eigen::Vector3d(sectionCenter.x(), sectionCenter.y(), zMin);
        }
        Eigen::AlignedBox3d worldBounds() const;
    };

    /** \brief Everything a scene file says, validated. */
    struct Scene
    {
        std::string file;
        std::string name;
        Eigen::AlignedBox3d workspace;
        std::vector<RigidBody> bodies;
        std::vector<Place> places;  ///< places[0] is the default place
        int octreeDepth = 7;
        std::optional<double> motionResolution;  ///< metres of surface motion per check, overrides the derived one

        const RigidBody *body(const std::string &name) const;
        const Place *place(const std::string &name) const;
        std::vector<std::string> movableBodies() const;
    };

    /** \brief Loads and validates a scene file (format: docs/scene-format.md).
        \throws InputError with file:line:col for every problem found in the file or its meshes. */
    Scene loadScene(const std::string &path);
}  // namespace ompl_semantic
