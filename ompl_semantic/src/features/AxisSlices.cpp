#include "ompl_semantic/features/detail/AxisSlices.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace ompl_semantic
{
    namespace features
    {
        namespace
        {
            /** Above this many vertex levels along an axis, the axis is cut into this many equal intervals. */
            constexpr std::size_t kMaxIntervals = 96;
        } // namespace

        namespace detail
        {

            AxisSlices sliceAlong(const TriangleMesh &mesh, const Eigen::Vector3d &axis, const FeatureTolerances &tol)
            {
                AxisSlices s;
                s.frame = frameFromAxis(axis);
                std::vector<double> z;
                z.reserve(mesh.vertices.size());
                for (const auto &v : mesh.vertices)
                    z.push_back(v.dot(s.frame.linear().col(2)));
                std::sort(z.begin(), z.end());
                std::vector<double> levels;
                for (double v : z)
                    if (levels.empty() || v - levels.back() > tol.absolute)
                        levels.push_back(v);
                s.zMin = z.front();
                s.zMax = z.back();
                if (levels.size() < 2)
                    return s;
                if (levels.size() - 1 > kMaxIntervals)
                {
                    levels.clear();
                    for (std::size_t i = 0; i <= kMaxIntervals; ++i)
                        levels.push_back(s.zMin + (s.zMax - s.zMin) * static_cast<double>(i) / kMaxIntervals);
                }
                const double weld = std::max(1e-9, 0.05 * tol.absolute);
                for (std::size_t i = 0; i + 1 < levels.size(); ++i)
                {
                    const double a = levels[i], b = levels[i + 1], w = b - a;
                    s.lo.push_back(a);
                    s.hi.push_back(b);
                    s.q1.push_back(sliceMesh(mesh, s.frame, a + 0.25 * w, weld));
                    s.mid.push_back(sliceMesh(mesh, s.frame, a + 0.5 * w, weld));
                    s.q3.push_back(sliceMesh(mesh, s.frame, a + 0.75 * w, weld));
                    if (s.mid.back().openChains > 0)
                        ++s.open;
                }
                return s;
            }

            double loopReach(const Loop2D &l)
            {
                const Eigen::Vector2d c = loopCentroid(l);
                double r = 0.0;
                for (const auto &v : l)
                    r = std::max(r, (v - c).norm());
                return r;
            }

            bool sameLoop(const Loop2D &a, const Loop2D &b, const FeatureTolerances &tol)
            {
                const double t = 4.0 * tol.length(std::max(loopReach(a), loopReach(b)));
                if ((loopCentroid(a) - loopCentroid(b)).norm() > t)
                    return false;
                return outlineDistance(a, b) <= t;
            }

            /* Index of a loop of s that matches \a l with the same outer flag, or -1. */
            int findLoop(const Slice &s, const Loop2D &l, bool outer, const FeatureTolerances &tol)
            {
                for (std::size_t i = 0; i < s.loops.size(); ++i)
                    if (s.outer[i] == outer && sameLoop(s.loops[i], l, tol))
                        return static_cast<int>(i);
                return -1;
            }

            char *fmt3(char *buf, std::size_t n, const Eigen::Vector3d &v, double scale)
            {
                std::snprintf(buf, n, "(%.4g, %.4g, %.4g)", v.x() * scale + 0.0, v.y() * scale + 0.0,
                              v.z() * scale + 0.0);
                return buf;
            }

            /* The innermost loop of s containing p: -1 if none. */
            int innermost(const Slice &s, const Eigen::Vector2d &p)
            {
                int best = -1;
                double area = std::numeric_limits<double>::infinity();
                for (std::size_t i = 0; i < s.loops.size(); ++i)
                {
                    const double a = std::abs(loopArea(s.loops[i]));
                    if (a < area && loopContains(s.loops[i], p))
                    {
                        area = a;
                        best = static_cast<int>(i);
                    }
                }
                return best;
            }
        } // namespace detail
    }     // namespace features
} // namespace ompl_semantic
