#include "ompl_semantic/environment/FreeSpace.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <array>
#include <map>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>

#include "ompl_semantic/environment/CollisionWorld.h"

namespace ompl_semantic
{
    namespace
    {
        /** The places (other than the default one) bucketed on a uniform grid over the workspace by their world
            bounding boxes, so that finding the places at a point or in a box looks at the few places nearby
            instead of all of them: the octree asks this at every cell. Candidates come in ascending place index,
            each once; the caller applies the exact test. */
        class PlaceGrid
        {
        public:
            PlaceGrid(const std::vector<Place> &places, const Eigen::AlignedBox3d &workspace)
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
                    dims_[a] = std::clamp(static_cast<long>(std::ceil(size[a] / std::max(cell, 1e-12))), 1L, 256L);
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

            const Eigen::AlignedBox3d &bounds(int place) const { return bounds_[static_cast<std::size_t>(place)]; }

            /** The places whose grown box holds \a p (and some others near it); false if \a p lies outside the
                grid, where the caller must look at every place. */
            bool candidatesAt(const Eigen::Vector3d &p, const std::vector<int> *&out) const
            {
                if (!box_.contains(p))
                    return false;
                out = &buckets_[index(key(p))];
                return true;
            }

            /** The places whose grown box meets \a box, ascending. */
            const std::vector<int> &candidatesIn(const Eigen::AlignedBox3d &box) const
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

        private:
            std::array<long, 3> key(const Eigen::Vector3d &p) const
            {
                std::array<long, 3> k{};
                for (int a = 0; a < 3; ++a)
                    k[a] = std::clamp(static_cast<long>(std::floor((p[a] - box_.min()[a]) / cell_[a])), 0L, dims_[a] - 1);
                return k;
            }
            std::size_t index(const std::array<long, 3> &k) const
            {
                return static_cast<std::size_t>((k[0] * dims_[1] + k[1]) * dims_[2] + k[2]);
            }
            template <typename F>
            void forEachBucket(const Eigen::AlignedBox3d &b, F &&f) const
            {
                if (b.isEmpty() || !b.intersects(box_))
                    return;
                const std::array<long, 3> k0 = key(b.min()), k1 = key(b.max());
                for (long x = k0[0]; x <= k1[0]; ++x)
                    for (long y = k0[1]; y <= k1[1]; ++y)
                        for (long z = k0[2]; z <= k1[2]; ++z)
                            f(index({x, y, z}));
            }
            std::vector<Eigen::AlignedBox3d> bounds_;
            Eigen::AlignedBox3d box_;
            std::array<long, 3> dims_{1, 1, 1};
            Eigen::Vector3d cell_ = Eigen::Vector3d::Ones();
            std::vector<std::vector<int>> buckets_;
            mutable std::vector<unsigned> stamp_;
            mutable unsigned round_ = 0;
            mutable std::vector<int> found_;
        };
    }  // namespace

    struct FreeSpace::Impl
    {
        std::vector<std::shared_ptr<CollisionBody>> bodies;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
        fcl::DynamicAABBTreeCollisionManagerd manager;
        std::unique_ptr<PlaceGrid> places;
        std::vector<std::vector<int>> placeCells;    ///< free cells of each place, ascending
        std::vector<std::vector<int>> placeBorders;  ///< borders of each place, ascending
    };

    FreeSpace::FreeSpace(const Scene &scene, int maxDepth) : FreeSpace(scene, maxDepth, makeSceneBodies(scene))
    {
    }

