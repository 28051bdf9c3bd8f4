// `ompl-semantic bench` end to end on a tiny campaign, and its bad-input errors.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <map>
#include <thread>
#include <tuple>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

extern char **environ;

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

    /** A directory of this process: CTest runs each test in a process of its own, in parallel. */
    fs::path scratch()
    {
        const fs::path dir = fs::path(::testing::TempDir()) / ("ompl_semantic_bench_" + std::to_string(::getpid()));
        fs::create_directories(dir);
        return dir;
    }

    std::string write(const std::string &name, const std::string &text)
    {
        const fs::path dir = scratch() / "files";
        fs::create_directories(dir);
        const std::string path = (dir / name).string();
        std::ofstream(path) << text;
        return path;
    }
}  // namespace

TEST(Bench, TinyCampaignWritesEveryOutput)
{
    const std::string file = write("tiny.yaml", campaign("    - {strategy: G}\n    - {strategy: GTO}\n    - {planner: RRTConnect}\n"));
    const std::string out = (scratch() / "bench_tiny_out").string();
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
    // Why runs failed: G (plain RRTConnect on the whole workspace) runs out of its 1 s on the cuboid's 2 % hole;
    // GTO solved both runs, with straight motions only (no inner-planner step, no corridor).
    EXPECT_TRUE(std::regex_search(summary.str(), std::regex("\\| G \\| 0/2 \\|([^|]*\\|){5} 2 / 0 / 0 \\| 1\\.0 / 0\\.0 \\|")))
        << summary.str();
    EXPECT_TRUE(std::regex_search(summary.str(), std::regex("\\| GTO \\| 2/2 \\|([^|]*\\|){5} 0 / 0 / 0 \\| 0\\.0 / 0\\.0 \\|")))
        << summary.str();
    EXPECT_TRUE(std::regex_search(summary.str(), std::regex("\\| RRTConnect \\| 0/2 \\|([^|]*\\|){5} 2 / 0 / 0 \\| - \\|")))
        << summary.str();
    // Beside the medians, the most steps of one run: G's one inner-planner step, GTO's none.
    EXPECT_TRUE(std::regex_search(summary.str(), std::regex("\\| G \\| 0/2 \\|([^|]*\\|){6} 1\\.0 / 0\\.0 \\| 1 / 0 \\|")))
        << summary.str();
    EXPECT_TRUE(std::regex_search(summary.str(), std::regex("\\| GTO \\| 2/2 \\|([^|]*\\|){6} 0\\.0 / 0\\.0 \\| 0 / 0 \\|")))
        << summary.str();
    EXPECT_TRUE(std::regex_search(summary.str(), std::regex("\\| RRTConnect \\| 0/2 \\|([^|]*\\|){6} - \\| - \\|")))
        << summary.str();
    EXPECT_TRUE(std::regex_search(summary.str(), std::regex("Oracle .* validated in"))) << summary.str();
    // One row per run, with the run properties as columns.
    FILE *p = popen(("sqlite3 '" + out + "/results.db' 'select count(*), count(samples), count(collision_checks) from runs'").c_str(), "r");
    ASSERT_NE(p, nullptr);
    std::array<char, 256> buf{};
    std::string counts = fgets(buf.data(), buf.size(), p) ? buf.data() : "";
    pclose(p);
    EXPECT_EQ(counts, "6|6|6\n");
    // Every run's seed is recorded, and they differ.
    p = popen(("sqlite3 '" + out + "/results.db' 'select count(distinct seed), min(seed) > 0 from runs'").c_str(), "r");
    ASSERT_NE(p, nullptr);
    counts = fgets(buf.data(), buf.size(), p) ? buf.data() : "";
    pclose(p);
    EXPECT_EQ(counts, "6|1\n");
}

