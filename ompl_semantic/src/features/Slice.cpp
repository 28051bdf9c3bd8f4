#include "ompl_semantic/features/Slice.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>

namespace ompl_semantic
{
    namespace features
    {
        namespace
        {
            /** Joins points closer than the tolerance into one node (a hash grid, neighbouring cells checked). */
            class PointWelder
            {
            public:
                explicit PointWelder(double tolerance) : tol_(tolerance), cell_(std::max(2.0 * tolerance, 1e-15))
                {
                }
                int id(const Eigen::Vector2d &p)
                {
                    // Clamped in double first: a far point must not overflow the integer key.
                    constexpr double limit = 4503599627370496.0;  // 2^52
                    const long long kx = static_cast<long long>(std::clamp(std::floor(p.x() / cell_), -limit, limit));
                    const long long ky = static_cast<long long>(std::clamp(std::floor(p.y() / cell_), -limit, limit));
                    for (long long dx = -1; dx <= 1; ++dx)
                        for (long long dy = -1; dy <= 1; ++dy)
                        {
                            auto it = grid_.find({kx + dx, ky + dy});
                            if (it == grid_.end())
                                continue;
                            for (int j : it->second)
                                if ((points[j] - p).norm() <= tol_)
                                    return j;
                        }
                    points.push_back(p);
                    grid_[{kx, ky}].push_back(static_cast<int>(points.size()) - 1);
                    return static_cast<int>(points.size()) - 1;
                }
                std::vector<Eigen::Vector2d> points;

            private:
                double tol_, cell_;
                std::map<std::pair<long long, long long>, std::vector<int>> grid_;
            };
        }  // namespace

        Loop2D simplifyLoop(const Loop2D &loop, double tolerance)
        {
            Loop2D out = loop;
            bool changed = true;
            while (changed && out.size() > 3)
            {
                changed = false;
                Loop2D next;
                next.reserve(out.size());
                const std::size_t n = out.size();
                std::vector<bool> drop(n, false);
                for (std::size_t i = 0; i < n; ++i)
                {
                    const std::size_t prev = (i + n - 1) % n, nxt = (i + 1) % n;
                    if (drop[prev])
                        continue;  // never drop two neighbours in one pass
                    if ((out[i] - out[prev]).norm() <= tolerance ||
                        polygon::segmentPointDistance(out[prev], out[nxt], out[i]) <= tolerance)
                        drop[i] = true;
                }
                // the first and the last may both be dropped: keep the first then
                if (n > 1 && drop[0] && drop[n - 1])
                    drop[0] = false;
                for (std::size_t i = 0; i < n; ++i)
                    if (!drop[i])
                        next.push_back(out[i]);
                    else
                        changed = true;
                if (next.size() < 3)
                    break;
                out.swap(next);
            }
            return out;
        }

        Eigen::Vector2d interiorPoint(const Loop2D &loop)
        {
            const Eigen::Vector2d c = loopCentroid(loop);
            if (loopContains(loop, c) && distanceToLoop(loop, c) > 0.0)
                return c;
            // The widest interval inside the loop on the horizontal line through the centroid (and a few others).
            Eigen::AlignedBox2d box;
            for (const auto &v : loop)
                box.extend(v);
            Eigen::Vector2d best = c;
            double bestWidth = -1.0;
            for (int k = 1; k < 16; ++k)
            {
                const double y = box.min().y() + box.sizes().y() * (k / 16.0 + 1e-7);
                std::vector<double> xs;
                for (std::size_t i = 0; i < loop.size(); ++i)
                {
                    const Eigen::Vector2d &a = loop[i], &b = loop[(i + 1) % loop.size()];
                    if ((a.y() > y) != (b.y() > y))
                        xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
                }
                std::sort(xs.begin(), xs.end());
                for (std::size_t i = 0; i + 1 < xs.size(); i += 2)
                    if (xs[i + 1] - xs[i] > bestWidth)
                    {
                        bestWidth = xs[i + 1] - xs[i];
                        best = {0.5 * (xs[i] + xs[i + 1]), y};
                    }
            }
            return best;
        }

