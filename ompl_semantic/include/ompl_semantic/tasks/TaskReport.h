#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "ompl_semantic/tasks/TaskPlanner.h"

namespace ompl_semantic::tasks
{
    /** \brief The answers for the task level (docs/tasks.md), as one JSON object: per action solved or not, times,
        path length, smallest clearance, steps and borders, the failure and the rules' explanation; for the task,
        which actions succeeded, the first failure, the order used and why it changed, the scene updates against
        one full rebuild. */
    nlohmann::json taskJson(const TaskSpec &spec, const TaskOutcome &outcome);

    /** \brief The same as text, one line per action and a summary. */
    void printTaskReport(std::ostream &out, const TaskSpec &spec, const TaskOutcome &outcome);

    /** \brief Writes into \a dir: ACTION.path per solved action (OMPL's matrix format: x y z qx qy qz qw), task.path
        (every move in order, each preceded by a line `# ACTION OBJECT N`), task_trajectory.obj (the scene as the task
        leaves it with every object drawn along its moves) and report.json. Each file is written under a temporary
        name, then renamed. \returns the paths written. */
    std::vector<std::string> writeTaskFiles(const std::string &dir, const TaskSpec &spec, const TaskOutcome &outcome);
}  // namespace ompl_semantic::tasks
