#pragma once
// Internal to FreeSpace: the octree's leaves in Morton order, for "which leaf holds this point" and "which
// leaves lie in this node".

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/FreeSpace.h"

namespace ompl_semantic::detail
{
    /** The leaves of an octree over \a workspace (a partition of it, at depths up to \a maxDepth), sorted by the
        Morton code of their lowest finest cell (the order in which a depth-first build with children in octant
        order emits them). A node covers one contiguous range of finest codes, so the leaf that holds a point is
        the last one whose first code is not above the point's, and the leaves inside a node are one run of the
        order: each a binary search in a flat array. */
    class LeafIndex
    {
    public:
        LeafIndex(const std::vector<Cell> &cells, const Eigen::AlignedBox3d &workspace, int maxDepth);

        /** The leaf that holds \a q, or nullptr outside the workspace. */
        const Cell *at(const Eigen::Vector3d &q) const;

        /** The leaf that holds the lowest finest cell of the node \a box at \a depth: the node itself or an
            ancestor if its depth is at most \a depth, else the first of the leaves inside the node. */
        std::size_t holding(const Eigen::AlignedBox3d &box, int depth) const;
        /** The positions [first, last) of the leaves inside the node \a box at \a depth. */
        std::pair<std::size_t, std::size_t> inside(const Eigen::AlignedBox3d &box, int depth) const;
        /** The Morton code of the lowest finest cell of leaf \a c: its rank in octree order. */
        std::uint64_t code(const Cell &c) const { return code(c.box.center(), c.depth); }
        /** The index, in the cells given to the constructor, of the leaf at position \a position. */
        int cell(std::size_t position) const { return order_[position]; }

    private:
        /** The first finest code of the node at \a depth that holds \a q. */
        std::uint64_t code(const Eigen::Vector3d &q, int depth) const;
        /** The integer coordinate along \a axis, at depth \a depth, of the node holding \a q (clamped to the
            workspace). */
        std::uint32_t coordinate(const Eigen::Vector3d &q, int axis, int depth) const;
        static std::uint64_t interleave(std::uint32_t x, std::uint32_t y, std::uint32_t z);

        const std::vector<Cell> &cells_;
        Eigen::AlignedBox3d workspace_;
        int maxDepth_;
        std::vector<std::uint64_t> first_;  ///< ascending: the first finest code of each leaf
        std::vector<int> order_;            ///< the index in cells_ of the leaf of first_[i]
    };
}  // namespace ompl_semantic::detail
