#include "ompl_semantic/tasks/TaskCampaign.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include <ompl/util/Console.h>

#include "ompl_semantic/experiments/AtomicFile.h"
#include "ompl_semantic/experiments/CampaignPlanner.h"
#include "ompl_semantic/experiments/DirectoryLock.h"
#include "ompl_semantic/experiments/Statistics.h"
#include "ompl_semantic/planners/StopRequest.h"
#include "ompl_semantic/tasks/TaskPlanner.h"
#include "ompl_semantic/tasks/TaskReport.h"

namespace ompl_semantic::tasks
{
    namespace
    {
        namespace fs = std::filesystem;
        using campaign::fixed;
        using campaign::median;

        /** The figures of one entry over its runs. */
        struct EntryFigures
        {
            std::string name;
            unsigned runs = 0, solved = 0, reordered = 0;
            std::vector<double> solve, planning, updatePerAction;
            std::map<std::string, unsigned> failures;  ///< "action: why" of a failed run -> runs
            struct Action
            {
                unsigned solved = 0;
                std::vector<double> solve, length;
            };
            std::map<std::string, Action> actions;
        };

        /** How the entry \a p plans each action: its own planner maker, the campaign's time limit. */
        PlanSettings entrySettings(const CampaignPlanner &entry, const TaskSpec &spec, double time)
        {
            CampaignPlanner p = entry;
            if (!p.strategy.empty() && p.planner.empty())
                p.planner = spec.experiment.planner;  // the file's inner planner, as `task` would use
            PlanSettings s;
            s.strategy = p.strategy.empty() ? "none" : p.strategy;
            s.planner = p.planner;
            s.time = time;
            s.knowledge = spec.experiment.knowledge;
            s.makePlanner = [p](const ompl::base::SpaceInformationPtr &si, const std::shared_ptr<const Environment> &env) {
                return makeCampaignPlanner(p, si, env);
            };
            return s;
        }

        /** One run's figures: the whole task's solve time is the sum of every planned action's (the failed tries
            and other orders included); an action not solved counts at the time limit. */
        void addRun(EntryFigures &f, const TaskSpec &spec, const TaskOutcome &out, double time)
        {
            ++f.runs;
            f.solved += out.solved;
            f.reordered += out.reordered;
            f.planning.push_back(out.planningSeconds);
            double solve = 0.0, updates = 0.0;
            std::map<std::string, const ActionOutcome *> last;
            for (const auto &s : out.steps)
            {
                last[s.outcome.action] = &s.outcome;
                updates += s.outcome.solved ? s.update.seconds : 0.0;
                solve += s.outcome.solveTime;
            }
            f.solve.push_back(out.solved ? solve : std::max(solve, time * static_cast<double>(spec.experiment.actions.size())));
            if (!out.steps.empty())
                f.updatePerAction.push_back(updates / static_cast<double>(out.steps.size()));
            if (!out.solved)
                ++f.failures[out.firstFailure + ": " + out.firstFailureWhy.substr(0, 160)];
            for (const auto &a : spec.experiment.actions)
            {
                EntryFigures::Action &x = f.actions[a.id];
                auto it = last.find(a.id);
                const bool ok = it != last.end() && it->second->solved;
                x.solved += ok;
                x.solve.push_back(ok ? it->second->solveTime : time);
                if (ok)
                    x.length.push_back(it->second->pathLength);
            }
        }

