#pragma once
// Internal: the evaluation budget (README: The evaluation budget): wall-clock time, the engine's fact storage and
// the number of derived facts, whichever is hit first stops evaluate() with a located error.
#include <string>

#include "Impl.h"

namespace ompl_semantic::datalog::detail
{
    /** \brief Starts the clock of an evaluation. The default time limit grows with the input (3 s, plus 20 us per
        base fact): a large model's program is not stopped for its size, while a small program that never
        terminates still ends in seconds. */
    void startBudget(KnowledgeBase::Impl &kb);

    /** \brief Checks the budget of the evaluation running in \a kb. A stop is a DatalogError (also in the
        diagnostics) located at the rule being evaluated, naming one of the facts it was deriving. */
    struct EvaluationBudget
    {
        KnowledgeBase::Impl &kb;

        /** Counts a new fact \a t of \a cr's head against the derived-fact limit. */
        void countDerived(const CompiledRule &cr, std::uint32_t t)
        {
            if (++kb.derived > kb.limit)
                stop(cr, "derived-fact limit of " + std::to_string(kb.limit),
                     "setDerivedFactLimit or options: derived_fact_limit", t);
        }
        /** Wall-clock time at every call, the engine's storage every 2^14 new facts (so the same program stops at
            the same fact on any machine). */
        void check(const CompiledRule &cr, std::uint32_t t);
        [[noreturn]] void stop(const CompiledRule &cr, const std::string &what, const std::string &raise, std::uint32_t t);
    };
}  // namespace ompl_semantic::datalog::detail
