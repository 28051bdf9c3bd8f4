#include "ompl_semantic/environment/Mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ompl_semantic/polygon/EarClipping.h"
#include "ompl_semantic/polygon/Polygon2D.h"

namespace ompl_semantic
{
    using polygon::cross2;

    namespace
    {
        int addVertex(TriangleMesh &m, const Eigen::Vector3d &v)
        {
            m.vertices.push_back(v);
            return static_cast<int>(m.vertices.size()) - 1;
        }

        /** Adds the triangle (a, b, c), counter-clockwise seen from +z, to the face z = const; up: the face's
            outward normal is +z, else the triangle is turned over. */
        void faceTriangle(TriangleMesh &m, const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c,
                          double z, bool up)
        {
            int ia = addVertex(m, {a.x(), a.y(), z});
            int ib = addVertex(m, {b.x(), b.y(), z});
            int ic = addVertex(m, {c.x(), c.y(), z});
            if (up)
                m.triangles.push_back({ia, ib, ic});
            else
                m.triangles.push_back({ia, ic, ib});
        }

        /** Where the ray from \a c along \a d first leaves the convex polygon \a poly (c inside it). */
        Eigen::Vector2d rayToOutline(const polygon::Ring &poly, const Eigen::Vector2d &c, const Eigen::Vector2d &d)
        {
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
        }

        /** Where the ray from \a c along \a d leaves the rectangle [lo, hi], snapped onto it so that its corners
            are exact. */
        Eigen::Vector2d rayToRectangle(const Eigen::Vector2d &lo, const Eigen::Vector2d &hi, const Eigen::Vector2d &c,
                                       const Eigen::Vector2d &d)
        {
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
            p.x() = std::clamp(p.x(), lo.x(), hi.x());
            p.y() = std::clamp(p.y(), lo.y(), hi.y());
            for (const Eigen::Vector2d corner : {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())})
                if ((p - corner).norm() < 1e-12)
                    p = corner;
            return p;
        }

        /** Triangulates the face z = const of the rectangle [lo, hi] around one convex hole: rays from the hole's
            vertex mean through each of its vertices and each corner of the rectangle cut the ring between the two
            outlines into quadrilaterals, two triangles each. */
        void ringAroundHole(TriangleMesh &m, const Eigen::Vector2d &lo, const Eigen::Vector2d &hi,
                            const polygon::Ring &poly, double z, bool up)
        {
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
            std::vector<Eigen::Vector2d> in, out;
            for (double a : angles)
            {
                const Eigen::Vector2d d(std::cos(a), std::sin(a));
                Eigen::Vector2d pin = rayToOutline(poly, c, d);
                for (const auto &v : poly)
                    if ((v - pin).norm() < 1e-12)
                        pin = v;
                in.push_back(pin);
                out.push_back(rayToRectangle(lo, hi, c, d));
            }
            const std::size_t n = angles.size();
            for (std::size_t k = 0; k < n; ++k)
            {
                const std::size_t j = (k + 1) % n;
                if ((out[k] - out[j]).norm() > 1e-15)
                    faceTriangle(m, in[k], out[k], out[j], z, up);
                if ((in[k] - in[j]).norm() > 1e-15)
                    faceTriangle(m, in[k], out[j], in[j], z, up);
            }
        }

        /** The extent [min, max] of a hole along \a axis (0: x, 1: y). */
        std::pair<double, double> span(const polygon::Ring &hole, int axis)
        {
            double a = std::numeric_limits<double>::infinity(), b = -a;
            for (const auto &v : hole)
            {
                a = std::min(a, v[axis]);
                b = std::max(b, v[axis]);
            }
            return {a, b};
        }

        /** An axis-parallel line through a gap between the holes' extents, x = cut (axis 0) tried before y = cut
            (axis 1), midway across the first gap; false when the holes cannot be separated so. */
        bool separatingCut(const std::vector<polygon::Ring> &holes, int &axis, double &cut)
        {
            for (axis = 0; axis < 2; ++axis)
            {
                std::vector<std::pair<double, double>> spans;
                for (const auto &h : holes)
                    spans.push_back(span(h, axis));
                std::vector<std::size_t> order(holes.size());
                for (std::size_t i = 0; i < order.size(); ++i)
                    order[i] = i;
                std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return spans[i].first < spans[j].first; });
                double reach = spans[order[0]].second;
                for (std::size_t k = 1; k < order.size(); ++k)
                {
                    if (spans[order[k]].first > reach)
                    {
                        cut = 0.5 * (reach + spans[order[k]].first);
                        return true;
                    }
                    reach = std::max(reach, spans[order[k]].second);
                }
            }
            return false;
        }

        /** Triangulates the face z = const of the rectangle [lo, hi] minus the given convex holes (each one
            separable from the others by an axis-parallel line); up = outward normal +z. Several holes are split
            apart along a separating cut, recursively, down to one hole per rectangle. */
        void rectangleWithHoles(TriangleMesh &m, Eigen::Vector2d lo, Eigen::Vector2d hi,
                                std::vector<std::vector<Eigen::Vector2d>> holes, double z, bool up)
        {
            if (holes.empty())
            {
                faceTriangle(m, lo, {hi.x(), lo.y()}, hi, z, up);
                faceTriangle(m, lo, hi, {lo.x(), hi.y()}, z, up);
                return;
            }
            if (holes.size() == 1)
            {
                ringAroundHole(m, lo, hi, holes[0], z, up);
                return;
            }
            int axis = 0;
            double cut = 0.0;
            if (!separatingCut(holes, axis, cut))
                throw std::invalid_argument("holes overlap or cannot be separated by a straight cut parallel to the block's sides");
            std::vector<std::vector<Eigen::Vector2d>> left, right;
            for (const auto &h : holes)
                (span(h, axis).second < cut ? left : right).push_back(h);
            Eigen::Vector2d hiLeft = hi, loRight = lo;
            hiLeft[axis] = cut;
            loRight[axis] = cut;
            rectangleWithHoles(m, lo, hiLeft, left, z, up);
            rectangleWithHoles(m, loRight, hi, right, z, up);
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
                // Relative tolerances: a corner between collinear edges (rounding noise of the centring) is no
                // ear, and a vertex on the ear's diagonal blocks it.
                const auto triangles = polygon::earClip(ring, 1e-12);
                if (triangles.empty())
                    throw std::invalid_argument("cannot triangulate the section: it is not a simple polygon");
                for (const auto &t : triangles)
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
        if (!(length >= Section2D::kMinFeatureSize))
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
}  // namespace ompl_semantic
