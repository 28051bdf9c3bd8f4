// The C++ API of the engine: values, programmatic facts with source labels, host predicates,
// queries, proofs, limits and error reporting.
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

#include "ompl_semantic/ontology_rules/KnowledgeBase.h"

using namespace ompl_semantic::datalog;

namespace
{
    std::string dump(const KnowledgeBase &kb)
    {
        std::string s;
        for (const auto &d : kb.diagnostics())
            s += d.str() + "\n";
        return s;
    }
}  // namespace

TEST(Value, FormatsAndOrders)
{
    EXPECT_EQ(Value::symbol("pen1").str(), "pen1");
    EXPECT_EQ(Value::string("a \"b\"").str(), "\"a \\\"b\\\"\"");
    EXPECT_EQ(Value::number(0.005).str(), "0.005");
    EXPECT_EQ(Value::number(300).str(), "300");
    EXPECT_EQ(Value::number(-0.0).str(), "0");
    EXPECT_EQ(Value::vec3(0, -0.5, 1).str(), "[0, -0.5, 1]");
    EXPECT_TRUE(Value::symbol("z") < Value::string("a"));
    EXPECT_TRUE(Value::string("z") < Value::number(-1));
    EXPECT_TRUE(Value::number(2) < Value::number(10));
    EXPECT_TRUE(Value::number(10) < Value::vec3(0, 0, 0));
    EXPECT_EQ(Value::number(-0.0), Value::number(0.0));
}

TEST(Diagnostic, Formats)
{
    Diagnostic d{Diagnostic::Severity::Error, {"rules/mapping.yaml", 12, 5}, "shape_aligned", "bad"};
    EXPECT_EQ(d.str(), "rules/mapping.yaml:12:5: error: bad [shape_aligned]");
    d.severity = Diagnostic::Severity::Warning;
    d.ruleId.clear();
    d.location = {"scene:pen1"};
    EXPECT_EQ(d.str(), "scene:pen1: warning: bad");
}

TEST(KnowledgeBase, ProgrammaticFactsCarryTheirSource)
{
    KnowledgeBase kb;
    kb.loadString("relations:\n  - \"edge(a: id, b: id)\"\nrules:\n  - id: r1\n    rule: reach(?x, ?y) :- edge(?x, ?y).\n"
                  "  - id: r2\n    rule: reach(?x, ?z) :- reach(?x, ?y), edge(?y, ?z).\n",
                  "mem.yaml");
    kb.addFact("edge", {Value::symbol("a"), Value::symbol("b")}, "scene:pen1");
    kb.addFact("edge", {Value::symbol("b"), Value::symbol("c")});
    kb.evaluate();
    ASSERT_FALSE(kb.hasErrors()) << dump(kb);
    EXPECT_EQ(kb.derivedFactCount(), 3u);
    EXPECT_EQ(kb.why("reach(a, c)"), "reach(a, c)  [rule r2 at mem.yaml:7:11]\n"
                                     "  reach(a, b)  [rule r1 at mem.yaml:5:11]\n"
                                     "    edge(a, b)  [fact from scene:pen1]\n"
                                     "  edge(b, c)  [fact from C++]\n");
    ProofNode p = kb.proof("reach(a, c)");
    EXPECT_EQ(p.ruleId, "r2");
    EXPECT_EQ(p.location.line, 7);
    ASSERT_EQ(p.children.size(), 2u);
    EXPECT_EQ(p.children[0].children.at(0).location.file, "scene:pen1");
    EXPECT_TRUE(p.children[1].base);
    EXPECT_FALSE(p.base);
    EXPECT_THROW(kb.why("reach(c, a)"), DatalogError);
    EXPECT_THROW(kb.why("reach(?x, a)"), DatalogError);

    // re-evaluation after adding facts starts from the base facts
    kb.addFact("edge", {Value::symbol("c"), Value::symbol("d")});
    kb.evaluate();
    EXPECT_EQ(kb.query("reach(a, ?y)").size(), 3u);
    EXPECT_EQ(kb.derivedFactCount(), 6u);
}

