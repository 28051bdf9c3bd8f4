#include "CampaignDirectory.h"

#include "ompl_semantic/experiments/AtomicFile.h"
#include "ompl_semantic/environment/InputError.h"

namespace ompl_semantic::campaign
{
    namespace fs = std::filesystem;

    json fingerprint(const Campaign &c, unsigned runs, double time)
    {
        json j;
        j["format"] = "ompl_semantic campaign 1";
        j["campaign_file"] = fs::absolute(c.experiment.file).lexically_normal().string();
        j["scene"] = fs::absolute(c.experiment.scenePath).lexically_normal().string();
        j["scene_as_named"] = c.sceneAsNamed;
        j["knowledge"] = json::array();
        for (const auto &k : c.experiment.knowledge)
            j["knowledge"].push_back(fs::absolute(k).lexically_normal().string());
        j["runs"] = runs;
        j["time"] = time;
        j["memory"] = c.memory;
        j["seed"] = c.seed;
        j["actions"] = json::array();
        for (const auto &a : c.experiment.actions)
            j["actions"].push_back(
                {{"id", a.id}, {"identity", a.identity}, {"object", a.object}, {"reference", a.reference}});
        j["planners"] = json::array();
        for (const auto &p : c.planners)
            j["planners"].push_back({{"name", p.name},
                                     {"strategy", p.strategy},
                                     {"planner", p.planner},
                                     {"valid_state_sampler", p.validStateSampler},
                                     {"params", p.params}});
        return j;
    }

    std::string differences(const json &a, const json &b)
    {
        std::string diff;
        for (const char *key : {"format", "runs", "time", "memory", "seed", "actions", "planners"})
            if (!a.contains(key) || !b.contains(key) || a[key] != b[key])
            {
                std::string what = key;
                if ((key == std::string("runs") || key == std::string("time")) && a.contains(key) && b.contains(key))
                    what += " (" + a[key].dump() + " there, " + b[key].dump() + " here)";
                diff += (diff.empty() ? "" : ", ") + what;
            }
        return diff;
    }

    void claimForRuns(const fs::path &out, const json &fp, bool resume)
    {
        fs::create_directories(out / "runs");
        const fs::path meta = out / "campaign.json";
        const std::size_t existing = countRecords(out);
        if (fs::exists(meta))
        {
            const std::string diff = differences(readJson(meta), fp);
            if (!diff.empty())
                throw InputError({meta.string()}, "holds runs of another campaign (it differs in " + diff +
                                                      "); choose another --out, or run it with the same options");
        }
        if (existing > 0 && !resume)
            throw InputError({out.string()},
                             "already holds " + std::to_string(existing) +
                                 " finished runs; pass --resume to complete that campaign, or choose another --out");
        writeAtomically(meta, fp.dump(2) + "\n");
    }

    std::string sceneAsNamed(const json &fp)
    {
        if (fp.contains("scene_as_named") && fp.at("scene_as_named").is_string())
            return fp.at("scene_as_named").get<std::string>();
        const fs::path scene = fp.at("scene").get<std::string>();
        const fs::path file = fp.at("campaign_file").get<std::string>();
        const fs::path relative = scene.lexically_relative(file.parent_path());
        return relative.empty() ? scene.filename().string() : relative.string();
    }
} // namespace ompl_semantic::campaign
