#pragma once

#include <cstdint>
#include <memory>

#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>

namespace ompl_semantic
{
    /** \brief Delegates to another state sampler and counts every state drawn, valid or not (the "samples" a
        planner run reports). Not thread-safe, like the samplers it wraps. */
    class CountingSampler : public ompl::base::StateSampler
    {
    public:
        CountingSampler(const ompl::base::StateSpace *space, ompl::base::StateSamplerPtr inner,
                        std::shared_ptr<std::uint64_t> count)
          : ompl::base::StateSampler(space), inner_(std::move(inner)), count_(std::move(count))
        {
        }
        void sampleUniform(ompl::base::State *state) override
        {
            ++*count_;
            inner_->sampleUniform(state);
        }
        void sampleUniformNear(ompl::base::State *state, const ompl::base::State *near, double distance) override
        {
            ++*count_;
            inner_->sampleUniformNear(state, near, distance);
        }
        void sampleGaussian(ompl::base::State *state, const ompl::base::State *mean, double stdDev) override
        {
            ++*count_;
            inner_->sampleGaussian(state, mean, stdDev);
        }

    private:
        ompl::base::StateSamplerPtr inner_;
        std::shared_ptr<std::uint64_t> count_;
    };
}  // namespace ompl_semantic
