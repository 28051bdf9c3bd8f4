#include "ompl_semantic/environment/Mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <sys/stat.h>
#include <unordered_map>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "ompl_semantic/environment/InputError.h"

namespace ompl_semantic
{
    namespace
    {
        // Below this, generated solids are smaller than the welding tolerance can resolve.
        constexpr double kMinFeature = 1e-6;
    }

    // ----------------------------------------------------------------------------------------------
    // TriangleMesh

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
            std::array<long long, 3> key{static_cast<long long>(std::floor(v.x() / cell)),
                                         static_cast<long long>(std::floor(v.y() / cell)),
                                         static_cast<long long>(std::floor(v.z() / cell))};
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
                    dims_[a] = std::clamp(static_cast<long>(std::ceil(size[a] / cell_)), 1L, 1024L);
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

    // ----------------------------------------------------------------------------------------------
    // Section2D

    namespace
    {
        double cross2(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return a.x() * b.y() - a.y() * b.x();
        }
    }  // namespace

    Section2D Section2D::circle(double radius, int segments)
    {
        if (!(radius >= kMinFeature) || segments < 3)
            throw std::invalid_argument("a circle needs a radius of at least 1e-6 m and at least 3 segments");
        Section2D s;
        s.kind = Kind::Circle;
        s.sides = segments;
        for (int i = 0; i < segments; ++i)
        {
            const double a = 2.0 * M_PI * i / segments;
            s.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a));
        }
        return s;
    }

    Section2D Section2D::regular(int sides, double circumradius, double rotation)
    {
        if (sides < 3 || !(circumradius >= kMinFeature))
            throw std::invalid_argument("a regular polygon needs at least 3 sides and a circumradius of at least 1e-6 m");
        Section2D s;
        s.kind = Kind::Regular;
        s.sides = sides;
        for (int i = 0; i < sides; ++i)
        {
            const double a = rotation + 2.0 * M_PI * i / sides;
            s.vertices.emplace_back(circumradius * std::cos(a), circumradius * std::sin(a));
        }
        return s;
    }

    Section2D Section2D::rectangle(double width, double height)
    {
        if (!(width >= kMinFeature) || !(height >= kMinFeature))
            throw std::invalid_argument("a rectangle needs a width and height of at least 1e-6 m");
        Section2D s;
        s.kind = Kind::Rectangle;
        s.sides = 4;
        s.vertices = {{width / 2, -height / 2}, {width / 2, height / 2}, {-width / 2, height / 2}, {-width / 2, -height / 2}};
        return s;
    }

    namespace
    {
        /** Orientation of c about the line a->b, 0 within a tolerance relative to the segment lengths. */
        int orient(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c, double eps)
        {
            const double v = cross2(b - a, c - a);
            return v > eps ? 1 : (v < -eps ? -1 : 0);
        }

        bool onSegment(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p)
        {
            return p.x() >= std::min(a.x(), b.x()) - 1e-15 && p.x() <= std::max(a.x(), b.x()) + 1e-15 &&
                   p.y() >= std::min(a.y(), b.y()) - 1e-15 && p.y() <= std::max(a.y(), b.y()) + 1e-15;
        }

        /** True when the closed segments ab and cd share a point. */
        bool segmentsMeet(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c,
                          const Eigen::Vector2d &d, double eps)
        {
            const int o1 = orient(a, b, c, eps), o2 = orient(a, b, d, eps), o3 = orient(c, d, a, eps),
                      o4 = orient(c, d, b, eps);
            if (o1 * o2 < 0 && o3 * o4 < 0)
                return true;
            return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
                   (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
        }

        /** The first pair of edges (i, j) of a closed polygon that cross or touch other than at their shared
            vertex, or (-1, -1). Edge i runs from vertex i to vertex i + 1. O(n^2). */
        std::pair<int, int> firstCrossing(const std::vector<Eigen::Vector2d> &v)
        {
            const int n = static_cast<int>(v.size());
            double scale = 0.0;
            for (const auto &p : v)
                scale = std::max(scale, p.cwiseAbs().maxCoeff());
            const double eps = 1e-12 * std::max(scale * scale, 1e-300);
            for (int i = 0; i < n; ++i)
            {
                const Eigen::Vector2d &a = v[i], &b = v[(i + 1) % n];
                for (int j = i + 1; j < n; ++j)
                {
                    const Eigen::Vector2d &c = v[j], &d = v[(j + 1) % n];
                    const bool next = j == i + 1, prev = i == 0 && j == n - 1;
                    if (next || prev)
                    {
                        // Neighbours share a vertex; they meet elsewhere only when they fold back on each other.
                        const Eigen::Vector2d shared = next ? b : a;
                        const Eigen::Vector2d e1 = (next ? a : b) - shared, e2 = (next ? d : c) - shared;
                        if (std::abs(cross2(e1, e2)) <= eps && e1.dot(e2) > 0.0)
                            return {i, j};
                        continue;
                    }
                    if (segmentsMeet(a, b, c, d, eps))
                        return {i, j};
                }
            }
            return {-1, -1};
        }

        bool strictlyConvex(const std::vector<Eigen::Vector2d> &v)
        {
            const std::size_t n = v.size();
            for (std::size_t i = 0; i < n; ++i)
                if (cross2(v[(i + 1) % n] - v[i], v[(i + 2) % n] - v[(i + 1) % n]) <= 1e-15)
                    return false;
            return true;
        }

        /** Even-odd point-in-polygon test (crossing number). */
        bool insidePolygon(const std::vector<Eigen::Vector2d> &v, const Eigen::Vector2d &p)
        {
            bool in = false;
            const std::size_t n = v.size();
            for (std::size_t i = 0, j = n - 1; i < n; j = i++)
            {
                const Eigen::Vector2d &a = v[i], &b = v[j];
                if ((a.y() > p.y()) != (b.y() > p.y()) &&
                    p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
                    in = !in;
            }
            return in;
        }
    }  // namespace

    Section2D Section2D::polygon(std::vector<Eigen::Vector2d> vertices)
    {
        if (vertices.size() < 3)
            throw std::invalid_argument("a polygon needs at least 3 vertices");
        for (std::size_t i = 0; i < vertices.size(); ++i)
            if (!vertices[i].allFinite())
                throw std::invalid_argument("polygon vertex " + std::to_string(i + 1) + " is not finite");
        const auto [e1, e2] = firstCrossing(vertices);
        if (e1 >= 0)
        {
            const int n = static_cast<int>(vertices.size());
            throw std::invalid_argument("the polygon is not simple: its edge from vertex " + std::to_string(e1 + 1) +
                                        " to vertex " + std::to_string((e1 + 1) % n + 1) + " and its edge from vertex " +
                                        std::to_string(e2 + 1) + " to vertex " + std::to_string((e2 + 1) % n + 1) +
                                        " cross or touch (a section must be a simple polygon, convex or not)");
        }
        double area2 = 0.0;
        for (std::size_t i = 0; i < vertices.size(); ++i)
            area2 += cross2(vertices[i], vertices[(i + 1) % vertices.size()]);
        if (std::abs(area2) < 1e-14)
            throw std::invalid_argument("the polygon has zero area");
        if (area2 < 0)
            std::reverse(vertices.begin(), vertices.end());
        const std::size_t n = vertices.size();
        // Centre on the area centroid, so that the prism axis passes through it.
        Eigen::Vector2d c(0, 0);
        double a = 0.0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const double w = cross2(vertices[i], vertices[(i + 1) % n]);
            c += (vertices[i] + vertices[(i + 1) % n]) * w;
            a += w;
        }
        c /= 3.0 * a;
        Section2D s;
        s.kind = Kind::Polygon;
        s.sides = 1;
        for (auto &v : vertices)
            s.vertices.push_back(v - c);
        s.convex = strictlyConvex(s.vertices);
        return s;
    }

    std::string Section2D::shapeName() const
    {
        switch (kind)
        {
            case Kind::Circle:
                return "cylinder";
            case Kind::Rectangle:
                return "cuboid";
            case Kind::Regular:
                if (sides == 3)
                    return "triangular_prism";
                if (sides == 4)
                    return "cuboid";
                if (sides == 5)
                    return "pentagonal_prism";
                if (sides == 6)
                    return "hexagonal_prism";
                return "prism_" + std::to_string(sides);
            case Kind::Polygon:
                return "polygon_prism";
        }
        return "polygon_prism";
    }

    int Section2D::symmetryOrder() const
    {
        switch (kind)
        {
            case Kind::Circle:
                return 0;
            case Kind::Regular:
                return sides;
            case Kind::Rectangle:
            {
                const double w = vertices[0].x() * 2, h = vertices[1].y() * 2;
                return std::abs(w - h) < 1e-12 ? 4 : 2;
            }
            case Kind::Polygon:
                break;
        }
        // Measured: a rotation that maps the outline onto itself maps vertices onto vertices, so its order
        // divides the vertex count; the largest divisor that passes wins.
        const int n = static_cast<int>(vertices.size());
        const double tol = 1e-6 * circumradius();
        for (int k = n; k >= 2; --k)
        {
            if (n % k != 0)
                continue;
            const Eigen::Rotation2Dd r(2.0 * M_PI / k);
            bool same = true;
            for (std::size_t i = 0; i < vertices.size() && same; ++i)
            {
                const Eigen::Vector2d q = r * vertices[i];
                double d = std::numeric_limits<double>::infinity();
                for (std::size_t j = 0; j < vertices.size(); ++j)
                    d = std::min(d, segmentPointDistance(vertices[j], vertices[(j + 1) % vertices.size()], q));
                same = d <= tol;
            }
            if (same)
                return k;
        }
        return 1;
    }

    double Section2D::area() const
    {
        double a = 0.0;
        for (std::size_t i = 0; i < vertices.size(); ++i)
            a += cross2(vertices[i], vertices[(i + 1) % vertices.size()]);
        return a / 2.0;
    }

    double Section2D::minWidth() const
    {
        double best = std::numeric_limits<double>::infinity();
        const std::size_t n = vertices.size();
        if (!convex)
        {
            // The thinnest part: from each edge's midpoint along its inward normal to the first other edge.
            for (std::size_t i = 0; i < n; ++i)
            {
                const Eigen::Vector2d a = vertices[i], e = vertices[(i + 1) % n] - a;
                const double len = e.norm();
                if (len <= 0.0)
                    continue;
                const Eigen::Vector2d m = a + 0.5 * e, d = Eigen::Vector2d(-e.y(), e.x()) / len;
                for (std::size_t j = 0; j < n; ++j)
                {
                    if (j == i)
                        continue;
                    const Eigen::Vector2d c = vertices[j], f = vertices[(j + 1) % n] - c;
                    const double den = cross2(d, f);
                    if (std::abs(den) < 1e-300)
                        continue;
                    const double t = cross2(c - m, f) / den, u = cross2(c - m, d) / den;
                    if (t > 1e-12 * len && u >= 0.0 && u <= 1.0)
                        best = std::min(best, t);
                }
            }
            return best;
        }
        for (std::size_t i = 0; i < n; ++i)
        {
            const Eigen::Vector2d e = (vertices[(i + 1) % n] - vertices[i]).normalized();
            const Eigen::Vector2d normal(-e.y(), e.x());
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const auto &v : vertices)
            {
                lo = std::min(lo, v.dot(normal));
                hi = std::max(hi, v.dot(normal));
            }
            best = std::min(best, hi - lo);
        }
        return best;
    }

    double Section2D::circumradius() const
    {
        double r = 0.0;
        for (const auto &v : vertices)
            r = std::max(r, v.norm());
        return r;
    }

    double Section2D::signedDistance(const Eigen::Vector2d &p) const
    {
        const std::size_t n = vertices.size();
        if (!convex)
        {
            double d = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < n; ++i)
                d = std::min(d, segmentPointDistance(vertices[i], vertices[(i + 1) % n], p));
            return insidePolygon(vertices, p) ? d : -d;
        }
        bool inside = true;
        double inner = std::numeric_limits<double>::infinity();
        double outer = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < n; ++i)
        {
            const Eigen::Vector2d &a = vertices[i], &b = vertices[(i + 1) % n];
            const Eigen::Vector2d e = b - a;
            const double len = e.norm();
            const double side = cross2(e, p - a) / len;  // > 0: left of the edge, i.e. inside
            if (side <= 0.0)
                inside = false;
            inner = std::min(inner, side);
            const double t = std::clamp((p - a).dot(e) / (len * len), 0.0, 1.0);
            outer = std::min(outer, (a + t * e - p).norm());
        }
        return inside ? inner : -outer;
    }

    Section2D Section2D::rotated(double angle) const
    {
        Section2D s = *this;
        const Eigen::Rotation2Dd r(angle);
        for (auto &v : s.vertices)
            v = r * v;
        return s;
    }

    namespace
    {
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
                    if (segmentsMeet(in[i], in[(i + 1) % n], outer.vertices[j], outer.vertices[(j + 1) % m], 0.0))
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
            if (inner.vertices.size() * outer.vertices.size() <= 20000)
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

    double segmentPointDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p)
    {
        const Eigen::Vector2d e = b - a;
        const double len2 = e.squaredNorm();
        const double t = len2 > 0.0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
        return (a + t * e - p).norm();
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

    // ----------------------------------------------------------------------------------------------
    // Parametric solids

    namespace
    {
        int addVertex(TriangleMesh &m, const Eigen::Vector3d &v)
        {
            m.vertices.push_back(v);
            return static_cast<int>(m.vertices.size()) - 1;
        }

        /** Triangulates the face z = const of the rectangle [lo, hi] minus the given convex holes (each one
            separable from the others by an axis-parallel line); up = outward normal +z. */
        void rectangleWithHoles(TriangleMesh &m, Eigen::Vector2d lo, Eigen::Vector2d hi,
                                std::vector<std::vector<Eigen::Vector2d>> holes, double z, bool up)
        {
            auto tri = [&](const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c) {
                int ia = addVertex(m, {a.x(), a.y(), z});
                int ib = addVertex(m, {b.x(), b.y(), z});
                int ic = addVertex(m, {c.x(), c.y(), z});
                if (up)
                    m.triangles.push_back({ia, ib, ic});
                else
                    m.triangles.push_back({ia, ic, ib});
            };
            if (holes.empty())
            {
                tri(lo, {hi.x(), lo.y()}, hi);
                tri(lo, hi, {lo.x(), hi.y()});
                return;
            }
            if (holes.size() == 1)
            {
                const auto &poly = holes[0];
                Eigen::Vector2d c(0, 0);
                for (const auto &v : poly)
                    c += v;
                c /= static_cast<double>(poly.size());
                std::vector<double> angles;
                for (const auto &v : poly)
                    angles.push_back(std::atan2(v.y() - c.y(), v.x() - c.x()));
                for (const Eigen::Vector2d corner : {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())})
                    angles.push_back(std::atan2(corner.y() - c.y(), corner.x() - c.x()));
                std::sort(angles.begin(), angles.end());
                angles.erase(std::unique(angles.begin(), angles.end(), [](double a, double b) { return std::abs(a - b) < 1e-12; }),
                             angles.end());
                auto rayPolygon = [&](const Eigen::Vector2d &d) {
                    double best = std::numeric_limits<double>::infinity();
                    for (std::size_t i = 0; i < poly.size(); ++i)
                    {
                        const Eigen::Vector2d a = poly[i] - c, e = poly[(i + 1) % poly.size()] - poly[i];
                        const double den = cross2(d, e);
                        if (std::abs(den) < 1e-15)
                            continue;
                        const double t = cross2(a, e) / den, s = cross2(a, d) / den;
                        if (t > 0 && s >= -1e-12 && s <= 1 + 1e-12)
                            best = std::min(best, t);
                    }
                    return c + best * d;
                };
                auto rayBox = [&](const Eigen::Vector2d &d) {
                    double t = std::numeric_limits<double>::infinity();
                    if (d.x() > 1e-15)
                        t = std::min(t, (hi.x() - c.x()) / d.x());
                    if (d.x() < -1e-15)
                        t = std::min(t, (lo.x() - c.x()) / d.x());
                    if (d.y() > 1e-15)
                        t = std::min(t, (hi.y() - c.y()) / d.y());
                    if (d.y() < -1e-15)
                        t = std::min(t, (lo.y() - c.y()) / d.y());
                    Eigen::Vector2d p = c + t * d;
                    // snap onto the rectangle so that corners are exact
                    p.x() = std::clamp(p.x(), lo.x(), hi.x());
                    p.y() = std::clamp(p.y(), lo.y(), hi.y());
                    for (const Eigen::Vector2d corner : {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())})
                        if ((p - corner).norm() < 1e-12)
                            p = corner;
                    return p;
                };
                std::vector<Eigen::Vector2d> in, out;
                for (double a : angles)
                {
                    const Eigen::Vector2d d(std::cos(a), std::sin(a));
                    Eigen::Vector2d pin = rayPolygon(d);
                    for (const auto &v : poly)
                        if ((v - pin).norm() < 1e-12)
                            pin = v;
                    in.push_back(pin);
                    out.push_back(rayBox(d));
                }
                const std::size_t n = angles.size();
                for (std::size_t k = 0; k < n; ++k)
                {
                    const std::size_t j = (k + 1) % n;
                    if ((out[k] - out[j]).norm() > 1e-15)
                        tri(in[k], out[k], out[j]);
                    if ((in[k] - in[j]).norm() > 1e-15)
                        tri(in[k], out[j], in[j]);
                }
                return;
            }
            // Several holes: split along an axis-parallel line through a gap between them.
            for (int axis = 0; axis < 2; ++axis)
            {
                std::vector<std::pair<double, double>> spans;
                for (const auto &h : holes)
                {
                    double a = std::numeric_limits<double>::infinity(), b = -a;
                    for (const auto &v : h)
                    {
                        a = std::min(a, v[axis]);
                        b = std::max(b, v[axis]);
                    }
                    spans.emplace_back(a, b);
                }
                std::vector<std::size_t> order(holes.size());
                for (std::size_t i = 0; i < order.size(); ++i)
                    order[i] = i;
                std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return spans[i].first < spans[j].first; });
                double reach = spans[order[0]].second;
                for (std::size_t k = 1; k < order.size(); ++k)
                {
                    if (spans[order[k]].first > reach)
                    {
                        const double cut = 0.5 * (reach + spans[order[k]].first);
                        std::vector<std::vector<Eigen::Vector2d>> left, right;
                        for (std::size_t i = 0; i < holes.size(); ++i)
                            (spans[i].second < cut ? left : right).push_back(holes[i]);
                        Eigen::Vector2d hiLeft = hi, loRight = lo;
                        hiLeft[axis] = cut;
                        loRight[axis] = cut;
                        rectangleWithHoles(m, lo, hiLeft, left, z, up);
                        rectangleWithHoles(m, loRight, hi, right, z, up);
                        return;
                    }
                    reach = std::max(reach, spans[order[k]].second);
                }
            }
            throw std::invalid_argument("holes overlap or cannot be separated by a straight cut parallel to the block's sides");
        }

        void prismSides(TriangleMesh &m, const std::vector<Eigen::Vector2d> &ring, double z0, double z1, bool outward)
        {
            const std::size_t n = ring.size();
            for (std::size_t i = 0; i < n; ++i)
            {
                const auto &a = ring[i], &b = ring[(i + 1) % n];
                int bi = addVertex(m, {a.x(), a.y(), z0}), bj = addVertex(m, {b.x(), b.y(), z0});
                int ti = addVertex(m, {a.x(), a.y(), z1}), tj = addVertex(m, {b.x(), b.y(), z1});
                if (outward)
                {
                    m.triangles.push_back({bi, bj, tj});
                    m.triangles.push_back({bi, tj, ti});
                }
                else
                {
                    m.triangles.push_back({bi, tj, bj});
                    m.triangles.push_back({bi, ti, tj});
                }
            }
        }

        /** Ear-clipping triangulation of a simple counter-clockwise polygon (indices into \a ring). */
        std::vector<std::array<int, 3>> earClip(const std::vector<Eigen::Vector2d> &ring)
        {
            std::vector<std::array<int, 3>> out;
            std::vector<int> idx(ring.size());
            for (std::size_t i = 0; i < ring.size(); ++i)
                idx[i] = static_cast<int>(i);
            auto turn = [&](int a, int b, int c) { return cross2(ring[b] - ring[a], ring[c] - ring[a]); };
            while (idx.size() > 3)
            {
                const std::size_t m = idx.size();
                bool clipped = false;
                for (std::size_t k = 0; k < m && !clipped; ++k)
                {
                    const int a = idx[(k + m - 1) % m], b = idx[k], c = idx[(k + 1) % m];
                    // Relative tolerances: a corner between collinear edges (rounding noise of the centring) is no
                    // ear, and a vertex on the ear's diagonal blocks it.
                    const double eps = 1e-12 * (ring[b] - ring[a]).squaredNorm() + 1e-12 * (ring[c] - ring[b]).squaredNorm();
                    if (turn(a, b, c) <= eps)
                        continue;
                    bool empty = true;
                    for (int q : idx)
                        if (q != a && q != b && q != c && turn(a, b, q) >= -eps && turn(b, c, q) >= -eps &&
                            turn(c, a, q) >= -eps)
                        {
                            empty = false;
                            break;
                        }
                    if (!empty)
                        continue;
                    out.push_back({a, b, c});
                    idx.erase(idx.begin() + static_cast<long>(k));
                    clipped = true;
                }
                if (!clipped)
                    throw std::invalid_argument("cannot triangulate the section: it is not a simple polygon");
            }
            out.push_back({idx[0], idx[1], idx[2]});
            return out;
        }

        void polygonCap(TriangleMesh &m, const std::vector<Eigen::Vector2d> &ring, double z, bool up)
        {
            // A reflex corner needs the ear clipping; a convex ring keeps its fan about the vertex mean.
            bool reflex = false;
            for (std::size_t i = 0; i < ring.size() && !reflex; ++i)
            {
                const Eigen::Vector2d e1 = ring[(i + 1) % ring.size()] - ring[i];
                const Eigen::Vector2d e2 = ring[(i + 2) % ring.size()] - ring[(i + 1) % ring.size()];
                reflex = cross2(e1, e2) < -1e-9 * e1.norm() * e2.norm();
            }
            if (reflex)
            {
                for (const auto &t : earClip(ring))
                {
                    int i[3];
                    for (int k = 0; k < 3; ++k)
                        i[k] = addVertex(m, {ring[t[k]].x(), ring[t[k]].y(), z});
                    if (up)
                        m.triangles.push_back({i[0], i[1], i[2]});
                    else
                        m.triangles.push_back({i[0], i[2], i[1]});
                }
                return;
            }
            Eigen::Vector2d c(0, 0);
            for (const auto &v : ring)
                c += v;
            c /= static_cast<double>(ring.size());
            const int ic = addVertex(m, {c.x(), c.y(), z});
            const std::size_t n = ring.size();
            for (std::size_t i = 0; i < n; ++i)
            {
                int a = addVertex(m, {ring[i].x(), ring[i].y(), z});
                int b = addVertex(m, {ring[(i + 1) % n].x(), ring[(i + 1) % n].y(), z});
                if (up)
                    m.triangles.push_back({ic, a, b});
                else
                    m.triangles.push_back({ic, b, a});
            }
        }
    }  // namespace

    TriangleMesh makePrism(const Section2D &section, double length)
    {
        if (!(length >= kMinFeature))
            throw std::invalid_argument("a prism needs a length of at least 1e-6 m");
        TriangleMesh m;
        prismSides(m, section.vertices, -length / 2, length / 2, true);
        polygonCap(m, section.vertices, length / 2, true);
        polygonCap(m, section.vertices, -length / 2, false);
        m.weld();
        return m;
    }

    TriangleMesh makeBox(const Eigen::Vector3d &size)
    {
        return makePrism(Section2D::rectangle(size.x(), size.y()), size.z());
    }

    TriangleMesh makeTippedPrism(const Section2D &section, double length, double tipLength)
    {
        if (!(length > 0.0) || !(tipLength > 0.0) || tipLength >= length)
            throw std::invalid_argument("a tipped prism needs 0 < tip_length < length");
        TriangleMesh m;
        const double z0 = -length / 2, z1 = length / 2 - tipLength;
        prismSides(m, section.vertices, z0, z1, true);
        polygonCap(m, section.vertices, z0, false);
        const int apex = addVertex(m, {0, 0, length / 2});
        const std::size_t n = section.vertices.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            const auto &a = section.vertices[i], &b = section.vertices[(i + 1) % n];
            int ia = addVertex(m, {a.x(), a.y(), z1}), ib = addVertex(m, {b.x(), b.y(), z1});
            m.triangles.push_back({ia, ib, apex});
        }
        m.weld();
        return m;
    }

    TriangleMesh makeBlockWithHoles(const Eigen::Vector3d &size, const std::vector<HoleCut> &holes)
    {
        if (!(size.minCoeff() > 0.0))
            throw std::invalid_argument("a block needs a positive size");
        const Eigen::Vector2d lo(-size.x() / 2, -size.y() / 2), hi(size.x() / 2, size.y() / 2);
        const double top = size.z() / 2, bottom = -size.z() / 2;
        std::vector<std::vector<Eigen::Vector2d>> all, through;
        TriangleMesh m;
        for (const auto &h : holes)
        {
            if (!h.section.convex)
                throw std::invalid_argument("hole '" + h.name + "': a block's holes must be convex (the top face around "
                                            "a non-convex hole is not generated); model the part as a mesh and use "
                                            "'holes: detect'");
            std::vector<Eigen::Vector2d> ring;
            for (const auto &v : h.section.vertices)
            {
                const Eigen::Vector2d p = v + h.center;
                if (!(p.x() > lo.x() && p.x() < hi.x() && p.y() > lo.y() && p.y() < hi.y()))
                    throw std::invalid_argument("hole '" + h.name + "' reaches outside the block's top face");
                ring.push_back(p);
            }
            if (!h.through && !(h.depth > 0.0 && h.depth < size.z()))
                throw std::invalid_argument("hole '" + h.name + "': a blind hole needs 0 < depth < the block's height (use through: true for a through hole)");
            all.push_back(ring);
            if (h.through)
                through.push_back(ring);
            const double floor = h.through ? bottom : top - h.depth;
            prismSides(m, ring, floor, top, false);
            if (!h.through)
                polygonCap(m, ring, floor, true);
        }
        rectangleWithHoles(m, lo, hi, all, top, true);
        rectangleWithHoles(m, lo, hi, through, bottom, false);
        const std::vector<Eigen::Vector2d> outline = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
        prismSides(m, outline, bottom, top, true);
        m.weld();
        return m;
    }

    // ----------------------------------------------------------------------------------------------
    // Files through assimp

    TriangleMesh loadMeshFile(const std::string &path, double scale, const MeshLimits &limits)
    {
        struct stat st;
        if (stat(path.c_str(), &st) != 0)
            throw InputError({path}, "mesh file does not exist");
        if (S_ISDIR(st.st_mode))
            throw InputError({path}, "mesh path is a directory, not a file");
        if (!S_ISREG(st.st_mode))
            throw InputError({path}, "mesh path is not a regular file");
        if (st.st_size == 0)
            throw InputError({path}, "mesh file is empty");
        if (static_cast<std::size_t>(st.st_size) > limits.maxBytes)
            throw InputError({path}, "mesh file has " + std::to_string(st.st_size) + " bytes, more than the limit of " +
                                         std::to_string(limits.maxBytes) +
                                         " (raise it with the scene key 'limits: {mesh_bytes: N}')");
        Assimp::Importer importer;
        importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
        // Read without post-processing first, so that the triangle limit is checked before assimp
        // triangulates and indexes a huge mesh.
        const aiScene *raw = importer.ReadFile(path, 0);
        if (!raw || !raw->mRootNode)
            throw InputError({path}, std::string("assimp cannot read the mesh: ") + importer.GetErrorString());
        {
            // Count per node reference: an instanced mesh costs its triangles once per instance.
            std::size_t count = 0;
            std::function<void(const aiNode *, int)> visit = [&](const aiNode *node, int depth) {
                if (depth > 1000)
                    throw InputError({path}, "mesh node hierarchy is deeper than 1000 levels");
                for (unsigned i = 0; i < node->mNumMeshes && count <= limits.maxTriangles; ++i)
                {
                    if (node->mMeshes[i] >= raw->mNumMeshes)
                        throw InputError({path}, "mesh file references a mesh it does not contain");
                    const aiMesh *mesh = raw->mMeshes[node->mMeshes[i]];
                    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
                        if (mesh->mFaces[f].mNumIndices >= 3)
                            count += mesh->mFaces[f].mNumIndices - 2;
                }
                for (unsigned c = 0; c < node->mNumChildren && count <= limits.maxTriangles; ++c)
                    visit(node->mChildren[c], depth + 1);
            };
            visit(raw->mRootNode, 0);
            if (count > limits.maxTriangles)
                throw InputError({path}, "mesh has more triangles than the limit of " +
                                             std::to_string(limits.maxTriangles) +
                                             " (raise it with the scene key 'limits: {mesh_triangles: N}')");
            if (count == 0)
                throw InputError({path}, "mesh has no triangles (only points or lines?)");
        }
        const aiScene *scene =
            importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
        if (!scene || !scene->mRootNode)
            throw InputError({path}, std::string("assimp cannot read the mesh: ") + importer.GetErrorString());
        TriangleMesh out;
        std::function<void(const aiNode *, const aiMatrix4x4 &)> visit = [&](const aiNode *node, const aiMatrix4x4 &parent) {
            const aiMatrix4x4 transform = parent * node->mTransformation;
            for (unsigned i = 0; i < node->mNumMeshes; ++i)
            {
                const aiMesh *mesh = scene->mMeshes[node->mMeshes[i]];
                const int offset = static_cast<int>(out.vertices.size());
                for (unsigned v = 0; v < mesh->mNumVertices; ++v)
                {
                    const aiVector3D p = transform * mesh->mVertices[v];
                    out.vertices.emplace_back(p.x * scale, p.y * scale, p.z * scale);
                }
                for (unsigned f = 0; f < mesh->mNumFaces; ++f)
                {
                    const aiFace &face = mesh->mFaces[f];
                    if (face.mNumIndices != 3)
                        continue;
                    bool inRange = true;
                    for (int k = 0; k < 3; ++k)
                        inRange = inRange && face.mIndices[k] < mesh->mNumVertices;
                    if (!inRange)
                        throw InputError({path}, "mesh face " + std::to_string(f + 1) + " refers to a vertex that does not exist");
                    out.triangles.push_back({offset + static_cast<int>(face.mIndices[0]),
                                             offset + static_cast<int>(face.mIndices[1]),
                                             offset + static_cast<int>(face.mIndices[2])});
                }
            }
            for (unsigned c = 0; c < node->mNumChildren; ++c)
                visit(node->mChildren[c], transform);
        };
        visit(scene->mRootNode, aiMatrix4x4());
        if (out.triangles.empty())
            throw InputError({path}, "mesh has no triangles (only points or lines?)");
        for (std::size_t i = 0; i < out.vertices.size(); ++i)
            if (!out.vertices[i].allFinite())
                throw InputError({path}, "mesh vertex " + std::to_string(i + 1) + " has a NaN or infinite coordinate");
        // Zero-area triangles (repeated or collinear vertices) carry no surface: a few are dropped, many mean
        // that the file is broken or in the wrong units.
        std::vector<std::array<int, 3>> kept;
        std::size_t firstBad = 0, bad = 0;
        for (std::size_t t = 0; t < out.triangles.size(); ++t)
        {
            const auto &tri = out.triangles[t];
            const Eigen::Vector3d &a = out.vertices[tri[0]], &b = out.vertices[tri[1]], &c = out.vertices[tri[2]];
            if (!(0.5 * (b - a).cross(c - a).norm() >= 1e-14))
            {
                if (bad++ == 0)
                    firstBad = t + 1;
                continue;
            }
            kept.push_back(tri);
        }
        if (bad * 10 > out.triangles.size())
            throw InputError({path}, std::to_string(bad) + " of " + std::to_string(out.triangles.size()) +
                                         " triangles are degenerate (zero area or repeated vertices; the first is "
                                         "triangle " + std::to_string(firstBad) + ")");
        out.triangles.swap(kept);
        // assimp keeps per-face vertices of STL files (their normals differ): join them by position.
        out.mergeVertices(1e-9);
        if (out.triangles.empty())
            throw InputError({path}, "every triangle of the mesh is degenerate");
        return out;
    }

    void saveMeshFile(const TriangleMesh &mesh, const std::string &path, const std::string &formatId)
    {
        aiScene scene;
        scene.mRootNode = new aiNode();
        scene.mMaterials = new aiMaterial *[1];
        scene.mMaterials[0] = new aiMaterial();
        scene.mNumMaterials = 1;
        scene.mMeshes = new aiMesh *[1];
        scene.mMeshes[0] = new aiMesh();
        scene.mNumMeshes = 1;
        scene.mMeshes[0]->mMaterialIndex = 0;
        scene.mRootNode->mMeshes = new unsigned int[1];
        scene.mRootNode->mMeshes[0] = 0;
        scene.mRootNode->mNumMeshes = 1;
        aiMesh *m = scene.mMeshes[0];
        m->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
        m->mNumVertices = static_cast<unsigned>(mesh.vertices.size());
        m->mVertices = new aiVector3D[m->mNumVertices];
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
            m->mVertices[i] = aiVector3D(static_cast<float>(mesh.vertices[i].x()), static_cast<float>(mesh.vertices[i].y()),
                                         static_cast<float>(mesh.vertices[i].z()));
        m->mNumFaces = static_cast<unsigned>(mesh.triangles.size());
        m->mFaces = new aiFace[m->mNumFaces];
        for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
        {
            m->mFaces[f].mNumIndices = 3;
            m->mFaces[f].mIndices = new unsigned int[3];
            for (int k = 0; k < 3; ++k)
                m->mFaces[f].mIndices[k] = static_cast<unsigned>(mesh.triangles[f][k]);
        }
        Assimp::Exporter exporter;
        if (exporter.Export(&scene, formatId, path) != AI_SUCCESS)
            throw std::runtime_error(path + ": assimp cannot export: " + exporter.GetErrorString());
    }
}  // namespace ompl_semantic
