// Stage 5 of evaluate(): semi-naive evaluation, component by component (Tarjan order = dependencies first). Each
// component runs its rules' full plans once, then their delta plans while the last iteration derived new facts.
#include <set>

#include "EvaluationBudget.h"
#include "Exec.h"
#include "Pipeline.h"

namespace ompl_semantic::datalog::detail
{
    namespace
    {
        /** \brief The derivation buffer. Derived tuples are buffered and inserted in batches: the hash-table slots
            are prefetched, which hides most cache misses. Deferring is safe because the tuples of an iteration are
            never read in the same iteration (scans stop at the ranges fixed when it started). A buffered entry is
            the head tuple, then (with provenance) the tuples its body atoms matched. */
        class DerivationBuffer
        {
        public:
            explicit DerivationBuffer(KnowledgeBase::Impl &kb) : kb_(kb), budget_{kb}
            {
            }

            /** The rule whose matches are added next. */
            void start(const CompiledRule &cr)
            {
                current_ = &cr;
                stride_ = cr.head.size() + (kb_.provenance ? cr.nmatch : 0);
                if (stride_ == 0)
                    stride_ = 1;
            }

            /** Adds the head of the current rule under \a ex's bindings. */
            void add(const Exec &ex)
            {
                const CompiledRule &cr = *current_;
                for (const auto &h : cr.head)
                    pending_.push_back(h.kind == ArgSpec::Const ? h.v : ex.env[h.v]);
                if (kb_.provenance)
                    pending_.insert(pending_.end(), ex.matched.begin(), ex.matched.begin() + cr.nmatch);
                if (cr.head.size() + (kb_.provenance ? cr.nmatch : 0) == 0)
                    pending_.push_back(0);  // zero-arity head without provenance: one placeholder word
                if (pending_.size() >= 512 * stride_)
                    flush();
            }

            /** Inserts the buffered tuples, records the provenance of the new ones and checks the budget. */
            void flush();

        private:
            void recordProvenance(Relation &r, std::uint32_t t, const std::uint32_t *entry);

            KnowledgeBase::Impl &kb_;
            EvaluationBudget budget_;
            const CompiledRule *current_ = nullptr;
            std::vector<std::uint32_t> pending_;
            std::vector<std::uint64_t> hashes_;
            std::size_t stride_ = 0;
        };

        void DerivationBuffer::flush()
        {
            if (pending_.empty())
                return;
            const CompiledRule &cr = *current_;
            Relation &r = kb_.rels[cr.headRel];
            const std::size_t n = pending_.size() / stride_;
            r.reserve(n);
            hashes_.resize(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                hashes_[i] = hashTuple(&pending_[i * stride_], r.arity);
                r.prefetchSlot(hashes_[i]);
            }
            for (std::size_t i = 0; i < n; ++i)
                r.prefetchCandidate(hashes_[i]);
            std::uint32_t last = NONE;
            for (std::size_t i = 0; i < n; ++i)
            {
                const std::uint32_t *tp = &pending_[i * stride_];
                std::uint32_t t = r.insertHashed(tp, hashes_[i]);
                if (t == NONE)
                    continue;
                last = t;
                budget_.countDerived(cr, t);
                if (kb_.provenance)
                    recordProvenance(r, t, tp);
            }
            pending_.clear();
            if (r.count > 0)
                budget_.check(cr, last != NONE ? last : r.count - 1);
        }

        /** A derived fact's provenance: the rule, the number of matched tuples, the matched tuples. */
        void DerivationBuffer::recordProvenance(Relation &r, std::uint32_t t, const std::uint32_t *entry)
        {
            const CompiledRule &cr = *current_;
            r.prov.resize(t, NONE);
            r.prov.push_back(static_cast<std::uint32_t>(kb_.provData.size()));
            kb_.provData.push_back(static_cast<std::uint32_t>(current_ - kb_.compiled.data()));
            kb_.provData.push_back(static_cast<std::uint32_t>(cr.nmatch));
            kb_.provData.insert(kb_.provData.end(), entry + r.arity, entry + r.arity + cr.nmatch);
        }