TEST(KnowledgeBase, ProgrammaticFactTypeErrorsNameTheSource)
{
    KnowledgeBase kb;
    kb.loadString("relations:\n  - \"has_origin(b: id, p: vec3)\"\n", "mem.yaml");
    kb.addFact("has_origin", {Value::symbol("pen1"), Value::number(3)}, "scene:pen1");
    kb.addFact("has_origin", {Value::symbol("pen1")}, "scene:pen2");
    kb.evaluate();
    ASSERT_EQ(kb.diagnostics().size(), 2u) << dump(kb);
    EXPECT_EQ(kb.diagnostics()[0].str(), "scene:pen1: error: type mismatch: has_origin argument 2 must be vec3, found 3");
    EXPECT_EQ(kb.diagnostics()[1].str(),
              "scene:pen2: error: arity mismatch: has_origin used with 1 argument, but declared with 2 at mem.yaml:2:6");
    EXPECT_THROW(kb.throwIfErrors(), DatalogError);
    EXPECT_FALSE(kb.evaluated());
    EXPECT_THROW(kb.query("has_origin(?b, ?p)"), DatalogError);
}

TEST(KnowledgeBase, HostPredicates)
{
    KnowledgeBase kb;
    // range(?lo, ?hi, ?x): every integer lo <= x < hi (lo and hi bound)
    kb.registerHostPredicate("range", 3, [](const std::vector<std::optional<Value>> &a) {
        std::vector<std::vector<Value>> out;
        if (!a[0] || !a[1])
            return out;
        for (double x = a[0]->number(); x < a[1]->number(); x += 1)
            out.push_back({*a[0], *a[1], Value::number(x)});
        return out;
    });
    kb.loadString("facts:\n  - span(s1, 0, 3)\n  - span(s2, 5, 6)\n"
                  "rules:\n  - member(?s, ?x) :- range(?lo, ?hi, ?x), span(?s, ?lo, ?hi).\n"
                  "  - two(?s) :- span(?s, ?lo, ?hi), range(?lo, ?hi, 2).\n",
                  "host.yaml");
    kb.evaluate();
    ASSERT_FALSE(kb.hasErrors()) << dump(kb);
    auto m = kb.query("member(?s, ?x)");
    ASSERT_EQ(m.size(), 4u);
    EXPECT_EQ(m[3][0].second.str(), "s2");
    EXPECT_EQ(m[3][1].second.str(), "5");
    EXPECT_EQ(kb.query("two(?s)").size(), 1u);
    // geometry built-ins are available in queries too
    auto d = kb.query("dot([1, 2, 3], [1, 0, 1], ?d)");
    ASSERT_EQ(d.size(), 1u);
    EXPECT_DOUBLE_EQ(d[0][0].second.number(), 4.0);
    EXPECT_EQ(kb.query("neg(?u, [0, 0, 1])")[0][0].second.str(), "[0, 0, -1]");
}

TEST(KnowledgeBase, QueriesAreSortedAndValidated)
{
    KnowledgeBase kb;
    kb.loadString("facts:\n  - p(c, 3)\n  - p(a, 1)\n  - p(b, 2)\n  - p(a, 1)\n", "q.yaml");
    kb.evaluate();
    auto a = kb.query("p(?x, ?n), ?n >= 2");
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0][0].second.str(), "b");
    EXPECT_EQ(a[1][0].second.str(), "c");
    EXPECT_EQ(kb.query("p(a, 1)").size(), 1u);  // one empty answer: it holds
    EXPECT_TRUE(kb.query("p(a, 2)").empty());
    EXPECT_EQ(kb.query("p(?x, _)").size(), 3u);
    EXPECT_EQ(kb.query("?n = count { p(?x, ?y) }")[0][0].second.str(), "3");
    try
    {
        kb.query("p(?x, ");
        FAIL() << "no exception";
    }
    catch (const DatalogError &e)
    {
        ASSERT_EQ(e.diagnostics().size(), 1u);
        EXPECT_TRUE(std::regex_search(e.what(), std::regex("syntax error")));
    }
    EXPECT_THROW(kb.query("q(?x)"), DatalogError);
    EXPECT_THROW(kb.query("p(?x)"), DatalogError);
    EXPECT_THROW(kb.query("p(?x, ?y), ?z > 1"), DatalogError);
}