    FreeSpace::FreeSpace(const Scene &scene, int maxDepth, std::vector<std::shared_ptr<CollisionBody>> bodies)
      : scene_(scene), maxDepth_(maxDepth), impl_(std::make_shared<Impl>())
    {
        for (auto &cb : bodies)
        {
            auto obj = std::make_unique<fcl::CollisionObjectd>(cb->geometry, cb->pose.linear(), cb->pose.translation());
            obj->computeAABB();
            impl_->manager.registerObject(obj.get());
            impl_->objects.push_back(std::move(obj));
            impl_->bodies.push_back(cb);
        }
        impl_->manager.setup();
        impl_->places = std::make_unique<PlaceGrid>(scene.places, scene.workspace);
        subdivide(scene.workspace, 0);
        impl_->placeCells.resize(scene.places.size());
        for (std::size_t i = 0; i < cells_.size(); ++i)
            if (cells_[i].state == Cell::State::Free && cells_[i].place >= 0 &&
                cells_[i].place < static_cast<int>(scene.places.size()))
                impl_->placeCells[static_cast<std::size_t>(cells_[i].place)].push_back(static_cast<int>(i));
        deriveBorders();
    }

    int FreeSpace::placeAt(const Eigen::Vector3d &p) const
    {
        const std::vector<int> *candidates = nullptr;
        if (!impl_->places->candidatesAt(p, candidates))
        {
            for (std::size_t i = 1; i < scene_.places.size(); ++i)
                if (scene_.places[i].contains(p))
                    return static_cast<int>(i);
            return 0;
        }
        for (int i : *candidates)  // ascending: the first place that contains p, as in a scan of all
            if (scene_.places[static_cast<std::size_t>(i)].contains(p))
                return i;
        return 0;
    }

    void FreeSpace::subdivide(const Eigen::AlignedBox3d &box, int depth)
    {
        const Eigen::Vector3d size = box.sizes(), center = box.center();
        auto geom = std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
        fcl::CollisionObjectd obj(geom, Eigen::Matrix3d::Identity(), center);
        obj.computeAABB();
        fcl::DefaultCollisionData<double> data;
        impl_->manager.collide(&obj, &data, fcl::DefaultCollisionFunction<double>);
        Cell::State state = Cell::State::Free;
        if (data.result.isCollision())
            state = Cell::State::Mixed;
        else
            for (const auto &b : impl_->bodies)
                if (b->inside->contains(b->inversePose * center))
                {
                    state = Cell::State::Occupied;
                    break;
                }
        bool split = depth < maxDepth_ && state == Cell::State::Mixed;
        int place = -1;
        if (state == Cell::State::Free)
        {
            place = placeAt(center);
            if (depth < maxDepth_)
            {
                // A free cell that straddles a place boundary is refined so that labels follow the regions.
                for (int k = 0; k < 8 && !split; ++k)
                {
                    const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
                    const Eigen::Vector3d q = center + 0.999 * (corner - center);
                    if (placeAt(q) != place)
                        split = true;
                }
                if (!split)
                    for (int i : impl_->places->candidatesIn(box))
                    {
                        const Eigen::AlignedBox3d &bounds = impl_->places->bounds(i);
                        if (bounds.intersects(box) && !bounds.contains(box) && place != i &&
                            bounds.intersection(box).volume() > 0.0)
                        {
                            split = true;
                            break;
                        }
                    }
            }
        }
        if (split)
        {
            for (int k = 0; k < 8; ++k)
            {
                Eigen::Vector3d lo = box.min(), hi = center;
                for (int a = 0; a < 3; ++a)
                    if (k & (1 << a))
                    {
                        lo[a] = center[a];
                        hi[a] = box.max()[a];
                    }
                subdivide(Eigen::AlignedBox3d(lo, hi), depth + 1);
            }
            return;
        }
        Cell c;
        c.box = box;
        c.state = state;
        c.depth = depth;
        c.place = place;
        cells_.push_back(c);
    }

    std::vector<int> FreeSpace::placeCells(int place) const
    {
        if (place < 0 || place >= static_cast<int>(impl_->placeCells.size()))
            return {};
        return impl_->placeCells[static_cast<std::size_t>(place)];
    }

    double FreeSpace::placeVolume(int place) const
    {
        double v = 0.0;
        for (int i : placeCells(place))
            v += cells_[i].box.volume();
        return v;
    }

