#pragma once
// Internal to the campaign rooms (src/experiments): the OMPL benchmark log of one action, DIR/ACTION.log.

#include <filesystem>
#include <string>
#include <vector>

#include <ompl/geometric/SimpleSetup.h>

#include "PlannerStats.h"

namespace ompl_semantic::campaign
{
    /** \brief Writes \a file in ompl::tools::Benchmark's own format (so that ompl_benchmark_statistics and Planner
        Arena read it unchanged) from the recorded runs \a rows of the action \a id, which may come from several
        processes; \a fp is the campaign's fingerprint (limits, seed). \a setup only serves Benchmark's
        constructor. */
    void writeActionLog(const std::filesystem::path &file, const std::string &id, const json &fp,
                        const std::vector<PlannerRuns> &rows, ompl::geometric::SimpleSetup &setup);
} // namespace ompl_semantic::campaign
