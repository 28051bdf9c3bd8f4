#pragma once

#include <cstdint>
#include <string>

#include "ompl_semantic/query/Experiment.h"

namespace ompl_semantic::tasks
{
    /** \brief A task file (docs/tasks.md): an experiment file whose actions are done in order on one scene that each
        solved action changes, plus its `task` section. */
    struct TaskSpec
    {
        Experiment experiment;
        /** \brief When an action fails, try other orders of the actions (those a `depends_on` does not fix) before
            giving up (`task: {reorder: true}`, the default). */
        bool reorder = true;
        /** \brief At most this many actions planned while searching for an order (`task: {max_attempts: N}`). */
        std::size_t maxAttempts = 64;
        FileLocation where;  ///< of the `task` section (of the file when it has none)
    };

    /** \brief Loads a task file: the experiment format (every key checked, with locations) and a `task` section.
        \throws InputError with file:line:col on any problem. */
    TaskSpec loadTask(const std::string &path);

    /** \brief The seed of action \a actionId in a task with base seed \a seed: a function of both only, so that an
        action gets the same seed (and, on the same scene, the same path) whatever order it is planned in. */
    std::uint32_t actionSeed(std::uint32_t seed, const std::string &actionId);
}  // namespace ompl_semantic::tasks