        bool Slice::inMaterial(const Eigen::Vector2d &p) const
        {
            bool in = false;
            for (const auto &l : loops)
                if (loopContains(l, p))
                    in = !in;
            return in;
        }

        double Slice::distanceToBoundary(const Eigen::Vector2d &p) const
        {
            double d = std::numeric_limits<double>::infinity();
            for (const auto &l : loops)
                d = std::min(d, distanceToLoop(l, p));
            return d;
        }

        Eigen::Isometry3d frameFromAxis(const Eigen::Vector3d &axis, const Eigen::Vector3d &origin)
        {
            const Eigen::Vector3d z = axis.normalized();
            Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z.x() * z;
            if (x.norm() < 0.5)
                x = Eigen::Vector3d::UnitY() - z.y() * z;
            x.normalize();
            Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
            f.linear().col(0) = x;
            f.linear().col(1) = z.cross(x);
            f.linear().col(2) = z;
            f.translation() = origin;
            return f;
        }

        namespace
        {
            /** A slice's segments as chains of welded points: closed ones (loops) and open ones. */
            struct Chains
            {
                std::vector<std::vector<int>> closed, open;
            };

            /** The segments where the triangles cross the plane z = height of \a frame, their ends welded into
                points; each segment once (duplicated faces give one), as (smaller, larger) point ids. */
            std::vector<std::pair<int, int>> sectionSegments(const TriangleMesh &mesh, const Eigen::Isometry3d &frame,
                                                             double height, PointWelder &welder)
            {
                const Eigen::Isometry3d inv = frame.inverse();
                std::vector<Eigen::Vector3d> q(mesh.vertices.size());
                for (std::size_t i = 0; i < q.size(); ++i)
                    q[i] = inv * mesh.vertices[i];
                std::set<std::pair<int, int>> edges;
                for (const auto &t : mesh.triangles)
                {
                    double d[3];
                    bool above[3];
                    for (int k = 0; k < 3; ++k)
                    {
                        d[k] = q[t[k]].z() - height;
                        above[k] = d[k] >= 0.0;
                    }
                    if (above[0] == above[1] && above[1] == above[2])
                        continue;
                    Eigen::Vector2d pts[2];
                    int n = 0;
                    for (int k = 0; k < 3 && n < 2; ++k)
                    {
                        const int a = k, b = (k + 1) % 3;
                        if (above[a] == above[b])
                            continue;
                        const double s = d[a] / (d[a] - d[b]);
                        const Eigen::Vector3d p = q[t[a]] + s * (q[t[b]] - q[t[a]]);
                        pts[n++] = p.head<2>();
                    }
                    if (n != 2)
                        continue;
                    const int i = welder.id(pts[0]), j = welder.id(pts[1]);
                    if (i == j)
                        continue;
                    edges.insert({std::min(i, j), std::max(i, j)});
                }
                return {edges.begin(), edges.end()};
            }

            /** Walks the segments into chains: first from the points of odd degree (the ends of open chains),
                then from every point with a segment left (loops). */
            Chains chainSegments(std::size_t points, const std::vector<std::pair<int, int>> &E)
            {
                std::vector<std::vector<int>> adj(points);
                for (std::size_t e = 0; e < E.size(); ++e)
                {
                    adj[E[e].first].push_back(static_cast<int>(e));
                    adj[E[e].second].push_back(static_cast<int>(e));
                }
                std::vector<bool> used(E.size(), false);
                Chains chains;
                auto walk = [&](int start) {
                    std::vector<int> chain{start};
                    int cur = start;
                    while (true)
                    {
                        int next = -1;
                        for (int e : adj[cur])
                            if (!used[e])
                            {
                                used[e] = true;
                                next = E[e].first == cur ? E[e].second : E[e].first;
                                break;
                            }
                        if (next < 0)
                            break;
                        chain.push_back(next);
                        cur = next;
                        if (cur == start)
                            break;
                    }
                    if (chain.size() > 2 && chain.back() == start)
                    {
                        chain.pop_back();
                        chains.closed.push_back(chain);
                    }
                    else if (chain.size() > 1)
                        chains.open.push_back(chain);
                };
                auto unused = [&](std::size_t v) {
                    return std::any_of(adj[v].begin(), adj[v].end(), [&](int e) { return !used[e]; });
                };
                for (std::size_t v = 0; v < points; ++v)
                    if (adj[v].size() % 2 == 1)
                        while (unused(v))
                            walk(static_cast<int>(v));
                for (std::size_t v = 0; v < points; ++v)
                    while (unused(v))
                        walk(static_cast<int>(v));
                return chains;
            }

