#pragma once
// Internal to FreeSpace: the places bucketed on a grid, for the octree's "which places are here" questions.

#include <array>
#include <vector>

#include <Eigen/Geometry>

#include "ompl_semantic/environment/Scene.h"

namespace ompl_semantic::detail
{
    /** The places (other than the default one) bucketed on a uniform grid over the workspace by their world
        bounding boxes, so that finding the places at a point or in a box looks at the few places nearby
        instead of all of them: the octree asks this at every cell. Candidates come in ascending place index,
        each once; the caller applies the exact test. */
    class PlaceGrid
    {
    public:
        PlaceGrid(const std::vector<Place> &places, const Eigen::AlignedBox3d &workspace);

        const Eigen::AlignedBox3d &bounds(int place) const { return bounds_[static_cast<std::size_t>(place)]; }

        /** The places whose grown box holds \a p (and some others near it); false if \a p lies outside the
            grid, where the caller must look at every place. */
        bool candidatesAt(const Eigen::Vector3d &p, const std::vector<int> *&out) const;

        /** The places whose grown box meets \a box, ascending. */
        const std::vector<int> &candidatesIn(const Eigen::AlignedBox3d &box) const;

    private:
        std::array<long, 3> key(const Eigen::Vector3d &p) const;
        std::size_t index(const std::array<long, 3> &k) const;
        template <typename F>
        void forEachBucket(const Eigen::AlignedBox3d &b, F &&f) const;

        std::vector<Eigen::AlignedBox3d> bounds_;
        Eigen::AlignedBox3d box_;
        std::array<long, 3> dims_{1, 1, 1};
        Eigen::Vector3d cell_ = Eigen::Vector3d::Ones();
        std::vector<std::vector<int>> buckets_;
        mutable std::vector<unsigned> stamp_;
        mutable unsigned round_ = 0;
        mutable std::vector<int> found_;
    };
}  // namespace ompl_semantic::detail
