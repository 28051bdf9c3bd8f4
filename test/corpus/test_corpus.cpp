// The bad-input corpus: every case must make the CLI exit with status 2 and a message that names the file, the
// line and column and the problem. One folder per kind of input, each with its subcommand:
//   scene/      scene files              ompl-semantic check FILE
//   mesh/       scenes with bad meshes   ompl-semantic check FILE
//   knowledge/  rule and experiment files ompl-semantic query FILE
//   campaign/   campaign files           ompl-semantic bench FILE --out DIR
//   task/       task files               ompl-semantic task FILE
// plus the error cases of the Datalog golden tests (test/datalog/cases/*.err), run through
// `ompl-semantic query --no-shipped`, and mesh cases generated at test time (files too large to keep).
// A case is NAME.yaml with NAME.err beside it: one regex per line, each must be found in stderr. Files whose
// name starts with '_' are helpers (imported rules, scenes), not cases. NAME.noloc marks a case whose input
// has no position to report (an empty file); every other message must hold file:line:col.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace
{
    struct CliRun
    {
        int status = -1;  ///< exit status, or 128 + signal; 124 when the time limit killed it
        std::string output;
    };

    /** Runs the CLI with \a args under a time limit (a hang is a failure, not a stuck test); returns its exit
        status and its output (stdout and/or stderr per \a redirect). */
    CliRun runCli(const std::string &args, const std::string &redirect, int seconds = 300)
    {
        const std::string command = "timeout -s KILL " + std::to_string(seconds) + " '" + OMPL_SEMANTIC_CLI + "' " +
                                    args + " " + redirect;
        CliRun r;
        FILE *pipe = popen(command.c_str(), "r");
        if (!pipe)
            return r;
        char buffer[4096];
        std::size_t n;
        while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0)
            r.output.append(buffer, n);
        const int status = pclose(pipe);
        if (WIFEXITED(status))
            r.status = WEXITSTATUS(status);
        else if (WIFSIGNALED(status))
            r.status = 128 + WTERMSIG(status);
        if (r.status == 128 + 9 || r.status == 137)
            r.output += "\n(killed: no answer within " + std::to_string(seconds) + " s)\n";
        return r;
    }

    std::string readFile(const fs::path &p)
    {
        std::ifstream in(p, std::ios::binary);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

    std::string trim(std::string s)
    {
        while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' '))
            s.pop_back();
        return s;
    }

    std::vector<std::string> lines(const std::string &s)
    {
        std::vector<std::string> out;
        std::istringstream in(s);
        std::string l;
        while (std::getline(in, l))
            if (!trim(l).empty())
                out.push_back(trim(l));
        return out;
    }

    std::string quote(const fs::path &p)
    {
        return "'" + p.string() + "'";
    }

    /** The cases of one folder: NAME.yaml without a leading '_', sorted. */
    std::vector<fs::path> casesIn(const fs::path &dir)
    {
        std::vector<fs::path> out;
        for (const auto &entry : fs::directory_iterator(dir))
            if (entry.is_regular_file() && entry.path().extension() == ".yaml" &&
                entry.path().filename().string().rfind("_", 0) != 0)
                out.push_back(entry.path());
        std::sort(out.begin(), out.end());
        return out;
    }

    const fs::path corpusDir = OMPL_SEMANTIC_CORPUS_DIR;
    const fs::path scratchDir = OMPL_SEMANTIC_CORPUS_SCRATCH;

    std::string scene(const std::string &name)
    {
        return std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/scenes/" + name + "/scene.yaml";
    }

    const std::regex kLocation("[^\\s:]+:[0-9]+:[0-9]+: ");

    /** Checks one run against the rules every case shares; \a patterns are searched in its stderr. */
    void expectRejected(const std::string &name, const CliRun &r, const std::vector<std::string> &patterns,
                        bool needLocation)
    {
        SCOPED_TRACE(name);
        EXPECT_EQ(r.status, 2) << "stderr: " << r.output;
        for (const auto &pattern : patterns)
        {
            bool found = false;
            try
            {
                found = std::regex_search(r.output, std::regex(pattern));
            }
            catch (const std::regex_error &e)
            {
                ADD_FAILURE() << "bad regex '" << pattern << "': " << e.what();
            }
            EXPECT_TRUE(found) << "stderr: " << r.output << "regex:  " << pattern;
        }
        for (const char *bad : {"terminate called", "Aborted", "Segmentation", "core dumped", "ompl-semantic: error:",
                                "killed: no answer"})
            EXPECT_EQ(r.output.find(bad), std::string::npos) << r.output;
        if (needLocation)
            EXPECT_TRUE(std::regex_search(r.output, kLocation)) << "no file:line:col in: " << r.output;
    }

    struct Kind
    {
        std::string name;
        /** The CLI arguments for a case file. */
        std::string (*args)(const fs::path &);
        /** Scene loading stops at the first problem: one line, starting with the file's path. */
        bool oneLine;
    };

    std::string checkArgs(const fs::path &f)
    {
        return "check " + quote(f);
    }

    std::string queryArgs(const fs::path &f)
    {
        return "query " + quote(f);
    }

    std::string benchArgs(const fs::path &f)
    {
        const fs::path out = scratchDir / "bench" / f.stem();
        return "bench " + quote(f) + " --quiet --out " + quote(out);
    }

    std::string taskArgs(const fs::path &f)
    {
        return "task " + quote(f);
    }

    const std::vector<Kind> kKinds = {{"scene", checkArgs, true},
                                      {"mesh", checkArgs, true},
                                      {"knowledge", queryArgs, false},
                                      {"campaign", benchArgs, false},
                                      {"task", taskArgs, false}};

    std::map<std::string, int> &counts()
    {
        static std::map<std::string, int> c;
        return c;
    }

    /** The minimum number of cases per kind, so that a misplaced folder cannot make the test pass empty. */
    const std::map<std::string, int> kMinimum = {
        {"scene", 50}, {"mesh", 12}, {"knowledge", 12}, {"campaign", 12}, {"task", 12}, {"datalog-golden", 10}, {"generated", 2}};

    /** A scene with a fixed block and a movable mesh body whose file is \a mesh; \a limits is a `limits:` line. */
    std::string meshScene(const std::string &mesh, const std::string &limits)
    {
        return "name: generated\nworkspace: {min: [-0.2, -0.2, 0.0], max: [0.2, 0.2, 0.3]}\n" + limits +
               "bodies:\n"
               "  - name: block\n    class: Block\n    geometry: {type: box, size: [0.1, 0.1, 0.05]}\n"
               "    pose: {position: [0, 0, 0.025]}\n"
               "  - name: peg\n    class: Peg\n    mobility: movable\n    geometry: {type: mesh, file: " +
               mesh + "}\n    pose: {position: [0.1, 0.1, 0.15]}\n";
    }
}  // namespace

