#include "ompl_semantic/samplers/OrientationFunnelSampler.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/util/Console.h>

namespace ompl_semantic
{
    namespace samplers
    {
        namespace ob = ompl::base;

        Eigen::Vector3d se3Position(const ob::State *state)
        {
            const auto *s = state->as<ob::SE3StateSpace::StateType>();
            return {s->getX(), s->getY(), s->getZ()};
        }

        Eigen::Quaterniond se3Rotation(const ob::State *state)
        {
            const auto &r = state->as<ob::SE3StateSpace::StateType>()->rotation();
            return {r.w, r.x, r.y, r.z};
        }

        void setSe3(ob::State *state, const Eigen::Vector3d &p, const Eigen::Quaterniond &q)
        {
            auto *s = state->as<ob::SE3StateSpace::StateType>();
            s->setXYZ(p.x(), p.y(), p.z());
            const Eigen::Quaterniond n = q.normalized();
            auto &r = s->rotation();
            r.x = n.x();
            r.y = n.y();
            r.z = n.z();
            r.w = n.w();
        }

        void requireSe3(const ob::StateSpace *space, const char *who)
        {
            if (space == nullptr || dynamic_cast<const ob::SE3StateSpace *>(space) == nullptr)
                throw std::invalid_argument(std::string(who) + ": needs an ompl::base::SE3StateSpace, got '" +
                                            (space ? space->getName() : std::string("null")) + "'");
        }

        OrientationFunnelSampler::OrientationFunnelSampler(const ob::StateSpace *space, FunnelSpec spec)
          : ob::StateSampler(space), spec_(std::move(spec))
        {
            requireSe3(space, "OrientationFunnelSampler");
            spec_.validate();
            targets_ = spec_.orientation.targetRotations();
            const ob::RealVectorBounds &b = space->as<ob::SE3StateSpace>()->getBounds();
            lower_ = Eigen::Vector3d(b.low[0], b.low[1], b.low[2]);
            upper_ = Eigen::Vector3d(b.high[0], b.high[1], b.high[2]);
            approachAxis_ = spec_.approachLength > 0.0 ? spec_.approachAxis.normalized() : Eigen::Vector3d::UnitZ();
            OMPL_DEBUG("OrientationFunnelSampler: %zu target rotation(s), default local seed %lu", targets_.size(),
                       static_cast<unsigned long>(rng_.getLocalSeed()));
        }

        void OrientationFunnelSampler::setLocalSeed(std::uint_fast32_t seed)
        {
            rng_.setLocalSeed(seed);
            OMPL_DEBUG("OrientationFunnelSampler: local seed %lu", static_cast<unsigned long>(seed));
        }

        std::uint_fast32_t OrientationFunnelSampler::getLocalSeed() const
        {
            return rng_.getLocalSeed();
        }

        Eigen::Vector3d OrientationFunnelSampler::clampToBounds(const Eigen::Vector3d &p) const
        {
            return p.cwiseMax(lower_).cwiseMin(upper_);
        }

        Eigen::Vector3d OrientationFunnelSampler::uniformPosition()
        {
            return {rng_.uniformReal(lower_.x(), upper_.x()), rng_.uniformReal(lower_.y(), upper_.y()),
                    rng_.uniformReal(lower_.z(), upper_.z())};
        }

        Eigen::Vector3d OrientationFunnelSampler::axisPosition()
        {
            const double s = rng_.uniformReal(0.0, spec_.approachLength);
            const double sigma = std::max(spec_.axisRadialFloor, spec_.axisRadialSlope * s);
            Eigen::Vector3d noise(rng_.gaussian(0.0, sigma), rng_.gaussian(0.0, sigma), rng_.gaussian(0.0, sigma));
            noise -= noise.dot(approachAxis_) * approachAxis_;  // radial only
            return clampToBounds(spec_.goalPosition - approachAxis_ * s + noise);
        }

        void OrientationFunnelSampler::finish(ob::State *state, const Eigen::Vector3d &p, const Eigen::Quaterniond &q,
                                              DrawKind kind)
        {
            setSe3(state, p, q);
            ++counters_.samples;
            if (kind == DrawKind::Uniform)
                ++counters_.uniform;
            else if (kind == DrawKind::Funnel)
                ++counters_.funnel;
            lastKind_ = kind;
        }

        void OrientationFunnelSampler::sampleUniform(ob::State *state)
        {
            if (spec_.uniformProbability > 0.0 && rng_.uniform01() < spec_.uniformProbability)
            {
                const Eigen::Vector3d p = uniformPosition();
                finish(state, p, uniformRotation(rng_), DrawKind::Uniform);
                return;
            }
            Eigen::Vector3d p;
            if (spec_.approachLength > 0.0 && rng_.uniform01() < spec_.axisProbability)
            {
                p = axisPosition();
                ++counters_.axis;
            }
            else
                p = uniformPosition();
            const bool inside = (p - spec_.goalPosition).norm() < spec_.radius;
            finish(state, p, sampleFunnelOrientation(spec_, targets_, p, rng_),
                   inside ? DrawKind::Funnel : DrawKind::Outside);
        }

        void OrientationFunnelSampler::sampleUniformNear(ob::State *state, const ob::State *near, double distance)
        {
            std::vector<double> offset(3);
            rng_.uniformInBall(std::max(0.0, distance), offset);
            const Eigen::Vector3d p =
                clampToBounds(se3Position(near) + Eigen::Vector3d(offset[0], offset[1], offset[2]));
            if ((p - spec_.goalPosition).norm() < spec_.radius)
                finish(state, p, sampleFunnelOrientation(spec_, targets_, p, rng_), DrawKind::Funnel);
            else
                finish(state, p, rotationInBall(se3Rotation(near), 2.0 * distance, rng_), DrawKind::Outside);
        }

        void OrientationFunnelSampler::sampleGaussian(ob::State *state, const ob::State *mean, double stdDev)
        {
            const Eigen::Vector3d m = se3Position(mean);
            const Eigen::Vector3d p = clampToBounds(Eigen::Vector3d(
                rng_.gaussian(m.x(), stdDev), rng_.gaussian(m.y(), stdDev), rng_.gaussian(m.z(), stdDev)));
            if ((p - spec_.goalPosition).norm() < spec_.radius)
            {
                finish(state, p, sampleFunnelOrientation(spec_, targets_, p, rng_), DrawKind::Funnel);
                return;
            }
            Eigen::Vector3d axis(rng_.gaussian01(), rng_.gaussian01(), rng_.gaussian01());
            if (axis.squaredNorm() < 1e-12)
                axis = Eigen::Vector3d::UnitZ();
            const double angle = std::fabs(rng_.gaussian(0.0, 2.0 * stdDev));
            const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized())) *
                                         se3Rotation(mean);
            finish(state, p, q, DrawKind::Outside);
        }

        ob::StateSamplerAllocator OrientationFunnelSampler::allocator(FunnelSpec spec,
                                                                      std::optional<std::uint_fast32_t> seed)
        {
            spec.validate();
            // Atomic: parallel planners may allocate samplers from several threads.
            auto next = std::make_shared<std::atomic<std::uint_fast32_t>>(0);
            return [spec = std::move(spec), seed, next](const ob::StateSpace *space) -> ob::StateSamplerPtr {
                auto sampler = std::make_shared<OrientationFunnelSampler>(space, spec);
                if (seed)
                    sampler->setLocalSeed(*seed + next->fetch_add(1));
                return sampler;
            };
        }
    }
}
