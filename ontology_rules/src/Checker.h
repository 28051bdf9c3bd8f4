#pragma once
// Internal: the predicate table and the checks of a body before evaluation (unknown predicates with a "did you
// mean", arity, types, safety). evaluate()'s program checks and query() both use them.
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "Impl.h"

namespace ompl_semantic::datalog::detail
{
    /** Anonymous variables ('_') are renamed "_#N" by the parser: a fresh variable each time. */
    inline bool isAnon(const std::string &v)
    {
        return v.rfind("_#", 0) == 0;
    }

    /** What is known of a predicate: its arity and argument types, where it was declared or first used. */
    struct PInfo
    {
        std::size_t arity = 0;
        std::vector<Type> types;
        SourceLocation loc;
        bool declared = false;
    };

    /** Collects the predicate table and reports unknown predicates, arity and type errors. */
    struct Checker
    {
        const KnowledgeBase::Impl &kb;
        std::map<std::string, PInfo> preds;
        std::vector<Diagnostic> &out;

        /** (type, where it was first used) of each variable of a rule. */
        using VarTypes = std::map<std::string, std::pair<Type, std::string>>;

        void err(const SourceLocation &l, const std::string &m, const std::string &id);
        /** A predicate defined by a rule head or a fact: the first definition fixes its arity. */
        void define(const std::string &p, std::size_t arity, const SourceLocation &loc, const std::string &id);
        void arityError(const std::string &p, std::size_t arity, const PInfo &pi, const SourceLocation &loc,
                        const std::string &id);
        /** " (did you mean 'x'?)" for the closest known predicate within edit distance 2, else "". */
        std::string suggestion(const std::string &p) const;
        /** Returns false if the atom's predicate is unknown or its arity wrong. */
        bool use(const Atom &a, const std::string &id, bool allowHost);
        bool useBody(const std::vector<Literal> &body, const std::string &id);
        void typeAtom(const Atom &a, VarTypes &vt, const std::string &id);
        void typeBody(const std::vector<Literal> &body, VarTypes &vt, const std::string &id);
    };

    /** Variables bound by a body: positive atoms, aggregates (result and group), assignments. */
    void boundVars(const std::vector<Literal> &body, const std::set<std::string> &outside, std::set<std::string> &bound);
    /** Range restriction: every head, negated, compared or aggregated variable must be bound by a positive atom. */
    void checkSafety(const std::vector<Literal> &body, const Atom *head, const std::set<std::string> &outerBound,
                     const std::set<std::string> &outside, const std::string &id, std::vector<Diagnostic> &out);
}  // namespace ompl_semantic::datalog::detail
