#pragma once
// Internal to the campaign rooms (src/experiments): DIR/results.db, by OMPL's own ompl_benchmark_statistics.

#include <filesystem>
#include <string>
#include <vector>

namespace ompl_semantic::campaign
{
    /** \brief \a s quoted for a POSIX shell. */
    std::string shellQuoted(const std::string &s);

    /** \brief Builds \a dir/results.db from the .log files \a logs with ompl_benchmark_statistics (so that Planner
        Arena opens it unchanged), under a temporary name, then renamed; its output goes to statistics.txt.
        Returns false if it failed. */
    bool writeDatabase(const std::filesystem::path &dir, const std::vector<std::string> &logs);
} // namespace ompl_semantic::campaign
