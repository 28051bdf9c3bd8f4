#include "ompl_semantic/validators/SweptMotionValidator.h"

#include <chrono>
#include <future>
#include <cmath>

#include <ompl/base/spaces/SE3StateSpace.h>

namespace ompl_semantic
{
    namespace
    {
        // Largest displacement (metres) that rotation may give a point of the body for the motion still to count
        // as a translation: below FCL's GJK tolerance, so the hull of the end poses is the swept volume.
        constexpr double kRotationSlack = 1e-9;
    }  // namespace

    SweptMotionValidator::SweptMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                               std::shared_ptr<const CollisionWorld> world, double resolution)
      : ClearanceMotionValidator(si, world, resolution), world_(std::move(world)),
        pieces_(convexPieces(world_->moving())), bodyRadius_(world_->moving().mesh.radius())
    {
    }

    bool SweptMotionValidator::isTranslation(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) const
    {
        const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
        return bodyRadius_ * qa.angularDistance(qb) <= kRotationSlack;
    }

    bool SweptMotionValidator::hullFree(const std::vector<Eigen::Vector3d> &piece, const Eigen::Isometry3d &from,
                                        const Eigen::Vector3d &displacement) const
    {
        std::vector<Eigen::Vector3d> points;
        points.reserve(2 * piece.size());
        for (const auto &p : piece)
        {
            const Eigen::Vector3d w = from * p;
            points.push_back(w);
            points.push_back(w + displacement);
        }
        tests_.fetch_add(1, std::memory_order_relaxed);
        return !world_->hullTouchesObstacle(points);
    }

    bool SweptMotionValidator::sweepFree(const Eigen::Isometry3d &from, const Eigen::Vector3d &displacement) const
    {
        // The sweep of the body's hull contains the body's sweep: when it is free, so is the body's.
        if (hullFree(pieces_.hull, from, displacement))
            return true;
        if (pieces_.kind == ConvexPieces::Kind::Convex)
            return false;
        for (const auto &piece : pieces_.pieces)
            if (!hullFree(piece, from, displacement))
                return false;
        return true;
    }

    bool SweptMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        const Eigen::Isometry3d a = stateToPose(s1), b = stateToPose(s2);
        if (!isTranslation(a, b))
            return ClearanceMotionValidator::checkMotion(s1, s2);
        translations_.fetch_add(1, std::memory_order_relaxed);
        // The end poses carry the containment guarantee: the sweep contains the body there, outside all material,
        // and a connected sweep that touches no obstacle surface cannot then reach inside one.
        const bool valid = !abandoned() && si_->isValid(s1) && si_->isValid(s2) &&
                           sweepFree(a, b.translation() - a.translation());
        if (valid)
            ++valid_;
        else
            ++invalid_;
        return valid;
    }

    bool SweptMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                           std::pair<ompl::base::State *, double> &lastValid) const
    {
        const Eigen::Isometry3d a = stateToPose(s1), b = stateToPose(s2);
        if (!isTranslation(a, b))
            return ClearanceMotionValidator::checkMotion(s1, s2, lastValid);
        translations_.fetch_add(1, std::memory_order_relaxed);
        const Eigen::Vector3d d = b.translation() - a.translation();
        auto report = [&](double t) {
            lastValid.second = t;
            if (lastValid.first)
                si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
            ++invalid_;
            return false;
        };
        if (abandoned() || !si_->isValid(s1))
            return report(0.0);
        if (si_->isValid(s2) && sweepFree(a, d))
        {
            ++valid_;
            return true;
        }
        // Bisection on the prefix [0, t]: lo is always proven free (with a valid end pose), hi never is.
        const double length = d.norm();
        double lo = 0.0, hi = 1.0;
        ompl::base::State *s = si_->allocState();
        while ((hi - lo) * length > resolution())
        {
            if (abandoned())
                break;
            const double mid = 0.5 * (lo + hi);
            si_->getStateSpace()->interpolate(s1, s2, mid, s);
            if (si_->isValid(s) && sweepFree(a, mid * d))
                lo = mid;
            else
                hi = mid;
        }
        si_->freeState(s);
        return report(lo);
    }

    PathRevalidation revalidatePath(const Environment &env, const std::string &body,
                                    const ompl::geometric::PathGeometric &path, double resolution)
    {
        const auto t0 = std::chrono::steady_clock::now();
        auto space = workspaceSpace(env.scene());
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        auto world = env.collisionWorld(body);
        si->setStateValidityChecker(std::make_shared<SceneValidityChecker>(si, world));
        space->setup();
        // Deliberately the conservative-advancement validator, never the swept one: an independent judge.
        auto validator = std::make_shared<ClearanceMotionValidator>(si, world, resolution);
        si->setMotionValidator(validator);
        si->setup();

        PathRevalidation r;
        ompl::base::State *a = si->allocState(), *b = si->allocState();
        for (std::size_t k = 0; k < path.getStateCount() && r.valid; ++k)
        {
            poseToState(stateToPose(path.getState(k)), a);
            if (!si->isValid(a))
            {
                r.valid = false;
                r.problem = "state " + std::to_string(k) + " is invalid";
            }
        }
        // Each motion in two halves checked at once, on two threads (the validator is thread-safe; the halves of
        // an SE(3) interpolation are the interpolations between its ends and its midpoint).
        ompl::base::State *m = si->allocState();
        for (std::size_t k = 0; k + 1 < path.getStateCount() && r.valid; ++k)
        {
            // Copy through the pose: the path may belong to another (equivalent) SE(3) space.
            poseToState(stateToPose(path.getState(k)), a);
            poseToState(stateToPose(path.getState(k + 1)), b);
            space->interpolate(a, b, 0.5, m);
            std::pair<ompl::base::State *, double> lastFirst(nullptr, 0.0), lastSecond(nullptr, 0.0);
            auto second = std::async(std::launch::async, [&] { return validator->checkMotion(m, b, lastSecond); });
            const bool firstValid = validator->checkMotion(a, m, lastFirst);
            const bool secondValid = second.get();
            if (!firstValid || !secondValid)
            {
                r.valid = false;
                const double t = !firstValid ? 0.5 * lastFirst.second : 0.5 + 0.5 * lastSecond.second;
                r.problem = "motion " + std::to_string(k) + " -> " + std::to_string(k + 1) + " collides at t = " +
                            std::to_string(t);
            }
        }
        si->freeState(m);
        si->freeState(a);
        si->freeState(b);
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
    }
}  // namespace ompl_semantic
