#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/Section2D.h"
#include "ompl_semantic/polygon/Polygon2D.h"

namespace ompl_semantic
{
    /** \brief An indexed triangle mesh in metres; triangles are counter-clockwise seen from outside. */
    struct TriangleMesh
    {
        std::vector<Eigen::Vector3d> vertices;
        std::vector<std::array<int, 3>> triangles;

        /** \brief Signed volume by the divergence theorem (positive for a closed, outward-oriented mesh). */
        double volume() const;
        /** \brief True when every undirected edge is shared by exactly two triangles with opposite orientations. */
        bool isWatertight() const;
        /** \brief Number of triangles whose area is below \a minArea. */
        std::size_t degenerateTriangles(double minArea = 1e-14) const;
        Eigen::AlignedBox3d bounds() const;
        /** \brief Largest distance of a vertex from the body origin. */
        double radius() const;
        void append(const TriangleMesh &other);
        TriangleMesh transformed(const Eigen::Isometry3d &pose) const;
        /** \brief Splits triangle edges at vertices that lie on them (T-junctions), so that faces generated
            piecewise share their edges. Merges duplicate vertices first. */
        void weld(double tolerance = 1e-9);
        /** \brief Joins vertices closer than \a tolerance and drops the triangles that collapse. */
        void mergeVertices(double tolerance = 1e-9);
        /** \brief Splits triangle edges at vertices lying on them; each pass looks at the vertices near each edge
            (a uniform grid of the vertices), so a pass costs about linear time in the mesh's size. */
        void splitTJunctions(double tolerance = 1e-9);
    };

    /** \brief Distance from \a p to the segment [a, b] (to \a a when the segment is a point); the polygon room's,
        kept here for the callers of the environment model. */
    using polygon::segmentPointDistance;

    /** \name Parametric solids, in their body frame: prisms are centred with their axis along z. */
    ///@{
    TriangleMesh makeBox(const Eigen::Vector3d &size);
    /** \brief A prism of any simple section; a non-convex section's caps are triangulated by ear clipping. */
    TriangleMesh makePrism(const Section2D &section, double length);
    /** \brief A prism of \a section with a pyramid (a cone for a circle) of height \a tipLength on its +z end;
        the whole solid spans z in [-length/2, length/2]. */
    TriangleMesh makeTippedPrism(const Section2D &section, double length, double tipLength);

    /** \brief A prismatic hole cut into the +z face of a block. */
    struct HoleCut
    {
        std::string name;
        Section2D section;          ///< in the block's xy plane
        Eigen::Vector2d center{0, 0};
        double depth = 0.0;         ///< ignored when through
        bool through = false;
    };
    /** \brief A box of \a size centred on the origin with prismatic holes opening on its +z face.
        \throws std::invalid_argument if a hole leaves the block, holes overlap, or cannot be separated, or a hole's
        section is not convex (the caps around a non-convex hole are not generated: use a mesh with
        `holes: detect`). */
    TriangleMesh makeBlockWithHoles(const Eigen::Vector3d &size, const std::vector<HoleCut> &holes);
    ///@}

    /** \brief Size limits of a loaded mesh file, so that a huge or hostile file is refused with a clear
        message instead of exhausting memory. A scene sets them with its `limits` key. */
    struct MeshLimits
    {
        /** \brief Default of maxTriangles: far above any part the planners handle in reasonable time. */
        static constexpr std::size_t kDefaultTriangles = 1000000;
        /** \brief Default of maxBytes (256 MiB). */
        static constexpr std::size_t kDefaultBytes = std::size_t(256) << 20;
        std::size_t maxTriangles = kDefaultTriangles;
        std::size_t maxBytes = kDefaultBytes;
    };

    /** \brief Loads every mesh of a file through assimp (STL, OBJ, PLY, DAE, ...), triangulated, with
        duplicate vertices joined, scaled by \a scale. Degenerate triangles (zero area, repeated vertices)
        are dropped when they are few (at most 10 %); more of them is an error.
        \throws InputError naming the file when it does not exist, is a directory, is empty, is larger than
        \a limits, assimp cannot read it, it holds no triangles, a vertex is not finite or more than 10 % of
        its triangles are degenerate. */
    TriangleMesh loadMeshFile(const std::string &path, double scale = 1.0, const MeshLimits &limits = {});

    /** \brief Writes a mesh through assimp's exporter; \a formatId is assimp's ("stl", "obj", "ply", "collada",
        "gltf2", "glb2"). \throws std::runtime_error on failure. */
    void saveMeshFile(const TriangleMesh &mesh, const std::string &path, const std::string &formatId);
}  // namespace ompl_semantic
