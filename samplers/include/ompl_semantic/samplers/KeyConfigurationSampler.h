#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_semantic/samplers/GoalOrientationSpec.h"

namespace ompl_semantic
{
    namespace samplers
    {
        /** \brief A border between two places: a disc of \e radius around \e center in the plane
            orthogonal to \e normal. */
        struct BorderSpec
        {
            Eigen::Vector3d center{Eigen::Vector3d::Zero()};
            /** \brief Unit, direction of travel through the border. */
            Eigen::Vector3d normal{Eigen::Vector3d::UnitZ()};
            /** \brief Extent of the border disc. */
            double radius = 0.0;
            /** \brief The body-frame point that is drawn on the disc: zero, the body's origin; else (a peg on the
                side of a part) the state's position is the drawn point minus its rotation times this point, so
                that the point stays on the disc whatever roll is drawn. */
            Eigen::Vector3d anchorBody{Eigen::Vector3d::Zero()};
        };

        /** \brief Parameters of the KeyConfigurationSampler's draw and local search. */
        struct KeySearchParams
        {
            /** \brief Max rotation angle (rad) of the jitter applied to the exact target; 0 = exact. */
            double jitterAngle = 0.0;
            /** \brief Step along the normal of the local search and the number of steps each way: the
                position stays within normalStep * normalSteps of the border plane. */
            double normalStep = 1e-3;
            unsigned normalSteps = 3;
            /** \brief Step of the in-plane shifts (along two in-plane axes, both signs) and their count;
                shifted positions that leave the disc are skipped. */
            double inPlaneStep = 2e-3;
            unsigned inPlaneSteps = 2;
        };

        /** \brief Draws key configurations on a border: collision-free SE(3) states with the position
            uniform on the border disc (center + in-plane offset, area-uniform) and an orientation that
            is one of the symmetric target rotations of the GoalOrientationSpec chosen uniformly (with
            a free roll: the representative rotated about the primary target by a uniform roll),
            optionally jittered by a rotation of angle <= jitterAngle. A candidate is accepted if it is
            within the space's bounds and si->isValid(); otherwise a short local search tries
            positions shifted by +/- k * normalStep along the normal, then in-plane shifts, keeping the
            orientation, before the next candidate is drawn.

            Uses only the SpaceInformation's validity checking. Own ompl::RNG (setLocalSeed()). Not
            thread-safe (counters and RNG are unsynchronised); the validity checker must be callable
            from the calling thread. */
        class KeyConfigurationSampler
        {
        public:
            /** \throws std::invalid_argument if the space is not an SE3StateSpace, the normal is zero,
                the radius negative or the orientation spec invalid. */
            KeyConfigurationSampler(ompl::base::SpaceInformationPtr si, BorderSpec border,
                                    GoalOrientationSpec orientation, KeySearchParams params = {});

            /** \brief Writes a valid key configuration into \e state. Tries at most \e maxAttempts
                candidates (each with its local search) while \e ptc is false.
                \return true on success; false leaves \e state unspecified. */
            bool sample(ompl::base::State *state, const ompl::base::PlannerTerminationCondition &ptc,
                        unsigned maxAttempts);

            /** \brief Up to \e count key configurations (fewer if \e ptc fires or a sample() call with
                \e maxAttemptsEach fails). */
            std::vector<ompl::base::ScopedState<>> sampleMany(std::size_t count,
                                                              const ompl::base::PlannerTerminationCondition &ptc,
                                                              unsigned maxAttemptsEach);

            /** \brief Every other candidate (the first, the third, ...) takes, of the orientations the spec allows,
                the one nearest \a q: the body then turns as little as it can from where it is (for a free roll,
                the twist of the rotation from the representative target to \a q about the primary axis). The
                random draws are made all the same, so a seed gives the same positions. */
            void setReferenceOrientation(const Eigen::Quaterniond &q)
            {
                reference_ = q.normalized();
            }
            void setLocalSeed(std::uint_fast32_t seed)
            {
                rng_.setLocalSeed(seed);
            }
            std::uint_fast32_t getLocalSeed() const
            {
                return rng_.getLocalSeed();
            }

            /** \brief Candidates drawn (not counting local-search shifts). */
            std::uint64_t attempts() const
            {
                return attempts_;
            }
            /** \brief Validity checks made (candidates and shifts). */
            std::uint64_t checks() const
            {
                return checks_;
            }
            std::uint64_t successes() const
            {
                return successes_;
            }
            /** \brief Successes found by the local search rather than by the candidate itself. */
            std::uint64_t localSearchSuccesses() const
            {
                return localSuccesses_;
            }
            /** \brief The largest distance of a returned position from the border plane. */
            double maxNormalOffset() const
            {
                return params_.normalStep * params_.normalSteps;
            }

            const BorderSpec &border() const
            {
                return border_;
            }
            const GoalOrientationSpec &orientation() const
            {
                return orientation_;
            }

        private:
            bool accept(ompl::base::State *state, const Eigen::Vector3d &p, const Eigen::Quaterniond &q);

            ompl::base::SpaceInformationPtr si_;
            BorderSpec border_;
            GoalOrientationSpec orientation_;
            KeySearchParams params_;
            /** The allowed orientation nearest reference_. */
            Eigen::Quaterniond nearestToReference() const;
            std::vector<Eigen::Quaterniond> targets_;
            std::optional<Eigen::Quaterniond> reference_;
            Eigen::Vector3d normal_, u_, v_;  // orthonormal: normal and two in-plane axes
            ompl::RNG rng_;
            std::uint64_t attempts_ = 0, checks_ = 0, successes_ = 0, localSuccesses_ = 0;
        };
    }
}
