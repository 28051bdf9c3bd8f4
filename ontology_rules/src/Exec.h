#pragma once
// Internal: the executor of join plans (the ops RuleCompiler makes). Rules, constraints, queries and proofs run
// their plans through it; it is a template on what happens with each match, so that the semi-naive evaluation's
// hot loop inlines its emit step.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iterator>
#include <optional>

#include "Impl.h"

namespace ompl_semantic::datalog::detail
{
    /** The text of a value in a message: strings without their quotes. */
    inline std::string valueText(const Value &v)
    {
        return v.isString() ? v.text() : v.str();
    }

    /** The value of an arithmetic expression: an interned value, or a number computed on the way. */
    struct EV
    {
        bool computed = false;
        double num = 0;
        std::uint32_t id = 0;
    };

    /** \brief Runs a join plan over the relations of a knowledge base, binding the slots of env; matched[k] is the
        tuple the k-th relation atom matched (for provenance). */
    struct Exec
    {
        KnowledgeBase::Impl &kb;
        std::vector<std::uint32_t> env;
        std::vector<std::uint32_t> matched;
        /** The first arithmetic fault since it was cleared (an operand that is not a number, a division by zero, a
            result that is not finite), e.g. "a + 1: a is not a number"; the match that hit it derives nothing. */
        mutable std::string fault;

        std::string operandStr(const EV &e) const
        {
            if (!e.computed)
                return kb.values.values[e.id].str();
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%g", e.num);
            return buffer;
        }
        void noteFault(const std::string &what) const
        {
            if (fault.empty())
                fault = what;
        }

        bool numberOf(const EV &e, double &x) const
        {
            if (e.computed)
            {
                x = e.num;
                return true;
            }
            const Value &v = kb.values.values[e.id];
            if (!v.isNumber())
                return false;
            x = v.number();
            return true;
        }

        bool eval(const CExpr &e, EV &out) const
        {
            switch (e.kind)
            {
                case Expr::Kind::Var:
                    out.computed = false;
                    out.id = env[e.v];
                    return true;
                case Expr::Kind::Const:
                    out.computed = false;
                    out.id = e.v;
                    return true;
                case Expr::Kind::Negate:
                {
                    EV a;
                    double x;
                    if (!eval(e.kids[0], a))
                        return false;
                    if (!numberOf(a, x))
                    {
                        noteFault("-" + operandStr(a) + ": " + operandStr(a) + " is not a number");
                        return false;
                    }
                    out.computed = true;
                    out.num = -x;
                    return true;
                }
                case Expr::Kind::Binary:
                {
                    EV a, b;
                    double x, y;
                    if (!eval(e.kids[0], a) || !eval(e.kids[1], b))
                        return false;
                    const std::string op(1, e.op);
                    auto expression = [&]() { return operandStr(a) + " " + op + " " + operandStr(b); };
                    if (!numberOf(a, x) || !numberOf(b, y))
                    {
                        noteFault(expression() + ": " + operandStr(numberOf(a, x) ? b : a) + " is not a number");
                        return false;
                    }
                    out.computed = true;
                    switch (e.op)
                    {
                        case '+':
                            out.num = x + y;
                            break;
                        case '-':
                            out.num = x - y;
                            break;
                        case '*':
                            out.num = x * y;
                            break;
                        default:
                            if (y == 0.0)
                            {
                                noteFault(expression() + ": division by zero");
                                return false;
                            }
                            out.num = x / y;
                    }
                    if (!std::isfinite(out.num))
                    {
                        noteFault(expression() + ": the result is not a finite number");
                        return false;
                    }
                    return true;
                }
            }
            return false;
        }

        bool compare(const Op &op) const
        {
            EV a, b;
            if (!eval(op.lhs, a) || !eval(op.rhs, b))
                return false;
            const char c = op.cmp;
            if (!a.computed && !b.computed)
            {
                if (c == '=')
                    return a.id == b.id;
                if (c == '!')
                    return a.id != b.id;
                const Value &x = kb.values.values[a.id], &y = kb.values.values[b.id];
                if (x.kind() != y.kind())
                    return false;
                if (x.isNumber())
                    return order(c, x.number(), y.number());
                bool lt = x < y, gt = y < x;
                return c == '<' ? lt : c == 'l' ? !gt : c == '>' ? gt : !lt;
            }
            double x, y;
            if (!numberOf(a, x) || !numberOf(b, y))
                return c == '!';
            return order(c, x, y);
        }

        static bool order(char c, double x, double y)
        {
            switch (c)
            {
                case '=':
                    return x == y;
                case '!':
                    return x != y;
                case '<':
                    return x < y;
                case 'l':
                    return x <= y;
                case '>':
                    return x > y;
                default:
                    return x >= y;
            }
        }

