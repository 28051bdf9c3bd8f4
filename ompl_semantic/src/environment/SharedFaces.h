#pragma once
// Internal to FreeSpace: the faces that free cells of two region places share, found once and kept up to date.

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "LeafIndex.h"
#include "ompl_semantic/environment/Scene.h"

namespace ompl_semantic::detail
{
    /** A face shared by free cells of two places (neither a hole): a point just across it, its outward axis, and
        its rank in a scan of the cells in octree order and of each cell's faces in axis then side order. */
    struct SharedFace
    {
        int placeA = -1, placeB = -1;  ///< placeA < placeB
        Eigen::Vector3d point, direction;
        std::uint64_t rank = 0;
    };

    /** The faces shared by free cells of different places, neither a hole, in rank order: of every cell, or,
        with \a zones, only the faces whose point lies in one of them. */
    std::vector<SharedFace> findSharedFaces(const std::vector<Cell> &cells, const std::vector<Place> &places,
                                            const LeafIndex &leaves, const std::vector<Eigen::AlignedBox3d> *zones = nullptr);

    /** The shared faces after an update that changed leaves only inside \a zones: the \a previous ones whose
        point lies outside them (both their cells are unchanged) merged, in rank order, with those found anew inside
        them. Equal to findSharedFaces() over all cells. */
    std::vector<SharedFace> updateSharedFaces(const std::vector<SharedFace> &previous, const std::vector<Cell> &cells,
                                              const std::vector<Place> &places, const LeafIndex &leaves,
                                              const std::vector<Eigen::AlignedBox3d> &zones);
}  // namespace ompl_semantic::detail
