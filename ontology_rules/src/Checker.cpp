// The checks of a body before evaluation: predicates, arity, types (Checker) and range restriction (checkSafety).
#include "Checker.h"

#include <algorithm>

namespace ompl_semantic::datalog::detail
{
    using Severity = Diagnostic::Severity;

    namespace
    {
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
    }  // namespace

    void Checker::err(const SourceLocation &l, const std::string &m, const std::string &id)
    {
        out.push_back({Severity::Error, l, id, m});
    }

    void Checker::define(const std::string &p, std::size_t arity, const SourceLocation &loc, const std::string &id)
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

    void Checker::arityError(const std::string &p, std::size_t arity, const PInfo &pi, const SourceLocation &loc,
                    const std::string &id)
    {
        err(loc,
            "arity mismatch: " + p + " used with " + std::to_string(arity) + " argument" + (arity == 1 ? "" : "s") +
                ", but " + (pi.declared ? "declared" : "first used") + " with " + std::to_string(pi.arity) +
                (pi.loc.file.empty() ? "" : " at " + pi.loc.str()),
            id);
    }

    std::string Checker::suggestion(const std::string &p) const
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

    bool Checker::use(const Atom &a, const std::string &id, bool allowHost)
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


    void Checker::typeAtom(const Atom &a, VarTypes &vt, const std::string &id)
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

    void Checker::typeBody(const std::vector<Literal> &body, VarTypes &vt, const std::string &id)
    {
        for (const auto &l : body)
        {
            if (l.kind == Literal::Kind::Positive || l.kind == Literal::Kind::Negative)
                typeAtom(l.atom, vt, id);
            else if (l.kind == Literal::Kind::Aggregate)
                typeBody(l.aggBody, vt, id);
        }
    }

    bool Checker::useBody(const std::vector<Literal> &body, const std::string &id)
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
}  // namespace ompl_semantic::datalog::detail