            /** Closes small gaps of open meshes: an open chain whose ends are within \a gap becomes a loop, else its
                end is joined to the nearest free end of another open chain within \a gap; until nothing changes. */
            void closeSmallGaps(Chains &chains, const std::vector<Eigen::Vector2d> &P, double gap)
            {
                auto &open = chains.open;
                bool merged = true;
                while (merged && !open.empty())
                {
                    merged = false;
                    for (std::size_t i = 0; i < open.size() && !merged; ++i)
                    {
                        const Eigen::Vector2d end = P[open[i].back()];
                        if ((P[open[i].front()] - end).norm() <= gap && open[i].size() > 2)
                        {
                            chains.closed.push_back(open[i]);
                            open.erase(open.begin() + static_cast<long>(i));
                            merged = true;
                            break;
                        }
                        double best = gap;
                        std::size_t bj = open.size();
                        bool reversed = false;
                        for (std::size_t j = 0; j < open.size(); ++j)
                        {
                            if (j == i)
                                continue;
                            const double df = (P[open[j].front()] - end).norm(), db = (P[open[j].back()] - end).norm();
                            if (df <= best)
                            {
                                best = df;
                                bj = j;
                                reversed = false;
                            }
                            if (db <= best)
                            {
                                best = db;
                                bj = j;
                                reversed = true;
                            }
                        }
                        if (bj < open.size())
                        {
                            std::vector<int> other = open[bj];
                            if (reversed)
                                std::reverse(other.begin(), other.end());
                            open[i].insert(open[i].end(), other.begin(), other.end());
                            open.erase(open.begin() + static_cast<long>(bj));
                            merged = true;
                        }
                    }
                }
            }

            /** Marks each loop outer when it lies inside an even number of larger loops, and orients it
                counter-clockwise when outer, clockwise when a cavity. */
            void orientByNesting(Slice &out)
            {
                out.outer.assign(out.loops.size(), true);
                for (std::size_t i = 0; i < out.loops.size(); ++i)
                {
                    const Eigen::Vector2d p = interiorPoint(out.loops[i]);
                    int depth = 0;
                    for (std::size_t j = 0; j < out.loops.size(); ++j)
                        if (j != i && std::abs(loopArea(out.loops[j])) > std::abs(loopArea(out.loops[i])) &&
                            loopContains(out.loops[j], p))
                            ++depth;
                    out.outer[i] = depth % 2 == 0;
                    const bool ccw = loopArea(out.loops[i]) > 0.0;
                    if (ccw != out.outer[i])
                        std::reverse(out.loops[i].begin(), out.loops[i].end());
                }
            }
        }  // namespace

        Slice sliceMesh(const TriangleMesh &mesh, const Eigen::Isometry3d &frame, double height, double tolerance)
        {
            PointWelder welder(tolerance);
            const std::vector<std::pair<int, int>> segments = sectionSegments(mesh, frame, height, welder);
            const std::vector<Eigen::Vector2d> &P = welder.points;
            Chains chains = chainSegments(P.size(), segments);
            closeSmallGaps(chains, P, 100.0 * tolerance);
            Slice out;
            out.openChains = chains.open.size();
            for (const auto &c : chains.closed)
            {
                Loop2D l;
                for (int v : c)
                    l.push_back(P[v]);
                l = simplifyLoop(l, tolerance);
                if (l.size() >= 3 && std::abs(loopArea(l)) > tolerance * tolerance)
                    out.loops.push_back(l);
            }
            orientByNesting(out);
            return out;
        }
    }  // namespace features
}  // namespace ompl_semantic
