#pragma once
// Internal: the state behind KnowledgeBase (program, base facts, compiled rules, relations).

#include <chrono>
#include <cstdint>
#include <map>
#include <set>
#include <unordered_map>

#include "Ast.h"
#include "ompl_semantic/ontology_rules/KnowledgeBase.h"

namespace YAML
{
    class Node;
}

namespace ompl_semantic::datalog
{
    namespace detail
    {
        enum class Type : std::uint8_t
        {
            Any,
            Id,
            String,
            Number,
            Vec3
        };
        const char *typeName(Type t);
        bool valueHasType(const Value &v, Type t);

        struct RelDecl
        {
            std::string name;
            std::vector<Type> types;
            std::vector<std::string> argNames;
            SourceLocation loc;
        };

        struct RuleSrc
        {
            Clause clause;
            std::string id;
            std::string doc;
        };

        struct ConstraintSrc
        {
            std::vector<Literal> body;
            Diagnostic::Severity severity = Diagnostic::Severity::Error;
            std::string message;
            std::string id;
            SourceLocation loc;
        };

        struct Restriction
        {
            std::string cls, prop, qualifier;
            long min = 0, max = -1;  // max -1 = unbounded
            Diagnostic::Severity severity = Diagnostic::Severity::Error;
            SourceLocation loc;
        };

        struct BaseFact
        {
            std::string pred;
            std::vector<Value> args;
            std::uint32_t source;  // index into Impl::sources
        };

        struct Interner
        {
            struct H
            {
                std::size_t operator()(const Value &v) const { return v.hash(); }
            };
            std::vector<Value> values;
            std::unordered_map<Value, std::uint32_t, H> map;
            std::size_t textBytes = 0;  // heap bytes of the texts of values and of their map keys
            std::uint32_t intern(const Value &v)
            {
                auto it = map.find(v);
                if (it != map.end())
                    return it->second;
                if (v.text().size() >= 16)  // beyond the small-string buffer: a heap copy in values, one in map
                    textBytes += 2 * (v.text().size() + 1);
                auto id = static_cast<std::uint32_t>(values.size());
                values.push_back(v);
                map.emplace(v, id);
                return id;
            }
            bool lookup(const Value &v, std::uint32_t &id) const
            {
                auto it = map.find(v);
                if (it == map.end())
                    return false;
                id = it->second;
                return true;
            }
        };

        constexpr std::uint32_t NONE = 0xffffffffu;

        /** Allocates large blocks (>= 4 MiB) with mmap and asks for transparent huge pages: fact
            tables are touched once and randomly, and page faults would otherwise dominate. */
        void *bigAllocate(std::size_t bytes);
        void bigDeallocate(void *p, std::size_t bytes);
        template <class T>
        struct BigAllocator
        {
            using value_type = T;
            BigAllocator() = default;
            template <class U>
            BigAllocator(const BigAllocator<U> &)
            {
            }
            T *allocate(std::size_t n)
            {
                return static_cast<T *>(bigAllocate(n * sizeof(T)));
            }
            void deallocate(T *p, std::size_t n)
            {
                bigDeallocate(p, n * sizeof(T));
            }
            template <class U>
            bool operator==(const BigAllocator<U> &) const
            {
                return true;
            }
            template <class U>
            bool operator!=(const BigAllocator<U> &) const
            {
                return false;
            }
        };
        template <class T>
        using BigVector = std::vector<T, BigAllocator<T>>;

        inline std::uint64_t hashTuple(const std::uint32_t *t, std::size_t n)
        {
            std::uint64_t h = 0x84222325cbf29ce4ULL;
            for (std::size_t i = 0; i < n; ++i)
            {
                h ^= t[i];
                h *= 0x9E3779B97F4A7C15ULL;
                h ^= h >> 29;
            }
            return h;
        }

        struct Relation;

        /** Hash index on a subset of positions: key -> chain of tuple ids, newest first. Built lazily. */
        struct Index
        {
            std::vector<std::uint32_t> cols;
            BigVector<std::uint64_t> table;  // (hash32 << 32) | (head + 1), 0 = empty
            std::size_t used = 0;
            BigVector<std::uint32_t> next;
            std::uint32_t upTo = 0;
            void catchUp(const Relation &r);
            std::uint32_t find(const Relation &r, const std::uint32_t *key) const;

        private:
            void grow(const Relation &r);
        };

        struct Relation
        {
            std::string name;
            std::uint32_t arity = 0;
            std::vector<Type> types;
            BigVector<std::uint32_t> data;
            std::uint32_t count = 0;
            BigVector<std::uint64_t> table;  // hash set: (hash32 << 32) | (id + 1)
            std::map<std::uint32_t, std::unique_ptr<Index>> indexes;
            BigVector<std::uint32_t> prov;  // per tuple: offset into Impl::provData, or NONE
            std::uint32_t deltaLo = 0, deltaHi = 0, allHi = 0;

