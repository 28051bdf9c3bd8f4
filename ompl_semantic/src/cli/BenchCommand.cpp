// ompl-semantic bench CAMPAIGN.yaml [--runs N] [--time S] [--out DIR] [--only NAME,...] [--resume] [--shard I/N]
//                    [--unit action|task]
// ompl-semantic merge DIR... --out DIR
#include <csignal>
#include <iostream>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "Commands.h"
#include "ompl_semantic/environment/YamlReader.h"
#include "ompl_semantic/experiments/Campaign.h"
#include "ompl_semantic/experiments/CampaignMerge.h"
#include "ompl_semantic/experiments/CampaignRunner.h"
#include "ompl_semantic/planners/StopRequest.h"
#include "ompl_semantic/tasks/TaskCampaign.h"

namespace ompl_semantic::cli
{
    namespace
    {
        std::string campaignFile;
        BenchOptions options;
        std::string only;
        std::string shard;
        bool quiet = false;
        std::string unit;
        std::vector<std::string> mergeDirs;
        std::string mergeOut;

        volatile std::sig_atomic_t caughtSignal = 0;

        /** The first SIGINT or SIGTERM stops the current run and lets the campaign keep what it finished; a second
            one ends the process at once (finished runs are on disk already, each written atomically). */
        void onSignal(int signal)
        {
            if (caughtSignal != 0)
            {
                std::signal(signal, SIG_DFL);
                std::raise(signal);
                return;
            }
            caughtSignal = signal;
            requestStop();
        }

        void installSignalHandlers()
        {
            struct sigaction action = {};
            action.sa_handler = onSignal;
            sigemptyset(&action.sa_mask);
            sigaction(SIGINT, &action, nullptr);
            sigaction(SIGTERM, &action, nullptr);
        }

        /** `campaign: {unit: task}`: every entry plans the whole task, run after run. */
        int runWholeTasks(const Campaign &campaign)
        {
            const tasks::TaskCampaignOutcome outcome =
                tasks::runTaskCampaign(campaign, tasks::loadTask(campaignFile), options);
            std::cout << outcome.summary;
            if (outcome.interrupted)
            {
                std::cerr << "bench: interrupted; " << outcome.ran << " whole tasks finished and kept in " << options.out
                          << " (a task campaign has no --resume: run it again).\n";
                return 128 + (caughtSignal ? caughtSignal : SIGINT);
            }
            return 0;
        }
    }  // namespace

    void addBenchCommand(CLI::App &app)
    {
        CLI::App *cmd = app.add_subcommand("bench", "Run a campaign through ompl::tools::Benchmark");
        cmd->add_option("campaign", campaignFile, "campaign file (an experiment file with a 'campaign' section)")->required();
        cmd->add_option("--runs", options.runs, "runs per planner (overrides the campaign's)")->check(CLI::PositiveNumber);
        cmd->add_option("--time", options.time, "time limit per run in seconds")->check(CLI::PositiveNumber);
        cmd->add_option("--out", options.out, "output directory");
        cmd->add_option("--only", only, "comma-separated planner names");
        cmd->add_flag("--resume", options.resume, "complete the campaign in --out, skipping its finished runs");
        cmd->add_option("--shard", shard, "run the I-th of N deterministic parts of the campaign (I/N, 1-based)")
            ->check([](const std::string &s) -> std::string {
                unsigned i = 0, n = 0;
                char slash = 0, extra = 0;
                if (std::sscanf(s.c_str(), "%u%c%u%c", &i, &slash, &n, &extra) != 3 || slash != '/' || i < 1 || i > n)
                    return "--shard takes I/N with 1 <= I <= N, e.g. 2/8; got '" + s + "'";
                return {};
            });
        cmd->add_flag("--quiet", quiet, "no progress line");
        cmd->add_option("--unit", unit, "what one run is: 'action' (each action alone) or 'task' (the whole task); "
                                        "overrides the campaign's 'unit'")
            ->check(CLI::IsMember({"action", "task"}));

        CLI::App *merge = app.add_subcommand("merge", "Combine the output directories of campaign shards into one");
        merge->add_option("dirs", mergeDirs, "the --out directories of `bench --shard` runs")->required()->check(CLI::ExistingDirectory);
        merge->add_option("--out", mergeOut, "the combined directory (may be one of the inputs)")->required();
    }

    int runBench()
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        Campaign campaign = loadCampaign(campaignFile);
        if (!unit.empty())
            campaign.wholeTask = unit == "task";
        std::size_t start = 0;
        while (!only.empty() && start <= only.size())
        {
            const std::size_t comma = only.find(',', start);
            options.only.push_back(only.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
            if (comma == std::string::npos)
                break;
            start = comma + 1;
        }
        if (!shard.empty())
            std::sscanf(shard.c_str(), "%u/%u", &options.shardIndex, &options.shardCount);
        options.progress = !quiet;
        installSignalHandlers();
        if (campaign.wholeTask)
            return runWholeTasks(campaign);
        const CampaignOutcome outcome = runCampaign(campaign, options);
        std::cout << outcome.summary;
        if (outcome.interrupted)
        {
            const char *name = caughtSignal == SIGTERM ? "SIGTERM" : caughtSignal == SIGINT ? "SIGINT" : "a stop request";
            std::cerr << "bench: interrupted by " << name << "; " << outcome.ran << " runs finished in this call and "
                      << outcome.skipped + outcome.ran << " of the " << outcome.selected << " selected are kept in "
                      << options.out << ". `ompl-semantic bench " << campaignFile << " --out " << options.out
                      << " --resume` (with the same --runs, --time, --only and --shard) completes the campaign.\n";
            return 128 + (caughtSignal ? caughtSignal : SIGINT);
        }
        if (outcome.skipped)
            std::cerr << "bench: " << outcome.skipped << " runs were already finished in " << options.out << "; ran "
                      << outcome.ran << ".\n";
        return 0;
    }

    int runMerge()
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        std::cout << mergeCampaigns(mergeDirs, mergeOut);
        return 0;
    }
}  // namespace ompl_semantic::cli
