// `ompl-semantic bench` end to end on a tiny campaign, and its bad-input errors.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace
{
    struct CliRun
    {
        int status = -1;
        std::string output;
    };

    CliRun cli(const std::string &args)
    {
        CliRun r;
        FILE *p = popen((std::string(OMPL_SEMANTIC_CLI) + " " + args + " 2>&1").c_str(), "r");
        std::array<char, 4096> buf{};
        while (p && fgets(buf.data(), buf.size(), p))
            r.output += buf.data();
        r.status = p ? WEXITSTATUS(pclose(p)) : -1;
        return r;
    }

    std::string campaign(const std::string &planners)
    {
        return "scene: " + std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/scenes/shape_sorter/scene.yaml\n"
               "actions:\n  - {id: insert_o4, identity: insert, object: O4, reference: O1, constraints: [shape_aligned]}\n"
               "campaign:\n  runs: 2\n  time: 1\n  seed: 3\n  planners:\n" + planners;
    }

    std::string write(const std::string &name, const std::string &text)
    {
        const fs::path dir = fs::path(::testing::TempDir()) / "bench_test";
        fs::create_directories(dir);
        const std::string path = (dir / name).string();
        std::ofstream(path) << text;
        return path;
    }
}  // namespace

TEST(Bench, TinyCampaignWritesEveryOutput)
{
    const std::string file = write("tiny.yaml", campaign("    - {strategy: G}\n    - {strategy: GTO}\n    - {planner: RRTConnect}\n"));
    const std::string out = (fs::path(::testing::TempDir()) / "bench_tiny_out").string();
    fs::remove_all(out);
    const CliRun r = cli("bench " + file + " --out " + out + " --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char *f : {"insert_o4.log", "results.db", "summary.md", "time.png", "samples.png", "insert_o4_GTO.path",
                          "insert_o4_GTO_trajectory.obj"})
        EXPECT_TRUE(fs::exists(fs::path(out) / f)) << f;
    std::ifstream in(fs::path(out) / "summary.md");
    std::stringstream summary;
    summary << in.rdbuf();
    EXPECT_TRUE(std::regex_search(summary.str(), std::regex("\\| GTO \\| 2/2 \\|"))) << summary.str();
    EXPECT_TRUE(std::regex_search(summary.str(), std::regex("Oracle .* validated in"))) << summary.str();
    // One row per run, with the run properties as columns.
    FILE *p = popen(("sqlite3 '" + out + "/results.db' 'select count(*), count(samples), count(collision_checks) from runs'").c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::array<char, 256> buf{};
    std::string counts = fgets(buf.data(), buf.size(), p) ? buf.data() : "";
    pclose(p);
    EXPECT_EQ(counts, "6|6|6\n");
}

TEST(Bench, UnknownParameterIsLocatedAndNamesTheKnownOnes)
{
    const std::string file = write("badparam.yaml", campaign("    - {strategy: GTO, params: {rnage: 0.1}}\n"));
    const CliRun r = cli("bench " + file + " --quiet");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(std::regex_search(r.output, std::regex("badparam\\.yaml:9:32: planner 'GTO': unknown parameter 'rnage' \\(known: .*range"))) << r.output;
}

TEST(Bench, OutOfRangeParameterAndUnknownPlannerAreBadInput)
{
    CliRun r = cli("bench " + write("range.yaml", campaign("    - {strategy: GO, params: {goal_bias: 7}}\n")) + " --quiet");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(std::regex_search(r.output, std::regex("range\\.yaml:9:31:.*'goal_bias' rejects '7'"))) << r.output;
    r = cli("bench " + write("planner.yaml", campaign("    - {planner: RRTConect}\n")) + " --quiet");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(std::regex_search(r.output, std::regex("planner\\.yaml:9:17:.*unknown planner 'RRTConect' \\(known: .*RRTConnect"))) << r.output;
    r = cli("bench " + write("dup.yaml", campaign("    - {strategy: G}\n    - {strategy: G}\n")) + " --quiet");
    EXPECT_EQ(r.status, 2);
    EXPECT_TRUE(std::regex_search(r.output, std::regex("two planners are named 'G'"))) << r.output;
}
