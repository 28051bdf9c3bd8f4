#include "ompl_semantic/tasks/TaskPlanner.h"

#include <algorithm>
#include <chrono>
#include <set>

#include "ompl_semantic/environment/Occupancy.h"
#include "ompl_semantic/planners/PlannerRegistry.h"
#include "ompl_semantic/query/GoalRegions.h"

namespace ompl_semantic::tasks
{
    /** The scene as the actions done so far left it. */
    struct TaskPlanner::State
    {
        std::shared_ptr<const Environment> env;
        std::vector<TaskStep> done;
        std::set<std::string> inHole;       ///< movable bodies that are in a hole
        std::vector<std::size_t> remaining;  ///< indices into the file's actions, ascending

        std::string prefix() const
        {
            std::string p;
            for (const auto &s : done)
                p += s.outcome.action + ",";
            return p;
        }
        bool isDone(const std::string &id) const
        {
            for (const auto &s : done)
                if (s.outcome.action == id)
                    return true;
            return false;
        }
    };

    namespace
    {
        double since(std::chrono::steady_clock::time_point t0)
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }

        std::string joined(const std::vector<std::string> &items)
        {
            std::string s;
            for (const auto &i : items)
                s += (s.empty() ? "" : ", ") + i;
            return s.empty() ? "nothing" : s;
        }

        std::set<std::string> bodiesInHoles(const Scene &scene)
        {
            std::set<std::string> in;
            for (const auto &o : holeOccupants(scene))
                if (const RigidBody *b = scene.body(o.body); b && b->movable)
                    in.insert(o.body);
            return in;
        }

        /** Where an action leaves its object: in a hole after an insert, around a shaft after a mount (both taken
            out by an extract only), free after the others. */
        bool leavesInPlace(const ActionSpec &a)
        {
            return a.identity == "insert" || a.identity == "mount";
        }

