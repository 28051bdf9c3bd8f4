// Checks (unknown predicates, arity, types, safety, stratification), compilation to join plans,
// semi-naive evaluation, constraints, cardinality checks, queries and proofs.
#include <filesystem>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <functional>

#include "Impl.h"

namespace ompl_semantic::datalog
{
    using namespace detail;
    using Severity = Diagnostic::Severity;

    namespace
    {
        bool isAnon(const std::string &v)
        {
            return v.rfind("_#", 0) == 0;
        }

        std::size_t editDistance(const std::string &a, const std::string &b)
        {
            std::vector<std::size_t> d(b.size() + 1);
            for (std::size_t j = 0; j <= b.size(); ++j)
                d[j] = j;
            for (std::size_t i = 1; i <= a.size(); ++i)
            {
                std::size_t prev = d[0];
                d[0] = i;
                for (std::size_t j = 1; j <= b.size(); ++j)
                {
                    std::size_t cur = d[j];
                    d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
                    prev = cur;
                }
            }
            return d[b.size()];
        }

        std::string valueText(const Value &v)
        {
            return v.isString() ? v.text() : v.str();
        }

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
            KnowledgeBase::Impl &kb;
            std::map<std::string, PInfo> preds;
            std::vector<Diagnostic> &out;

            void err(const SourceLocation &l, const std::string &m, const std::string &id)
            {
                out.push_back({Severity::Error, l, id, m});
            }

            void define(const std::string &p, std::size_t arity, const SourceLocation &loc, const std::string &id)
            {
                if (kb.hosts.count(p))
                {
                    err(loc, "cannot define facts or rules for host predicate " + p, id);
                    return;
                }
                auto it = preds.find(p);
                if (it == preds.end())
                {
                    PInfo pi;
                    pi.arity = arity;
                    pi.types.assign(arity, Type::Any);
                    pi.loc = loc;
                    preds.emplace(p, pi);
                }
                else if (it->second.arity != arity)
                    arityError(p, arity, it->second, loc, id);
            }

            void arityError(const std::string &p, std::size_t arity, const PInfo &pi, const SourceLocation &loc,
                            const std::string &id)
            {
                err(loc,
                    "arity mismatch: " + p + " used with " + std::to_string(arity) + " argument" + (arity == 1 ? "" : "s") +
                        ", but " + (pi.declared ? "declared" : "first used") + " with " + std::to_string(pi.arity) +
                        (pi.loc.file.empty() ? "" : " at " + pi.loc.str()),
                    id);
            }

            std::string suggestion(const std::string &p)
            {
                std::string best;
                std::size_t bd = 3;
                for (const auto &kv : preds)
                {
                    std::size_t d = editDistance(p, kv.first);
                    if (d < bd)
                        bd = d, best = kv.first;
                }
                for (const auto &kv : kb.hosts)
                {
                    std::size_t d = editDistance(p, kv.first);
                    if (d < bd)
                        bd = d, best = kv.first;
                }
                return best.empty() ? "" : " (did you mean '" + best + "'?)";
            }

            /** Returns false if the atom's predicate is unknown or its arity wrong. */
            bool use(const Atom &a, const std::string &id, bool allowHost)
            {
                auto h = kb.hosts.find(a.pred);
                if (h != kb.hosts.end())
                {
                    if (!allowHost)
                    {
                        err(a.loc, "host predicate " + a.pred + " cannot be negated or aggregated over directly", id);
                        return false;
                    }
                    if (h->second.arity != a.args.size())
                    {
                        err(a.loc,
                            "arity mismatch: host predicate " + a.pred + " takes " + std::to_string(h->second.arity) +
                                " arguments, used with " + std::to_string(a.args.size()),
                            id);
                        return false;
                    }
                    return true;
                }
                auto it = preds.find(a.pred);
                if (it == preds.end())
                {
                    err(a.loc, "unknown predicate " + a.pred + "/" + std::to_string(a.args.size()) + suggestion(a.pred), id);
                    return false;
                }
                if (it->second.arity != a.args.size())
                {
                    arityError(a.pred, a.args.size(), it->second, a.loc, id);
                    return false;
                }
                return true;
            }

            using VarTypes = std::map<std::string, std::pair<Type, std::string>>;

            void typeAtom(const Atom &a, VarTypes &vt, const std::string &id)
            {
                auto it = preds.find(a.pred);
                if (it == preds.end() || it->second.arity != a.args.size())
                    return;
                for (std::size_t i = 0; i < a.args.size(); ++i)
                {
                    Type t = it->second.types[i];
                    if (t == Type::Any)
                        continue;
                    const Expr &e = a.args[i];
                    std::string where = a.pred + " argument " + std::to_string(i + 1);
                    if (e.kind == Expr::Kind::Const)
                    {
                        if (!valueHasType(e.value, t))
                            err(e.loc, "type mismatch: " + where + " must be " + typeName(t) + ", found " + e.value.str(), id);
                    }
                    else if (e.kind == Expr::Kind::Var && !isAnon(e.var))
                    {
                        auto v = vt.find(e.var);
                        if (v == vt.end())
                            vt[e.var] = {t, where};
                        else if (v->second.first != t)
                            err(e.loc,
                                "type mismatch: variable ?" + e.var + " is used as " + typeName(v->second.first) + " (" +
                                    v->second.second + ") and as " + typeName(t) + " (" + where + ")",
                                id);
                    }
                }
            }

            void typeBody(const std::vector<Literal> &body, VarTypes &vt, const std::string &id)
            {
                for (const auto &l : body)
                {
                    if (l.kind == Literal::Kind::Positive || l.kind == Literal::Kind::Negative)
                        typeAtom(l.atom, vt, id);
                    else if (l.kind == Literal::Kind::Aggregate)
                        typeBody(l.aggBody, vt, id);
                }
            }

            bool useBody(const std::vector<Literal> &body, const std::string &id)
            {
                bool ok = true;
                for (const auto &l : body)
                {
                    if (l.kind == Literal::Kind::Positive)
                        ok = use(l.atom, id, true) && ok;
                    else if (l.kind == Literal::Kind::Negative)
                        ok = use(l.atom, id, false) && ok;
                    else if (l.kind == Literal::Kind::Aggregate)
                        ok = useBody(l.aggBody, id) && ok;
                }
                return ok;
            }
        };

        /** Variables bound by a body: positive atoms, aggregates (result and group), assignments. */
        void boundVars(const std::vector<Literal> &body, const std::set<std::string> &outside, std::set<std::string> &bound)
        {
            for (const auto &l : body)
            {
                if (l.kind == Literal::Kind::Positive)
                    for (const auto &a : l.atom.args)
                        if (a.kind == Expr::Kind::Var)
                            bound.insert(a.var);
                if (l.kind == Literal::Kind::Aggregate)
                {
                    bound.insert(l.resultVar);
                    std::set<std::string> inner;
                    boundVars(l.aggBody, {}, inner);
                    for (const auto &v : inner)
                        if (outside.count(v))
                            bound.insert(v);
                }
            }
            bool changed = true;
            while (changed)
            {
                changed = false;
                for (const auto &l : body)
                {
                    if (l.kind != Literal::Kind::Compare || l.cmpOp != "=")
                        continue;
                    for (int side = 0; side < 2; ++side)
                    {
                        const Expr &a = side ? l.rhs : l.lhs, &b = side ? l.lhs : l.rhs;
                        if (a.kind != Expr::Kind::Var || bound.count(a.var))
                            continue;
                        std::vector<std::string> vs;
                        exprVars(b, vs);
                        bool all = true;
                        for (const auto &v : vs)
                            all = all && bound.count(v);
                        if (all)
                            bound.insert(a.var), changed = true;
                    }
                }
            }
        }