namespace
{
void runCorpusKinds()
{
    fs::create_directories(scratchDir / "bench");
    for (const auto &kind : kKinds)
    {
        const auto cases = casesIn(corpusDir / kind.name);
        for (const auto &c : cases)
        {
            const std::string name = kind.name + "/" + c.stem().string();
            SCOPED_TRACE(name);
            fs::path errFile = c, nolocFile = c;
            errFile.replace_extension(".err");
            nolocFile.replace_extension(".noloc");
            ASSERT_TRUE(fs::exists(errFile)) << "missing " << errFile;
            const auto patterns = lines(readFile(errFile));
            ASSERT_FALSE(patterns.empty()) << errFile;
            const CliRun r = runCli(kind.args(c), "2>&1 >/dev/null");
            ++counts()[kind.name];
            expectRejected(name, r, patterns, !fs::exists(nolocFile));
            if (kind.oneLine)
            {
                EXPECT_EQ(r.output.rfind(c.string(), 0), 0u) << r.output;
                EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
            }
            else
                // Whatever else is printed, the problem is reported in the case's own file (or a helper of it).
                EXPECT_NE(r.output.find(c.parent_path().string() + "/"), std::string::npos) << r.output;
        }
    }
}

/** The golden error cases of the Datalog engine, through the command line: each line of NAME.err (exact text or
    a regex, with paths relative to the cases folder) must be a line of stderr. */
void runDatalogGoldenErrors()
{
    const fs::path dir = OMPL_SEMANTIC_DATALOG_CASES;
    for (const auto &c : casesIn(dir))
    {
        fs::path errFile = c;
        errFile.replace_extension(".err");
        if (!fs::exists(errFile))
            continue;
        const std::string name = "datalog/" + c.stem().string();
        SCOPED_TRACE(name);
        CliRun r = runCli("query --no-shipped " + quote(c), "2>&1 >/dev/null");
        ++counts()["datalog-golden"];
        const std::string prefix = dir.string() + "/";
        for (std::size_t p; (p = r.output.find(prefix)) != std::string::npos;)
            r.output.erase(p, prefix.size());
        const auto got = lines(r.output);
        for (const auto &want : lines(readFile(errFile)))
        {
            bool found = false;
            for (const auto &line : got)
            {
                found = found || line == want;
                try
                {
                    found = found || std::regex_match(line, std::regex(want));
                }
                catch (const std::regex_error &)
                {
                }
            }
            EXPECT_TRUE(found) << "no line matches '" << want << "'; stderr:\n" << r.output;
        }
        expectRejected(name, r, {}, true);
    }
}

/** Meshes over the size limits, generated here rather than kept in the repository. */
void runGeneratedMeshes()
{
    const fs::path dir = scratchDir / "generated";
    fs::create_directories(dir);
    // A sparse file of 300 MiB: over the default byte limit (256 MiB) without taking disk space or time, since
    // the limit is checked before the file is read.
    {
        const fs::path mesh = dir / "huge.stl";
        {
            std::ofstream(mesh, std::ios::binary) << "solid huge\n";
        }
        fs::resize_file(mesh, std::uintmax_t(300) << 20);
        const fs::path s = dir / "huge_bytes.yaml";
        std::ofstream(s) << meshScene("huge.stl", "");
        const CliRun r = runCli("check " + quote(s), "2>&1 >/dev/null", 60);
        ++counts()["generated"];
        expectRejected("generated/huge_bytes", r,
                       {"huge_bytes\\.yaml:[0-9]+:[0-9]+: .*huge\\.stl: mesh file has 314572800 bytes, more than the "
                        "limit of 268435456 \\(raise it with the scene key 'limits: \\{mesh_bytes: N\\}'\\)"},
                       true);
        fs::remove(mesh);
    }
    // A tessellated grid of 2 x 40 x 40 triangles against a lowered triangle limit; the same file passes the
    // default limit, so the limit (not the mesh) is what is refused.
    {
        const fs::path mesh = dir / "grid.obj";
        {
            std::ofstream out(mesh);
            const int n = 40;
            for (int i = 0; i <= n; ++i)
                for (int j = 0; j <= n; ++j)
                    out << "v " << 0.001 * i << " " << 0.001 * j << " 0\n";
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j)
                {
                    const int a = i * (n + 1) + j + 1, b = a + 1, c = a + n + 1, d = c + 1;
                    out << "f " << a << " " << b << " " << d << "\nf " << a << " " << d << " " << c << "\n";
                }
        }
        const fs::path over = dir / "grid_over.yaml";
        std::ofstream(over) << meshScene("grid.obj", "limits: {mesh_triangles: 3199}\n");
        CliRun r = runCli("check " + quote(over), "2>&1 >/dev/null", 60);
        ++counts()["generated"];
        expectRejected("generated/grid_over", r,
                       {"grid_over\\.yaml:[0-9]+:[0-9]+: .*grid\\.obj: mesh has more triangles than the limit of 3199 "
                        "\\(raise it with the scene key 'limits: \\{mesh_triangles: N\\}'\\)"},
                       true);
        const fs::path at = dir / "grid_at.yaml";
        std::ofstream(at) << meshScene("grid.obj", "limits: {mesh_triangles: 3200}\n");
        r = runCli("check " + quote(at), "2>&1 >/dev/null", 120);
        EXPECT_EQ(r.status, 0) << r.output;
    }
}

}  // namespace

