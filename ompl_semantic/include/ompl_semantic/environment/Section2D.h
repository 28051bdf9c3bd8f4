#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace ompl_semantic
{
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
        /** \brief Smallest radius, side or prism length (metres) the generators accept: below it, a solid is smaller
            than the welding tolerance can resolve. */
        static constexpr double kMinFeatureSize = 1e-6;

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
        every roll that makes an edge of \a inner parallel to an edge of \a outer (only when the two have at most
        20,000 pairs of edges: each roll costs O(n m) itself); the best 16 local maxima are refined by
        golden-section search to 1e-9 rad. A fit window narrower than the scan step is found when it holds an
        edge-parallel roll (where the fits of prismatic parts lie) and the pair is under that cap. */
    double sectionClearance(const Section2D &inner, const Section2D &outer, double *bestAngle = nullptr);

    /** \brief The smallest gap between the outlines of \a inner and \a outer as given (no roll, no shift),
        negative when \a inner does not lie inside \a outer. Exact for simple polygons, convex or not. */
    double sectionGap(const Section2D &inner, const Section2D &outer);

    /** \brief The fit of \a inner in \a outer over roll and translation (SectionOffset.cpp): for a non-convex pair
        (a U, a key, an arrow), whose area centroids need not be where the largest gap puts them, the roll of
        sectionClearance() and then a compass search of the translation of \a inner, alternated with a roll
        refinement, to 1 nm. A convex pair is centred, as sectionClearance() gives it. \a bestOffset receives the
        translation of \a inner (in \a outer's frame). */
    double sectionFitWithOffset(const Section2D &inner, const Section2D &outer, double *bestAngle,
                                Eigen::Vector2d *bestOffset);
}  // namespace ompl_semantic
