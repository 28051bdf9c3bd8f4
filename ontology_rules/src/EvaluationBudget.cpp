// The evaluation budget of evaluate(): time, memory and derived-fact count.
#include "EvaluationBudget.h"

#include <cstdio>

namespace ompl_semantic::datalog::detail
{
    void startBudget(KnowledgeBase::Impl &kb)
    {
        kb.evaluationStart = std::chrono::steady_clock::now();
        if (!kb.timeLimitSet)
            kb.timeLimit = 3.0 + 20e-6 * static_cast<double>(kb.facts.size());
        kb.nextMemoryCheck = 1u << 14;
    }

    void EvaluationBudget::check(const CompiledRule &cr, std::uint32_t t)
    {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - kb.evaluationStart).count();
        if (elapsed > kb.timeLimit)
        {
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "%.3g s", kb.timeLimit);
            stop(cr, std::string("evaluation time limit of ") + buffer + " (" + std::to_string(kb.derived) +
                         " facts derived)",
                 "setEvaluationBudget or options: time_limit", t);
        }
        if (kb.derived >= kb.nextMemoryCheck)
        {
            kb.nextMemoryCheck = kb.derived + (1u << 14);
            if (const std::size_t bytes = kb.storageBytes(); bytes > kb.memoryLimit)
                stop(cr,
                     "memory limit of " + std::to_string(kb.memoryLimit >> 20) + " MiB (" + std::to_string(bytes >> 20) +
                         " MiB held for " + std::to_string(kb.derived) + " derived facts)",
                     "setEvaluationBudget or options: memory_limit", t);
        }
    }

    void EvaluationBudget::stop(const CompiledRule &cr, const std::string &what, const std::string &raise,
                                std::uint32_t t)
    {
        const Clause &c = kb.rules[cr.src].clause;
        const Relation &head = kb.rels[cr.headRel];
        Diagnostic d{Diagnostic::Severity::Error, c.loc, kb.rules[cr.src].id,
                     what + " reached while deriving " + head.name + " facts (e.g. " + kb.tupleText(head, t) +
                         "); the rules may not terminate (raise it with " + raise + ")"};
        kb.diags.push_back(d);
        throw DatalogError({d});
    }
}  // namespace ompl_semantic::datalog::detail
