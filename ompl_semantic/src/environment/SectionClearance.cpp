#include "ompl_semantic/environment/Section2D.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "ompl_semantic/polygon/Polygon2D.h"

namespace ompl_semantic
{
    namespace
    {
        /** Above this many (inner, outer) edge pairs the edge-parallel rolls are not added to the scan: each
            candidate costs one gap evaluation, itself O(n m), so the search grows as (n m)^2: a 64-gon in a
            cross hole is 768 pairs, a measured section of 200 edges in one of 200 would be 40,000 pairs and 1.6e9
            vertex-edge tests per search. The 7200-roll scan alone remains above the cap, which still finds every
            fit window wider than its step. */
        constexpr std::size_t kMaxEdgeParallelPairs = 20000;

        /** The smallest gap between the outlines of \a in placed inside \a outer (as given, no roll), negative when
            it does not lie inside: then minus the deepest reach of one outline across the other, or minus a
            tenth of a micrometre when only their edges cross. Exact for simple polygons, convex or not: two
            outlines that do not cross are nearest at a vertex of one of them. */
        double generalGap(const std::vector<Eigen::Vector2d> &in, const Section2D &inSection, const Section2D &outer)
        {
            double g = std::numeric_limits<double>::infinity();
            for (const auto &v : in)
                g = std::min(g, outer.signedDistance(v));
            for (const auto &v : outer.vertices)
                g = std::min(g, -inSection.signedDistance(v));
            if (g <= 0.0)
                return g;
            const std::size_t n = in.size(), m = outer.vertices.size();
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t j = 0; j < m; ++j)
                    if (polygon::segmentsMeet(in[i], in[(i + 1) % n], outer.vertices[j], outer.vertices[(j + 1) % m], 0.0))
                        return -1e-7;
            return g;
        }

        /** The middle of the bracket [lo, hi] around a maximum of \a f after golden-section search: until the bracket
            is narrower than \a tolerance or after \a iterations steps. */
        template <typename F>
        double goldenSectionMaximum(const F &f, double lo, double hi, double tolerance, int iterations)
        {
            const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
            for (int i = 0; i < iterations && hi - lo > tolerance; ++i)
            {
                const double m1 = hi - phi * (hi - lo), m2 = lo + phi * (hi - lo);
                if (f(m1) > f(m2))
                    hi = m2;
                else
                    lo = m1;
            }
            return 0.5 * (lo + hi);
        }

        double generalClearance(const Section2D &inner, const Section2D &outer, double period, double *bestAngle)
        {
            auto gap = [&](double angle) {
                const Section2D in = inner.rotated(angle);
                return generalGap(in.vertices, in, outer);
            };
            auto wrapAngle = [&](double a) {
                a = std::fmod(a, period);
                return a < 0.0 ? a + period : a;
            };
            // Candidates: a fine scan, and the rolls that make an edge of inner parallel to one of outer.
            const int steps = 7200;
            std::vector<double> candidates;
            for (int i = 0; i < steps; ++i)
                candidates.push_back(period * i / steps);
            auto edgeAngle = [](const std::vector<Eigen::Vector2d> &v, std::size_t i) {
                const Eigen::Vector2d e = v[(i + 1) % v.size()] - v[i];
                return std::atan2(e.y(), e.x());
            };
            if (inner.vertices.size() * outer.vertices.size() <= kMaxEdgeParallelPairs)
                for (std::size_t i = 0; i < inner.vertices.size(); ++i)
                    for (std::size_t j = 0; j < outer.vertices.size(); ++j)
                        candidates.push_back(wrapAngle(edgeAngle(outer.vertices, j) - edgeAngle(inner.vertices, i)));
            std::sort(candidates.begin(), candidates.end());
            std::vector<std::pair<double, double>> scored;  // (gap, angle)
            scored.reserve(candidates.size());
            for (double a : candidates)
                scored.emplace_back(gap(a), a);
            // Local maxima of the sampled gap (circular), best first.
            std::vector<std::pair<double, std::size_t>> maxima;
            const std::size_t c = scored.size();
            for (std::size_t k = 0; k < c; ++k)
            {
                const double prev = scored[(k + c - 1) % c].first, next = scored[(k + 1) % c].first;
                if (scored[k].first >= prev && scored[k].first >= next)
                    maxima.emplace_back(scored[k].first, k);
            }
            std::sort(maxima.begin(), maxima.end(), [](const auto &x, const auto &y) { return x.first > y.first; });
            double best = -std::numeric_limits<double>::infinity(), angle = 0.0;
            for (const auto &s : scored)
                if (s.first > best)
                {
                    best = s.first;
                    angle = s.second;
                }
            for (std::size_t r = 0; r < std::min<std::size_t>(16, maxima.size()); ++r)
            {
                const std::size_t k = maxima[r].second;
                double lo = scored[(k + c - 1) % c].second, hi = scored[(k + 1) % c].second;
                if (k == 0)
                    lo -= period;
                if (k + 1 == c)
                    hi += period;
                const double refined = goldenSectionMaximum(gap, lo, hi, 1e-9, 200);
                const double g = gap(refined);
                if (g > best)
                {
                    best = g;
                    angle = wrapAngle(refined);
                }
            }
            if (bestAngle)
                *bestAngle = angle;
            return best;
        }
    }  // namespace

    double sectionGap(const Section2D &inner, const Section2D &outer)
    {
        return generalGap(inner.vertices, inner, outer);
    }

    double sectionClearance(const Section2D &inner, const Section2D &outer, double *bestAngle)
    {
        if (!inner.convex || !outer.convex)
        {
            const int order = inner.symmetryOrder();
            return generalClearance(inner, outer, order == 0 ? 2.0 * M_PI : 2.0 * M_PI / order, bestAngle);
        }
        auto gap = [&](double angle) {
            const Section2D in = inner.rotated(angle);
            double g = std::numeric_limits<double>::infinity();
            for (const auto &v : in.vertices)
                g = std::min(g, outer.signedDistance(v));
            if (g <= 0.0)
                return g;
            for (const auto &v : outer.vertices)
                g = std::min(g, -in.signedDistance(v));
            return g;
        };
        const int order = inner.symmetryOrder();
        const double period = order == 0 ? 2.0 * M_PI / std::max(3, inner.sides) : 2.0 * M_PI / order;
        const int steps = 360;
        double best = -std::numeric_limits<double>::infinity(), angle = 0.0;
        for (int i = 0; i < steps; ++i)
        {
            const double a = period * i / steps;
            const double g = gap(a);
            if (g > best)
            {
                best = g;
                angle = a;
            }
        }
        // Refine around the best sample by golden-section search.
        const double refined = goldenSectionMaximum(gap, angle - period / steps, angle + period / steps, 0.0, 40);
        const double refinedGap = gap(refined);
        if (refinedGap > best)
        {
            best = refinedGap;
            angle = refined;
        }
        if (bestAngle)
            *bestAngle = angle;
        return best;
    }
}  // namespace ompl_semantic
