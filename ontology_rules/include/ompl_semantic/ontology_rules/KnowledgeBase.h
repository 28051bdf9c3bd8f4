#pragma once

/* The knowledge base: knowledge files (YAML) with relations, classes, properties, facts, rules,
   constraints and queries, evaluated bottom-up (semi-naive, stratified negation and aggregates).
   The language is documented in ontology_rules/README.md. In short:

     reach(?x, ?z) :- reach(?x, ?y), edge(?y, ?z).          rule (the final '.' is optional)
     safe(?x) :- node(?x), not bad(?x).                     stratified negation ('_' = any value)
     near(?a, ?b) :- pos(?a, ?p), pos(?b, ?q), distance(?p, ?q, ?d), ?d < 0.01.
     next(?y) :- n(?x), ?y = ?x * 2 + 1.                    arithmetic binds ?y
     degree(?x, ?n) :- ?n = count { edge(?x, ?y) }.         aggregates
     lightest(?b, ?m) :- ?m = min ?w { part(?b, ?p), weight(?p, ?w) }.

   An aggregate `?r = OP [?t] { literals }` (a ':' may precede the braces, and a single atom
   needs no braces: `?n = count : edge(?x, ?y)`, which must be quoted in YAML) with OP one of
   count, sum, min, max, list (list = the sorted distinct values of ?t joined with ", ", a string)
   is grouped by the variables of its body that also occur outside it (in the head or in other
   body literals); the others are local to it. count and sum range over the distinct bindings of
   the body. When all group variables are already bound and the body has no solution, count and
   sum give 0 and list gives ""; min and max give no result. */

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ompl_semantic/ontology_rules/Value.h"

namespace ompl_semantic::datalog
{
    /** \brief A host predicate: called with one entry per argument (std::nullopt = unbound), it
        returns zero or more complete tuples; tuples that disagree with the bound arguments are
        dropped by the engine. Must be deterministic and must not call back into the engine. */
    using HostFn = std::function<std::vector<std::vector<Value>>(const std::vector<std::optional<Value>> &args)>;

    /** \brief One answer of a query: (variable name without '?', value) in order of first
        appearance in the query. */
    using Answer = std::vector<std::pair<std::string, Value>>;

    /** \brief A proof of a fact: a base fact (ruleId empty, source = file location or C++ label)
        or the rule that first derived it with the proofs of the facts its positive body atoms
        matched. Negated atoms, comparisons, aggregates and host predicates are listed in
        `conditions` (as text, already ground). */
    struct ProofNode
    {
        std::string fact;
        bool base = true;         // a base fact (from a file or C++), else derived by a rule
        std::string ruleId;       // the deriving rule's id (empty if it has none, or for a base fact)
        SourceLocation location;  // the rule's location, or where the base fact came from
        std::vector<std::string> conditions;
        std::vector<ProofNode> children;
        bool truncated = false;  // depth limit reached below this node
    };

    /** \brief A query declared in a knowledge file. */
    struct NamedQuery
    {
        std::string id;
        std::string text;
        SourceLocation location;
    };

    class KnowledgeBase
    {
    public:
        /** \brief Creates an empty knowledge base with the built-in relation instance_of(id, id) and
            the geometry host predicates dot, angle, distance, neg registered. */
        KnowledgeBase();
        ~KnowledgeBase();
        KnowledgeBase(KnowledgeBase &&) noexcept;
        KnowledgeBase &operator=(KnowledgeBase &&) noexcept;

        /** \brief Parses a knowledge file and its imports (paths relative to the importing file).
            Problems are collected in diagnostics(); nothing is thrown for bad input. */
        void loadFile(const std::string &path);
        /** \brief As loadFile, for YAML text; \a name is used in locations, and relative imports are
            resolved against its directory. */
        void loadString(const std::string &yamlText, const std::string &name);

        /** \brief Adds a base fact from C++, with an optional source label shown by why(). Arity and
            types are checked by evaluate(). */
        void addFact(const std::string &predicate, std::vector<Value> args, const std::string &source = "");
        /** \brief Registers (or replaces) a host predicate usable in rule bodies. */
        void registerHostPredicate(const std::string &name, std::size_t arity, HostFn fn);

        /** \brief Maximum number of derived facts (default 10^8); evaluate() throws when it is hit. */
        void setDerivedFactLimit(std::size_t n);
        /** \brief The budget of evaluate(): at most \a seconds of wall-clock time (default 3 s plus 20 us per base fact) and at most \a bytes of
            fact storage (default 1 GiB: tuples, hash tables, indexes, provenance and interned values, counted by the
            engine from its containers, so the same program stops at the same fact). evaluate() throws a located
            DatalogError at the rule being evaluated when either is exceeded, so that a rule that never terminates
            ends in seconds instead of exhausting the machine. Knowledge files may set them (options: time_limit,
            memory_limit in MiB). \throws std::invalid_argument unless both are positive. */
        void setEvaluationBudget(double seconds, std::size_t bytes);
        /** \brief Provenance recording for why() (on by default). */
        void setProvenance(bool on);

        const std::vector<Diagnostic> &diagnostics() const;
        bool hasErrors() const;
        /** \brief Throws DatalogError carrying every error diagnostic, if there is one. */
        void throwIfErrors() const;

        /** \brief Checks the program (unknown predicates, arity, types, safety, stratification), then,
            if no error was found so far, evaluates it from the base facts and runs the constraints and
            cardinality checks. Findings go to diagnostics(). Can be called again after adding facts
            (evaluation restarts from the base facts).
            \throws DatalogError when the derived-fact limit or the evaluation budget is hit. */
        void evaluate();
        bool evaluated() const;

        /** \brief Answers of a query: an atom or a conjunction of literals ("p(?x, a)",
            "p(?x), not q(?x), ?x != b"), distinct and sorted by value. A query without variables
            gives one empty answer when it holds.
            \throws DatalogError on a malformed query, an unknown predicate or before evaluate(). */
        std::vector<Answer> query(const std::string &text) const;
        /** \brief The queries declared in the loaded files, in load order. */
        const std::vector<NamedQuery> &queries() const;

        /** \brief Proof tree of a ground atom as indented text.
            \throws DatalogError if the atom is malformed or does not hold. */
        std::string why(const std::string &groundAtom) const;
        /** \brief The same proof as a tree (maxDepth bounds it; deeper nodes are marked truncated). */
        ProofNode proof(const std::string &groundAtom, std::size_t maxDepth = 64) const;

        std::size_t derivedFactCount() const;
        /** \brief Number of facts (base and derived) of a relation after evaluate(); 0 if unknown. */
        std::size_t factCount(const std::string &predicate) const;

        /** \brief Implementation detail (declared public only so that the engine's translation units
            can name it). */
        struct Impl;

    private:
        std::unique_ptr<Impl> impl_;
    };

    /** \brief The directory of the shipped knowledge files: $OMPL_SEMANTIC_KNOWLEDGE if set; else the source
        tree's knowledge/ the library was built from, if it still exists; else where `cmake --install` puts it
        (DATADIR/ompl_semantic/knowledge under the install prefix configured at build time). A package installed
        with another --prefix and without its source tree needs $OMPL_SEMANTIC_KNOWLEDGE. */
    std::string shippedKnowledgeDir();

    /** \brief Formats a proof tree as indented text (what why() returns). */
    std::string formatProof(const ProofNode &node);
}  // namespace ompl_semantic::datalog
