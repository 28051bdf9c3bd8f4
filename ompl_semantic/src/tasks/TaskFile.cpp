#include "ompl_semantic/tasks/Task.h"

#include "ompl_semantic/environment/YamlReader.h"

namespace ompl_semantic::tasks
{
    TaskSpec loadTask(const std::string &path)
    {
        TaskSpec t;
        t.experiment = loadExperiment(path);
        const YAML::Node root = loadYamlFile(path);
        const YAML::Node section = root["task"];
        if (!section.IsDefined())
            return t;
        MapReader r(path, section, "task");
        t.where = r.location();
        t.reorder = r.boolean("reorder", true);
        t.maxAttempts = static_cast<std::size_t>(r.integer("max_attempts", 64, 1, 100000));
        r.finish();
        return t;
    }

    std::uint32_t actionSeed(std::uint32_t seed, const std::string &actionId)
    {
        // FNV-1a over the id, mixed with the base seed; never 0 (OMPL treats a zero seed as "pick one").
        std::uint32_t h = 2166136261u ^ seed;
        for (unsigned char c : actionId)
            h = (h ^ c) * 16777619u;
        return h == 0 ? 1u : h;
    }
}  // namespace ompl_semantic::tasks
