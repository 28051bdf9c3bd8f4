// Google Benchmark of the Datalog engine (not a ctest). Build in Release:
//   cmake -S . -B build-datalog-rel -G Ninja -DCMAKE_BUILD_TYPE=Release && cmake --build build-datalog-rel --target bench_datalog
// Counter "facts/s" = derived facts per second of evaluate().
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "ompl_semantic/ontology_rules/KnowledgeBase.h"

using namespace ompl_semantic::datalog;

namespace
{
    const char *closureRules = "relations:\n  - \"edge(a: id, b: id)\"\n"
                               "rules:\n  - reach(?x, ?y) :- edge(?x, ?y).\n"
                               "  - reach(?x, ?z) :- reach(?x, ?y), edge(?y, ?z).\n";

    Value node(int i)
    {
        return Value::symbol("n" + std::to_string(i));
    }

    void report(benchmark::State &state, std::size_t derived, double seconds)
    {
        state.counters["derived"] = static_cast<double>(derived);
        state.counters["facts/s"] = benchmark::Counter(static_cast<double>(derived) * state.iterations(),
                                                       benchmark::Counter::kIsRate);
        (void)seconds;
    }
}  // namespace

/** Transitive closure of a chain of N nodes: N(N-1)/2 derived facts (about 2*10^6 for N = 2000). */
static void BM_ChainClosure(benchmark::State &state)
{
    const int n = static_cast<int>(state.range(0));
    const bool provenance = state.range(1) != 0;
    std::size_t derived = 0;
    for (auto _ : state)
    {
        state.PauseTiming();
        KnowledgeBase kb;
        kb.setProvenance(provenance);
        kb.loadString(closureRules, "closure.yaml");
        for (int i = 0; i + 1 < n; ++i)
            kb.addFact("edge", {node(i), node(i + 1)});
        state.ResumeTiming();
        kb.evaluate();
        derived = kb.derivedFactCount();
        state.PauseTiming();
        if (kb.hasErrors() || derived != static_cast<std::size_t>(n) * (n - 1) / 2)
            state.SkipWithError("wrong closure");
        state.ResumeTiming();
    }
    report(state, derived, 0);
}
BENCHMARK(BM_ChainClosure)->Args({2000, 1})->Args({2000, 0})->Unit(benchmark::kMillisecond);

/** Reachability from 100 sources in a random graph of 10^5 nodes with out-degree 2 (about 10^7 facts). */
static void BM_RandomReachability(benchmark::State &state)
{
    const int n = static_cast<int>(state.range(0));
    const bool provenance = state.range(1) != 0;
    std::size_t derived = 0;
    for (auto _ : state)
    {
        state.PauseTiming();
        KnowledgeBase kb;
        kb.setProvenance(provenance);
        kb.loadString("relations:\n  - \"edge(a: id, b: id)\"\n  - \"source(s: id)\"\n"
                      "rules:\n  - reach(?s, ?y) :- source(?s), edge(?s, ?y).\n"
                      "  - reach(?s, ?z) :- reach(?s, ?y), edge(?y, ?z).\n",
                      "reach.yaml");
        std::mt19937 rng(42);
        std::uniform_int_distribution<int> pick(0, n - 1);
        for (int i = 0; i < n; ++i)
            for (int k = 0; k < 2; ++k)
                kb.addFact("edge", {node(i), node(pick(rng))});
        for (int s = 0; s < 100; ++s)
            kb.addFact("source", {node(s * (n / 100))});
        state.ResumeTiming();
        kb.evaluate();
        derived = kb.derivedFactCount();
    }
    report(state, derived, 0);
}
BENCHMARK(BM_RandomReachability)->Args({100000, 1})->Args({100000, 0})->Unit(benchmark::kMillisecond)->Iterations(2);

/** The shipped ontology (all.yaml) over a generated scene: B bodies, of which 10 % are containers with
    ten holes each (so B places), every movable body inserted into a container by one action. */
