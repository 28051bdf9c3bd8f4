#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/environment/FreeSpace.h"
#include "ompl_semantic/environment/Scene.h"

namespace ompl_semantic
{
    /** \brief Fit of a movable prism-like body in a hole place. */
    struct Clearance
    {
        std::string body, place;
        bool sameShape = false;
        double section = 0.0;      ///< radial clearance of the cross-sections (best roll), metres; < 0: does not fit
        double measured = -1.0;    ///< FCL distance between the body at its inserted pose and the other bodies; -1 if not measured
        double width = 0.0;        ///< the body's smallest cross-section width
        double roll = 0.0;         ///< roll of the body's section that achieves the clearance
        /** \brief Where the peg's axis lies from the hole's at that fit, in the hole's section frame turned to its
            symmetric vector (x); zero but for a non-convex pair (sectionFitWithOffset). */
        Eigen::Vector2d offset = Eigen::Vector2d::Zero();
        /** \brief \a offset in world coordinates, across the axis of hole \a place. */
        Eigen::Vector3d worldOffset(const Place &place) const
        {
            const Eigen::Vector3d x = place.symmetricVector(), y = place.openingDirection().cross(x);
            return offset.x() * x + offset.y() * y;
        }
        double relative() const { return width > 0 ? section / width : 0.0; }
    };

    /** \brief What Environment::withBodyAt() computed again after one body moved, and what it kept. */
    struct SceneUpdate
    {
        std::size_t cellsKept = 0;        ///< octree leaves taken over unchanged
        std::size_t cellsClassified = 0;  ///< octree cells classified with FCL again
        std::size_t clearancesMeasured = 0;  ///< FCL distances at inserted poses measured again
        bool fullRebuild = false;         ///< the body owns places (its holes): everything was built again
        double seconds = 0.0;
    };

    /** \brief The multi-level environment model of one scene (paper 2.4.1): rigid bodies with their FCL
        geometry, the free-space cells, places, borders and the topological graph, and the clearances that
        decide the motion-validation resolution. */
    class Environment
    {
    public:
        /** \throws InputError for any problem of the scene file, its meshes, or its consistency (e.g. two
            bodies in collision at their scene poses). */
        static std::unique_ptr<Environment> load(const std::string &scenePath);
        explicit Environment(Scene scene);

        const Scene &scene() const { return scene_; }
        const FreeSpace &freeSpace() const { return *freeSpace_; }
        const std::vector<Clearance> &clearances() const { return clearances_; }
        const Clearance *clearance(const std::string &body, const std::string &place) const;
        /** \brief Smallest positive clearance of a movable body in a hole of the same shape; nullopt if none. */
        std::optional<double> minClearance() const;
        /** \brief The largest motion (metres, of any point of a body) between two validity checks: the scene's
            'planning: motion_resolution' if given, else half the smallest clearance, else 1 % of the workspace. */
        double motionResolution() const;
        /** \brief The OMPL longest-valid-segment length (SE(3) metric) for moving \a body: the motion resolution
            divided by max(1, 2 r), r the body's radius, because OMPL's SE(3) distance adds the position change and
            half the rotation angle, and a rotation by theta moves a point at r by at most r theta. */
        double longestValidSegment(const std::string &body) const;
        /** \brief The collision world of a movable body, built once and shared (it is thread-safe); for a fixed
            body a new one. */
        std::shared_ptr<const CollisionWorld> collisionWorld(const std::string &movingBody) const;

        /** \brief The pose of \a body inside the hole \a place: its pointing direction against the hole's opening
            direction, its symmetric vector along the hole's (rolled by \a roll), its leading point \a depth below
            the opening, on the hole's axis. */
        Eigen::Isometry3d insertedPose(const RigidBody &body, const Place &place, double depth, double roll,
                                       const Eigen::Vector3d &offset = Eigen::Vector3d::Zero()) const;

        /** \brief This environment with body \a body at \a pose (the scene as a task changes it): the bodies' FCL
            geometry is shared, the collision worlds made again, the free space classified again only in the octree
            cells that meet the body at its old or new pose (FreeSpace's update constructor), the clearances measured
            again only in the holes the body's old and new boxes meet. A body that owns places (a block with holes) makes everything be built again. The result equals
            Environment(scene with the body moved) (test/tasks). \throws InputError if there is no such body. */
        std::unique_ptr<Environment> withBodyAt(const std::string &body, const Eigen::Isometry3d &pose,
                                                SceneUpdate *update = nullptr) const;

    private:
        /** The moved copy of withBodyAt(). */
        Environment(const Environment &previous, std::size_t moved, const Eigen::Isometry3d &pose, SceneUpdate &update);

        Scene scene_;
        std::vector<std::shared_ptr<CollisionBody>> bodies_;  ///< FCL geometry of every body, built once
        std::map<std::string, std::shared_ptr<const CollisionWorld>> worlds_;  ///< per movable body
        std::unique_ptr<FreeSpace> freeSpace_;
        std::vector<Clearance> clearances_;
    };
}  // namespace ompl_semantic
