#pragma once

#include <memory>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

namespace ompl_semantic
{
    /** \brief Asks every MultiLevelPlanner and StockPlanner of the process to stop: their termination conditions
        become true at once. Async-signal-safe, so a SIGINT or SIGTERM handler may call it. */
    void requestStop() noexcept;
    /** \brief Whether requestStop() was called since the last clearStopRequest(). */
    bool stopRequested() noexcept;
    void clearStopRequest() noexcept;
    /** \brief \a ptc, or a stop request, or (when \a timeLimit > 0) \a timeLimit seconds from now. */
    ompl::base::PlannerTerminationCondition withStopRequest(const ompl::base::PlannerTerminationCondition &ptc,
                                                            double timeLimit = 0.0);

    class ClearanceMotionValidator;
    class SceneValidityChecker;

    /** \brief While alive, the checks of \a si's ClearanceMotionValidator and SceneValidityChecker (if it has
        them) give up once \a ptc is true, reporting the motion or state invalid: one check of a long motion at
        a fine resolution, or a stock sampler's many tries without asking the condition (PRM's bridge test),
        could otherwise outlast the time limit. With \a validityChecks false only motion checks give up, for a
        planner that draws until it holds enough valid states (drawsUntilValid() in OmplQuirks.h). \a ptc must
        outlive this object. */
    class InterruptibleChecks
    {
    public:
        InterruptibleChecks(const ompl::base::SpaceInformationPtr &si, const ompl::base::PlannerTerminationCondition &ptc,
                            bool validityChecks = true);
        ~InterruptibleChecks();
        InterruptibleChecks(const InterruptibleChecks &) = delete;
        InterruptibleChecks &operator=(const InterruptibleChecks &) = delete;

    private:
        std::shared_ptr<ClearanceMotionValidator> validator_;
        std::shared_ptr<SceneValidityChecker> checker_;
    };
}  // namespace ompl_semantic
