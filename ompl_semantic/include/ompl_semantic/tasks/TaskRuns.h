#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "ompl_semantic/tasks/Task.h"

namespace ompl_semantic::tasks
{
    /** \brief Runs a task \a runs times with the seeds firstSeed, firstSeed + 1, ... (each run as `task` with that
        `planning: seed`), and returns one JSON object: every run's report (taskJson) under "runs", and the summary
        under "summary": per action (in the file's order) the solved count and the medians of solve time (an
        unsolved run counted at the time limit), path length and smallest clearance; for the whole task the solved
        count, the medians of the planning time (every planned action's knowledge, query and solve), of the scene
        updates and of one full rebuild, and the median ratio of updates to rebuild. */
    nlohmann::json runTaskRepeatedly(TaskSpec spec, unsigned runs, std::uint32_t firstSeed);

    /** \brief The summary of runTaskRepeatedly() as a Markdown page that says what each figure includes. */
    std::string taskRunsMarkdown(const TaskSpec &spec, const nlohmann::json &result);
}  // namespace ompl_semantic::tasks
