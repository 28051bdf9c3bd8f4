// libFuzzer target: one YAML text read as an experiment file (Experiment.cpp: scene, `knowledge:` list,
// actions, planning; and the `campaign:` section when there is one) and as a knowledge file (the Datalog
// engine's loader: relations, classes, properties, facts, rules, constraints, queries), which is then
// checked, evaluated with a small derived-fact limit, and asked its declared queries.
// Expected: InputError from the experiment reader, diagnostics or DatalogError from the engine.
#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzUtil.h"
#include "ompl_semantic/environment/InputError.h"
#include "ompl_semantic/experiments/Campaign.h"
#include "ompl_semantic/ontology_rules/KnowledgeBase.h"
#include "ompl_semantic/query/Experiment.h"

namespace
{
    void asExperiment(const std::uint8_t *data, std::size_t size)
    {
        const std::string path = ompl_semantic::fuzz::writeInput(data, size, "experiment.yaml");
        try
        {
            const ompl_semantic::Experiment e = ompl_semantic::loadExperiment(path);
            const std::string text(reinterpret_cast<const char *>(data), size);
            if (text.find("campaign") != std::string::npos)
                (void)ompl_semantic::loadCampaign(path);
            (void)e;
        }
        catch (const ompl_semantic::InputError &)
        {
        }
    }

    void asKnowledge(const std::uint8_t *data, std::size_t size)
    {
        namespace dl = ompl_semantic::datalog;
        dl::KnowledgeBase kb;
        kb.setDerivedFactLimit(2000);
        // loadString never throws for bad input: problems become diagnostics.
        kb.loadString(std::string(reinterpret_cast<const char *>(data), size),
                      ompl_semantic::fuzz::scratchDir() + "/knowledge.yaml");
        if (kb.hasErrors())
            return;
        try
        {
            kb.evaluate();
        }
        catch (const dl::DatalogError &)
        {
            return;  // the derived-fact limit
        }
        if (kb.hasErrors())
            return;
        for (const auto &q : kb.queries())
        {
            try
            {
                (void)kb.query(q.text);
            }
            catch (const dl::DatalogError &)
            {
            }
        }
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    asExperiment(data, size);
    asKnowledge(data, size);
    return 0;
}