TEST(Bench, SummaryNamesTheSceneAsTheCampaignFileDoes)
{
    // A campaign file that names its scene relative to itself: the summary gives that name, never the absolute
    // path the scene was loaded from (a summary is committed, and must not name the machine that wrote it).
    const fs::path dir = scratch() / "files";
    fs::create_directories(dir);
    const fs::path scene = fs::path(OMPL_SEMANTIC_SOURCE_DIR) / "scenes/shape_sorter/scene.yaml";
    const std::string named = fs::relative(scene, dir).string();
    ASSERT_TRUE(fs::path(named).is_relative()) << named;
    std::string text = campaign("    - {strategy: GTO}\n");
    text.replace(text.find("scene: ") + 7, text.find('\n') - 7, named);
    const std::string file = write("relative_scene.yaml", text);
    const std::string out = (scratch() / "bench_relative_scene").string();
    fs::remove_all(out);
    const CliRun r = cli("bench " + file + " --runs 1 --out " + out + " --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    std::ifstream in(fs::path(out) / "summary.md");
    std::stringstream summary;
    summary << in.rdbuf();
    EXPECT_NE(summary.str().find("\nScene `" + named + "` (as the campaign file names it), "), std::string::npos)
        << summary.str();
    EXPECT_FALSE(std::regex_search(summary.str(), std::regex("Scene `/"))) << summary.str();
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

namespace
{
    /** What decides a run, and what a seed must reproduce: its seed, whether it solved, and its path. */
    using RunKey = std::tuple<std::string, std::string, int>;
    struct RunOutcome
    {
        std::uint32_t seed = 0;
        std::string solved, path;
        bool operator==(const RunOutcome &o) const { return seed == o.seed && solved == o.solved && path == o.path; }
    };

    std::map<RunKey, RunOutcome> recordedRuns(const std::string &out)
    {
        std::map<RunKey, RunOutcome> runs;
        if (!fs::is_directory(fs::path(out) / "runs"))
            return runs;
        for (const auto &e : fs::recursive_directory_iterator(fs::path(out) / "runs"))
        {
            if (!e.is_regular_file() || e.path().extension() != ".json")
                continue;
            std::ifstream in(e.path());
            const nlohmann::json r = nlohmann::json::parse(in);
            runs[{r["action"], r["planner"], r["run"]}] = {r["seed"], r["properties"]["solved BOOLEAN"], r.value("path", "")};
        }
        return runs;
    }

    std::size_t recordCount(const std::string &out)
    {
        std::size_t n = 0;
        if (fs::is_directory(fs::path(out) / "runs"))
            for (const auto &e : fs::recursive_directory_iterator(fs::path(out) / "runs"))
                n += e.is_regular_file() && e.path().extension() == ".json";
        return n;
    }

    std::string readAll(const std::string &file)
    {
        std::ifstream in(file);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

    /** Starts `ompl-semantic bench ...` in the background; stdout and stderr go to \a log. */
    pid_t spawnBench(const std::vector<std::string> &args, const std::string &log)
    {
        std::vector<std::string> argv = {OMPL_SEMANTIC_CLI, "bench"};
        argv.insert(argv.end(), args.begin(), args.end());
        std::vector<char *> cargv;
        for (auto &a : argv)
            cargv.push_back(a.data());
        cargv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&actions, 1, 2);
        pid_t pid = -1;
        if (posix_spawn(&pid, cargv[0], &actions, nullptr, cargv.data(), environ) != 0)
            pid = -1;
        posix_spawn_file_actions_destroy(&actions);
        return pid;
    }

    /** Waits until \a out holds at least \a n finished runs (or the process ended); false on timeout. */
    bool waitForRecords(const std::string &out, std::size_t n, pid_t pid)
    {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
        while (std::chrono::steady_clock::now() < deadline)
        {
            if (recordCount(out) >= n)
                return true;
            int status = 0;
            if (waitpid(pid, &status, WNOHANG) == pid)
                return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        return false;
    }

    /** Starts the campaign \a file into \a out, sends \a signal once 4 of its 6 runs are on disk, and waits. */
    void signalMidway(const std::string &file, const std::string &out, int signal, int &status)
    {
        const pid_t pid = spawnBench({file, "--runs", "3", "--out", out, "--quiet"}, out + ".txt");
        ASSERT_GT(pid, 0);
        ASSERT_TRUE(waitForRecords(out, 4, pid)) << readAll(out + ".txt");
        kill(pid, signal);
        waitpid(pid, &status, 0);
    }

    /** GTO runs first (fast), then G, which never solves in 1 s at 2 % clearance: a kill lands in a G run. The
        uninterrupted campaign runs once per process; each test checks that it ran. */
    class Resumable : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            static const std::string file = write("resumable.yaml", campaign("    - {strategy: GTO}\n    - {strategy: G}\n"));
            static const std::string full = (scratch() / "bench_full").string();
            static const CliRun run = [] {
                fs::remove_all(full);
                return cli("bench " + file + " --runs 3 --out " + full + " --quiet");
            }();
            ASSERT_EQ(run.status, 0) << run.output;
            file_ = &file;
            full_ = &full;
        }
        const std::string *file_ = nullptr, *full_ = nullptr;
    };
}  // namespace

TEST_F(Resumable, UninterruptedCampaignSolvesGtoAndReproducesItsPathsFromTheSeeds)
{
    const auto runs = recordedRuns(*full_);
    ASSERT_EQ(runs.size(), 6u);
    for (int r = 0; r < 3; ++r)
    {
        EXPECT_EQ(runs.at({"insert_o4", "GTO", r}).solved, "1");
        EXPECT_FALSE(runs.at({"insert_o4", "GTO", r}).path.empty());
    }
    // The same seeds again, in another directory: the same paths.
    const std::string again = (scratch() / "bench_again").string();
    fs::remove_all(again);
    const CliRun r = cli("bench " + *file_ + " --runs 3 --only GTO --out " + again + " --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto rerun = recordedRuns(again);
    ASSERT_EQ(rerun.size(), 3u);
    for (const auto &[key, outcome] : rerun)
        EXPECT_EQ(outcome, runs.at(key)) << std::get<1>(key) << " run " << std::get<2>(key);
    EXPECT_TRUE(std::regex_search(readAll(again + "/summary.md"), std::regex("Incomplete: 3 of 6 runs")));
}

TEST_F(Resumable, KilledCampaignKeepsItsFinishedRunsAndResumeCompletesIt)
{
    const std::string out = (scratch() / "bench_killed").string();
    fs::remove_all(out);
    int status = 0;
    ASSERT_NO_FATAL_FAILURE(signalMidway(*file_, out, SIGKILL, status));
    ASSERT_TRUE(WIFSIGNALED(status));
    const std::size_t kept = recordCount(out);
    EXPECT_GE(kept, 4u);
    EXPECT_LT(kept, 6u) << "the kill came after the campaign ended; the test proves nothing";
    for (const auto &e : fs::recursive_directory_iterator(out))
        EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "half-written file left: " << e.path();

    CliRun r = cli("bench " + *file_ + " --runs 3 --out " + out + " --quiet");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("already holds [0-9]+ finished runs; pass --resume"))) << r.output;
    r = cli("bench " + *file_ + " --runs 4 --out " + out + " --quiet --resume");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("campaign.json: holds runs of another campaign \\(it differs in runs \\(3 there, 4 here\\)"))) << r.output;

    r = cli("bench " + *file_ + " --runs 3 --out " + out + " --resume");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(std::to_string(kept) + " runs were already finished"))) << r.output;
    EXPECT_EQ(recordedRuns(out), recordedRuns(*full_));
    EXPECT_FALSE(std::regex_search(readAll(out + "/summary.md"), std::regex("Incomplete")));
}

