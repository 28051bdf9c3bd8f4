#pragma once

#include <array>
#include <vector>

#include "ompl_semantic/polygon/Polygon2D.h"

namespace ompl_semantic
{
    namespace polygon
    {
        /** \brief Ear-clipping triangulation of a simple counter-clockwise ring: triangles as indices into \a ring,
            counter-clockwise, in the order they are clipped. An ear is a corner that turns left by more than eps
            and whose triangle holds no other remaining vertex (a vertex within eps of its sides counts as
            inside), where eps = \a tolerance x (the squared lengths of the corner's two edges): 0 for exact
            arithmetic; the prism caps take 1e-12, so that a straight corner (rounding noise of the centring) is
            no ear and a vertex on an ear's diagonal blocks it. O(n^3) in the worst case.
            \return the n - 2 triangles, or nothing when no ear is left (the ring is not simple, or clockwise). */
        std::vector<std::array<int, 3>> earClip(const Ring &ring, double tolerance);
    }  // namespace polygon
}  // namespace ompl_semantic