    std::size_t FreeSpace::count(Cell::State state) const
    {
        std::size_t n = 0;
        for (const auto &c : cells_)
            n += c.state == state ? 1 : 0;
        return n;
    }

    std::vector<int> FreeSpace::bordersOf(int place) const
    {
        if (place < 0 || place >= static_cast<int>(impl_->placeBorders.size()))
            return {};
        return impl_->placeBorders[static_cast<std::size_t>(place)];
    }

    void FreeSpace::deriveBorders()
    {
        const auto &places = scene_.places;
        std::map<std::pair<int, int>, int> seen;
        auto nameOf = [&](int a, int b) {
            std::string n = "B_" + places[a].name + "_" + places[b].name;
            int k = seen[{a, b}]++;
            return k == 0 ? n : n + "_" + std::to_string(k + 1);
        };
        // Hole openings are exact: they follow from the parametric hole.
        for (std::size_t i = 1; i < places.size(); ++i)
        {
            const Place &p = places[i];
            if (p.kind != Place::Kind::Hole)
                continue;
            struct Mouth
            {
                Eigen::Vector3d center, out;
            };
            std::vector<Mouth> mouths = {{p.openingCenter(), p.openingDirection()}};
            if (p.throughHole)
                mouths.push_back({p.floorCenter(), -p.openingDirection()});
            for (const auto &m : mouths)
            {
                const double eps = 1e-4 * scene_.workspace.sizes().maxCoeff();
                int outside = 0;
                const Eigen::Vector3d probe = m.center + m.out * eps;
                // The last place other than the hole that holds the probe.
                const std::vector<int> *candidates = nullptr;
                if (impl_->places->candidatesAt(probe, candidates))
                {
                    for (int j : *candidates)
                        if (j != static_cast<int>(i) && places[static_cast<std::size_t>(j)].contains(probe))
                            outside = j;
                }
                else
                    for (std::size_t j = 1; j < places.size(); ++j)
                        if (j != i && places[j].contains(probe))
                            outside = static_cast<int>(j);
                Border b;
                b.placeA = outside;
                b.placeB = static_cast<int>(i);
                b.name = nameOf(b.placeA, b.placeB);
                b.center = m.center;
                b.normal = -m.out;  // from outside into the hole
                b.extent = p.section->circumradius();
                b.opening = true;
                b.body = p.body;
                borders_.push_back(b);
            }
        }
        // Other adjacencies follow from the octree: free cells of two places that share a face.
        std::map<std::pair<int, int>, std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>> faces;
        // Leaves keyed by (depth, integer coordinates at that depth) for an O(depth log n) point lookup.
        const Eigen::Vector3d wsMin = scene_.workspace.min(), wsSize = scene_.workspace.sizes();
        auto keyOf = [&](const Eigen::Vector3d &q, int d) {
            const double cells = std::ldexp(1.0, d);
            std::array<long, 4> k{d, 0, 0, 0};
            for (int a = 0; a < 3; ++a)
                k[a + 1] = static_cast<long>(std::floor((q[a] - wsMin[a]) / wsSize[a] * cells));
            return k;
        };
        std::map<std::array<long, 4>, const Cell *> index;
        for (const auto &c : cells_)
            index[keyOf(c.box.center(), c.depth)] = &c;
        auto leafAt = [&](const Eigen::Vector3d &q) -> const Cell * {
            if (!scene_.workspace.contains(q))
                return nullptr;
            for (int d = maxDepth_; d >= 0; --d)
            {
                auto it = index.find(keyOf(q, d));
                if (it != index.end())
                    return it->second;
            }
            return nullptr;
        };
        bool anyRegion = false;
        for (std::size_t i = 1; i < places.size(); ++i)
            anyRegion = anyRegion || places[i].kind != Place::Kind::Hole;
        if (anyRegion)
            for (const auto &c : cells_)
            {
                if (c.state != Cell::State::Free || places[c.place].kind == Place::Kind::Hole)
                    continue;
                for (int a = 0; a < 3; ++a)
                    for (int s : {-1, 1})
                    {
                        Eigen::Vector3d q = c.box.center();
                        q[a] = (s > 0 ? c.box.max()[a] : c.box.min()[a]) + s * 1e-9;
                        const Cell *n = leafAt(q);
                        if (!n || n->state != Cell::State::Free || n->place == c.place ||
                            places[n->place].kind == Place::Kind::Hole || c.place > n->place)
                            continue;
                        Eigen::Vector3d dir = Eigen::Vector3d::Zero();
                        dir[a] = s;
                        faces[{c.place, n->place}].emplace_back(q, dir);
                    }
            }
        for (const auto &[key, list] : faces)
        {
            Border b;
            b.placeA = key.first;
            b.placeB = key.second;
            b.name = nameOf(b.placeA, b.placeB);
            Eigen::Vector3d c = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
            for (const auto &f : list)
            {
                c += f.first;
                n += f.second;
            }
            b.center = c / static_cast<double>(list.size());
            b.normal = n.norm() > 1e-12 ? n.normalized() : Eigen::Vector3d::UnitZ();
            for (const auto &f : list)
                b.extent = std::max(b.extent, (f.first - b.center).norm());
            borders_.push_back(b);
        }
        impl_->placeBorders.assign(places.size(), {});
        for (std::size_t i = 0; i < borders_.size(); ++i)
        {
            const Border &b = borders_[i];
            for (int p : {b.placeA, b.placeB})
                if (p >= 0 && p < static_cast<int>(places.size()) &&
                    (impl_->placeBorders[static_cast<std::size_t>(p)].empty() ||
                     impl_->placeBorders[static_cast<std::size_t>(p)].back() != static_cast<int>(i)))
                    impl_->placeBorders[static_cast<std::size_t>(p)].push_back(static_cast<int>(i));
        }
        // Graph arcs: every pair of borders of the same place.
        for (std::size_t p = 0; p < places.size(); ++p)
        {
            const auto &bs = impl_->placeBorders[p];
            for (std::size_t i = 0; i < bs.size(); ++i)
                for (std::size_t j = i + 1; j < bs.size(); ++j)
                    edges_.push_back({bs[i], bs[j], static_cast<int>(p),
                                      (borders_[bs[i]].center - borders_[bs[j]].center).norm()});
        }
    }

