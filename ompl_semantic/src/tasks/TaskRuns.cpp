#include "ompl_semantic/tasks/TaskRuns.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "ompl_semantic/experiments/Statistics.h"
#include "ompl_semantic/tasks/TaskReport.h"

namespace ompl_semantic::tasks
{
    namespace
    {
        using campaign::median;

        struct ActionFigures
        {
            unsigned solved = 0, planned = 0;
            std::vector<double> solve, length, clearance;
        };

        /** Per action id, over the runs: the solve time of its last attempt (the one that counted), at the limit
            when it was not solved or never planned. */
        std::map<std::string, ActionFigures> perAction(const TaskSpec &spec, const nlohmann::json &runs)
        {
            std::map<std::string, ActionFigures> f;
            for (const auto &run : runs)
            {
                std::map<std::string, const nlohmann::json *> last;
                for (const auto &a : run.at("actions"))
                    last[a.at("action").get<std::string>()] = &a;
                for (const auto &action : spec.experiment.actions)
                {
                    ActionFigures &x = f[action.id];
                    auto it = last.find(action.id);
                    if (it == last.end() || !it->second->at("solved").get<bool>())
                    {
                        x.planned += it != last.end();
                        x.solve.push_back(spec.experiment.time);
                        continue;
                    }
                    const nlohmann::json &a = *it->second;
                    ++x.solved;
                    ++x.planned;
                    x.solve.push_back(a.at("times").at("solve").get<double>());
                    x.length.push_back(a.at("path_length").get<double>());
                    if (a.contains("min_clearance"))
                        x.clearance.push_back(a.at("min_clearance").get<double>());
                }
            }
            return f;
        }
    }  // namespace

    nlohmann::json runTaskRepeatedly(TaskSpec spec, unsigned runs, std::uint32_t firstSeed)
    {
        nlohmann::json result;
        result["runs"] = nlohmann::json::array();
        std::vector<double> planning, updates, rebuild, ratio;
        unsigned solved = 0;
        for (unsigned r = 0; r < runs; ++r)
        {
            spec.experiment.seed = firstSeed + r;
            const TaskOutcome out = TaskPlanner(spec).run();
            nlohmann::json j = taskJson(spec, out);
            solved += out.solved;
            planning.push_back(out.planningSeconds);
            const double u = j.at("times").at("scene_updates").get<double>();
            const std::size_t n = std::max<std::size_t>(1, out.steps.size());
            updates.push_back(u / static_cast<double>(n));
            rebuild.push_back(out.fullRebuildSeconds);
            if (out.fullRebuildSeconds > 0)
                ratio.push_back(u / static_cast<double>(n) / out.fullRebuildSeconds);
            result["runs"].push_back(std::move(j));
        }
        nlohmann::json actions = nlohmann::json::array();
        const auto figures = perAction(spec, result["runs"]);
        for (const auto &action : spec.experiment.actions)
        {
            const ActionFigures &x = figures.at(action.id);
            actions.push_back({{"action", action.id},
                               {"identity", action.identity},
                               {"solved", x.solved},
                               {"planned", x.planned},
                               {"median_solve", median(x.solve)},
                               {"median_path_length", median(x.length)},
                               {"median_min_clearance", median(x.clearance)}});
        }
        result["summary"] = {{"runs", runs},
                             {"first_seed", firstSeed},
                             {"time_limit", spec.experiment.time},
                             {"strategy", spec.experiment.strategy},
                             {"planner", spec.experiment.planner},
                             {"solved", solved},
                             {"actions", actions},
                             {"median_planning", median(planning)},
                             {"median_update_per_action", median(updates)},
                             {"median_full_rebuild", median(rebuild)},
                             {"median_update_to_rebuild", median(ratio)}};
        return result;
    }

    std::string taskRunsMarkdown(const TaskSpec &spec, const nlohmann::json &result)
    {
        const nlohmann::json &s = result.at("summary");
        std::ostringstream out;
        char line[512];
        out << "# Task " << spec.experiment.file << "\n\n";
        out << s.at("runs").get<unsigned>() << " runs, seeds " << s.at("first_seed").get<unsigned>() << " on, strategy "
            << s.at("strategy").get<std::string>() << " (inner " << s.at("planner").get<std::string>() << "), "
            << s.at("time_limit").get<double>() << " s per action. Solve times are the strategy's solve() only (the "
            << "rules, the query and the scene update excluded); an action not solved, or never planned because an "
            << "earlier one failed, is counted at the time limit.\n\n";
        out << "| action | identity | solved | median solve (s) | median path (m) | median min clearance (mm) |\n";
        out << "|---|---|---|---|---|---|\n";
        for (const auto &a : s.at("actions"))
        {
            std::snprintf(line, sizeof line, "| %s | %s | %u/%u | %.4f | %.4f | %.3f |\n",
                          a.at("action").get<std::string>().c_str(), a.at("identity").get<std::string>().c_str(),
                          a.at("solved").get<unsigned>(), s.at("runs").get<unsigned>(), a.at("median_solve").get<double>(),
                          a.at("median_path_length").get<double>(), 1e3 * a.at("median_min_clearance").get<double>());
            out << line;
        }
        std::snprintf(line, sizeof line,
                      "\nWhole task: solved %u/%u; median planning time %.4f s (every planned action's knowledge, query "
                      "and solve, failed tries and other orders included); median scene update %.4f s per action "
                      "against %.4f s for one full rebuild of the environment (ratio %.3f).\n",
                      s.at("solved").get<unsigned>(), s.at("runs").get<unsigned>(), s.at("median_planning").get<double>(),
                      s.at("median_update_per_action").get<double>(), s.at("median_full_rebuild").get<double>(),
                      s.at("median_update_to_rebuild").get<double>());
        out << line;
        return out.str();
    }
}  // namespace ompl_semantic::tasks