        /** Variables of the body literals other than \a self, plus the head's. */
        std::set<std::string> varsOutside(const std::vector<Literal> &body, const Literal *self, const Atom *head)
        {
            std::set<std::string> s;
            std::vector<std::string> vs;
            if (head)
                for (const auto &a : head->args)
                    exprVars(a, vs);
            for (const auto &l : body)
                if (&l != self)
                    literalVars(l, vs);
            s.insert(vs.begin(), vs.end());
            return s;
        }

        void checkSafety(const std::vector<Literal> &body, const Atom *head, const std::set<std::string> &outerBound,
                         const std::set<std::string> &outside, const std::string &id, std::vector<Diagnostic> &out)
        {
            std::set<std::string> bound = outerBound;
            std::set<std::string> outsideAll = outside;
            std::vector<std::string> tmp;
            if (head)
                for (const auto &a : head->args)
                    exprVars(a, tmp);
            for (const auto &l : body)
                literalVars(l, tmp);
            // group variables of an aggregate: its body's variables that also occur outside it
            for (const auto &l : body)
                if (l.kind == Literal::Kind::Aggregate)
                {
                    std::set<std::string> o = varsOutside(body, &l, head);
                    o.insert(outside.begin(), outside.end());
                    std::set<std::string> inner;
                    boundVars(l.aggBody, {}, inner);
                    for (const auto &v : inner)
                        if (o.count(v))
                            bound.insert(v);
                }
            boundVars(body, {}, bound);
            auto report = [&](const SourceLocation &loc, const std::string &m) {
                out.push_back({Severity::Error, loc, id, m});
            };
            if (head)
                for (const auto &a : head->args)
                {
                    if (a.kind != Expr::Kind::Var)
                        continue;
                    if (isAnon(a.var))
                        report(a.loc, "unsafe variable: '_' in the head of a rule");
                    else if (!bound.count(a.var))
                        report(a.loc, "unsafe variable: ?" + a.var + " appears in the head but in no positive body atom");
                }
            for (const auto &l : body)
            {
                std::vector<std::string> vs;
                if (l.kind == Literal::Kind::Negative)
                {
                    for (const auto &a : l.atom.args)
                        if (a.kind == Expr::Kind::Var && !isAnon(a.var) && !bound.count(a.var))
                            report(a.loc, "unsafe variable: ?" + a.var + " in negated atom " + literalStr(l) +
                                              " is bound by no positive atom");
                }
                else if (l.kind == Literal::Kind::Compare)
                {
                    exprVars(l.lhs, vs);
                    exprVars(l.rhs, vs);
                    for (const auto &v : vs)
                        if (isAnon(v) || !bound.count(v))
                        {
                            report(l.loc, "unsafe variable: ?" + (isAnon(v) ? std::string("_") : v) + " in comparison " +
                                              literalStr(l) + " is bound by no positive atom");
                            break;
                        }
                }
                else if (l.kind == Literal::Kind::Aggregate)
                {
                    std::set<std::string> o = varsOutside(body, &l, head);
                    std::set<std::string> innerBound;
                    for (const auto &v : bound)
                        if (o.count(v))
                            innerBound.insert(v);
                    checkSafety(l.aggBody, nullptr, innerBound, {}, id, out);
                    std::set<std::string> ib = innerBound;
                    boundVars(l.aggBody, {}, ib);
                    if (!l.aggTarget.empty() && !ib.count(l.aggTarget))
                        report(l.loc, "unsafe variable: aggregated variable ?" + l.aggTarget +
                                          " is bound by no positive atom of the aggregate");
                    if (o.count(l.resultVar) && ib.count(l.resultVar) && !isAnon(l.resultVar))
                    {
                        std::set<std::string> inner;
                        boundVars(l.aggBody, {}, inner);
                        if (inner.count(l.resultVar))
                            report(l.loc, "aggregate result ?" + l.resultVar + " also occurs inside the aggregate");
                    }
                }
            }
        }

