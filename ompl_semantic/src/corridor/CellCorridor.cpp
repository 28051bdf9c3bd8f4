#include "ompl_semantic/corridor/CellCorridor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>

namespace ompl_semantic
{
    namespace corridor
    {
        namespace
        {
            constexpr int coordinateBits = 19;  // 3 x 19 + depth (5 bits) in one 64-bit key

            /** Distance from \a p to the box (0 inside). */
            double boxDistance(const Eigen::AlignedBox3d &box, const Eigen::Vector3d &p)
            {
                return (p.cwiseMax(box.min()).cwiseMin(box.max()) - p).norm();
            }
        }  // namespace

        PlaceCellGraph::PlaceCellGraph(const FreeSpace &space, const Eigen::AlignedBox3d &workspace, int place)
          : space_(space), workspace_(workspace), place_(place), cells_(space.placeCells(place))
        {
            if (space.maxDepth() > coordinateBits || space.maxDepth() < 0)
                throw std::invalid_argument("a cell corridor needs an octree depth of at most " +
                                            std::to_string(coordinateBits) + ", not " + std::to_string(space.maxDepth()));
            leaves_.reserve(cells_.size());
            for (int c : cells_)
            {
                const Cell &cell = space.cells()[static_cast<std::size_t>(c)];
                std::array<std::int64_t, 3> at = coordinates(cell);
                leaves_.emplace(key(cell.depth, at), c);
                for (int d = cell.depth - 1; d >= 0; --d)
                {
                    for (auto &x : at)
                        x >>= 1;
                    if (!inner_.insert(key(d, at)).second)
                        break;  // its ancestors are in already
                }
            }
        }

        PlaceCellGraph::Key PlaceCellGraph::key(int depth, const std::array<std::int64_t, 3> &at) const
        {
            Key k = static_cast<Key>(depth);
            for (std::int64_t x : at)
                k = (k << coordinateBits) | static_cast<Key>(x);
            return k;
        }

        std::array<std::int64_t, 3> PlaceCellGraph::coordinates(const Cell &cell) const
        {
            std::array<std::int64_t, 3> at{};
            const double n = std::ldexp(1.0, cell.depth);
            for (int a = 0; a < 3; ++a)
                at[static_cast<std::size_t>(a)] = std::llround((cell.box.min()[a] - workspace_.min()[a]) /
                                                               workspace_.sizes()[a] * n);
            return at;
        }

        void PlaceCellGraph::collectFace(int depth, const std::array<std::int64_t, 3> &at, int axis, bool high,
                                         std::vector<int> &out) const
        {
            for (int k = 0; k < 4; ++k)
            {
                std::array<std::int64_t, 3> child{};
                int bit = 0;
                for (int a = 0; a < 3; ++a)
                {
                    std::int64_t offset;
                    if (a == axis)
                        offset = high ? 1 : 0;
                    else
                        offset = (k >> bit++) & 1;
                    child[static_cast<std::size_t>(a)] = 2 * at[static_cast<std::size_t>(a)] + offset;
                }
                const Key ck = key(depth + 1, child);
                if (auto it = leaves_.find(ck); it != leaves_.end())
                    out.push_back(it->second);
                else if (inner_.count(ck))
                    collectFace(depth + 1, child, axis, high, out);
            }
        }

        std::vector<int> PlaceCellGraph::neighbours(int cell) const
        {
            std::vector<int> out;
            const Cell &c = space_.cells()[static_cast<std::size_t>(cell)];
            const std::array<std::int64_t, 3> at = coordinates(c);
            const std::int64_t size = std::int64_t{1} << c.depth;
            for (int axis = 0; axis < 3; ++axis)
                for (int side : {-1, 1})
                {
                    std::array<std::int64_t, 3> n = at;
                    n[static_cast<std::size_t>(axis)] += side;
                    if (n[static_cast<std::size_t>(axis)] < 0 || n[static_cast<std::size_t>(axis)] >= size)
                        continue;
                    const Key nk = key(c.depth, n);
                    if (auto it = leaves_.find(nk); it != leaves_.end())
                    {
                        out.push_back(it->second);
                        continue;
                    }
                    if (inner_.count(nk))
                    {
                        // Finer leaves: those of the neighbour's face that looks at this cell.
                        collectFace(c.depth, n, axis, side < 0, out);
                        continue;
                    }
                    // A coarser leaf holding the neighbour's node, if it is a free cell of the place.
                    std::array<std::int64_t, 3> up = n;
                    for (int d = c.depth - 1; d >= 0; --d)
                    {
                        for (auto &x : up)
                            x >>= 1;
                        if (auto it = leaves_.find(key(d, up)); it != leaves_.end())
                        {
                            out.push_back(it->second);
                            break;
                        }
                        if (inner_.count(key(d, up)))
                            break;  // subdivided there: the neighbour's node is no free cell of the place
                    }
                }
            std::sort(out.begin(), out.end());
            out.erase(std::unique(out.begin(), out.end()), out.end());
            return out;
        }

