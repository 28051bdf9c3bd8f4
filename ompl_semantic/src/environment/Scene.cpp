#include "ompl_semantic/environment/Scene.h"

namespace ompl_semantic
{
    bool Place::contains(const Eigen::Vector3d &p) const
    {
        if (kind == Kind::Default)
            return false;
        const Eigen::Vector3d q = pose.inverse() * p;
        if (q.z() < zMin || q.z() > zMax)
            return false;
        return section->signedDistance(q.head<2>() - sectionCenter) >= 0.0;
    }

    double Place::regionVolume() const
    {
        if (kind == Kind::Default)
            return 0.0;
        return section->area() * (zMax - zMin);
    }

    Eigen::AlignedBox3d Place::worldBounds() const
    {
        Eigen::AlignedBox3d box;
        if (kind == Kind::Default)
            return box;
        for (const auto &v : section->vertices)
            for (double z : {zMin, zMax})
                box.extend(pose * Eigen::Vector3d(v.x() + sectionCenter.x(), v.y() + sectionCenter.y(), z));
        return box;
    }

    const RigidBody *Scene::body(const std::string &n) const
    {
        for (const auto &b : bodies)
            if (b.name == n)
                return &b;
        return nullptr;
    }

    const Place *Scene::place(const std::string &n) const
    {
        for (const auto &p : places)
            if (p.name == n)
                return &p;
        return nullptr;
    }

    std::vector<std::string> Scene::movableBodies() const
    {
        std::vector<std::string> out;
        for (const auto &b : bodies)
            if (b.movable)
                out.push_back(b.name);
        return out;
    }
}  // namespace ompl_semantic
