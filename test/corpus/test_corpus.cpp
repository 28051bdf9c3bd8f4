// Runs `ompl-semantic check` on every bad scene of the corpus and on the shipped scenes.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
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
        int status = -1;  ///< exit status, or 128 + signal
        std::string output;
    };

    /** Runs the CLI with \a args; returns its exit status and its output (stdout and/or stderr per \a redirect). */
    CliRun runCli(const std::string &args, const std::string &redirect)
    {
        const std::string command = std::string("'") + OMPL_SEMANTIC_CLI + "' " + args + " " + redirect;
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
        return r;
    }

    std::string readFile(const fs::path &p)
    {
        std::ifstream in(p);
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

    std::vector<fs::path> corpusCases()
    {
        std::vector<fs::path> out;
        for (const auto &entry : fs::directory_iterator(OMPL_SEMANTIC_CORPUS_DIR))
            if (entry.is_regular_file() && entry.path().extension() == ".yaml")
                out.push_back(entry.path());
        std::sort(out.begin(), out.end());
        return out;
    }

    std::string scene(const std::string &name)
    {
        return std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/scenes/" + name + "/scene.yaml";
    }
}  // namespace

TEST(Corpus, EveryBadSceneIsRejectedWithItsLocation)
{
    const auto cases = corpusCases();
    ASSERT_GE(cases.size(), 30u);
    int ran = 0, skipped = 0;
    for (const auto &c : cases)
    {
        const std::string name = c.stem().string();
        SCOPED_TRACE(name);
        fs::path errFile = c, bugFile = c;
        errFile.replace_extension(".err");
        bugFile.replace_extension(".bug");
        ASSERT_TRUE(fs::exists(errFile)) << "missing " << errFile;
        if (fs::exists(bugFile))
        {
            std::cout << "[ SKIP     ] " << name << ": " << trim(readFile(bugFile)) << "\n";
            ++skipped;
            continue;
        }
        const std::string pattern = trim(readFile(errFile));
        ASSERT_FALSE(pattern.empty());
        const CliRun r = runCli("check '" + c.string() + "'", "2>&1 >/dev/null");
        ++ran;
        EXPECT_EQ(r.status, 2) << r.output;
        EXPECT_TRUE(std::regex_search(r.output, std::regex(pattern))) << "stderr: " << r.output << "regex:  " << pattern;
        for (const char *bad : {"terminate", "Aborted", "Segmentation", "core dumped"})
            EXPECT_EQ(r.output.find(bad), std::string::npos) << r.output;
        // One line, starting with the file's path.
        EXPECT_EQ(r.output.rfind(c.string(), 0), 0u) << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    }
    std::cout << "corpus: " << ran << " cases ran, " << skipped << " skipped (known bugs), " << cases.size()
              << " in all\n";
    EXPECT_GE(ran, 30);
}

TEST(Corpus, MissingSceneFileAndDirectory)
{
    CliRun r = runCli("check /nonexistent/dir/scene.yaml", "2>&1 >/dev/null");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("/nonexistent/dir/scene.yaml"), std::string::npos) << r.output;
    r = runCli(std::string("check '") + OMPL_SEMANTIC_CORPUS_DIR + "/data'", "2>&1 >/dev/null");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("directory"), std::string::npos) << r.output;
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
