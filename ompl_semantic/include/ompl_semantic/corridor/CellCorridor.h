#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/FreeSpace.h"

namespace ompl_semantic
{
    namespace corridor
    {
        /** \brief The face adjacency of the free cells of one place of a FreeSpace (geometric layer of the free
            space). The octree keeps its leaves only; two leaves are neighbours when they share a patch of a face
            of positive area, whatever their depths. Built on demand for one place: its cells, and every octree
            node above them, are hashed by (depth, integer coordinates). Uses nothing of OMPL. */
        class PlaceCellGraph
        {
        public:
            PlaceCellGraph(const FreeSpace &space, const Eigen::AlignedBox3d &workspace, int place);

            int place() const { return place_; }
            /** \brief The place's free cells (indices into FreeSpace::cells()), ascending. */
            const std::vector<int> &cells() const { return cells_; }
            /** \brief The free cells of the place that share a face patch with cell \a cell (an index into
                FreeSpace::cells()), ascending. */
            std::vector<int> neighbours(int cell) const;

        private:
            using Key = std::uint64_t;
            Key key(int depth, const std::array<std::int64_t, 3> &at) const;
            std::array<std::int64_t, 3> coordinates(const Cell &cell) const;
            /** Collects the leaves of the place inside octree node (depth, at) that touch its face on \a axis at
                the \a high side (or the low side). */
            void collectFace(int depth, const std::array<std::int64_t, 3> &at, int axis, bool high,
                             std::vector<int> &out) const;

            const FreeSpace &space_;
            Eigen::AlignedBox3d workspace_;
            int place_;
            std::vector<int> cells_;
            std::unordered_map<Key, int> leaves_;  ///< a free cell of the place, by its octree key
            std::unordered_set<Key> inner_;       ///< octree nodes above at least one of them
        };

        /** \brief What a corridor search needs from its caller. Points are positions of the moving body's origin;
            the caller fixes its orientation (GTO: the key configuration's). */
        struct CorridorRequest
        {
            Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
            /** \brief The body at this position is collision-free (asked once per cell centre). */
            std::function<bool(const Eigen::Vector3d &)> pointValid;
            /** \brief The motion between two positions is collision-free; \a fromStart when \a a is \a from (the
                caller may move from its own start state there, e.g. rotating on the way). */
            std::function<bool(const Eigen::Vector3d &a, const Eigen::Vector3d &b, bool fromStart)> segmentValid;
            /** \brief True when the search must end (the planner's termination condition). */
            std::function<bool()> stop;
            /** \brief The body's bounding box relative to its origin, in the corridor's orientation: a body whose box
                at a cell's centre lies inside that free cell touches nothing, and pointValid is not asked. */
            Eigen::AlignedBox3d bodyBox;
            /** \brief \a from and \a to join the graph through this many nearest cells of the place each. */
            std::size_t attach = 8;
            /** \brief Weight of the heuristic (weighted A*, at least 1): a path at most this many times the
                shortest through the valid cells, after far fewer cells are looked at; shortcuts then straighten it. */
            double greed = 2.0;
        };

        /** \brief What one search did. */
        struct CorridorStats
        {
            std::size_t searches = 0;      ///< graph searches (one more after each invalid segment found)
            std::size_t expanded = 0;      ///< nodes expanded, over all searches
            std::size_t pointChecks = 0;   ///< pointValid calls
            std::size_t segmentChecks = 0; ///< segmentValid calls, shortcutting included
        };

        /** \brief The \a k free cells of the graph's place nearest \a point (by the distance from the point to the
            cell, then to its centre), nearest first, as indices into FreeSpace::cells(). */
        std::vector<int> nearestCells(const FreeSpace &space, const PlaceCellGraph &graph, const Eigen::Vector3d &point,
                                      std::size_t k);

        /** \brief A sequence of positions from \a request.from to \a request.to through the centres of the place's
            free cells, every consecutive pair joined by a valid segment, shortcut greedily; empty if the request
            stopped or none exists in the graph. Lazy search: A* (Euclidean lengths, so the heuristic is exact
            on a straight line) over the cells whose centre is valid, checking the segments of the path found
            only, removing an invalid one and searching again. Deterministic: ties break by cell index. */
        std::vector<Eigen::Vector3d> findCorridor(const FreeSpace &space, const PlaceCellGraph &graph,
                                                  const CorridorRequest &request, CorridorStats *stats = nullptr);
    }  // namespace corridor
}  // namespace ompl_semantic
