#pragma once
// Internal to the campaign rooms (src/experiments): one finished run on disk, DIR/runs/ACTION/PLANNER/RUN.json.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <ompl/tools/benchmark/Benchmark.h>

namespace ompl_semantic
{
    struct PathRevalidation;
}

namespace ompl_semantic::campaign
{
    using json = nlohmann::json;

    /** \brief A JSON file of a campaign directory. \throws InputError at the file, line and column where it stops
        being JSON. */
    json readJson(const std::filesystem::path &file);

    /** \brief The record of one run. \throws InputError naming the file and what is wrong if it is not JSON or not
        a run record: an object with a string 'logged_name', 'properties' and 'common' of strings, and every other
        key the report reads of its type. */
    json readRunRecord(const std::filesystem::path &file);

    /** \brief Where the record of one run lives. */
    std::filesystem::path recordPath(const std::filesystem::path &dir, const std::string &action,
                                     const std::string &planner, unsigned run);

    /** \brief The finished runs in \a dir (every record file under runs/). */
    std::size_t countRecords(const std::filesystem::path &dir);

    /** \brief What identifies one run of a campaign and its limit. */
    struct RunKey
    {
        std::string action, planner;
        unsigned run = 0;
        std::uint32_t seed = 0;
        double timeLimit = 0.0;
    };

    /** \brief The record of one run: Benchmark's run properties (with the campaign's own), its planner's common
        properties, the machine, the re-validation of a solved path (\a revalidation null when none was found) and
        that path as a matrix of reals (\a path empty when none). */
    json makeRunRecord(const RunKey &key, const ompl::tools::Benchmark::CompleteExperiment &data,
                       const ompl::tools::Benchmark::RunProperties &properties, double wall,
                       const PathRevalidation *revalidation, const std::string &path);

    /** \brief Writes a record where recordPath says, atomically. */
    void writeRunRecord(const std::filesystem::path &dir, const RunKey &key, const json &record);

    /** \brief The recorded runs of one planner on one action, of the \a runs a complete campaign has, in run
        order; the missing ones are left out. */
    std::vector<json> readPlannerRuns(const std::filesystem::path &dir, const std::string &action,
                                      const std::string &planner, unsigned runs);
} // namespace ompl_semantic::campaign
