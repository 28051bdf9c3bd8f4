#pragma once

#include <cstdint>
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

    /** \brief How `bench` runs a campaign. */
    struct BenchOptions
    {
        std::string out = "bench_out";
        std::vector<std::string> only;  ///< planner names; empty = all
        int runs = -1;                  ///< overrides the campaign's
        double time = -1.0;             ///< overrides the campaign's
        bool progress = true;
        bool resume = false;     ///< complete the runs already in \a out, skipping the finished ones
        unsigned shardIndex = 1;  ///< --shard I/N: run the units u with u mod N == I - 1 (1-based I)
        unsigned shardCount = 1;
    };

    /** \brief What runCampaign did. */
    struct CampaignOutcome
    {
        std::size_t ran = 0;      ///< runs finished by this call
        std::size_t skipped = 0;  ///< runs found finished on disk (--resume)
        std::size_t selected = 0; ///< runs this call was asked for (after --only and --shard)
        bool interrupted = false; ///< stopped by requestStop() (SIGINT, SIGTERM); the cut run is not kept
        std::string summary;      ///< the text of summary.md
    };

    /** \brief The seed of one run: a function of the base seed, the action, the planner and the run index only,
        so that a run gets the same seed whatever shard, order or resumption runs it. Never 0. */
    std::uint32_t runSeed(std::uint32_t baseSeed, const std::string &action, const std::string &planner, unsigned run);

    /** \brief Runs every selected (action, planner, run) through ompl::tools::Benchmark, one run at a time, each
        with its own seed (ompl::RNG::setSeed before the planner and the goal are made), and writes each finished
        run to DIR/runs/ACTION/PLANNER/RUN.json (write, then rename) before the next starts. Then writes the
        report of every run in DIR (writeCampaignReport).
        \throws InputError when DIR holds runs of another campaign, or runs without \a options.resume. */
    CampaignOutcome runCampaign(const Campaign &campaign, const BenchOptions &options);

    /** \brief From the runs in \a dir: the OMPL .log per action, results.db by ompl_benchmark_statistics,
        summary.md (with the oracle, each planner's speed-up over G and over the best stock planner, and the
        time-limit overshoot), time.png, samples.png, clearance.png, and for the first solved run of each planner
        its path and an OBJ of the scene with the object drawn along it. Every file is written, then renamed.
        Returns the text of summary.md. */
    std::string writeCampaignReport(const std::string &dir);

    /** \brief Combines the run directories of shards (or of separate sessions) of one campaign into \a out and
        writes its report. \throws InputError if they belong to different campaigns or disagree on a run. */
    std::string mergeCampaigns(const std::vector<std::string> &dirs, const std::string &out);
}  // namespace ompl_semantic
