#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/Scene.h"

namespace ompl_semantic
{
    /** \brief A leaf of the octree cell decomposition of the workspace (geometric layer of the free space). */
    struct Cell
    {
        enum class State
        {
            Free,      ///< touches no body
            Occupied,  ///< entirely inside a body's solid
            Mixed      ///< crosses a body's surface at the finest depth
        };
        Eigen::AlignedBox3d box;
        State state = State::Free;
        int depth = 0;
        int place = -1;  ///< index into Scene::places for a free cell
    };

    /** \brief Where two places meet (topological layer). */
    struct Border
    {
        std::string name;
        int placeA = -1, placeB = -1;  ///< indices into Scene::places
        Eigen::Vector3d center = Eigen::Vector3d::Zero();
        Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< unit, pointing from placeA into placeB
        double extent = 0.0;                                 ///< radius of the border's opening
        bool opening = false;                                ///< the opening of a hole
        std::string body;                                    ///< the body whose hole it opens
    };

    /** \brief An edge of the topological graph: crossing \a place from border \a from to border \a to. */
    struct TopoEdge
    {
        int from = -1, to = -1;  ///< indices into borders()
        int place = -1;
        double distance = 0.0;   ///< between the border centres
    };

    /** \brief The free-space model of a scene: an octree decomposition classified with FCL (geometric layer),
        places and borders (topological layer) and the graph of borders (nodes) and places (arcs) of the paper
        (Fig. 1 c), with border-to-border distances. Built once; read-only afterwards. */
    class FreeSpace
    {
    public:
        /** \param maxDepth finest octree depth; a cell at depth d has the workspace's size / 2^d. */
        FreeSpace(const Scene &scene, int maxDepth);
        /** \brief As above, classifying cells against the already built \a bodies (from makeSceneBodies(scene)). */
        FreeSpace(const Scene &scene, int maxDepth, std::vector<std::shared_ptr<struct CollisionBody>> bodies);
        /** \brief A body of \a previous's scene that moved: its collision body before and after the move. */
        struct Moved
        {
            std::shared_ptr<const struct CollisionBody> before, after;
        };
        /** \brief The free space of \a scene, where only the bodies \a moved differ from the scene of \a previous
            (places unchanged): the octree cells that meet none of them at either pose (its surface, or its solid
            holding the cell's centre) are taken from \a previous, the others classified as the constructor above
            does. The result equals a fresh build of \a scene. \a previous is read during the call only. */
        FreeSpace(const Scene &scene, const FreeSpace &previous, std::vector<std::shared_ptr<struct CollisionBody>> bodies,
                  const std::vector<Moved> &moved);
        /** \brief The leaves the update constructor took over from the previous free space (0 for a fresh build). */
        std::size_t reusedCells() const;

        const std::vector<Cell> &cells() const { return cells_; }
        /** \brief Indices of the free cells labelled with place \a place. */
        std::vector<int> placeCells(int place) const;
        double placeVolume(int place) const;
        const std::vector<Border> &borders() const { return borders_; }
        const std::vector<TopoEdge> &edges() const { return edges_; }
        /** \brief Borders of place \a place. */
        std::vector<int> bordersOf(int place) const;
        /** \brief The place at a world point: the first place whose region contains it, else the default place. */
        int placeAt(const Eigen::Vector3d &p) const;
        std::size_t count(Cell::State state) const;
        int maxDepth() const { return maxDepth_; }

        /** \brief Minimum-cost sequence of borders from a point in place \a startPlace to place \a goalPlace, with
            \a placeCost(place) multiplying the distance crossed in each place. Uses Boost.Graph's Dijkstra over
            the border graph plus a start and a goal node. Empty if the places are not connected; a one-element
            vector {-1} if start and goal are the same place. */
        std::vector<int> topologicalPath(const Eigen::Vector3d &start, int startPlace, const Eigen::Vector3d &goal,
                                         int goalPlace, const std::function<double(int)> &placeCost) const;

    private:
        void build(std::vector<std::shared_ptr<struct CollisionBody>> bodies);
        void subdivide(const Eigen::AlignedBox3d &box, int depth);
        /** \brief The topological layer: the borders (hole openings, then shared cell faces) and the graph's arcs. */
        void deriveBorders();
        /** \brief A border at each opening of a hole place (two for a through hole), exact from the hole. */
        void addHoleOpenings();
        /** \brief The last place other than \a hole that holds \a probe (the default place if none). */
        int placeOutside(const Eigen::Vector3d &probe, int hole) const;
        /** \brief A border between two region places wherever free cells of both share a face. */
        void addSharedFaces();
        /** \brief The borders of each place, and a graph arc for every pair of borders of one place. */
        void addPlaceArcs();
        const Scene &scene_;
        int maxDepth_;
        std::vector<Cell> cells_;
        std::vector<Border> borders_;
        std::vector<TopoEdge> edges_;
        struct Impl;
        std::shared_ptr<Impl> impl_;
    };
}  // namespace ompl_semantic
