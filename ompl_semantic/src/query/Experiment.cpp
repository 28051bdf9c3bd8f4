#include "ompl_semantic/query/Experiment.h"

#include <cmath>
#include <filesystem>
#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "ompl_semantic/environment/YamlReader.h"

namespace ompl_semantic
{
    namespace
    {
        /** Every depends_on names an earlier or later action of the file, and they form no cycle. */
        void checkDependencies(const std::vector<ActionSpec> &actions)
        {
            std::map<std::string, std::size_t> index;
            for (std::size_t i = 0; i < actions.size(); ++i)
                index[actions[i].id] = i;
            for (const auto &a : actions)
                for (const auto &d : a.dependsOn)
                {
                    if (!index.count(d))
                        throw InputError(a.dependsWhere, "action '" + a.id + "': depends_on names no action of the file: '" + d + "'");
                    if (d == a.id)
                        throw InputError(a.dependsWhere, "action '" + a.id + "': depends on itself");
                }
            // Depth-first search; a node met again while on the stack closes a cycle.
            std::vector<int> state(actions.size(), 0);  // 0 new, 1 on the stack, 2 done
            std::vector<std::string> stack;
            std::function<void(std::size_t)> visit = [&](std::size_t i) {
                state[i] = 1;
                stack.push_back(actions[i].id);
                for (const auto &d : actions[i].dependsOn)
                {
                    const std::size_t j = index.at(d);
                    if (state[j] == 1)
                    {
                        std::string cycle;
                        for (auto it = std::find(stack.begin(), stack.end(), d); it != stack.end(); ++it)
                            cycle += *it + " -> ";
                        throw InputError(actions[i].dependsWhere, "action '" + actions[i].id +
                                                                      "': the dependencies form a cycle (" + cycle + d + ")");
                    }
                    if (state[j] == 0)
                        visit(j);
                }
                stack.pop_back();
                state[i] = 2;
            };
            for (std::size_t i = 0; i < actions.size(); ++i)
                if (state[i] == 0)
                    visit(i);
        }
    }  // namespace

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
            ActionSpec a = readAction(path, actions[i], i);
            if (!ids.insert(a.id).second)
            {
                const YAML::Node idNode = actions[i]["id"];
                throw InputError(locationOf(path, idNode.IsDefined() ? idNode : actions[i]),
                                 "action " + std::to_string(i + 1) + ": two actions have the id '" + a.id + "'");
            }
            e.actions.push_back(std::move(a));
        }
        checkDependencies(e.actions);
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
        top.optional("task");      // read by loadTask
        top.finish();
        return e;
    }
}  // namespace ompl_semantic