        std::string summaryMarkdown(const Campaign &c, const std::vector<EntryFigures> &entries, unsigned runs, double time)
        {
            std::ostringstream out;
            out << "# Task campaign " << c.experiment.file << "\n\n"
                << "Scene " << c.sceneAsNamed << "; " << runs << " runs per planner, task seeds " << c.seed << " to "
                << c.seed + runs - 1 << " (the same for every planner; each action's seed follows from the task's and "
                << "its id), " << fixed(time, 1) << " s per action. A run is the whole task: its actions in order on "
                << "the scene each solved action changes, re-ordered when the task allows it. Solve is the planners' "
                << "solve() only, summed over every action planned (failed tries and other orders included); a task "
                << "not solved counts at least its actions times the limit. Planning adds the rules and the query of "
                << "each action; the scene updates are apart.\n\n";
            out << "| planner | tasks solved | median solve (s) | median planning (s) | median scene update per action (s) | re-ordered |\n"
                << "|---|---|---|---|---|---|\n";
            for (const auto &e : entries)
                out << "| " << e.name << " | " << e.solved << "/" << e.runs << " | " << fixed(median(e.solve), 4) << " | "
                    << fixed(median(e.planning), 4) << " | " << fixed(median(e.updatePerAction), 4) << " | "
                    << e.reordered << " |\n";
            out << "\nPer action (solve only; not solved or never planned counted at the limit):\n\n"
                << "| action | planner | solved | median solve (s) | median path (m) |\n|---|---|---|---|---|\n";
            for (const auto &a : c.experiment.actions)
                for (const auto &e : entries)
                {
                    const auto &x = e.actions.at(a.id);
                    out << "| " << a.id << " | " << e.name << " | " << x.solved << "/" << e.runs << " | "
                        << fixed(median(x.solve), 4) << " | " << fixed(median(x.length), 4) << " |\n";
                }
            bool anyFailure = false;
            for (const auto &e : entries)
                for (const auto &[why, n] : e.failures)
                {
                    if (!anyFailure)
                        out << "\nWhy tasks failed (the first failed action of the file's order, and its reason):\n\n";
                    anyFailure = true;
                    out << "- " << e.name << ", " << n << " run" << (n == 1 ? "" : "s") << ": " << why << "\n";
                }
            return out.str();
        }

        nlohmann::json resultsJson(const std::vector<EntryFigures> &entries)
        {
            nlohmann::json j = nlohmann::json::array();
            for (const auto &e : entries)
            {
                nlohmann::json actions = nlohmann::json::object();
                for (const auto &[id, x] : e.actions)
                    actions[id] = {{"solved", x.solved}, {"median_solve", median(x.solve)}, {"median_path_length", median(x.length)}};
                j.push_back({{"planner", e.name}, {"runs", e.runs}, {"solved", e.solved}, {"reordered", e.reordered},
                             {"median_solve", median(e.solve)}, {"median_planning", median(e.planning)},
                             {"median_update_per_action", median(e.updatePerAction)}, {"failures", e.failures},
                             {"actions", actions}});
            }
            return j;
        }
    }  // namespace

    TaskCampaignOutcome runTaskCampaign(const Campaign &c, const TaskSpec &task, const BenchOptions &options)
    {
        if (options.resume || options.shardCount > 1)
            throw InputError({c.experiment.file}, "a task campaign (campaign: {unit: task}) runs whole; --resume and "
                                                  "--shard are for action campaigns");
        const unsigned runs = options.runs > 0 ? static_cast<unsigned>(options.runs) : c.runs;
        const double time = options.time > 0 ? options.time : c.time;
        const campaign::DirectoryLock lock(options.out);
        TaskCampaignOutcome outcome;
        std::vector<EntryFigures> entries;
        // As OMPL's Benchmark does for an action campaign: the planners' own messages (a stock planner set up again
        // for each action warns every time) are not the campaign's; errors still show.
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        for (const auto &p : c.planners)
        {
            if (!options.only.empty() && std::find(options.only.begin(), options.only.end(), p.name) == options.only.end())
                continue;
            EntryFigures &f = entries.emplace_back();
            f.name = p.name;
            const fs::path dir = fs::path(options.out) / "runs" / p.name;
            fs::create_directories(dir);
            for (unsigned r = 0; r < runs && !outcome.interrupted; ++r)
            {
                const PlanSettings settings = entrySettings(p, task, time);
                TaskSpec spec = task;  // the report names the seed, strategy and planner the run used
                spec.experiment.seed = c.seed + r;
                spec.experiment.strategy = settings.strategy;
                spec.experiment.planner = settings.planner;
                const TaskOutcome out = TaskPlanner(spec, settings).run();
                outcome.interrupted = stopRequested();
                if (outcome.interrupted)
                    break;  // the cut run is not kept
                campaign::writeAtomically(dir / (std::to_string(r) + ".json"), taskJson(spec, out).dump(2) + "\n");
                addRun(f, spec, out, time);
                ++outcome.ran;
                if (options.progress)
                    std::fprintf(stderr, "\r%s: %u/%u tasks", p.name.c_str(), r + 1, runs);
            }
            if (options.progress)
                std::fprintf(stderr, "\n");
        }
        ompl::msg::setLogLevel(level);
        outcome.summary = summaryMarkdown(c, entries, runs, time);
        campaign::writeAtomically(fs::path(options.out) / "summary.md", outcome.summary);
        campaign::writeAtomically(fs::path(options.out) / "results.json", resultsJson(entries).dump(2) + "\n");
        return outcome;
    }
}  // namespace ompl_semantic::tasks
