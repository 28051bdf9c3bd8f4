#pragma once
// Internal to the campaign rooms (src/experiments): the section of summary.md on one action, and its .log.

#include <filesystem>
#include <string>
#include <vector>

#include <ompl/geometric/SimpleSetup.h>

#include "PlannerStats.h"
#include "Trajectory.h"

namespace ompl_semantic::campaign
{
    /** \brief What the sections of a report gather for the whole of it. */
    struct ReportParts
    {
        std::string body;                 ///< the action sections of summary.md
        std::size_t present = 0;          ///< runs found
        std::vector<std::string> missing; ///< "ACTION/PLANNER (K of N)" for each pair short of its runs
        std::vector<std::string> logs;    ///< the .log files written
        json clearance = json::object();  ///< action -> radial clearance in % (for the clearance plot)
    };

    /** \brief The campaign-wide inputs of every action section. */
    struct ReportContext
    {
        std::filesystem::path dir;
        json fp;                                ///< the campaign's fingerprint (campaign.json)
        double modelTime, knowledgeTime;        ///< from phases.json; NaN if absent (older binaries)
        ompl::geometric::SimpleSetup *logSetup; ///< for the Benchmark that writes each .log
        TrajectoryWriter *trajectories;
    };

    /** \brief Reports the action \a action (an entry of the fingerprint's "actions"): appends its section to
        \a parts.body (the oracle, the phases, the best stock planner, the planners' table, the re-validation),
        writes its .log and, for the first solved run of each planner, its path and trajectory. */
    void reportAction(const ReportContext &ctx, const json &action, ReportParts &parts);
} // namespace ompl_semantic::campaign