        template <class Emit>
        void run(const std::vector<Op> &ops, std::size_t i, Emit &emit)
        {
            if (i == ops.size())
            {
                emit();
                return;
            }
            const Op &op = ops[i];
            switch (op.kind)
            {
                case Op::Kind::Scan:
                    scan(ops, i, op, emit);
                    return;
                case Op::Kind::Negation:
                    if (!exists(op))
                        run(ops, i + 1, emit);
                    return;
                case Op::Kind::Compare:
                    if (compare(op))
                        run(ops, i + 1, emit);
                    return;
                case Op::Kind::Assign:
                {
                    EV v;
                    if (!eval(op.rhs, v))
                        return;
                    env[op.target] = v.computed ? kb.values.intern(Value::number(v.num)) : v.id;
                    run(ops, i + 1, emit);
                    return;
                }
                case Op::Kind::Host:
                    host(ops, i, op, emit);
                    return;
                case Op::Kind::Aggregate:
                    aggregate(ops, i, op, emit);
                    return;
            }
        }

        void range(const Relation &r, Range k, std::uint32_t &lo, std::uint32_t &hi) const
        {
            switch (k)
            {
                case Range::All:
                    lo = 0, hi = r.allHi;
                    return;
                case Range::Old:
                    lo = 0, hi = r.deltaLo;
                    return;
                case Range::Delta:
                    lo = r.deltaLo, hi = r.deltaHi;
                    return;
            }
        }

        /** The constant and bound arguments of \a op, in argument order (relations have at most 32). */
        inline void boundKey(const Op &op, std::uint32_t *key) const
        {
            std::size_t nk = 0;
            for (const auto &a : op.args)
                if (a.kind == ArgSpec::Const)
                    key[nk++] = a.v;
                else if (a.kind == ArgSpec::Bound)
                    key[nk++] = env[a.v];
        }

        inline bool bindTuple(const Op &op, const std::uint32_t *t)
        {
            const std::size_t n = op.args.size();
            for (std::size_t k = 0; k < n; ++k)
            {
                const ArgSpec &a = op.args[k];
                switch (a.kind)
                {
                    case ArgSpec::Const:
                        if (t[k] != a.v)
                            return false;
                        break;
                    case ArgSpec::Bound:
                    case ArgSpec::Check:
                        if (t[k] != env[a.v])
                            return false;
                        break;
                    case ArgSpec::Bind:
                        env[a.v] = t[k];
                        break;
                    case ArgSpec::Ignore:
                        break;
                }
            }
            return true;
        }

        template <class Emit>
        void scan(const std::vector<Op> &ops, std::size_t i, const Op &op, Emit &emit)
        {
            Relation &r = kb.rels[op.rel];
            std::uint32_t lo = 0, hi = 0;
            range(r, op.range, lo, hi);
            if (lo >= hi)
                return;
            if (op.fullKey)
            {
                std::uint32_t key[32];
                for (std::size_t k = 0; k < op.args.size(); ++k)
                    key[k] = op.args[k].kind == ArgSpec::Const ? op.args[k].v : env[op.args[k].v];
                std::uint32_t t = r.find(key);
                if (t != NONE && t >= lo && t < hi)
                {
                    if (op.matchSlot >= 0)
                        matched[op.matchSlot] = t;
                    run(ops, i + 1, emit);
                }
                return;
            }
            if (!op.index)
            {
                for (std::uint32_t t = lo; t < hi; ++t)
                    if (bindTuple(op, r.tuple(t)))
                    {
                        if (op.matchSlot >= 0)
                            matched[op.matchSlot] = t;
                        run(ops, i + 1, emit);
                    }
                return;
            }
            Index &ix = *op.index;
            ix.catchUp(r);
            std::uint32_t key[32];
            boundKey(op, key);
            for (std::uint32_t t = ix.find(r, key); t != NONE; t = ix.next[t])
            {
                if (t >= hi)
                    continue;
                if (t < lo)
                    break;
                if (bindTuple(op, r.tuple(t)))
                {
                    if (op.matchSlot >= 0)
                        matched[op.matchSlot] = t;
                    run(ops, i + 1, emit);
                }
            }
        }

        bool exists(const Op &op)
        {
            Relation &r = kb.rels[op.rel];
            std::uint32_t key[32];
            boundKey(op, key);
            if (op.fullKey)
            {
                std::uint32_t t = r.find(key);
                return t != NONE && t < r.allHi;
            }
            if (!op.index)
                return r.allHi > 0;
            op.index->catchUp(r);
            for (std::uint32_t t = op.index->find(r, key); t != NONE; t = op.index->next[t])
                if (t < r.allHi)
                    return true;
            return false;
        }