    std::vector<int> FreeSpace::topologicalPath(const Eigen::Vector3d &start, int startPlace, const Eigen::Vector3d &goal,
                                                int goalPlace, const std::function<double(int)> &placeCost) const
    {
        if (startPlace == goalPlace)
            return {-1};
        using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                            boost::property<boost::edge_weight_t, double>>;
        const int n = static_cast<int>(borders_.size());
        const int s = n, g = n + 1;
        Graph graph(n + 2);
        for (const auto &e : edges_)
            boost::add_edge(e.from, e.to, e.distance * placeCost(e.place), graph);
        for (int b : bordersOf(startPlace))
            boost::add_edge(s, b, (borders_[b].center - start).norm() * placeCost(startPlace), graph);
        for (int b : bordersOf(goalPlace))
            boost::add_edge(b, g, (borders_[b].center - goal).norm() * placeCost(goalPlace), graph);
        std::vector<int> pred(n + 2);
        std::vector<double> dist(n + 2);
        boost::dijkstra_shortest_paths(graph, s,
                                       boost::predecessor_map(boost::make_iterator_property_map(
                                                                  pred.begin(), boost::get(boost::vertex_index, graph)))
                                           .distance_map(boost::make_iterator_property_map(
                                               dist.begin(), boost::get(boost::vertex_index, graph))));
        if (pred[g] == g)
            return {};
        std::vector<int> path;
        for (int v = pred[g]; v != s; v = pred[v])
            path.insert(path.begin(), v);
        return path;
    }
}  // namespace ompl_semantic
