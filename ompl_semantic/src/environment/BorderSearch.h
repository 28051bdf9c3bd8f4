#pragma once
// Internal to FreeSpace::topologicalPath: the coarse plan's search over the border graph.

#include <functional>
#include <limits>
#include <map>
#include <vector>

#include <boost/graph/detail/d_ary_heap.hpp>
#include <boost/property_map/property_map.hpp>

#include "ompl_semantic/environment/FreeSpace.h"

namespace ompl_semantic::detail
{
    /** Dijkstra over the border graph plus a start node s and a goal node g, as Boost.Graph's
        dijkstra_shortest_paths runs it on that graph (its 4-ary heap, its relaxation, the arcs of each node in
        the order they were added: the other borders of each of its places, ascending, then s, then g), so
        that the path, ties included, is the one Boost finds. The arcs are not stored: a place with n borders
        has n (n - 1) / 2 of them. The search ends when g is settled; no later step changes its predecessors.
        One search per object; \a placeCost(place) multiplies the distance crossed in each place. */
    class BorderSearch
    {
    public:
        BorderSearch(const std::vector<Border> &borders, const std::vector<std::vector<int>> &placeBorders,
                     const std::function<double(int)> &placeCost);

        /** The borders of the cheapest path from \a start in \a startPlace to \a goal in \a goalPlace, empty
            if there is none. \throws boost::negative_edge if a place costs less than nothing. */
        std::vector<int> run(const Eigen::Vector3d &start, int startPlace, const Eigen::Vector3d &goal, int goalPlace);

    private:
        enum class Colour : unsigned char
        {
            White,
            Gray,
            Black
        };
        static constexpr double kInf = std::numeric_limits<double>::max();
        using DistanceMap = boost::iterator_property_map<std::vector<double>::iterator, boost::identity_property_map>;
        using HeapIndexMap = boost::iterator_property_map<std::vector<std::size_t>::iterator, boost::identity_property_map>;

        const std::vector<int> &bordersAt(int place) const;
        /** The cost per metre of a place, asked of placeCost once. */
        double cost(int place);
        /** The arcs of border \a u: to the other borders of each of its places, then to s, then to g. */
        void expandBorder(std::size_t u, const Eigen::Vector3d &start, int startPlace, const Eigen::Vector3d &goal,
                          int goalPlace);
        /** Boost's relaxation of the arc u -> v of weight \a w (a white node is discovered even when the arc does
            not improve it). */
        void relax(std::size_t u, std::size_t v, double w);

        const std::vector<Border> &borders_;
        const std::vector<std::vector<int>> &placeBorders_;
        const std::function<double(int)> &placeCost_;
        const std::size_t s_, g_;
        std::map<int, double> costs_;
        std::vector<double> dist_;
        std::vector<std::size_t> pred_;
        std::vector<std::size_t> inHeap_;
        std::vector<Colour> colour_;
        boost::d_ary_heap_indirect<std::size_t, 4, HeapIndexMap, DistanceMap, std::less<double>> queue_;
    };
}  // namespace ompl_semantic::detail
