#include "ompl_semantic/environment/Mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace ompl_semantic
{
    namespace
    {
        /** The welding grid's cell of coordinate \a x. Clamped to +-2^52 cells (and NaN to cell 0), so that a
            far or broken vertex never overflows the integer key; such vertices share a cell and are still
            compared by their distance. */
        long long gridKey(double x, double cell)
        {
            constexpr double limit = 4503599627370496.0;  // 2^52
            const double k = std::floor(x / cell);
            if (!(k == k))
                return 0;
            return static_cast<long long>(std::clamp(k, -limit, limit));
        }
    }  // namespace

    double TriangleMesh::volume() const
    {
        double v = 0.0;
        for (const auto &t : triangles)
            v += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]]));
        return v / 6.0;
    }

    bool TriangleMesh::isWatertight() const
    {
        std::map<std::pair<int, int>, int> directed;
        for (const auto &t : triangles)
            for (int k = 0; k < 3; ++k)
                ++directed[{t[k], t[(k + 1) % 3]}];
        for (const auto &[edge, count] : directed)
        {
            if (count != 1)
                return false;
            auto rev = directed.find({edge.second, edge.first});
            if (rev == directed.end() || rev->second != 1)
                return false;
        }
        return !triangles.empty();
    }

    std::size_t TriangleMesh::degenerateTriangles(double minArea) const
    {
        std::size_t n = 0;
        for (const auto &t : triangles)
        {
            const double area =
                0.5 * (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]).norm();
            if (!(area >= minArea))
                ++n;
        }
        return n;
    }

    Eigen::AlignedBox3d TriangleMesh::bounds() const
    {
        Eigen::AlignedBox3d box;
        for (const auto &v : vertices)
            box.extend(v);
        return box;
    }

    double TriangleMesh::radius() const
    {
        double r = 0.0;
        for (const auto &v : vertices)
            r = std::max(r, v.norm());
        return r;
    }

    void TriangleMesh::append(const TriangleMesh &other)
    {
        const int offset = static_cast<int>(vertices.size());
        vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
        for (auto t : other.triangles)
            triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    }

    TriangleMesh TriangleMesh::transformed(const Eigen::Isometry3d &pose) const
    {
        TriangleMesh out = *this;
        for (auto &v : out.vertices)
            v = pose * v;
        return out;
    }

    void TriangleMesh::weld(double tolerance)
    {
        mergeVertices(tolerance);
        splitTJunctions(tolerance);
    }

    void TriangleMesh::mergeVertices(double tolerance)
    {
        // 1. Merge vertices closer than the tolerance (quantised hashing; neighbours checked).
        std::vector<int> remap(vertices.size());
        std::vector<Eigen::Vector3d> merged;
        std::map<std::array<long long, 3>, std::vector<int>> grid;
        const double cell = std::max(tolerance * 4.0, 1e-12);
        for (std::size_t i = 0; i < vertices.size(); ++i)
        {
            const Eigen::Vector3d &v = vertices[i];
            const std::array<long long, 3> key{gridKey(v.x(), cell), gridKey(v.y(), cell), gridKey(v.z(), cell)};
            int found = -1;
            for (long long dx = -1; dx <= 1 && found < 0; ++dx)
                for (long long dy = -1; dy <= 1 && found < 0; ++dy)
                    for (long long dz = -1; dz <= 1 && found < 0; ++dz)
                    {
                        auto it = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
                        if (it == grid.end())
                            continue;
                        for (int j : it->second)
                            if ((merged[j] - v).norm() <= tolerance)
                            {
                                found = j;
                                break;
                            }
                    }
            if (found < 0)
            {
                found = static_cast<int>(merged.size());
                merged.push_back(v);
                grid[key].push_back(found);
            }
            remap[i] = found;
        }
        vertices = merged;
        std::vector<std::array<int, 3>> tris;
        for (auto t : triangles)
        {
            std::array<int, 3> r{remap[t[0]], remap[t[1]], remap[t[2]]};
            if (r[0] != r[1] && r[1] != r[2] && r[0] != r[2])
                tris.push_back(r);
        }
        triangles = tris;
    }

    namespace
    {
        /** The vertices of a mesh bucketed on a uniform grid over their bounds, about one per cell, for the
            vertices near a segment: what a T-junction split looks at, without scanning every vertex per edge. */
        class VertexGrid
        {
        public:
            VertexGrid(const std::vector<Eigen::Vector3d> &vertices) : vertices_(vertices)
            {
                for (const auto &v : vertices)
                    bounds_.extend(v);
                if (vertices.empty())
                    return;
                const Eigen::Vector3d size = bounds_.sizes();
                const double largest = std::max(size.maxCoeff(), 1e-12);
                // Cells of equal sides, about one vertex per cell for a mesh that fills its box; flat meshes
                // (a board) get as many cells in their plane.
                double volume = 1.0;
                for (int a = 0; a < 3; ++a)
                    volume *= std::max(size[a], 1e-3 * largest);
                cell_ = std::max(std::cbrt(volume / static_cast<double>(vertices.size())), 1e-12);
                std::size_t total = 1;
                for (int a = 0; a < 3; ++a)
                {
                    dims_[a] = static_cast<long>(std::clamp(std::ceil(size[a] / cell_), 1.0, 1024.0));
                    total *= static_cast<std::size_t>(dims_[a]);
                }
                std::vector<std::size_t> cellOf(vertices.size());
                start_.assign(total + 1, 0);
                for (std::size_t i = 0; i < vertices.size(); ++i)
                {
                    std::array<long, 3> k = key(vertices[i]);
                    cellOf[i] = index(k);
                    ++start_[cellOf[i] + 1];
                }
                for (std::size_t c = 0; c < total; ++c)
                    start_[c + 1] += start_[c];
                items_.resize(vertices.size());
                std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
                for (std::size_t i = 0; i < vertices.size(); ++i)
                    items_[fill[cellOf[i]]++] = static_cast<int>(i);
            }

            /** Calls \a f(v) for every vertex v in the box [lo - margin, hi + margin] (and a few around it). */
            template <typename F>
            void forEachNear(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double margin, F &&f) const
            {
                if (items_.empty())
                    return;
                const Eigen::Vector3d lo = a.cwiseMin(b).array() - margin, hi = a.cwiseMax(b).array() + margin;
                const std::array<long, 3> k0 = key(lo), k1 = key(hi);
                for (long x = k0[0]; x <= k1[0]; ++x)
                    for (long y = k0[1]; y <= k1[1]; ++y)
                        for (long z = k0[2]; z <= k1[2]; ++z)
                        {
                            const std::size_t c = index({x, y, z});
                            for (std::size_t i = start_[c]; i < start_[c + 1]; ++i)
                                f(items_[i]);
                        }
            }

        private:
            std::array<long, 3> key(const Eigen::Vector3d &p) const
            {
                std::array<long, 3> k{};
                for (int a = 0; a < 3; ++a)
                {
                    // Clamped: a query box that reaches beyond the bounds sees the border cells, which hold
                    // every vertex out there (none).
                    const double t = std::floor((p[a] - bounds_.min()[a]) / cell_);
                    k[a] = static_cast<long>(std::clamp(t, 0.0, static_cast<double>(dims_[a] - 1)));
                }
                return k;
            }
            std::size_t index(const std::array<long, 3> &k) const
            {
                return static_cast<std::size_t>((k[0] * dims_[1] + k[1]) * dims_[2] + k[2]);
            }
            const std::vector<Eigen::Vector3d> &vertices_;
            Eigen::AlignedBox3d bounds_;
            double cell_ = 1.0;
            std::array<long, 3> dims_{1, 1, 1};
            std::vector<std::size_t> start_;
            std::vector<int> items_;
        };
    }  // namespace

    void TriangleMesh::splitTJunctions(double tolerance)
    {
        // Split edges at vertices lying on them, until none is left. A vertex within the tolerance of an edge
        // lies in the edge's bounding box grown by the tolerance: the grid gives those, a superset, and the
        // test below decides as it would for every vertex (and the split order does not depend on the order
        // in which they are found, they are sorted along the edge).
        const VertexGrid grid(vertices);
        const double margin = tolerance * (1.0 + 1e-6) + 1e-12;
        bool changed = true;
        std::vector<std::pair<double, int>> on;
        while (changed)
        {
            changed = false;
            std::vector<std::array<int, 3>> next;
            next.reserve(triangles.size());
            for (const auto &t : triangles)
            {
                bool split = false;
                for (int k = 0; k < 3 && !split; ++k)
                {
                    const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
                    const Eigen::Vector3d &pa = vertices[a], &pb = vertices[b];
                    const Eigen::Vector3d ab = pb - pa;
                    const double len2 = ab.squaredNorm();
                    on.clear();
                    grid.forEachNear(pa, pb, margin, [&](int v) {
                        if (v == a || v == b || v == c)
                            return;
                        const Eigen::Vector3d ap = vertices[v] - pa;
                        const double s = ap.dot(ab) / len2;
                        if (s <= 1e-9 || s >= 1.0 - 1e-9)
                            return;
                        if ((ap - s * ab).norm() <= tolerance)
                            on.emplace_back(s, v);
                    });
                    if (on.empty())
                        continue;
                    std::sort(on.begin(), on.end());
                    int prev = a;
                    for (const auto &p : on)
                    {
                        next.push_back({prev, p.second, c});
                        prev = p.second;
                    }
                    next.push_back({prev, b, c});
                    split = true;
                }
                if (split)
                    changed = true;
                else
                    next.push_back(t);
            }
            triangles.swap(next);
        }
    }
}  // namespace ompl_semantic
