#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include <ompl/base/StateSampler.h>

#include "ompl_semantic/samplers/FunnelSpec.h"

namespace ompl_semantic
{
    namespace samplers
    {
        /** \brief How the last state of a funnel-based sampler was drawn. */
        enum class DrawKind
        {
            None,     ///< nothing drawn yet
            Uniform,  ///< the uniform fallback: position and orientation uniform
            Outside,  ///< position outside the funnel's radius: uniform orientation
            Funnel    ///< position inside the funnel's radius: orientation within halfAngle(d)
        };

        /** \brief Counters of a funnel-based sampler. */
        struct FunnelCounters
        {
            std::uint64_t samples = 0;  ///< states drawn (all sample* calls)
            std::uint64_t uniform = 0;  ///< uniform fallback draws
            std::uint64_t funnel = 0;   ///< draws whose orientation came from the funnel
            std::uint64_t axis = 0;     ///< draws whose position came from the approach line
        };

        /** \brief Samples SE(3) states for an ompl::base::SE3StateSpace from an orientation funnel around a
            goal pose.

            sampleUniform(): with probability uniformProbability the state is uniform (position uniform in
            the space's bounds, orientation Haar-uniform). Otherwise the position is drawn, with
            probability axisProbability (if approachLength > 0), on the approach line
            goalPosition - approachAxis * s, s ~ U[0, approachLength], plus Gaussian radial noise of std
            max(axisRadialFloor, axisRadialSlope * s), clamped to the bounds; else uniformly in the
            bounds. If its distance d to goalPosition is < radius the orientation is one of the
            symmetric target rotations perturbed so that every constraint's angular error is
            <= halfAngle(d) (see sampleFunnelOrientation()); otherwise it is uniform.

            sampleUniformNear(): position uniform in the ball of radius \e distance around the near
            position (clamped to the bounds); orientation from the funnel at the new position if it is
            inside the radius, else within a rotation angle 2 * distance of the near orientation (OMPL's
            SO(3) distance is half the rotation angle).

            sampleGaussian(): position N(mean, stdDev^2 I) clamped to the bounds; orientation from the
            funnel inside the radius, else the mean rotated by an angle |N(0, (2 stdDev)^2)| about a
            uniform axis.

            The random numbers come from the sampler's own ompl::RNG (setLocalSeed() for reproducible
            runs). Not thread-safe: use one sampler per thread (OMPL planners allocate their own). */
        class OrientationFunnelSampler : public ompl::base::StateSampler
        {
        public:
            /** \throws std::invalid_argument if \e space is not an SE3StateSpace or \e spec is invalid. */
            OrientationFunnelSampler(const ompl::base::StateSpace *space, FunnelSpec spec);

            void sampleUniform(ompl::base::State *state) override;
            void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;
            void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;

            void setLocalSeed(std::uint_fast32_t seed);
            std::uint_fast32_t getLocalSeed() const;

            const FunnelSpec &spec() const
            {
                return spec_;
            }
            /** \brief spec().orientation.targetRotations(), computed once. */
            const std::vector<Eigen::Quaterniond> &targets() const
            {
                return targets_;
            }
            const FunnelCounters &counters() const
            {
                return counters_;
            }
            void resetCounters()
            {
                counters_ = FunnelCounters{};
            }
            /** \brief How the last state was drawn (tests exclude the uniform fallback with it). */
            DrawKind lastDrawKind() const
            {
                return lastKind_;
            }

            /** \brief An allocator for StateSpace::setStateSamplerAllocator. With a seed, the k-th sampler
                it allocates (k = 0, 1, ...) is seeded with seed + k: distinct and reproducible.
                \throws std::invalid_argument if \e spec is invalid (checked at once, not at allocation). */
            static ompl::base::StateSamplerAllocator allocator(FunnelSpec spec,
                                                               std::optional<std::uint_fast32_t> seed = {});

        private:
            Eigen::Vector3d uniformPosition();
            Eigen::Vector3d axisPosition();
            Eigen::Vector3d clampToBounds(const Eigen::Vector3d &p) const;
            void finish(ompl::base::State *state, const Eigen::Vector3d &p, const Eigen::Quaterniond &q,
                        DrawKind kind);

            FunnelSpec spec_;
            std::vector<Eigen::Quaterniond> targets_;
            Eigen::Vector3d lower_, upper_;
            Eigen::Vector3d approachAxis_;
            FunnelCounters counters_;
            DrawKind lastKind_{DrawKind::None};
        };

        /** \brief Reads / writes the position and orientation of an SE3StateSpace state. */
        Eigen::Vector3d se3Position(const ompl::base::State *state);
        Eigen::Quaterniond se3Rotation(const ompl::base::State *state);
        void setSe3(ompl::base::State *state, const Eigen::Vector3d &p, const Eigen::Quaterniond &q);

        /** \brief Throws std::invalid_argument naming \e who if \e space is not an SE3StateSpace. */
        void requireSe3(const ompl::base::StateSpace *space, const char *who);
    }
}
