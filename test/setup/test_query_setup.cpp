// QuerySetup as OMPL's own tools use a SimpleSetup, makeQuerySetup, and the lifetime of what a user creates.
#include <algorithm>
#include <array>
#include <optional>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/query/QueryConstructor.h"
#include "ompl_semantic/setup/QuerySetup.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

using namespace ompl_semantic;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    std::string source(const std::string &rel)
    {
        return std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/" + rel;
    }

}  // namespace

// OMPL 1.5.2's SimpleSetup makes its path simplifier only in setGoal() and friends, which a QuerySetup never
// called: Benchmark with its default Request (simplify = true) crashed on the first solved run. Every run of GTO
// and GO is simplified; only GTO's simplified paths are required correct (OMPL's check and the re-validation): GO's
// are computed and counted, not asserted (issue 25).
TEST(QuerySetup, BenchmarkWithOmplsDefaultRequestSimplifiesEverySolutionAndOnlyGtosAreCheckedCorrect)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    QuerySetupPtr setup = makeQuerySetup(source("config/shape_sorter_plan.yaml"), "insert_o4");
    ompl::tools::Benchmark bench(*setup, "default_request");
    bench.addPlanner(setup->allocateStrategy("GTO"));
    bench.addPlanner(setup->allocateStrategy("GO"));
    std::vector<std::string> checked;  // "planner: valid" per solved run, after simplification
    bench.setPostRunEvent([&](const ob::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &) {
        if (!setup->haveExactSolutionPath())
            return;
        const Environment &env = *setup->getEnvironment();
        const bool valid =
            revalidatePath(env, setup->getQuery()->object, setup->getSolutionPath(), env.motionResolution() / 10).valid;
        checked.push_back(planner->getName() + (valid ? ": valid" : ": INVALID"));
    });
    ompl::tools::Benchmark::Request req(10.0, 2048.0, 2);
    ASSERT_TRUE(req.simplify) << "the test is about OMPL's default request";
    req.displayProgress = false;
    req.saveConsoleOutput = false;
    bench.benchmark(req);

    const auto &data = bench.getRecordedExperimentData();
    ASSERT_EQ(data.planners.size(), 2u);
    for (const auto &p : data.planners)
    {
        ASSERT_EQ(p.runs.size(), 2u) << p.name;
        for (const auto &run : p.runs)
        {
            ASSERT_EQ(run.at("solved BOOLEAN"), "1") << p.name;
            ASSERT_TRUE(run.count("simplified solution length REAL")) << p.name << " was not simplified";
            // OMPL's own check of the simplified path (SpaceInformation::checkMotion on each motion, after its
            // checkAndRepair): GTO's straight motions pass it always. A rotating motion of GO's can pass the
            // planner's discrete check in one direction and not in the other (RRTConnect's goal tree checks its
            // motions backwards), so one of GO's was reported incorrect once under ASan: counted, not required,
            // with the re-validation below (see QuerySetup.h).
            if (p.name.find("GTO") != std::string::npos)
                EXPECT_EQ(run.at("simplified correct solution BOOLEAN"), "1") << p.name;
            EXPECT_LE(std::stod(run.at("simplified solution length REAL")),
                      std::stod(run.at("solution length REAL")) + 1e-9) << p.name;
        }
    }
    EXPECT_EQ(checked.size(), 4u);
    // GTO's path (straight motions) survives simplification under the independent check. GO's is smoothed
    // with rotations, and OMPL 1.5.2's PathSimplifier checks every motion it makes with the path's own space
    // information (path.getSpaceInformation(), the planner's validator), not with the one it was built with:
    // a rotating motion is checked at the planning resolution, and a collision shorter than one step of it
    // can pass (one simplified GO path of about ten penetrated the sorter's wall over 0.7 % of a 2.7 mm
    // motion, between two checks 7 % apart). So GO's are counted, not required; see QuerySetup.h.
    EXPECT_EQ(std::count(checked.begin(), checked.end(), "GTO: valid"), 2);
}

TEST(QuerySetup, SimplifierFollowsAGoalSetBehindItsBack)
{
    QuerySetupPtr setup = makeQuerySetup(source("config/shape_sorter_plan.yaml"), 2);
    const ob::GoalPtr original = setup->getGoal();
    setup->setup();
    // A user replaces the goal on the problem definition itself, not through SimpleSetup::setGoal().
    auto goal = std::make_shared<InsertionGoal>(setup->getSpaceInformation(), setup->getQuery()->region, 7);
    setup->getProblemDefinition()->setGoal(goal);
    setup->setup();
    ASSERT_TRUE(setup->solve(10.0));
    ASSERT_TRUE(setup->haveExactSolutionPath());
    setup->simplifySolution(1.0);
    EXPECT_TRUE(goal->isSatisfied(setup->getSolutionPath().getStates().back()));
    EXPECT_NE(original, goal);
}

