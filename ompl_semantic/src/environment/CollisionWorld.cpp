#include "ompl_semantic/environment/CollisionWorld.h"

#include <cmath>
#include <stdexcept>

#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace ompl_semantic
{
    // ----------------------------------------------------------------------------------------------
    // PointInMesh

    PointInMesh::PointInMesh(const TriangleMesh &mesh, int gridSize)
      : v_(mesh.vertices), t_(mesh.triangles), bounds_(mesh.bounds()), n_(gridSize)
    {
        const Eigen::Vector3d size = bounds_.sizes();
        cellX_ = std::max(size.x(), 1e-12) / n_;
        cellY_ = std::max(size.y(), 1e-12) / n_;
        buckets_.resize(static_cast<std::size_t>(n_ * n_));
        for (std::size_t i = 0; i < t_.size(); ++i)
        {
            double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
            for (int k = 0; k < 3; ++k)
            {
                const auto &p = v_[t_[i][k]];
                x0 = std::min(x0, p.x());
                x1 = std::max(x1, p.x());
                y0 = std::min(y0, p.y());
                y1 = std::max(y1, p.y());
            }
            const int i0 = std::clamp(static_cast<int>((x0 - bounds_.min().x()) / cellX_), 0, n_ - 1);
            const int i1 = std::clamp(static_cast<int>((x1 - bounds_.min().x()) / cellX_), 0, n_ - 1);
            const int j0 = std::clamp(static_cast<int>((y0 - bounds_.min().y()) / cellY_), 0, n_ - 1);
            const int j1 = std::clamp(static_cast<int>((y1 - bounds_.min().y()) / cellY_), 0, n_ - 1);
            for (int a = i0; a <= i1; ++a)
                for (int b = j0; b <= j1; ++b)
                    buckets_[static_cast<std::size_t>(a * n_ + b)].push_back(static_cast<int>(i));
        }
    }

    bool PointInMesh::contains(const Eigen::Vector3d &query) const
    {
        if (!bounds_.contains(query))
            return false;
        // A fixed, tiny, irrational offset keeps the ray off the edges and vertices of axis-aligned meshes.
        const double px = query.x() + 1.234567e-9 * std::max(cellX_, 1e-3);
        const double py = query.y() + 2.718281e-9 * std::max(cellY_, 1e-3);
        const int a = std::clamp(static_cast<int>((px - bounds_.min().x()) / cellX_), 0, n_ - 1);
        const int b = std::clamp(static_cast<int>((py - bounds_.min().y()) / cellY_), 0, n_ - 1);
        int crossings = 0;
        for (int i : buckets_[static_cast<std::size_t>(a * n_ + b)])
        {
            const Eigen::Vector3d &p0 = v_[t_[i][0]], &p1 = v_[t_[i][1]], &p2 = v_[t_[i][2]];
            const double d1 = (p1.x() - p0.x()) * (py - p0.y()) - (p1.y() - p0.y()) * (px - p0.x());
            const double d2 = (p2.x() - p1.x()) * (py - p1.y()) - (p2.y() - p1.y()) * (px - p1.x());
            const double d3 = (p0.x() - p2.x()) * (py - p2.y()) - (p0.y() - p2.y()) * (px - p2.x());
            const bool inside = (d1 > 0 && d2 > 0 && d3 > 0) || (d1 < 0 && d2 < 0 && d3 < 0);
            if (!inside)
                continue;
            // z of the triangle's plane above (px, py)
            const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
            if (std::abs(n.z()) < 1e-300)
                continue;
            const double z = p0.z() - (n.x() * (px - p0.x()) + n.y() * (py - p0.y())) / n.z();
            if (z > query.z())
                ++crossings;
        }
        return (crossings % 2) == 1;
    }

    // ----------------------------------------------------------------------------------------------

    std::shared_ptr<CollisionBody> makeCollisionBody(const std::string &what, const TriangleMesh &mesh)
    {
        auto body = std::make_shared<CollisionBody>();
        body->name = what;
        body->geometry = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        std::vector<fcl::Vector3d> ps(mesh.vertices.begin(), mesh.vertices.end());
        std::vector<fcl::Triangle> ts;
        ts.reserve(mesh.triangles.size());
        for (const auto &t : mesh.triangles)
            ts.emplace_back(t[0], t[1], t[2]);
        int rc = body->geometry->beginModel(static_cast<int>(ts.size()), static_cast<int>(ps.size()));
        if (rc == fcl::BVH_OK)
            rc = body->geometry->addSubModel(ps, ts);
        if (rc == fcl::BVH_OK)
            rc = body->geometry->endModel();
        if (rc != fcl::BVH_OK)
            throw std::runtime_error(what + ": FCL could not build the collision model (BVH return code " +
                                     std::to_string(rc) + ")");
        body->geometry->computeLocalAABB();
        body->inside = std::make_shared<PointInMesh>(mesh);
        body->probe = mesh.vertices.front();
        body->radius = mesh.radius();
        return body;
    }

    std::vector<std::shared_ptr<CollisionBody>> makeSceneBodies(const Scene &scene)
    {
        std::vector<std::shared_ptr<CollisionBody>> out;
        for (const auto &b : scene.bodies)
        {
            auto cb = makeCollisionBody(scene.file + ": body '" + b.name + "'", b.mesh);
            cb->pose = b.pose;
            cb->inversePose = b.pose.inverse();
            out.push_back(cb);
        }
        return out;
    }

    CollisionWorld::CollisionWorld(const Scene &scene, const std::string &movingBody)
      : CollisionWorld(scene, movingBody, makeSceneBodies(scene))
    {
    }

    CollisionWorld::CollisionWorld(const Scene &scene, const std::string &movingBody,
                                   const std::vector<std::shared_ptr<CollisionBody>> &bodies)
    {
        moving_ = scene.body(movingBody);
        if (!moving_)
            throw std::invalid_argument("no body named '" + movingBody + "' in " + scene.file);
        if (bodies.size() != scene.bodies.size())
            throw std::invalid_argument("CollisionWorld: one collision body per scene body expected");
        for (std::size_t i = 0; i < scene.bodies.size(); ++i)
        {
            if (scene.bodies[i].name == movingBody)
            {
                movingBody_ = bodies[i];
                continue;
            }
            const auto &cb = bodies[i];
            auto obj = std::make_unique<fcl::CollisionObjectd>(cb->geometry, cb->pose.linear(), cb->pose.translation());
            obj->computeAABB();
            objects_.push_back(std::move(obj));
            obstacles_.push_back(cb);
        }
    }

    bool CollisionWorld::buried(std::size_t i, const Eigen::Isometry3d &pose, const Eigen::Isometry3d &inverse) const
    {
        const CollisionBody &o = *obstacles_[i];
        // The moving body lies entirely inside the obstacle ...
        if (o.inside->contains(o.inversePose * (pose * movingBody_->probe)))
            return true;
        // ... or the obstacle lies entirely inside the moving body.
        return movingBody_->inside->contains(inverse * (o.pose * o.probe));
    }

    bool CollisionWorld::isValid(const Eigen::Isometry3d &pose) const
    {
        checks_.fetch_add(1, std::memory_order_relaxed);
        fcl::CollisionObjectd obj(movingBody_->geometry, pose.linear(), pose.translation());
        obj.computeAABB();
        const fcl::AABBd &box = obj.getAABB();
        const Eigen::Isometry3d inverse = pose.inverse();
        // The scenes hold a handful of bodies: an AABB test per obstacle is cheaper than the dynamic tree's
        // traversal, and it also decides whether the containment probe can matter (a body inside another's
        // material, or around it, overlaps its bounding box).
        for (std::size_t i = 0; i < objects_.size(); ++i)
        {
            if (!box.overlap(objects_[i]->getAABB()))
                continue;
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            if (fcl::collide(&obj, objects_[i].get(), request, result) > 0 || buried(i, pose, inverse))
                return false;
        }
        return true;
    }

    std::string CollisionWorld::collidingObstacle(const Eigen::Isometry3d &pose) const
    {
        fcl::CollisionObjectd obj(movingBody_->geometry, pose.linear(), pose.translation());
        obj.computeAABB();
        for (std::size_t i = 0; i < objects_.size(); ++i)
        {
            fcl::CollisionRequestd req;
            fcl::CollisionResultd res;
            fcl::collide(&obj, objects_[i].get(), req, res);
            if (res.isCollision())
                return obstacles_[i]->name;
        }
        return {};
    }

    bool CollisionWorld::hullTouchesObstacle(const std::vector<Eigen::Vector3d> &points) const
    {
        // No faces: FCL's Convex then finds support points by a linear scan over the points, which is the support
        // of their convex hull, so no hull needs to be built.
        auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(points.begin(), points.end());
        auto hull = std::make_shared<fcl::Convexd>(vertices, 0, std::make_shared<std::vector<int>>());
        hull->computeLocalAABB();
        fcl::CollisionObjectd obj(hull);
        obj.computeAABB();
        for (const auto &o : objects_)
        {
            if (!obj.getAABB().overlap(o->getAABB()))
                continue;
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            if (fcl::collide(&obj, o.get(), request, result) > 0)
                return true;
        }
        return false;
    }

    double CollisionWorld::distance(const Eigen::Isometry3d &pose) const
    {
        fcl::CollisionObjectd obj(movingBody_->geometry, pose.linear(), pose.translation());
        obj.computeAABB();
        double best = std::numeric_limits<double>::infinity();
        for (const auto &o : objects_)
        {
            fcl::DistanceRequestd req;
            req.enable_signed_distance = false;
            fcl::DistanceResultd res;
            fcl::distance(&obj, o.get(), req, res);
            best = std::min(best, std::max(0.0, res.min_distance));
        }
        return best;
    }

    // ----------------------------------------------------------------------------------------------

    Eigen::Isometry3d stateToPose(const ompl::base::State *state)
    {
        const auto *s = state->as<ompl::base::SE3StateSpace::StateType>();
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
        const auto &r = s->rotation();
        pose.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
        return pose;
    }

    std::shared_ptr<ompl::base::SE3StateSpace> workspaceSpace(const Scene &scene)
    {
        auto space = std::make_shared<ompl::base::SE3StateSpace>();
        ompl::base::RealVectorBounds bounds(3);
        for (int a = 0; a < 3; ++a)
        {
            bounds.setLow(a, scene.workspace.min()[a]);
            bounds.setHigh(a, scene.workspace.max()[a]);
        }
        space->setBounds(bounds);
        return space;
    }

    void poseToState(const Eigen::Isometry3d &pose, ompl::base::State *state)
    {
        auto *s = state->as<ompl::base::SE3StateSpace::StateType>();
        s->setXYZ(pose.translation().x(), pose.translation().y(), pose.translation().z());
        Eigen::Quaterniond q(pose.linear());
        q.normalize();
        s->rotation().w = q.w();
        s->rotation().x = q.x();
        s->rotation().y = q.y();
        s->rotation().z = q.z();
    }

    SceneValidityChecker::SceneValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                               std::shared_ptr<const CollisionWorld> world)
      : ompl::base::StateValidityChecker(si), world_(std::move(world))
    {
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    bool SceneValidityChecker::isValid(const ompl::base::State *state) const
    {
        checks_.fetch_add(1, std::memory_order_relaxed);
        if (abandon_ && abandon_())
            return false;
        if (!si_->satisfiesBounds(state))
            return false;
        return world_->isValid(stateToPose(state));
    }

    double SceneValidityChecker::clearance(const ompl::base::State *state) const
    {
        return world_->distance(stateToPose(state));
    }
}  // namespace ompl_semantic

