#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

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
}  // namespace ompl_semantic
