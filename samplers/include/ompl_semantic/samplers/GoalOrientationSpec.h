#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>

namespace ompl_semantic
{
    namespace samplers
    {
        /** \brief An orientation constraint reduced to one axis: R * bodyAxis should equal worldTarget.
            "Against" (an object's pointing direction against a hole's opening) becomes
            worldTarget = -opening; "SameDirection" becomes worldTarget = the other direction. */
        struct AxisConstraint
        {
            /** \brief Unit vector in the body frame (e.g. the object's pointing direction). */
            Eigen::Vector3d bodyAxis{Eigen::Vector3d::UnitZ()};
            /** \brief Unit vector in the world frame. */
            Eigen::Vector3d worldTarget{Eigen::Vector3d::UnitZ()};
        };

        /** \brief The goal orientation of a body: a primary axis constraint, an optional secondary one
            that fixes the roll about the primary axis, and the n-fold symmetry of the body's
            cross-section about the primary axis.

            The rotations satisfying the constraints are R_k = R_0 * Rot(bodyAxis, 2 pi k / n),
            k = 0..n-1, where R_0 maps the body frame (primary, secondary orthogonalised against it)
            onto the world frame built the same way. Without a secondary constraint, or with
            symmetryOrder 0 (continuous symmetry, e.g. a cylinder), the roll is free and a single
            representative (the minimal rotation taking bodyAxis to worldTarget) is returned. */
        struct GoalOrientationSpec
        {
            AxisConstraint primary;
            /** \brief Fixes the roll about the primary axis; its body axis should not be parallel to the
                primary body axis. Ignored when symmetryOrder == 0. */
            std::optional<AxisConstraint> secondary;
            /** \brief n-fold symmetry about the primary axis; 0 = continuous (roll free). */
            unsigned symmetryOrder = 1;

            /** \brief True when the roll about the primary axis is constrained (a secondary constraint
                and a discrete symmetry). */
            bool rollConstrained() const
            {
                return secondary.has_value() && symmetryOrder != 0;
            }

            /** \brief The rotations satisfying the constraints: symmetryOrder of them if the roll is
                constrained, otherwise one representative.
                \throws std::invalid_argument if an axis is (near) zero or the secondary body axis is
                parallel to the primary one. */
            std::vector<Eigen::Quaterniond> targetRotations() const;

            /** \brief Max over the constraints of the angle (rad) between R * bodyAxis and worldTarget,
                minimised over the symmetric rolls (over all rolls if the roll is free). Zero at every
                target rotation and invariant under a symmetric roll of \e q. */
            double angularError(const Eigen::Quaterniond &q) const;

            /** \brief Angle (rad) between q * primary.bodyAxis and primary.worldTarget. */
            double primaryError(const Eigen::Quaterniond &q) const;

            /** \brief Checks that the axes are usable; throws std::invalid_argument naming the bad value. */
            void validate() const;
        };

        /** \brief Angle (rad) in [0, pi] between two (not necessarily unit) vectors. */
        double angleBetween(const Eigen::Vector3d &a, const Eigen::Vector3d &b);
    }
}