        void track(std::set<std::string> &inHole, const ActionSpec &a)
        {
            if (leavesInPlace(a))
                inHole.insert(a.object);
            else
                inHole.erase(a.object);
        }
    }  // namespace

    TaskPlanner::TaskPlanner(TaskSpec spec) : spec_(std::move(spec))
    {
        const Experiment &e = spec_.experiment;
        settings_.strategy = e.strategy;
        settings_.planner = e.planner;
        settings_.time = e.time;
        settings_.knowledge = e.knowledge;
    }

    TaskPlanner::TaskPlanner(TaskSpec spec, PlanSettings settings) : spec_(std::move(spec)), settings_(std::move(settings))
    {
    }

    void TaskPlanner::check(const Environment &env) const
    {
        if (!plannerRegistry().count(settings_.planner))
        {
            try
            {
                allocatePlanner(settings_.planner, nullptr);
            }
            catch (const std::invalid_argument &e)
            {
                throw InputError({spec_.experiment.file}, e.what());
            }
        }
        const Scene &scene = env.scene();
        std::set<std::string> inHole = bodiesInHoles(scene);
        std::map<std::string, std::string> leftBy;  // object -> the action that left it in its hole
        for (const auto &a : spec_.experiment.actions)
        {
            const RigidBody *b = scene.body(a.object);
            if (!b)
                throw InputError(a.where, "action '" + a.id + "': no body named '" + a.object + "' in the scene");
            if (!b->movable)
                throw InputError(a.where, "action '" + a.id + "': body '" + a.object + "' is fixed, not movable");
            if (!a.reference.empty() && !scene.body(a.reference) && !scene.place(a.reference))
                throw InputError(a.where, "action '" + a.id + "': no body or place named '" + a.reference + "'");
            if (a.target)
                checkMoveTarget(env, a, true);
            const bool in = inHole.count(a.object) > 0;
            const std::string by = leftBy.count(a.object) ? "action '" + leftBy[a.object] + "'" : "the scene";
            if (in && a.identity != "extract")
                throw InputError(a.where, "action '" + a.id + "': " + a.object + " is in a hole or on a shaft (left there by " +
                                              by + "); only an extract can take it out: add one before this " + a.identity);
            if (!in && a.identity == "extract")
                throw InputError(a.where, "action '" + a.id + "': extract " + a.object + ": at this point of the task it "
                                                                                          "is in no hole and on no shaft");
            track(inHole, a);
            if (leavesInPlace(a))
                leftBy[a.object] = a.id;
        }
    }

    bool TaskPlanner::allowed(const State &state, const ActionSpec &a) const
    {
        for (const auto &d : a.dependsOn)
            if (!state.isDone(d))
                return false;
        const bool in = state.inHole.count(a.object) > 0;
        return a.identity == "extract" ? in : !in;
    }

    TaskStep TaskPlanner::plan(const State &state, const ActionSpec &action, TaskOutcome &out)
    {
        TaskStep step;
        step.outcome = planAction(state.env, action, settings_, actionSeed(spec_.experiment.seed, action.id));
        ++out.actionsPlanned;
        out.planningSeconds += step.outcome.knowledgeTime + step.outcome.queryTime + step.outcome.solveTime;
        return step;
    }

    bool TaskPlanner::search(State &state, TaskOutcome &out)
    {
        if (state.remaining.empty())
        {
            out.steps = state.done;
            out.finalEnvironment = state.env;
            return true;
        }
        const auto &actions = spec_.experiment.actions;
        const bool fileOrderSoFar = !out.reordered;
        // Without re-ordering, only the first action the state allows (the file's next one) is tried.
        const bool onlyFirst = !spec_.reorder && !searching_;
        bool tried = false;
        for (std::size_t k = 0; k < state.remaining.size() && !(onlyFirst && tried); ++k)
        {
            const ActionSpec &a = actions[state.remaining[k]];
            if (!allowed(state, a) || failedAfter_.count(state.prefix() + "|" + a.id))
                continue;
            tried = true;
            if (out.actionsPlanned >= spec_.maxAttempts)
                return false;
            TaskStep step = plan(state, a, out);
            if (!step.outcome.solved)
            {
                failedAfter_[state.prefix() + "|" + a.id] = step.outcome.failure;
                if (out.firstFailure.empty() && fileOrderSoFar && k == 0)
                {
                    out.firstFailure = a.id;
                    out.firstFailureWhy = step.outcome.failure;
                    out.steps = state.done;
                    out.steps.push_back(step);
                }
                continue;
            }
            State next;
            next.env = state.env->withBodyAt(a.object, step.outcome.path.back(), &step.update);
            next.done = state.done;
            next.done.push_back(std::move(step));
            next.inHole = state.inHole;
            track(next.inHole, a);
            next.remaining = state.remaining;
            next.remaining.erase(next.remaining.begin() + static_cast<long>(k));
            const bool wasReordered = out.reordered;
            out.reordered = out.reordered || k != 0;
            if (search(next, out))
                return true;
            out.reordered = wasReordered;
        }
        return false;
    }

    void TaskPlanner::diagnoseOrder(const State &start, const TaskOutcome &failed)
    {
        searching_ = true;
        TaskOutcome other;
        other.actionsPlanned = failed.actionsPlanned;
        State s = start;
        const bool found = search(s, other);
        searching_ = false;
        if (!found)
            return;
        std::vector<std::string> order;
        for (const auto &st : other.steps)
            order.push_back(st.outcome.action);
        const FileLocation at = spec_.where.file.empty() ? FileLocation{spec_.experiment.file} : spec_.where;
        throw InputError(at, "task: the file's order fails at action '" + failed.firstFailure + "' (" +
                                 failed.firstFailureWhy + ") and re-ordering is off, but the order " + joined(order) +
                                 " works: set 'task: {reorder: true}' or write the actions in that order");
    }

    void TaskPlanner::explainReorder(TaskOutcome &out) const
    {
        const auto &actions = spec_.experiment.actions;
        std::size_t failedIndex = 0;
        for (std::size_t i = 0; i < actions.size(); ++i)
            if (actions[i].id == out.firstFailure)
                failedIndex = i;
        const auto position = [&](const std::string &id) {
            return std::find(out.order.begin(), out.order.end(), id) - out.order.begin();
        };
        // What the order found changed around the failed action: earlier actions it does after it (one of them
        // blocked it), later ones it does before it (one of them cleared its way).
        std::vector<std::string> before, movedAfter, movedBefore;
        for (std::size_t i = 0; i < actions.size(); ++i)
        {
            if (i < failedIndex)
                before.push_back(actions[i].id);
            if (i < failedIndex && position(actions[i].id) > position(out.firstFailure))
                movedAfter.push_back(actions[i].id);
            if (i > failedIndex && position(actions[i].id) < position(out.firstFailure))
                movedBefore.push_back(actions[i].id);
        }
        std::string change;
        if (!movedAfter.empty())
            change = out.firstFailure + " before " + joined(movedAfter);
        if (!movedBefore.empty())
            change += (change.empty() ? "" : ", and ") + joined(movedBefore) + " before " + out.firstFailure;
        if (change.empty())
            change = "the other actions in another order: " + joined(out.order);
        out.reorderWhy = "in the file's order, " + out.firstFailure + " failed after " + joined(before) + " (" +
                         out.firstFailureWhy + "); the order found does " + change;
    }

    TaskOutcome TaskPlanner::run()
    {
        TaskOutcome out;
        const auto t0 = std::chrono::steady_clock::now();
        std::shared_ptr<const Environment> env = Environment::load(spec_.experiment.scenePath);
        out.modelSeconds = since(t0);
        out.initialEnvironment = env;
        check(*env);
        State start;
        start.env = env;
        start.inHole = bodiesInHoles(env->scene());
        for (std::size_t i = 0; i < spec_.experiment.actions.size(); ++i)
            start.remaining.push_back(i);
        out.solved = search(start, out);
        if (!out.solved && !spec_.reorder)
            diagnoseOrder(start, out);
        for (const auto &s : out.steps)
            out.order.push_back(s.outcome.action);
        if (out.solved && out.reordered)
            explainReorder(out);
        if (out.finalEnvironment && !out.steps.empty())
        {
            const auto t = std::chrono::steady_clock::now();
            Environment rebuilt(out.finalEnvironment->scene());
            out.fullRebuildSeconds = since(t);
        }
        return out;
    }
}  // namespace ompl_semantic::tasks
