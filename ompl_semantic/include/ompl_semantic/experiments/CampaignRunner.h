#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ompl_semantic/experiments/Campaign.h"

namespace ompl_semantic
{
    /** \brief How `bench` runs a campaign. */
    struct BenchOptions
    {
        std::string out = "bench_out";
        std::vector<std::string> only; ///< planner names; empty = all
        int runs = -1;                 ///< overrides the campaign's
        double time = -1.0;            ///< overrides the campaign's
        bool progress = true;
        bool resume = false;     ///< complete the runs already in \a out, skipping the finished ones
        unsigned shardIndex = 1; ///< --shard I/N: run the units u with u mod N == I - 1 (1-based I)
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
} // namespace ompl_semantic
