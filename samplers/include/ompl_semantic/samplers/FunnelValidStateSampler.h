#pragma once

#include <cstdint>
#include <optional>

#include <ompl/base/ValidStateSampler.h>

#include "ompl_semantic/samplers/OrientationFunnelSampler.h"

namespace ompl_semantic
{
    namespace samplers
    {
        /** \brief A ValidStateSampler for the planners that use one (PRM, EST, SBL, BKPIECE, SPARS,
            STRIDE): draws from an OrientationFunnelSampler (same distribution) and returns the first
            state that is valid per si->isValid() within getNrAttempts() draws (parameter
            "nr_attempts"). sampleNear() does the same with the funnel's sampleUniformNear(). On
            failure the state holds the last (invalid) draw and false is returned. Counts calls,
            draws and successes. Not thread-safe: one per planner. */
        class FunnelValidStateSampler : public ompl::base::ValidStateSampler
        {
        public:
            /** \throws std::invalid_argument if the space is not an SE3StateSpace or \e spec is invalid. */
            FunnelValidStateSampler(const ompl::base::SpaceInformation *si, FunnelSpec spec);

            bool sample(ompl::base::State *state) override;
            bool sampleNear(ompl::base::State *state, const ompl::base::State *near, double distance) override;

            void setLocalSeed(std::uint_fast32_t seed)
            {
                funnel_.setLocalSeed(seed);
            }
            const OrientationFunnelSampler &funnel() const
            {
                return funnel_;
            }
            std::uint64_t calls() const
            {
                return calls_;
            }
            std::uint64_t draws() const
            {
                return draws_;
            }
            std::uint64_t successes() const
            {
                return successes_;
            }

            /** \brief An allocator for SpaceInformation::setValidStateSamplerAllocator. With a seed, the
                k-th allocated sampler is seeded with seed + k. \e attempts sets nr_attempts. */
            static ompl::base::ValidStateSamplerAllocator allocator(FunnelSpec spec,
                                                                    std::optional<std::uint_fast32_t> seed = {},
                                                                    unsigned attempts = 100);

        private:
            OrientationFunnelSampler funnel_;
            std::uint64_t calls_ = 0, draws_ = 0, successes_ = 0;
        };
    }
}
