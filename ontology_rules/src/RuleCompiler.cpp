// Rule compilation: bodies to join plans (the order of the literals, the ranges of recursive atoms, the indexes).
#include "RuleCompiler.h"

#include <algorithm>

#include "Checker.h"
#include "Pipeline.h"

namespace ompl_semantic::datalog::detail
{
    std::uint32_t Compiler::slot(const std::string &v)
    {
        auto it = slots.find(v);
        if (it != slots.end())
            return it->second;
        auto s = static_cast<std::uint32_t>(slots.size());
        slots[v] = s;
        cr.slotNames.push_back(v);
        return s;
    }

    CExpr Compiler::expr(const Expr &e)
    {
        CExpr c;
        c.kind = e.kind;
        c.op = e.op;
        if (e.kind == Expr::Kind::Var)
            c.v = slot(e.var);
        else if (e.kind == Expr::Kind::Const)
            c.v = kb.values.intern(e.value);
        for (const auto &k : e.kids)
            c.kids.push_back(expr(k));
        return c;
    }

    bool Compiler::isB(std::vector<bool> &bound, const std::string &v)
    {
        std::uint32_t s = slot(v);
        ensure(bound);
        return bound[s];
    }

    bool Compiler::allBound(const Expr &e, std::vector<bool> &bound)
    {
        std::vector<std::string> vs;
        exprVars(e, vs);
        for (const auto &v : vs)
            if (!isB(bound, v))
                return false;
        return true;
    }

    void Compiler::ensure(std::vector<bool> &bound)
    {
        if (bound.size() < slots.size() + 64)
            bound.resize(slots.size() + 64, false);
    }

    std::vector<ArgSpec> Compiler::args(const Atom &a, std::vector<bool> &bound, bool negation, std::uint32_t &mask)
    {
        std::vector<ArgSpec> out;
        mask = 0;
        std::vector<std::uint32_t> bindHere;
        for (std::size_t k = 0; k < a.args.size(); ++k)
        {
            const Expr &e = a.args[k];
            ArgSpec s;
            if (e.kind == Expr::Kind::Const)
            {
                s = {ArgSpec::Const, kb.values.intern(e.value)};
                if (k < 32)
                    mask |= 1u << k;
            }
            else
            {
                std::uint32_t sl = slot(e.var);
                ensure(bound);
                if (bound[sl])
                {
                    s = {ArgSpec::Bound, sl};
                    if (k < 32)
                        mask |= 1u << k;
                }
                else if (negation)
                    s = {ArgSpec::Ignore, sl};
                else if (std::find(bindHere.begin(), bindHere.end(), sl) != bindHere.end())
                    s = {ArgSpec::Check, sl};
                else
                    s = {ArgSpec::Bind, sl}, bindHere.push_back(sl);
            }
            out.push_back(s);
        }
        for (auto sl : bindHere)
            bound[sl] = true;
        return out;
    }

    void Compiler::finishAtomOp(Op &op, std::size_t arity)
    {
        Relation &r = kb.rels[op.rel];
        std::uint32_t full = arity >= 32 ? 0xffffffffu : ((1u << arity) - 1);
        op.fullKey = arity > 0 && op.mask == full;
        if (!op.fullKey && op.mask != 0)
            op.index = r.index(op.mask);
    }