TEST_F(Resumable, SigtermStopsTheCurrentRunAndKeepsTheFinishedOnes)
{
    const std::string out = (scratch() / "bench_sigterm").string();
    fs::remove_all(out);
    int status = 0;
    ASSERT_NO_FATAL_FAILURE(signalMidway(*file_, out, SIGTERM, status));
    ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping";
    const std::string log = readAll(out + ".txt");
    if (WEXITSTATUS(status) == 0)
        GTEST_SKIP() << "the campaign ended before the signal arrived";
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << log;
    EXPECT_TRUE(std::regex_search(log, std::regex("interrupted by SIGTERM; .* --resume"))) << log;
    const std::size_t kept = recordCount(out);
    EXPECT_GE(kept, 4u);
    EXPECT_LT(kept, 6u);
    const auto runs = recordedRuns(out), full = recordedRuns(*full_);
    for (const auto &[key, outcome] : runs)
        EXPECT_EQ(outcome, full.at(key));
    EXPECT_TRUE(std::regex_search(readAll(out + "/summary.md"), std::regex("Incomplete: " + std::to_string(kept) + " of 6 runs")));
}

TEST_F(Resumable, TwoShardsMergedEqualTheUnshardedCampaign)
{
    const std::string base = (scratch() / "bench_shard").string();
    for (const char *s : {"1", "2", "m"})
        fs::remove_all(base + s);
    CliRun r = cli("bench " + *file_ + " --runs 3 --shard 1/2 --out " + base + "1 --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    r = cli("bench " + *file_ + " --runs 3 --shard 2/2 --out " + base + "2 --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    const auto one = recordedRuns(base + "1"), two = recordedRuns(base + "2");
    EXPECT_EQ(one.size() + two.size(), 6u);
    for (const auto &[key, outcome] : one)
        EXPECT_EQ(two.count(key), 0u) << "a run in both shards";
    r = cli("merge " + base + "1 " + base + "2 --out " + base + "m");
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(recordedRuns(base + "m"), recordedRuns(*full_));
    const std::string summary = readAll(base + "m/summary.md");
    EXPECT_TRUE(std::regex_search(summary, std::regex("\\| GTO \\| 3/3 \\|"))) << summary;
    EXPECT_TRUE(std::regex_search(summary, std::regex("\\| G \\| 0/3 \\|"))) << summary;
    for (const char *f : {"insert_o4.log", "results.db", "time.png", "samples.png"})
        EXPECT_TRUE(fs::exists(fs::path(base + "m") / f)) << f;

    // Shards of different campaigns do not merge.
    const std::string other = base + "_other";
    fs::remove_all(other);
    r = cli("bench " + *file_ + " --runs 1 --only GTO --out " + other + " --quiet");
    ASSERT_EQ(r.status, 0) << r.output;
    r = cli("merge " + base + "1 " + other + " --out " + base + "x");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("campaign.json: belongs to another campaign .*differ in runs"))) << r.output;
    r = cli("bench " + *file_ + " --shard 3/2 --out " + base + "y --quiet");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex("--shard takes I/N with 1 <= I <= N"))) << r.output;
}

