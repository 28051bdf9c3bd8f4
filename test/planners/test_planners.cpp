// The query constructor and the strategy planners on the paper's scenes.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>

#include <gtest/gtest.h>
#include <gmock/gmock.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "ompl_semantic/setup/QuerySetup.h"
#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/planners/OmplQuirks.h"
#include "ompl_semantic/planners/PlannerRegistry.h"
#include "ompl_semantic/planners/StockPlanner.h"
#include "ompl_semantic/query/QueryConstructor.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

using namespace ompl_semantic;
namespace ob = ompl::base;

namespace
{
    std::string source(const std::string &rel)
    {
        return std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/" + rel;
    }

    struct Fixture
    {
        std::shared_ptr<const Environment> env;
        Experiment exp;
        std::unique_ptr<datalog::KnowledgeBase> kb;

        explicit Fixture(const std::string &experiment)
        {
            exp = loadExperiment(source(experiment));
            env = Environment::load(exp.scenePath);
            kb = std::make_unique<datalog::KnowledgeBase>(buildKnowledge(*env, exp.actions));
        }

        std::pair<ob::SpaceInformationPtr, PathPlanningQueryPtr> query(std::size_t action, unsigned seed = 1) const
        {
            auto si = makeSpaceInformation(*env, exp.actions[action].object);
            QueryConstructor ppqc(*env, *kb);
            return {si, ppqc.construct(exp.actions[action], si, seed)};
        }
    };

}  // namespace

TEST(QueryConstructor, PenGoesIntoTheSlotAgainstItsOpening)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    Fixture f("config/pen_penbox_plan.yaml");
    auto [si, q] = f.query(0);
    EXPECT_EQ(q->goalPlace, "P2");
    ASSERT_FALSE(q->constraints.empty());
    EXPECT_EQ(q->constraints[0].relation, "against");
    EXPECT_EQ(q->constraints[0].element, "pointing_direction");
    // The slot opens upwards: the pen must point down.
    EXPECT_NEAR(q->constraints[0].worldVector.z(), -1.0, 1e-9);
    ASSERT_EQ(q->topologicalPath.size(), 1u);
    EXPECT_EQ(f.env->freeSpace().borders()[q->topologicalPath[0]].name, "B_P1_P2");
    EXPECT_EQ(q->placeComplexity["P2"], "narrow");
    EXPECT_FALSE(q->goalPlaceProof.empty());
}

TEST(QueryConstructor, EachShapeFindsItsOwnHole)
{
    Fixture f("config/shape_sorter_plan.yaml");
    const std::map<std::string, std::string> expected = {{"O2", "P2"}, {"O3", "P5"}, {"O4", "P3"}, {"O5", "P4"}};
    for (std::size_t a = 0; a < f.exp.actions.size(); ++a)
    {
        auto [si, q] = f.query(a);
        EXPECT_EQ(q->goalPlace, expected.at(q->object)) << q->object;
        bool against = false, same = false;
        for (const auto &c : q->constraints)
        {
            against = against || c.relation == "against";
            same = same || c.relation == "same_direction";
        }
        EXPECT_TRUE(against) << q->object;
        EXPECT_TRUE(same) << q->object;
        // The goal region yields valid goal samples at once.
        ob::ScopedState<> s(si);
        EXPECT_TRUE(q->getGoal()->as<InsertionGoal>()->sampleValid(s.get(), 100)) << q->object;
        EXPECT_TRUE(q->getGoal()->isSatisfied(s.get())) << q->object;
    }
}

