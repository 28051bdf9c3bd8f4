#include "RunRecord.h"

#include <algorithm>

#include "ompl_semantic/experiments/AtomicFile.h"
#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

namespace ompl_semantic::campaign
{
    namespace fs = std::filesystem;

    namespace
    {
        /** The 1-based line and column of the \a byte -th character (1-based) of \a text. */
        FileLocation locate(const fs::path &file, const std::string &text, std::size_t byte)
        {
            FileLocation at{file.string(), 1, 1};
            for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i)
            {
                if (text[i] == '\n')
                {
                    ++at.line;
                    at.column = 1;
                }
                else
                    ++at.column;
            }
            return at;
        }

        /** What a key of a run record must hold; "" if \a value is that. */
        std::string wrongType(const json &value, const std::string &type)
        {
            if (type == "string" && value.is_string())
                return {};
            if (type == "number" && value.is_number())
                return {};
            if (type == "count" && value.is_number_unsigned())
                return {};
            if (type == "boolean" && value.is_boolean())
                return {};
            if (type == "properties" && value.is_object() &&
                std::all_of(value.begin(), value.end(), [](const json &v) { return v.is_string(); }))
                return {};
            return type == "properties" ? "an object of strings" : type == "count" ? "a whole number >= 0" : "a " + type;
        }

        /** Throws, at the file's start, unless \a record has every key the report reads, each of its type. */
        void checkRunRecord(const json &record, const fs::path &file)
        {
            const std::string remedy = " (delete the file and run `bench --resume` again to redo that run)";
            if (!record.is_object())
                throw InputError({file.string(), 1, 1}, "not a campaign record: a record is a JSON object, this is " +
                                                            std::string(record.type_name()) + remedy);
            static const std::vector<std::pair<std::string, std::string>> required = {
                {"logged_name", "string"}, {"properties", "properties"}, {"common", "properties"}};
            static const std::vector<std::pair<std::string, std::string>> optional = {
                {"action", "string"}, {"planner", "string"}, {"run", "count"},          {"seed", "count"},
                {"time_limit", "number"}, {"wall", "number"}, {"host", "string"},       {"cpu", "string"},
                {"setup", "string"},     {"path", "string"},  {"revalidated", "boolean"}, {"revalidation_problem", "string"}};
            for (const auto &[key, type] : required)
                if (!record.contains(key))
                    throw InputError({file.string(), 1, 1}, "not a campaign record: it has no '" + key + "'" + remedy);
            for (const auto &list : {required, optional})
                for (const auto &[key, type] : list)
                    if (record.contains(key))
                        if (const std::string want = wrongType(record.at(key), type); !want.empty())
                            throw InputError({file.string(), 1, 1}, "not a campaign record: '" + key + "' must be " +
                                                                        want + remedy);
        }
    }  // namespace

    json readJson(const fs::path &file)
    {
        const std::string text = readText(file);
        try
        {
            return json::parse(text);
        }
        catch (const json::parse_error &e)
        {
            throw InputError(locate(file, text, e.byte), std::string("not valid JSON: ") + e.what());
        }
    }

    json readRunRecord(const fs::path &file)
    {
        json record = readJson(file);
        checkRunRecord(record, file);
        return record;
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
                records.push_back(readRunRecord(file));
        }
        return records;
    }
} // namespace ompl_semantic::campaign