/** One test for the whole corpus, so that it can print the counts per kind and in total. */
TEST(Corpus, EveryBadInputIsRejectedWithItsLocation)
{
    runCorpusKinds();
    runDatalogGoldenErrors();
    runGeneratedMeshes();
    int total = 0;
    std::cout << "corpus cases run:";
    for (const auto &[kind, n] : counts())
    {
        std::cout << " " << kind << " " << n << ",";
        total += n;
    }
    std::cout << " total " << total << "\n";
    for (const auto &[kind, minimum] : kMinimum)
        EXPECT_GE(counts()[kind], minimum) << kind;
    EXPECT_GE(total, 80);
}

// The experiment cases are bad input for `plan` as much as for `query`: same exit status, a location.
TEST(Corpus, ExperimentCasesAreBadInputForPlan)
{
    int n = 0;
    for (const auto &e : fs::directory_iterator(corpusDir / "knowledge"))
    {
        const std::string name = e.path().filename().string();
        if (name.rfind("exp_", 0) != 0 || e.path().extension() != ".yaml")
            continue;
        SCOPED_TRACE(name);
        ++n;
        const CliRun r = runCli("plan " + quote(e.path()) + " --time 1", "2>&1 >/dev/null");
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_TRUE(std::regex_search(r.output, std::regex("\\.yaml:[0-9]+:[0-9]+: "))) << r.output;
        EXPECT_EQ(r.output.find("ompl-semantic: error:"), std::string::npos) << r.output;
    }
    std::cout << "plan ran " << n << " experiment cases\n";
    EXPECT_GE(n, 10);
}

