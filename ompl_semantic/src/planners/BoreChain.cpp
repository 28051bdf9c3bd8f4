#include "ompl_semantic/planners/BoreChain.h"

#include <algorithm>
#include <cmath>

#include <ompl/base/ScopedState.h>

#include "ompl_semantic/environment/CollisionWorld.h"

namespace ompl_semantic
{
    namespace ob = ompl::base;

    namespace
    {
        /** cos(0.1 degree): a bore's axis is the line's within this. */
        constexpr double parallelCos = 0.9999984769;
    }  // namespace

    std::vector<BoreChain::Bore> BoreChain::along(const Eigen::Vector3d &origin, const Eigen::Vector3d &direction,
                                                  int except) const
    {
        std::vector<Bore> bores;
        for (std::size_t i = 1; i < scene_.places.size(); ++i)
        {
            const Place &p = scene_.places[i];
            if (p.kind != Place::Kind::Hole || static_cast<int>(i) == except || !p.section ||
                std::abs(p.openingDirection().dot(direction)) < parallelCos)
                continue;
            // Both mouths on the line: a blind hole's floor is on its axis too.
            const double tolerance = std::min(1e-3, 0.1 * p.section->circumradius());
            auto offLine = [&](const Eigen::Vector3d &c) {
                const Eigen::Vector3d d = c - origin;
                return (d - d.dot(direction) * direction).norm() > tolerance;
            };
            if (offLine(p.openingCenter()) || offLine(p.floorCenter()))
                continue;
            const double top = (p.openingCenter() - origin).dot(direction);
            const double floor = (p.floorCenter() - origin).dot(direction);
            Bore b;
            b.place = static_cast<int>(i);
            b.through = p.throughHole;
            b.nearAt = std::min(top, floor);
            b.farAt = std::max(top, floor);
            bores.push_back(b);
        }
        std::sort(bores.begin(), bores.end(), [](const Bore &a, const Bore &b) { return a.nearAt < b.nearAt; });
        return bores;
    }

    std::vector<BoreChain::Bore> BoreChain::before(const InsertionRegion &entered, int enteredPlace) const
    {
        std::vector<Bore> chain;
        const std::vector<Bore> bores = along(entered.openingCenter, entered.into, enteredPlace);
        // Nearest to the opening first; a blind hole before it would block the line (its floor faces the opening,
        // or the object would end in it): the chain stops there.
        for (auto it = bores.rbegin(); it != bores.rend(); ++it)
        {
            if (it->farAt > 1e-9)
                continue;  // not wholly before the opening
            if (!it->through)
                break;
            chain.push_back(*it);
        }
        return chain;
    }

    void BoreChain::translated(const ob::State *from, const Eigen::Vector3d &direction, double distance, ob::State *to)
    {
        Eigen::Isometry3d pose = stateToPose(from);
        pose.translation() += direction * distance;
        poseToState(pose, to);
    }

    std::string BoreChain::names(const std::vector<Bore> &bores) const
    {
        std::string s;
        for (const Bore &b : bores)
            s += (s.empty() ? "" : ", ") + scene_.places[static_cast<std::size_t>(b.place)].name;
        return s;
    }

    bool BoreChain::reachThrough(const InsertionRegion &entered, int enteredPlace, const ob::State *key,
                                 const Approach &approach, ompl::geometric::PathGeometric &path, ob::State *current,
                                 std::string &words) const
    {
        const std::vector<Bore> chain = before(entered, enteredPlace);
        if (chain.empty())
            return false;
        // The key's pose moved back along the axis: its leading point as far outside the outermost bore as the key's
        // is outside the opening, so the object is aligned with every bore it will be in.
        ob::ScopedState<> chainKey(si_->getStateSpace());
        translated(key, entered.into, chain.back().nearAt, chainKey.get());
        const std::string bores = "the bore chain " + names(chain);
        if (!si_->isValid(chainKey.get()))
        {
            words = bores + ": its key configuration is in collision";
            return false;
        }
        if (!si_->checkMotion(chainKey.get(), key))
        {
            words = bores + ": the straight motion along its axis is not free";
            return false;
        }
        std::string how;
        if (!approach(chainKey.get(), how))
        {
            words = bores + ": its key configuration is out of reach of the straight motions";
            return false;
        }
        path.append(key);
        si_->getStateSpace()->copyState(current, key);
        words = how + " to the key configuration of " + bores + ", then straight along its axis";
        return true;
    }

    bool BoreChain::continueInto(const InsertionRegion &entered, int crossed, double length,
                                 ompl::geometric::PathGeometric &path, ob::State *current, std::string &words) const
    {
        const std::vector<Bore> bores = along(entered.openingCenter, entered.into, crossed);
        const auto next =
            std::find_if(bores.begin(), bores.end(), [length](const Bore &b) { return b.nearAt > length; });
        if (next == bores.end())
        {
            words = "no bore on its axis beyond the far opening (bores off its axis: the object must leave it before "
                    "it turns)";
            return false;
        }
        ob::ScopedState<> there(si_->getStateSpace());
        translated(current, entered.into, next->nearAt, there.get());
        const std::string &name = scene_.places[static_cast<std::size_t>(next->place)].name;
        if (!si_->isValid(there.get()) || !si_->checkMotion(current, there.get()))
        {
            words = "the straight motion on into " + name + " is not free";
            return false;
        }
        path.append(there.get());
        si_->getStateSpace()->copyState(current, there.get());
        words = "straight on along its axis to the opening of " + name + " (the object in both at once)";
        return true;
    }
}  // namespace ompl_semantic