TEST(QueryConstructor, ObjectWiderThanEveryHoleIsAClearErrorBeforePlanning)
{
    const auto dir = std::filesystem::path(::testing::TempDir()) / "wide_object";
    std::filesystem::create_directories(dir);
    std::ifstream in(source("scenes/shape_sorter/scene.yaml"));
    std::stringstream text;
    text << in.rdbuf();
    std::string scene = text.str();
    const std::string from = "{type: cylinder, radius: 0.015,";
    ASSERT_NE(scene.find(from), std::string::npos);
    scene.replace(scene.find(from), from.size(), "{type: cylinder, radius: 0.016,");
    std::ofstream(dir / "scene.yaml") << scene;
    std::ofstream(dir / "exp.yaml") << "scene: scene.yaml\nactions:\n  - {id: wide, identity: insert, object: O2, "
                                       "reference: O1, constraints: [shape_aligned]}\n";
    const Experiment exp = loadExperiment((dir / "exp.yaml").string());
    auto env = Environment::load(exp.scenePath);
    // The rules' denial reports it while the knowledge is evaluated, naming the object and the holes tried.
    try
    {
        auto kb = buildKnowledge(*env, exp.actions);
        auto si = makeSpaceInformation(*env, "O2");
        QueryConstructor ppqc(*env, kb);
        ppqc.construct(exp.actions[0], si, 1);
        FAIL() << "expected an InputError";
    }
    catch (const InputError &e)
    {
        EXPECT_THAT(e.what(), ::testing::ContainsRegex("insert O2 into O1: no hole of O1 fits O2 \\(tried P2, P3, P4, P5\\)"));
    }
}

class Strategies : public ::testing::TestWithParam<std::tuple<std::string, std::size_t>>
{
};

TEST_P(Strategies, GTOSolvesAndThePathSurvivesFineRevalidation)
{
    const auto [experiment, action] = GetParam();
    Fixture f(experiment);
    auto [si, q] = f.query(action);
    auto planner = allocateStrategy("GTO", si, f.env);
    planner->setProblemDefinition(q);
    planner->setup();
    ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
    auto path = std::static_pointer_cast<ompl::geometric::PathGeometric>(q->getSolutionPath());
    EXPECT_TRUE(q->getGoal()->isSatisfied(path->getStates().back()));
    EXPECT_TRUE(revalidatePath(*f.env, q->object, *path, f.env->motionResolution() / 10).valid);
    const auto &props = std::static_pointer_cast<MultiLevelPlanner>(planner)->runProperties();
    EXPECT_EQ(props.at("topological steps INTEGER"), "2");
    EXPECT_EQ(props.at("key configurations found INTEGER"), "1");
    EXPECT_GT(std::stoull(props.at("collision checks INTEGER")), 0u);
}

INSTANTIATE_TEST_SUITE_P(PaperScenes, Strategies,
                         ::testing::Values(std::make_tuple("config/pen_penbox_plan.yaml", 0u),
                                           std::make_tuple("config/shape_sorter_plan.yaml", 0u),
                                           std::make_tuple("config/shape_sorter_plan.yaml", 1u),
                                           std::make_tuple("config/shape_sorter_plan.yaml", 2u),
                                           std::make_tuple("config/shape_sorter_plan.yaml", 3u)));

TEST(Strategies, GTFailsAtTheNarrowOpeningAndSaysWhere)
{
    Fixture f("config/shape_sorter_plan.yaml");
    auto [si, q] = f.query(1);
    auto planner = std::make_shared<MultiLevelPlanner>(si, f.env, "GT", strategyOptions("GT"));
    planner->setProblemDefinition(q);
    planner->setup();
    const auto status = planner->solve(ob::timedPlannerTerminationCondition(2.0));
    // Without orientation knowledge a key configuration at the 1.85 % triangular opening is a configuration of
    // random orientation, half inside the hole: GT searches for one until its time is up, and says so.
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
    ASSERT_FALSE(planner->stepReports().empty());
    EXPECT_THAT(planner->stepReports().back(),
                ::testing::ContainsRegex("no collision-free configuration found at border B_P1_P5 in [0-9]+ tries \\(time limit\\)"));
}