    std::vector<Op> Compiler::plan(const std::vector<const Literal *> &body, std::vector<bool> &bound, int deltaPos,
                                   const std::set<std::uint32_t> *scc, const std::vector<int> *matchIdx,
                                   const std::set<std::string> &outside)
    {
        const Body b{body, deltaPos, scc, matchIdx, outside};
        std::vector<int> remaining;
        if (deltaPos >= 0)
            remaining.push_back(deltaPos);
        for (int k = 0; k < static_cast<int>(body.size()); ++k)
            if (k != deltaPos)
                remaining.push_back(k);
        std::vector<Op> ops;
        while (!remaining.empty())
        {
            ensure(bound);
            const std::size_t pick = nextLiteral(b, remaining, bound);
            const int pos = remaining[pick];
            remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(pick));
            ops.push_back(compileLiteral(b, pos, bound));
        }
        return ops;
    }

    std::size_t Compiler::nextLiteral(const Body &b, const std::vector<int> &remaining, std::vector<bool> &bound)
    {
        // 1. filters that are ready
        for (std::size_t r = 0; r < remaining.size(); ++r)
            if (filterReady(*b.lits[remaining[r]], b, remaining, bound))
                return r;
        // 2. the next positive atom; host predicates wait for relation atoms that bind their inputs
        for (std::size_t r = 0; r < remaining.size(); ++r)
            if (atomReady(*b.lits[remaining[r]], b, remaining, bound))
                return r;
        return 0;  // unsafe bodies were rejected by the checker
    }

    bool Compiler::filterReady(const Literal &l, const Body &b, const std::vector<int> &remaining,
                               std::vector<bool> &bound)
    {
        if (l.kind == Literal::Kind::Negative)
        {
            bool ok = true;
            for (const auto &a : l.atom.args)
                if (a.kind == Expr::Kind::Var && !isAnon(a.var) && !isB(bound, a.var))
                    ok = false;
            return ok;
        }
        if (l.kind == Literal::Kind::Compare)
        {
            bool lb = allBound(l.lhs, bound), rb = allBound(l.rhs, bound);
            return (lb && rb) ||
                   (l.cmpOp == "=" && ((lb && l.rhs.kind == Expr::Kind::Var) || (rb && l.lhs.kind == Expr::Kind::Var)));
        }
        if (l.kind != Literal::Kind::Aggregate)
            return false;
        // ready when its group variables bound by other positive literals are bound
        bool ok = true;
        std::vector<std::string> inner;
        for (const auto &a : l.aggBody)
            literalVars(a, inner);
        for (std::size_t r2 = 0; r2 < remaining.size(); ++r2)
        {
            const Literal &o = *b.lits[remaining[r2]];
            if (&o == &l || o.kind != Literal::Kind::Positive)
                continue;
            for (const auto &a : o.atom.args)
                if (a.kind == Expr::Kind::Var && !isB(bound, a.var) &&
                    std::find(inner.begin(), inner.end(), a.var) != inner.end())
                    ok = false;
        }
        return ok;
    }

    bool Compiler::atomReady(const Literal &l, const Body &b, const std::vector<int> &remaining, std::vector<bool> &bound)
    {
        if (l.kind != Literal::Kind::Positive)
            return false;
        if (!kb.hosts.count(l.atom.pred))
            return true;
        bool wait = false;
        for (std::size_t r2 = 0; r2 < remaining.size() && !wait; ++r2)
        {
            const Literal &o = *b.lits[remaining[r2]];
            if (o.kind != Literal::Kind::Positive || kb.hosts.count(o.atom.pred))
                continue;
            for (const auto &a : o.atom.args)
                for (const auto &ha : l.atom.args)
                    if (a.kind == Expr::Kind::Var && ha.kind == Expr::Kind::Var && a.var == ha.var && !isB(bound, a.var))
                        wait = true;
        }
        return !wait;
    }

    Op Compiler::compileLiteral(const Body &b, int pos, std::vector<bool> &bound)
    {
        const Literal &l = *b.lits[pos];
        switch (l.kind)
        {
            case Literal::Kind::Positive:
                return compileAtom(b, pos, bound);
            case Literal::Kind::Negative:
            {
                Op op;
                op.kind = Op::Kind::Negation;
                op.rel = kb.relId.at(l.atom.pred);
                op.args = args(l.atom, bound, true, op.mask);
                finishAtomOp(op, l.atom.args.size());
                return op;
            }
            case Literal::Kind::Compare:
                return compileComparison(l, bound);
            case Literal::Kind::Aggregate:
                break;
        }
        return compileAggregate(b, pos, bound);
    }

    Op Compiler::compileAtom(const Body &b, int pos, std::vector<bool> &bound)
    {
        const Literal &l = *b.lits[pos];
        Op op;
        auto h = kb.hosts.find(l.atom.pred);
        if (h != kb.hosts.end())
        {
            op.kind = Op::Kind::Host;
            op.host = static_cast<std::uint32_t>(std::distance(kb.hosts.begin(), h));
            op.args = args(l.atom, bound, false, op.mask);
            return op;
        }
        op.kind = Op::Kind::Scan;
        op.rel = kb.relId.at(l.atom.pred);
        op.args = args(l.atom, bound, false, op.mask);
        finishAtomOp(op, l.atom.args.size());
        if (b.scc && b.scc->count(op.rel) && b.deltaPos >= 0)
            op.range = pos == b.deltaPos ? Range::Delta : pos < b.deltaPos ? Range::Old : Range::All;
        if (b.matchIdx)
            op.matchSlot = (*b.matchIdx)[pos];
        return op;
    }

    Op Compiler::compileComparison(const Literal &l, std::vector<bool> &bound)
    {
        Op op;
        bool lb = allBound(l.lhs, bound), rb = allBound(l.rhs, bound);
        if (lb && rb)
        {
            op.kind = Op::Kind::Compare;
            op.cmp = l.cmpOp == "!=" ? '!' : l.cmpOp == "<=" ? 'l' : l.cmpOp == ">=" ? 'g' : l.cmpOp[0];
            op.lhs = expr(l.lhs);
            op.rhs = expr(l.rhs);
            return op;
        }
        // ?y = expr with ?y unbound: an assignment
        op.kind = Op::Kind::Assign;
        const Expr &target = lb ? l.rhs : l.lhs;
        op.target = slot(target.var);
        op.rhs = expr(lb ? l.lhs : l.rhs);
        ensure(bound);
        bound[op.target] = true;
        return op;
    }

    Op Compiler::compileAggregate(const Body &b, int pos, std::vector<bool> &bound)
    {
        const Literal &l = *b.lits[pos];
        Op op;
        op.kind = Op::Kind::Aggregate;
        op.aggOp = l.aggOp;
        std::vector<std::string> inner;
        for (const auto &a : l.aggBody)
            literalVars(a, inner);
        // group variables: those of its body that also occur outside it
        std::set<std::string> o = b.outside;
        for (int k = 0; k < static_cast<int>(b.lits.size()); ++k)
            if (k != pos)
            {
                std::vector<std::string> vs;
                literalVars(*b.lits[k], vs);
                o.insert(vs.begin(), vs.end());
            }
        std::vector<bool> innerBound = bound;
        std::set<std::uint32_t> seen;
        for (const auto &v : inner)
        {
            std::uint32_t s = slot(v);
            ensure(bound);
            ensure(innerBound);
            if (bound[s] || !seen.insert(s).second)
                continue;
            if (o.count(v))
                op.groupFree.push_back(s);
            else
                op.local.push_back(s);
        }
        std::vector<const Literal *> sub;
        for (const auto &a : l.aggBody)
            sub.push_back(&a);
        op.sub = plan(sub, innerBound, -1, nullptr, nullptr, {});
        op.aggTarget = -1;
        if (!l.aggTarget.empty())
        {
            std::uint32_t ts = slot(l.aggTarget);
            for (std::size_t k = 0; k < op.groupFree.size(); ++k)
                if (op.groupFree[k] == ts)
                    op.aggTarget = static_cast<int>(k);
            for (std::size_t k = 0; k < op.local.size(); ++k)
                if (op.local[k] == ts)
                    op.aggTarget = static_cast<int>(op.groupFree.size() + k);
        }
        op.target = slot(l.resultVar);
        ensure(bound);
        bound[op.target] = true;
        for (auto s : op.groupFree)
            bound[s] = true;
        return op;
    }

    namespace
    {
        /** A rule's full plan, and one delta plan per body atom of its own component (semi-naive). */
        CompiledRule compileRule(KnowledgeBase::Impl &kb, std::size_t i, const std::set<std::uint32_t> &scc)
        {
            const Clause &c = kb.rules[i].clause;
            CompiledRule cr;
            cr.src = static_cast<int>(i);
            cr.headRel = kb.relId[c.head.pred];
            Compiler cc{kb, cr, {}};
            std::vector<const Literal *> body;
            std::vector<int> matchIdx;
            for (const auto &l : c.body)
            {
                body.push_back(&l);
                bool rel = l.kind == Literal::Kind::Positive && !kb.hosts.count(l.atom.pred);
                matchIdx.push_back(rel ? cr.nmatch++ : -1);
            }
            std::set<std::string> outside;
            {
                std::vector<std::string> vs;
                for (const auto &a : c.head.args)
                    exprVars(a, vs);
                outside.insert(vs.begin(), vs.end());
            }
            std::vector<bool> bound;
            cr.full = cc.plan(body, bound, -1, &scc, &matchIdx, outside);
            for (int k = 0; k < static_cast<int>(body.size()); ++k)
            {
                const Literal &l = *body[k];
                if (l.kind == Literal::Kind::Positive && !kb.hosts.count(l.atom.pred) && scc.count(kb.relId[l.atom.pred]))
                {
                    std::vector<bool> b2;
                    cr.deltas.push_back(cc.plan(body, b2, k, &scc, &matchIdx, outside));
                }
            }
            for (const auto &a : c.head.args)
            {
                if (a.kind == Expr::Kind::Const)
                    cr.head.push_back({ArgSpec::Const, kb.values.intern(a.value)});
                else
                    cr.head.push_back({ArgSpec::Bound, cc.slot(a.var)});
            }
            cr.nslots = static_cast<std::uint32_t>(cc.slots.size());
            return cr;
        }
    }  // namespace

    RulesOfComponents compileRules(KnowledgeBase::Impl &kb, const Strata &strata)
    {
        RulesOfComponents rulesOf(strata.sccs.size());
        for (std::size_t i = 0; i < kb.rules.size(); ++i)
        {
            const int h = strata.node.at(kb.rules[i].clause.head.pred);
            std::set<std::uint32_t> scc;
            for (int v : strata.sccs[strata.comp[h]])
                scc.insert(kb.relId[strata.names[v]]);
            rulesOf[strata.comp[h]].push_back(kb.compiled.size());
            kb.compiled.push_back(compileRule(kb, i, scc));
        }
        return rulesOf;
    }
}  // namespace ompl_semantic::datalog::detail
