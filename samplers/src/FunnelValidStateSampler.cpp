#include "ompl_semantic/samplers/FunnelValidStateSampler.h"

#include <atomic>
#include <memory>

#include <ompl/base/SpaceInformation.h>

namespace ompl_semantic
{
    namespace samplers
    {
        namespace ob = ompl::base;

        FunnelValidStateSampler::FunnelValidStateSampler(const ob::SpaceInformation *si, FunnelSpec spec)
          : ob::ValidStateSampler(si), funnel_(si->getStateSpace().get(), std::move(spec))
        {
            name_ = "funnel";
            // ValidStateSampler's constructor already declares nr_attempts in OMPL 1.5.2.
            if (!params_.hasParam("nr_attempts"))
                params_.declareParam<unsigned int>(
                    "nr_attempts", [this](unsigned int n) { setNrAttempts(n); },
                    [this] { return getNrAttempts(); });
        }

        bool FunnelValidStateSampler::sample(ob::State *state)
        {
            ++calls_;
            for (unsigned i = 0; i < attempts_; ++i)
            {
                funnel_.sampleUniform(state);
                ++draws_;
                if (si_->isValid(state))
                {
                    ++successes_;
                    return true;
                }
            }
            return false;
        }

        bool FunnelValidStateSampler::sampleNear(ob::State *state, const ob::State *near, double distance)
        {
            ++calls_;
            for (unsigned i = 0; i < attempts_; ++i)
            {
                funnel_.sampleUniformNear(state, near, distance);
                ++draws_;
                if (si_->isValid(state))
                {
                    ++successes_;
                    return true;
                }
            }
            return false;
        }

        ob::ValidStateSamplerAllocator FunnelValidStateSampler::allocator(FunnelSpec spec,
                                                                          std::optional<std::uint_fast32_t> seed,
                                                                          unsigned attempts)
        {
            spec.validate();
            auto next = std::make_shared<std::atomic<std::uint_fast32_t>>(0);
            return [spec = std::move(spec), seed, attempts, next](const ob::SpaceInformation *si) -> ob::ValidStateSamplerPtr {
                auto sampler = std::make_shared<FunnelValidStateSampler>(si, spec);
                sampler->setNrAttempts(attempts);
                if (seed)
                    sampler->setLocalSeed(*seed + next->fetch_add(1));
                return sampler;
            };
        }
    }
}
