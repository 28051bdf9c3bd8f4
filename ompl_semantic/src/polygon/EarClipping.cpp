#include "ompl_semantic/polygon/EarClipping.h"

namespace ompl_semantic
{
    namespace polygon
    {
        std::vector<std::array<int, 3>> earClip(const Ring &ring, double tolerance)
        {
            std::vector<std::array<int, 3>> out;
            if (ring.size() < 3)
                return out;
            std::vector<int> idx(ring.size());
            for (std::size_t i = 0; i < ring.size(); ++i)
                idx[i] = static_cast<int>(i);
            auto corner = [&](int a, int b, int c) { return turn(ring[a], ring[b], ring[c]); };
            while (idx.size() > 3)
            {
                const std::size_t m = idx.size();
                bool clipped = false;
                for (std::size_t k = 0; k < m && !clipped; ++k)
                {
                    const int a = idx[(k + m - 1) % m], b = idx[k], c = idx[(k + 1) % m];
                    const double eps =
                        tolerance * (ring[b] - ring[a]).squaredNorm() + tolerance * (ring[c] - ring[b]).squaredNorm();
                    if (corner(a, b, c) <= eps)
                        continue;
                    bool empty = true;
                    for (int q : idx)
                        if (q != a && q != b && q != c && corner(a, b, q) >= -eps && corner(b, c, q) >= -eps &&
                            corner(c, a, q) >= -eps)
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
                    return {};
            }
            out.push_back({idx[0], idx[1], idx[2]});
            return out;
        }
    }  // namespace polygon
}  // namespace ompl_semantic
