#pragma once
// Internal to the campaign rooms (src/experiments): which runs one `bench` process runs (--only, --shard, --resume).

#include <cstddef>
#include <filesystem>
#include <vector>

#include "ompl_semantic/experiments/CampaignRunner.h"

namespace ompl_semantic::campaign
{
    /** \brief One unit of work: a run of a planner on an action (indices into the campaign). */
    struct RunUnit
    {
        std::size_t action, planner;
        unsigned run;
    };

    /** \brief \throws InputError if --only names a planner the campaign lacks, or --shard I/N is out of range. */
    void checkSelection(const Campaign &campaign, const BenchOptions &options);

    /** \brief The units this process runs: numbered in campaign order (action, planner, run), a shard takes every
        N-th, --only keeps the named planners, and the runs already recorded in \a out are counted in
        \a outcome.skipped instead. Returned in run-major order (run 0 of every action and planner, then run 1,
        ...), so that a campaign cut short has every pair at the same number of runs, give or take one. Sets
        \a outcome.selected. A recorded run is read first: a damaged record throws InputError naming it (a file
        that cannot be read may be a disk's or a user's mistake worth knowing of); a valid record of another run
        (its action, planner, run index or seed not this unit's: a file copied in from elsewhere) is run again,
        with a warning naming the file and what differs. */
    std::vector<RunUnit> unitsToRun(const Campaign &campaign, const BenchOptions &options, unsigned runs,
                                    const std::filesystem::path &out, CampaignOutcome &outcome);
} // namespace ompl_semantic::campaign
