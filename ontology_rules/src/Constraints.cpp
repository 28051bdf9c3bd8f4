// Stage 6 of evaluate(): the constraints. Each distinct message of a solution of a denial's body becomes a
// diagnostic, located at the input the user wrote when the violation comes from a located host fact.
#include <cctype>
#include <map>

#include "Exec.h"
#include "Pipeline.h"
#include "RuleCompiler.h"

namespace ompl_semantic::datalog::detail
{
    namespace
    {
        /** A host program's source label "file:line:col" (e.g. an action of an experiment file) as a location. */
        bool labelLocation(const std::string &label, SourceLocation &out)
        {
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
                return false;
            out = SourceLocation{label.substr(0, c1), std::stoi(label.substr(c1 + 1, c2 - c1 - 1)),
                                 std::stoi(label.substr(c2 + 1))};
            return true;
        }

        /** One constraint: its plan, and the relation of each tuple its positive atoms match. */
        class ConstraintCheck
        {
        public:
            ConstraintCheck(KnowledgeBase::Impl &kb, const ConstraintSrc &c) : kb_(kb), c_(c), cc_{kb, cr_, {}}
            {
                std::vector<const Literal *> body;
                for (const auto &l : c.body)
                    body.push_back(&l);
                // Record the tuple matched by each positive atom, to locate a violation at its input.
                std::vector<int> matchIdx;
                for (const auto &l : c.body)
                {
                    const bool rel =
                        l.kind == Literal::Kind::Positive && !kb.hosts.count(l.atom.pred) && kb.relId.count(l.atom.pred);
                    matchIdx.push_back(rel ? static_cast<int>(slotRel_.size()) : -1);
                    if (rel)
                        slotRel_.push_back(kb.relId.at(l.atom.pred));
                }
                std::vector<bool> bound;
                ops_ = cc_.plan(body, bound, -1, nullptr, &matchIdx, {});
            }

            /** Reports every distinct message of the body's solutions. */
            void run()
            {
                Exec ce{kb_, std::vector<std::uint32_t>(cc_.slots.size() + 1, 0),
                        std::vector<std::uint32_t>(slotRel_.size() + 1, 0)};
                std::map<std::string, SourceLocation> messages;
                auto collect = [&]() {
                    std::string m = message(ce);
                    if (!messages.count(m))
                        messages.emplace(m, locate(ce));
                };
                ce.run(ops_, 0, collect);
                for (const auto &[m, where] : messages)
                    kb_.diags.push_back({c_.severity, where, c_.id, m});
            }

        private:
            /** The message with its {?var} replaced by the values of the solution. */
            std::string message(const Exec &ce) const
            {
                std::string m;
                const std::string &t = c_.message;
                for (std::size_t i = 0; i < t.size(); ++i)
                {
                    if (t[i] == '{' && i + 1 < t.size() && t[i + 1] == '?')
                    {
                        std::size_t e = t.find('}', i);
                        if (e != std::string::npos)
                        {
                            std::string v = t.substr(i + 2, e - i - 2);
                            auto it = cc_.slots.find(v);
                            m += it != cc_.slots.end() ? valueText(kb_.values.values[ce.env[it->second]]) : "?" + v;
                            i = e;
                            continue;
                        }
                    }
                    m += t[i];
                }
                return m;
            }

            /** A violation whose first matched input fact came from the host program with a file location as its
                label (e.g. an action of an experiment file) is reported there: that is what the user wrote and must
                change. Otherwise it is reported at the constraint. */
            SourceLocation locate(const Exec &ce) const
            {
                for (std::size_t slot = 0; kb_.provenance && slot < slotRel_.size(); ++slot)
                {
                    const Relation &r = kb_.rels[slotRel_[slot]];
                    const std::uint32_t t = ce.matched[slot];
                    if (t >= r.prov.size() || r.prov[t] == NONE || kb_.provData[r.prov[t]] != NONE)
                        continue;
                    const SourceLocation &src = kb_.sources[kb_.provData[r.prov[t] + 1]];
                    if (src.line > 0)
                        continue;  // a fact of a knowledge file
                    SourceLocation where;
                    if (labelLocation(src.file, where))
                        return where;
                }
                return c_.loc;
            }

            KnowledgeBase::Impl &kb_;
            const ConstraintSrc &c_;
            CompiledRule cr_;
            Compiler cc_;
            std::vector<std::uint32_t> slotRel_;
            std::vector<Op> ops_;
        };
    }  // namespace

    void checkConstraints(KnowledgeBase::Impl &kb)
    {
        for (const auto &c : kb.constraints)
            ConstraintCheck(kb, c).run();
    }
}  // namespace ompl_semantic::datalog::detail
