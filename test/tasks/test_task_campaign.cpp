// A campaign whose unit is the task (campaign: {unit: task}): each run plans the whole task with the entry's
// planner, the records and the summary say so, and what a task campaign does not have is refused.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "TaskTestUtil.h"
#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/tasks/TaskCampaign.h"

using namespace ompl_semantic;
using ompl_semantic_test::source;
namespace fs = std::filesystem;

namespace
{
    fs::path freshDir(const std::string &name)
    {
        const fs::path dir = fs::temp_directory_path() / ("ompl_semantic_task_campaign_" + name);
        fs::remove_all(dir);
        return dir;
    }

    nlohmann::json readJson(const fs::path &file)
    {
        std::ifstream in(file);
        return nlohmann::json::parse(in);
    }
}  // namespace

TEST(TaskCampaign, EachRunIsTheWholeTaskOnTheSameSeedsForEveryEntry)
{
    const std::string file = source("config/tasks/pin_board_fill.yaml");
    const Campaign c = loadCampaign(file);
    ASSERT_TRUE(c.wholeTask) << "the shipped file says unit: task";
    BenchOptions options;
    options.out = freshDir("board").string();
    options.only = {"GTO"};
    options.runs = 2;
    options.progress = false;
    const tasks::TaskCampaignOutcome outcome = tasks::runTaskCampaign(c, tasks::loadTask(file), options);
    EXPECT_EQ(outcome.ran, 2u);
    EXPECT_FALSE(outcome.interrupted);

    for (unsigned r = 0; r < 2; ++r)
    {
        const nlohmann::json run = readJson(fs::path(options.out) / "runs" / "GTO" / (std::to_string(r) + ".json"));
        EXPECT_EQ(run.at("seed").get<unsigned>(), c.seed + r);
        EXPECT_TRUE(run.at("solved").get<bool>());
        // The whole task: every action of the file, each on the scene the previous ones left.
        ASSERT_EQ(run.at("actions").size(), c.experiment.actions.size());
        for (std::size_t i = 0; i < c.experiment.actions.size(); ++i)
            EXPECT_EQ(run.at("actions")[i].at("action").get<std::string>(), c.experiment.actions[i].id);
    }
    const nlohmann::json results = readJson(fs::path(options.out) / "results.json");
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].at("planner").get<std::string>(), "GTO");
    EXPECT_EQ(results[0].at("solved").get<unsigned>(), 2u);
    EXPECT_EQ(results[0].at("actions").size(), c.experiment.actions.size());
    EXPECT_NE(outcome.summary.find("| GTO | 2/2 |"), std::string::npos) << outcome.summary;
    for (const auto &a : c.experiment.actions)
        EXPECT_NE(outcome.summary.find("| " + a.id + " | GTO | 2/2 |"), std::string::npos) << a.id;
}

TEST(TaskCampaign, AStockPlannerThatFailsSaysWhy)
{
    const std::string file = source("config/tasks/pin_board_fill.yaml");
    Campaign c = loadCampaign(file);
    tasks::TaskSpec task = tasks::loadTask(file);
    task.maxAttempts = 1;  // one try: the first action, at the limit
    BenchOptions options;
    options.out = freshDir("stock").string();
    options.only = {"RRTConnect"};
    options.runs = 1;
    options.time = 0.2;
    options.progress = false;
    const tasks::TaskCampaignOutcome outcome = tasks::runTaskCampaign(c, task, options);
    const nlohmann::json results = readJson(fs::path(options.out) / "results.json");
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].at("solved").get<unsigned>(), 0u) << "RRTConnect does not insert a peg in 0.2 s";
    EXPECT_FALSE(results[0].at("failures").empty());
    EXPECT_NE(outcome.summary.find("Why tasks failed"), std::string::npos);
    EXPECT_NE(outcome.summary.find("RRTConnect, 1 run: insert_peg1"), std::string::npos) << outcome.summary;
}

TEST(TaskCampaign, ResumeAndShardAreRefused)
{
    const std::string file = source("config/tasks/pin_board_fill.yaml");
    const Campaign c = loadCampaign(file);
    BenchOptions options;
    options.out = freshDir("resume").string();
    options.resume = true;
    EXPECT_THROW(tasks::runTaskCampaign(c, tasks::loadTask(file), options), InputError);
    options.resume = false;
    options.shardCount = 2;
    EXPECT_THROW(tasks::runTaskCampaign(c, tasks::loadTask(file), options), InputError);
}
