#pragma once
// Internal to FreeSpace's update constructor: the bodies a scene update moved, each at its old and its new pose,
// and which octree nodes the move can have changed.

#include <memory>
#include <vector>

#include <Eigen/Geometry>

namespace ompl_semantic
{
    struct CollisionBody;
}

namespace ompl_semantic::detail
{
    /** The poses of the moved bodies (each body before and after its move). A node can be classified differently
        than before only if it meets one of them, grown by the octree's margin: a triangle of it, or its solid
        holding the node's centre. The triangles are tested by their world boxes, grown by the margin once more,
        which finds every triangle FCL could find touching the node (FCL's tolerance is far below the margin) and
        costs no BVH traversal and no bounding-volume fit per node: a node near a triangle that does not touch it
        is classified again for nothing, and the result is still the one a fresh build gives. */
    class MovedBodies
    {
    public:
        /** Per pose, the triangles whose world box meets a node: passed down the octree, so that a child looks
            only at those of its parent. */
        using Near = std::vector<std::vector<int>>;

        MovedBodies(std::vector<std::shared_ptr<const CollisionBody>> poses, double margin);

        /** Every triangle of every pose: the root's list. */
        Near all() const;
        /** True if the node \a box meets a pose; \a near receives, per pose, the triangles of \a parent whose
            box meets the node grown by twice the margin. */
        bool meets(const Eigen::AlignedBox3d &box, const Near &parent, Near &near) const;

        std::size_t size() const { return poses_.size(); }
        /** The world box of pose \a i. */
        const Eigen::AlignedBox3d &bounds(std::size_t i) const { return bounds_[i]; }

    private:
        std::vector<std::shared_ptr<const CollisionBody>> poses_;
        std::vector<std::vector<Eigen::AlignedBox3d>> triangles_;  ///< per pose, world boxes
        std::vector<Eigen::AlignedBox3d> bounds_;
        double margin_;
    };
}  // namespace ompl_semantic::detail
