#include "ompl_semantic/validators/ConvexPieces.h"

#include <algorithm>
#include <cmath>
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
                // The piece's bottom corners (every other point) are its convex polygon.
                polygon::Ring bottom;
                for (std::size_t k = 0; k < piece.size(); k += 2)
                    bottom.push_back(piece[k].head<2>());
                volume += polygon::signedArea(bottom) * body.length;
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
