#include "ompl_semantic/validators/ConvexPieces.h"

#include <algorithm>
#include <cmath>
#include <list>
#include <map>
#include <set>
#include <stdexcept>

namespace ompl_semantic
{
    std::string ConvexPieces::kindName() const
    {
        switch (kind)
        {
            case Kind::Convex:
                return "convex";
            case Kind::Prisms:
                return "convex prisms";
            case Kind::SurfaceTriangles:
                return "surface triangles";
        }
        return "?";
    }

    bool isConvexMesh(const TriangleMesh &mesh, double tolerance)
    {
        if (mesh.triangles.size() < 4)
            return false;
        for (const auto &t : mesh.triangles)
        {
            const Eigen::Vector3d &a = mesh.vertices[t[0]];
            const Eigen::Vector3d n = (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
            const double len = n.norm();
            if (len < 1e-300)
                continue;  // a sliver has no reliable plane; its neighbours carry the surface
            const Eigen::Vector3d u = n / len;
            for (const auto &v : mesh.vertices)
                if (u.dot(v - a) > tolerance)
                    return false;
        }
        return true;
    }

    std::vector<Eigen::Vector3d> supportVertices(const TriangleMesh &mesh)
    {
        const std::size_t n = mesh.vertices.size();
        std::vector<std::set<int>> ring(n);
        std::vector<std::vector<Eigen::Vector3d>> normals(n);
        for (const auto &t : mesh.triangles)
        {
            const Eigen::Vector3d nrm =
                (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
            const double len = nrm.norm();
            for (int k = 0; k < 3; ++k)
            {
                ring[t[k]].insert(t[(k + 1) % 3]);
                ring[t[k]].insert(t[(k + 2) % 3]);
                if (len > 1e-300)
                    normals[t[k]].push_back(nrm / len);
            }
        }
        std::vector<Eigen::Vector3d> out;
        out.reserve(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const Eigen::Vector3d &v = mesh.vertices[i];
            bool inner = false;
            // Inside a flat patch: every incident face has the same normal, so v lies inside its (closed) ring.
            if (!normals[i].empty() && ring[i].size() >= 3)
                inner = std::all_of(normals[i].begin(), normals[i].end(),
                                    [&](const Eigen::Vector3d &m) { return m.dot(normals[i].front()) > 1.0 - 1e-12; });
            // On a straight edge: two neighbours on opposite sides of v on one line.
            if (!inner)
            {
                for (auto a = ring[i].begin(); a != ring[i].end() && !inner; ++a)
                    for (auto b = std::next(a); b != ring[i].end() && !inner; ++b)
                    {
                        const Eigen::Vector3d da = mesh.vertices[*a] - v, db = mesh.vertices[*b] - v;
                        const double la = da.norm(), lb = db.norm();
                        if (la > 0 && lb > 0 && da.dot(db) < -(1.0 - 1e-12) * la * lb)
                            inner = true;
                    }
            }
            if (!inner)
                out.push_back(v);
        }
        if (out.size() < 4)
            return mesh.vertices;  // degenerate input: keep everything rather than reason about it
        return out;
    }

    namespace
    {
        double cross2(const Eigen::Vector2d &o, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
        }

        bool convexPolygon(const std::vector<int> &poly, const std::vector<Eigen::Vector2d> &p)
        {
            const std::size_t m = poly.size();
            for (std::size_t k = 0; k < m; ++k)
                if (cross2(p[poly[k]], p[poly[(k + 1) % m]], p[poly[(k + 2) % m]]) < -1e-15)
                    return false;
            return true;
        }
    }  // namespace

    std::vector<std::vector<Eigen::Vector2d>> convexPartition(const std::vector<Eigen::Vector2d> &polygon)
    {
        const std::size_t n = polygon.size();
        if (n < 3)
            throw std::invalid_argument("convexPartition: a polygon needs at least 3 vertices, got " +
                                        std::to_string(n));
        double area = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            area += polygon[i].x() * polygon[(i + 1) % n].y() - polygon[(i + 1) % n].x() * polygon[i].y();
        if (area <= 0.0)
            throw std::invalid_argument("convexPartition: the polygon is clockwise or degenerate (signed area " +
                                        std::to_string(area / 2) + ")");

        // Ear clipping: an ear is a convex corner whose triangle holds no other vertex.
        std::vector<std::array<int, 3>> triangles;
        std::vector<int> idx(n);
        for (std::size_t i = 0; i < n; ++i)
            idx[i] = static_cast<int>(i);
        std::size_t guard = 0;
        while (idx.size() > 3 && guard < 10 * n * n)
        {
            ++guard;
            const std::size_t m = idx.size();
            bool clipped = false;
            for (std::size_t k = 0; k < m && !clipped; ++k)
            {
                const int a = idx[(k + m - 1) % m], b = idx[k], c = idx[(k + 1) % m];
                if (cross2(polygon[a], polygon[b], polygon[c]) <= 0.0)
                    continue;
                bool empty = true;
                for (int q : idx)
                {
                    if (q == a || q == b || q == c)
                        continue;
                    const Eigen::Vector2d &p = polygon[q];
                    if (cross2(polygon[a], polygon[b], p) >= 0 && cross2(polygon[b], polygon[c], p) >= 0 &&
                        cross2(polygon[c], polygon[a], p) >= 0)
                    {
                        empty = false;
                        break;
                    }
                }
                if (!empty)
                    continue;
                triangles.push_back({a, b, c});
                idx.erase(idx.begin() + static_cast<long>(k));
                clipped = true;
            }
            if (!clipped)
                throw std::invalid_argument("convexPartition: the polygon is not simple (no ear left)");
        }
        triangles.push_back({idx[0], idx[1], idx[2]});

        // Hertel-Mehlhorn: merge neighbouring pieces across a diagonal while the union stays convex.
        std::list<std::vector<int>> pieces;
        for (const auto &t : triangles)
            pieces.push_back({t[0], t[1], t[2]});
        // One merge per pass; the loops stop before the erased piece is touched again.
        auto mergeOnce = [&]() {
            for (auto p = pieces.begin(); p != pieces.end(); ++p)
                for (auto q = std::next(p); q != pieces.end(); ++q)
                    for (std::size_t i = 0; i < p->size(); ++i)
                    {
                        // A shared diagonal: edge (u, v) in p and (v, u) in q.
                        const int u = (*p)[i], v = (*p)[(i + 1) % p->size()];
                        for (std::size_t j = 0; j < q->size(); ++j)
                        {
                            if ((*q)[j] != v || (*q)[(j + 1) % q->size()] != u)
                                continue;
                            std::vector<int> joined;
                            // p from v round to u, then q from u (exclusive) round to v (exclusive).
                            for (std::size_t k = 0; k < p->size(); ++k)
                                joined.push_back((*p)[(i + 1 + k) % p->size()]);
                            for (std::size_t k = 2; k < q->size(); ++k)
                                joined.push_back((*q)[(j + k) % q->size()]);
                            if (convexPolygon(joined, polygon))
                            {
                                *p = std::move(joined);
                                pieces.erase(q);
                                return true;
                            }
                        }
                    }
            return false;
        };
        while (mergeOnce())
        {
        }
        std::vector<std::vector<Eigen::Vector2d>> out;
        for (const auto &p : pieces)
        {
            std::vector<Eigen::Vector2d> poly;
            for (int i : p)
                poly.push_back(polygon[i]);
            out.push_back(std::move(poly));
        }
        return out;
    }

    std::vector<std::vector<Eigen::Vector3d>> prismPieces(const std::vector<Eigen::Vector2d> &section, double length)
    {
        std::vector<std::vector<Eigen::Vector3d>> out;
        for (const auto &poly : convexPartition(section))
        {
            std::vector<Eigen::Vector3d> piece;
            for (const auto &p : poly)
            {
                piece.emplace_back(p.x(), p.y(), -0.5 * length);
                piece.emplace_back(p.x(), p.y(), 0.5 * length);
            }
            out.push_back(std::move(piece));
        }
        return out;
    }

    ConvexPieces convexPieces(const TriangleMesh &mesh)
    {
        ConvexPieces c;
        c.hull = supportVertices(mesh);
        if (isConvexMesh(mesh))
        {
            c.kind = ConvexPieces::Kind::Convex;
            c.pieces.push_back(c.hull);
            return c;
        }
        c.kind = ConvexPieces::Kind::SurfaceTriangles;
        for (const auto &t : mesh.triangles)
            c.pieces.push_back({mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]});
        return c;
    }

    ConvexPieces convexPieces(const RigidBody &body)
    {
        ConvexPieces c = convexPieces(body.mesh);
        if (c.kind == ConvexPieces::Kind::Convex || !body.section || body.length <= 0.0)
            return c;
        // A prism whose section is given: its convex prisms cover the solid with far fewer pieces than its
        // triangles. The section is rolled by sectionRotation about the body's z in the mesh.
        std::vector<Eigen::Vector2d> outline;
        const Eigen::Rotation2Dd roll(body.sectionRotation);
        for (const auto &v : body.section->vertices)
            outline.push_back(roll * v);
        try
        {
            // Only if the prisms are the mesh's own solid: corners at mesh vertices, the same volume.
            auto pieces = prismPieces(outline, body.length);
            double volume = 0.0;
            bool corners = true;
            for (const auto &piece : pieces)
            {
                for (const auto &p : piece)
                    corners = corners && std::any_of(body.mesh.vertices.begin(), body.mesh.vertices.end(),
                                                     [&](const Eigen::Vector3d &v) { return (v - p).norm() < 1e-9; });
                double area = 0.0;
                for (std::size_t k = 0; k + 2 < piece.size(); k += 2)
                {
                    const std::size_t next = (k + 2) % piece.size();
                    area += piece[k].x() * piece[next].y() - piece[next].x() * piece[k].y();
                }
                area += piece[piece.size() - 2].x() * piece[0].y() - piece[0].x() * piece[piece.size() - 2].y();
                volume += 0.5 * area * body.length;
            }
            if (corners && std::abs(volume - body.mesh.volume()) <= 1e-6 * std::abs(body.mesh.volume()))
            {
                c.pieces = std::move(pieces);
                c.kind = ConvexPieces::Kind::Prisms;
            }
        }
        catch (const std::invalid_argument &)
        {
            // Not a simple polygon after all: the surface triangles stay exact.
        }
        return c;
    }
}  // namespace ompl_semantic