        // ---- execution ----
        struct EV
        {
            bool computed = false;
            double num = 0;
            std::uint32_t id = 0;
        };
    }  // namespace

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
                    throw DatalogError({{Severity::Error, {}, "", "host predicate " + it->first + " returned a tuple of " +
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

    namespace
    {
        /** Compiles a body into a join plan. */
        struct Compiler
        {
            KnowledgeBase::Impl &kb;
            CompiledRule &cr;
            std::map<std::string, std::uint32_t> slots;
            std::vector<Diagnostic> *diags = nullptr;

            std::uint32_t slot(const std::string &v)
            {
                auto it = slots.find(v);
                if (it != slots.end())
                    return it->second;
                auto s = static_cast<std::uint32_t>(slots.size());
                slots[v] = s;
                cr.slotNames.push_back(v);
                return s;
            }

            CExpr expr(const Expr &e)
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

            bool isB(std::vector<bool> &bound, const std::string &v)
            {
                std::uint32_t s = slot(v);
                ensure(bound);
                return bound[s];
            }

            bool allBound(const Expr &e, std::vector<bool> &bound)
            {
                std::vector<std::string> vs;
                exprVars(e, vs);
                for (const auto &v : vs)
                    if (!isB(bound, v))
                        return false;
                return true;
            }

            void ensure(std::vector<bool> &bound)
            {
                if (bound.size() < slots.size() + 64)
                    bound.resize(slots.size() + 64, false);
            }

            std::vector<ArgSpec> args(const Atom &a, std::vector<bool> &bound, bool negation, std::uint32_t &mask)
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

            std::uint32_t relOf(const std::string &p)
            {
                return kb.relId.at(p);
            }

            void finishAtomOp(Op &op, std::size_t arity)
            {
                Relation &r = kb.rels[op.rel];
                std::uint32_t full = arity >= 32 ? 0xffffffffu : ((1u << arity) - 1);
                op.fullKey = arity > 0 && op.mask == full;
                if (!op.fullKey && op.mask != 0)
                    op.index = r.index(op.mask);
            }

            /** lits: body literals with their positions (for ranges / provenance). */
            std::vector<Op> plan(const std::vector<const Literal *> &body, std::vector<bool> &bound, int deltaPos,
                                 const std::set<std::uint32_t> *scc, const std::vector<int> *matchIdx,
                                 const std::set<std::string> &outside)
            {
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
                    int pick = -1;
                    // 1. filters that are ready
                    for (std::size_t r = 0; r < remaining.size() && pick < 0; ++r)
                    {
                        const Literal &l = *body[remaining[r]];
                        if (l.kind == Literal::Kind::Negative)
                        {
                            bool ok = true;
                            for (const auto &a : l.atom.args)
                                if (a.kind == Expr::Kind::Var && !isAnon(a.var) && !isB(bound, a.var))
                                    ok = false;
                            if (ok)
                                pick = static_cast<int>(r);
                        }
                        else if (l.kind == Literal::Kind::Compare)
                        {
                            bool lb = allBound(l.lhs, bound), rb = allBound(l.rhs, bound);
                            if ((lb && rb) || (l.cmpOp == "=" && ((lb && l.rhs.kind == Expr::Kind::Var) ||
                                                                  (rb && l.lhs.kind == Expr::Kind::Var))))
                                pick = static_cast<int>(r);
                        }
                        else if (l.kind == Literal::Kind::Aggregate)
                        {
                            // ready when its group variables bound by other positive literals are bound
                            bool ok = true;
                            std::vector<std::string> inner;
                            for (const auto &b : l.aggBody)
                                literalVars(b, inner);
                            for (std::size_t r2 = 0; r2 < remaining.size(); ++r2)
                            {
                                const Literal &o = *body[remaining[r2]];
                                if (&o == &l || o.kind != Literal::Kind::Positive)
                                    continue;
                                for (const auto &a : o.atom.args)
                                    if (a.kind == Expr::Kind::Var && !isB(bound, a.var) &&
                                        std::find(inner.begin(), inner.end(), a.var) != inner.end())
                                        ok = false;
                            }
                            if (ok)
                                pick = static_cast<int>(r);
                        }
                    }
                    // 2. the next positive atom; host predicates wait for relation atoms that bind their inputs
                    for (std::size_t r = 0; r < remaining.size() && pick < 0; ++r)
                    {
                        const Literal &l = *body[remaining[r]];
                        if (l.kind != Literal::Kind::Positive)
                            continue;
                        if (kb.hosts.count(l.atom.pred))
                        {
                            bool wait = false;
                            for (std::size_t r2 = 0; r2 < remaining.size() && !wait; ++r2)
                            {
                                const Literal &o = *body[remaining[r2]];
                                if (o.kind != Literal::Kind::Positive || kb.hosts.count(o.atom.pred))
                                    continue;
                                for (const auto &a : o.atom.args)
                                    for (const auto &ha : l.atom.args)
                                        if (a.kind == Expr::Kind::Var && ha.kind == Expr::Kind::Var && a.var == ha.var &&
                                            !isB(bound, a.var))
                                            wait = true;
                            }
                            if (wait)
                                continue;
                        }
                        pick = static_cast<int>(r);
                    }
                    if (pick < 0)
                        pick = 0;  // unsafe bodies were rejected by the checker
                    int pos = remaining[pick];
                    remaining.erase(remaining.begin() + pick);
                    const Literal &l = *body[pos];
                    Op op;
                    switch (l.kind)
                    {
                        case Literal::Kind::Positive:
                        {
                            auto h = kb.hosts.find(l.atom.pred);
                            if (h != kb.hosts.end())
                            {
                                op.kind = Op::Kind::Host;
                                op.host = static_cast<std::uint32_t>(std::distance(kb.hosts.begin(), h));
                                op.args = args(l.atom, bound, false, op.mask);
                                break;
                            }
                            op.kind = Op::Kind::Scan;
                            op.rel = relOf(l.atom.pred);
                            op.args = args(l.atom, bound, false, op.mask);
                            finishAtomOp(op, l.atom.args.size());
                            if (scc && scc->count(op.rel) && deltaPos >= 0)
                                op.range = pos == deltaPos ? Range::Delta : pos < deltaPos ? Range::Old : Range::All;
                            if (matchIdx)
                                op.matchSlot = (*matchIdx)[pos];
                            break;
                        }
                        case Literal::Kind::Negative:
                            op.kind = Op::Kind::Negation;
                            op.rel = relOf(l.atom.pred);
                            op.args = args(l.atom, bound, true, op.mask);
                            finishAtomOp(op, l.atom.args.size());
                            break;
                        case Literal::Kind::Compare:
                        {
                            bool lb = allBound(l.lhs, bound), rb = allBound(l.rhs, bound);
                            if (lb && rb)
                            {
                                op.kind = Op::Kind::Compare;
                                op.cmp = l.cmpOp == "!=" ? '!' : l.cmpOp == "<=" ? 'l' : l.cmpOp == ">=" ? 'g' : l.cmpOp[0];
                                op.lhs = expr(l.lhs);
                                op.rhs = expr(l.rhs);
                            }
                            else
                            {
                                op.kind = Op::Kind::Assign;
                                const Expr &target = lb ? l.rhs : l.lhs;
                                op.target = slot(target.var);
                                op.rhs = expr(lb ? l.lhs : l.rhs);
                                ensure(bound);
                                bound[op.target] = true;
                            }
                            break;
                        }
                        case Literal::Kind::Aggregate:
                        {
                            op.kind = Op::Kind::Aggregate;
                            op.aggOp = l.aggOp;
                            std::vector<std::string> inner;
                            for (const auto &b : l.aggBody)
                                literalVars(b, inner);
                            std::set<std::string> o = outside;
                            for (int k = 0; k < static_cast<int>(body.size()); ++k)
                                if (k != pos)
                                {
                                    std::vector<std::string> vs;
                                    literalVars(*body[k], vs);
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
                            for (const auto &b : l.aggBody)
                                sub.push_back(&b);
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
                            break;
                        }
                    }
                    ops.push_back(std::move(op));
                }
                return ops;
            }
        };

        std::string tupleStr(const KnowledgeBase::Impl &kb, const Relation &r, std::uint32_t t)
        {
            std::string s = r.name + "(";
            const std::uint32_t *tp = r.tuple(t);
            for (std::uint32_t k = 0; k < r.arity; ++k)
                s += (k ? ", " : "") + kb.values.values[tp[k]].str();
            return s + ")";
        }

        std::string exprSub(const Expr &e, const std::map<std::string, Value> &b)
        {
            if (e.kind == Expr::Kind::Var)
            {
                auto it = b.find(e.var);
                return it != b.end() ? it->second.str() : exprStr(e);
            }
            if (e.kind == Expr::Kind::Const)
                return e.value.str();
            if (e.kind == Expr::Kind::Negate)
                return "-(" + exprSub(e.kids[0], b) + ")";
            return exprSub(e.kids[0], b) + " " + e.op + " " + exprSub(e.kids[1], b);
        }

        std::string literalSub(const Literal &l, const std::map<std::string, Value> &b)
        {
            auto atomSub = [&](const Atom &a) {
                std::string s = a.pred + "(";
                for (std::size_t i = 0; i < a.args.size(); ++i)
                    s += (i ? ", " : "") + exprSub(a.args[i], b);
                return s + ")";
            };
            switch (l.kind)
            {
                case Literal::Kind::Positive:
                    return atomSub(l.atom);
                case Literal::Kind::Negative:
                    return "not " + atomSub(l.atom);
                case Literal::Kind::Compare:
                    return exprSub(l.lhs, b) + " " + l.cmpOp + " " + exprSub(l.rhs, b);
                case Literal::Kind::Aggregate:
                {
                    std::string s = exprSub([&] {
                        Expr e;
                        e.kind = Expr::Kind::Var;
                        e.var = l.resultVar;
                        return e;
                    }(), b) + " = " + l.aggOp + (l.aggTarget.empty() ? "" : " ?" + l.aggTarget) + " { ";
                    for (std::size_t i = 0; i < l.aggBody.size(); ++i)
                        s += (i ? ", " : "") + literalSub(l.aggBody[i], b);
                    return s + " }";
                }
            }
            return {};
        }
    }  // namespace

    // ---------------------------------------------------------------------------------------------
    void KnowledgeBase::Impl::evaluate()
    {
        diags.resize(loadDiagCount);
        evaluated = false;
        std::vector<Diagnostic> found;
        Checker ck{*this, {}, found};
        // predicate table: declarations, then definitions (heads, facts), then uses
        for (const auto &kv : decls)
        {
            PInfo pi;
            pi.arity = kv.second.types.size();
            pi.types = kv.second.types;
            pi.loc = kv.second.loc;
            pi.declared = true;
            if (hosts.count(kv.first))
                ck.err(kv.second.loc, "relation " + kv.first + " has the name of a host predicate", "");
            else
                ck.preds[kv.first] = pi;
        }
        auto ruleName = [&](std::size_t i) { return rules[i].id; };
        std::unordered_map<std::string, std::size_t> seen;  // predicate -> index of its first fact
        for (std::size_t i = 0; i < rules.size(); ++i)
            ck.define(rules[i].clause.head.pred, rules[i].clause.head.args.size(), rules[i].clause.head.loc, ruleName(i));
        {
            // facts are many: define each predicate once (from its first fact)

            for (const auto &f : facts)
            {
                if (seen.count(f.pred))
                    continue;
                ck.define(f.pred, f.args.size(), sources[f.source], "");
                seen[f.pred] = static_cast<std::size_t>(&f - facts.data());
            }
        }
        std::unordered_map<std::string, const PInfo *> predOf;  // (the map is not modified below)
        for (const auto &kv : ck.preds)
            predOf[kv.first] = &kv.second;
        // fact types (and arity errors of every fact, not only the first of its predicate)
        for (const auto &f : facts)
        {
            auto it = predOf.find(f.pred);
            if (it == predOf.end() || it->second->arity != f.args.size())
            {
                if (it != predOf.end() && seen[f.pred] != static_cast<std::size_t>(&f - facts.data()))
                    ck.define(f.pred, f.args.size(), sources[f.source], "");
                continue;
            }
            for (std::size_t k = 0; k < f.args.size(); ++k)
                if (!valueHasType(f.args[k], it->second->types[k]))
                    ck.err(sources[f.source],
                           "type mismatch: " + f.pred + " argument " + std::to_string(k + 1) + " must be " +
                               typeName(it->second->types[k]) + ", found " + f.args[k].str(),
                           "");
        }
        std::vector<bool> ruleOk(rules.size(), true);
        for (std::size_t i = 0; i < rules.size(); ++i)
        {
            const Clause &c = rules[i].clause;
            std::size_t before = found.size();
            ck.useBody(c.body, ruleName(i));
            Checker::VarTypes vt;
            ck.typeAtom(c.head, vt, ruleName(i));
            ck.typeBody(c.body, vt, ruleName(i));
            checkSafety(c.body, &c.head, {}, {}, ruleName(i), found);
            if (c.head.args.size() > 32)
                ck.err(c.head.loc, "relations have at most 32 arguments", ruleName(i));
            ruleOk[i] = found.size() == before;
        }
        for (const auto &c : constraints)
        {
            ck.useBody(c.body, c.id);
            Checker::VarTypes vt;
            ck.typeBody(c.body, vt, c.id);
            std::vector<std::string> vs;
            for (const auto &l : c.body)
                literalVars(l, vs);
            checkSafety(c.body, nullptr, {}, {}, c.id, found);
        }
        for (const auto &q : queries)
        {
            std::vector<Literal> body;
            ParseError pe;
            parseBody(q.text, [&](std::size_t) { return q.location; }, body, pe);
            ck.useBody(body, q.id);
        }
        for (const auto &r : restrictions)
        {
            auto it = ck.preds.find(r.prop);
            if (it == ck.preds.end())
                ck.err(r.loc, "unknown predicate " + r.prop + "/2 in a restriction of class " + r.cls + ck.suggestion(r.prop),
                       "");
            else if (it->second.arity != 2)
                ck.err(r.loc, "restriction of class " + r.cls + " on " + r.prop + ", which is not binary", "");
        }

        // ---- stratification: SCCs of the dependency graph head -> body ----
        std::vector<std::string> names;
        std::map<std::string, int> node;
        for (const auto &kv : ck.preds)
        {
            node[kv.first] = static_cast<int>(names.size());
            names.push_back(kv.first);
        }
        struct Edge
        {
            int to;
            bool negative;
            std::size_t rule;
            const Literal *lit;
        };
        std::vector<std::vector<Edge>> g(names.size());
        std::function<void(int, const std::vector<Literal> &, bool, std::size_t)> addEdges =
            [&](int h, const std::vector<Literal> &body, bool neg, std::size_t ri) {
                for (const auto &l : body)
                {
                    if (l.kind == Literal::Kind::Aggregate)
                    {
                        addEdges(h, l.aggBody, true, ri);
                        continue;
                    }
                    if (l.kind != Literal::Kind::Positive && l.kind != Literal::Kind::Negative)
                        continue;
                    auto it = node.find(l.atom.pred);
                    if (it == node.end())
                        continue;
                    g[h].push_back({it->second, neg || l.kind == Literal::Kind::Negative, ri, &l});
                }
            };
        for (std::size_t i = 0; i < rules.size(); ++i)
        {
            auto it = node.find(rules[i].clause.head.pred);
            if (it != node.end())
                addEdges(it->second, rules[i].clause.body, false, i);
        }
        // Tarjan (iterative enough for our sizes: recursion depth = number of predicates)
        std::vector<int> idx(names.size(), -1), low(names.size(), 0), comp(names.size(), -1);
        std::vector<bool> onStack(names.size(), false);
        std::vector<int> stack;
        std::vector<std::vector<int>> sccs;
        int counter = 0;
        std::function<void(int)> strong = [&](int v) {
            idx[v] = low[v] = counter++;
            stack.push_back(v);
            onStack[v] = true;
            for (const auto &e : g[v])
            {
                if (idx[e.to] < 0)
                {
                    strong(e.to);
                    low[v] = std::min(low[v], low[e.to]);
                }
                else if (onStack[e.to])
                    low[v] = std::min(low[v], idx[e.to]);
            }
            if (low[v] == idx[v])
            {
                std::vector<int> c;
                int w;
                do
                {
                    w = stack.back();
                    stack.pop_back();
                    onStack[w] = false;
                    comp[w] = static_cast<int>(sccs.size());
                    c.push_back(w);
                } while (w != v);
                sccs.push_back(c);
            }
        };
        for (int v = 0; v < static_cast<int>(names.size()); ++v)
            if (idx[v] < 0)
                strong(v);
        for (int v = 0; v < static_cast<int>(names.size()); ++v)
            for (const auto &e : g[v])
                if (e.negative && comp[e.to] == comp[v])
                {
                    // path e.to -> ... -> v inside the component
                    std::vector<int> prev(names.size(), -2);
                    std::vector<int> queue{e.to};
                    prev[e.to] = -1;
                    for (std::size_t q = 0; q < queue.size() && prev[v] == -2; ++q)
                        for (const auto &f : g[queue[q]])
                            if (comp[f.to] == comp[v] && prev[f.to] == -2)
                                prev[f.to] = queue[q], queue.push_back(f.to);
                    std::vector<int> path;
                    for (int x = v; x != -1 && x != -2; x = prev[x])
                        path.push_back(x);
                    if (v == e.to)
                        path = {v};
                    std::reverse(path.begin(), path.end());
                    std::string cycle = names[v];
                    for (int x : path)
                        cycle += " -> " + names[x];
                    bool agg = e.lit->kind == Literal::Kind::Positive;
                    ck.err(e.lit->loc,
                           std::string(agg ? "aggregation" : "negation") + " in a recursive cycle: " + cycle + " (" +
                               names[v] + " depends " + (agg ? "through an aggregate" : "negatively") + " on " +
                               names[e.to] + ")",
                           rules[e.rule].id);
                }

        for (auto &d : found)
            diags.push_back(d);
        bool anyError = false;
        for (const auto &d : diags)
            anyError = anyError || d.severity == Severity::Error;
        if (anyError)
            return;

        // ---- build relations and base facts ----
        values = Interner();
        rels.clear();
        relId.clear();
        compiled.clear();
        provData.clear();
        derived = 0;
        evaluationStart = std::chrono::steady_clock::now();
        // The default time budget grows with the input (3 s, plus 20 us per base fact): a large model's program
        // is not stopped for its size, while a small program that never terminates still ends in seconds.
        if (!timeLimitSet)
            timeLimit = 3.0 + 20e-6 * static_cast<double>(facts.size());

        nextMemoryCheck = 1u << 14;
        for (const auto &name : names)
        {
            Relation r;
            r.name = name;
            r.arity = static_cast<std::uint32_t>(ck.preds[name].arity);
            r.types = ck.preds[name].types;
            relId[name] = static_cast<std::uint32_t>(rels.size());
            rels.push_back(std::move(r));
        }
        std::vector<std::uint32_t> tmp;
        for (const auto &f : facts)
        {
            Relation &r = rels[relId[f.pred]];
            tmp.clear();
            for (const auto &v : f.args)
                tmp.push_back(values.intern(v));
            std::uint32_t t = r.insert(tmp.data());
            if (t != NONE)
            {
                if (provenance)
                {
                    r.prov.push_back(static_cast<std::uint32_t>(provData.size()));
                    provData.push_back(NONE);
                    provData.push_back(f.source);
                }
            }
        }
        for (auto &r : rels)
            r.allHi = r.deltaHi = r.count;

        // ---- compile rules per component ----
        std::vector<std::vector<std::size_t>> rulesOf(sccs.size());
        for (std::size_t i = 0; i < rules.size(); ++i)
        {
            const Clause &c = rules[i].clause;
            int h = node[c.head.pred];
            CompiledRule cr;
            cr.src = static_cast<int>(i);
            cr.headRel = relId[c.head.pred];
            Compiler cc{*this, cr, {}, nullptr};
            std::set<std::uint32_t> scc;
            for (int v : sccs[comp[h]])
                scc.insert(relId[names[v]]);
            std::vector<const Literal *> body;
            std::vector<int> matchIdx;
            for (const auto &l : c.body)
            {
                body.push_back(&l);
                bool rel = l.kind == Literal::Kind::Positive && !hosts.count(l.atom.pred);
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
                if (l.kind == Literal::Kind::Positive && !hosts.count(l.atom.pred) && scc.count(relId[l.atom.pred]))
                {
                    std::vector<bool> b2;
                    cr.deltas.push_back(cc.plan(body, b2, k, &scc, &matchIdx, outside));
                }
            }
            for (const auto &a : c.head.args)
            {
                if (a.kind == Expr::Kind::Const)
                    cr.head.push_back({ArgSpec::Const, values.intern(a.value)});
                else
                    cr.head.push_back({ArgSpec::Bound, cc.slot(a.var)});
            }
            cr.nslots = static_cast<std::uint32_t>(cc.slots.size());
            rulesOf[comp[h]].push_back(compiled.size());
            compiled.push_back(std::move(cr));
        }

        // ---- semi-naive evaluation, component by component (Tarjan order = dependencies first) ----
        Exec ex{*this, {}, {}};
        std::set<std::size_t> faulty;  // rules with an arithmetic error reported
        const CompiledRule *current = nullptr;
        // Derived tuples are buffered and inserted in batches: the hash-table slots are prefetched,
        // which hides most cache misses. Deferring is safe because the tuples of an iteration are
        // never read in the same iteration (scans stop at the ranges fixed when it started).
        std::vector<std::uint32_t> pending;
        std::vector<std::uint64_t> hashes;
        std::size_t stride = 0;
        // Stops the evaluation with an error located at the rule being evaluated, naming one of its new facts.
        auto stop = [&](const std::string &what, const std::string &raise, std::uint32_t t) {
            pending.clear();
            const CompiledRule &cr = *current;
            const Clause &c = rules[cr.src].clause;
            Diagnostic d{Severity::Error, c.loc, rules[cr.src].id,
                         what + " reached while deriving " + rels[cr.headRel].name + " facts (e.g. " +
                             tupleStr(*this, rels[cr.headRel], t) + "); the rules may not terminate (raise it with " +
                             raise + ")"};
            diags.push_back(d);
            throw DatalogError({d});
        };
        // The evaluation budget: wall-clock time at every flush, the engine's storage every 2^14 new facts.
        auto checkBudget = [&](std::uint32_t t) {
            const double elapsed =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - evaluationStart).count();
            if (elapsed > timeLimit)
            {
                char buffer[64];
                std::snprintf(buffer, sizeof buffer, "%.3g s", timeLimit);
                stop(std::string("evaluation time limit of ") + buffer + " (" + std::to_string(derived) +
                         " facts derived)",
                     "setEvaluationBudget or options: time_limit", t);
            }
            if (derived >= nextMemoryCheck)
            {
                nextMemoryCheck = derived + (1u << 14);
                if (const std::size_t bytes = storageBytes(); bytes > memoryLimit)
                    stop("memory limit of " + std::to_string(memoryLimit >> 20) + " MiB (" + std::to_string(bytes >> 20) +
                             " MiB held for " + std::to_string(derived) + " derived facts)",
                         "setEvaluationBudget or options: memory_limit", t);
            }
        };
        auto flush = [&]() {
            if (pending.empty())
                return;
            const CompiledRule &cr = *current;
            Relation &r = rels[cr.headRel];
            const std::size_t n = pending.size() / stride;
            r.reserve(n);
            hashes.resize(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                hashes[i] = hashTuple(&pending[i * stride], r.arity);
                r.prefetchSlot(hashes[i]);
            }
            for (std::size_t i = 0; i < n; ++i)
                r.prefetchCandidate(hashes[i]);
            const auto ruleIndex = static_cast<std::uint32_t>(current - compiled.data());
            std::uint32_t last = NONE;
            for (std::size_t i = 0; i < n; ++i)
            {
                const std::uint32_t *tp = &pending[i * stride];
                std::uint32_t t = r.insertHashed(tp, hashes[i]);
                if (t == NONE)
                    continue;
                last = t;
                if (++derived > limit)
                    stop("derived-fact limit of " + std::to_string(limit), "setDerivedFactLimit or options: derived_fact_limit", t);
                if (provenance)
                {
                    r.prov.resize(t, NONE);
                    r.prov.push_back(static_cast<std::uint32_t>(provData.size()));
                    provData.push_back(ruleIndex);
                    provData.push_back(static_cast<std::uint32_t>(cr.nmatch));
                    provData.insert(provData.end(), tp + r.arity, tp + r.arity + cr.nmatch);
                }
            }
            pending.clear();
            if (r.count > 0)
                checkBudget(last != NONE ? last : r.count - 1);
        };
        auto emit = [&]() {
            const CompiledRule &cr = *current;
            for (const auto &h : cr.head)
                pending.push_back(h.kind == ArgSpec::Const ? h.v : ex.env[h.v]);
            if (provenance)
                pending.insert(pending.end(), ex.matched.begin(), ex.matched.begin() + cr.nmatch);
            if (cr.head.size() + (provenance ? cr.nmatch : 0) == 0)
                pending.push_back(0);  // zero-arity head without provenance: one placeholder word
            if (pending.size() >= 512 * stride)
                flush();
        };
        for (std::size_t s = 0; s < sccs.size(); ++s)
        {
            if (rulesOf[s].empty())
                continue;
            std::vector<std::uint32_t> mine;
            for (int v : sccs[s])
                mine.push_back(relId[names[v]]);
            for (auto id : mine)
                rels[id].allHi = rels[id].count;
            auto runPlan = [&](const CompiledRule &cr, const std::vector<Op> &ops) {
                current = &cr;
                stride = cr.head.size() + (provenance ? cr.nmatch : 0);
                if (stride == 0)
                    stride = 1;
                ex.env.assign(cr.nslots + 1, 0);
                ex.matched.assign(cr.nmatch + 1, 0);
                ex.run(ops, 0, emit);
                flush();
                if (!ex.fault.empty())
                {
                    // Once per rule: the first faulty match, located at the rule; the faulty matches derive nothing.
                    if (faulty.insert(cr.src).second)
                    {
                        const Clause &c = rules[cr.src].clause;
                        diags.push_back({Severity::Error, c.loc, rules[cr.src].id,
                                         "arithmetic error in a rule of " + rels[cr.headRel].name + ": " + ex.fault});
                    }
                    ex.fault.clear();
                }
            };
            for (auto ri : rulesOf[s])
                runPlan(compiled[ri], compiled[ri].full);
            bool recursive = false;
            for (auto ri : rulesOf[s])
                recursive = recursive || !compiled[ri].deltas.empty();
            for (auto id : mine)
            {
                rels[id].deltaLo = rels[id].allHi;
                rels[id].deltaHi = rels[id].allHi = rels[id].count;
            }
            while (recursive)
            {
                bool any = false;
                for (auto id : mine)
                    any = any || rels[id].deltaHi > rels[id].deltaLo;
                if (!any)
                    break;
                for (auto ri : rulesOf[s])
                    for (const auto &d : compiled[ri].deltas)
                        runPlan(compiled[ri], d);
                for (auto id : mine)
                {
                    rels[id].deltaLo = rels[id].deltaHi;
                    rels[id].deltaHi = rels[id].allHi = rels[id].count;
                }
            }
            for (auto id : mine)
                rels[id].deltaLo = 0, rels[id].deltaHi = rels[id].allHi = rels[id].count;
        }
        for (auto &r : rels)
        {
            r.deltaLo = 0;
            r.deltaHi = r.allHi = r.count;
            if (provenance)
                r.prov.resize(r.count, NONE);
        }
        evaluated = true;

        // ---- constraints ----
        for (const auto &c : constraints)
        {
            CompiledRule cr;
            Compiler cc{*this, cr, {}, nullptr};
            std::vector<const Literal *> body;
            for (const auto &l : c.body)
                body.push_back(&l);
            std::vector<std::string> vs;
            for (const auto &l : c.body)
                literalVars(l, vs);
            // Record the tuple matched by each positive atom, to locate a violation at its input (below).
            std::vector<int> matchIdx;
            std::vector<std::uint32_t> slotRel;
            for (const auto &l : c.body)
            {
                const bool rel = l.kind == Literal::Kind::Positive && !hosts.count(l.atom.pred) &&
                                 relId.count(l.atom.pred);
                matchIdx.push_back(rel ? static_cast<int>(slotRel.size()) : -1);
                if (rel)
                    slotRel.push_back(relId.at(l.atom.pred));
            }
            std::vector<bool> bound;
            std::vector<Op> ops = cc.plan(body, bound, -1, nullptr, &matchIdx, {});
            std::map<std::string, SourceLocation> messages;
            Exec ce{*this, std::vector<std::uint32_t>(cc.slots.size() + 1, 0),
                    std::vector<std::uint32_t>(slotRel.size() + 1, 0)};
            // A violation whose first matched input fact came from the host program with a file location as
            // its label (e.g. an action of an experiment file) is reported there: that is what the user wrote
            // and must change. Otherwise it is reported at the constraint.
            auto locate = [&]() -> SourceLocation {
                for (std::size_t slot = 0; provenance && slot < slotRel.size(); ++slot)
                {
                    const Relation &r = rels[slotRel[slot]];
                    const std::uint32_t t = ce.matched[slot];
                    if (t >= r.prov.size() || r.prov[t] == NONE || provData[r.prov[t]] != NONE)
                        continue;
                    const SourceLocation &src = sources[provData[r.prov[t] + 1]];
                    if (src.line > 0)
                        continue;  // a fact of a knowledge file
                    const std::string &label = src.file;
                    const std::size_t c2 = label.rfind(':');
                    const std::size_t c1 = c2 == std::string::npos || c2 == 0 ? std::string::npos : label.rfind(':', c2 - 1);
                    auto digits = [&](std::size_t from, std::size_t to) {
                        if (from >= to)
                            return false;
                        for (std::size_t i = from; i < to; ++i)
                            if (!std::isdigit(static_cast<unsigned char>(label[i])))
                                return false;
                        return to - from < 9;
                    };
                    if (c1 == std::string::npos || c1 == 0 || !digits(c1 + 1, c2) || !digits(c2 + 1, label.size()))
                        continue;
                    return SourceLocation{label.substr(0, c1), std::stoi(label.substr(c1 + 1, c2 - c1 - 1)),
                                          std::stoi(label.substr(c2 + 1))};
                }
                return c.loc;
            };
            auto collect = [&]() {
                std::string m;
                const std::string &t = c.message;
                for (std::size_t i = 0; i < t.size(); ++i)
                {
                    if (t[i] == '{' && i + 1 < t.size() && t[i + 1] == '?')
                    {
                        std::size_t e = t.find('}', i);
                        if (e != std::string::npos)
                        {
                            std::string v = t.substr(i + 2, e - i - 2);
                            auto it = cc.slots.find(v);
                            m += it != cc.slots.end() ? valueText(values.values[ce.env[it->second]]) : "?" + v;
                            i = e;
                            continue;
                        }
                    }
                    m += t[i];
                }
                if (!messages.count(m))
                    messages.emplace(m, locate());
            };
            ce.run(ops, 0, collect);
            for (const auto &[m, where] : messages)
                diags.push_back({c.severity, where, c.id, m});
        }

        // ---- cardinality restrictions (closed world) ----
        for (const auto &r : restrictions)
        {
            Relation &inst = rels[relId.at("instance_of")];
            Relation &prop = rels[relId.at(r.prop)];
            std::uint32_t clsId;
            if (!values.lookup(Value::symbol(r.cls), clsId))
                continue;
            std::uint32_t qualId = NONE;
            if (!r.qualifier.empty() && !values.lookup(Value::symbol(r.qualifier), qualId))
                qualId = NONE - 1;  // no individual of that class: nothing qualifies
            Index *byClass = inst.index(2);
            byClass->catchUp(inst);
            Index *bySubject = prop.index(1);
            bySubject->catchUp(prop);
            std::vector<std::uint32_t> individuals;
            for (std::uint32_t t = byClass->find(inst, &clsId); t != NONE; t = byClass->next[t])
                individuals.push_back(inst.tuple(t)[0]);
            std::sort(individuals.begin(), individuals.end(),
                      [&](std::uint32_t a, std::uint32_t b) { return values.values[a] < values.values[b]; });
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
                    vals.push_back(values.values[y]);
                }
                long n = static_cast<long>(vals.size());
                if (n >= r.min && (r.max < 0 || n <= r.max))
                    continue;
                std::sort(vals.begin(), vals.end());
                std::string want = r.max < 0 ? "at least " + std::to_string(r.min)
                                   : r.min == r.max ? "exactly " + std::to_string(r.min)
                                   : r.min == 0     ? "at most " + std::to_string(r.max)
                                                    : std::to_string(r.min) + " to " + std::to_string(r.max);
                std::string m = "cardinality: " + values.values[x].str() + " is a " + r.cls + " and has " +
                                std::to_string(n) + " " + r.prop + (r.qualifier.empty() ? "" : " " + r.qualifier) +
                                " value" + (n == 1 ? "" : "s");
                if (n > 0)
                {
                    m += " (";
                    for (std::size_t i = 0; i < vals.size(); ++i)
                        m += (i ? ", " : "") + vals[i].str();
                    m += ")";
                }
                m += "; " + r.cls + " requires " + want;
                diags.push_back({r.severity, r.loc, "class:" + r.cls + "." + r.prop, m});
            }
        }
    }

    // ---------------------------------------------------------------------------------------------
    // public API
    KnowledgeBase::KnowledgeBase() : impl_(std::make_unique<Impl>())
    {
        RelDecl d;
        d.name = "instance_of";
        d.types = {Type::Id, Type::Id};
        d.argNames = {"individual", "class"};
        d.loc = {"<built-in>"};
        impl_->decls["instance_of"] = d;
        registerGeometry(*this);
    }
    KnowledgeBase::~KnowledgeBase() = default;
    KnowledgeBase::KnowledgeBase(KnowledgeBase &&) noexcept = default;
    KnowledgeBase &KnowledgeBase::operator=(KnowledgeBase &&) noexcept = default;

    void KnowledgeBase::loadFile(const std::string &path)
    {
        impl_->diags.resize(impl_->loadDiagCount);
        impl_->loadFile(path, nullptr);
        impl_->loadDiagCount = impl_->diags.size();
        impl_->evaluated = false;
    }

    void KnowledgeBase::loadString(const std::string &yamlText, const std::string &name)
    {
        impl_->diags.resize(impl_->loadDiagCount);
        std::string dir;
        auto slash = name.find_last_of('/');
        if (slash != std::string::npos)
            dir = name.substr(0, slash);
        impl_->importStack.push_back(name);
        impl_->loadText(yamlText, name, dir);
        impl_->importStack.pop_back();
        impl_->loadDiagCount = impl_->diags.size();
        impl_->evaluated = false;
    }

    void KnowledgeBase::addFact(const std::string &predicate, std::vector<Value> args, const std::string &source)
    {
        std::string label = source.empty() ? "C++" : source;
        auto it = impl_->labelSources.find(label);
        std::uint32_t src;
        if (it == impl_->labelSources.end())
        {
            src = static_cast<std::uint32_t>(impl_->sources.size());
            impl_->sources.push_back({label, 0, 0});
            impl_->labelSources[label] = src;
        }
        else
            src = it->second;
        impl_->facts.push_back({predicate, std::move(args), src});
        impl_->evaluated = false;
    }

    void KnowledgeBase::registerHostPredicate(const std::string &name, std::size_t arity, HostFn fn)
    {
        impl_->hosts[name] = {arity, std::move(fn)};
        impl_->evaluated = false;
    }

    void KnowledgeBase::setDerivedFactLimit(std::size_t n)
    {
        impl_->limit = n;
    }
    void KnowledgeBase::setEvaluationBudget(double seconds, std::size_t bytes)
    {
        if (!(seconds > 0.0) || bytes == 0)
            throw std::invalid_argument("setEvaluationBudget: the time and the memory must be positive");
        impl_->timeLimit = seconds;
        impl_->timeLimitSet = true;
        impl_->memoryLimit = bytes;
    }

    std::size_t KnowledgeBase::Impl::storageBytes() const
    {
        std::size_t bytes = provData.capacity() * sizeof(std::uint32_t);
        for (const auto &r : rels)
        {
            bytes += r.data.capacity() * sizeof(std::uint32_t) + r.table.capacity() * sizeof(std::uint64_t) +
                     r.prov.capacity() * sizeof(std::uint32_t);
            for (const auto &kv : r.indexes)
                bytes += kv.second->table.capacity() * sizeof(std::uint64_t) +
                         kv.second->next.capacity() * sizeof(std::uint32_t);
        }
        // An interned value: the value, its text, and a node of the hash map (value, id, next pointer, hash).
        bytes += values.values.capacity() * sizeof(Value);
        bytes += values.map.size() * (sizeof(Value) + 2 * sizeof(void *) + sizeof(std::uint32_t)) +
                 values.map.bucket_count() * sizeof(void *) + values.textBytes;
        return bytes;
    }
    void KnowledgeBase::setProvenance(bool on)
    {
        impl_->provenance = on;
    }
    const std::vector<Diagnostic> &KnowledgeBase::diagnostics() const
    {
        return impl_->diags;
    }
    bool KnowledgeBase::hasErrors() const
    {
        for (const auto &d : impl_->diags)
            if (d.severity == Diagnostic::Severity::Error)
                return true;
        return false;
    }
    void KnowledgeBase::throwIfErrors() const
    {
        std::vector<Diagnostic> errs;
        for (const auto &d : impl_->diags)
            if (d.severity == Diagnostic::Severity::Error)
                errs.push_back(d);
        if (!errs.empty())
            throw DatalogError(errs);
    }
    void KnowledgeBase::evaluate()
    {
        impl_->evaluate();
    }
    bool KnowledgeBase::evaluated() const
    {
        return impl_->evaluated;
    }
    std::size_t KnowledgeBase::derivedFactCount() const
    {
        return impl_->derived;
    }
    std::size_t KnowledgeBase::factCount(const std::string &predicate) const
    {
        auto it = impl_->relId.find(predicate);
        return it == impl_->relId.end() ? 0 : impl_->rels[it->second].count;
    }
    const std::vector<NamedQuery> &KnowledgeBase::queries() const
    {
        return impl_->queries;
    }

    static DatalogError queryError(const std::string &what, const std::string &text, const SourceLocation &loc = {"query"})
    {
        return DatalogError({{Severity::Error, loc, "", what + (text.empty() ? "" : " in '" + text + "'")}});
    }

    std::vector<Answer> KnowledgeBase::query(const std::string &text) const
    {
        Impl &kb = *impl_;
        if (!kb.evaluated)
            throw queryError("query before a successful evaluate()", text);
        std::vector<Literal> body;
        ParseError pe;
        Locator loc = [](std::size_t off) { return SourceLocation{"query", 1, static_cast<int>(off) + 1}; };
        if (!parseBody(text, loc, body, pe))
            throw DatalogError({{Severity::Error, pe.loc, "", "syntax error: " + pe.message + " in '" + text + "'"}});
        std::vector<Diagnostic> found;
        Checker ck{kb, {}, found};
        for (const auto &r : kb.rels)
        {
            PInfo pi;
            pi.arity = r.arity;
            pi.types = r.types;
            ck.preds[r.name] = pi;
        }
        ck.useBody(body, "");
        std::vector<std::string> vs;
        for (const auto &l : body)
        {
            if (l.kind == Literal::Kind::Aggregate)
                vs.push_back(l.resultVar);
            else
                literalVars(l, vs);
        }
        checkSafety(body, nullptr, {}, {}, "", found);
        if (!found.empty())
            throw DatalogError(found);
        CompiledRule cr;
        Compiler cc{kb, cr, {}, nullptr};
        std::vector<const Literal *> lits;
        for (const auto &l : body)
            lits.push_back(&l);
        std::vector<bool> bound;
        std::vector<Op> ops = cc.plan(lits, bound, -1, nullptr, nullptr, {});
        std::vector<std::string> outVars;
        for (const auto &v : vs)
            if (!isAnon(v) && std::find(outVars.begin(), outVars.end(), v) == outVars.end())
                outVars.push_back(v);
        std::vector<std::vector<Value>> rows;
        std::set<std::vector<std::uint32_t>> seen;
        Exec ex{kb, std::vector<std::uint32_t>(cc.slots.size() + 1, 0), {0}};
        auto collect = [&]() {
            std::vector<std::uint32_t> ids;
            for (const auto &v : outVars)
                ids.push_back(ex.env[cc.slots[v]]);
            if (!seen.insert(ids).second)
                return;
            std::vector<Value> row;
            for (auto id : ids)
                row.push_back(kb.values.values[id]);
            rows.push_back(std::move(row));
        };
        ex.run(ops, 0, collect);
        std::sort(rows.begin(), rows.end());
        std::vector<Answer> out;
        for (auto &row : rows)
        {
            Answer a;
            for (std::size_t k = 0; k < outVars.size(); ++k)
                a.emplace_back(outVars[k], row[k]);
            out.push_back(std::move(a));
        }
        return out;
    }

    ProofNode KnowledgeBase::proof(const std::string &groundAtom, std::size_t maxDepth) const
    {
        Impl &kb = *impl_;
        if (!kb.evaluated)
            throw queryError("why before a successful evaluate()", groundAtom);
        if (!kb.provenance)
            throw queryError("why needs provenance (setProvenance(true) before evaluate())", groundAtom);
        std::vector<Clause> cs;
        ParseError pe;
        Locator loc = [](std::size_t off) { return SourceLocation{"why", 1, static_cast<int>(off) + 1}; };
        if (!parseClauses(groundAtom, loc, cs, pe))
            throw DatalogError({{Severity::Error, pe.loc, "", "syntax error: " + pe.message + " in '" + groundAtom + "'"}});
        if (cs.size() != 1 || cs[0].isRule)
            throw queryError("why expects one ground atom", groundAtom);
        const Atom &a = cs[0].head;
        auto rit = kb.relId.find(a.pred);
        if (rit == kb.relId.end())
            throw queryError("unknown predicate " + a.pred, groundAtom);
        const Relation &rel = kb.rels[rit->second];
        if (rel.arity != a.args.size())
            throw queryError("arity mismatch: " + a.pred + " has " + std::to_string(rel.arity) + " arguments", groundAtom);
        std::vector<std::uint32_t> key;
        for (const auto &e : a.args)
        {
            std::uint32_t id;
            if (e.kind != Expr::Kind::Const)
                throw queryError("why expects a ground atom (no variables)", groundAtom);
            if (!kb.values.lookup(e.value, id))
                throw queryError("does not hold", groundAtom);
            key.push_back(id);
        }
        std::uint32_t found = rel.find(key.data());
        if (found == NONE)
            throw queryError("does not hold", groundAtom);

        std::function<ProofNode(std::uint32_t, std::uint32_t, std::size_t)> build = [&](std::uint32_t r, std::uint32_t t,
                                                                                          std::size_t depth) {
            const Relation &R = kb.rels[r];
            ProofNode n;
            n.fact = tupleStr(kb, R, t);
            std::uint32_t off = t < R.prov.size() ? R.prov[t] : NONE;
            if (off == NONE)
                return n;
            if (kb.provData[off] == NONE)
            {
                n.location = kb.sources[kb.provData[off + 1]];
                return n;
            }
            const CompiledRule &cr = kb.compiled[kb.provData[off]];
            const detail::RuleSrc &rs = kb.rules[cr.src];
            n.location = rs.clause.loc;
            n.base = false;
            n.ruleId = rs.id;
            std::uint32_t nm = kb.provData[off + 1];
            // rebind the rule's variables (head, matched facts, then assignments and host calls in plan
            // order) to show its other conditions with values
            Exec ex{kb, std::vector<std::uint32_t>(cr.nslots + 1, 0), {}};
            std::vector<bool> set(cr.nslots + 1, false);
            const std::uint32_t *ht = R.tuple(t);
            for (std::size_t k = 0; k < cr.head.size(); ++k)
                if (cr.head[k].kind == ArgSpec::Bound)
                    ex.env[cr.head[k].v] = ht[k], set[cr.head[k].v] = true;
            std::vector<std::pair<std::uint32_t, std::uint32_t>> kids;
            for (const auto &op : cr.full)
            {
                if (op.kind == Op::Kind::Scan && op.matchSlot >= 0 && static_cast<std::uint32_t>(op.matchSlot) < nm)
                {
                    const std::uint32_t *tp = kb.rels[op.rel].tuple(kb.provData[off + 2 + op.matchSlot]);
                    for (std::size_t k = 0; k < op.args.size(); ++k)
                        if (op.args[k].kind == ArgSpec::Bind)
                            ex.env[op.args[k].v] = tp[k], set[op.args[k].v] = true;
                }
                else if (op.kind == Op::Kind::Assign && !set[op.target])
                {
                    EV v;
                    if (ex.eval(op.rhs, v))
                    {
                        ex.env[op.target] = v.computed ? kb.values.intern(Value::number(v.num)) : v.id;
                        set[op.target] = true;
                    }
                }
                else if (op.kind == Op::Kind::Host)
                {
                    auto hit = kb.hosts.begin();
                    std::advance(hit, op.host);
                    std::vector<std::optional<Value>> args(op.args.size());
                    for (std::size_t k = 0; k < op.args.size(); ++k)
                        if (op.args[k].kind == ArgSpec::Const)
                            args[k] = kb.values.values[op.args[k].v];
                        else if (set[op.args[k].v])
                            args[k] = kb.values.values[ex.env[op.args[k].v]];
                    for (const auto &tuple : hit->second.fn(args))
                    {
                        bool ok = tuple.size() == args.size();
                        for (std::size_t k = 0; ok && k < args.size(); ++k)
                            ok = !args[k] || *args[k] == tuple[k];
                        if (!ok)
                            continue;
                        for (std::size_t k = 0; k < args.size(); ++k)
                            if (!args[k])
                                ex.env[op.args[k].v] = kb.values.intern(tuple[k]), set[op.args[k].v] = true;
                        break;
                    }
                }
            }
            std::map<std::string, Value> b;
            for (std::uint32_t k = 0; k < cr.nslots; ++k)
                if (set[k])
                    b[cr.slotNames[k]] = kb.values.values[ex.env[k]];
            int mi = 0;
            for (const auto &l : rs.clause.body)
            {
                bool isRel = l.kind == Literal::Kind::Positive && !kb.hosts.count(l.atom.pred);
                if (isRel)
                {
                    // find the relation of the mi-th positive atom
                    std::uint32_t ct = kb.provData[off + 2 + mi];
                    kids.push_back({kb.relId.at(l.atom.pred), ct});
                    ++mi;
                }
                else
                    n.conditions.push_back(literalSub(l, b));
            }
            if (depth >= maxDepth)
            {
                n.truncated = !kids.empty();
                return n;
            }
            for (const auto &k : kids)
                n.children.push_back(build(k.first, k.second, depth + 1));
            return n;
        };
        return build(rit->second, found, 0);
    }

    std::string formatProof(const ProofNode &node)
    {
        std::string out;
        std::function<void(const ProofNode &, int)> rec = [&](const ProofNode &n, int depth) {
            std::string ind(2 * depth, ' ');
            out += ind + n.fact;
            if (n.base)
                out += "  [fact" + (n.location.line > 0 ? " at " + n.location.str() : " from " + n.location.file) + "]\n";
            else
                out += "  [rule " + (n.ruleId.empty() ? "" : n.ruleId + " ") + "at " + n.location.str() + "]\n";
            for (const auto &c : n.conditions)
                out += ind + "  | " + c + "\n";
            for (const auto &c : n.children)
                rec(c, depth + 1);
            if (n.truncated)
                out += ind + "  ...\n";
        };
        rec(node, 0);
        return out;
    }

    std::string KnowledgeBase::why(const std::string &groundAtom) const
    {
        return formatProof(proof(groundAtom));
    }

    std::string shippedKnowledgeDir()
    {
        if (const char *e = std::getenv("OMPL_SEMANTIC_KNOWLEDGE"))
            if (*e)
                return e;
        std::error_code ec;
        if (std::filesystem::is_directory(OMPL_SEMANTIC_KNOWLEDGE_DIR, ec))
            return OMPL_SEMANTIC_KNOWLEDGE_DIR;
        return OMPL_SEMANTIC_INSTALLED_KNOWLEDGE_DIR;
    }
}  // namespace ompl_semantic::datalog
