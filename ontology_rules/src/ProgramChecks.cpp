// Stage 1 of evaluate(): the program checks before evaluation, all reported at once.
#include <unordered_map>

#include "Pipeline.h"

namespace ompl_semantic::datalog::detail
{
    namespace
    {
        /** The predicate table: declarations, then definitions (rule heads, then facts). */
        void definePredicates(const KnowledgeBase::Impl &kb, Checker &ck,
                              std::unordered_map<std::string, std::size_t> &firstFact)
        {
            for (const auto &kv : kb.decls)
            {
                PInfo pi;
                pi.arity = kv.second.types.size();
                pi.types = kv.second.types;
                pi.loc = kv.second.loc;
                pi.declared = true;
                if (kb.hosts.count(kv.first))
                    ck.err(kv.second.loc, "relation " + kv.first + " has the name of a host predicate", "");
                else
                    ck.preds[kv.first] = pi;
            }
            for (const auto &r : kb.rules)
                ck.define(r.clause.head.pred, r.clause.head.args.size(), r.clause.head.loc, r.id);
            // facts are many: define each predicate once (from its first fact)
            for (const auto &f : kb.facts)
            {
                if (firstFact.count(f.pred))
                    continue;
                ck.define(f.pred, f.args.size(), kb.sources[f.source], "");
                firstFact[f.pred] = static_cast<std::size_t>(&f - kb.facts.data());
            }
        }

        /** Fact types, and arity errors of every fact (not only the first of its predicate). */
        void checkFacts(const KnowledgeBase::Impl &kb, Checker &ck,
                        std::unordered_map<std::string, std::size_t> &firstFact)
        {
            std::unordered_map<std::string, const PInfo *> predOf;  // (the map is not modified below)
            for (const auto &kv : ck.preds)
                predOf[kv.first] = &kv.second;
            for (const auto &f : kb.facts)
            {
                auto it = predOf.find(f.pred);
                if (it == predOf.end() || it->second->arity != f.args.size())
                {
                    if (it != predOf.end() && firstFact[f.pred] != static_cast<std::size_t>(&f - kb.facts.data()))
                        ck.define(f.pred, f.args.size(), kb.sources[f.source], "");
                    continue;
                }
                for (std::size_t k = 0; k < f.args.size(); ++k)
                    if (!valueHasType(f.args[k], it->second->types[k]))
                        ck.err(kb.sources[f.source],
                               "type mismatch: " + f.pred + " argument " + std::to_string(k + 1) + " must be " +
                                   typeName(it->second->types[k]) + ", found " + f.args[k].str(),
                               "");
            }
        }

        void checkRules(const KnowledgeBase::Impl &kb, Checker &ck)
        {
            for (const auto &r : kb.rules)
            {
                const Clause &c = r.clause;
                ck.useBody(c.body, r.id);
                Checker::VarTypes vt;
                ck.typeAtom(c.head, vt, r.id);
                ck.typeBody(c.body, vt, r.id);
                checkSafety(c.body, &c.head, {}, {}, r.id, ck.out);
                if (c.head.args.size() > 32)
                    ck.err(c.head.loc, "relations have at most 32 arguments", r.id);
            }
        }

        /** Constraints, declared queries and class restrictions use predicates too. */
        void checkUses(const KnowledgeBase::Impl &kb, Checker &ck)
        {
            for (const auto &c : kb.constraints)
            {
                ck.useBody(c.body, c.id);
                Checker::VarTypes vt;
                ck.typeBody(c.body, vt, c.id);
                checkSafety(c.body, nullptr, {}, {}, c.id, ck.out);
            }
            for (const auto &q : kb.queries)
            {
                std::vector<Literal> body;
                ParseError pe;
                parseBody(q.text, [&](std::size_t) { return q.location; }, body, pe);
                ck.useBody(body, q.id);
            }
            for (const auto &r : kb.restrictions)
            {
                auto it = ck.preds.find(r.prop);
                if (it == ck.preds.end())
                    ck.err(r.loc,
                           "unknown predicate " + r.prop + "/2 in a restriction of class " + r.cls + ck.suggestion(r.prop),
                           "");
                else if (it->second.arity != 2)
                    ck.err(r.loc, "restriction of class " + r.cls + " on " + r.prop + ", which is not binary", "");
            }
        }
    }  // namespace

    PredicateTable checkProgram(const KnowledgeBase::Impl &kb, std::vector<Diagnostic> &found)
    {
        Checker ck{kb, {}, found};
        std::unordered_map<std::string, std::size_t> firstFact;  // predicate -> index of its first fact
        definePredicates(kb, ck, firstFact);
        checkFacts(kb, ck, firstFact);
        checkRules(kb, ck);
        checkUses(kb, ck);
        return std::move(ck.preds);
    }
}  // namespace ompl_semantic::datalog::detail
