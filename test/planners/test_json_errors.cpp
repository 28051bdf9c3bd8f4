// Bad input with --json (issue 25): every command that prints JSON prints, for bad input, one JSON error object on
// stdout ({"error": {file, line, column, message, code}}) as well as the located message on stderr; without --json,
// nothing on stdout.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestUtil.h"

using ompl_semantic_test::runCli;

namespace
{
    std::string corpus(const std::string &relative)
    {
        return std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/test/corpus/" + relative;
    }

    void expectJsonError(const std::string &args, int line, int column, const std::string &problem)
    {
        SCOPED_TRACE(args);
        int status = -1;
        const std::string out = runCli(args + " --json", status);
        EXPECT_EQ(status, 2);
        const nlohmann::json j = nlohmann::json::parse(out, nullptr, false);
        ASSERT_FALSE(j.is_discarded()) << "stdout is not JSON: " << out;
        ASSERT_TRUE(j.contains("error")) << out;
        const auto &e = j["error"];
        EXPECT_EQ(e.value("code", 0), 2);
        EXPECT_EQ(e.value("line", 0), line);
        EXPECT_EQ(e.value("column", 0), column);
        EXPECT_NE(e.value("file", std::string()).find("corpus"), std::string::npos) << out;
        EXPECT_NE(e.value("message", std::string()).find(problem), std::string::npos) << out;
        const std::string plain = runCli(args, status);
        EXPECT_EQ(status, 2);
        EXPECT_EQ(plain, "") << "without --json the error is on stderr only";
    }
}  // namespace

TEST(JsonErrors, CheckPlanQueryAndTaskPrintALocatedErrorObject)
{
    const std::string scene = corpus("scene/bad_block_size_astronomical.yaml");
    expectJsonError("check " + scene, 11, 19, "'size' reaches 5.5e+127 m");
    const std::string task = corpus("task/on_shaft_not_extract.yaml");
    expectJsonError("task " + task, 5, 5, "gear is in a hole or on a shaft");
    expectJsonError("plan " + corpus("task/unknown_identity.yaml"), 4, 26, "unknown identity");
    expectJsonError("query " + corpus("task/unknown_identity.yaml"), 4, 26, "unknown identity");
}
