#include "ompl_semantic/environment/Section2D.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ompl_semantic/polygon/Polygon2D.h"

namespace ompl_semantic
{
    using polygon::cross2;

    Section2D Section2D::circle(double radius, int segments)
    {
        if (!(radius >= kMinFeatureSize) || segments < 3)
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
        if (sides < 3 || !(circumradius >= kMinFeatureSize))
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
        if (!(width >= kMinFeatureSize) || !(height >= kMinFeatureSize))
            throw std::invalid_argument("a rectangle needs a width and height of at least 1e-6 m");
        Section2D s;
        s.kind = Kind::Rectangle;
        s.sides = 4;
        s.vertices = {{width / 2, -height / 2}, {width / 2, height / 2}, {-width / 2, height / 2}, {-width / 2, -height / 2}};
        return s;
    }

    Section2D Section2D::polygon(std::vector<Eigen::Vector2d> vertices)
    {
        if (vertices.size() < 3)
            throw std::invalid_argument("a polygon needs at least 3 vertices");
        for (std::size_t i = 0; i < vertices.size(); ++i)
            if (!vertices[i].allFinite())
                throw std::invalid_argument("polygon vertex " + std::to_string(i + 1) + " is not finite");
        const auto [e1, e2] = polygon::firstCrossing(vertices);
        if (e1 >= 0)
        {
            const int n = static_cast<int>(vertices.size());
            throw std::invalid_argument("the polygon is not simple: its edge from vertex " + std::to_string(e1 + 1) +
                                        " to vertex " + std::to_string((e1 + 1) % n + 1) + " and its edge from vertex " +
                                        std::to_string(e2 + 1) + " to vertex " + std::to_string((e2 + 1) % n + 1) +
                                        " cross or touch (a section must be a simple polygon, convex or not)");
        }
        const double area2 = 2.0 * polygon::signedArea(vertices);
        if (std::abs(area2) < 1e-14)
            throw std::invalid_argument("the polygon has zero area");
        if (area2 < 0)
            std::reverse(vertices.begin(), vertices.end());
        // Centre on the area centroid, so that the prism axis passes through it.
        const Eigen::Vector2d c = polygon::areaCentroid(vertices, Eigen::Vector2d::Zero());
        Section2D s;
        s.kind = Kind::Polygon;
        s.sides = 1;
        for (auto &v : vertices)
            s.vertices.push_back(v - c);
        s.convex = polygon::strictlyConvex(s.vertices);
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
                same = polygon::boundaryDistance(vertices, r * vertices[i]) <= tol;
            }
            if (same)
                return k;
        }
        return 1;
    }

    double Section2D::area() const
    {
        return polygon::signedArea(vertices);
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
            const double d = polygon::boundaryDistance(vertices, p);
            return polygon::contains(vertices, p) ? d : -d;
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
}  // namespace ompl_semantic
