// Stage 7 of evaluate(): the cardinality restrictions of classes ("Hole has exactly 1 central axis"), closed world:
// every instance of the class with a number of values outside the range is reported with its values.
#include <algorithm>

#include "Pipeline.h"

namespace ompl_semantic::datalog::detail
{
    namespace
    {
        /** The individuals of a class, sorted by value. */
        std::vector<std::uint32_t> instancesOf(KnowledgeBase::Impl &kb, Relation &inst, std::uint32_t cls)
        {
            Index *byClass = inst.index(2);
            byClass->catchUp(inst);
            std::vector<std::uint32_t> individuals;
            for (std::uint32_t t = byClass->find(inst, &cls); t != NONE; t = byClass->next[t])
                individuals.push_back(inst.tuple(t)[0]);
            std::sort(individuals.begin(), individuals.end(),
                      [&](std::uint32_t a, std::uint32_t b) { return kb.values.values[a] < kb.values.values[b]; });
            return individuals;
        }

        std::string cardinalityMessage(const KnowledgeBase::Impl &kb, const Restriction &r, std::uint32_t x,
                                       std::vector<Value> vals)
        {
            const long n = static_cast<long>(vals.size());
            std::sort(vals.begin(), vals.end());
            std::string want = r.max < 0 ? "at least " + std::to_string(r.min)
                               : r.min == r.max ? "exactly " + std::to_string(r.min)
                               : r.min == 0     ? "at most " + std::to_string(r.max)
                                                : std::to_string(r.min) + " to " + std::to_string(r.max);
            std::string m = "cardinality: " + kb.values.values[x].str() + " is a " + r.cls + " and has " +
                            std::to_string(n) + " " + r.prop + (r.qualifier.empty() ? "" : " " + r.qualifier) +
                            " value" + (n == 1 ? "" : "s");
            if (n > 0)
            {
                m += " (";
                for (std::size_t i = 0; i < vals.size(); ++i)
                    m += (i ? ", " : "") + vals[i].str();
                m += ")";
            }
            return m + "; " + r.cls + " requires " + want;
        }

        void checkRestriction(KnowledgeBase::Impl &kb, const Restriction &r)
        {
            Relation &inst = kb.rels[kb.relId.at("instance_of")];
            Relation &prop = kb.rels[kb.relId.at(r.prop)];
            std::uint32_t clsId;
            if (!kb.values.lookup(Value::symbol(r.cls), clsId))
                return;
            std::uint32_t qualId = NONE;
            if (!r.qualifier.empty() && !kb.values.lookup(Value::symbol(r.qualifier), qualId))
                qualId = NONE - 1;  // no individual of that class: nothing qualifies
            const std::vector<std::uint32_t> individuals = instancesOf(kb, inst, clsId);
            Index *bySubject = prop.index(1);
            bySubject->catchUp(prop);
            for (std::uint32_t x : individuals)
            {
                std::vector<Value> vals;
                for (std::uint32_t t = bySubject->find(prop, &x); t != NONE; t = bySubject->next[t])
                {
                    std::uint32_t y = prop.tuple(t)[1];
                    if (!r.qualifier.empty())
                    {
                        std::uint32_t key[2] = {y, qualId};
                        if (qualId >= NONE - 1 || inst.find(key) == NONE)
                            continue;
                    }
                    vals.push_back(kb.values.values[y]);
                }
                const long n = static_cast<long>(vals.size());
                if (n >= r.min && (r.max < 0 || n <= r.max))
                    continue;
                kb.diags.push_back(
                    {r.severity, r.loc, "class:" + r.cls + "." + r.prop, cardinalityMessage(kb, r, x, std::move(vals))});
            }
        }
    }  // namespace

    void checkCardinality(KnowledgeBase::Impl &kb)
    {
        for (const auto &r : kb.restrictions)
            checkRestriction(kb, r);
    }
}  // namespace ompl_semantic::datalog::detail
