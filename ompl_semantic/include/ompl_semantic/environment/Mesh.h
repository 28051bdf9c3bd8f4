#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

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

    /** \brief A 2D cross-section: a simple polygon (convex or not: a cross, a key, a U), counter-clockwise,
        centred on the origin (a polygon given by vertices is centred on its area centroid). */
    struct Section2D
    {
        enum class Kind
        {
            Circle,     ///< tessellated with \a sides segments
            Regular,    ///< a regular polygon with \a sides sides
            Rectangle,  ///< width x height
            Polygon     ///< given vertices, convex or not
        };
        Kind kind = Kind::Circle;
        std::vector<Eigen::Vector2d> vertices;  ///< the tessellated outline, counter-clockwise
        int sides = 0;                          ///< circle segments or polygon sides (1 for a given polygon)
        /** \brief False for a non-convex polygon: the distance and fit computations then use the general
            (slower) algorithms. Set by the constructors; rotated() keeps it. */
        bool convex = true;

        static Section2D circle(double radius, int segments);
        /** \brief A regular polygon whose first vertex lies at \a rotation radians from the x axis. */
        static Section2D regular(int sides, double circumradius, double rotation = 0.0);
        static Section2D rectangle(double width, double height);
        /** \brief A simple polygon, convex or not, in either orientation (stored counter-clockwise), centred on its
            area centroid. Consecutive repeated vertices and vertices on a straight line between their neighbours
            are kept as given.
            \throws std::invalid_argument if it has fewer than 3 vertices, zero area, or is not simple (two edges
            cross or touch, a vertex is repeated); the message names the problem. */
        static Section2D polygon(std::vector<Eigen::Vector2d> vertices);

        /** \brief Semantic shape name of a prism with this section: cylinder, cuboid, triangular_prism, ...;
            polygon_prism for a given polygon, convex or not. */
        std::string shapeName() const;
        /** \brief Rotational symmetry order about the prism axis (0 = continuous, 1 = none). A given polygon's is
            measured from its outline: the largest k such that turning it by 2 pi / k about its centroid maps it
            onto itself within 1e-6 of its circumradius (a plus-shaped cross: 4; a U or a key: 1; a regular
            n-gon given by its vertices: n). The tolerance is for exact outlines: one measured from a mesh with
            rounding noise may get 1, which is safe (the goal then allows only the one roll the fit found). */
        int symmetryOrder() const;
        double area() const;
        /** \brief The width that clearances are relative to. For a convex section, the smallest caliper width.
            For a non-convex one, the thickness of its thinnest part: the smallest, over its edges, of the length
            of the inward normal from the edge's midpoint to the outline on the other side (a cross with arms of
            width w: w; a U: the thinner of its arms and base; the overall extent of the cross does not count). */
        double minWidth() const;
        double circumradius() const;
        /** \brief Signed distance from p to the outline (positive inside), exact for convex and non-convex
            outlines. */
        double signedDistance(const Eigen::Vector2d &p) const;
        bool contains(const Eigen::Vector2d &p) const { return signedDistance(p) > 0.0; }
        Section2D rotated(double angle) const;
    };

    /** \brief Radial clearance of section \a inner placed inside \a outer (both centred), maximised over the
        roll angle: the smallest gap between the outlines, negative when \a inner does not fit at any roll.
        \a bestAngle receives the roll of \a inner that achieves it.

        Two convex sections: 360 rolls over one symmetry period of \a inner, the best refined by golden-section
        search. A non-convex pair, whose fit may exist only in a window of a few tenths of a degree (a cross in a
        cross hole), is searched over 7200 rolls per period (0.05 degrees for a section without symmetry), plus
        every roll that makes an edge of \a inner parallel to an edge of \a outer; the best 16 local maxima are
        refined by golden-section search to 1e-9 rad. A fit window narrower than the scan step is found when it
        holds an edge-parallel roll (where the fits of prismatic parts lie). */
    double sectionClearance(const Section2D &inner, const Section2D &outer, double *bestAngle = nullptr);

    /** \brief Distance from \a p to the segment [a, b] (to \a a when the segment is a point). */
    double segmentPointDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p);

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
