#include "ompl_semantic/features/HoleOverlap.h"

#include <memory>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

namespace ompl_semantic::features
{
    std::optional<std::pair<std::size_t, std::size_t>> firstOverlap(const std::vector<HolePrism> &prisms, double shrink)
    {
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
        objects.reserve(prisms.size());
        for (const auto &p : prisms)
        {
            Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
            for (const auto &v : p.vertices)
                centroid += v;
            centroid /= static_cast<double>(std::max<std::size_t>(p.vertices.size(), 1));
            auto points = std::make_shared<std::vector<fcl::Vector3d>>();
            for (const auto &v : p.vertices)
                points->push_back(centroid + (1.0 - shrink) * (v - centroid));
            // No faces: FCL's Convex finds support points by a scan of the points, the support of their hull.
            auto hull = std::make_shared<fcl::Convexd>(points, 0, std::make_shared<std::vector<int>>());
            hull->computeLocalAABB();
            objects.push_back(std::make_unique<fcl::CollisionObjectd>(hull));
            objects.back()->computeAABB();
        }
        for (std::size_t i = 0; i < objects.size(); ++i)
            for (std::size_t j = i + 1; j < objects.size(); ++j)
            {
                if (!objects[i]->getAABB().overlap(objects[j]->getAABB()))
                    continue;
                fcl::CollisionRequestd request;
                fcl::CollisionResultd result;
                if (fcl::collide(objects[i].get(), objects[j].get(), request, result) > 0)
                    return std::make_pair(i, j);
            }
        return std::nullopt;
    }
}  // namespace ompl_semantic::features
