#include "LeafIndex.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ompl_semantic::detail
{
    LeafIndex::LeafIndex(const std::vector<Cell> &cells, const Eigen::AlignedBox3d &workspace, int maxDepth)
      : cells_(cells), workspace_(workspace), maxDepth_(maxDepth)
    {
        std::vector<std::uint64_t> codes(cells.size());
        for (std::size_t i = 0; i < cells.size(); ++i)  // from the centre, far from any rounding edge
            codes[i] = code(cells[i].box.center(), cells[i].depth);
        order_.resize(cells.size());
        std::iota(order_.begin(), order_.end(), 0);
        if (!std::is_sorted(codes.begin(), codes.end()))  // a depth-first build emits them in order already
            std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return codes[a] < codes[b]; });
        first_.reserve(cells.size());
        for (int i : order_)
            first_.push_back(codes[static_cast<std::size_t>(i)]);
    }

    const Cell *LeafIndex::at(const Eigen::Vector3d &q) const
    {
        if (!workspace_.contains(q) || first_.empty())
            return nullptr;
        const double cells = std::ldexp(1.0, maxDepth_);
        for (int a = 0; a < 3; ++a)  // on the workspace's upper face: no leaf holds it (half-open nodes)
            if (std::floor((q[a] - workspace_.min()[a]) / workspace_.sizes()[a] * cells) >= cells)
                return nullptr;
        auto it = std::upper_bound(first_.begin(), first_.end(), code(q, maxDepth_));
        if (it == first_.begin())
            return nullptr;
        return &cells_[static_cast<std::size_t>(order_[static_cast<std::size_t>(it - first_.begin() - 1)])];
    }

    std::size_t LeafIndex::holding(const Eigen::AlignedBox3d &box, int depth) const
    {
        auto it = std::upper_bound(first_.begin(), first_.end(), code(box.center(), depth));
        return it == first_.begin() ? 0 : static_cast<std::size_t>(it - first_.begin() - 1);
    }

    std::pair<std::size_t, std::size_t> LeafIndex::inside(const Eigen::AlignedBox3d &box, int depth) const
    {
        const std::uint64_t lo = code(box.center(), depth);
        const std::uint64_t hi = lo + (std::uint64_t{1} << (3 * (maxDepth_ - depth)));
        return {static_cast<std::size_t>(std::lower_bound(first_.begin(), first_.end(), lo) - first_.begin()),
                static_cast<std::size_t>(std::lower_bound(first_.begin(), first_.end(), hi) - first_.begin())};
    }

    std::uint64_t LeafIndex::code(const Eigen::Vector3d &q, int depth) const
    {
        const int shift = maxDepth_ - depth;
        return interleave(coordinate(q, 0, depth) << shift, coordinate(q, 1, depth) << shift,
                          coordinate(q, 2, depth) << shift);
    }

    std::uint32_t LeafIndex::coordinate(const Eigen::Vector3d &q, int axis, int depth) const
    {
        const double cells = std::ldexp(1.0, depth);
        const double t = std::floor((q[axis] - workspace_.min()[axis]) / workspace_.sizes()[axis] * cells);
        return static_cast<std::uint32_t>(std::clamp(t, 0.0, cells - 1.0));
    }

    std::uint64_t LeafIndex::interleave(std::uint32_t x, std::uint32_t y, std::uint32_t z)
    {
        // Each coordinate's 21 bits spread to every third bit, x lowest: the octant order of the build.
        const auto spread = [](std::uint64_t v) {
            v &= 0x1fffffULL;
            v = (v | v << 32) & 0x1f00000000ffffULL;
            v = (v | v << 16) & 0x1f0000ff0000ffULL;
            v = (v | v << 8) & 0x100f00f00f00f00fULL;
            v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
            v = (v | v << 2) & 0x1249249249249249ULL;
            return v;
        };
        return spread(x) | spread(y) << 1 | spread(z) << 2;
    }
}  // namespace ompl_semantic::detail
