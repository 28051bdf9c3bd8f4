#pragma once

#include <Eigen/Geometry>

#include <ompl/util/RandomNumbers.h>

#include "ompl_semantic/samplers/GoalOrientationSpec.h"

namespace ompl_semantic
{
    namespace samplers
    {
        /** \brief An orientation funnel around a goal pose, plus a position bias toward the insertion
            line. Inside radius of goalPosition the orientation is drawn within halfAngle(d) of one
            of the symmetric target rotations; outside it is uniform. */
        struct FunnelSpec
        {
            enum class Profile
            {
                Linear,       ///< angleAtGoal + (angleAtRadius - angleAtGoal) * d / radius
                Quadratic,    ///< angleAtGoal + (angleAtRadius - angleAtGoal) * (d / radius)^2
                Exponential   ///< angleAtGoal * (angleAtRadius / angleAtGoal)^(d / radius)
            };

            Eigen::Vector3d goalPosition{Eigen::Vector3d::Zero()};
            GoalOrientationSpec orientation;
            /** \brief R: at distance >= radius from goalPosition the orientation is uniform. */
            double radius = 0.1;
            /** \brief Half-angle (rad) of the funnel at distance radius. */
            double angleAtRadius = 1.5707963267948966;
            /** \brief Half-angle (rad) of the funnel at the goal position. */
            double angleAtGoal = 0.02;
            Profile profile = Profile::Linear;
            /** \brief Probability of a fully uniform state (position and orientation); keeps
                probabilistic completeness when the constraints are wrong. */
            double uniformProbability = 0.05;

            /** \brief Unit, world frame: the direction the body travels when inserting (from outside
                toward the goal). The approach line is goalPosition - approachAxis * [0, approachLength]. */
            Eigen::Vector3d approachAxis{-Eigen::Vector3d::UnitZ()};
            /** \brief Length of the approach line; 0 disables the axis bias. */
            double approachLength = 0.0;
            /** \brief Probability of drawing the position near the approach line (if approachLength > 0). */
            double axisProbability = 0.3;
            /** \brief Radial noise about the approach line: std = max(axisRadialFloor, axisRadialSlope * s)
                at distance s from the goal along the line. */
            double axisRadialSlope = 0.1;
            double axisRadialFloor = 1e-4;

            /** \brief The funnel's half-angle (rad) at distance \e distance from goalPosition; pi (no
                constraint) at distance >= radius. Non-decreasing in distance. */
            double halfAngle(double distance) const;

            /** \brief Checks the fields; throws std::invalid_argument naming the bad field and value. */
            void validate() const;
        };

        /** \brief Uniform (Haar) random rotation. */
        Eigen::Quaterniond uniformRotation(ompl::RNG &rng);

        /** \brief Rotation Delta * center, Delta drawn from the Haar measure restricted to rotation
            angles <= maxAngle (rad). maxAngle >= pi gives a uniform rotation. */
        Eigen::Quaterniond rotationInBall(const Eigen::Quaterniond &center, double maxAngle, ompl::RNG &rng);

        /** \brief Orientation drawn from the funnel of \e spec at \e position: uniform if the distance d to
            the goal is >= radius; otherwise a random symmetric target perturbed so that every
            constraint's angular error is <= halfAngle(d). With a free roll, the primary axis is drawn
            uniformly in the cone of half-angle halfAngle(d) around its target and the roll is uniform;
            with a constrained roll, the target is multiplied by a rotation of angle <= halfAngle(d)
            (Haar measure restricted to that ball). */
        Eigen::Quaterniond sampleFunnelOrientation(const FunnelSpec &spec, const Eigen::Vector3d &position,
                                                   ompl::RNG &rng);

        /** \brief As above, with spec.orientation.targetRotations() precomputed in \e targets. */
        Eigen::Quaterniond sampleFunnelOrientation(const FunnelSpec &spec, const std::vector<Eigen::Quaterniond> &targets,
                                                   const Eigen::Vector3d &position, ompl::RNG &rng);
    }
}