TEST(KnowledgeBase, DerivedFactLimitThrows)
{
    KnowledgeBase kb;
    kb.loadString("facts:\n  - n(0)\nrules:\n  - n(?y) :- n(?x), ?y = ?x + 1.\n", "runaway.yaml");
    kb.setDerivedFactLimit(500);
    try
    {
        kb.evaluate();
        FAIL() << "no exception";
    }
    catch (const DatalogError &e)
    {
        ASSERT_EQ(e.diagnostics().size(), 1u);
        EXPECT_EQ(e.diagnostics()[0].location.str(), "runaway.yaml:4:5");
        EXPECT_NE(std::string(e.what()).find("derived-fact limit of 500"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(kb.evaluated());
    EXPECT_TRUE(kb.hasErrors());
}

TEST(KnowledgeBase, ProvenanceCanBeSwitchedOff)
{
    KnowledgeBase kb;
    kb.setProvenance(false);
    kb.loadString("facts:\n  - e(a, b)\nrules:\n  - r(?x, ?y) :- e(?x, ?y).\n", "p.yaml");
    kb.evaluate();
    EXPECT_EQ(kb.query("r(a, b)").size(), 1u);
    EXPECT_THROW(kb.why("r(a, b)"), DatalogError);
}

TEST(KnowledgeBase, MissingFileIsADiagnostic)
{
    KnowledgeBase kb;
    kb.loadFile("/nonexistent/knowledge.yaml");
    ASSERT_EQ(kb.diagnostics().size(), 1u);
    EXPECT_EQ(kb.diagnostics()[0].str(), "/nonexistent/knowledge.yaml: error: cannot open knowledge file "
                                         "'/nonexistent/knowledge.yaml'");
}

TEST(KnowledgeBase, ShippedKnowledgeDirCanBeOverridden)
{
    EXPECT_EQ(shippedKnowledgeDir(), std::string(OMPL_SEMANTIC_KNOWLEDGE_DIR));
    setenv("OMPL_SEMANTIC_KNOWLEDGE", "/tmp/elsewhere", 1);
    EXPECT_EQ(shippedKnowledgeDir(), "/tmp/elsewhere");
    unsetenv("OMPL_SEMANTIC_KNOWLEDGE");
}

TEST(KnowledgeBase, BlockScalarColumns)
{
    KnowledgeBase kb;
    kb.loadString("rules:\n  - |\n    p(?x) :- q(?x),\n      r(?x) s.\n", "block.yaml");
    ASSERT_EQ(kb.diagnostics().size(), 1u);
    EXPECT_EQ(kb.diagnostics()[0].str(), "block.yaml:4:13: error: syntax error: expected ',' or '.' after a body literal, "
                                         "found 's'");
}

// A rule id is unique across files: a second rule with the id of a loaded one is a located error that points at the
// first. One entry with several clauses keeps its one id, and the ids the engine gives class and property axioms
// are not checked.
TEST(KnowledgeBase, DuplicateRuleIdsAcrossFilesAreLocatedErrors)
{
    KnowledgeBase kb;
    kb.loadString("rules:\n  - id: r1\n    rule: p(?x) :- q(?x).\n", "first.yaml");
    kb.loadString("facts:\n  - q(a)\nrules:\n  - id: r2\n    rule: p(?x) :- q(?x).\n  - id: r1\n"
                  "    rule: \"p(?x) :- q(?x). p(?x) :- p(?x).\"\n",
                  "second.yaml");
    ASSERT_EQ(kb.diagnostics().size(), 1u) << dump(kb);
    EXPECT_EQ(kb.diagnostics()[0].str(), "second.yaml:6:9: error: duplicate rule id 'r1': already the id of the rule at "
                                         "first.yaml:2:9 (both rules would apply; give this one another id) [r1]");
    EXPECT_NO_THROW(kb.evaluate());
    EXPECT_FALSE(kb.evaluated());
    EXPECT_TRUE(kb.hasErrors());
    EXPECT_THROW(kb.throwIfErrors(), DatalogError);

    KnowledgeBase ok;
    ok.loadString("properties:\n  p: {inverse: q}\n  q: {inverse: p}\nfacts:\n  - p(a, b)\nrules:\n  - id: both\n"
                  "    rule: \"r(?x) :- p(?x, _). r(?x) :- q(?x, _).\"\n",
                  "ok.yaml");
    ok.evaluate();
    EXPECT_FALSE(ok.hasErrors()) << dump(ok);
    EXPECT_EQ(ok.query("r(?x)").size(), 2u);
}

TEST(KnowledgeBase, MalformedInputsGiveDiagnosticsNotCrashes)
{
    const char *inputs[] = {
        "rules:\n  - \"p(?x) :- \"\n",
        "rules:\n  - \"p(?x :- q(?x).\"\n",
        "rules:\n  - \"p(?x) :- q(?x), ?x = count\"\n",
        "rules:\n  - \"p(?n) :- ?n = sum { q(?x) }.\"\n",
        "rules:\n  - \"p(?n) :- ?n = min ?x { ?n = max ?y { q(?y) } }.\"\n",
        "facts:\n  - \"p([1, 2])\"\n  - \"p([1, 2, 3, 4])\"\n  - \"p(\\\"unterminated)\"\n  - \"p(1e)\"\n  - \"p(?)\"\n",
        "facts:\n  - \"p(a) q(b)\"\n  - \"p(a)..\"\n  - \"@\"\n",
        "constraints:\n  - {id: c}\n  - {deny: \"p(?x\"}\n  - {deny: [1]}\n",
        "queries:\n  - {query: \"p(\"}\n  - [1, 2]\n",
        "classes:\n  A:\n    restrictions:\n      - \"p exactly\"\n      - \"p exactly -1\"\n      - {property: p}\n",
        "properties:\n  p:\n    transitive: maybe\n",
        "options:\n  derived_fact_limit: many\n",
        "imports: nothing\n",
        "imports:\n  - [a]\n",
        "rules:\n  - p(?x) :- not q(?x).\n  - q(?x) :- not p(?x).\n",
    };
    for (const char *in : inputs)
    {
        SCOPED_TRACE(in);
        KnowledgeBase kb;
        kb.loadString(in, "bad.yaml");
        EXPECT_NO_THROW(kb.evaluate());
        if (!kb.evaluated() || kb.hasErrors())
        {
            ASSERT_FALSE(kb.diagnostics().empty());
            for (const auto &d : kb.diagnostics())
                EXPECT_EQ(d.str().rfind("bad.yaml", 0), 0u) << d.str();
        }
    }
}

// Arithmetic on a value that is not a number, a division by zero and a result that is not finite are located
// errors at the rule (once per rule, with the values), not matches dropped in silence.
TEST(KnowledgeBase, ArithmeticFaultsAreLocatedErrors)
{
    KnowledgeBase kb;
    kb.loadString("facts:\n  - p(a)\n  - n(2)\n  - big(1e308)\nrules:\n"
                  "  - q(?x, ?y) :- p(?x), ?y = ?x + 1.\n"
                  "  - r(?y) :- n(?x), ?y = ?x / 0.\n"
                  "  - s(?y) :- big(?x), ?y = ?x * 10.\n"
                  "  - t(?y) :- n(?x), ?y = -?x.\n",
                  "arith.yaml");
    EXPECT_NO_THROW(kb.evaluate());
    ASSERT_TRUE(kb.hasErrors());
    std::vector<std::string> errors;
    for (const auto &d : kb.diagnostics())
        if (d.severity == Diagnostic::Severity::Error)
            errors.push_back(d.str());
    ASSERT_EQ(errors.size(), 3u) << ::testing::PrintToString(errors);
    EXPECT_NE(errors[0].find("arith.yaml:6:5: error: arithmetic error in a rule of q: a + 1: a is not a number"),
              std::string::npos)
        << errors[0];
    EXPECT_NE(errors[1].find("arith.yaml:7:5: error: arithmetic error in a rule of r: 2 / 0: division by zero"),
              std::string::npos)
        << errors[1];
    EXPECT_NE(errors[2].find("arith.yaml:8:5: error: arithmetic error in a rule of s: 1e+308 * 10: the result is not a "
                             "finite number"),
              std::string::npos)
        << errors[2];
    EXPECT_EQ(kb.query("q(?x, ?y)").size(), 0u);
    EXPECT_EQ(kb.query("t(-2)").size(), 1u);  // the well-typed rule still derives
}

// The evaluation budget stops a rule that never terminates at the rule, by time or by the engine's storage.
TEST(KnowledgeBase, EvaluationBudgetStopsARunawayRule)
{
    const char *runaway = "facts:\n  - n(0)\nrules:\n  - n(?y) :- n(?x), ?y = ?x + 1.\n";
    // The error evaluate() throws under the budget (seconds, bytes), or "" if it ends.
    auto errorUnder = [&](double seconds, std::size_t bytes) -> std::string {
        KnowledgeBase kb;
        kb.loadString(runaway, "runaway.yaml");
        kb.setEvaluationBudget(seconds, bytes);
        try
        {
            kb.evaluate();
        }
        catch (const DatalogError &e)
        {
            return e.what();
        }
        return "";
    };
    const std::string byMemory = errorUnder(1000.0, std::size_t(8) << 20);
    EXPECT_NE(byMemory.find("runaway.yaml:4:5: error: memory limit of 8 MiB"), std::string::npos)
        << "the memory budget did not stop the rule: " << byMemory;
    const std::string byTime = errorUnder(0.05, std::size_t(1) << 40);
    EXPECT_NE(byTime.find("runaway.yaml:4:5: error: evaluation time limit of 0.05 s"), std::string::npos)
        << "the time budget did not stop the rule: " << byTime;
    KnowledgeBase kb;
    EXPECT_THROW(kb.setEvaluationBudget(0.0, 1), std::invalid_argument);
    EXPECT_THROW(kb.setEvaluationBudget(1.0, 0), std::invalid_argument);
}
