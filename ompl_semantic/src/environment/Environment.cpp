#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/environment/OntoFit.h"

#include <cmath>

namespace ompl_semantic
{
    std::unique_ptr<Environment> Environment::load(const std::string &scenePath)
    {
        return std::make_unique<Environment>(loadScene(scenePath));
    }

    Environment::Environment(Scene scene) : scene_(std::move(scene)), bodies_(makeSceneBodies(scene_))
    {
        // Bodies must not intersect at their scene poses: a movable body's start in collision cannot be planned from.
        for (const auto &b : scene_.bodies)
        {
            if (!b.movable)
                continue;
            auto world = std::make_shared<const CollisionWorld>(scene_, b.name, bodies_);
            worlds_[b.name] = world;
            if (!world->isValid(b.pose))
            {
                std::string other = world->collidingObstacle(b.pose);
                if (other.empty())
                    other = "another body (it lies inside its solid)";
                throw InputError(b.where, "body '" + b.name + "': its pose is in collision with " + other);
            }
        }
        freeSpace_ = std::make_unique<FreeSpace>(scene_, scene_.octreeDepth, bodies_);

        for (const auto &b : scene_.bodies)
        {
            const std::optional<PegInfo> peg = b.movable && b.geometryType != "block" ? matingPeg(b) : std::nullopt;
            if (!peg)
                continue;
            // A declared peg has its own frame; a body that is its own peg needs both elements to be placed.
            const bool placeable = !peg->ofWholeBody || (b.elements.pointingDirection && b.elements.symmetricVector);
            for (const auto &p : scene_.places)
            {
                if (p.kind != Place::Kind::Hole || p.onto)  // a shaft's place: ontoClearances below
                    continue;
                Clearance c;
                c.body = b.name;
                c.place = p.name;
                c.sameShape = peg->ofWholeBody ? b.shape == p.shape : peg->shape() == p.shape;
                c.width = peg->section.minWidth();
                // Compare the sections in the hole's frame, which is the peg's frame once the peg is in (Peg.h),
                // each turned so that its symmetric vector is the x axis. The best roll is then the angle between
                // the two symmetric vectors, which is how insertedPose() and the query's goal use it; the
                // hole's section is stored with its rotation applied, and comparing it as stored counted that
                // rotation twice (a 12-gon hole rotated by 10 degrees was entered 20 degrees off).
                c.section = sectionFitWithOffset(peg->canonicalSection(), p.section->rotated(-p.sectionRotation), &c.roll,
                                                 &c.offset);
                if (c.section > 0.0 && placeable)
                {
                    const double depth = std::min(peg->length, p.zMax - p.zMin) * 0.5;
                    c.measured = worlds_.at(b.name)->distance(insertedPose(b, p, depth, c.roll, c.worldOffset(p)));
                }
                clearances_.push_back(c);
            }
        }
        for (const auto &c : ontoClearances(scene_))
            clearances_.push_back(c);
    }

    const Clearance *Environment::clearance(const std::string &body, const std::string &place) const
    {
        for (const auto &c : clearances_)
            if (c.body == body && c.place == place)
                return &c;
        return nullptr;
    }

    std::optional<double> Environment::minClearance() const
    {
        std::optional<double> best;
        for (const auto &c : clearances_)
        {
            if (!c.sameShape || c.section <= 0.0)
                continue;
            const double v = c.measured > 0.0 ? std::min(c.measured, c.section) : c.section;
            if (!best || v < *best)
                best = v;
        }
        return best;
    }

    double Environment::motionResolution() const
    {
        if (scene_.motionResolution)
            return *scene_.motionResolution;
        if (auto c = minClearance())
            return *c / 2.0;
        return 0.01 * scene_.workspace.sizes().maxCoeff();
    }

    double Environment::longestValidSegment(const std::string &body) const
    {
        const RigidBody *b = scene_.body(body);
        const double r = b ? b->mesh.radius() : 0.0;
        return motionResolution() / std::max(1.0, 2.0 * r);
    }

    std::shared_ptr<const CollisionWorld> Environment::collisionWorld(const std::string &movingBody) const
    {
        auto it = worlds_.find(movingBody);
        if (it != worlds_.end())
            return it->second;
        return std::make_shared<CollisionWorld>(scene_, movingBody, bodies_);
    }

    Eigen::Isometry3d Environment::insertedPose(const RigidBody &body, const Place &place, double depth, double roll,
                                                const Eigen::Vector3d &offset) const
    {
        const std::optional<PegInfo> peg = matingPeg(body);
        const PegInfo lead = peg ? *peg : PegInfo{};
        const Eigen::Vector3d p = peg ? lead.direction
                                      : body.elements.pointingDirection.value_or(-Eigen::Vector3d::UnitZ()).normalized();
        Eigen::Vector3d s = peg ? lead.symmetricVector : body.elements.symmetricVector.value_or(Eigen::Vector3d::UnitX());
        s = (s - s.dot(p) * p).normalized();
        const Eigen::Vector3d into = -place.openingDirection();
        Eigen::Vector3d t = Eigen::AngleAxisd(roll, place.openingDirection()) * place.symmetricVector();
        t = (t - t.dot(into) * into).normalized();
        Eigen::Matrix3d B, T;
        B << p, s, p.cross(s);
        T << into, t, into.cross(t);
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = T * B.transpose();
        // The peg's tip at the depth: on the body's axis for a body that is its own peg (as it always was).
        const Eigen::Vector3d tip = peg ? lead.tip : Eigen::Vector3d(p * body.extentAlong(p));
        const Eigen::Vector3d leadWorld = place.openingCenter() + offset + into * depth;
        pose.translation() = leadWorld - pose.linear() * tip;
        return pose;
    }
}  // namespace ompl_semantic
