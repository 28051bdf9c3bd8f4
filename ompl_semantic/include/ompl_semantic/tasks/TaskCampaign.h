#pragma once

#include <cstddef>
#include <string>

#include "ompl_semantic/experiments/Campaign.h"
#include "ompl_semantic/experiments/CampaignRunner.h"
#include "ompl_semantic/tasks/Task.h"

namespace ompl_semantic::tasks
{
    /** \brief What runTaskCampaign() did. */
    struct TaskCampaignOutcome
    {
        std::size_t ran = 0;       ///< whole tasks run
        bool interrupted = false;  ///< stopped by requestStop() between two tasks
        std::string summary;       ///< the text of summary.md
    };

    /** \brief A campaign whose unit is the task (`campaign: {unit: task}`, docs/tasks.md): for each planner entry
        (after --only), the whole task \a runs times with the task seeds campaign seed, seed + 1, ... (the same for
        every entry, so that the entries are compared on the same seeds), every action planned by the entry (a
        strategy with its parameters, or a stock planner given the same goal region) under the campaign's time
        limit per action, on the scene each solved action changes, re-ordering as the task allows. Writes
        OUT/runs/ENTRY/I.json (taskJson of each run, atomically), OUT/results.json (every figure of the summary)
        and OUT/summary.md: one whole-task row per entry and one row per action and entry, saying what each
        figure includes and why failed runs failed. \throws InputError for --resume or --shard, which a task
        campaign does not have. */
    TaskCampaignOutcome runTaskCampaign(const Campaign &campaign, const TaskSpec &spec, const BenchOptions &options);
}  // namespace ompl_semantic::tasks