        template <class Emit>
        void host(const std::vector<Op> &ops, std::size_t i, const Op &op, Emit &emit)
        {
            auto it = kb.hosts.begin();
            std::advance(it, op.host);
            std::vector<std::optional<Value>> args(op.args.size());
            for (std::size_t k = 0; k < op.args.size(); ++k)
            {
                const ArgSpec &a = op.args[k];
                if (a.kind == ArgSpec::Const)
                    args[k] = kb.values.values[a.v];
                else if (a.kind == ArgSpec::Bound)
                    args[k] = kb.values.values[env[a.v]];
            }
            std::vector<std::vector<Value>> res = it->second.fn(args);
            for (const auto &tuple : res)
            {
                if (tuple.size() != op.args.size())
                    throw DatalogError({{Diagnostic::Severity::Error, {}, "", "host predicate " + it->first + " returned a tuple of " +
                                                                     std::to_string(tuple.size()) + " values, expected " +
                                                                     std::to_string(op.args.size())}});
                bool ok = true;
                for (std::size_t k = 0; k < tuple.size() && ok; ++k)
                {
                    const ArgSpec &a = op.args[k];
                    if (a.kind == ArgSpec::Const || a.kind == ArgSpec::Bound)
                        ok = tuple[k] == *args[k];
                    else if (a.kind == ArgSpec::Bind)
                        env[a.v] = kb.values.intern(tuple[k]);
                    else if (a.kind == ArgSpec::Check)
                        ok = kb.values.intern(tuple[k]) == env[a.v];
                }
                if (ok)
                    run(ops, i + 1, emit);
            }
        }

        template <class Emit>
        void aggregate(const std::vector<Op> &ops, std::size_t i, const Op &op, Emit &emit)
        {
            const std::size_t ng = op.groupFree.size(), w = ng + op.local.size();
            std::vector<std::uint32_t> rows;
            std::function<void()> collect = [&]() {
                for (auto s : op.groupFree)
                    rows.push_back(env[s]);
                for (auto s : op.local)
                    rows.push_back(env[s]);
            };
            run(op.sub, 0, collect);
            const std::size_t n = w ? rows.size() / w : 0;
            std::vector<std::uint32_t> order(n);
            for (std::size_t k = 0; k < n; ++k)
                order[k] = static_cast<std::uint32_t>(k);
            auto rowLess = [&](std::uint32_t a, std::uint32_t b) {
                return std::lexicographical_compare(rows.begin() + a * w, rows.begin() + a * w + w, rows.begin() + b * w,
                                                    rows.begin() + b * w + w);
            };
            auto rowEq = [&](std::uint32_t a, std::uint32_t b) {
                return std::equal(rows.begin() + a * w, rows.begin() + a * w + w, rows.begin() + b * w);
            };
            std::sort(order.begin(), order.end(), rowLess);
            order.erase(std::unique(order.begin(), order.end(), rowEq), order.end());
            auto targetOf = [&](std::uint32_t r) -> std::uint32_t {
                return op.aggTarget >= 0 ? rows[r * w + op.aggTarget] : 0;
            };
            auto finish = [&](std::size_t b, std::size_t e) {
                // rows order[b..e) form one group
                std::uint32_t result;
                if (op.aggOp == "count")
                    result = kb.values.intern(Value::number(static_cast<double>(e - b)));
                else if (op.aggOp == "sum")
                {
                    double s = 0;
                    for (std::size_t k = b; k < e; ++k)
                    {
                        const Value &v = kb.values.values[targetOf(order[k])];
                        if (v.isNumber())
                            s += v.number();
                    }
                    result = kb.values.intern(Value::number(s));
                }
                else if (op.aggOp == "list")
                {
                    std::vector<Value> vs;
                    for (std::size_t k = b; k < e; ++k)
                        vs.push_back(kb.values.values[targetOf(order[k])]);
                    std::sort(vs.begin(), vs.end());
                    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
                    std::string s;
                    for (const auto &v : vs)
                        s += (s.empty() ? "" : ", ") + valueText(v);
                    result = kb.values.intern(Value::string(s));
                }
                else
                {
                    if (b == e)
                        return;
                    bool isMin = op.aggOp == "min";
                    std::uint32_t best = targetOf(order[b]);
                    for (std::size_t k = b + 1; k < e; ++k)
                    {
                        std::uint32_t c = targetOf(order[k]);
                        const Value &cv = kb.values.values[c], &bv = kb.values.values[best];
                        if (isMin ? cv < bv : bv < cv)
                            best = c;
                    }
                    result = best;
                }
                if (b < e)
                    for (std::size_t g = 0; g < ng; ++g)
                        env[op.groupFree[g]] = rows[order[b] * w + g];
                env[op.target] = result;
                run(ops, i + 1, emit);
            };
            if (ng == 0)
            {
                finish(0, order.size());
                return;
            }
            std::size_t b = 0;
            while (b < order.size())
            {
                std::size_t e = b + 1;
                while (e < order.size() &&
                       std::equal(rows.begin() + order[b] * w, rows.begin() + order[b] * w + ng, rows.begin() + order[e] * w))
                    ++e;
                finish(b, e);
                b = e;
            }
        }
    };
}  // namespace ompl_semantic::datalog::detail