TEST(QuerySetup, FromAFileInOneCallPlansWithTheExperimentsStrategy)
{
    QuerySetupPtr setup = makeQuerySetup(source("config/pen_penbox_plan.yaml"));
    ASSERT_TRUE(setup->getExperiment());
    EXPECT_EQ(setup->getSeed(), 1u);
    EXPECT_EQ(setup->getQuery()->goalPlace, "P2");
    ASSERT_TRUE(setup->solve(20.0));
    EXPECT_EQ(setup->getPlanner()->getName(), "GTO");
    EXPECT_TRUE(setup->haveExactSolutionPath());
    EXPECT_GT(setup->getLastPlanComputationTime(), 0.0);
    const Environment &env = *setup->getEnvironment();
    EXPECT_TRUE(revalidatePath(env, "pen1", setup->getSolutionPath(), env.motionResolution() / 10).valid);
    std::ostringstream text;
    setup->print(text);
    EXPECT_THAT(text.str(), ::testing::HasSubstr("goal place P2"));
    EXPECT_THAT(text.str(), ::testing::HasSubstr("B_P1_P2"));
    setup->clear();
    EXPECT_FALSE(setup->haveSolutionPath());
}

TEST(QuerySetup, BadActionsAreLocatedErrors)
{
    const std::string file = source("config/shape_sorter_plan.yaml");
    try
    {
        makeQuerySetup(file, 4);
        FAIL() << "action index 4 of 4 accepted";
    }
    catch (const InputError &e)
    {
        EXPECT_THAT(e.what(), ::testing::HasSubstr("shape_sorter_plan.yaml"));
        EXPECT_THAT(e.what(), ::testing::HasSubstr("has 4 action(s)"));
    }
    try
    {
        makeQuerySetup(file, "insert_o9");
        FAIL() << "unknown action id accepted";
    }
    catch (const InputError &e)
    {
        EXPECT_THAT(e.what(), ::testing::HasSubstr("no action with id 'insert_o9'"));
        EXPECT_THAT(e.what(), ::testing::HasSubstr("insert_o2, insert_o3, insert_o4, insert_o5"));
    }
    auto other = makeSpaceInformation(*Environment::load(source("scenes/shape_sorter/scene.yaml")), "O4");
    QuerySetupPtr setup = makeQuerySetup(file, 2);
    EXPECT_THROW(QuerySetup(other, setup->getQuery()), std::invalid_argument);
    EXPECT_THROW(QuerySetup(other, nullptr), std::invalid_argument);
    EXPECT_THROW(QuerySetup(setup->getSpaceInformation(), setup->getQuery()).allocateStrategy("GTO"), std::logic_error);
}

// The objects a user builds by hand (environment, knowledge base, query, setup, planner), destroyed in every
// order but the planner's: the planner must still solve. Run under ASan, this is a use-after-free test.
TEST(QuerySetup, ThePlannerOutlivesWhateverTheUserDestroysFirst)
{
    const Experiment exp = loadExperiment(source("config/shape_sorter_plan.yaml"));
    const ActionSpec &action = exp.actions[2];
    std::array<int, 3> order{0, 1, 2};  // 0: the user's environment handle, 1: the knowledge base, 2: the setup
    do
    {
        std::shared_ptr<const Environment> env = Environment::load(exp.scenePath);
        std::optional<datalog::KnowledgeBase> kb(buildKnowledge(*env, exp.actions));
        auto si = makeSpaceInformation(*env, action.object);
        PathPlanningQueryPtr query = QueryConstructor(*env, *kb).construct(action, si, 3);
        auto setup = std::make_shared<QuerySetup>(si, query, env);
        ob::PlannerPtr planner = setup->allocateStrategy("GTO");
        planner->setProblemDefinition(query);
        query.reset();
        si.reset();
        for (int k : order)
        {
            if (k == 0)
                env.reset();
            else if (k == 1)
                kb.reset();
            else
                setup.reset();
        }
        planner->setup();
        EXPECT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION)
            << "destroyed in order " << order[0] << order[1] << order[2];
    } while (std::next_permutation(order.begin(), order.end()));
}