            const std::uint32_t *tuple(std::uint32_t i) const { return data.data() + std::size_t(i) * arity; }
            std::uint32_t find(const std::uint32_t *t) const;
            /** Returns the id of the new tuple or NONE if it was present. */
            std::uint32_t insert(const std::uint32_t *t);
            /** Makes room for \a n more tuples without rehashing (then insertHashed may be used). */
            void reserve(std::size_t n);
            std::uint32_t insertHashed(const std::uint32_t *t, std::uint64_t h);
            void prefetchSlot(std::uint64_t h) const
            {
                __builtin_prefetch(&table[(h >> 32) & (table.size() - 1)]);
            }
            /** Prefetches the tuple an entry at the home slot of h refers to, if its hash matches. */
            void prefetchCandidate(std::uint64_t h) const
            {
                std::uint64_t e = table[(h >> 32) & (table.size() - 1)];
                if (e != 0 && static_cast<std::uint32_t>(e >> 32) == static_cast<std::uint32_t>(h >> 32))
                    __builtin_prefetch(tuple(static_cast<std::uint32_t>(e) - 1));
            }
            Index *index(std::uint32_t mask);

        private:
            void grow();
        };

        // ---- compiled rules ----
        struct ArgSpec
        {
            enum Kind : std::uint8_t
            {
                Const,
                Bound,
                Bind,
                Check,
                Ignore  // anonymous in a negation
            } kind;
            std::uint32_t v;  // value id or slot
        };

        struct CExpr
        {
            Expr::Kind kind;
            std::uint32_t v = 0;  // slot or value id
            char op = 0;
            std::vector<CExpr> kids;
        };

        enum class Range : std::uint8_t
        {
            All,
            Old,
            Delta
        };

        struct Op
        {
            enum class Kind
            {
                Scan,
                Negation,
                Compare,
                Assign,
                Host,
                Aggregate
            } kind;
            std::uint32_t rel = 0;
            std::vector<ArgSpec> args;
            std::uint32_t mask = 0;
            bool fullKey = false;
            Index *index = nullptr;
            Range range = Range::All;
            int matchSlot = -1;
            CExpr lhs, rhs;
            char cmp = '=';  // = ! (!=) < l (<=) > g (>=)
            std::uint32_t target = 0;
            std::uint32_t host = 0;
            std::vector<Op> sub;
            std::string aggOp;
            int aggTarget = -1;
            std::vector<std::uint32_t> groupFree;  // group slots not bound before the aggregate
            std::vector<std::uint32_t> local;      // all other slots of the aggregate body
        };

        struct CompiledRule
        {
            int src = -1;  // index into rules
            std::uint32_t headRel = 0;
            std::vector<ArgSpec> head;
            std::vector<Op> full;
            std::vector<std::vector<Op>> deltas;  // one per recursive body atom
            std::uint32_t nslots = 0;
            int nmatch = 0;
            std::vector<std::string> slotNames;
        };

        struct HostPred
        {
            std::size_t arity;
            HostFn fn;
        };

        void registerGeometry(KnowledgeBase &kb);

        /** The error of a bad query or why() call: "WHAT in 'TEXT'". */
        DatalogError queryError(const std::string &what, const std::string &text, const SourceLocation &loc = {"query"});
    }  // namespace detail

    struct KnowledgeBase::Impl
    {
        using Severity = Diagnostic::Severity;
        // ---- program ----
        std::vector<Diagnostic> diags;
        std::size_t loadDiagCount = 0;
        std::set<std::string> loaded;
        std::vector<std::string> importStack;
        std::map<std::string, detail::RelDecl> decls;
        std::vector<detail::RuleSrc> rules;
        std::map<std::string, SourceLocation> ruleIds;  // where each rule id given in a file was written first
        std::vector<detail::ConstraintSrc> constraints;
        std::vector<detail::Restriction> restrictions;
        std::vector<NamedQuery> queries;
        std::map<std::string, SourceLocation> classes;
        std::vector<detail::BaseFact> facts;
        std::vector<SourceLocation> sources;
        std::map<std::string, std::uint32_t> labelSources;
        std::map<std::string, detail::HostPred> hosts;
        std::size_t limit = 100000000;
        /** The evaluation budget (KnowledgeBase::setEvaluationBudget, options: time_limit, memory_limit). */
        double timeLimit = 3.0;                     // seconds of evaluate(), wall clock
        bool timeLimitSet = false;                  // else 3 s + 20 us per base fact, set by evaluate()
        std::size_t memoryLimit = std::size_t(1) << 30;  // bytes of the engine's own fact storage
        bool provenance = true;

        // ---- evaluation state ----
        bool evaluated = false;
        detail::Interner values;
        std::vector<detail::Relation> rels;
        std::unordered_map<std::string, std::uint32_t> relId;
        std::vector<detail::CompiledRule> compiled;
        detail::BigVector<std::uint32_t> provData;
        std::size_t derived = 0;
        std::chrono::steady_clock::time_point evaluationStart;
        std::size_t nextMemoryCheck = 0;  // the derived-fact count at which storageBytes() is measured next

        /** \brief The bytes the engine holds for facts: tuples, hash tables, indexes, provenance, interned values.
            Counted from the containers' capacities (deterministic), not read from the process. */
        std::size_t storageBytes() const;

        void error(const SourceLocation &loc, const std::string &msg, const std::string &ruleId = "")
        {
            diags.push_back({Severity::Error, loc, ruleId, msg});
        }

        // Loader.cpp
        void loadFile(const std::string &path, const SourceLocation *from);
        void loadText(const std::string &text, const std::string &name, const std::string &dir);
        void loadDocument(const YAML::Node &root, const std::string &raw, const std::string &file, const std::string &dir);

        /** "name(v1, v2)": the text of tuple \a t of \a r. */
        std::string tupleText(const detail::Relation &r, std::uint32_t t) const;

        // Pipeline.cpp (the stages are in Pipeline.h)
        void evaluate();
    };
}  // namespace ompl_semantic::datalog
