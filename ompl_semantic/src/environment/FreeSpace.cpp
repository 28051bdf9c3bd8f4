#include "ompl_semantic/environment/FreeSpace.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include <fcl/narrowphase/collision.h>
#include <fcl/geometry/shape/box.h>

#include "BorderSearch.h"
#include "LeafIndex.h"
#include "MovedBodies.h"
#include "SharedFaces.h"
#include "PlaceGrid.h"
#include "ompl_semantic/environment/CollisionWorld.h"

namespace ompl_semantic
{
    namespace
    {
        /** The octant \a k (bit a set: the upper half along axis a) of an octree node. */
        Eigen::AlignedBox3d childBox(const Eigen::AlignedBox3d &box, int k)
        {
            const Eigen::Vector3d center = box.center();
            Eigen::Vector3d lo = box.min(), hi = center;
            for (int a = 0; a < 3; ++a)
                if (k & (1 << a))
                {
                    lo[a] = center[a];
                    hi[a] = box.max()[a];
                }
            return {lo, hi};
        }

        /** A face shared by free cells of two places: a point just across it and its outward axis. */
        struct CellFace
        {
            Eigen::Vector3d point, direction;
        };

        /** The border between places \a a and \a b through their shared \a faces: centred on them, facing their
            mean direction, reaching the farthest. */
        Border faceBorder(int a, int b, std::string name, const std::vector<CellFace> &faces)
        {
            Border border;
            border.placeA = a;
            border.placeB = b;
            border.name = std::move(name);
            Eigen::Vector3d c = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
            for (const auto &f : faces)
            {
                c += f.point;
                n += f.direction;
            }
            border.center = c / static_cast<double>(faces.size());
            border.normal = n.norm() > 1e-12 ? n.normalized() : Eigen::Vector3d::UnitZ();
            for (const auto &f : faces)
                border.extent = std::max(border.extent, (f.point - border.center).norm());
            return border;
        }

        /** The goal place's only border, when it lies on the start's place and no place costs less per metre
            than the start's: then that border alone is the shortest path (any other reaches the same border along
            a longer polyline whose every segment costs at least as much per metre), found without searching the
            border graph, which on a board of n holes above one open space has n^2 / 2 arcs. */
        std::optional<int> soleGoalBorder(const std::vector<Border> &borders, const std::vector<std::vector<int>> &placeBorders,
                                          int startPlace, int goalPlace, const std::function<double(int)> &placeCost)
        {
            if (goalPlace < 0 || startPlace < 0 || goalPlace >= static_cast<int>(placeBorders.size()) ||
                placeBorders[static_cast<std::size_t>(goalPlace)].size() != 1)
                return std::nullopt;
            const int b = placeBorders[static_cast<std::size_t>(goalPlace)].front();
            if (borders[b].placeA != startPlace && borders[b].placeB != startPlace)
                return std::nullopt;
            const double startCost = placeCost(startPlace);
            bool cheapest = true;
            for (int p = 0; p < static_cast<int>(placeBorders.size()) && cheapest; ++p)
                cheapest = placeCost(p) >= startCost;
            return cheapest ? std::optional<int>(b) : std::nullopt;
        }
    }  // namespace

    namespace
    {
        /** How far a cell is grown before it is tested against a body: far above FCL's GJK tolerance (1e-6), so
            that a triangle farther than this from a cell cannot be found touching it. */
        double cellMargin(const Scene &scene)
        {
            return 1e-4 * scene.workspace.sizes().maxCoeff() + 1e-6;
        }
    }  // namespace

    struct FreeSpace::Impl
    {
        std::vector<std::shared_ptr<CollisionBody>> bodies;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
        std::vector<std::shared_ptr<const std::vector<Eigen::AlignedBox3d>>> triangleBoxes;  ///< per body, world frame

