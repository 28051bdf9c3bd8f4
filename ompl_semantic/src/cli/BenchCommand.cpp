// ompl-semantic bench CAMPAIGN.yaml [--runs N] [--time S] [--out DIR] [--only NAME,...]
#include <iostream>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "Commands.h"
#include "ompl_semantic/environment/YamlReader.h"
#include "ompl_semantic/experiments/Campaign.h"

namespace ompl_semantic::cli
{
    namespace
    {
        std::string campaignFile;
        BenchOptions options;
        std::string only;
        bool quiet = false;
    }  // namespace

    void addBenchCommand(CLI::App &app)
    {
        CLI::App *cmd = app.add_subcommand("bench", "Run a campaign through ompl::tools::Benchmark");
        cmd->add_option("campaign", campaignFile, "campaign file (an experiment file with a 'campaign' section)")->required();
        cmd->add_option("--runs", options.runs, "runs per planner (overrides the campaign's)")->check(CLI::PositiveNumber);
        cmd->add_option("--time", options.time, "time limit per run in seconds")->check(CLI::PositiveNumber);
        cmd->add_option("--out", options.out, "output directory");
        cmd->add_option("--only", only, "comma-separated planner names");
        cmd->add_flag("--quiet", quiet, "no progress line");
    }

    int runBench()
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        // The seed must be set before any RNG of the process exists, i.e. before loadCampaign builds planners;
        // loadCampaign validates it.
        {
            const YAML::Node root = loadYamlFile(campaignFile);
            std::uint32_t seed = 1;
            if (root.IsMap() && root["campaign"] && root["campaign"].IsMap() && root["campaign"]["seed"])
                seed = static_cast<std::uint32_t>(std::strtoul(root["campaign"]["seed"].Scalar().c_str(), nullptr, 10));
            ompl::RNG::setSeed(seed);
        }
        const Campaign campaign = loadCampaign(campaignFile);
        std::size_t start = 0;
        while (!only.empty() && start <= only.size())
        {
            const std::size_t comma = only.find(',', start);
            options.only.push_back(only.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
            if (comma == std::string::npos)
                break;
            start = comma + 1;
        }
        options.progress = !quiet;
        std::cout << runCampaign(campaign, options);
        return 0;
    }
}  // namespace ompl_semantic::cli