TEST(Strategies, EveryStrategyRunsInsideOmplBenchmark)
{
    Fixture f("config/shape_sorter_plan.yaml");
    auto [si, q] = f.query(2);
    QuerySetup setup(si, q);
    ompl::tools::Benchmark bench(setup, "strategies");
    for (const char *s : {"G", "GT", "GTS", "GO", "GTO"})
        bench.addPlanner(allocateStrategy(s, si, f.env));
    ompl::tools::Benchmark::Request req(4.0, 1024.0, 1);
    req.displayProgress = false;
    req.saveConsoleOutput = false;
    req.simplify = false;
    bench.benchmark(req);
    const auto &results = bench.getRecordedExperimentData();
    ASSERT_EQ(results.planners.size(), 5u);
    // The cuboid's 2 % hole: plain RRT and the topological strategies without orientation knowledge do not get
    // in within 4 s (0 of 20 in 60 s in the shipped campaign); the funnel does.
    const std::map<std::string, std::string> solved = {{"geometric_G", "0"}, {"geometric_GT", "0"}, {"geometric_GTS", "0"},
                                                       {"geometric_GO", "1"}, {"geometric_GTO", "1"}};
    for (const auto &p : results.planners)
    {
        ASSERT_EQ(p.runs.size(), 1u) << p.name;
        EXPECT_TRUE(p.runs[0].count("samples INTEGER")) << p.name;
        EXPECT_TRUE(p.runs[0].count("collision checks INTEGER")) << p.name;
        EXPECT_TRUE(p.runs[0].count("inner planner steps INTEGER") || p.name == "geometric_GT" || p.name == "geometric_GTS")
            << p.name;
        EXPECT_EQ(p.runs[0].at("solved BOOLEAN"), solved.at(p.name)) << p.name;
    }
    // GTO solves the cuboid in its hole.
    const auto &gto = results.planners.back().runs[0];
    EXPECT_EQ(gto.at("solved BOOLEAN"), "1");
    // Its samples include the key configurations it drew, even when no tree was grown.
    ASSERT_TRUE(gto.count("key configuration 1 tries INTEGER"));
    EXPECT_GE(std::stoull(gto.at("samples INTEGER")), std::stoull(gto.at("key configuration 1 tries INTEGER")));
    EXPECT_GE(std::stoull(gto.at("key configuration 1 tries INTEGER")), 1u);
}

// OMPL 1.5.2's BIT* on SE(3) used to stay in its first batch for good (informed sampler without a bound on its
// draws, and validity checks that give up at the limit under a planner that draws until it has enough valid
// states). A liveness check, not a speed test: the bound is 40 times the limit.
TEST(StockPlanners, BitStarReturnsAfterItsLimitOnThePen)
{
    Fixture f("config/pen_penbox_plan.yaml");
    auto [si, q] = f.query(0);
    ASSERT_FALSE(q->hasOptimizationObjective());
    auto planner = std::make_shared<StockPlanner>(si, "BITstar", std::make_shared<ompl::geometric::BITstar>(si));
    planner->setTimeLimit(0.5);
    planner->setProblemDefinition(q);
    planner->setup();
    EXPECT_TRUE(std::dynamic_pointer_cast<BoundedInformedPathLength>(q->getOptimizationObjective()))
        << "BIT* got an objective with OMPL's unbounded informed sampler";
    const auto t0 = std::chrono::steady_clock::now();
    planner->solve(ob::timedPlannerTerminationCondition(0.5));
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    EXPECT_TRUE(data.properties.count("samples INTEGER"));
}

TEST(StockPlanners, OnlyBitStarIsTreatedAsDrawingUntilValid)
{
    Fixture f("config/pen_penbox_plan.yaml");
    auto [si, q] = f.query(0);
    EXPECT_TRUE(drawsUntilValid(ompl::geometric::BITstar(si)));
    EXPECT_FALSE(drawsUntilValid(*allocatePlanner("RRTConnect", si)));
    // An objective the caller chose is kept.
    auto own = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    q->setOptimizationObjective(own);
    prepareForOmpl152(ompl::geometric::BITstar(si), q);
    EXPECT_EQ(q->getOptimizationObjective(), own);
}