        /** The world boxes of the triangles of body \a b, \a cb: the previous free space's when it is the same
            body at the same pose (an update), else computed. */
        std::shared_ptr<const std::vector<Eigen::AlignedBox3d>> worldTriangleBoxes(std::size_t b, const CollisionBody &cb) const
        {
            if (previous && b < previous->impl_->bodies.size() && previous->impl_->bodies[b].get() == &cb)
                return previous->impl_->triangleBoxes[b];
            auto boxes = std::make_shared<std::vector<Eigen::AlignedBox3d>>(static_cast<std::size_t>(cb.geometry->num_tris));
            for (int t = 0; t < cb.geometry->num_tris; ++t)
                for (int k = 0; k < 3; ++k)
                    (*boxes)[static_cast<std::size_t>(t)].extend(cb.pose * cb.geometry->vertices[cb.geometry->tri_indices[t][k]]);
            return boxes;
        }
        std::vector<std::vector<int>> remap;                           ///< per body, scratch of subObject(), -1
        double margin = 0.0;
        std::unique_ptr<detail::PlaceGrid> places;
        std::vector<std::vector<int>> placeCells;    ///< free cells of each place, ascending
        std::vector<std::vector<int>> placeBorders;  ///< borders of each place, ascending
        std::map<std::pair<int, int>, int> borderNames;  ///< borders named so far between two places

        /** B_A_B for the first border between places \a a and \a b, then B_A_B_2, B_A_B_3, ... */
        std::string borderName(const std::vector<Place> &places, int a, int b)
        {
            std::string n = "B_" + places[a].name + "_" + places[b].name;
            int k = borderNames[{a, b}]++;
            return k == 0 ? n : n + "_" + std::to_string(k + 1);
        }

        /** An update after bodies moved (FreeSpace's update constructor): the previous leaves in Morton order,
            the moved bodies at their two poses, and how many leaves were taken over. */
        const FreeSpace *previous = nullptr;
        std::unique_ptr<detail::LeafIndex> previousLeaves;
        std::unique_ptr<detail::MovedBodies> moved;
        std::size_t reused = 0;
        /** Per moved pose (in the order of MovedBodies), the leaves classified anew or cut from a previous leaf nearest to it:
            where faces between cells may differ from the previous ones. */
        std::vector<Eigen::AlignedBox3d> reclassified;

        /** Counts the leaf \a box in the part of reclassified of the moved pose nearest to it. */
        void markChanged(const Eigen::AlignedBox3d &box)
        {
            std::size_t nearest = 0;
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < moved->size(); ++i)
                if (const double d = moved->bounds(i).squaredExteriorDistance(box.center()); d < best)
                {
                    best = d;
                    nearest = i;
                }
            reclassified[nearest].extend(box);
        }

        /** True if a leaf classified anew or cut from a previous leaf, grown by a finest cell, meets a region place
            (grown the same): only then can a face shared by a region place's free cells and another place's have
            changed. */
        bool regionFacesMayChange(const Scene &scene, int maxDepth) const
        {
            for (const auto &near : changeZones(scene, maxDepth))
                for (std::size_t i = 1; i < scene.places.size(); ++i)
                    if (scene.places[i].kind != Place::Kind::Hole && near.intersects(scene.places[i].worldBounds()))
                        return true;
            return false;
        }

        /** The parts of reclassified, each grown by two finest cells: a face of a cell outside all of them is
            between two unchanged cells. */
        std::vector<Eigen::AlignedBox3d> changeZones(const Scene &scene, int maxDepth) const
        {
            const double finest = scene.workspace.sizes().maxCoeff() / static_cast<double>(1ULL << maxDepth);
            std::vector<Eigen::AlignedBox3d> zones;
            for (Eigen::AlignedBox3d near : reclassified)
                if (!near.isEmpty())
                {
                    near.min().array() -= 2.0 * finest;
                    near.max().array() += 2.0 * finest;
                    zones.push_back(near);
                }
            return zones;
        }

