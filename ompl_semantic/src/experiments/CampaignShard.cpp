#include "CampaignShard.h"

#include <algorithm>

#include "RunRecord.h"
#include "ompl_semantic/environment/InputError.h"

namespace ompl_semantic::campaign
{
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
                    if (std::filesystem::exists(recordPath(out, exp.actions[a].id, campaign.planners[p].name, r)))
                        ++outcome.skipped;
                    else
                        todo.push_back({a, p, r});
                }
        std::stable_sort(todo.begin(), todo.end(), [](const RunUnit &x, const RunUnit &y) { return x.run < y.run; });
        return todo;
    }
} // namespace ompl_semantic::campaign
