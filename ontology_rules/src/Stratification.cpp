// Stage 2 of evaluate(): stratification. The strongly connected components of the predicate dependency graph
// (head -> body), dependencies first (Tarjan's order); a negation or aggregation inside a component is an error.
#include <algorithm>
#include <functional>

#include "Pipeline.h"

namespace ompl_semantic::datalog::detail
{
    namespace
    {
        struct Edge
        {
            int to;
            bool negative;  // through a negation or an aggregate
            std::size_t rule;
            const Literal *lit;
        };
        using Graph = std::vector<std::vector<Edge>>;

        Graph dependencyGraph(const KnowledgeBase::Impl &kb, const Strata &s)
        {
            Graph g(s.names.size());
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
                        auto it = s.node.find(l.atom.pred);
                        if (it == s.node.end())
                            continue;
                        g[h].push_back({it->second, neg || l.kind == Literal::Kind::Negative, ri, &l});
                    }
                };
            for (std::size_t i = 0; i < kb.rules.size(); ++i)
            {
                auto it = s.node.find(kb.rules[i].clause.head.pred);
                if (it != s.node.end())
                    addEdges(it->second, kb.rules[i].clause.body, false, i);
            }
            return g;
        }

        /** Tarjan (recursive: the depth is at most the number of predicates). */
        void strongComponents(const Graph &g, Strata &s)
        {
            const std::size_t n = g.size();
            std::vector<int> idx(n, -1), low(n, 0);
            s.comp.assign(n, -1);
            std::vector<bool> onStack(n, false);
            std::vector<int> stack;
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
                        s.comp[w] = static_cast<int>(s.sccs.size());
                        c.push_back(w);
                    } while (w != v);
                    s.sccs.push_back(c);
                }
            };
            for (int v = 0; v < static_cast<int>(n); ++v)
                if (idx[v] < 0)
                    strong(v);
        }

        /** "v -> ... -> v" through \a e's target inside their component (shortest path, breadth first). */
        std::string cycleText(const Graph &g, const Strata &s, int v, const Edge &e)
        {
            std::vector<int> prev(s.names.size(), -2);
            std::vector<int> queue{e.to};
            prev[e.to] = -1;
            for (std::size_t q = 0; q < queue.size() && prev[v] == -2; ++q)
                for (const auto &f : g[queue[q]])
                    if (s.comp[f.to] == s.comp[v] && prev[f.to] == -2)
                        prev[f.to] = queue[q], queue.push_back(f.to);
            std::vector<int> path;
            for (int x = v; x != -1 && x != -2; x = prev[x])
                path.push_back(x);
            if (v == e.to)
                path = {v};
            std::reverse(path.begin(), path.end());
            std::string cycle = s.names[v];
            for (int x : path)
                cycle += " -> " + s.names[x];
            return cycle;
        }
    }  // namespace

    Strata stratify(const KnowledgeBase::Impl &kb, const PredicateTable &preds, std::vector<Diagnostic> &found)
    {
        Strata s;
        for (const auto &kv : preds)
        {
            s.node[kv.first] = static_cast<int>(s.names.size());
            s.names.push_back(kv.first);
        }
        const Graph g = dependencyGraph(kb, s);
        strongComponents(g, s);
        for (int v = 0; v < static_cast<int>(s.names.size()); ++v)
            for (const auto &e : g[v])
                if (e.negative && s.comp[e.to] == s.comp[v])
                {
                    const bool agg = e.lit->kind == Literal::Kind::Positive;
                    found.push_back({Diagnostic::Severity::Error, e.lit->loc, kb.rules[e.rule].id,
                                     std::string(agg ? "aggregation" : "negation") + " in a recursive cycle: " +
                                         cycleText(g, s, v, e) + " (" + s.names[v] + " depends " +
                                         (agg ? "through an aggregate" : "negatively") + " on " + s.names[e.to] + ")"});
                }
        return s;
    }
}  // namespace ompl_semantic::datalog::detail
