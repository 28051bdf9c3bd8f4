#include "RunRecord.h"

#include "ompl_semantic/experiments/AtomicFile.h"
#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

namespace ompl_semantic::campaign
{
    namespace fs = std::filesystem;

    json readJson(const fs::path &file)
    {
        try
        {
            return json::parse(readText(file));
        }
        catch (const json::exception &e)
        {
            throw InputError({file.string()}, std::string("not a valid campaign record: ") + e.what());
        }
    }

    fs::path recordPath(const fs::path &dir, const std::string &action, const std::string &planner, unsigned run)
    {
        return dir / "runs" / action / planner / (std::to_string(run) + ".json");
    }

    std::size_t countRecords(const fs::path &dir)
    {
        std::size_t n = 0;
        if (fs::is_directory(dir / "runs"))
            for (const auto &e : fs::recursive_directory_iterator(dir / "runs"))
                n += e.is_regular_file() && e.path().extension() == ".json" ? 1 : 0;
        return n;
    }

    json makeRunRecord(const RunKey &key, const ompl::tools::Benchmark::CompleteExperiment &data,
                       const ompl::tools::Benchmark::RunProperties &properties, double wall,
                       const PathRevalidation *revalidation, const std::string &path)
    {
        json rec = {{"action", key.action}, {"planner", key.planner},   {"logged_name", data.planners.at(0).name},
                    {"run", key.run},       {"seed", key.seed},         {"time_limit", key.timeLimit},
                    {"wall", wall},         {"properties", properties}, {"common", data.planners.at(0).common},
                    {"host", data.host},    {"cpu", data.cpuInfo},      {"setup", data.setupInfo}};
        if (revalidation)
        {
            rec["revalidated"] = revalidation->valid;
            if (!revalidation->valid)
                rec["revalidation_problem"] = revalidation->problem;
        }
        if (!path.empty())
            rec["path"] = path;
        return rec;
    }

    void writeRunRecord(const fs::path &dir, const RunKey &key, const json &record)
    {
        const fs::path file = recordPath(dir, key.action, key.planner, key.run);
        fs::create_directories(file.parent_path());
        writeAtomically(file, record.dump() + "\n");
    }

    std::vector<json> readPlannerRuns(const fs::path &dir, const std::string &action, const std::string &planner,
                                      unsigned runs)
    {
        std::vector<json> records;
        for (unsigned r = 0; r < runs; ++r)
        {
            const fs::path file = recordPath(dir, action, planner, r);
            if (fs::exists(file))
                records.push_back(readJson(file));
        }
        return records;
    }
} // namespace ompl_semantic::campaign
