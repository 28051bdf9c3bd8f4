#include "ompl_semantic/samplers/RegionSampler.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/util/Console.h>

#include "ompl_semantic/samplers/OrientationFunnelSampler.h"

namespace ompl_semantic
{
    namespace samplers
    {
        namespace ob = ompl::base;

        void RegionSpec::validate() const
        {
            if (!(fallbackProbability >= 0.0 && fallbackProbability <= 1.0))
                throw std::invalid_argument("RegionSpec: fallbackProbability = " + std::to_string(fallbackProbability) +
                                            " (expected in [0, 1])");
            double total = 0.0;
            for (std::size_t i = 0; i < places.size(); ++i)
            {
                const Place &place = places[i];
                if (!(place.weight >= 0.0) || !std::isfinite(place.weight))
                    throw std::invalid_argument("RegionSpec: place " + std::to_string(i) + ": weight = " +
                                                std::to_string(place.weight) + " (expected >= 0)");
                double volume = 0.0;
                for (std::size_t j = 0; j < place.cells.size(); ++j)
                {
                    const Box &b = place.cells[j];
                    if (!b.min.allFinite() || !b.max.allFinite() || (b.max.array() < b.min.array()).any())
                        throw std::invalid_argument("RegionSpec: place " + std::to_string(i) + ", cell " +
                                                    std::to_string(j) + ": min must be <= max and finite");
                    volume += b.volume();
                }
                if (volume > 0.0)
                    total += place.weight;
            }
            if (!(total > 0.0))
                throw std::invalid_argument("RegionSpec: no place with positive weight and a cell of positive volume");
            if (orientation)
                orientation->validate();
        }

        RegionSampler::RegionSampler(const ob::StateSpace *space, RegionSpec spec)
          : ob::StateSampler(space), spec_(std::move(spec))
        {
            requireSe3(space, "RegionSampler");
            spec_.validate();
            // Place by weight, then cell by volume within the place.
            double total = 0.0;
            for (const Place &place : spec_.places)
            {
                double volume = 0.0;
                for (const Box &b : place.cells)
                    volume += b.volume();
                if (volume <= 0.0 || place.weight <= 0.0)
                    continue;
                for (const Box &b : place.cells)
                    if (b.volume() > 0.0)
                    {
                        cells_.push_back(b);
                        total += place.weight * b.volume() / volume;
                        cumulative_.push_back(total);
                    }
            }
            for (double &c : cumulative_)
                c /= total;
            cumulative_.back() = 1.0;
            if (spec_.orientation)
                targets_ = spec_.orientation->orientation.targetRotations();
            const ob::RealVectorBounds &b = space->as<ob::SE3StateSpace>()->getBounds();
            lower_ = Eigen::Vector3d(b.low[0], b.low[1], b.low[2]);
            upper_ = Eigen::Vector3d(b.high[0], b.high[1], b.high[2]);
            OMPL_DEBUG("RegionSampler: %zu cell(s), default local seed %lu", cells_.size(),
                       static_cast<unsigned long>(rng_.getLocalSeed()));
        }

        void RegionSampler::setLocalSeed(std::uint_fast32_t seed)
        {
            rng_.setLocalSeed(seed);
            OMPL_DEBUG("RegionSampler: local seed %lu", static_cast<unsigned long>(seed));
        }

        Eigen::Vector3d RegionSampler::clampToBounds(const Eigen::Vector3d &p) const
        {
            return p.cwiseMax(lower_).cwiseMin(upper_);
        }

        void RegionSampler::count(bool fallback)
        {
            ++samples_;
            lastWasFallback_ = fallback;
        }

        Eigen::Quaterniond RegionSampler::orientationAt(const Eigen::Vector3d &p, const Eigen::Quaterniond &near,
                                                        double angle, bool &funnel)
        {
            funnel = spec_.orientation && (p - spec_.orientation->goalPosition).norm() < spec_.orientation->radius;
            if (funnel)
                return sampleFunnelOrientation(*spec_.orientation, targets_, p, rng_);
            return rotationInBall(near, angle, rng_);
        }

        void RegionSampler::sampleUniform(ob::State *state)
        {
            const bool fallback = spec_.fallbackProbability > 0.0 && rng_.uniform01() < spec_.fallbackProbability;
            Eigen::Vector3d p;
            if (fallback)
            {
                p = Eigen::Vector3d(rng_.uniformReal(lower_.x(), upper_.x()), rng_.uniformReal(lower_.y(), upper_.y()),
                                    rng_.uniformReal(lower_.z(), upper_.z()));
                ++fallbackDraws_;
            }
            else
            {
                const double u = rng_.uniform01();
                const std::size_t i = std::min<std::size_t>(
                    std::lower_bound(cumulative_.begin(), cumulative_.end(), u) - cumulative_.begin(),
                    cells_.size() - 1);
                const Box &b = cells_[i];
                p = clampToBounds(Eigen::Vector3d(rng_.uniformReal(b.min.x(), b.max.x()),
                                                  rng_.uniformReal(b.min.y(), b.max.y()),
                                                  rng_.uniformReal(b.min.z(), b.max.z())));
                ++regionDraws_;
            }
            Eigen::Quaterniond q;
            if (fallback || !spec_.orientation)
                q = uniformRotation(rng_);
            else
                q = sampleFunnelOrientation(*spec_.orientation, targets_, p, rng_);
            setSe3(state, p, q);
            count(fallback);
        }

        void RegionSampler::sampleUniformNear(ob::State *state, const ob::State *near, double distance)
        {
            std::vector<double> offset(3);
            rng_.uniformInBall(std::max(0.0, distance), offset);
            const Eigen::Vector3d p =
                clampToBounds(se3Position(near) + Eigen::Vector3d(offset[0], offset[1], offset[2]));
            bool funnel;
            setSe3(state, p, orientationAt(p, se3Rotation(near), 2.0 * distance, funnel));
            count(false);
        }

        void RegionSampler::sampleGaussian(ob::State *state, const ob::State *mean, double stdDev)
        {
            const Eigen::Vector3d m = se3Position(mean);
            const Eigen::Vector3d p = clampToBounds(Eigen::Vector3d(
                rng_.gaussian(m.x(), stdDev), rng_.gaussian(m.y(), stdDev), rng_.gaussian(m.z(), stdDev)));
            bool funnel;
            // rotationInBall with a Gaussian-sized radius: the angle is at most |N(0, (2 stdDev)^2)|.
            setSe3(state, p, orientationAt(p, se3Rotation(mean), std::fabs(rng_.gaussian(0.0, 2.0 * stdDev)), funnel));
            count(false);
        }

        ob::StateSamplerAllocator RegionSampler::allocator(RegionSpec spec, std::optional<std::uint_fast32_t> seed)
        {
            spec.validate();
            auto next = std::make_shared<std::atomic<std::uint_fast32_t>>(0);
            return [spec = std::move(spec), seed, next](const ob::StateSpace *space) -> ob::StateSamplerPtr {
                auto sampler = std::make_shared<RegionSampler>(space, spec);
                if (seed)
                    sampler->setLocalSeed(*seed + next->fetch_add(1));
                return sampler;
            };
        }
    }
}