static void addScene(KnowledgeBase &kb, int bodies)
{
    const char *shapes[] = {"cylinder", "cuboid", "triangular_prism", "pentagonal_prism", "hexagonal_prism", "prism_8"};
    auto S = [](const std::string &s) { return Value::symbol(s); };
    const int containers = bodies / 10;
    for (int c = 0; c < containers; ++c)
    {
        std::string b = "box" + std::to_string(c);
        kb.addFact("instance_of", {S(b), S("RigidBody")}, "scene");
        kb.addFact("instance_of", {S(b), S("ShapeSorter")}, "scene");
        kb.addFact("has_shape", {S(b), S("mesh")}, "scene");
        kb.addFact("has_mobility", {S(b), S("fixed")}, "scene");
        for (int h = 0; h < 10; ++h)
        {
            std::string p = "p" + std::to_string(c) + "_" + std::to_string(h);
            kb.addFact("instance_of", {S(p), S("Place")}, "scene");
            kb.addFact("instance_of", {S(p), S("Hole")}, "scene");
            kb.addFact("hole_of", {S(p), S(b)}, "scene");
            kb.addFact("has_space_in_container", {S(b), S(p)}, "scene");
            kb.addFact("has_shape", {S(p), S(shapes[h % 6])}, "scene");
            kb.addFact("has_central_axis", {S(p), Value::vec3(0, 0, 1)}, "scene");
            kb.addFact("has_opening_direction", {S(p), Value::vec3(0, 0, 1)}, "scene");
            kb.addFact("has_symmetric_vector", {S(p), Value::vec3(1, 0, 0)}, "scene");
            kb.addFact("has_origin", {S(p), Value::vec3(c, h, 0)}, "scene");
        }
    }
    for (int i = 0; i < bodies - containers; ++i)
    {
        std::string o = "o" + std::to_string(i);
        int c = i % containers, h = (i / containers) % 10;
        const char *shape = shapes[h % 6];
        kb.addFact("instance_of", {S(o), S("RigidBody")}, "scene");
        kb.addFact("instance_of", {S(o), S("Block")}, "scene");
        kb.addFact("has_shape", {S(o), S(shape)}, "scene");
        kb.addFact("has_mobility", {S(o), S("movable")}, "scene");
        kb.addFact("has_pointing_direction", {S(o), Value::vec3(1, 0, 0)}, "scene");
        kb.addFact("has_symmetric_vector", {S(o), Value::vec3(0, 1, 0)}, "scene");
        // clearance into every hole of the same shape of its container
        for (int k = 0; k < 10; ++k)
            if (k % 6 == h % 6)
                kb.addFact("radial_clearance",
                           {S(o), S("p" + std::to_string(c) + "_" + std::to_string(k)), Value::number(0.001 * (1 + (i % 9)))},
                           "scene");
        std::string a = "a" + std::to_string(i);
        kb.addFact("instance_of", {S(a), S("PrimitiveAction")}, "experiment");
        kb.addFact("action_identity", {S(a), S("insert")}, "experiment");
        kb.addFact("manipulated_object", {S(a), S(o)}, "experiment");
        kb.addFact("reference_geometry", {S(a), S("box" + std::to_string(c))}, "experiment");
        kb.addFact("spatial_constraint", {S(a), S("shape_aligned"), S(o), S("box" + std::to_string(c))}, "experiment");
    }
}

static void BM_ShippedOntologyScene(benchmark::State &state)
{
    const int bodies = static_cast<int>(state.range(0));
    std::size_t derived = 0;
    for (auto _ : state)
    {
        state.PauseTiming();
        KnowledgeBase kb;
        kb.loadFile(shippedKnowledgeDir() + "/all.yaml");
        addScene(kb, bodies);
        state.ResumeTiming();
        kb.evaluate();
        derived = kb.derivedFactCount();
        state.PauseTiming();
        if (kb.hasErrors())
            state.SkipWithError(kb.diagnostics().front().str().c_str());
        state.ResumeTiming();
    }
    report(state, derived, 0);
}
BENCHMARK(BM_ShippedOntologyScene)->Arg(1000)->Unit(benchmark::kMillisecond);

/** Load + facts + evaluate, what a planner run pays end to end. */
static void BM_ShippedOntologySceneEndToEnd(benchmark::State &state)
{
    const int bodies = static_cast<int>(state.range(0));
    for (auto _ : state)
    {
        KnowledgeBase kb;
        kb.loadFile(shippedKnowledgeDir() + "/all.yaml");
        addScene(kb, bodies);
        kb.evaluate();
        benchmark::DoNotOptimize(kb.derivedFactCount());
    }
}
BENCHMARK(BM_ShippedOntologySceneEndToEnd)->Arg(1000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
