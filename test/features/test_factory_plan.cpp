// End to end on real CAD parts: the NVIDIA Factory round 8 mm tight peg and its socket, and the AGH board.
// The hole is detected, the peg's elements inferred, the clearance measured from the meshes; GTO plans the
// insertion and the path survives re-validation at ten times the planning resolution.
#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/planners/PlannerRegistry.h"
#include "ompl_semantic/query/QueryConstructor.h"

using namespace ompl_semantic;
namespace ob = ompl::base;

TEST(FactoryEndToEnd, GtoInsertsTheRound8mmTightPeg)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Experiment exp = loadExperiment(std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/config/external/factory_round_8mm_tight_plan.yaml");
    std::shared_ptr<const Environment> env = Environment::load(exp.scenePath);
    // The measured gap of the mesh hole, not the 1 % fallback, decides the resolution.
    const auto gap = env->minClearance();
    ASSERT_TRUE(gap.has_value());
    EXPECT_GT(*gap, 0.00002);
    EXPECT_LT(*gap, 0.00008);
    EXPECT_LE(env->motionResolution(), *gap / 2.0 + 1e-12);
    const auto kb = buildKnowledge(*env, exp.actions);
    auto si = makeSpaceInformation(*env, exp.actions[0].object);
    QueryConstructor ppqc(*env, kb);
    auto q = ppqc.construct(exp.actions[0], si, 1);
    EXPECT_EQ(q->goalPlace, "P2");
    auto planner = allocateStrategy("GTO", si, env);
    planner->setProblemDefinition(q);
    planner->setup();
    ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
    auto path = std::static_pointer_cast<ompl::geometric::PathGeometric>(q->getSolutionPath());
    EXPECT_TRUE(q->getGoal()->isSatisfied(path->getStates().back()));
    auto fine = makeSpaceInformation(*env, exp.actions[0].object, env->motionResolution() / 10.0);
    for (std::size_t k = 0; k < path->getStateCount(); ++k)
        EXPECT_TRUE(fine->isValid(path->getState(k))) << "state " << k;
    for (std::size_t k = 0; k + 1 < path->getStateCount(); ++k)
        EXPECT_TRUE(fine->checkMotion(path->getState(k), path->getState(k + 1))) << "motion " << k;
}

TEST(AghEndToEnd, RulesSendEachPegToTheHoleOfItsShapeAndGtoInsertsTheRotatedHexagon)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const Experiment exp = loadExperiment(std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/config/external/agh_insertion_box_plan.yaml");
    std::shared_ptr<const Environment> env = Environment::load(exp.scenePath);
    const auto kb = buildKnowledge(*env, exp.actions);
    const std::vector<std::string> expected = {"P4", "P6", "P8", "P12"};
    ASSERT_EQ(exp.actions.size(), expected.size());
    for (std::size_t a = 0; a < exp.actions.size(); ++a)
    {
        auto si = makeSpaceInformation(*env, exp.actions[a].object);
        QueryConstructor ppqc(*env, kb);
        auto q = ppqc.construct(exp.actions[a], si, 1);
        EXPECT_EQ(q->goalPlace, expected[a]) << exp.actions[a].object;
        if (exp.actions[a].object != "peg6")
            continue;
        // The hexagonal peg's vertices are 30 degrees off the hole's: the goal must roll it into place.
        const Clearance *c = env->clearance("peg6", "P6");
        ASSERT_NE(c, nullptr);
        EXPECT_GT(c->measured, 0.9 * c->section);
        auto planner = allocateStrategy("GTO", si, env);
        planner->setProblemDefinition(q);
        planner->setup();
        ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
        auto path = std::static_pointer_cast<ompl::geometric::PathGeometric>(q->getSolutionPath());
        EXPECT_TRUE(q->getGoal()->isSatisfied(path->getStates().back()));
    }
}
