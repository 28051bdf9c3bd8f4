// The fit of a non-convex peg section in its hole over roll and translation (issue 23): a U peg whose area centroid
// lies 150 um from its hole's was given the gap of the centred pose, 0.25 of its 0.40 mm.
#include <algorithm>
#include <array>
#include <cmath>

#include "ompl_semantic/environment/Section2D.h"

namespace ompl_semantic
{
    namespace
    {
        /** The gap of \a inner turned by \a angle and shifted by \a offset in \a outer. */
        double placedGap(const Section2D &inner, const Section2D &outer, double angle, const Eigen::Vector2d &offset)
        {
            Section2D in = inner.rotated(angle);
            for (auto &v : in.vertices)
                v += offset;
            return sectionGap(in, outer);
        }

        /** Compass search of the offset at a fixed roll, from \a offset; improves \a best in place. */
        void searchOffset(const Section2D &inner, const Section2D &outer, double angle, Eigen::Vector2d &offset,
                          double &best)
        {
            static const std::array<Eigen::Vector2d, 8> directions = {
                Eigen::Vector2d(1, 0),  Eigen::Vector2d(-1, 0), Eigen::Vector2d(0, 1),  Eigen::Vector2d(0, -1),
                Eigen::Vector2d(1, 1).normalized(), Eigen::Vector2d(-1, 1).normalized(),
                Eigen::Vector2d(1, -1).normalized(), Eigen::Vector2d(-1, -1).normalized()};
            // The gap changes at most as fast as the offset: a step of a quarter of the outline's size covers any
            // misplacement of the centroids, and the search halves it down to 1 nm.
            double step = std::max(0.5 * std::abs(best), 1e-3 * outer.circumradius());
            for (int guard = 0; step > 1e-9 && guard < 4000; ++guard)
            {
                bool moved = false;
                for (const auto &d : directions)
                {
                    const Eigen::Vector2d candidate = offset + step * d;
                    const double g = placedGap(inner, outer, angle, candidate);
                    if (g > best + 1e-13)
                    {
                        best = g;
                        offset = candidate;
                        moved = true;
                        break;
                    }
                }
                if (!moved)
                    step *= 0.5;
            }
        }

        /** Golden-section refinement of the roll within +-\a half of \a angle at a fixed offset. */
        double refineRoll(const Section2D &inner, const Section2D &outer, double angle, double half,
                          const Eigen::Vector2d &offset)
        {
            const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
            double lo = angle - half, hi = angle + half;
            for (int i = 0; i < 100 && hi - lo > 1e-10; ++i)
            {
                const double m1 = hi - phi * (hi - lo), m2 = lo + phi * (hi - lo);
                if (placedGap(inner, outer, m1, offset) > placedGap(inner, outer, m2, offset))
                    hi = m2;
                else
                    lo = m1;
            }
            return 0.5 * (lo + hi);
        }
    }  // namespace

    double sectionFitWithOffset(const Section2D &inner, const Section2D &outer, double *bestAngle,
                                Eigen::Vector2d *bestOffset)
    {
        double angle = 0.0;
        double best = sectionClearance(inner, outer, &angle);
        Eigen::Vector2d offset = Eigen::Vector2d::Zero();
        if (inner.convex && outer.convex)
        {
            if (bestAngle)
                *bestAngle = angle;
            if (bestOffset)
                *bestOffset = offset;
            return best;
        }
        // Alternate: the offset at the roll, then the roll at the offset, within a degree.
        for (int round = 0; round < 4; ++round)
        {
            const double before = best;
            searchOffset(inner, outer, angle, offset, best);
            const double a = refineRoll(inner, outer, angle, M_PI / 180.0, offset);
            const double g = placedGap(inner, outer, a, offset);
            if (g > best)
            {
                best = g;
                angle = a;
            }
            if (best - before < 1e-10)
                break;
        }
        if (bestAngle)
            *bestAngle = angle;
        if (bestOffset)
            *bestOffset = offset;
        return best;
    }
}  // namespace ompl_semantic
