#pragma once

#include <map>
#include <string>
#include <vector>

#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/query/Experiment.h"

namespace ompl_semantic
{
    /** \brief One planner of a campaign: a strategy (G, GT, GTS, GO, GTO) or a stock OMPL planner, with its
        parameters, the way MoveIt's planner_configs name a planner type and its parameters. */
    struct CampaignPlanner
    {
        std::string name;      ///< unique; the name the benchmark logs
        std::string strategy;  ///< one of G, GT, GTS, GO, GTO; empty for a stock planner
        std::string planner;   ///< the stock planner (or the strategy's inner planner)
        std::string validStateSampler;  ///< for the PRM family: uniform, gaussian, obstacle_based, bridge_test
        std::map<std::string, std::string> params;
        std::map<std::string, FileLocation> paramLocations;
        FileLocation where;
    };

    /** \brief An experiment file with a 'campaign' section: runs, limits, seed and planners. */
    struct Campaign
    {
        Experiment experiment;
        std::vector<CampaignPlanner> planners;
        unsigned runs = 10;
        double time = 60.0;
        double memory = 4096.0;  ///< MB
        std::uint32_t seed = 1;
    };

    /** \brief Loads a campaign file and checks every planner and parameter against the real planners.
        \throws InputError with file:line:col. */
    Campaign loadCampaign(const std::string &path);

    /** \brief What `bench` writes into its output directory. */
    struct BenchOptions
    {
        std::string out = "bench_out";
        std::vector<std::string> only;  ///< planner names; empty = all
        int runs = -1;                  ///< overrides the campaign's
        double time = -1.0;             ///< overrides the campaign's
        bool progress = true;
    };

    /** \brief Runs every (action, planner) pair through ompl::tools::Benchmark (one experiment per action),
        writes the OMPL .log files, the SQLite database made by ompl_benchmark_statistics, summary.md with the
        oracle time of each action, PNG plots, and for one solved run per planner its path and an OBJ of the
        scene with the object drawn along it. Returns the text of summary.md. */
    std::string runCampaign(const Campaign &campaign, const BenchOptions &options);
}  // namespace ompl_semantic
