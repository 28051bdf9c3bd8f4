// Golden tests: every cases/NAME.yaml is loaded and evaluated. Its queries' answers must equal
// NAME.expected; the diagnostics must match NAME.err (each line exact text or a regex, after the
// cases directory prefix is removed from paths); NAME.why holds a ground atom on its first line
// and the expected why() text after it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "ompl_semantic/ontology_rules/KnowledgeBase.h"

namespace fs = std::filesystem;
using namespace ompl_semantic::datalog;

namespace
{
    // next to this file (OMPL_SEMANTIC_TEST_DIR is the directory of the calling CMakeLists, which
    // differs between build setups)
    const std::string casesDir = (fs::path(__FILE__).parent_path() / "cases").lexically_normal().string();

    std::vector<std::string> caseNames()
    {
        std::vector<std::string> names;
        for (const auto &e : fs::directory_iterator(casesDir))
            if (e.path().extension() == ".yaml" && e.path().stem().string().rfind("_", 0) != 0)
                names.push_back(e.path().stem().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    std::string readFile(const fs::path &p)
    {
        std::ifstream in(p);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }

    std::vector<std::string> lines(const std::string &s)
    {
        std::vector<std::string> out;
        std::istringstream in(s);
        std::string l;
        while (std::getline(in, l))
            if (!l.empty())
                out.push_back(l);
        return out;
    }

    /** Paths relative to the cases directory, or to the source tree for the shipped knowledge. */
    std::string relative(std::string s)
    {
        const std::string root = (fs::path(casesDir) / ".." / ".." / "..").lexically_normal().string();
        for (const std::string &prefix : {casesDir + "/", root + (root.back() == '/' ? "" : "/"),
                                          std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/"})
            for (std::size_t p; (p = s.find(prefix)) != std::string::npos;)
                s.erase(p, prefix.size());
        return s;
    }

    /** "query: TEXT" then one line per answer "?x = v, ?y = w" (or "true"). */
    std::string answers(const KnowledgeBase &kb)
    {
        std::string out;
        for (const auto &q : kb.queries())
        {
            out += "query: " + q.text + "\n";
            for (const auto &a : kb.query(q.text))
            {
                std::string line;
                for (const auto &b : a)
                    line += (line.empty() ? "" : ", ") + ("?" + b.first) + " = " + b.second.str();
                out += (line.empty() ? "true" : line) + "\n";
            }
        }
        return out;
    }
}  // namespace

class GoldenCase : public ::testing::TestWithParam<std::string>
{
};

TEST_P(GoldenCase, Matches)
{
    const std::string name = GetParam();
    const fs::path base = fs::path(casesDir) / name;
    KnowledgeBase kb;
    kb.loadFile(base.string() + ".yaml");
    std::vector<std::string> diags;
    try
    {
        kb.evaluate();
    }
    catch (const DatalogError &)
    {
        // the diagnostic is also in kb.diagnostics()
    }
    for (const auto &d : kb.diagnostics())
        diags.push_back(relative(d.str()));
    std::string all;
    for (const auto &d : diags)
        all += "  " + d + "\n";

    if (fs::exists(base.string() + ".err"))
    {
        EXPECT_TRUE(kb.hasErrors()) << "expected errors, got:\n" << all;
        for (const auto &want : lines(readFile(base.string() + ".err")))
        {
            bool found = false;
            for (const auto &d : diags)
            {
                if (d == want)
                    found = true;
                else
                    try
                    {
                        found = found || std::regex_match(d, std::regex(want));
                    }
                    catch (const std::regex_error &)
                    {
                    }
            }
            EXPECT_TRUE(found) << "no diagnostic matches '" << want << "'; diagnostics:\n" << all;
        }
        std::size_t nExpected = lines(readFile(base.string() + ".err")).size();
        EXPECT_EQ(diags.size(), nExpected) << "diagnostics:\n" << all;
    }
    else
        EXPECT_FALSE(kb.hasErrors()) << all;

    // OMPL_SEMANTIC_UPDATE_GOLDEN=1 rewrites the .expected and .why files from the current output
    const bool update = std::getenv("OMPL_SEMANTIC_UPDATE_GOLDEN") != nullptr;
    if (update && kb.evaluated() && !kb.queries().empty())
        std::ofstream(base.string() + ".expected") << answers(kb);
    if (update && fs::exists(base.string() + ".why"))
    {
        std::string text = readFile(base.string() + ".why");
        std::string atom = text.substr(0, text.find('\n'));
        std::ofstream(base.string() + ".why") << atom << "\n" << relative(kb.why(atom));
    }
    if (fs::exists(base.string() + ".expected"))
    {
        ASSERT_TRUE(kb.evaluated()) << all;
        EXPECT_EQ(answers(kb), readFile(base.string() + ".expected"));
    }
    if (fs::exists(base.string() + ".why"))
    {
        std::string text = readFile(base.string() + ".why");
        std::size_t nl = text.find('\n');
        std::string atom = text.substr(0, nl);
        EXPECT_EQ(relative(kb.why(atom)), text.substr(nl + 1));
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenCase, ::testing::ValuesIn(caseNames()),
                         [](const ::testing::TestParamInfo<std::string> &i) { return i.param; });
