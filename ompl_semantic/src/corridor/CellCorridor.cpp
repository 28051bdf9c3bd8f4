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

        namespace
        {
            constexpr int startNode = 0, goalNode = 1;

            using EdgeSet = std::unordered_set<std::uint64_t>;

            std::uint64_t edgeKey(int a, int b)
            {
                return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
            }

            /** The graph a corridor is searched in: node 0 is the request's \a from, node 1 its \a to, node 2 + i the
                centre of the place's i-th free cell. Whether a node is valid and which nodes are its neighbours are
                found on first use. */
            class CorridorGraph
            {
            public:
                CorridorGraph(const FreeSpace &space, const PlaceCellGraph &graph, const CorridorRequest &request,
                              CorridorStats &stats)
                  : space_(space), graph_(graph), request_(request), stats_(stats), positions_(graph.cells().size() + 2),
                    valid_(positions_.size(), 0), adjacency_(positions_.size()), adjacencyDone_(positions_.size(), 0)
                {
                    const std::vector<int> &cells = graph.cells();
                    nodeOf_.reserve(cells.size());
                    for (std::size_t i = 0; i < cells.size(); ++i)
                        nodeOf_.emplace(cells[i], static_cast<int>(i + 2));
                    positions_[startNode] = request.from;
                    positions_[goalNode] = request.to;
                    for (std::size_t i = 0; i < cells.size(); ++i)
                        positions_[i + 2] = space.cells()[static_cast<std::size_t>(cells[i])].box.center();
                    valid_[startNode] = valid_[goalNode] = 1;
                    startAttach_ = attachments(request.from);
                    goalAttach_ = attachments(request.to);
                }

                std::size_t size() const { return positions_.size(); }
                const Eigen::Vector3d &position(int v) const { return positions_[static_cast<std::size_t>(v)]; }

                /** The body is collision-free at the node: known without a check when its box there lies inside the
                    node's free cell, else asked of the request once. */
                bool valid(int v)
                {
                    signed char &s = valid_[static_cast<std::size_t>(v)];
                    if (s == 0)
                    {
                        const Eigen::Vector3d &p = position(v);
                        const Eigen::AlignedBox3d &cell =
                            space_.cells()[static_cast<std::size_t>(graph_.cells()[static_cast<std::size_t>(v - 2)])].box;
                        if (!request_.bodyBox.isEmpty() &&
                            cell.contains(Eigen::AlignedBox3d(p + request_.bodyBox.min(), p + request_.bodyBox.max())))
                            s = 1;
                        else
                        {
                            ++stats_.pointChecks;
                            s = request_.pointValid(p) ? 1 : -1;
                        }
                    }
                    return s > 0;
                }

                /** The start joins its attachment cells, a cell its face neighbours (and the goal if it is one of the
                    goal's attachment cells); the goal leads nowhere. */
                const std::vector<int> &neighbours(int v)
                {
                    std::vector<int> &out = adjacency_[static_cast<std::size_t>(v)];
                    if (adjacencyDone_[static_cast<std::size_t>(v)])
                        return out;
                    if (v == startNode)
                        out = startAttach_;
                    else if (v != goalNode)
                    {
                        for (int c : graph_.neighbours(graph_.cells()[static_cast<std::size_t>(v - 2)]))
                            out.push_back(nodeOf_.at(c));
                        if (std::binary_search(goalAttach_.begin(), goalAttach_.end(), v))
                            out.push_back(goalNode);
                    }
                    adjacencyDone_[static_cast<std::size_t>(v)] = 1;
                    return out;
                }

            private:
                /** The nearest cells of an end point (the body's own volume there is no free cell, and the centres right
                    next to it may be in collision): in order of distance from the point, until `attach` of them are
                    valid, looking at 8 x `attach` at most. */
                std::vector<int> attachments(const Eigen::Vector3d &p)
                {
                    std::vector<int> out;
                    for (int c : nearestCells(space_, graph_, p, 8 * request_.attach))
                        if (out.size() < request_.attach && valid(nodeOf_.at(c)))
                            out.push_back(nodeOf_.at(c));
                    std::sort(out.begin(), out.end());
                    return out;
                }

                const FreeSpace &space_;
                const PlaceCellGraph &graph_;
                const CorridorRequest &request_;
                CorridorStats &stats_;
                std::unordered_map<int, int> nodeOf_;
                std::vector<Eigen::Vector3d> positions_;
                std::vector<signed char> valid_;  ///< 0 unknown, 1 valid, -1 invalid
                std::vector<std::vector<int>> adjacency_;
                std::vector<char> adjacencyDone_;
                std::vector<int> startAttach_, goalAttach_;
            };

            /** Weighted A* from the start to the goal node over the valid nodes and the edges not known invalid; the
                nodes of the path found, empty when there is none or the request stopped. */
            std::vector<int> searchPath(CorridorGraph &graph, const CorridorRequest &request, const EdgeSet &invalidEdges,
                                        CorridorStats &st)
            {
                const double inf = std::numeric_limits<double>::infinity();
                std::vector<double> g(graph.size(), inf);
                std::vector<int> parent(graph.size(), -1);
                std::vector<char> closed(graph.size(), 0);
                const Eigen::Vector3d goal = request.to;
                const double greed = std::max(1.0, request.greed);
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
                    const Eigen::Vector3d &pu = graph.position(u);
                    for (int v : graph.neighbours(u))
                    {
                        if (closed[static_cast<std::size_t>(v)] || invalidEdges.count(edgeKey(u, v)) || !graph.valid(v))
                            continue;
                        const Eigen::Vector3d &pv = graph.position(v);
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
                return nodes;
            }

            enum class Segments
            {
                Valid,
                Invalid,  ///< at least one, now in the invalid edges
                Stopped
            };

            /** Checks every segment of the path not known valid (a segment costs about what a search step does) and
                records each answer. */
            Segments checkSegments(const CorridorGraph &graph, const CorridorRequest &request, const std::vector<int> &nodes,
                                   EdgeSet &validEdges, EdgeSet &invalidEdges, CorridorStats &st)
            {
                Segments result = Segments::Valid;
                for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
                {
                    const std::uint64_t k = edgeKey(nodes[i], nodes[i + 1]);
                    if (validEdges.count(k))
                        continue;
                    if (request.stop())
                        return Segments::Stopped;
                    ++st.segmentChecks;
                    if (request.segmentValid(graph.position(nodes[i]), graph.position(nodes[i + 1]), nodes[i] == startNode))
                        validEdges.insert(k);
                    else
                    {
                        invalidEdges.insert(k);
                        result = Segments::Invalid;
                    }
                }
                return result;
            }

            /** Greedy shortcuts: from each kept point, the farthest later point in a valid straight segment. */
            std::vector<Eigen::Vector3d> shortcut(const std::vector<Eigen::Vector3d> &points, const CorridorRequest &request,
                                                  CorridorStats &st)
            {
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
        }  // namespace

        std::vector<Eigen::Vector3d> findCorridor(const FreeSpace &space, const PlaceCellGraph &graph,
                                                  const CorridorRequest &request, CorridorStats *stats)
        {
            CorridorStats local;
            CorridorStats &st = stats ? *stats : local;
            if (graph.cells().empty())
                return {};
            CorridorGraph nodes(space, graph, request, st);
            EdgeSet invalidEdges, validEdges;
            // Lazy search: the path through the valid nodes, then its segments; an invalid one is removed and the
            // search runs again.
            while (!request.stop())
            {
                ++st.searches;
                const std::vector<int> path = searchPath(nodes, request, invalidEdges, st);
                if (path.empty())
                    return {};
                const Segments segments = checkSegments(nodes, request, path, validEdges, invalidEdges, st);
                if (segments == Segments::Stopped)
                    return {};
                if (segments == Segments::Invalid)
                    continue;
                std::vector<Eigen::Vector3d> points;
                for (int v : path)
                    points.push_back(nodes.position(v));
                return shortcut(points, request, st);
            }
            return {};
        }
    }  // namespace corridor
}  // namespace ompl_semantic