        /** The semi-naive iteration over the components of a program. */
        class SemiNaive
        {
        public:
            SemiNaive(KnowledgeBase::Impl &kb, const Strata &strata, const RulesOfComponents &rulesOf)
              : kb_(kb), strata_(strata), rulesOf_(rulesOf), ex_{kb, {}, {}}, buffer_(kb)
            {
            }

            void run()
            {
                for (std::size_t s = 0; s < strata_.sccs.size(); ++s)
                    if (!rulesOf_[s].empty())
                        evaluateComponent(s);
                for (auto &r : kb_.rels)
                {
                    r.deltaLo = 0;
                    r.deltaHi = r.allHi = r.count;
                    if (kb_.provenance)
                        r.prov.resize(r.count, NONE);
                }
            }

        private:
            void evaluateComponent(std::size_t s);
            /** The new facts of the last iteration become the delta of the next. */
            void advance(const std::vector<std::uint32_t> &mine, bool fromDelta);
            void runPlan(const CompiledRule &cr, const std::vector<Op> &ops);
            void reportFault(const CompiledRule &cr);

            KnowledgeBase::Impl &kb_;
            const Strata &strata_;
            const RulesOfComponents &rulesOf_;
            Exec ex_;
            DerivationBuffer buffer_;
            std::set<std::size_t> faulty_;  // rules with an arithmetic error reported
        };

        void SemiNaive::evaluateComponent(std::size_t s)
        {
            std::vector<std::uint32_t> mine;
            for (int v : strata_.sccs[s])
                mine.push_back(kb_.relId[strata_.names[v]]);
            for (auto id : mine)
                kb_.rels[id].allHi = kb_.rels[id].count;
            const std::vector<std::size_t> &rules = rulesOf_[s];
            for (auto ri : rules)
                runPlan(kb_.compiled[ri], kb_.compiled[ri].full);
            bool recursive = false;
            for (auto ri : rules)
                recursive = recursive || !kb_.compiled[ri].deltas.empty();
            advance(mine, false);
            while (recursive)
            {
                bool any = false;
                for (auto id : mine)
                    any = any || kb_.rels[id].deltaHi > kb_.rels[id].deltaLo;
                if (!any)
                    break;
                for (auto ri : rules)
                    for (const auto &d : kb_.compiled[ri].deltas)
                        runPlan(kb_.compiled[ri], d);
                advance(mine, true);
            }
            for (auto id : mine)
                kb_.rels[id].deltaLo = 0, kb_.rels[id].deltaHi = kb_.rels[id].allHi = kb_.rels[id].count;
        }

        void SemiNaive::advance(const std::vector<std::uint32_t> &mine, bool fromDelta)
        {
            for (auto id : mine)
            {
                Relation &r = kb_.rels[id];
                r.deltaLo = fromDelta ? r.deltaHi : r.allHi;
                r.deltaHi = r.allHi = r.count;
            }
        }

        void SemiNaive::runPlan(const CompiledRule &cr, const std::vector<Op> &ops)
        {
            buffer_.start(cr);
            ex_.env.assign(cr.nslots + 1, 0);
            ex_.matched.assign(cr.nmatch + 1, 0);
            auto emit = [this]() { buffer_.add(ex_); };
            ex_.run(ops, 0, emit);
            buffer_.flush();
            if (!ex_.fault.empty())
                reportFault(cr);
        }

        /** Once per rule: the first faulty match, located at the rule; the faulty matches derive nothing. */
        void SemiNaive::reportFault(const CompiledRule &cr)
        {
            if (faulty_.insert(cr.src).second)
            {
                const Clause &c = kb_.rules[cr.src].clause;
                kb_.diags.push_back({Diagnostic::Severity::Error, c.loc, kb_.rules[cr.src].id,
                                     "arithmetic error in a rule of " + kb_.rels[cr.headRel].name + ": " + ex_.fault});
            }
            ex_.fault.clear();
        }
    }  // namespace

    void evaluateStrata(KnowledgeBase::Impl &kb, const Strata &strata, const RulesOfComponents &rulesOf)
    {
        SemiNaive(kb, strata, rulesOf).run();
    }
}  // namespace ompl_semantic::datalog::detail
