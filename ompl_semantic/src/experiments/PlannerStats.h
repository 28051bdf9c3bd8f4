#pragma once
// Internal to the campaign rooms (src/experiments): one planner's figures on one action, from its run records.

#include <cmath>
#include <string>
#include <vector>

#include "RunRecord.h"

namespace ompl_semantic::campaign
{
    /** \brief The recorded runs of one planner on one action, in run order. */
    struct PlannerRuns
    {
        std::string name, logged; ///< the campaign's name, and the name Benchmark logged (kBITstar for BIT*)
        bool stock = false;
        std::vector<json> runs;
    };

    /** \brief What summary.md gives of one planner on one action. */
    struct PlannerStats
    {
        std::string name;
        bool stock = false;
        int solved = 0, n = 0, revalidated = 0, rejected = 0;
        /** Unsolved runs: reached the time limit / the memory limit / neither. */
        int outOfTime = 0, outOfMemory = 0, stoppedEarly = 0;
        double median = 0, q1 = 0, q3 = 0, samples = 0, checks = 0, length = 0, overshoot = std::nan("");
        double innerSteps = std::nan("");       ///< median steps that ran the inner planner (strategies only)
        double corridorSteps = std::nan("");    ///< median steps made along a corridor of free cells (strategies only)
        double maxInnerSteps = std::nan("");    ///< the most inner-planner steps of one run (strategies only)
        double maxCorridorSteps = std::nan(""); ///< the most corridor steps of one run (strategies only)
        double endToEnd = std::nan("");         ///< model + knowledge + median over runs of (query + solve)
        std::string path;                       ///< of the first solved run; empty if none

        /** \brief A median of this planner is a lower bound when at least half its runs were unsolved (they
            are counted at the limit). */
        bool censored() const { return 2 * (n - solved) >= n; }
    };

    /** \brief The figures of \a pr's runs at the time limit \a time and memory limit \a memory (MB); \a modelTime
        and \a knowledgeTime (NaN if unknown) go into the end-to-end time. */
    PlannerStats summarise(const PlannerRuns &pr, double time, double memory, double modelTime, double knowledgeTime);
} // namespace ompl_semantic::campaign
