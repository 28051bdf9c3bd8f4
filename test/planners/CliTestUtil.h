#pragma once
// The command-line tool as the planner tests run it (targets that define OMPL_SEMANTIC_CLI).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace ompl_semantic_test
{
    /** Runs `ompl-semantic ARGS` (standard error discarded, or sent to \a stderrTo, e.g. "&1" to read it too); its
        standard output, and its exit status in \a status. */
    inline std::string runCli(const std::string &args, int &status, const std::string &stderrTo = "/dev/null")
    {
        const std::string cmd = std::string(OMPL_SEMANTIC_CLI) + " " + args + " 2>" + stderrTo;
        FILE *p = popen(cmd.c_str(), "r");
        std::string out;
        std::array<char, 4096> buf{};
        while (p && fgets(buf.data(), buf.size(), p))
            out += buf.data();
        status = p ? WEXITSTATUS(pclose(p)) : -1;
        return out;
    }
}  // namespace ompl_semantic_test
