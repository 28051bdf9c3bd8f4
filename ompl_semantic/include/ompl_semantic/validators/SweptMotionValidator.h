#pragma once

#include <atomic>
#include <memory>
#include <string>

#include <Eigen/Geometry>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/validators/ConvexPieces.h"

namespace ompl_semantic
{
    /** \brief Motion validation that proves a translation free in one exact test per convex piece of the body:
        a convex piece translated from pose a to pose b sweeps exactly the convex hull of its vertices at both
        poses, tested against every obstacle mesh with FCL (GJK on the solid hull against each triangle, so an
        obstacle swallowed by the sweep is caught too). A sweep cannot lie entirely inside material, because it
        contains the body at its end poses, which are checked with the containment test. Exact up to FCL's GJK
        tolerance (about 1e-6 m) and ConvexPieces::tolerance(), both far below any motion resolution; a graze
        thinner than the resolution, which the discrete check misses, is caught.

        A motion counts as a translation when no point of the body turns by more than 1e-9 m (radius times the
        rotation angle); every other motion goes to the ClearanceMotionValidator this class extends (the same
        guarantee as before: no point moves more than the resolution between two checks). The last valid state
        of a colliding translation is found by bisection on the swept prefix, to within the resolution, and is
        always valid. Thread-safe. */
    class SweptMotionValidator : public ClearanceMotionValidator
    {
    public:
        SweptMotionValidator(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const CollisionWorld> world,
                             double resolution);
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** \brief True when the motion from \a a to \a b moves no point of the body by more than 1e-9 m through
            rotation, i.e. it is validated by the swept test. */
        bool isTranslation(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) const;
        /** \brief True if translating the body from \a from by \a displacement (world frame) sweeps no obstacle
            surface. The end poses are not checked here. */
        bool sweepFree(const Eigen::Isometry3d &from, const Eigen::Vector3d &displacement) const;

        const ConvexPieces &pieces() const { return pieces_; }
        /** \brief Motions validated by the swept test, and FCL convex-versus-obstacle tests made for them. */
        std::size_t translations() const { return translations_.load(std::memory_order_relaxed); }
        std::size_t sweptTests() const { return tests_.load(std::memory_order_relaxed); }

    private:
        bool hullFree(const std::vector<Eigen::Vector3d> &piece, const Eigen::Isometry3d &from,
                      const Eigen::Vector3d &displacement) const;
        std::shared_ptr<const CollisionWorld> world_;
        ConvexPieces pieces_;
        double bodyRadius_;
        mutable std::atomic<std::size_t> translations_{0}, tests_{0};
    };

    /** \brief Outcome of an independent re-validation of a solved path. */
    struct PathRevalidation
    {
        bool valid = true;
        std::string problem;  ///< empty when valid: "state K is invalid" or "motion K -> K+1 collides at t = ..."
        double seconds = 0.0;
    };

    /** \brief Re-validates \a path for \a body in its own SE(3) space with the plain validity checker and the
        ClearanceMotionValidator at \a resolution (no swept test), so that a path found with one validator is
        judged by another. */
    PathRevalidation revalidatePath(const Environment &env, const std::string &body,
                                    const ompl::geometric::PathGeometric &path, double resolution);
}  // namespace ompl_semantic
