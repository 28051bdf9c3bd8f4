// Provenance: the proof of a derived fact (why(), proof()), rebuilt from what the semi-naive evaluation recorded
// per fact (the rule and the tuples its body atoms matched; a base fact's source).
#include <functional>
#include <map>

#include "Exec.h"

namespace ompl_semantic::datalog
{
    using namespace detail;

    namespace
    {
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

        /** A literal with the values of its variables (those bound in \a b). */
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
                    Expr result;
                    result.kind = Expr::Kind::Var;
                    result.var = l.resultVar;
                    std::string s = exprSub(result, b) + " = " + l.aggOp +
                                    (l.aggTarget.empty() ? "" : " ?" + l.aggTarget) + " { ";
                    for (std::size_t i = 0; i < l.aggBody.size(); ++i)
                        s += (i ? ", " : "") + literalSub(l.aggBody[i], b);
                    return s + " }";
                }
            }
            return {};
        }

        /** The relation and tuple of a ground atom that holds. \throws DatalogError otherwise. */
        std::pair<std::uint32_t, std::uint32_t> provedFact(const KnowledgeBase::Impl &kb, const std::string &groundAtom)
        {
            std::vector<Clause> cs;
            ParseError pe;
            Locator loc = [](std::size_t off) { return SourceLocation{"why", 1, static_cast<int>(off) + 1}; };
            if (!parseClauses(groundAtom, loc, cs, pe))
                throw DatalogError(
                    {{Diagnostic::Severity::Error, pe.loc, "", "syntax error: " + pe.message + " in '" + groundAtom + "'"}});
            if (cs.size() != 1 || cs[0].isRule)
                throw queryError("why expects one ground atom", groundAtom);
            const Atom &a = cs[0].head;
            auto rit = kb.relId.find(a.pred);
            if (rit == kb.relId.end())
                throw queryError("unknown predicate " + a.pred, groundAtom);
            const Relation &rel = kb.rels[rit->second];
            if (rel.arity != a.args.size())
                throw queryError("arity mismatch: " + a.pred + " has " + std::to_string(rel.arity) + " arguments",
                                 groundAtom);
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
            return {rit->second, found};
        }

        /** \brief Builds proof trees down to base facts (or maxDepth). */
        class ProofBuilder
        {
        public:
            ProofBuilder(KnowledgeBase::Impl &kb, std::size_t maxDepth) : kb_(kb), maxDepth_(maxDepth)
            {
            }

            ProofNode build(std::uint32_t r, std::uint32_t t, std::size_t depth);

        private:
            /** The values of a rule's variables in the derivation recorded at \a off: the head, the matched facts,
                then assignments and host calls in plan order. */
            std::map<std::string, Value> bindings(const CompiledRule &cr, const Relation &R, std::uint32_t t,
                                                  std::uint32_t off);
            /** A host call's outputs: those of its first tuple that agrees with the bound inputs. */
            void bindHost(const Op &op, Exec &ex, std::vector<bool> &set);

            KnowledgeBase::Impl &kb_;
            std::size_t maxDepth_;
        };

        ProofNode ProofBuilder::build(std::uint32_t r, std::uint32_t t, std::size_t depth)
        {
            const Relation &R = kb_.rels[r];
            ProofNode n;
            n.fact = kb_.tupleText(R, t);
            std::uint32_t off = t < R.prov.size() ? R.prov[t] : NONE;
            if (off == NONE)
                return n;
            if (kb_.provData[off] == NONE)
            {
                n.location = kb_.sources[kb_.provData[off + 1]];
                return n;
            }
            const CompiledRule &cr = kb_.compiled[kb_.provData[off]];
            const detail::RuleSrc &rs = kb_.rules[cr.src];
            n.location = rs.clause.loc;
            n.base = false;
            n.ruleId = rs.id;
            const std::map<std::string, Value> b = bindings(cr, R, t, off);
            std::vector<std::pair<std::uint32_t, std::uint32_t>> kids;
            int mi = 0;
            for (const auto &l : rs.clause.body)
            {
                if (l.kind == Literal::Kind::Positive && !kb_.hosts.count(l.atom.pred))
                    kids.push_back({kb_.relId.at(l.atom.pred), kb_.provData[off + 2 + mi++]});  // the mi-th matched
                else
                    n.conditions.push_back(literalSub(l, b));
            }
            if (depth >= maxDepth_)
            {
                n.truncated = !kids.empty();
                return n;
            }
            for (const auto &k : kids)
                n.children.push_back(build(k.first, k.second, depth + 1));
            return n;
        }

        std::map<std::string, Value> ProofBuilder::bindings(const CompiledRule &cr, const Relation &R, std::uint32_t t,
                                                            std::uint32_t off)
        {
            const std::uint32_t nm = kb_.provData[off + 1];
            Exec ex{kb_, std::vector<std::uint32_t>(cr.nslots + 1, 0), {}};
            std::vector<bool> set(cr.nslots + 1, false);
            const std::uint32_t *ht = R.tuple(t);
            for (std::size_t k = 0; k < cr.head.size(); ++k)
                if (cr.head[k].kind == ArgSpec::Bound)
                    ex.env[cr.head[k].v] = ht[k], set[cr.head[k].v] = true;
            for (const auto &op : cr.full)
            {
                if (op.kind == Op::Kind::Scan && op.matchSlot >= 0 && static_cast<std::uint32_t>(op.matchSlot) < nm)
                {
                    const std::uint32_t *tp = kb_.rels[op.rel].tuple(kb_.provData[off + 2 + op.matchSlot]);
                    for (std::size_t k = 0; k < op.args.size(); ++k)
                        if (op.args[k].kind == ArgSpec::Bind)
                            ex.env[op.args[k].v] = tp[k], set[op.args[k].v] = true;
                }
                else if (op.kind == Op::Kind::Assign && !set[op.target])
                {
                    EV v;
                    if (ex.eval(op.rhs, v))
                    {
                        ex.env[op.target] = v.computed ? kb_.values.intern(Value::number(v.num)) : v.id;
                        set[op.target] = true;
                    }
                }
                else if (op.kind == Op::Kind::Host)
                    bindHost(op, ex, set);
            }
            std::map<std::string, Value> b;
            for (std::uint32_t k = 0; k < cr.nslots; ++k)
                if (set[k])
                    b[cr.slotNames[k]] = kb_.values.values[ex.env[k]];
            return b;
        }

        void ProofBuilder::bindHost(const Op &op, Exec &ex, std::vector<bool> &set)
        {
            auto hit = kb_.hosts.begin();
            std::advance(hit, op.host);
            std::vector<std::optional<Value>> args(op.args.size());
            for (std::size_t k = 0; k < op.args.size(); ++k)
                if (op.args[k].kind == ArgSpec::Const)
                    args[k] = kb_.values.values[op.args[k].v];
                else if (set[op.args[k].v])
                    args[k] = kb_.values.values[ex.env[op.args[k].v]];
            for (const auto &tuple : hit->second.fn(args))
            {
                bool ok = tuple.size() == args.size();
                for (std::size_t k = 0; ok && k < args.size(); ++k)
                    ok = !args[k] || *args[k] == tuple[k];
                if (!ok)
                    continue;
                for (std::size_t k = 0; k < args.size(); ++k)
                    if (!args[k])
                        ex.env[op.args[k].v] = kb_.values.intern(tuple[k]), set[op.args[k].v] = true;
                break;
            }
        }
    }  // namespace

    ProofNode KnowledgeBase::proof(const std::string &groundAtom, std::size_t maxDepth) const
    {
        Impl &kb = *impl_;
        if (!kb.evaluated)
            throw queryError("why before a successful evaluate()", groundAtom);
        if (!kb.provenance)
            throw queryError("why needs provenance (setProvenance(true) before evaluate())", groundAtom);
        const auto [rel, t] = provedFact(kb, groundAtom);
        return ProofBuilder(kb, maxDepth).build(rel, t, 0);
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
}  // namespace ompl_semantic::datalog
