#include "ompl_semantic/environment/Occupancy.h"

#include "ompl_semantic/environment/CollisionWorld.h"

namespace ompl_semantic
{
    namespace
    {
        bool vertexInside(const RigidBody &body, const Place &hole, const Eigen::Isometry3d &bodyToPlace)
        {
            const double eps = 1e-6;
            for (const auto &v : body.mesh.vertices)
            {
                const Eigen::Vector3d q = bodyToPlace * v;
                if (q.z() > hole.zMin + eps && q.z() < hole.zMax - eps &&
                    hole.section->signedDistance(q.head<2>() - hole.sectionCenter) > eps)
                    return true;
            }
            return false;
        }

        bool axisInsideSolid(const RigidBody &body, const Place &hole, const Eigen::Isometry3d &placeToBody)
        {
            const PointInMesh solid(body.mesh);
            for (int k = 1; k <= 5; ++k)
            {
                const double z = hole.zMin + (hole.zMax - hole.zMin) * k / 6.0;
                if (solid.contains(placeToBody * Eigen::Vector3d(hole.sectionCenter.x(), hole.sectionCenter.y(), z)))
                    return true;
            }
            return false;
        }
        /** The world box of the body's body-frame box at its pose (holds the mesh, without copying it). */
        Eigen::AlignedBox3d worldBox(const RigidBody &body)
        {
            const Eigen::AlignedBox3d local = body.mesh.bounds();
            Eigen::AlignedBox3d world;
            for (int k = 0; k < 8; ++k)
                world.extend(body.pose * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
            return world;
        }

        bool occupies(const RigidBody &body, const Eigen::AlignedBox3d &box, const Place &hole)
        {
            if (hole.kind != Place::Kind::Hole || !hole.section || body.name == hole.body || body.mesh.vertices.empty())
                return false;
            if (!box.intersects(hole.worldBounds()))
                return false;
            const Eigen::Isometry3d bodyToPlace = hole.pose.inverse() * body.pose;
            return vertexInside(body, hole, bodyToPlace) || axisInsideSolid(body, hole, bodyToPlace.inverse());
        }
    }  // namespace

    bool occupiesHole(const RigidBody &body, const Place &hole)
    {
        return occupies(body, worldBox(body), hole);
    }

    std::vector<HoleOccupant> holeOccupants(const Scene &scene)
    {
        std::vector<Eigen::AlignedBox3d> boxes;
        for (const auto &b : scene.bodies)
            boxes.push_back(worldBox(b));
        std::vector<HoleOccupant> out;
        for (const auto &p : scene.places)
            for (std::size_t i = 0; i < scene.bodies.size(); ++i)
                if (occupies(scene.bodies[i], boxes[i], p))
                    out.push_back({scene.bodies[i].name, p.name});
        return out;
    }
}  // namespace ompl_semantic
