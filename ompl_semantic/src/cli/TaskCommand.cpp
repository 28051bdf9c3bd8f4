// ompl-semantic task TASK.yaml: plans the actions of a task in order on a scene that each action changes.
#include <filesystem>
#include <fstream>
#include <iostream>

#include <ompl/util/Console.h>

#include "Commands.h"
#include "ompl_semantic/tasks/TaskReport.h"
#include "ompl_semantic/tasks/TaskRuns.h"

namespace ompl_semantic::cli
{
    namespace
    {
        struct TaskOptions
        {
            std::string file;
            std::string out;
            bool json = false;
            bool verbose = false;
            unsigned runs = 0;
            long long seed = -1;
            std::string strategy, planner;
            double time = 0.0;
        } taskOpt;

        /** The task file's planning settings with the command line's overrides. */
        tasks::TaskSpec loadWithOverrides()
        {
            tasks::TaskSpec spec = tasks::loadTask(taskOpt.file);
            Experiment &e = spec.experiment;
            if (taskOpt.seed >= 0)
                e.seed = static_cast<std::uint32_t>(taskOpt.seed);
            if (!taskOpt.strategy.empty())
                e.strategy = taskOpt.strategy;
            if (!taskOpt.planner.empty())
                e.planner = taskOpt.planner;
            if (taskOpt.time > 0)
                e.time = taskOpt.time;
            return spec;
        }

        /** `--runs N`: the task N times, a summary table (and every run's report under --out). */
        int runRepeatedly(const tasks::TaskSpec &spec)
        {
            const nlohmann::json result = tasks::runTaskRepeatedly(spec, taskOpt.runs, spec.experiment.seed);
            const std::string md = tasks::taskRunsMarkdown(spec, result);
            if (!taskOpt.out.empty())
            {
                std::filesystem::create_directories(taskOpt.out);
                std::ofstream(std::filesystem::path(taskOpt.out) / "runs.json") << result.dump(2) << "\n";
                std::ofstream(std::filesystem::path(taskOpt.out) / "summary.md") << md;
            }
            if (taskOpt.json)
                std::cout << result.at("summary").dump(2) << "\n";
            else
                std::cout << md;
            return result.at("summary").at("solved").get<unsigned>() == taskOpt.runs ? 0 : 1;
        }
    }  // namespace

    void addTaskCommand(CLI::App &app)
    {
        CLI::App *cmd = app.add_subcommand("task", "Plan a task: its actions in order on a scene each action changes");
        cmd->add_option("task", taskOpt.file, "task file (YAML: an experiment file, optionally with a 'task' section)")->required();
        cmd->add_option("--out", taskOpt.out, "directory for the path, trajectory and report files");
        cmd->add_flag("--json", taskOpt.json, "print one JSON object");
        cmd->add_flag("--verbose", taskOpt.verbose, "OMPL's informational messages");
        cmd->add_option("--runs", taskOpt.runs, "run the task N times (seeds S, S+1, ...) and print a summary")->check(CLI::PositiveNumber);
        cmd->add_option("--seed", taskOpt.seed, "the task's seed (default: the file's)")->check(CLI::Range(0LL, 4294967295LL));
        cmd->add_option("--strategy", taskOpt.strategy, "G, GT, GTS, GO or GTO for every action")->check(CLI::IsMember({"G", "GT", "GTS", "GO", "GTO"}));
        cmd->add_option("--planner", taskOpt.planner, "inner OMPL planner for every action");
        cmd->add_option("--time", taskOpt.time, "time limit per action in seconds")->check(CLI::PositiveNumber);
    }

    int runTask()
    {
        ompl::msg::setLogLevel(taskOpt.verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
        const tasks::TaskSpec spec = loadWithOverrides();
        if (taskOpt.runs > 0)
            return runRepeatedly(spec);
        tasks::TaskPlanner planner(spec);
        const tasks::TaskOutcome outcome = planner.run();
        if (!taskOpt.out.empty())
            tasks::writeTaskFiles(taskOpt.out, spec, outcome);
        if (taskOpt.json)
            std::cout << tasks::taskJson(spec, outcome).dump(2) << "\n";
        else
            tasks::printTaskReport(std::cout, spec, outcome);
        return outcome.solved ? 0 : 1;
    }
}  // namespace ompl_semantic::cli
