#include "ompl_semantic/polygon/ConvexPartition.h"

#include <array>
#include <list>
#include <stdexcept>
#include <string>

#include "ompl_semantic/polygon/EarClipping.h"

namespace ompl_semantic
{
    namespace polygon
    {
        namespace
        {
            bool convexPiece(const std::vector<int> &piece, const Ring &p)
            {
                const std::size_t m = piece.size();
                for (std::size_t k = 0; k < m; ++k)
                    if (turn(p[piece[k]], p[piece[(k + 1) % m]], p[piece[(k + 2) % m]]) < -1e-15)
                        return false;
                return true;
            }

            /** One Hertel-Mehlhorn merge: the first two pieces that share a diagonal (edge (u, v) in one, (v, u)
                in the other) and whose union is convex become one. False when no such pair is left. */
            bool mergeOnce(std::list<std::vector<int>> &pieces, const Ring &ring)
            {
                for (auto p = pieces.begin(); p != pieces.end(); ++p)
                    for (auto q = std::next(p); q != pieces.end(); ++q)
                        for (std::size_t i = 0; i < p->size(); ++i)
                        {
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
                                if (convexPiece(joined, ring))
                                {
                                    *p = std::move(joined);
                                    // The loops stop here, before the erased piece is touched again.
                                    pieces.erase(q);
                                    return true;
                                }
                            }
                        }
                return false;
            }
        }  // namespace

        std::vector<Ring> convexPartition(const Ring &ring)
        {
            const std::size_t n = ring.size();
            if (n < 3)
                throw std::invalid_argument("convexPartition: a polygon needs at least 3 vertices, got " +
                                            std::to_string(n));
            const double area = signedArea(ring);
            if (area <= 0.0)
                throw std::invalid_argument("convexPartition: the polygon is clockwise or degenerate (signed area " +
                                            std::to_string(area) + ")");
            const std::vector<std::array<int, 3>> triangles = earClip(ring, 0.0);
            if (triangles.empty())
                throw std::invalid_argument("convexPartition: the polygon is not simple (no ear left)");
            std::list<std::vector<int>> pieces;
            for (const auto &t : triangles)
                pieces.push_back({t[0], t[1], t[2]});
            while (mergeOnce(pieces, ring))
            {
            }
            std::vector<Ring> out;
            for (const auto &p : pieces)
            {
                Ring piece;
                for (int i : p)
                    piece.push_back(ring[i]);
                out.push_back(std::move(piece));
            }
            return out;
        }
    }  // namespace polygon
}  // namespace ompl_semantic
