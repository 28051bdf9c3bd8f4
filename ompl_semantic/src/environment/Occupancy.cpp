#include "ompl_semantic/environment/Occupancy.h"

#include <cmath>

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

        /** A bore of \a body parallel to the shaft of \a place that holds the shaft's axis over their common span. */
        bool aroundShaft(const RigidBody &body, const Place &place)
        {
            for (const HoleInfo &bore : body.holes)
            {
                // The shaft's axis in the bore's frame.
                const Eigen::Isometry3d placeToBore = (body.pose * bore.frame).inverse() * place.pose;
                const Eigen::Vector3d a = placeToBore * Eigen::Vector3d(place.sectionCenter.x(), place.sectionCenter.y(), place.zMin);
                const Eigen::Vector3d b = placeToBore * Eigen::Vector3d(place.sectionCenter.x(), place.sectionCenter.y(), place.zMax);
                const Eigen::Vector3d d = b - a;
                if (std::abs(d.normalized().z()) < std::cos(5.0 * M_PI / 180.0))
                    continue;
                const double lo = std::max(std::min(bore.floor, bore.top), std::min(a.z(), b.z()));
                const double hi = std::min(std::max(bore.floor, bore.top), std::max(a.z(), b.z()));
                if (!(hi > lo))
                    continue;
                const Eigen::Vector3d mid = a + d * ((0.5 * (lo + hi) - a.z()) / d.z());
                if (bore.cut.section.signedDistance(mid.head<2>() - bore.cut.center) > 0.0)
                    return true;
            }
            return false;
        }

        bool occupies(const RigidBody &body, const Eigen::AlignedBox3d &box, const Place &hole)
        {
            if (hole.kind != Place::Kind::Hole || !hole.section || body.name == hole.body || body.mesh.vertices.empty())
                return false;
            if (!box.intersects(hole.worldBounds()))
                return false;
            if (hole.onto)
                return aroundShaft(body, hole);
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
