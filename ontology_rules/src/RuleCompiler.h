#pragma once
// Internal: compiles the body of a rule, constraint or query into a join plan (a list of ops for Exec).
#include <map>
#include <set>
#include <string>
#include <vector>

#include "Impl.h"

namespace ompl_semantic::datalog::detail
{
    /** \brief Compiles bodies into join plans for one CompiledRule (its variables become the rule's slots).
        Positive atoms are joined in written order (the changed atom first in a semi-naive delta plan); filters
        (negations, comparisons, aggregates) run as soon as their variables are bound; a host predicate waits for
        the relation atoms that bind its inputs. */
    struct Compiler
    {
        KnowledgeBase::Impl &kb;
        CompiledRule &cr;
        std::map<std::string, std::uint32_t> slots;

        /** The slot of a variable, allocated on first use. */
        std::uint32_t slot(const std::string &v);
        CExpr expr(const Expr &e);

        /** \brief The join plan of \a body. \a bound: slots bound before it (grows with the plan's bindings);
            \a deltaPos: the body literal that reads the last iteration's new facts (-1: a full plan); \a scc: the
            relations of the rule's component (recursive atoms get Old/Delta/All ranges); \a matchIdx: per body
            literal, the provenance slot of the tuple it matched (-1: none); \a outside: variables of the head. */
        std::vector<Op> plan(const std::vector<const Literal *> &body, std::vector<bool> &bound, int deltaPos,
                             const std::set<std::uint32_t> *scc, const std::vector<int> *matchIdx,
                             const std::set<std::string> &outside);

    private:
        /** One plan() call's arguments, passed to its steps. */
        struct Body
        {
            const std::vector<const Literal *> &lits;
            int deltaPos;
            const std::set<std::uint32_t> *scc;
            const std::vector<int> *matchIdx;
            const std::set<std::string> &outside;
        };

        bool isB(std::vector<bool> &bound, const std::string &v);
        bool allBound(const Expr &e, std::vector<bool> &bound);
        void ensure(std::vector<bool> &bound);
        std::vector<ArgSpec> args(const Atom &a, std::vector<bool> &bound, bool negation, std::uint32_t &mask);
        /** Full-key lookup or a hash index on the bound positions of a relation atom. */
        void finishAtomOp(Op &op, std::size_t arity);

        /** The index (into \a remaining) of the literal to run next: a ready filter, else the next positive atom. */
        std::size_t nextLiteral(const Body &b, const std::vector<int> &remaining, std::vector<bool> &bound);
        bool filterReady(const Literal &l, const Body &b, const std::vector<int> &remaining, std::vector<bool> &bound);
        bool atomReady(const Literal &l, const Body &b, const std::vector<int> &remaining, std::vector<bool> &bound);

        Op compileLiteral(const Body &b, int pos, std::vector<bool> &bound);
        Op compileAtom(const Body &b, int pos, std::vector<bool> &bound);
        Op compileComparison(const Literal &l, std::vector<bool> &bound);
        Op compileAggregate(const Body &b, int pos, std::vector<bool> &bound);
    };
}  // namespace ompl_semantic::datalog::detail