TEST(Corpus, MissingSceneFileAndDirectory)
{
    CliRun r = runCli("check /nonexistent/dir/scene.yaml", "2>&1 >/dev/null");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("/nonexistent/dir/scene.yaml"), std::string::npos) << r.output;
    r = runCli("check " + quote(corpusDir / "mesh" / "data"), "2>&1 >/dev/null");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("directory"), std::string::npos) << r.output;
}

// A rule that never terminates ends with the default budget (issue #13: it once ran 3 min and grew to 20.5 GB):
// a located error, exit 2, and the peak resident memory of the CLI below about 1 GB. Not a timing test: the
// 120 s kill only catches a hang.
TEST(Corpus, RunawayRuleEndsWithinTheDefaultBudget)
{
    const std::string command = "timeout -s KILL 120 '" + std::string(OMPL_SEMANTIC_CLI) + "' query --no-shipped " +
                                quote(corpusDir / "knowledge" / "runaway_default.yaml") + " >/dev/null 2>&1";
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0)
    {
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char *>(nullptr));
        _exit(127);
    }
    int status = 0;
    struct rusage usage = {};
    ASSERT_EQ(wait4(pid, &status, 0, &usage), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 2) << "137 means killed after 120 s: the budget did not stop the rule";
    EXPECT_LT(usage.ru_maxrss, 1200L * 1024) << "peak resident set size (KiB) of the CLI";
}

class ShippedScene : public ::testing::TestWithParam<std::pair<std::string, std::pair<int, int>>>
{
};

TEST_P(ShippedScene, CheckSucceeds)
{
    const CliRun r = runCli("check '" + scene(GetParam().first) + "'", "2>&1");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("borders (" + std::to_string(GetParam().second.second) + ")"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("not watertight"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("DOES NOT FIT"), std::string::npos) << r.output;
}

TEST_P(ShippedScene, JsonOutput)
{
    const CliRun r = runCli("check --json '" + scene(GetParam().first) + "'", "2>/dev/null");
    ASSERT_EQ(r.status, 0);
    nlohmann::json j;
    ASSERT_NO_THROW(j = nlohmann::json::parse(r.output)) << r.output;
    ASSERT_TRUE(j.is_object());
    for (const char *key : {"bodies", "places", "borders"})
    {
        SCOPED_TRACE(key);
        ASSERT_TRUE(j.contains(key));
        ASSERT_TRUE(j[key].is_array());
        for (const auto &item : j[key])
        {
            ASSERT_TRUE(item.is_object());
            ASSERT_TRUE(item.contains("name"));
            EXPECT_TRUE(item["name"].is_string());
        }
    }
    ASSERT_TRUE(j.contains("min_clearance"));
    EXPECT_TRUE(j["min_clearance"].is_number()) << j["min_clearance"];
    EXPECT_GT(j["min_clearance"].get<double>(), 0.0);
    EXPECT_EQ(j["places"].size(), static_cast<std::size_t>(GetParam().second.first));
    EXPECT_EQ(j["borders"].size(), static_cast<std::size_t>(GetParam().second.second));
    for (const auto &b : j["bodies"])
        EXPECT_TRUE(b["watertight"].get<bool>()) << b["name"];
    for (const auto &p : j["places"])
        EXPECT_GT(p["cells"].get<int>(), 0) << p["name"];
    // Every movable body has a matching hole; the relative clearances are 1 to 3 % of the body's width.
    ASSERT_TRUE(j["clearances"].is_array());
    EXPECT_EQ(j["clearances"].size(), static_cast<std::size_t>(GetParam().second.first - 1));
    for (const auto &c : j["clearances"])
    {
        SCOPED_TRACE(c.dump());
        const double rel = c["relative"].get<double>();
        EXPECT_GE(rel, 0.01);
        EXPECT_LE(rel, 0.03);
        EXPECT_TRUE(c["fits"].get<bool>());
        EXPECT_GE(c["section"].get<double>(), j["min_clearance"].get<double>() - 1e-12);
    }
    EXPECT_NEAR(j["motion_resolution"].get<double>(), j["min_clearance"].get<double>() / 2, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene,
                         ::testing::Values(std::make_pair(std::string("pen_penbox"), std::make_pair(2, 1)),
                                           std::make_pair(std::string("shape_sorter"), std::make_pair(5, 4))),
                         [](const auto &info) { return info.param.first; });
