#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

namespace ompl_semantic
{
    /** \brief 2D polygon geometry shared by the environment model (sections, prism caps, block faces), the
        validators (convex pieces) and the mesh features (slices, section fits). Eigen only: nothing of OMPL, FCL
        or the scene. A ring is a closed polygon given by its vertices; the last joins the first. */
    namespace polygon
    {
        using Ring = std::vector<Eigen::Vector2d>;

        /** \brief The z component of the cross product of \a a and \a b (positive when \a b lies counter-clockwise
            of \a a). */
        inline double cross2(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return a.x() * b.y() - a.y() * b.x();
        }

        /** \brief cross2(a - o, b - o): twice the signed area of the triangle (o, a, b), positive when it turns
            counter-clockwise. */
        inline double turn(const Eigen::Vector2d &o, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return cross2(a - o, b - o);
        }

        /** \brief Signed area by the shoelace formula (positive when counter-clockwise). */
        double signedArea(const Ring &ring);

        /** \brief Area centroid, the shoelace sums taken about \a origin (a vertex of the ring keeps the rounding
            small far from the coordinate origin). A ring of (nearly) zero area gets the mean of its vertices. */
        Eigen::Vector2d areaCentroid(const Ring &ring, const Eigen::Vector2d &origin);

        /** \brief Even-odd point-in-polygon test (crossing number); a point on the boundary may go either way. */
        bool contains(const Ring &ring, const Eigen::Vector2d &p);

        /** \brief Distance from \a p to the segment [a, b] (to \a a when the segment is a point). */
        double segmentPointDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p);

        /** \brief Smallest distance from \a p to the ring's boundary (infinity for an empty ring). */
        double boundaryDistance(const Ring &ring, const Eigen::Vector2d &p);

        /** \brief True when the closed segments [a, b] and [c, d] share a point; orientations within \a eps of
            zero count as collinear. */
        bool segmentsMeet(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c,
                          const Eigen::Vector2d &d, double eps);

        /** \brief The first pair of edges (i, j) of a ring that cross or touch other than at their shared vertex,
            or (-1, -1) when the ring is simple. Edge i runs from vertex i to vertex i + 1. O(n^2). */
        std::pair<int, int> firstCrossing(const Ring &ring);

        /** \brief True when every corner of a counter-clockwise ring turns left by more than 1e-15 (no reflex
            and no straight corner). */
        bool strictlyConvex(const Ring &ring);
    }  // namespace polygon
}  // namespace ompl_semantic
