#include "PlaceGrid.h"

#include <algorithm>
#include <cmath>

namespace ompl_semantic::detail
{
    template <typename F>
    void PlaceGrid::forEachBucket(const Eigen::AlignedBox3d &b, F &&f) const
    {
        if (b.isEmpty() || !b.intersects(box_))
            return;
        const std::array<long, 3> k0 = key(b.min()), k1 = key(b.max());
        for (long x = k0[0]; x <= k1[0]; ++x)
            for (long y = k0[1]; y <= k1[1]; ++y)
                for (long z = k0[2]; z <= k1[2]; ++z)
                    f(index({x, y, z}));
    }

    PlaceGrid::PlaceGrid(const std::vector<Place> &places, const Eigen::AlignedBox3d &workspace)
    {
        bounds_.reserve(places.size());
        for (const auto &p : places)
            bounds_.push_back(p.worldBounds());
        // The grown box: Place::contains() decides in the place's frame, and a point it accepts may lie
        // outside the world box computed through the pose by a rounding error.
        const double grow = 1e-9 * std::max(workspace.sizes().maxCoeff(), 1e-12);
        box_ = workspace;
        for (std::size_t i = 1; i < places.size(); ++i)
            if (!bounds_[i].isEmpty())
                box_.extend(bounds_[i]);
        box_.min().array() -= grow;
        box_.max().array() += grow;
        // About eight buckets per place, cells of equal sides.
        const Eigen::Vector3d size = box_.sizes();
        const double target = 8.0 * static_cast<double>(std::max<std::size_t>(places.size(), 1));
        const double cell = std::cbrt(size.prod() / target);
        std::size_t total = 1;
        for (int a = 0; a < 3; ++a)
        {
            dims_[a] = static_cast<long>(std::clamp(std::ceil(size[a] / std::max(cell, 1e-12)), 1.0, 256.0));
            cell_[a] = size[a] / static_cast<double>(dims_[a]);
            total *= static_cast<std::size_t>(dims_[a]);
        }
        buckets_.resize(total);
        for (std::size_t i = 1; i < places.size(); ++i)
        {
            if (bounds_[i].isEmpty())
                continue;
            Eigen::AlignedBox3d b = bounds_[i];
            b.min().array() -= grow;
            b.max().array() += grow;
            forEachBucket(b, [&](std::size_t c) { buckets_[c].push_back(static_cast<int>(i)); });
        }
        stamp_.assign(places.size(), 0);
    }

    bool PlaceGrid::candidatesAt(const Eigen::Vector3d &p, const std::vector<int> *&out) const
    {
        if (!box_.contains(p))
            return false;
        out = &buckets_[index(key(p))];
        return true;
    }

    const std::vector<int> &PlaceGrid::candidatesIn(const Eigen::AlignedBox3d &box) const
    {
        found_.clear();
        ++round_;
        forEachBucket(box, [&](std::size_t c) {
            for (int i : buckets_[c])
                if (stamp_[static_cast<std::size_t>(i)] != round_)
                {
                    stamp_[static_cast<std::size_t>(i)] = round_;
                    found_.push_back(i);
                }
        });
        std::sort(found_.begin(), found_.end());
        return found_;
    }

    std::array<long, 3> PlaceGrid::key(const Eigen::Vector3d &p) const
    {
        std::array<long, 3> k{};
        for (int a = 0; a < 3; ++a)
            k[a] = static_cast<long>(
                std::clamp(std::floor((p[a] - box_.min()[a]) / cell_[a]), 0.0, static_cast<double>(dims_[a] - 1)));
        return k;
    }

    std::size_t PlaceGrid::index(const std::array<long, 3> &k) const
    {
        return static_cast<std::size_t>((k[0] * dims_[1] + k[1]) * dims_[2] + k[2]);
    }
}  // namespace ompl_semantic::detail
