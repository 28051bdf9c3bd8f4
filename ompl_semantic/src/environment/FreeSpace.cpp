#include "ompl_semantic/environment/FreeSpace.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <array>
#include <map>
#include <unordered_map>
#include <stdexcept>

#include <boost/graph/detail/d_ary_heap.hpp>
#include <boost/graph/exception.hpp>
#include <boost/property_map/property_map.hpp>
#include <fcl/narrowphase/collision.h>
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
        std::vector<std::vector<Eigen::AlignedBox3d>> triangleBoxes;  ///< per body, world frame
        std::vector<std::vector<int>> remap;                           ///< per body, scratch of subObject(), -1
        double margin = 0.0;
        std::unique_ptr<PlaceGrid> places;
        std::vector<std::vector<int>> placeCells;    ///< free cells of each place, ascending
        std::vector<std::vector<int>> placeBorders;  ///< borders of each place, ascending

        /** An update after bodies moved (FreeSpace's update constructor): the previous leaves by (depth, index),
            the world boxes the moved bodies left and entered, and how many leaves were taken over. */
        const FreeSpace *previous = nullptr;
        std::unordered_map<std::uint64_t, int> previousLeaves;
        std::vector<Eigen::AlignedBox3d> changed;
        std::size_t reused = 0;

        /** The key of the octree node \a box at \a depth: its depth and integer position at that depth. */
        std::uint64_t nodeKey(const Eigen::AlignedBox3d &box, int depth, const Eigen::AlignedBox3d &workspace) const
        {
            std::uint64_t key = static_cast<std::uint64_t>(depth);
            for (int a = 0; a < 3; ++a)
            {
                const double cell = workspace.sizes()[a] / static_cast<double>(1ULL << depth);
                const auto i = static_cast<std::uint64_t>(std::llround((box.min()[a] - workspace.min()[a]) / cell));
                key = (key << 20) | (i & 0xFFFFF);
            }
            return key;
        }

        /** True if the cell \a box (grown by the margin) meets a box a moved body left or entered. */
        bool meetsChange(const Eigen::AlignedBox3d &box) const
        {
            Eigen::AlignedBox3d grown = box;
            grown.min().array() -= margin;
            grown.max().array() += margin;
            for (const auto &c : changed)
                if (grown.intersects(c))
                    return true;
            return false;
        }

        /** The leaves of node \a box as the previous free space had them: its own leaf, an ancestor's state (the
            node was not split then, and nothing near it changed), or its children's. */
        void reuse(FreeSpace &fs, const Eigen::AlignedBox3d &box, int depth);

        /** A body near an octree cell: the triangles that may touch the cell, and the FCL object that the cell
            is tested against, the body's own or one built over fewer triangles that hold those. */
        struct Near
        {
            std::size_t body = 0;
            const fcl::CollisionObjectd *narrow = nullptr;
            std::shared_ptr<fcl::CollisionObjectd> owned;  ///< narrow, when built for a cell and its children
            std::size_t narrowTriangles = 0;
            std::vector<int> triangles;
        };

        /** The bodies of \a parent whose box meets \a box grown by the margin, each with its triangles whose
            box does: every triangle FCL could find touching the cell, and every body whose solid can hold its
            centre. */
        std::vector<Near> near(const std::vector<Near> &parent, const Eigen::AlignedBox3d &box) const
        {
            Eigen::AlignedBox3d grown = box;
            grown.min().array() -= margin;
            grown.max().array() += margin;
            std::vector<Near> out;
            for (const Near &p : parent)
            {
                const fcl::AABBd &aabb = objects[p.body]->getAABB();
                if (!grown.intersects(Eigen::AlignedBox3d(aabb.min_, aabb.max_)))
                    continue;
                Near n;
                n.body = p.body;
                n.narrow = p.narrow;
                n.owned = p.owned;
                n.narrowTriangles = p.narrowTriangles;
                const auto &boxes = triangleBoxes[p.body];
                for (int t : p.triangles)
                    if (grown.intersects(boxes[static_cast<std::size_t>(t)]))
                        n.triangles.push_back(t);
                out.push_back(std::move(n));
            }
            return out;
        }

        /** An FCL object over the given triangles of body \a b, in the body's frame and pose. Its leaf bounding
            volumes are those of the body's own model (each fitted to one triangle), so a cell meets it exactly
            when it meets one of those triangles of the body's model. */
        /** Classifies the cell \a box of \a fs at \a depth (the recursion of FreeSpace::subdivide). */
        void classify(FreeSpace &fs, const Eigen::AlignedBox3d &box, int depth, std::vector<Near> nearby);

        std::shared_ptr<fcl::CollisionObjectd> subObject(std::size_t b, const std::vector<int> &triangles)
        {
            const auto &full = *bodies[b]->geometry;
            auto &map = remap[b];
            if (map.empty())
                map.assign(static_cast<std::size_t>(full.num_vertices), -1);
            std::vector<fcl::Vector3d> ps;
            std::vector<fcl::Triangle> ts;
            std::vector<int> used;
            ts.reserve(triangles.size());
            for (int t : triangles)
            {
                const fcl::Triangle &tri = full.tri_indices[t];
                std::array<std::size_t, 3> idx{};
                for (int k = 0; k < 3; ++k)
                {
                    int &m = map[tri[k]];
                    if (m < 0)
                    {
                        m = static_cast<int>(ps.size());
                        ps.push_back(full.vertices[tri[k]]);
                        used.push_back(static_cast<int>(tri[k]));
                    }
                    idx[k] = static_cast<std::size_t>(m);
                }
                ts.emplace_back(idx[0], idx[1], idx[2]);
            }
            for (int v : used)
                map[static_cast<std::size_t>(v)] = -1;
            auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            int rc = model->beginModel(static_cast<int>(ts.size()), static_cast<int>(ps.size()));
            if (rc == fcl::BVH_OK)
                rc = model->addSubModel(ps, ts);
            if (rc == fcl::BVH_OK)
                rc = model->endModel();
            if (rc != fcl::BVH_OK)
                throw std::runtime_error(bodies[b]->name + ": FCL could not build a part of the collision model (BVH "
                                                           "return code " + std::to_string(rc) + ")");
            model->computeLocalAABB();
            const Eigen::Isometry3d &pose = bodies[b]->pose;
            return std::make_shared<fcl::CollisionObjectd>(model, pose.linear(), pose.translation());
        }
    };
    FreeSpace::FreeSpace(const Scene &scene, int maxDepth) : FreeSpace(scene, maxDepth, makeSceneBodies(scene))
    {
    }

    FreeSpace::FreeSpace(const Scene &scene, int maxDepth, std::vector<std::shared_ptr<CollisionBody>> bodies)
      : scene_(scene), maxDepth_(maxDepth), impl_(std::make_shared<Impl>())
    {
        build(std::move(bodies));
    }

    void FreeSpace::build(std::vector<std::shared_ptr<CollisionBody>> bodies)
    {
        const Scene &scene = scene_;
        for (auto &cb : bodies)
        {
            auto obj = std::make_unique<fcl::CollisionObjectd>(cb->geometry, cb->pose.linear(), cb->pose.translation());
            obj->computeAABB();
            impl_->objects.push_back(std::move(obj));
            impl_->bodies.push_back(cb);
            std::vector<Eigen::AlignedBox3d> boxes(static_cast<std::size_t>(cb->geometry->num_tris));
            for (int t = 0; t < cb->geometry->num_tris; ++t)
                for (int k = 0; k < 3; ++k)
                    boxes[static_cast<std::size_t>(t)].extend(cb->pose * cb->geometry->vertices[cb->geometry->tri_indices[t][k]]);
            impl_->triangleBoxes.push_back(std::move(boxes));
        }
        impl_->remap.resize(bodies.size());
        // Far above FCL's GJK tolerance (1e-6): a triangle farther than this from a cell cannot be found touching it.
        impl_->margin = 1e-4 * scene.workspace.sizes().maxCoeff() + 1e-6;
        impl_->places = std::make_unique<PlaceGrid>(scene.places, scene.workspace);
        subdivide(scene.workspace, 0);
        impl_->placeCells.resize(scene.places.size());
        for (std::size_t i = 0; i < cells_.size(); ++i)
            if (cells_[i].state == Cell::State::Free && cells_[i].place >= 0 &&
                cells_[i].place < static_cast<int>(scene.places.size()))
                impl_->placeCells[static_cast<std::size_t>(cells_[i].place)].push_back(static_cast<int>(i));
        deriveBorders();
    }

    FreeSpace::FreeSpace(const Scene &scene, const FreeSpace &previous,
                         std::vector<std::shared_ptr<CollisionBody>> bodies, std::vector<Eigen::AlignedBox3d> changed)
      : scene_(scene), maxDepth_(previous.maxDepth_), impl_(std::make_shared<Impl>())
    {
        impl_->previous = &previous;
        impl_->changed = std::move(changed);
        for (std::size_t i = 0; i < previous.cells_.size(); ++i)
            impl_->previousLeaves[impl_->nodeKey(previous.cells_[i].box, previous.cells_[i].depth, scene.workspace)] =
                static_cast<int>(i);
        build(std::move(bodies));
        impl_->previous = nullptr;
        impl_->previousLeaves.clear();
    }

    std::size_t FreeSpace::reusedCells() const
    {
        return impl_->reused;
    }

    void FreeSpace::Impl::reuse(FreeSpace &fs, const Eigen::AlignedBox3d &box, int depth)
    {
        const Eigen::AlignedBox3d &ws = fs.scene_.workspace;
        for (int d = depth; d >= 0; --d)
        {
            // The ancestor at depth d holds the node's minimum corner: its box is found by flooring that corner.
            Eigen::AlignedBox3d at;
            for (int a = 0; a < 3; ++a)
            {
                const double cell = ws.sizes()[a] / static_cast<double>(1ULL << d);
                const double lo = ws.min()[a] + cell * std::floor((box.min()[a] - ws.min()[a]) / cell + 1e-9);
                at.min()[a] = lo;
                at.max()[a] = lo + cell;
            }
            auto it = previousLeaves.find(nodeKey(at, d, ws));
            if (it == previousLeaves.end())
                continue;
            Cell c = previous->cells_[static_cast<std::size_t>(it->second)];
            c.box = box;
            c.depth = depth;
            fs.cells_.push_back(c);
            ++reused;
            return;
        }
        const Eigen::Vector3d center = box.center();
        for (int k = 0; k < 8; ++k)
        {
            Eigen::Vector3d lo = box.min(), hi = center;
            for (int a = 0; a < 3; ++a)
                if (k & (1 << a))
                {
                    lo[a] = center[a];
                    hi[a] = box.max()[a];
                }
            reuse(fs, Eigen::AlignedBox3d(lo, hi), depth + 1);
        }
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
        std::vector<Impl::Near> all(impl_->bodies.size());
        for (std::size_t b = 0; b < all.size(); ++b)
        {
            all[b].body = b;
            all[b].narrow = impl_->objects[b].get();
            all[b].narrowTriangles = static_cast<std::size_t>(impl_->bodies[b]->geometry->num_tris);
            all[b].triangles.resize(all[b].narrowTriangles);
            for (std::size_t t = 0; t < all[b].triangles.size(); ++t)
                all[b].triangles[t] = static_cast<int>(t);
        }
        impl_->classify(*this, box, depth, impl_->near(all, box));
    }

    void FreeSpace::Impl::classify(FreeSpace &fs, const Eigen::AlignedBox3d &box, int depth, std::vector<Near> nearby)
    {
        if (previous && !meetsChange(box))
        {
            reuse(fs, box, depth);
            return;
        }
        // The cell meets a body's surface iff FCL finds its box touching one of the body's triangles (the
        // cell's box against the body's bounding box first, as a broad phase would). Only the triangles near
        // the cell are asked, through a model built over those for the cell and its children.
        const Eigen::Vector3d size = box.sizes(), center = box.center();
        auto geom = std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
        fcl::CollisionObjectd obj(geom, Eigen::Matrix3d::Identity(), center);
        obj.computeAABB();
        bool touches = false;
        for (const auto &n : nearby)
        {
            if (n.triangles.empty() || !obj.getAABB().overlap(objects[n.body]->getAABB()))
                continue;
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            // The body first, as FCL's broad phase calls it: the mesh-box test, not the box-mesh one.
            fcl::collide(n.narrow, &obj, request, result);
            if (result.isCollision())
            {
                touches = true;
                break;
            }
        }
        Cell::State state = Cell::State::Free;
        if (touches)
            state = Cell::State::Mixed;
        else
            for (const auto &n : nearby)  // a body whose solid holds the centre has a box that meets the cell
            {
                const auto &b = bodies[n.body];
                if (b->inside->contains(b->inversePose * center))
                {
                    state = Cell::State::Occupied;
                    break;
                }
            }
        bool split = depth < fs.maxDepth_ && state == Cell::State::Mixed;
        int place = -1;
        if (state == Cell::State::Free)
        {
            place = fs.placeAt(center);
            if (depth < fs.maxDepth_)
            {
                // A free cell that straddles a place boundary is refined so that labels follow the regions.
                for (int k = 0; k < 8 && !split; ++k)
                {
                    const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
                    const Eigen::Vector3d q = center + 0.999 * (corner - center);
                    if (fs.placeAt(q) != place)
                        split = true;
                }
                if (!split)
                    for (int i : places->candidatesIn(box))
                    {
                        const Eigen::AlignedBox3d &bounds = places->bounds(i);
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
            // A model over the triangles near this cell, for its children, once it has an eighth of those of the
            // model they would otherwise use (building one costs more than a few tests against a larger one).
            for (auto &n : nearby)
                if (n.narrowTriangles > 64 && !n.triangles.empty() && 8 * n.triangles.size() <= n.narrowTriangles)
                {
                    n.owned = subObject(n.body, n.triangles);
                    n.narrow = n.owned.get();
                    n.narrowTriangles = n.triangles.size();
                }
            for (int k = 0; k < 8; ++k)
            {
                Eigen::Vector3d lo = box.min(), hi = center;
                for (int a = 0; a < 3; ++a)
                    if (k & (1 << a))
                    {
                        lo[a] = center[a];
                        hi[a] = box.max()[a];
                    }
                const Eigen::AlignedBox3d child(lo, hi);
                classify(fs, child, depth + 1, near(nearby, child));
            }
            return;
        }
        Cell c;
        c.box = box;
        c.state = state;
        c.depth = depth;
        c.place = place;
        fs.cells_.push_back(c);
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
        bool anyRegion = false;
        for (std::size_t i = 1; i < places.size(); ++i)
            anyRegion = anyRegion || places[i].kind != Place::Kind::Hole;
        std::map<std::array<long, 4>, const Cell *> index;
        if (anyRegion)  // only region places meet other places through cell faces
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
        // The goal place has one border, on the start's place, and no place costs less per metre than the start's:
        // then that border alone is the shortest path (any other reaches the same border along a longer polyline
        // whose every segment costs at least as much per metre), found without searching the border graph, which
        // on a board of n holes above one open space has n^2 / 2 arcs.
        if (goalPlace >= 0 && startPlace >= 0 && goalPlace < static_cast<int>(impl_->placeBorders.size()) &&
            impl_->placeBorders[static_cast<std::size_t>(goalPlace)].size() == 1)
        {
            const int b = impl_->placeBorders[static_cast<std::size_t>(goalPlace)].front();
            if (borders_[b].placeA == startPlace || borders_[b].placeB == startPlace)
            {
                const double startCost = placeCost(startPlace);
                bool cheapest = true;
                for (int p = 0; p < static_cast<int>(impl_->placeBorders.size()) && cheapest; ++p)
                    cheapest = placeCost(p) >= startCost;
                if (cheapest)
                    return {b};
            }
        }
        // Dijkstra over the border graph plus a start node s and a goal node g, as Boost.Graph's
        // dijkstra_shortest_paths runs it on that graph (its 4-ary heap, its relaxation, the arcs of each node in
        // the order they were added: the other borders of each of its places, ascending, then s, then g), so
        // that the path, ties included, is the one Boost finds. The arcs are not stored: a place with n borders
        // has n (n - 1) / 2 of them. The search ends when g is settled; no later step changes its predecessors.
        const int n = static_cast<int>(borders_.size());
        const int s = n, g = n + 1;
        const auto &placeBorders = impl_->placeBorders;
        auto bordersAt = [&](int place) -> const std::vector<int> & {
            static const std::vector<int> none;
            return place >= 0 && place < static_cast<int>(placeBorders.size()) ? placeBorders[static_cast<std::size_t>(place)]
                                                                                : none;
        };
        std::map<int, double> costs;
        auto cost = [&](int place) {
            auto it = costs.find(place);
            if (it == costs.end())
                it = costs.emplace(place, placeCost(place)).first;
            return it->second;
        };
        const double inf = std::numeric_limits<double>::max();
        std::vector<double> dist(static_cast<std::size_t>(n + 2), inf);
        std::vector<std::size_t> pred(static_cast<std::size_t>(n + 2));
        for (std::size_t v = 0; v < pred.size(); ++v)
            pred[v] = v;
        std::vector<std::size_t> inHeap(static_cast<std::size_t>(n + 2), 0);
        enum class Colour : unsigned char { White, Gray, Black };
        std::vector<Colour> colour(static_cast<std::size_t>(n + 2), Colour::White);
        auto distMap = boost::make_iterator_property_map(dist.begin(), boost::identity_property_map());
        auto heapMap = boost::make_iterator_property_map(inHeap.begin(), boost::identity_property_map());
        boost::d_ary_heap_indirect<std::size_t, 4, decltype(heapMap), decltype(distMap), std::less<double>> queue(
            distMap, heapMap, std::less<double>());
        auto arc = [&](std::size_t u, std::size_t v, double w) {
            if (w < 0.0)
                throw boost::negative_edge();
            const double through = (dist[u] == inf || w == inf) ? inf : dist[u] + w;
            if (colour[v] == Colour::White)
            {
                if (through < dist[v])
                {
                    dist[v] = through;
                    pred[v] = u;
                }
                colour[v] = Colour::Gray;
                queue.push(v);
            }
            else if (colour[v] == Colour::Gray && through < dist[v])
            {
                dist[v] = through;
                pred[v] = u;
                queue.update(v);
            }
        };
        dist[static_cast<std::size_t>(s)] = 0.0;
        colour[static_cast<std::size_t>(s)] = Colour::Gray;
        queue.push(static_cast<std::size_t>(s));
        while (!queue.empty())
        {
            const std::size_t u = queue.top();
            queue.pop();
            if (u == static_cast<std::size_t>(g))
                break;
            if (u == static_cast<std::size_t>(s))
            {
                for (int b : bordersAt(startPlace))
                    arc(u, static_cast<std::size_t>(b), (borders_[b].center - start).norm() * cost(startPlace));
            }
            else
            {
                const Border &bu = borders_[u];
                const int lo = std::min(bu.placeA, bu.placeB), hi = std::max(bu.placeA, bu.placeB);
                for (int p : {lo, hi})
                {
                    if (p == hi && hi == lo)
                        break;
                    for (int w : bordersAt(p))
                        if (w != static_cast<int>(u))
                            arc(u, static_cast<std::size_t>(w), (bu.center - borders_[w].center).norm() * cost(p));
                }
                const auto &sb = bordersAt(startPlace), &gb = bordersAt(goalPlace);
                if (std::binary_search(sb.begin(), sb.end(), static_cast<int>(u)))
                    arc(u, static_cast<std::size_t>(s), (bu.center - start).norm() * cost(startPlace));
                if (std::binary_search(gb.begin(), gb.end(), static_cast<int>(u)))
                    arc(u, static_cast<std::size_t>(g), (bu.center - goal).norm() * cost(goalPlace));
            }
            colour[u] = Colour::Black;
        }
        if (pred[static_cast<std::size_t>(g)] == static_cast<std::size_t>(g))
            return {};
        std::vector<int> path;
        for (std::size_t v = pred[static_cast<std::size_t>(g)]; v != static_cast<std::size_t>(s); v = pred[v])
            path.insert(path.begin(), static_cast<int>(v));
        return path;
    }
}  // namespace ompl_semantic
