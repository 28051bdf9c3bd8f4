#pragma once
// Internal: the stages of KnowledgeBase::evaluate(), in the order it runs them (as Soufflé's passes), one a file:
//   ProgramChecks.cpp   checkProgram      the predicate table; unknown predicates, arity, types, safety
//   Stratification.cpp  stratify          strongly connected components; negation or aggregation in a cycle
//   BaseFacts.cpp       loadBaseFacts     the relations and their base facts (interned)
//   RuleCompiler.cpp    compileRules      join plans per rule: one full plan, one delta plan per recursive atom
//   SemiNaive.cpp       evaluateStrata    semi-naive iteration per component, the derivation buffer, the budget
//   Constraints.cpp     checkConstraints  denials: one diagnostic per distinct message
//   Cardinality.cpp     checkCardinality  closed-world restrictions of classes
// Provenance (Proof.cpp) reads what the semi-naive evaluation recorded.
#include <map>
#include <string>
#include <vector>

#include "Checker.h"

namespace ompl_semantic::datalog::detail
{
    /** Every predicate of the program (declared, defined or used), by name. */
    using PredicateTable = std::map<std::string, PInfo>;

    /** The predicate dependency graph's strongly connected components, dependencies first. */
    struct Strata
    {
        std::vector<std::string> names;    // predicate of each node
        std::map<std::string, int> node;   // node of each predicate
        std::vector<std::vector<int>> sccs;
        std::vector<int> comp;             // component of each node
    };

    /** Compiled rules (indexes into Impl::compiled) of each component of a Strata. */
    using RulesOfComponents = std::vector<std::vector<std::size_t>>;

    /** \brief Builds the predicate table and checks rules, facts, constraints, queries and restrictions against it;
        errors go to \a found. */
    PredicateTable checkProgram(const KnowledgeBase::Impl &kb, std::vector<Diagnostic> &found);
    /** \brief Orders the predicates by their dependencies; a negation or aggregation inside a cycle is an error
        (the cycle is printed). */
    Strata stratify(const KnowledgeBase::Impl &kb, const PredicateTable &preds, std::vector<Diagnostic> &found);
    /** \brief Clears the evaluation state and stores the base facts in one relation per predicate. */
    void loadBaseFacts(KnowledgeBase::Impl &kb, const PredicateTable &preds, const Strata &strata);
    /** \brief Compiles every rule into Impl::compiled. */
    RulesOfComponents compileRules(KnowledgeBase::Impl &kb, const Strata &strata);
    /** \brief Evaluates the components in order, each to its fixpoint (semi-naive).
        \throws DatalogError when the derived-fact limit or the evaluation budget is hit. */
    void evaluateStrata(KnowledgeBase::Impl &kb, const Strata &strata, const RulesOfComponents &rulesOf);
    /** \brief Runs the constraints (denials) on the evaluated facts. */
    void checkConstraints(KnowledgeBase::Impl &kb);
    /** \brief Checks the cardinality restrictions of classes (closed world). */
    void checkCardinality(KnowledgeBase::Impl &kb);
}  // namespace ompl_semantic::datalog::detail
