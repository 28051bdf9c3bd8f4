#include "ompl_semantic/polygon/Polygon2D.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_semantic
{
    namespace polygon
    {
        namespace
        {
            /** Orientation of c about the line a->b, 0 within \a eps. */
            int orient(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &c, double eps)
            {
                const double v = cross2(b - a, c - a);
                return v > eps ? 1 : (v < -eps ? -1 : 0);
            }

            /** p, collinear with [a, b], lies within its bounding box. */
            bool onSegment(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p)
            {
                return p.x() >= std::min(a.x(), b.x()) - 1e-15 && p.x() <= std::max(a.x(), b.x()) + 1e-15 &&
                       p.y() >= std::min(a.y(), b.y()) - 1e-15 && p.y() <= std::max(a.y(), b.y()) + 1e-15;
            }
        }  // namespace

        double signedArea(const Ring &ring)
        {
            double a = 0.0;
            for (std::size_t i = 0; i < ring.size(); ++i)
                a += cross2(ring[i], ring[(i + 1) % ring.size()]);
            return 0.5 * a;
        }

        Eigen::Vector2d areaCentroid(const Ring &ring, const Eigen::Vector2d &origin)
        {
            Eigen::Vector2d c(0, 0);
            double a = 0.0;
            for (std::size_t i = 0; i < ring.size(); ++i)
            {
                const Eigen::Vector2d p = ring[i] - origin, q = ring[(i + 1) % ring.size()] - origin;
                const double w = cross2(p, q);
                c += (p + q) * w;
                a += w;
            }
            if (std::abs(a) < 1e-300)
            {
                Eigen::Vector2d m(0, 0);
                for (const auto &v : ring)
                    m += v;
                return ring.empty() ? m : Eigen::Vector2d(m / static_cast<double>(ring.size()));
            }
            return origin + c / (3.0 * a);
        }

        bool contains(const Ring &ring, const Eigen::Vector2d &p)
        {
            bool in = false;
            for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
            {
                const Eigen::Vector2d &a = ring[i], &b = ring[j];
                if ((a.y() > p.y()) != (b.y() > p.y()))
                {
                    const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
                    if (p.x() < x)
                        in = !in;
                }
            }
            return in;
        }

        double segmentPointDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p)
        {
            const Eigen::Vector2d e = b - a;
            const double len2 = e.squaredNorm();
            const double t = len2 > 0.0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
            return (a + t * e - p).norm();
        }

        double boundaryDistance(const Ring &ring, const Eigen::Vector2d &p)
        {
            double d = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < ring.size(); ++i)
                d = std::min(d, segmentPointDistance(ring[i], ring[(i + 1) % ring.size()], p));
            return d;
        }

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

        std::pair<int, int> firstCrossing(const Ring &v)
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

        bool strictlyConvex(const Ring &v)
        {
            const std::size_t n = v.size();
            for (std::size_t i = 0; i < n; ++i)
                if (cross2(v[(i + 1) % n] - v[i], v[(i + 2) % n] - v[(i + 1) % n]) <= 1e-15)
                    return false;
            return true;
        }
    }  // namespace polygon
}  // namespace ompl_semantic