        std::vector<int> nearestCells(const FreeSpace &space, const PlaceCellGraph &graph, const Eigen::Vector3d &point,
                                      std::size_t k)
        {
            std::vector<std::tuple<double, double, int>> order;
            order.reserve(graph.cells().size());
            for (int c : graph.cells())
            {
                const Eigen::AlignedBox3d &b = space.cells()[static_cast<std::size_t>(c)].box;
                order.emplace_back(boxDistance(b, point), (b.center() - point).norm(), c);
            }
            k = std::min(k, order.size());
            std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(k), order.end());
            std::vector<int> out;
            out.reserve(k);
            for (std::size_t i = 0; i < k; ++i)
                out.push_back(std::get<2>(order[i]));
            return out;
        }

        std::vector<Eigen::Vector3d> findCorridor(const FreeSpace &space, const PlaceCellGraph &graph,
                                                  const CorridorRequest &request, CorridorStats *stats)
        {
            CorridorStats local;
            CorridorStats &st = stats ? *stats : local;
            const std::vector<Cell> &cells = space.cells();
            const std::vector<int> &placeCells = graph.cells();
            if (placeCells.empty())
                return {};

            // Nodes: 0 = from, 1 = to, 2 + i = placeCells[i].
            constexpr int startNode = 0, goalNode = 1;
            const std::size_t n = placeCells.size() + 2;
            std::unordered_map<int, int> nodeOf;
            nodeOf.reserve(placeCells.size());
            for (std::size_t i = 0; i < placeCells.size(); ++i)
                nodeOf.emplace(placeCells[i], static_cast<int>(i + 2));
            std::vector<Eigen::Vector3d> positions(n);
            positions[startNode] = request.from;
            positions[goalNode] = request.to;
            for (std::size_t i = 0; i < placeCells.size(); ++i)
                positions[i + 2] = cells[static_cast<std::size_t>(placeCells[i])].box.center();
            auto position = [&](int v) -> const Eigen::Vector3d & { return positions[static_cast<std::size_t>(v)]; };
            std::vector<signed char> valid(n, 0);  // 0 unknown, 1 valid, -1 invalid
            valid[startNode] = valid[goalNode] = 1;
            auto nodeValid = [&](int v) {
                signed char &s = valid[static_cast<std::size_t>(v)];
                if (s == 0)
                {
                    const Eigen::Vector3d &p = position(v);
                    const Eigen::AlignedBox3d &cell = cells[static_cast<std::size_t>(placeCells[static_cast<std::size_t>(v - 2)])].box;
                    if (!request.bodyBox.isEmpty() &&
                        cell.contains(Eigen::AlignedBox3d(p + request.bodyBox.min(), p + request.bodyBox.max())))
                        s = 1;
                    else
                    {
                        ++st.pointChecks;
                        s = request.pointValid(p) ? 1 : -1;
                    }
                }
                return s > 0;
            };
            // The nearest cells of an end point (the body's own volume there is no free cell, and the centres right
            // next to it may be in collision): in order of distance from the point, until `attach` of them are
            // valid, looking at 8 x `attach` at most.
            auto nearest = [&](const Eigen::Vector3d &p) {
                std::vector<int> out;
                for (int c : nearestCells(space, graph, p, 8 * request.attach))
                    if (out.size() < request.attach && nodeValid(nodeOf.at(c)))
                        out.push_back(nodeOf.at(c));
                std::sort(out.begin(), out.end());
                return out;
            };
            const std::vector<int> startAttach = nearest(request.from), goalAttach = nearest(request.to);
            std::vector<std::vector<int>> adjacency(n);
            std::vector<char> adjacencyDone(n, 0);
            auto neighboursOf = [&](int v) -> const std::vector<int> & {
                if (adjacencyDone[static_cast<std::size_t>(v)])
                    return adjacency[static_cast<std::size_t>(v)];
                std::vector<int> &out = adjacency[static_cast<std::size_t>(v)];
                if (v == startNode)
                    out = startAttach;
                else if (v != goalNode)
                {
                    for (int c : graph.neighbours(placeCells[static_cast<std::size_t>(v - 2)]))
                        out.push_back(nodeOf.at(c));
                    if (std::binary_search(goalAttach.begin(), goalAttach.end(), v))
                        out.push_back(goalNode);
                }
                adjacencyDone[static_cast<std::size_t>(v)] = 1;
                return out;
            };

            auto edgeKey = [](int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); };
            std::unordered_set<std::uint64_t> invalidEdges, validEdges;

