#include "CampaignShard.h"

#include <algorithm>

#include <ompl/util/Console.h>

#include "RunRecord.h"
#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/experiments/CampaignRunner.h"

namespace ompl_semantic::campaign
{
    namespace
    {
        /** What \a record, a valid run record, says differently from the unit \a key; empty if nothing. */
        std::string mismatch(const json &record, const RunKey &key)
        {
            std::string d;
            const auto differs = [&](const char *field, const std::string &got, const std::string &want) {
                if (got != want)
                    d += (d.empty() ? "" : ", ") + std::string(field) + " " + got + ", not " + want;
            };
            differs("action", record.at("action").get<std::string>(), key.action);
            differs("planner", record.at("planner").get<std::string>(), key.planner);
            differs("run", std::to_string(record.at("run").get<long long>()), std::to_string(key.run));
            differs("seed", std::to_string(record.at("seed").get<long long>()), std::to_string(key.seed));
            return d;
        }

        /** True if the unit's run is recorded in \a out by this campaign; see unitsToRun. */
        bool recorded(const std::filesystem::path &out, const RunKey &key)
        {
            const std::filesystem::path file = recordPath(out, key.action, key.planner, key.run);
            if (!std::filesystem::exists(file))
                return false;
            const std::string differs = mismatch(readRunRecord(file), key);
            if (differs.empty())
                return true;
            OMPL_WARN("%s: a record of another run (%s): the run is made again and replaces it", file.c_str(),
                      differs.c_str());
            return false;
        }
    }  // namespace

    void checkSelection(const Campaign &campaign, const BenchOptions &options)
    {
        const Experiment &exp = campaign.experiment;
        for (const auto &name : options.only)
            if (std::none_of(campaign.planners.begin(), campaign.planners.end(),
                             [&](const CampaignPlanner &p) { return p.name == name; }))
            {
                std::string known;
                for (const auto &p : campaign.planners)
                    known += (known.empty() ? "" : ", ") + p.name;
                throw InputError({exp.file},
                                 "--only names '" + name + "', which is not a planner of the campaign (" + known + ")");
            }
        if (options.shardCount == 0 || options.shardIndex == 0 || options.shardIndex > options.shardCount)
            throw InputError({exp.file}, "--shard I/N needs 1 <= I <= N");
    }

    std::vector<RunUnit> unitsToRun(const Campaign &campaign, const BenchOptions &options, unsigned runs,
                                    const std::filesystem::path &out, CampaignOutcome &outcome)
    {
        const Experiment &exp = campaign.experiment;
        std::vector<RunUnit> todo;
        for (std::size_t a = 0; a < exp.actions.size(); ++a)
            for (std::size_t p = 0; p < campaign.planners.size(); ++p)
                for (unsigned r = 0; r < runs; ++r)
                {
                    const std::size_t index = (a * campaign.planners.size() + p) * runs + r;
                    if (index % options.shardCount != options.shardIndex - 1)
                        continue;
                    if (!options.only.empty() && std::find(options.only.begin(), options.only.end(),
                                                           campaign.planners[p].name) == options.only.end())
                        continue;
                    ++outcome.selected;
                    const std::string &action = exp.actions[a].id, &planner = campaign.planners[p].name;
                    if (recorded(out, {action, planner, r, runSeed(campaign.seed, action, planner, r), 0.0}))
                        ++outcome.skipped;
                    else
                        todo.push_back({a, p, r});
                }
        std::stable_sort(todo.begin(), todo.end(), [](const RunUnit &x, const RunUnit &y) { return x.run < y.run; });
        return todo;
    }
} // namespace ompl_semantic::campaign
