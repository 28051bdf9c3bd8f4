#include "SharedFaces.h"

#include <algorithm>
#include <iterator>

namespace ompl_semantic::detail
{
    namespace
    {
        bool inAny(const std::vector<Eigen::AlignedBox3d> &zones, const Eigen::Vector3d &q)
        {
            return std::any_of(zones.begin(), zones.end(), [&](const Eigen::AlignedBox3d &z) { return z.contains(q); });
        }

        bool meetsAny(const std::vector<Eigen::AlignedBox3d> &zones, const Eigen::AlignedBox3d &box)
        {
            return std::any_of(zones.begin(), zones.end(), [&](const Eigen::AlignedBox3d &z) { return z.intersects(box); });
        }
    }  // namespace

    std::vector<SharedFace> findSharedFaces(const std::vector<Cell> &cells, const std::vector<Place> &places,
                                            const LeafIndex &leaves, const std::vector<Eigen::AlignedBox3d> *zones)
    {
        std::vector<SharedFace> faces;
        for (const auto &c : cells)
        {
            if (c.state != Cell::State::Free || places[c.place].kind == Place::Kind::Hole ||
                (zones && !meetsAny(*zones, c.box)))
                continue;
            const std::uint64_t rank = leaves.code(c) * 8;
            for (int a = 0; a < 3; ++a)
                for (int s : {-1, 1})
                {
                    Eigen::Vector3d q = c.box.center();
                    q[a] = (s > 0 ? c.box.max()[a] : c.box.min()[a]) + s * 1e-9;
                    if (zones && !inAny(*zones, q))
                        continue;
                    const Cell *n = leaves.at(q);
                    if (!n || n->state != Cell::State::Free || n->place == c.place ||
                        places[n->place].kind == Place::Kind::Hole || c.place > n->place)
                        continue;
                    SharedFace f;
                    f.placeA = c.place;
                    f.placeB = n->place;
                    f.point = q;
                    f.direction = Eigen::Vector3d::Zero();
                    f.direction[a] = s;
                    f.rank = rank + static_cast<std::uint64_t>(2 * a + (s > 0 ? 1 : 0));
                    faces.push_back(f);
                }
        }
        return faces;
    }

    std::vector<SharedFace> updateSharedFaces(const std::vector<SharedFace> &previous, const std::vector<Cell> &cells,
                                              const std::vector<Place> &places, const LeafIndex &leaves,
                                              const std::vector<Eigen::AlignedBox3d> &zones)
    {
        std::vector<SharedFace> kept;
        kept.reserve(previous.size());
        std::copy_if(previous.begin(), previous.end(), std::back_inserter(kept),
                     [&](const SharedFace &f) { return !inAny(zones, f.point); });
        const std::vector<SharedFace> found = findSharedFaces(cells, places, leaves, &zones);
        std::vector<SharedFace> faces;
        faces.reserve(kept.size() + found.size());
        std::merge(kept.begin(), kept.end(), found.begin(), found.end(), std::back_inserter(faces),
                   [](const SharedFace &a, const SharedFace &b) { return a.rank < b.rank; });
        return faces;
    }
}  // namespace ompl_semantic::detail
