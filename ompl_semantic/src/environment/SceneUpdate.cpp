// The environment after one body moved (a task's scene update), recomputing only what the move changed.
#include <chrono>

#include "ompl_semantic/environment/Environment.h"

namespace ompl_semantic
{
    namespace
    {
        Eigen::AlignedBox3d worldBox(const TriangleMesh &mesh, const Eigen::Isometry3d &pose)
        {
            const Eigen::AlignedBox3d local = mesh.bounds();
            Eigen::AlignedBox3d world;
            for (int k = 0; k < 8; ++k)
                world.extend(pose * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
            return world;
        }
    }  // namespace

    std::unique_ptr<Environment> Environment::withBodyAt(const std::string &body, const Eigen::Isometry3d &pose,
                                                         SceneUpdate *update) const
    {
        const auto t0 = std::chrono::steady_clock::now();
        std::size_t moved = scene_.bodies.size();
        for (std::size_t i = 0; i < scene_.bodies.size(); ++i)
            if (scene_.bodies[i].name == body)
                moved = i;
        if (moved == scene_.bodies.size())
            throw InputError({scene_.file}, "no body named '" + body + "' to move");
        SceneUpdate local;
        SceneUpdate &u = update ? *update : local;
        u = SceneUpdate();
        bool ownsPlaces = false;
        for (const auto &p : scene_.places)
            ownsPlaces = ownsPlaces || p.body == body;
        std::unique_ptr<Environment> env;
        if (ownsPlaces)
        {
            // Its holes move with it: places, borders and the graph all change.
            Scene s = scene_;
            s.bodies[moved].pose = pose;
            env = std::make_unique<Environment>(std::move(s));
            u.fullRebuild = true;
            u.cellsClassified = env->freeSpace().cells().size();
        }
        else
            env.reset(new Environment(*this, moved, pose, u));
        u.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return env;
    }

    Environment::Environment(const Environment &previous, std::size_t moved, const Eigen::Isometry3d &pose,
                             SceneUpdate &update)
      : scene_(previous.scene_), bodies_(previous.bodies_)
    {
        RigidBody &b = scene_.bodies[moved];
        const std::vector<Eigen::AlignedBox3d> changed = {worldBox(b.mesh, b.pose), worldBox(b.mesh, pose)};
        b.pose = pose;
        auto cb = std::make_shared<CollisionBody>(*bodies_[moved]);  // the same geometry, the new pose
        cb->pose = pose;
        cb->inversePose = pose.inverse();
        const FreeSpace::Moved change{bodies_[moved], cb};
        bodies_[moved] = cb;
        for (const auto &body : scene_.bodies)
            if (body.movable)
                worlds_[body.name] = std::make_shared<const CollisionWorld>(scene_, body.name, bodies_);
        freeSpace_ = std::make_unique<FreeSpace>(scene_, previous.freeSpace(), bodies_, std::vector{change});
        update.cellsKept = freeSpace_->reusedCells();
        update.cellsClassified = freeSpace_->cells().size() - update.cellsKept;

        // A clearance's FCL distance is measured at the body's inserted pose in the hole: again only where the
        // moved body was or is near that hole.
        clearances_ = previous.clearances_;
        for (auto &c : clearances_)
        {
            const Place *p = scene_.place(c.place);
            const RigidBody *inner = scene_.body(c.body);
            if (c.measured < 0.0 || !p || !inner || c.body == b.name)
                continue;
            Eigen::AlignedBox3d near = p->worldBounds();
            near.min().array() -= inner->mesh.radius();
            near.max().array() += inner->mesh.radius();
            if (!near.intersects(changed[0]) && !near.intersects(changed[1]))
                continue;
            const std::optional<PegInfo> peg = matingPeg(*inner);  // as the fresh build measures it
            const double depth = std::min(peg ? peg->length : inner->length, p->zMax - p->zMin) * 0.5;
            c.measured = worlds_.at(inner->name)->distance(insertedPose(*inner, *p, depth, c.roll, c.worldOffset(*p)));
            ++update.clearancesMeasured;
        }
    }
}  // namespace ompl_semantic
