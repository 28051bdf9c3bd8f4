#include "ompl_semantic/samplers/KeyConfigurationSampler.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_semantic/samplers/FunnelSpec.h"
#include "ompl_semantic/samplers/OrientationFunnelSampler.h"

namespace ompl_semantic
{
    namespace samplers
    {
        namespace ob = ompl::base;

        KeyConfigurationSampler::KeyConfigurationSampler(ob::SpaceInformationPtr si, BorderSpec border,
                                                         GoalOrientationSpec orientation, KeySearchParams params)
          : si_(std::move(si)), border_(std::move(border)), orientation_(std::move(orientation)), params_(params)
        {
            if (!si_)
                throw std::invalid_argument("KeyConfigurationSampler: null SpaceInformation");
            requireSe3(si_->getStateSpace().get(), "KeyConfigurationSampler");
            if (!border_.center.allFinite() || !border_.normal.allFinite() || border_.normal.norm() < 1e-9)
                throw std::invalid_argument("KeyConfigurationSampler: border normal must be non-zero and finite");
            if (!(border_.radius >= 0.0) || !std::isfinite(border_.radius))
                throw std::invalid_argument("KeyConfigurationSampler: border radius = " + std::to_string(border_.radius) +
                                            " (expected >= 0)");
            if (params_.jitterAngle < 0.0 || params_.normalStep < 0.0 || params_.inPlaneStep < 0.0)
                throw std::invalid_argument("KeyConfigurationSampler: jitterAngle, normalStep and inPlaneStep must be >= 0");
            targets_ = orientation_.targetRotations();
            normal_ = border_.normal.normalized();
            u_ = normal_.unitOrthogonal();
            v_ = normal_.cross(u_);
        }

        bool KeyConfigurationSampler::accept(ob::State *state, const Eigen::Vector3d &p, const Eigen::Quaterniond &q)
        {
            setSe3(state, border_.anchorBody.isZero() ? p : Eigen::Vector3d(p - q * border_.anchorBody), q);
            ++checks_;
            return si_->satisfiesBounds(state) && si_->isValid(state);
        }

        bool KeyConfigurationSampler::sample(ob::State *state, const ob::PlannerTerminationCondition &ptc,
                                             unsigned maxAttempts)
        {
            constexpr double pi = 3.14159265358979323846;
            for (unsigned a = 0; a < maxAttempts && !ptc; ++a)
            {
                ++attempts_;
                const double r = border_.radius * std::sqrt(rng_.uniform01());
                const double phi = rng_.uniformReal(-pi, pi);
                const Eigen::Vector3d p = border_.center + r * (std::cos(phi) * u_ + std::sin(phi) * v_);

                Eigen::Quaterniond q =
                    targets_[targets_.size() == 1 ? 0 : rng_.uniformInt(0, static_cast<int>(targets_.size()) - 1)];
                if (!orientation_.rollConstrained())
                    q = Eigen::AngleAxisd(rng_.uniformReal(-pi, pi), orientation_.primary.worldTarget.normalized()) * q;
                if (params_.jitterAngle > 0.0)
                    q = rotationInBall(q, params_.jitterAngle, rng_);
                if (reference_ && a % 2 == 0)
                    q = nearestToReference();

                if (accept(state, p, q))
                {
                    ++successes_;
                    return true;
                }
                // Local search: along the constrained axis first, then small in-plane shifts.
                for (unsigned k = 1; k <= params_.normalSteps && !ptc; ++k)
                    for (double sign : {1.0, -1.0})
                        if (accept(state, p + sign * k * params_.normalStep * normal_, q))
                        {
                            ++successes_;
                            ++localSuccesses_;
                            return true;
                        }
                for (unsigned k = 1; k <= params_.inPlaneSteps && !ptc; ++k)
                    for (const Eigen::Vector3d &axis : {u_, v_, Eigen::Vector3d(-u_), Eigen::Vector3d(-v_)})
                    {
                        const Eigen::Vector3d shifted = p + k * params_.inPlaneStep * axis;
                        if ((shifted - border_.center).norm() > border_.radius)
                            continue;
                        if (accept(state, shifted, q))
                        {
                            ++successes_;
                            ++localSuccesses_;
                            return true;
                        }
                    }
            }
            return false;
        }

        Eigen::Quaterniond KeyConfigurationSampler::nearestToReference() const
        {
            const Eigen::Quaterniond &ref = *reference_;
            if (orientation_.rollConstrained())
            {
                // q and -q are one rotation: angularDistance handles that.
                std::size_t best = 0;
                for (std::size_t i = 1; i < targets_.size(); ++i)
                    if (targets_[i].angularDistance(ref) < targets_[best].angularDistance(ref))
                        best = i;
                return targets_[best];
            }
            // Free roll about the world axis w: ref = D * target; the twist of D about w is the roll that leaves the
            // least rotation (the swing) to make.
            const Eigen::Vector3d w = orientation_.primary.worldTarget.normalized();
            const Eigen::Quaterniond d = ref * targets_.front().conjugate();
            const double along = d.vec().dot(w);
            const double norm = std::hypot(d.w(), along);
            if (norm < 1e-12)
                return targets_.front();  // a half turn about an axis normal to w: every roll is as near
            const Eigen::Quaterniond twist(d.w() / norm, along * w.x() / norm, along * w.y() / norm, along * w.z() / norm);
            return (twist * targets_.front()).normalized();
        }

        std::vector<ob::ScopedState<>> KeyConfigurationSampler::sampleMany(std::size_t count,
                                                                           const ob::PlannerTerminationCondition &ptc,
                                                                           unsigned maxAttemptsEach)
        {
            std::vector<ob::ScopedState<>> out;
            ob::ScopedState<> state(si_->getStateSpace());
            while (out.size() < count && !ptc)
            {
                if (!sample(state.get(), ptc, maxAttemptsEach))
                    break;
                out.push_back(state);
            }
            return out;
        }
    }
}
