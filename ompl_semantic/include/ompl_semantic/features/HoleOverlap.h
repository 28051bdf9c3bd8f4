#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

namespace ompl_semantic::features
{
    /** \brief The free prism of a hole, in one frame shared by all prisms tested together (a body's frame): its
        section at the opening and at the floor (or the far opening), each a convex outline. */
    struct HolePrism
    {
        std::vector<Eigen::Vector3d> vertices;
    };

    /** \brief The first pair (i < j, in order) of prisms whose interiors intersect, if any: two holes of one part
        whose free volumes overlap would make one region of free space two places. Convex prisms, tested exactly
        by FCL's GJK after a box test, each shrunk by \a shrink (a fraction of its size, towards its centroid) so
        that prisms that only touch, or meet at a shared opening face within rounding, do not count. */
    std::optional<std::pair<std::size_t, std::size_t>> firstOverlap(const std::vector<HolePrism> &prisms,
                                                                    double shrink = 1e-3);
}  // namespace ompl_semantic::features