namespace ompl_semantic
{
    ClearanceMotionValidator::ClearanceMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                       std::shared_ptr<const CollisionWorld> world, double resolution)
      : ompl::base::MotionValidator(si), world_(std::move(world)), resolution_(resolution),
        radius_(world_->moving().mesh.radius())
    {
    }

    double ClearanceMotionValidator::validUntil(const ompl::base::State *s1, const ompl::base::State *s2, bool &valid,
                                                bool needLastValid) const
    {
        valid = true;
        const Eigen::Isometry3d a = stateToPose(s1), b = stateToPose(s2);
        const double dp = (b.translation() - a.translation()).norm();
        const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
        const double theta = qa.angularDistance(qb);
        const double sweep = dp + radius_ * theta;  // largest displacement of any point over the whole motion
        // Failing fast on an invalid end is only right when nobody asks where the motion stops being valid.
        if (!needLastValid && !si_->isValid(s2))
        {
            valid = false;
            ++invalid_;
            return 0.0;
        }
        if (sweep <= 0.0)
        {
            ++valid_;
            return 1.0;
        }
        ompl::base::State *s = si_->allocState();
        const double minStep = resolution_ / sweep;
        double t = 0.0, lastOk = 0.0;
        bool ok = true;
        // Near an obstacle the distance only confirms the finest step: skip the (costlier) distance query for a
        // while there and rely on collision checks at the finest step, which is the discrete guarantee.
        int skipDistance = 0;
        double step = minStep;
        // Whether the state at t lies within the free sweep proven by the last distance: then it needs no collision
        // check (no point has moved more than that distance since a valid state, so no surface was crossed and the
        // body cannot have entered solid material either), only the distance that sets the next step.
        bool covered = false;
        for (unsigned iteration = 1;; ++iteration)
        {
            if (abandon_ && iteration % 32 == 0 && abandon_())
            {
                ok = false;
                break;
            }
            si_->getStateSpace()->interpolate(s1, s2, t, s);
            if (covered ? !si_->satisfiesBounds(s) : !si_->isValid(s))
            {
                ok = false;
                // A long step was justified by the distance at lastOk, so everything short of t is free: the last
                // valid state lies one finest step before t, not back at lastOk.
                if (needLastValid && t - lastOk > minStep)
                {
                    si_->getStateSpace()->interpolate(s1, s2, t - minStep, s);
                    if (si_->isValid(s))
                        lastOk = t - minStep;
                }
                break;
            }
            covered = false;
            if (skipDistance > 0)
            {
                --skipDistance;
                step = minStep;
            }
            else
            {
                const double d = world_->distance(stateToPose(s));
                // A margin of 1 % on the proven sweep against rounding in the interpolation.
                const double free = 0.99 * d / sweep;
                covered = free >= minStep;
                step = covered ? free : minStep;
                if (d < 4.0 * resolution_)
                    skipDistance = 64;
            }
            lastOk = t;
            if (t >= 1.0)
                break;
            t = std::min(1.0, t + step);
        }
        si_->freeState(s);
        if (!ok)
        {
            valid = false;
            ++invalid_;
            return lastOk;
        }
        ++valid_;
        return 1.0;
    }

    bool ClearanceMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        bool valid = false;
        validUntil(s1, s2, valid, false);
        return valid;
    }

    bool ClearanceMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                               std::pair<ompl::base::State *, double> &lastValid) const
    {
        bool valid = false;
        const double t = validUntil(s1, s2, valid, true);
        if (!valid)
        {
            lastValid.second = t;
            if (lastValid.first)
                si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
        }
        return valid;
    }
}  // namespace ompl_semantic
