#include "MovedBodies.h"

#include <numeric>

#include "ompl_semantic/environment/CollisionWorld.h"

namespace ompl_semantic::detail
{
    MovedBodies::MovedBodies(std::vector<std::shared_ptr<const CollisionBody>> poses, double margin)
      : poses_(std::move(poses)), margin_(margin)
    {
        for (const auto &body : poses_)
        {
            const auto &model = *body->geometry;
            std::vector<Eigen::AlignedBox3d> boxes(static_cast<std::size_t>(model.num_tris));
            Eigen::AlignedBox3d all;
            for (int t = 0; t < model.num_tris; ++t)
            {
                for (int k = 0; k < 3; ++k)
                    boxes[static_cast<std::size_t>(t)].extend(body->pose * model.vertices[model.tri_indices[t][k]]);
                all.extend(boxes[static_cast<std::size_t>(t)]);
            }
            triangles_.push_back(std::move(boxes));
            bounds_.push_back(all);
        }
    }

    MovedBodies::Near MovedBodies::all() const
    {
        Near out(poses_.size());
        for (std::size_t i = 0; i < poses_.size(); ++i)
        {
            out[i].resize(triangles_[i].size());
            std::iota(out[i].begin(), out[i].end(), 0);
        }
        return out;
    }

    bool MovedBodies::meets(const Eigen::AlignedBox3d &box, const Near &parent, Near &near) const
    {
        Eigen::AlignedBox3d grown = box, wide = box;
        grown.min().array() -= margin_;
        grown.max().array() += margin_;
        wide.min().array() -= 2.0 * margin_;
        wide.max().array() += 2.0 * margin_;
        near.assign(poses_.size(), {});
        bool met = false;
        for (std::size_t i = 0; i < poses_.size(); ++i)
        {
            if (!wide.intersects(bounds_[i]))
                continue;
            for (int t : parent[i])
                if (wide.intersects(triangles_[i][static_cast<std::size_t>(t)]))
                    near[i].push_back(t);
            // No triangle near: the node is wholly inside the solid or wholly outside it, as its centre is.
            const CollisionBody &b = *poses_[i];
            met = met || !near[i].empty() || (grown.intersects(bounds_[i]) && b.inside->contains(b.inversePose * grown.center()));
        }
        return met;
    }
}  // namespace ompl_semantic::detail