        std::vector<detail::SharedFace> sharedFaces;  ///< between free cells of two region places, in rank order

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
                const auto &boxes = *triangleBoxes[p.body];
                for (int t : p.triangles)
                    if (grown.intersects(boxes[static_cast<std::size_t>(t)]))
                        n.triangles.push_back(t);
                out.push_back(std::move(n));
            }
            return out;
        }

        /** Classifies the cell \a box of \a fs at \a depth (the recursion of FreeSpace::subdivide): a leaf, or
            split into eight. */
        void classify(FreeSpace &fs, const Eigen::AlignedBox3d &box, int depth, std::vector<Near> nearby,
                      detail::MovedBodies::Near movedNear);
        /** Mixed if the cell meets a body's surface, else occupied if a body's solid holds its centre, else free. */
        Cell::State cellState(const Eigen::AlignedBox3d &box, const std::vector<Near> &nearby) const;
        /** True if a free cell labelled \a place reaches into another place (a corner, or a place's box, in it). */
        bool straddlesPlaces(const FreeSpace &fs, const Eigen::AlignedBox3d &box, int place) const;
        /** Classifies the eight children of the cell \a box, each against the bodies near it; in an update, takes
            over the previous leaves of a child that meets no moved body (\a movedNear: their triangles near the
            cell). */
        void classifyChildren(FreeSpace &fs, const Eigen::AlignedBox3d &box, int depth, std::vector<Near> nearby,
                              const detail::MovedBodies::Near &movedNear);

        /** An FCL object over the given triangles of body \a b, in the body's frame and pose. Its leaf bounding
            volumes are those of the body's own model (each fitted to one triangle), so a cell meets it exactly
            when it meets one of those triangles of the body's model. */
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
            impl_->triangleBoxes.push_back(impl_->worldTriangleBoxes(impl_->triangleBoxes.size(), *cb));
        }
        impl_->remap.resize(bodies.size());
        impl_->margin = cellMargin(scene);
        impl_->places = std::make_unique<detail::PlaceGrid>(scene.places, scene.workspace);
        subdivide(scene.workspace, 0);
        impl_->placeCells.resize(scene.places.size());
        for (std::size_t i = 0; i < cells_.size(); ++i)
            if (cells_[i].state == Cell::State::Free && cells_[i].place >= 0 &&
                cells_[i].place < static_cast<int>(scene.places.size()))
                impl_->placeCells[static_cast<std::size_t>(cells_[i].place)].push_back(static_cast<int>(i));
        if (impl_->previous && !impl_->regionFacesMayChange(scene, maxDepth_))
        {
            // Hole openings follow from the places, which did not move, and no shared face of a region place
            // changed: the borders and the graph are the previous ones.
            borders_ = impl_->previous->borders_;
            edges_ = impl_->previous->edges_;
            impl_->placeBorders = impl_->previous->impl_->placeBorders;
            impl_->sharedFaces = impl_->previous->impl_->sharedFaces;
        }
        else
            deriveBorders();
    }

    FreeSpace::FreeSpace(const Scene &scene, const FreeSpace &previous,
                         std::vector<std::shared_ptr<CollisionBody>> bodies, const std::vector<Moved> &moved)
      : scene_(scene), maxDepth_(previous.maxDepth_), impl_(std::make_shared<Impl>())
    {
        impl_->previous = &previous;
        std::vector<std::shared_ptr<const CollisionBody>> poses;
        for (const auto &m : moved)
        {
            poses.push_back(m.before);
            poses.push_back(m.after);
        }
        impl_->moved = std::make_unique<detail::MovedBodies>(std::move(poses), cellMargin(scene));
        impl_->reclassified.resize(impl_->moved->size());
        cells_.reserve(previous.cells_.size() + previous.cells_.size() / 8);
        impl_->previousLeaves = std::make_unique<detail::LeafIndex>(previous.cells_, scene.workspace, maxDepth_);
        build(std::move(bodies));
        impl_->previous = nullptr;
        impl_->previousLeaves.reset();
        impl_->moved.reset();
    }

    std::size_t FreeSpace::reusedCells() const
    {
        return impl_->reused;
    }

    void FreeSpace::Impl::reuse(FreeSpace &fs, const Eigen::AlignedBox3d &box, int depth)
    {
        const std::size_t holding = previousLeaves->holding(box, depth);
        const Cell &leaf = previous->cells_[static_cast<std::size_t>(previousLeaves->cell(holding))];
        if (leaf.depth <= depth)  // the node, or a part of a previous leaf
        {
            Cell c = leaf;
            c.box = box;
            c.depth = depth;
            fs.cells_.push_back(c);
            ++reused;
            if (leaf.depth != depth)  // the faces between cells are finer there than before
                markChanged(box);
            return;
        }
        const auto [first, last] = previousLeaves->inside(box, depth);  // the node was split: its leaves, in order
        for (std::size_t i = first; i < last; ++i)
            fs.cells_.push_back(previous->cells_[static_cast<std::size_t>(previousLeaves->cell(i))]);
        reused += last - first;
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
        detail::MovedBodies::Near movedNear;
        if (impl_->moved && !impl_->moved->meets(box, impl_->moved->all(), movedNear))
            impl_->reuse(*this, box, depth);
        else
            impl_->classify(*this, box, depth, impl_->near(all, box), std::move(movedNear));
    }

    Cell::State FreeSpace::Impl::cellState(const Eigen::AlignedBox3d &box, const std::vector<Near> &nearby) const
    {
        // The cell meets a body's surface iff FCL finds its box touching one of the body's triangles (the
        // cell's box against the body's bounding box first, as a broad phase would). Only the triangles near
        // the cell are asked, through a model built over those for the cell and its children.
        const Eigen::Vector3d size = box.sizes(), center = box.center();
        auto geom = std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
        fcl::CollisionObjectd obj(geom, Eigen::Matrix3d::Identity(), center);
        obj.computeAABB();
        for (const auto &n : nearby)
        {
            if (n.triangles.empty() || !obj.getAABB().overlap(objects[n.body]->getAABB()))
                continue;
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            // The body first, as FCL's broad phase calls it: the mesh-box test, not the box-mesh one.
            fcl::collide(n.narrow, &obj, request, result);
            if (result.isCollision())
                return Cell::State::Mixed;
        }
        for (const auto &n : nearby)  // a body whose solid holds the centre has a box that meets the cell
        {
            const auto &b = bodies[n.body];
            if (b->inside->contains(b->inversePose * center))
                return Cell::State::Occupied;
        }
        return Cell::State::Free;
    }

    bool FreeSpace::Impl::straddlesPlaces(const FreeSpace &fs, const Eigen::AlignedBox3d &box, int place) const
    {
        const Eigen::Vector3d center = box.center();
        for (int k = 0; k < 8; ++k)
        {
            const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
            const Eigen::Vector3d q = center + 0.999 * (corner - center);
            if (fs.placeAt(q) != place)
                return true;
        }
        for (int i : places->candidatesIn(box))
        {
            const Eigen::AlignedBox3d &bounds = places->bounds(i);
            if (bounds.intersects(box) && !bounds.contains(box) && place != i && bounds.intersection(box).volume() > 0.0)
                return true;
        }
        return false;
    }

    void FreeSpace::Impl::classify(FreeSpace &fs, const Eigen::AlignedBox3d &box, int depth, std::vector<Near> nearby,
                                   detail::MovedBodies::Near movedNear)
    {
        const Cell::State state = cellState(box, nearby);
        bool split = depth < fs.maxDepth_ && state == Cell::State::Mixed;
        int place = -1;
        if (state == Cell::State::Free)
        {
            place = fs.placeAt(box.center());
            // A free cell that straddles a place boundary is refined so that labels follow the regions.
            split = depth < fs.maxDepth_ && straddlesPlaces(fs, box, place);
        }
        if (split)
        {
            classifyChildren(fs, box, depth, std::move(nearby), movedNear);
            return;
        }
        Cell c;
        c.box = box;
        c.state = state;
        c.depth = depth;
        c.place = place;
        fs.cells_.push_back(c);
        if (previous)
            markChanged(box);
    }

    void FreeSpace::Impl::classifyChildren(FreeSpace &fs, const Eigen::AlignedBox3d &box, int depth, std::vector<Near> nearby,
                                           const detail::MovedBodies::Near &movedNear)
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
            const Eigen::AlignedBox3d child = childBox(box, k);
            detail::MovedBodies::Near childNear;
            if (moved && !moved->meets(child, movedNear, childNear))
                reuse(fs, child, depth + 1);  // before the triangles near it are gathered: none are needed
            else
                classify(fs, child, depth + 1, near(nearby, child), std::move(childNear));
        }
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
        addHoleOpenings();
        addSharedFaces();
        addPlaceArcs();
    }

    int FreeSpace::placeOutside(const Eigen::Vector3d &probe, int hole) const
    {
        const auto &places = scene_.places;
        int outside = 0;
        const std::vector<int> *candidates = nullptr;
        if (impl_->places->candidatesAt(probe, candidates))
        {
            for (int j : *candidates)
                if (j != hole && places[static_cast<std::size_t>(j)].contains(probe))
                    outside = j;
        }
        else
            for (std::size_t j = 1; j < places.size(); ++j)
                if (static_cast<int>(j) != hole && places[j].contains(probe))
                    outside = static_cast<int>(j);
        return outside;
    }

    void FreeSpace::addHoleOpenings()
    {
        // Hole openings are exact: they follow from the parametric hole.
        const auto &places = scene_.places;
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
                Border b;
                b.placeA = placeOutside(m.center + m.out * eps, static_cast<int>(i));
                b.placeB = static_cast<int>(i);
                b.name = impl_->borderName(places, b.placeA, b.placeB);
                b.center = m.center;
                b.normal = -m.out;  // from outside into the hole
                b.extent = p.section->circumradius();
                b.opening = true;
                b.body = p.body;
                borders_.push_back(b);
            }
        }
    }

    void FreeSpace::addSharedFaces()
    {
        const auto &places = scene_.places;
        bool anyRegion = false;
        for (std::size_t i = 1; i < places.size(); ++i)
            anyRegion = anyRegion || places[i].kind != Place::Kind::Hole;
        if (!anyRegion)  // only region places meet other places through cell faces
            return;
        const detail::LeafIndex leaves(cells_, scene_.workspace, maxDepth_);
        // After an update, only the faces near what changed are found again (the rest are those of the previous
        // free space); the borders follow from all of them in the same order as from a fresh scan.
        impl_->sharedFaces = impl_->previous ? detail::updateSharedFaces(impl_->previous->impl_->sharedFaces, cells_, places,
                                                                         leaves, impl_->changeZones(scene_, maxDepth_))
                                             : detail::findSharedFaces(cells_, places, leaves);
        std::map<std::pair<int, int>, std::vector<CellFace>> faces;
        for (const auto &f : impl_->sharedFaces)
            faces[{f.placeA, f.placeB}].push_back({f.point, f.direction});
        for (const auto &[key, list] : faces)
            borders_.push_back(faceBorder(key.first, key.second, impl_->borderName(places, key.first, key.second), list));
    }

    void FreeSpace::addPlaceArcs()
    {
        const auto &places = scene_.places;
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
        if (const auto b = soleGoalBorder(borders_, impl_->placeBorders, startPlace, goalPlace, placeCost))
            return {*b};
        return detail::BorderSearch(borders_, impl_->placeBorders, placeCost).run(start, startPlace, goal, goalPlace);
    }
}  // namespace ompl_semantic