            const double inf = std::numeric_limits<double>::infinity();
            std::vector<double> g(n, inf);
            std::vector<int> parent(n, -1);
            std::vector<char> closed(n, 0);
            const Eigen::Vector3d goal = request.to;
            const double greed = std::max(1.0, request.greed);
            while (!request.stop())
            {
                // A* over the valid nodes and the edges not known invalid.
                ++st.searches;
                std::fill(g.begin(), g.end(), inf);
                std::fill(parent.begin(), parent.end(), -1);
                std::fill(closed.begin(), closed.end(), 0);
                using Entry = std::pair<double, int>;  // (f, node): ties by node index
                std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
                g[startNode] = 0.0;
                open.emplace(greed * (request.from - goal).norm(), startNode);
                bool reached = false;
                std::size_t sinceStop = 0;
                while (!open.empty())
                {
                    const int u = open.top().second;
                    open.pop();
                    if (closed[static_cast<std::size_t>(u)])
                        continue;
                    closed[static_cast<std::size_t>(u)] = 1;
                    ++st.expanded;
                    if (u == goalNode)
                    {
                        reached = true;
                        break;
                    }
                    if (++sinceStop == 64)
                    {
                        sinceStop = 0;
                        if (request.stop())
                            return {};
                    }
                    const Eigen::Vector3d &pu = position(u);
                    for (int v : neighboursOf(u))
                    {
                        if (closed[static_cast<std::size_t>(v)] || invalidEdges.count(edgeKey(u, v)) || !nodeValid(v))
                            continue;
                        const Eigen::Vector3d &pv = position(v);
                        const double cost = g[static_cast<std::size_t>(u)] + (pv - pu).norm();
                        if (cost < g[static_cast<std::size_t>(v)])
                        {
                            g[static_cast<std::size_t>(v)] = cost;
                            parent[static_cast<std::size_t>(v)] = u;
                            open.emplace(cost + greed * (pv - goal).norm(), v);
                        }
                    }
                }
                if (!reached)
                    return {};
                std::vector<int> nodes;
                for (int v = goalNode; v != -1; v = parent[static_cast<std::size_t>(v)])
                    nodes.push_back(v);
                std::reverse(nodes.begin(), nodes.end());
                // Check every segment of the path (a segment costs about what a search step does); the invalid ones
                // are removed and the search runs again.
                bool allValid = true;
                for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
                {
                    const std::uint64_t k = edgeKey(nodes[i], nodes[i + 1]);
                    if (validEdges.count(k))
                        continue;
                    if (request.stop())
                        return {};
                    ++st.segmentChecks;
                    if (request.segmentValid(position(nodes[i]), position(nodes[i + 1]), nodes[i] == startNode))
                        validEdges.insert(k);
                    else
                    {
                        invalidEdges.insert(k);
                        allValid = false;
                    }
                }
                if (!allValid)
                    continue;
                // Greedy shortcuts: from each kept point, the farthest later point in a valid straight segment.
                std::vector<Eigen::Vector3d> points;
                for (int v : nodes)
                    points.push_back(position(v));
                std::vector<Eigen::Vector3d> out{points.front()};
                std::size_t i = 0;
                while (i + 1 < points.size())
                {
                    std::size_t next = i + 1;
                    for (std::size_t j = points.size() - 1; j > i + 1 && !request.stop(); --j)
                    {
                        ++st.segmentChecks;
                        if (request.segmentValid(points[i], points[j], i == 0))
                        {
                            next = j;
                            break;
                        }
                    }
                    out.push_back(points[next]);
                    i = next;
                }
                return out;
            }
            return {};
        }
    }  // namespace corridor
}  // namespace ompl_semantic
