// Queries of an evaluated knowledge base: checked as rule bodies, compiled into a join plan, answers distinct
// and sorted.
#include <algorithm>
#include <set>

#include "Checker.h"
#include "Exec.h"
#include "RuleCompiler.h"

namespace ompl_semantic::datalog
{
    using namespace detail;
    using Severity = Diagnostic::Severity;

    DatalogError detail::queryError(const std::string &what, const std::string &text, const SourceLocation &loc)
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
        Compiler cc{kb, cr, {}};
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
}  // namespace ompl_semantic::datalog
