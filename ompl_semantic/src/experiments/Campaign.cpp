#include "ompl_semantic/experiments/Campaign.h"

#include <stdexcept>

#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/environment/YamlReader.h"
#include "ompl_semantic/planners/PlannerRegistry.h"
#include "ompl_semantic/query/QueryConstructor.h"

namespace ompl_semantic
{
    namespace
    {
        const std::vector<std::string> kStrategies = {"G", "GT", "GTS", "GO", "GTO"};

        /** The stock planner an entry names, checked against OMPL's planners. \throws InputError at the name. */
        std::string readPlannerName(const std::string &path, MapReader &pr)
        {
            YAML::Node n = pr.required("planner");
            const std::string name = toName(path, n, "'planner'");
            if (!plannerRegistry().count(name))
            {
                try
                {
                    allocatePlanner(name, nullptr);
                }
                catch (const std::invalid_argument &e)
                {
                    throw InputError(locationOf(path, n), e.what());
                }
            }
            return name;
        }

        /** The entry's 'params' block: scalars, each with its location for the errors of makeCampaignPlanner. */
        void readParams(const std::string &path, MapReader &pr, CampaignPlanner &p)
        {
            MapReader pp(path, pr.required("params"), "planner '" + p.name + "': params");
            for (const auto &kv : pr.required("params"))
            {
                const std::string key = kv.first.Scalar();
                if (!kv.second.IsScalar())
                    pp.fail(kv.second, "parameter '" + key + "' must be a scalar");
                p.params[key] = kv.second.Scalar();
                p.paramLocations[key] = locationOf(path, kv.first);
                pp.optional(key);
            }
            pp.finish();
        }

        /** The i-th entry of 'planners'; its name must differ from the \a earlier ones'. */
        CampaignPlanner readPlanner(const std::string &path, const YAML::Node &node, std::size_t i,
                                    const std::vector<CampaignPlanner> &earlier)
        {
            MapReader pr(path, node, "planner " + std::to_string(i + 1));
            CampaignPlanner p;
            p.where = pr.location();
            if (pr.has("strategy"))
                p.strategy = pr.oneOf("strategy", kStrategies, "");
            if (pr.has("planner"))
                p.planner = readPlannerName(path, pr);
            if (p.strategy.empty() && p.planner.empty())
                pr.fail(pr.node(),
                        "a planner entry needs 'strategy' (G, GT, GTS, GO, GTO) or 'planner' (a stock OMPL planner)");
            p.name = pr.name("name", p.strategy.empty() ? p.planner : p.strategy);
            for (const auto &other : earlier)
                if (other.name == p.name)
                    pr.fail(pr.node(), "two planners are named '" + p.name + "'; give each variant its own 'name'");
            if (pr.has("valid_state_sampler"))
                p.validStateSampler =
                    pr.oneOf("valid_state_sampler", {"uniform", "gaussian", "obstacle_based", "bridge_test"}, "");
            if (pr.has("params"))
                readParams(path, pr, p);
            pr.finish();
            return p;
        }
    } // namespace

    Campaign loadCampaign(const std::string &path)
    {
        Campaign c;
        c.experiment = loadExperiment(path);
        const YAML::Node root = loadYamlFile(path);
        MapReader top(path, root, "campaign file");
        c.sceneAsNamed = root["scene"].Scalar(); // loadExperiment checked that it is a name of an existing file
        MapReader r(path, top.required("campaign"), "campaign");
        c.runs = static_cast<unsigned>(r.integer("runs", 10, 1, 100000));
        c.time = r.positive("time", 60.0);
        c.memory = r.positive("memory", 4096.0);
        c.seed = static_cast<std::uint32_t>(r.integer("seed", 1, 0, 2147483647));
        c.wholeTask = r.oneOf("unit", {"action", "task"}, "action") == "task";
        const YAML::Node ps = r.required("planners");
        if (!ps.IsSequence() || ps.size() == 0)
            r.fail(ps, "'planners' must be a non-empty list");
        for (std::size_t i = 0; i < ps.size(); ++i)
            c.planners.push_back(readPlanner(path, ps[i], i, c.planners));
        r.finish();

        // Check every planner and parameter now, on the real classes, so that a typo fails before hours of runs.
        auto env = std::shared_ptr<const Environment>(Environment::load(c.experiment.scenePath));
        auto si = makeSpaceInformation(*env, c.experiment.actions.front().object);
        for (const auto &p : c.planners)
            makeCampaignPlanner(p, si, env);
        return c;
    }
} // namespace ompl_semantic
