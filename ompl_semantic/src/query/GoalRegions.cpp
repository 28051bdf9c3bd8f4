#include "ompl_semantic/query/GoalRegions.h"

#include <algorithm>
#include <cmath>

namespace ompl_semantic
{
    namespace
    {
        Eigen::Vector3d pointingOf(const RigidBody &object)
        {
            return object.elements.pointingDirection.value_or(-Eigen::Vector3d::UnitZ()).normalized();
        }

        /** The orientation \a rotation exactly: the pointing direction and a vector across it where they are now. */
        samplers::GoalOrientationSpec exactly(const RigidBody &object, const Eigen::Matrix3d &rotation)
        {
            const Eigen::Vector3d p = pointingOf(object);
            Eigen::Vector3d across = object.elements.symmetricVector.value_or(p.unitOrthogonal());
            across = across - across.dot(p) * p;
            across = across.norm() > 1e-9 ? across.normalized() : p.unitOrthogonal();
            samplers::GoalOrientationSpec o;
            o.primary = {p, rotation * p};
            o.secondary = samplers::AxisConstraint{across, rotation * across};
            o.symmetryOrder = 1;
            return o;
        }

        double angleToleranceOf(const RigidBody &object, double tolerance)
        {
            return std::max(tolerance / std::max(object.mesh.radius(), 1e-3), 1e-3);
        }
    }  // namespace

    PutPosture putPosture(const RigidBody &object, const ActionSpec &action, const Place &region)
    {
        const Eigen::Vector3d up = region.openingDirection();
        PutPosture p;
        if (action.upright)
            p.down = pointingOf(object);
        else if (action.faceDown)
            p.down = action.faceDown->normalized();
        else
            p.down = (object.pose.linear().transpose() * -up).normalized();
        p.height = object.extentAlong(p.down) + object.extentAlong(-p.down);
        const Eigen::Vector3d c = object.mesh.bounds().center();
        p.lead = c + p.down * (object.extentAlong(p.down) - c.dot(p.down));
        for (const auto &v : object.mesh.vertices)
        {
            const Eigen::Vector3d r = v - p.lead;
            p.footprintRadius = std::max(p.footprintRadius, (r - r.dot(p.down) * p.down).norm());
        }
        // The current orientation turned the least way that puts down along -up, then turned about the vertical.
        const Eigen::Matrix3d base =
            Eigen::Quaterniond::FromTwoVectors(object.pose.linear() * p.down, -up).toRotationMatrix() * object.pose.linear();
        const Eigen::Vector3d u = region.pose.linear().col(0), v = region.pose.linear().col(1);
        double bestRoom = -INFINITY;
        for (int k = 0; k < 36; ++k)
        {
            const Eigen::Matrix3d R = Eigen::AngleAxisd(k * M_PI / 36.0, up).toRotationMatrix() * base;
            Eigen::Vector2d half = Eigen::Vector2d::Zero();
            for (const auto &vertex : object.mesh.vertices)
            {
                const Eigen::Vector3d w = R * (vertex - p.lead);
                half = half.cwiseMax(Eigen::Vector2d(std::abs(w.dot(u)), std::abs(w.dot(v))));
            }
            const double room = std::min(0.5 * region.size.x() - half.x(), 0.5 * region.size.y() - half.y());
            if (room > bestRoom)
            {
                bestRoom = room;
                p.keptRotation = R;
                p.keptHalfExtents = half;
            }
        }
        return p;
    }

    InsertionRegion extractRegion(const RigidBody &object, const Place &hole, double clearance)
    {
        // Out of a hole the object leads with its pointing end; off a shaft, a part (a gear, a washer) leads with
        // its end nearest the shaft's base, whatever its pointing direction: the body-frame direction against
        // the withdrawal.
        const Eigen::Vector3d p = hole.onto ? Eigen::Vector3d(object.pose.linear().transpose() * -hole.openingDirection())
                                            : pointingOf(object);
        InsertionRegion r;
        r.into = hole.openingDirection();  // out of the hole, or over the shaft's tip
        r.leadBody = p * object.extentAlong(p);
        // The line through the leading point as it is now, parallel to the axis: the straight withdrawal.
        const Eigen::Vector3d lead = object.pose * r.leadBody;
        r.openingCenter = lead + r.into * (hole.openingCenter() - lead).dot(r.into);
        const double length = object.extentAlong(p) + object.extentAlong(-p);
        const double margin = std::max(2.0 * clearance, 1e-3);
        r.minDepth = margin;
        r.maxDepth = margin + std::max(margin, 0.25 * length);
        r.tolerance = std::max(clearance, 1e-4);
        r.angleTolerance = angleToleranceOf(object, r.tolerance);
        r.orientation = exactly(object, object.pose.linear());
        return r;
    }

    std::optional<InsertionRegion> putRegion(const RigidBody &object, const Place &region, const ActionSpec &action,
                                             double gap)
    {
        const PutPosture posture = putPosture(object, action, region);
        InsertionRegion r;
        r.into = -region.openingDirection();
        r.openingCenter = region.openingCenter();
        r.leadBody = posture.lead;
        const double depth = region.zMax - region.zMin;
        r.maxDepth = depth - gap;
        r.minDepth = action.rest ? depth - 3.0 * gap : posture.height + gap;
        if (r.minDepth < posture.height || r.minDepth > r.maxDepth)
            return std::nullopt;
        r.lateralAxis = region.pose.linear().col(0);
        r.tolerance = std::max(gap, 1e-4);
        r.angleTolerance = angleToleranceOf(object, r.tolerance);
        const Eigen::Vector2d half = 0.5 * region.size.head<2>();
        r.lateral = half - Eigen::Vector2d::Constant(posture.footprintRadius + gap);
        if (r.lateral.minCoeff() >= 0.0)
        {
            r.orientation.primary = {posture.down, r.into};
            r.orientation.symmetryOrder = 0;  // any turn about the vertical
            return r;
        }
        r.lateral = half - posture.keptHalfExtents - Eigen::Vector2d::Constant(gap);
        if (r.lateral.minCoeff() < 0.0)
            return std::nullopt;
        r.orientation = exactly(object, posture.keptRotation);
        return r;
    }

    InsertionRegion moveRegion(const RigidBody &object, const Eigen::Isometry3d &goal, double tolerance)
    {
        const Eigen::Vector3d p = pointingOf(object);
        InsertionRegion r;
        r.leadBody = p * object.extentAlong(p);
        r.into = goal.linear() * p;
        r.openingCenter = goal * r.leadBody;
        r.minDepth = r.maxDepth = 0.0;
        r.tolerance = std::max(tolerance, 1e-4);
        r.angleTolerance = angleToleranceOf(object, r.tolerance);
        r.orientation = exactly(object, goal.linear());
        return r;
    }

    Eigen::Isometry3d moveTargetPose(const RigidBody &object, const MoveTarget &target)
    {
        if (!target.atCentroid || object.mesh.vertices.empty())
            return target.pose;
        Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
        for (const auto &v : object.mesh.vertices)
            centroid += v;
        centroid /= static_cast<double>(object.mesh.vertices.size());
        Eigen::Isometry3d pose = target.pose;
        pose.translation() -= pose.linear() * centroid;
        return pose;
    }
}  // namespace ompl_semantic
