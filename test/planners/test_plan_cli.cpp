// `ompl-semantic plan`: JSON output, re-validation, and the same seed giving the same path.
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestUtil.h"

namespace
{

    std::string slurp(const std::string &path)
    {
        std::ifstream in(path);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }
}  // namespace

TEST(PlanCli, SameSeedGivesTheSamePath)
{
    const std::string exp = std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/config/shape_sorter_plan.yaml";
    std::string paths[2];
    for (int k = 0; k < 2; ++k)
    {
        const std::string out = ::testing::TempDir() + "/plan_seed_" + std::to_string(k);
        int status = 0;
        const auto j = nlohmann::json::parse(ompl_semantic_test::runCli("plan " + exp + " --action 3 --seed 7 --time 30 --json --out " + out, status));
        ASSERT_EQ(status, 0);
        EXPECT_TRUE(j["solved"].get<bool>());
        EXPECT_TRUE(j["revalidated"].get<bool>());
        for (const char *key : {"time", "samples", "collision_checks", "path_length", "path_file", "steps"})
            EXPECT_TRUE(j.contains(key)) << key;
        paths[k] = slurp(j["path_file"].get<std::string>());
    }
    EXPECT_FALSE(paths[0].empty());
    EXPECT_EQ(paths[0], paths[1]);
}

TEST(PlanCli, SameSeedGivesTheSamePathAlongACorridor)
{
    // GTO's step behind the wall and under the roof goes along the free cells (corridor): deterministic too.
    const std::string exp = std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/config/generality/cluttered_sorter.yaml";
    std::string paths[2];
    for (int k = 0; k < 2; ++k)
    {
        const std::string out = ::testing::TempDir() + "/plan_corridor_seed_" + std::to_string(k);
        int status = 0;
        const auto j = nlohmann::json::parse(
            ompl_semantic_test::runCli("plan " + exp + " --action 3 --seed 5 --time 30 --json --out " + out, status));
        ASSERT_EQ(status, 0);
        EXPECT_TRUE(j["solved"].get<bool>());
        EXPECT_NE(j["steps"][0].get<std::string>().find("through the free cells"), std::string::npos) << j["steps"][0];
        paths[k] = slurp(j["path_file"].get<std::string>());
    }
    EXPECT_FALSE(paths[0].empty());
    EXPECT_EQ(paths[0], paths[1]);
}

TEST(PlanCli, UnknownPlannerIsBadInput)
{
    int status = 0;
    ompl_semantic_test::runCli("plan " + std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/config/pen_penbox_plan.yaml --planner NoSuchPlanner", status);
    EXPECT_EQ(status, 2);
}
