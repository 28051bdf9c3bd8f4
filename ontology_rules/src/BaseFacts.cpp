// Stage 3 of evaluate(): loading the base facts. One relation per predicate of the program, its base facts
// interned and inserted (a repeated fact is stored once) with their source for provenance.
#include "Pipeline.h"

namespace ompl_semantic::datalog::detail
{
    void loadBaseFacts(KnowledgeBase::Impl &kb, const PredicateTable &preds, const Strata &strata)
    {
        kb.values = Interner();
        kb.rels.clear();
        kb.relId.clear();
        kb.compiled.clear();
        kb.provData.clear();
        kb.derived = 0;
        for (const auto &name : strata.names)
        {
            Relation r;
            r.name = name;
            r.arity = static_cast<std::uint32_t>(preds.at(name).arity);
            r.types = preds.at(name).types;
            kb.relId[name] = static_cast<std::uint32_t>(kb.rels.size());
            kb.rels.push_back(std::move(r));
        }
        std::vector<std::uint32_t> tmp;
        for (const auto &f : kb.facts)
        {
            Relation &r = kb.rels[kb.relId[f.pred]];
            tmp.clear();
            for (const auto &v : f.args)
                tmp.push_back(kb.values.intern(v));
            std::uint32_t t = r.insert(tmp.data());
            if (t != NONE && kb.provenance)
            {
                // a base fact's provenance: NONE, then its source
                r.prov.push_back(static_cast<std::uint32_t>(kb.provData.size()));
                kb.provData.push_back(NONE);
                kb.provData.push_back(f.source);
            }
        }
        for (auto &r : kb.rels)
            r.allHi = r.deltaHi = r.count;
    }
}  // namespace ompl_semantic::datalog::detail
