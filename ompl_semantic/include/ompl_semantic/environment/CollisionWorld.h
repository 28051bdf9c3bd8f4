#pragma once

#include <functional>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision_object.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_semantic/environment/Scene.h"

namespace ompl_semantic
{
    /** \brief Point-in-solid test for a closed triangle mesh: parity of the crossings of a +z ray, with the
        triangles bucketed on an xy grid. Needed because FCL's mesh-mesh test sees surfaces only and misses a
        body buried inside solid material. */
    class PointInMesh
    {
    public:
        explicit PointInMesh(const TriangleMesh &mesh, int gridSize = 32);
        /** \brief True if \a p (mesh frame) is inside the solid. */
        bool contains(const Eigen::Vector3d &p) const;
        const Eigen::AlignedBox3d &bounds() const { return bounds_; }

    private:
        std::vector<Eigen::Vector3d> v_;
        std::vector<std::array<int, 3>> t_;
        std::vector<std::vector<int>> buckets_;
        Eigen::AlignedBox3d bounds_;
        int n_;
        double cellX_, cellY_;
    };

    /** \brief FCL geometry of one rigid body, shared by every checker that uses it. */
    struct CollisionBody
    {
        std::string name;
        std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> geometry;
        std::shared_ptr<PointInMesh> inside;
        Eigen::Vector3d probe;  ///< one vertex of the body, body frame: inside another solid iff the body is buried in it
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< scene pose (for obstacles)
        Eigen::Isometry3d inversePose = Eigen::Isometry3d::Identity();
        double radius = 0.0;
    };

    /** \brief Builds the FCL BVH of a mesh. \throws std::runtime_error naming \a what on an FCL error code. */
    std::shared_ptr<CollisionBody> makeCollisionBody(const std::string &what, const TriangleMesh &mesh);

    /** \brief The collision bodies of every body of the scene at its scene pose, in the order of Scene::bodies. */
    std::vector<std::shared_ptr<CollisionBody>> makeSceneBodies(const Scene &scene);

    /** \brief Collision world of one moving body against every other body of the scene at its scene pose: an
        AABB test per obstacle, FCL's narrow phase (OBBRSS BVH) and the containment test for the obstacles whose
        box the body's overlaps.
        Const member functions are thread-safe. */
    class CollisionWorld
    {
    public:
        CollisionWorld(const Scene &scene, const std::string &movingBody);
        /** \brief Shares the already built \a bodies (from makeSceneBodies(scene)) instead of building them again. */
        CollisionWorld(const Scene &scene, const std::string &movingBody,
                       const std::vector<std::shared_ptr<CollisionBody>> &bodies);

        /** \brief True if the moving body at \a pose touches no obstacle and is not inside one. */
        bool isValid(const Eigen::Isometry3d &pose) const;
        /** \brief Smallest distance between the moving body at \a pose and any obstacle (FCL), 0 in contact. */
        double distance(const Eigen::Isometry3d &pose) const;
        /** \brief Name of an obstacle the moving body collides with at \a pose, empty if none. */
        std::string collidingObstacle(const Eigen::Isometry3d &pose) const;
        /** \brief True if the solid convex hull of \a points (world frame) meets the surface of an obstacle: FCL's
            GJK tests the solid hull against each nearby obstacle triangle, so an obstacle inside the hull counts.
            Says nothing of a hull entirely inside an obstacle's material (the caller rules that out). */
        bool hullTouchesObstacle(const std::vector<Eigen::Vector3d> &points) const;

        const RigidBody &moving() const { return *moving_; }
        std::size_t checks() const { return checks_.load(std::memory_order_relaxed); }
        void resetChecks() { checks_ = 0; }

    private:
        /** True if the moving body at \a pose lies inside obstacle \a i's material or \a i inside the body's. */
        bool buried(std::size_t i, const Eigen::Isometry3d &pose, const Eigen::Isometry3d &inverse) const;
        const RigidBody *moving_;
        std::shared_ptr<CollisionBody> movingBody_;
        std::vector<std::shared_ptr<CollisionBody>> obstacles_;
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects_;
        mutable std::atomic<std::size_t> checks_{0};
    };

    /** \brief OMPL validity checker for a free-flying body in SE(3) (ompl::base::SE3StateSpace) over a
        CollisionWorld. Counts the checks it made. Thread-safe. */
    class SceneValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        SceneValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const CollisionWorld> world);
        bool isValid(const ompl::base::State *state) const override;
        double clearance(const ompl::base::State *state) const override;
        std::size_t checks() const { return checks_.load(std::memory_order_relaxed); }
        void resetChecks() { checks_ = 0; }
        const CollisionWorld &world() const { return *world_; }
        /** \brief While set, a check finds every state invalid once \a abandon returns true, which is always
            safe. A planner sets its termination condition here during solve(): stock samplers that try many
            states without asking it (PRM's bridge test) then end within the time limit. */
        void setAbandonCondition(std::function<bool()> abandon) { abandon_ = std::move(abandon); }

    private:
        std::shared_ptr<const CollisionWorld> world_;
        mutable std::atomic<std::size_t> checks_{0};
        std::function<bool()> abandon_;
    };

    /** \brief SE(3) state to pose. */
    /** \brief The SE(3) space of a free-flying body, its position bounded by the scene's workspace. */
    std::shared_ptr<ompl::base::SE3StateSpace> workspaceSpace(const Scene &scene);
    Eigen::Isometry3d stateToPose(const ompl::base::State *state);
    void poseToState(const Eigen::Isometry3d &pose, ompl::base::State *state);
}  // namespace ompl_semantic

#include <ompl/base/MotionValidator.h>

namespace ompl_semantic
{
    /** \brief Motion validation by conservative advancement: at each checked state the FCL distance d to the
        obstacles bounds how far the body may move before it can touch one, so the next check is placed where
        no point of the body has moved more than max(d, resolution). Far from obstacles a motion costs a few
        distance queries; near them the step falls to \a resolution, the same guarantee as OMPL's discrete
        validator at that step (no point moves more than \a resolution between two checks). Interpolation is
        the SE(3) space's (linear position, slerp rotation); a point at radius r moves at most
        |dp| + r * theta over the motion. Thread-safe. */
    class ClearanceMotionValidator : public ompl::base::MotionValidator
    {
    public:
        ClearanceMotionValidator(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const CollisionWorld> world,
                                 double resolution);
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;
        double resolution() const { return resolution_; }
        /** \brief While set, a motion check gives up as soon as \a abandon returns true (it is asked every 32
            steps) and reports the motion invalid, which is always safe. A planner sets its termination condition
            here during solve(), so that one long check at a fine resolution cannot outlast the time limit. */
        void setAbandonCondition(std::function<bool()> abandon) { abandon_ = std::move(abandon); }

    protected:
        bool abandoned() const { return abandon_ && abandon_(); }

    private:
        /** Largest checked t in [0, 1] up to which the motion is valid; 1 if the whole motion is. Without
            \a needLastValid an invalid end state is reported at once (t = 0). */
        double validUntil(const ompl::base::State *s1, const ompl::base::State *s2, bool &valid,
                          bool needLastValid) const;
        std::shared_ptr<const CollisionWorld> world_;
        double resolution_;
        double radius_;
        std::function<bool()> abandon_;
    };
}  // namespace ompl_semantic
