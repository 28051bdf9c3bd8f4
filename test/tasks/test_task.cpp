// Whole tasks: the actions in order on a scene each one changes, re-ordering, the checks before planning, the
// report and the command.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../planners/CliTestUtil.h"
#include "TaskTestUtil.h"
#include "ompl_semantic/environment/Occupancy.h"
#include "ompl_semantic/tasks/TaskReport.h"

using namespace ompl_semantic;
using ompl_semantic_test::runCli;
using ompl_semantic_test::source;

namespace
{
    std::string writeTask(const std::string &name, const std::string &text)
    {
        const auto dir = std::filesystem::temp_directory_path() / "ompl_semantic_test_task";
        std::filesystem::create_directories(dir);
        std::ofstream(dir / name) << text;
        return (dir / name).string();
    }

    bool occupies(const Environment &env, const std::string &body, const std::string &place)
    {
        for (const auto &o : holeOccupants(env.scene()))
            if (o.body == body && o.place == place)
                return true;
        return false;
    }
}  // namespace

TEST(Task, TheWholeSorterIsInsertedObjectAfterObjectAndEachStaysInItsHole)
{
    tasks::TaskPlanner planner(tasks::loadTask(source("config/tasks/shape_sorter.yaml")));
    const tasks::TaskOutcome out = planner.run();
    ASSERT_TRUE(out.solved) << (out.steps.empty() ? "" : out.steps.back().outcome.failure);
    EXPECT_FALSE(out.reordered);
    EXPECT_EQ(out.order, (std::vector<std::string>{"insert_o2", "insert_o3", "insert_o4", "insert_o5"}));
    const Environment &end = *out.finalEnvironment;
    EXPECT_TRUE(occupies(end, "O2", "P2"));
    EXPECT_TRUE(occupies(end, "O3", "P5"));
    EXPECT_TRUE(occupies(end, "O4", "P3"));
    EXPECT_TRUE(occupies(end, "O5", "P4"));
    for (const auto &s : out.steps)
    {
        EXPECT_EQ(s.outcome.path.front().translation(), out.initialEnvironment->scene().body(s.outcome.object)->pose.translation());
        EXPECT_GT(s.update.cellsKept, 0u) << "the update keeps the cells far from the move";
    }
}

TEST(Task, APlacedPegFillsItsHoleSoTheNextPegOfItsShapeGoesElsewhere)
{
    tasks::TaskPlanner planner(tasks::loadTask(source("config/tasks/pin_board_fill.yaml")));
    const tasks::TaskOutcome out = planner.run();
    ASSERT_TRUE(out.solved);
    ASSERT_EQ(out.steps.size(), 4u);
    EXPECT_NE(out.steps[0].outcome.goalPlace, out.steps[1].outcome.goalPlace) << "peg1 and peg2 are both cuboids";
    // Without the update both would be sent to the same, nearest, cuboid hole.
    EXPECT_TRUE(occupies(*out.finalEnvironment, "peg1", out.steps[0].outcome.goalPlace));
    EXPECT_TRUE(occupies(*out.finalEnvironment, "peg2", out.steps[1].outcome.goalPlace));
}

TEST(Task, AnInfeasibleOrderIsReorderedAndTheReportSaysWhy)
{
    tasks::TaskPlanner planner(tasks::loadTask(source("config/tasks/blocked_approach.yaml")));
    const tasks::TaskOutcome out = planner.run();
    ASSERT_TRUE(out.solved);
    EXPECT_TRUE(out.reordered);
    EXPECT_EQ(out.order, (std::vector<std::string>{"insert_peg", "insert_post"}));
    EXPECT_EQ(out.firstFailure, "insert_peg");
    EXPECT_NE(out.reorderWhy.find("insert_peg failed after insert_post"), std::string::npos) << out.reorderWhy;
    EXPECT_NE(out.reorderWhy.find("does insert_peg before insert_post"), std::string::npos) << out.reorderWhy;
    const nlohmann::json j = tasks::taskJson(tasks::loadTask(source("config/tasks/blocked_approach.yaml")), out);
    EXPECT_EQ(j.at("order"), nlohmann::json({"insert_peg", "insert_post"}));
    EXPECT_EQ(j.at("first_failure").at("action"), "insert_peg");
}

