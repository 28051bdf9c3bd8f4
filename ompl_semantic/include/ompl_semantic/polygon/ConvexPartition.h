#pragma once

#include <vector>

#include "ompl_semantic/polygon/Polygon2D.h"

namespace ompl_semantic
{
    namespace polygon
    {
        /** \brief Splits a simple polygon (counter-clockwise, no repeated vertex) into convex polygons: an
            ear-clipping triangulation (exact, earClip(ring, 0)) whose diagonals are then removed while the merged
            polygon stays convex (Hertel and Mehlhorn: at most four times the optimal number of pieces).
            \throws std::invalid_argument if the polygon has fewer than 3 vertices, is clockwise or degenerate, or
            is not simple (no ear left). */
        std::vector<Ring> convexPartition(const Ring &ring);
    }  // namespace polygon
}  // namespace ompl_semantic
