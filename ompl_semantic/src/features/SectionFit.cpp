#include "ompl_semantic/features/SectionFit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace ompl_semantic
{
    namespace features
    {
        namespace
        {
            double wrap(double angle, double period)
            {
                double a = std::fmod(angle, period);
                if (a < 0.0)
                    a += period;
                if (period - a < 1e-9)
                    a = 0.0;
                return a;
            }

            bool isConvex(const Loop2D &ccw, double tol)
            {
                const std::size_t n = ccw.size();
                for (std::size_t i = 0; i < n; ++i)
                {
                    const Eigen::Vector2d &a = ccw[i], &b = ccw[(i + 1) % n], &c = ccw[(i + 2) % n];
                    const double len = (c - a).norm();
                    // b must not lie right of a->c by more than the tolerance
                    if (len > 0.0 && polygon::cross2(c - a, b - a) / len > tol)
                        return false;
                }
                return true;
            }

            Eigen::Vector2d vertexMean(const Loop2D &loop)
            {
                Eigen::Vector2d mean(0, 0);
                for (const auto &v : loop)
                    mean += v;
                return mean / static_cast<double>(loop.size());
            }

            /** A regular polygon (or a tessellated circle): equal vertex radii about the vertex mean and equal
                sides, within the tolerance \a t. Fills \a fit and returns true when it is one. */
            bool fitRegular(const Loop2D &loop, double t, const FeatureTolerances &tol, SectionFit &fit)
            {
                const std::size_t n = loop.size();
                const Eigen::Vector2d mean = vertexMean(loop);
                double rMean = 0.0, rDev = 0.0, sMean = 0.0, sDev = 0.0;
                for (std::size_t i = 0; i < n; ++i)
                {
                    rMean += (loop[i] - mean).norm();
                    sMean += (loop[(i + 1) % n] - loop[i]).norm();
                }
                rMean /= static_cast<double>(n);
                sMean /= static_cast<double>(n);
                for (std::size_t i = 0; i < n; ++i)
                {
                    rDev = std::max(rDev, std::abs((loop[i] - mean).norm() - rMean));
                    sDev = std::max(sDev, std::abs((loop[(i + 1) % n] - loop[i]).norm() - sMean));
                }
                // Many vertices on one circle make a tessellated circle even when its facets differ in length (a fine
                // tessellation simplified within the tolerance keeps an uneven subset of its vertices).
                const bool manyOnCircle = static_cast<int>(n) >= tol.circleSides && rDev <= 2.0 * t;
                if (!manyOnCircle && !(rDev <= 2.0 * t && sDev <= 4.0 * t))
                    return false;
                fit.kind = static_cast<int>(n) >= tol.circleSides ? SectionFit::Kind::Circle : SectionFit::Kind::Regular;
                fit.center = mean;
                fit.radius = rMean;
                // The rotation of the first vertex, reduced to one period: average the vertex angles minus their
                // nominal offsets on the unit circle of angle n * theta.
                double sx = 0.0, sy = 0.0;
                for (const auto &v : loop)
                {
                    const double a = std::atan2(v.y() - mean.y(), v.x() - mean.x()) * static_cast<double>(n);
                    sx += std::cos(a);
                    sy += std::sin(a);
                }
                fit.rotation = wrap(std::atan2(sy, sx) / static_cast<double>(n), 2.0 * M_PI / static_cast<double>(n));
                fit.residual = rDev;
                return true;
            }

            /** A convex quadrilateral with four right angles (within \a t at the far end of each side) is a
                rectangle; any other is a convex polygon. A square is a regular 4-gon already (fitRegular). */
            void fitQuadrilateral(const Loop2D &loop, double t, SectionFit &fit)
            {
                bool right = true;
                for (std::size_t i = 0; i < 4; ++i)
                {
                    const Eigen::Vector2d e1 = (loop[(i + 1) % 4] - loop[i]).normalized();
                    const Eigen::Vector2d e2 = (loop[(i + 2) % 4] - loop[(i + 1) % 4]).normalized();
                    if (std::abs(e1.dot(e2)) * std::max((loop[(i + 1) % 4] - loop[i]).norm(), 1e-300) > 2.0 * t)
                        right = false;
                }
                if (!right)
                {
                    fit.kind = SectionFit::Kind::Convex;
                    return;
                }
                fit.kind = SectionFit::Kind::Rectangle;
                fit.center = vertexMean(loop);
                const Eigen::Vector2d e0 = loop[1] - loop[0], e1 = loop[2] - loop[1];
                const Eigen::Vector2d lng = e0.norm() >= e1.norm() ? e0 : e1;
                fit.size = {std::max(e0.norm(), e1.norm()), std::min(e0.norm(), e1.norm())};
                fit.rotation = wrap(std::atan2(lng.y(), lng.x()), M_PI);
                fit.radius = 0.5 * fit.size.norm();
            }

            /** The smallest rectangle around a convex loop with one side on an edge of the loop (the first of equal
                area), in the coordinates (along \a dir, along its left normal): the corners \a lo and \a hi. */
            double smallestBoundingRectangle(const Loop2D &loop, Eigen::Vector2d &dir, Eigen::Vector2d &lo,
                                             Eigen::Vector2d &hi)
            {
                const std::size_t n = loop.size();
                double bestArea = std::numeric_limits<double>::infinity();
                dir = Eigen::Vector2d(1, 0);
                lo = hi = Eigen::Vector2d(0, 0);
                for (std::size_t i = 0; i < n; ++i)
                {
                    const Eigen::Vector2d d = (loop[(i + 1) % n] - loop[i]).normalized();
                    const Eigen::Vector2d e(-d.y(), d.x());
                    Eigen::Vector2d l(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
                    Eigen::Vector2d h = -l;
                    for (const auto &v : loop)
                    {
                        const Eigen::Vector2d q(v.dot(d), v.dot(e));
                        l = l.cwiseMin(q);
                        h = h.cwiseMax(q);
                    }
                    const double a = (h - l).prod();
                    if (a < bestArea - 1e-18)
                    {
                        bestArea = a;
                        dir = d;
                        lo = l;
                        hi = h;
                    }
                }
                return bestArea;
            }

            /** A rectangle with cut corners (chamfers, roundings of CAD parts) is a rectangle: its smallest bounding
                rectangle differs from it by at most 2 % of the area, and every vertex farther than 2 t from the
                rectangle's sides lies within 10 % of the shorter side of a corner in both directions. Turns a
                convex fit of more than four vertices into the full rectangle's fit. */
            void fitCutRectangle(const Loop2D &loop, double t, SectionFit &fit)
            {
                Eigen::Vector2d bestDir, bestLo, bestHi;
                const double bestArea = smallestBoundingRectangle(loop, bestDir, bestLo, bestHi);
                const Eigen::Vector2d side = bestHi - bestLo;
                const double cornerCut = 0.1 * side.minCoeff();
                const Eigen::Vector2d e(-bestDir.y(), bestDir.x());
                if (!(fit.area >= 0.98 * bestArea))
                    return;
                for (const auto &v : loop)
                {
                    const Eigen::Vector2d q(v.dot(bestDir), v.dot(e));
                    const double toEdge = std::min({q.x() - bestLo.x(), bestHi.x() - q.x(), q.y() - bestLo.y(), bestHi.y() - q.y()});
                    const double toCornerX = std::min(q.x() - bestLo.x(), bestHi.x() - q.x());
                    const double toCornerY = std::min(q.y() - bestLo.y(), bestHi.y() - q.y());
                    if (toEdge > 2.0 * t && (toCornerX > cornerCut || toCornerY > cornerCut))
                        return;
                }
                fit.kind = SectionFit::Kind::Rectangle;
                const Eigen::Vector2d mid = 0.5 * (bestLo + bestHi);
                fit.center = mid.x() * bestDir + mid.y() * e;
                const bool longX = side.x() >= side.y();
                fit.size = {side.maxCoeff(), side.minCoeff()};
                const Eigen::Vector2d lng = longX ? bestDir : e;
                fit.rotation = wrap(std::atan2(lng.y(), lng.x()), M_PI);
                fit.radius = 0.5 * fit.size.norm();
            }

            /** The outline relative to the fit's centre (the area centroid of a polygon), the circumradius and
                bounding box of a polygon, and a rectangle's residual. */
            void finishFit(const Loop2D &loop, SectionFit &fit)
            {
                const bool polygonKind = fit.kind == SectionFit::Kind::Convex || fit.kind == SectionFit::Kind::NonConvex;
                if (polygonKind)
                    fit.center = loopCentroid(loop);
                for (const auto &v : loop)
                    fit.outline.push_back(v - fit.center);
                if (polygonKind)
                {
                    double r = 0.0;
                    Eigen::AlignedBox2d box;
                    for (const auto &v : fit.outline)
                    {
                        r = std::max(r, v.norm());
                        box.extend(v);
                    }
                    fit.radius = r;
                    fit.size = box.sizes();
                }
                if (fit.kind == SectionFit::Kind::Rectangle)
                {
                    const Section2D ideal = Section2D::rectangle(fit.size.x(), fit.size.y()).rotated(fit.rotation);
                    fit.residual = outlineDistance(ideal.vertices, fit.outline);
                }
            }
        }  // namespace

        double outlineDistance(const Loop2D &a, const Loop2D &b)
        {
            double d = 0.0;
            for (const auto &p : a)
                d = std::max(d, distanceToLoop(b, p));
            for (const auto &p : b)
                d = std::max(d, distanceToLoop(a, p));
            return d;
        }

        SectionFit classifySection(const Loop2D &input, const FeatureTolerances &tol)
        {
            if (input.size() < 3)
                throw std::invalid_argument("a section needs at least 3 vertices");
            Loop2D loop = input;
            if (loopArea(loop) < 0.0)
                std::reverse(loop.begin(), loop.end());
            double reach = 0.0;
            const Eigen::Vector2d c0 = loopCentroid(loop);
            for (const auto &v : loop)
                reach = std::max(reach, (v - c0).norm());
            const double t = tol.length(reach);
            loop = simplifyLoop(loop, t);
            if (loop.size() < 3)
                throw std::invalid_argument("the section is degenerate (thinner than the tolerance)");

            SectionFit fit;
            fit.area = loopArea(loop);
            const std::size_t n = loop.size();
            fit.sides = static_cast<int>(n);
            const bool convex = isConvex(loop, t);
            if (convex && fitRegular(loop, t, tol, fit))
            {
                // A square is a regular 4-gon; a rectangle has equal radii but unequal sides, handled below.
            }
            else if (convex && n == 4)
                fitQuadrilateral(loop, t, fit);
            else
                fit.kind = convex ? SectionFit::Kind::Convex : SectionFit::Kind::NonConvex;
            if (fit.kind == SectionFit::Kind::Convex && n > 4)
                fitCutRectangle(loop, t, fit);
            finishFit(loop, fit);
            return fit;
        }

        std::string SectionFit::kindName() const
        {
            switch (kind)
            {
                case Kind::Circle:
                    return "circle";
                case Kind::Regular:
                    return "regular";
                case Kind::Rectangle:
                    return "rectangle";
                case Kind::Convex:
                    return "convex";
                case Kind::NonConvex:
                    return "non_convex";
            }
            return "non_convex";
        }

        std::string SectionFit::describe() const
        {
            char buf[160];
            const double deg = 180.0 / M_PI;
            switch (kind)
            {
                case Kind::Circle:
                    std::snprintf(buf, sizeof buf, "circle d=%.4f mm (%d facets)", 2000.0 * radius, sides);
                    break;
                case Kind::Regular:
                    std::snprintf(buf, sizeof buf, "regular %d-gon circumradius=%.4f mm rotation=%.3f deg", sides,
                                  1000.0 * radius, rotation * deg);
                    break;
                case Kind::Rectangle:
                    std::snprintf(buf, sizeof buf, "rectangle %.4f x %.4f mm rotation=%.3f deg", 1000.0 * size.x(),
                                  1000.0 * size.y(), rotation * deg);
                    break;
                case Kind::Convex:
                    std::snprintf(buf, sizeof buf, "convex polygon, %d vertices, %.4f x %.4f mm", sides, 1000.0 * size.x(),
                                  1000.0 * size.y());
                    break;
                case Kind::NonConvex:
                    std::snprintf(buf, sizeof buf, "non-convex polygon, %d vertices, %.4f x %.4f mm", sides,
                                  1000.0 * size.x(), 1000.0 * size.y());
                    break;
            }
            return buf;
        }

        Section2D SectionFit::toSection2D() const
        {
            switch (kind)
            {
                case Kind::Circle:
                    return Section2D::circle(radius, sides).rotated(rotation);
                case Kind::Regular:
                    return Section2D::regular(sides, radius, rotation);
                case Kind::Rectangle:
                    return Section2D::rectangle(size.x(), size.y()).rotated(rotation);
                case Kind::Convex:
                case Kind::NonConvex:
                    break;
            }
            // The outline is relative to the area centroid already: polygon() keeps it where it is.
            return Section2D::polygon(outline);
        }

        SectionFit SectionFit::transformed(double angle, bool mirror) const
        {
            SectionFit out = *this;
            const Eigen::Rotation2Dd r(angle);
            auto map = [&](Eigen::Vector2d v) {
                if (mirror)
                    v.y() = -v.y();
                return Eigen::Vector2d(r * v);
            };
            out.center = map(center);
            out.outline.clear();
            for (const auto &v : outline)
                out.outline.push_back(map(v));
            if (mirror)
                std::reverse(out.outline.begin(), out.outline.end());
            double rot = mirror ? -rotation : rotation;
            rot += angle;
            switch (kind)
            {
                case Kind::Circle:
                case Kind::Regular:
                    if (mirror)
                        rot = -rotation + angle;  // the mirrored first vertex; the outline is the same set
                    out.rotation = wrap(rot, 2.0 * M_PI / sides);
                    break;
                case Kind::Rectangle:
                    out.rotation = wrap(rot, M_PI);
                    break;
                default:
                    out.rotation = rot;
                    break;
            }
            return out;
        }

        std::string SectionFit::shapeName() const
        {
            if (kind == Kind::NonConvex)
                return "polygon_prism";
            if (kind == Kind::Rectangle)
                return "cuboid";
            try
            {
                return toSection2D().shapeName();
            }
            catch (const std::invalid_argument &)
            {
                return "polygon_prism";
            }
        }
    }  // namespace features
}  // namespace ompl_semantic
