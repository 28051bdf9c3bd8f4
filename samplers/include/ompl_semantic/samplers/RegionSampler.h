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
        /** \brief An axis-aligned box (a free cell of a place), world frame. */
        struct Box
        {
            Eigen::Vector3d min{Eigen::Vector3d::Zero()};
            Eigen::Vector3d max{Eigen::Vector3d::Zero()};

            double volume() const
            {
                return (max - min).cwiseMax(0.0).prod();
            }
        };

        /** \brief A place: its free cells, and its weight among several places. */
        struct Place
        {
            std::vector<Box> cells;
            double weight = 1.0;
        };

        /** \brief What a RegionSampler draws from. */
        struct RegionSpec
        {
            std::vector<Place> places;
            /** \brief Orientation funnel applied at the drawn position; uniform orientation if empty.
                Only its orientation part (goal, radius, schedule) is used: position biases and the
                uniform fallback of the funnel are ignored here. */
            std::optional<FunnelSpec> orientation;
            /** \brief Probability of a state drawn uniformly from the whole space instead. */
            double fallbackProbability = 0.0;

            /** \brief Throws std::invalid_argument naming the bad place / cell / value. */
            void validate() const;
        };

        /** \brief Samples SE(3) states whose position lies in a set of places.

            sampleUniform(): with probability fallbackProbability a uniform state of the whole space.
            Otherwise a place is chosen with probability proportional to its weight, a cell of it with
            probability proportional to its volume, the position uniformly in that cell (clamped to
            the space's bounds), and the orientation from the funnel at that position if one is given
            (sampleFunnelOrientation()), else Haar-uniform.

            sampleUniformNear() / sampleGaussian() ignore the places (a planner asking for a state near
            another wants locality): position uniform in the ball / Gaussian around the given state,
            clamped to the bounds; orientation from the funnel inside its radius, else within rotation
            angle 2 * distance (resp. |N(0, (2 stdDev)^2)|) of the given orientation.

            Own ompl::RNG, setLocalSeed() for reproducible runs. Not thread-safe: one per planner. */
        class RegionSampler : public ompl::base::StateSampler
        {
        public:
            /** \throws std::invalid_argument if \e space is not an SE3StateSpace or \e spec is invalid
                (no place with a positive-volume cell, negative weights or volumes, bad funnel). */
            RegionSampler(const ompl::base::StateSpace *space, RegionSpec spec);

            void sampleUniform(ompl::base::State *state) override;
            void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;
            void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override;

            void setLocalSeed(std::uint_fast32_t seed);

            const RegionSpec &spec() const
            {
                return spec_;
            }
            std::uint64_t samples() const
            {
                return samples_;
            }
            std::uint64_t regionDraws() const
            {
                return regionDraws_;
            }
            std::uint64_t fallbackDraws() const
            {
                return fallbackDraws_;
            }
            /** \brief Whether the last sampleUniform() used the whole-space fallback. */
            bool lastWasFallback() const
            {
                return lastWasFallback_;
            }

            /** \brief An allocator for StateSpace::setStateSamplerAllocator; with a seed, the k-th sampler
                allocated is seeded with seed + k. \throws std::invalid_argument if \e spec is invalid. */
            static ompl::base::StateSamplerAllocator allocator(RegionSpec spec,
                                                               std::optional<std::uint_fast32_t> seed = {});

        private:
            Eigen::Quaterniond orientationAt(const Eigen::Vector3d &p, const Eigen::Quaterniond &near, double angle,
                                             bool &funnel);
            Eigen::Vector3d clampToBounds(const Eigen::Vector3d &p) const;
            void count(bool fallback);

            RegionSpec spec_;
            std::vector<Box> cells_;              // all cells with positive volume
            std::vector<double> cumulative_;      // cumulative selection probability of cells_
            std::vector<Eigen::Quaterniond> targets_;
            Eigen::Vector3d lower_, upper_;
            std::uint64_t samples_ = 0, regionDraws_ = 0, fallbackDraws_ = 0;
            bool lastWasFallback_ = false;
        };
    }
}