TEST(Task, WithoutReorderingAnOrderThatNeedsOneIsRefusedNamingTheOrderThatWorks)
{
    std::ifstream in(source("config/tasks/blocked_approach.yaml"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("reorder: true"), 13, "reorder: false");
    text.replace(text.find("../../scenes"), 12, source("scenes"));
    const std::string file = writeTask("no_reorder.yaml", text);
    int status = 0;
    const std::string out = runCli("task " + file, status, "&1");
    EXPECT_EQ(status, 2) << out;
    EXPECT_NE(out.find("no_reorder.yaml:11:7: task: the file's order fails at action 'insert_peg'"), std::string::npos) << out;
    EXPECT_NE(out.find("the order insert_peg, insert_post works"), std::string::npos) << out;
}

TEST(Task, AnActionOnAnObjectLeftInAHoleOtherThanExtractIsLocated)
{
    const std::string file = writeTask("twice.yaml", "scene: " + source("scenes/shape_sorter/scene.yaml") + R"(
actions:
  - {id: in1, identity: insert, object: O2, reference: O1}
  - {id: in2, identity: insert, object: O2, reference: O1}
)");
    tasks::TaskPlanner planner(tasks::loadTask(file));
    try
    {
        planner.run();
        FAIL() << "expected a located error";
    }
    catch (const InputError &e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("twice.yaml:4:5: action 'in2': O2 is in a hole or on a shaft (left there by action 'in1')"),
                  std::string::npos) << what;
    }
}

TEST(Task, TheSameTaskGivesTheSamePaths)
{
    const auto spec = tasks::loadTask(source("config/tasks/wall_slot_move.yaml"));
    const tasks::TaskOutcome a = tasks::TaskPlanner(spec).run(), b = tasks::TaskPlanner(spec).run();
    ASSERT_TRUE(a.solved && b.solved);
    ASSERT_EQ(a.steps.front().outcome.path.size(), b.steps.front().outcome.path.size());
    for (std::size_t i = 0; i < a.steps.front().outcome.path.size(); ++i)
        EXPECT_TRUE(a.steps.front().outcome.path[i].isApprox(b.steps.front().outcome.path[i], 0.0));
    EXPECT_EQ(a.steps.front().outcome.seed, tasks::actionSeed(1, "move_bar"));
}

TEST(Task, TheCommandWritesTheCombinedPathAndTheReport)
{
    const auto dir = std::filesystem::temp_directory_path() / "ompl_semantic_test_task" / "out_slot";
    std::filesystem::remove_all(dir);
    int status = 0;
    const std::string out = runCli("task " + source("config/tasks/wall_slot_move.yaml") + " --json --out " + dir.string(), status);
    ASSERT_EQ(status, 0) << out;
    const nlohmann::json j = nlohmann::json::parse(out);
    EXPECT_TRUE(j.at("solved").get<bool>());
    EXPECT_GT(j.at("actions").at(0).at("min_clearance").get<double>(), 0.0);
    EXPECT_TRUE(std::filesystem::exists(dir / "task.path"));
    EXPECT_TRUE(std::filesystem::exists(dir / "move_bar.path"));
    EXPECT_TRUE(std::filesystem::exists(dir / "task_trajectory.obj"));
    std::ifstream combined(dir / "task.path");
    std::string header;
    std::getline(combined, header);
    EXPECT_EQ(header.rfind("# move_bar bar ", 0), 0u) << header;
}

TEST(Task, OnMeshesMadeByOthersTheBoardIsFilledAndAPegTakenOutAndPutBack)
{
    // The AGH insertion board (../shared/external, holes detected and pegs inferred from the meshes): four
    // insertions, the first peg extracted along its hole's axis, then inserted again into the hole it left.
    tasks::TaskPlanner planner(tasks::loadTask(source("config/tasks/agh_board_fill.yaml")));
    const tasks::TaskOutcome out = planner.run();
    ASSERT_TRUE(out.solved) << (out.steps.empty() ? "" : out.steps.back().outcome.failure);
    ASSERT_EQ(out.steps.size(), 6u);
    EXPECT_EQ(out.steps[4].outcome.identity, "extract");
    EXPECT_EQ(out.steps[5].outcome.goalPlace, out.steps[0].outcome.goalPlace) << "peg4 goes back into the hole it left";
    for (const char *peg : {"peg4", "peg6", "peg8", "peg12"})
    {
        bool in = false;
        for (const auto &o : holeOccupants(out.finalEnvironment->scene()))
            in = in || o.body == peg;
        EXPECT_TRUE(in) << peg << " ends in a hole";
    }
}

TEST(Task, EveryShippedTaskFileLoads)
{
    std::size_t files = 0;
    for (const auto &e : std::filesystem::directory_iterator(source("config/tasks")))
        if (e.path().extension() == ".yaml")
        {
            EXPECT_NO_THROW(tasks::loadTask(e.path().string())) << e.path();
            ++files;
        }
    EXPECT_GE(files, 10u);
}
