#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/tasks/ActionRun.h"
#include "ompl_semantic/tasks/Task.h"

namespace ompl_semantic::tasks
{
    /** \brief One action done (or tried) in a task: how it was planned and what the scene update then cost. */
    struct TaskStep
    {
        ActionOutcome outcome;
        SceneUpdate update;  ///< after a solved action: the scene brought up to date
    };

    /** \brief What a whole task gave (docs/tasks.md). */
    struct TaskOutcome
    {
        bool solved = false;
        /** \brief The steps of the order that worked; when none did, the given order up to its first failure. */
        std::vector<TaskStep> steps;
        std::vector<std::string> order;  ///< the action ids of \a steps, in order
        bool reordered = false;          ///< the order that worked is not the file's
        std::string firstFailure;        ///< the first action of the file's order that failed ("" if none)
        std::string firstFailureWhy;     ///< its failure, and the actions done before it
        std::string reorderWhy;          ///< how the order that worked differs, and why the given one did not
        std::size_t actionsPlanned = 0;  ///< actions planned in all, failed tries and other orders included
        double planningSeconds = 0.0;    ///< the sum of every planned action's knowledge, query and solve time
        double modelSeconds = 0.0;       ///< building the first environment (scene file to free space)
        /** \brief One full rebuild of the environment after the first update, measured once, for comparison with
            the updates (Environment(Scene)), seconds; 0 if no action was solved. */
        double fullRebuildSeconds = 0.0;
        std::shared_ptr<const Environment> finalEnvironment;
        std::shared_ptr<const Environment> initialEnvironment;
    };

    /** \brief Plans the actions of a task in order on a scene that each solved action changes: the object's final
        pose becomes its pose (an inserted object stays in its hole, which it then occupies, and is an obstacle for
        the next actions); the environment is brought up to date with Environment::withBodyAt(). When an action
        fails and the task allows it, other orders that keep every `depends_on` are searched depth first (the
        file's order first, each prefix planned once) until one works or `max_attempts` actions were planned.
        Every action's seed is actionSeed(the file's seed, its id): the same task gives the same paths. */
    class TaskPlanner
    {
    public:
        explicit TaskPlanner(TaskSpec spec);
        /** \brief With the actions planned as \a settings say instead of the file's `planning` section (a campaign's
            planner entry). */
        TaskPlanner(TaskSpec spec, PlanSettings settings);
        /** \brief Checks the task against the scene before planning. \throws InputError (located) for an unknown
            object or reference, or an action other than extract on an object that an earlier action of the file's
            order (or the scene) leaves in a hole. */
        void check(const Environment &env) const;
        /** \brief Plans the task. \throws InputError for bad input (check()), and, when re-ordering is off and the
            given order fails where another order works, one located at the task's `reorder`. */
        TaskOutcome run();

    private:
        struct State;
        bool search(State &state, TaskOutcome &out);
        TaskStep plan(const State &state, const ActionSpec &action, TaskOutcome &out);
        bool allowed(const State &state, const ActionSpec &action) const;
        /** Re-ordering is off and the file's order failed: searches the other orders only to say, in the error it
            throws, which one works (exit 2: the file needs `reorder: true` or another order). */
        void diagnoseOrder(const State &start, const TaskOutcome &failed);
        void explainReorder(TaskOutcome &out) const;

        TaskSpec spec_;
        PlanSettings settings_;
        bool searching_ = false;  ///< beyond the file's order
        std::map<std::string, std::string> failedAfter_;  ///< "prefix|action" already tried and failed
    };
}  // namespace ompl_semantic::tasks
