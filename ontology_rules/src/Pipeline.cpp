// evaluate(): the stages of Pipeline.h in order. The checks report every problem of the program at once; the
// evaluation runs only on a program without errors.
#include "Pipeline.h"

#include "EvaluationBudget.h"

namespace ompl_semantic::datalog
{
    using namespace detail;

    void KnowledgeBase::Impl::evaluate()
    {
        diags.resize(loadDiagCount);
        evaluated = false;
        std::vector<Diagnostic> found;
        const PredicateTable preds = checkProgram(*this, found);
        const Strata strata = stratify(*this, preds, found);
        diags.insert(diags.end(), found.begin(), found.end());
        for (const auto &d : diags)
            if (d.severity == Severity::Error)
                return;
        startBudget(*this);
        loadBaseFacts(*this, preds, strata);
        const RulesOfComponents rulesOf = compileRules(*this, strata);
        evaluateStrata(*this, strata, rulesOf);
        evaluated = true;
        checkConstraints(*this);
        checkCardinality(*this);
    }
}  // namespace ompl_semantic::datalog
