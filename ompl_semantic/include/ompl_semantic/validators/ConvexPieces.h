#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/Mesh.h"
#include "ompl_semantic/environment/Scene.h"
#include "ompl_semantic/polygon/ConvexPartition.h"

namespace ompl_semantic
{
    /** \brief Convex pieces of a body, in its body frame, for swept-volume tests: each piece is the convex hull
        of its points. A translation sweeps the convex hull of a convex piece's two end poses exactly, so a
        translation of the body is free if and only if every piece's sweep is free of obstacle material
        (together with valid end poses, see SweptMotionValidator). */
    struct ConvexPieces
    {
        enum class Kind
        {
            Convex,        ///< one piece: the body is convex (within tolerance())
            Prisms,        ///< a prism of non-convex section, split into convex prisms (the pieces cover the solid)
            SurfaceTriangles  ///< a general mesh: one piece per surface triangle (the pieces cover the surface only)
        };
        Kind kind = Kind::Convex;
        std::vector<std::vector<Eigen::Vector3d>> pieces;
        /** \brief Every point that can be extreme in some direction, over all pieces (the body's hull support):
            a sweep of this hull that is free proves the motion free whatever the kind. */
        std::vector<Eigen::Vector3d> hull;
        /** \brief How far outside the body a convex piece may reach (metres): a mesh read from a file is
            accepted as convex when no vertex lies more than this in front of a face plane. */
        static constexpr double tolerance() { return 1e-7; }
        std::string kindName() const;
    };

    /** \brief True when no vertex of \a mesh lies more than \a tolerance in front of the plane of any of its
        triangles (the mesh bounds a convex solid, up to \a tolerance). O(vertices x triangles). */
    bool isConvexMesh(const TriangleMesh &mesh, double tolerance = ConvexPieces::tolerance());

    /** \brief The vertices of a closed mesh that can be extreme in some direction: drops the vertices that lie
        inside a flat patch of their neighbours or on a straight edge between two of them (the support function
        of the point set is unchanged; the GJK support search gets cheaper). */
    std::vector<Eigen::Vector3d> supportVertices(const TriangleMesh &mesh);

    /** \brief The polygon room's convex partition of a simple polygon (polygon::convexPartition), which the
        prism pieces are made of. */
    using polygon::convexPartition;

    /** \brief Convex prisms of \a length along z, centred, whose union is the prism of the simple polygon
        \a section. */
    std::vector<std::vector<Eigen::Vector3d>> prismPieces(const std::vector<Eigen::Vector2d> &section, double length);

    /** \brief The pieces of \a body: one convex piece when its mesh is convex, the convex prisms of its
        section when it is a prism whose section is given and not convex, else one piece per surface triangle
        (exact for any closed mesh: a translating solid only reaches new material through its surface, and
        the sweep of a triangle is convex; an approximate convex decomposition would not be exact, and an exact
        one of a general polyhedron is expensive and fragile). */
    ConvexPieces convexPieces(const RigidBody &body);
    /** \brief As convexPieces(body), for a mesh alone. */
    ConvexPieces convexPieces(const TriangleMesh &mesh);
}  // namespace ompl_semantic
