#include "ompl_semantic/planners/StopRequest.h"

#include <atomic>

#include "ompl_semantic/environment/CollisionWorld.h"

namespace ompl_semantic
{
    namespace
    {
        std::atomic<bool> stopFlag{false};
        static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler may only touch lock-free atomics");
    }  // namespace

    void requestStop() noexcept
    {
        stopFlag.store(true, std::memory_order_relaxed);
    }

    bool stopRequested() noexcept
    {
        return stopFlag.load(std::memory_order_relaxed);
    }

    void clearStopRequest() noexcept
    {
        stopFlag.store(false, std::memory_order_relaxed);
    }

    ompl::base::PlannerTerminationCondition withStopRequest(const ompl::base::PlannerTerminationCondition &ptc,
                                                            double timeLimit)
    {
        ompl::base::PlannerTerminationCondition stop([] { return stopRequested(); });
        if (timeLimit > 0.0)
            stop = ompl::base::plannerOrTerminationCondition(stop, ompl::base::timedPlannerTerminationCondition(timeLimit));
        return ompl::base::plannerOrTerminationCondition(ptc, stop);
    }

    InterruptibleChecks::InterruptibleChecks(const ompl::base::SpaceInformationPtr &si,
                                             const ompl::base::PlannerTerminationCondition &ptc, bool validityChecks)
      : validator_(std::dynamic_pointer_cast<ClearanceMotionValidator>(si->getMotionValidator()))
      , checker_(validityChecks ? std::dynamic_pointer_cast<SceneValidityChecker>(si->getStateValidityChecker())
                                : nullptr)
    {
        if (validator_)
            validator_->setAbandonCondition([&ptc] { return ptc(); });
        if (checker_)
            checker_->setAbandonCondition([&ptc] { return ptc(); });
    }

    InterruptibleChecks::~InterruptibleChecks()
    {
        if (validator_)
            validator_->setAbandonCondition(nullptr);
        if (checker_)
            checker_->setAbandonCondition(nullptr);
    }
}  // namespace ompl_semantic
