#include "ompl_semantic/query/Experiment.h"

#include <cmath>
#include <filesystem>
#include <set>

#include "ompl_semantic/environment/YamlReader.h"

namespace ompl_semantic
{
    Experiment loadExperiment(const std::string &path)
    {
        const YAML::Node root = loadYamlFile(path);
        MapReader top(path, root, "experiment");
        Experiment e;
        e.file = path;
        auto resolve = [&](const std::string &rel) {
            std::filesystem::path p(rel);
            if (p.is_relative())
                p = std::filesystem::path(path).parent_path() / p;
            return p.lexically_normal().string();
        };
        {
            const YAML::Node sn = top.required("scene");
            e.scenePath = resolve(toName(path, sn, "experiment: 'scene'"));
            std::error_code ec;
            if (!std::filesystem::exists(e.scenePath, ec))
                throw InputError(locationOf(path, sn), "scene file '" + e.scenePath + "' does not exist");
        }
        if (top.has("knowledge"))
        {
            YAML::Node k = top.required("knowledge");
            if (!k.IsSequence())
                top.fail(k, "'knowledge' must be a list of knowledge files");
            for (std::size_t i = 0; i < k.size(); ++i)
            {
                // Checked here, so that the message points at the list entry, not at a file that has no lines.
                const std::string file = resolve(toName(path, k[i], "knowledge file"));
                std::error_code ec;
                if (!std::filesystem::exists(file, ec))
                    throw InputError(locationOf(path, k[i]), "knowledge file '" + file + "' does not exist");
                if (!std::filesystem::is_regular_file(file, ec))
                    throw InputError(locationOf(path, k[i]), "knowledge file '" + file + "' is not a regular file");
                e.knowledge.push_back(file);
            }
        }
        const YAML::Node actions = top.required("actions");
        if (!actions.IsSequence() || actions.size() == 0)
            top.fail(actions, "'actions' must be a non-empty list");
        std::set<std::string> ids;
        for (std::size_t i = 0; i < actions.size(); ++i)
        {
            MapReader r(path, actions[i], "action " + std::to_string(i + 1));
            ActionSpec a;
            a.where = r.location();
            a.id = r.name("id", "a" + std::to_string(i + 1));
            if (!ids.insert(a.id).second)
                r.fail(r.required("id"), "two actions have the id '" + a.id + "'");
            a.identity = r.oneOf("identity", {"insert", "put"}, "");
            a.object = r.name("object");
            a.reference = r.name("reference");
            if (r.has("constraints"))
            {
                YAML::Node cs = r.required("constraints");
                if (!cs.IsSequence())
                    r.fail(cs, "'constraints' must be a list");
                for (std::size_t j = 0; j < cs.size(); ++j)
                {
                    SpatialConstraintSpec c;
                    c.where = locationOf(path, cs[j]);
                    c.subject = a.object;
                    c.target = a.reference;
                    const std::vector<std::string> known = {"shape_aligned", "point_to", "inside", "top", "down",
                                                            "front", "back", "left", "right"};
                    if (cs[j].IsScalar())
                    {
                        c.relation = toName(path, cs[j], "constraint");
                    }
                    else
                    {
                        MapReader cr(path, cs[j], "action '" + a.id + "': constraint " + std::to_string(j + 1));
                        c.relation = cr.name("relation");
                        c.subject = cr.name("object", a.object);
                        c.target = cr.name("reference", a.reference);
                        cr.finish();
                    }
                    bool ok = false;
                    for (const auto &k : known)
                        ok = ok || k == c.relation;
                    if (!ok)
                    {
                        std::string list;
                        for (const auto &k : known)
                            list += (list.empty() ? "" : ", ") + k;
                        throw InputError(c.where, "action '" + a.id + "': unknown spatial relation '" + c.relation +
                                                      "' (known: " + list + ")");
                    }
                    a.constraints.push_back(c);
                }
            }
            a.severalGoals = r.oneOf("several_goals", {"union", "refuse"}, "union");
            r.finish();
            e.actions.push_back(a);
        }
        if (top.has("planning"))
        {
            MapReader p(path, top.required("planning"), "planning");
            e.strategy = p.oneOf("strategy", {"G", "GT", "GTS", "GO", "GTO"}, "GTO");
            e.planner = p.name("planner", "RRTConnect");
            e.time = p.positive("time", 60.0);
            const double seed = p.number("seed", 1);
            if (seed < 0 || seed > 4294967295.0 || seed != std::floor(seed))
                p.fail(p.required("seed"), "'seed' must be an integer in [0, 2^32)");
            e.seed = static_cast<std::uint32_t>(seed);
            p.finish();
        }
        top.optional("campaign");  // read by loadCampaign
        top.finish();
        return e;
    }
}  // namespace ompl_semantic