TEST(Bench, DamagedRecordsAreNamedWithTheirLocationAndResumeExitsTwo)
{
    // A record that is valid JSON of the wrong shape, or not JSON at all: `bench --resume` names the file, where it
    // goes wrong and what is wrong, and exits 2, instead of a bare library message.
    const std::string file = write("damaged.yaml", campaign("    - {strategy: GTO}\n"));
    const std::string out = (scratch() / "bench_damaged").string();
    fs::remove_all(out);
    const CliRun first = cli("bench " + file + " --runs 1 --out " + out + " --quiet");
    ASSERT_EQ(first.status, 0) << first.output;
    const std::string record = out + "/runs/insert_o4/GTO/0.json";
    ASSERT_TRUE(fs::exists(record));
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"{}", ":1:1: not a campaign record: it has no 'logged_name'"},
        {"[]", ":1:1: not a campaign record: a record is a JSON object, this is array"},
        {"null", ":1:1: not a campaign record: a record is a JSON object, this is null"},
        {"{\"logged_name\": 5, \"properties\": {}, \"common\": {}}", ":1:1: not a campaign record: 'logged_name' must be a string"},
        {"{\"logged_name\": \"GTO\", \"properties\": {\"time REAL\": 1}, \"common\": {}}",
         ":1:1: not a campaign record: 'properties' must be an object of strings"},
        {"{\"logged_name\": \"GTO\",\n \"properties\": {", ":2:17: not valid JSON"}};
    for (const auto &[text, expected] : cases)
    {
        std::ofstream(record, std::ios::trunc) << text;
        const CliRun r = cli("bench " + file + " --runs 1 --out " + out + " --resume --quiet");
        EXPECT_EQ(r.status, 2) << text << "\n" << r.output;
        EXPECT_NE(r.output.find(record + expected), std::string::npos) << text << "\n" << r.output;
    }
}

TEST(Bench, ARecordOfAnotherRunIsMadeAgainWithAWarningNamingIt)
{
    // A valid record copied over another run's (its run index and seed are not that run's): `bench --resume` makes
    // that run again and says which file and what differed, instead of counting a run twice.
    const std::string file = write("copied.yaml", campaign("    - {strategy: GTO}\n"));
    const std::string out = (scratch() / "bench_copied").string();
    fs::remove_all(out);
    const CliRun first = cli("bench " + file + " --runs 2 --out " + out + " --quiet");
    ASSERT_EQ(first.status, 0) << first.output;
    const std::string zero = out + "/runs/insert_o4/GTO/0.json", one = out + "/runs/insert_o4/GTO/1.json";
    fs::copy_file(zero, one, fs::copy_options::overwrite_existing);
    const CliRun r = cli("bench " + file + " --runs 2 --out " + out + " --resume --quiet");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find(one + ": a record of another run (run 0, not 1, seed "), std::string::npos) << r.output;
    std::ifstream in(one);
    const nlohmann::json again = nlohmann::json::parse(in);
    EXPECT_EQ(again.at("run").get<int>(), 1);
}
