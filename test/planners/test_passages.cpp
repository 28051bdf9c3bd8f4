// GTO beyond one opening: key configurations at intermediate through holes, chains of narrow borders, the report
// of a failed step, and key search that uses the time it has instead of a fixed number of tries.
#include <chrono>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "../environment/TestUtil.h"
#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/query/QueryConstructor.h"
#include "ompl_semantic/setup/QuerySetup.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

using namespace ompl_semantic;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using ::testing::HasSubstr;

namespace
{
    std::string source(const std::string &rel)
    {
        return std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/" + rel;
    }

    struct Outcome
    {
        ob::PlannerStatus status;
        std::shared_ptr<MultiLevelPlanner> planner;
        QuerySetupPtr setup;
    };

    Outcome solve(const std::string &experiment, double seconds, const std::string &strategy = "GTO")
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        Outcome r;
        r.setup = makeQuerySetup(source(experiment));
        r.planner = std::static_pointer_cast<MultiLevelPlanner>(r.setup->allocateStrategy(strategy));
        r.planner->setProblemDefinition(r.setup->getQuery());
        r.planner->setup();
        r.status = r.planner->solve(ob::timedPlannerTerminationCondition(seconds));
        return r;
    }

    /** The path valid at a tenth of the planning resolution, judged by validators that are not the planner's. */
    bool revalidated(const QuerySetup &setup)
    {
        const Environment &env = *setup.getEnvironment();
        const auto &path = *setup.getQuery()->getSolutionPath()->as<og::PathGeometric>();
        return revalidatePath(env, setup.getQuery()->object, path, env.motionResolution() / 10).valid;
    }

    std::string joined(const std::vector<std::string> &lines)
    {
        std::string s;
        for (const auto &l : lines)
            s += l + "\n";
        return s;
    }
}  // namespace

TEST(Passages, RulesDeriveTheConstraintsOfAnIntermediateThroughHole)
{
    QuerySetupPtr setup = makeQuerySetup(source("config/generality/plate_chamber.yaml"));
    const PathPlanningQuery &q = *setup->getQuery();
    ASSERT_EQ(q.passages.size(), 1u);
    const PassageSpec &p = q.passages[0];
    EXPECT_EQ(p.place, "H_PLATE");
    ASSERT_EQ(p.constraints.size(), 2u);
    EXPECT_EQ(p.constraints[0].relation, "against");
    EXPECT_EQ(p.constraints[0].element, "pointing_direction");
    EXPECT_EQ(p.constraints[1].relation, "same_direction");
    // Entering the plate's hole from above, the peg points down its axis.
    EXPECT_NEAR(p.orientation.primary.worldTarget.dot(-p.axis), 1.0, 1e-9);
    EXPECT_GT(p.clearance, q.clearance);
}

TEST(Passages, KeyConfigurationAtAnIntermediateThroughHoleIsAlignedAndTheHoleIsCrossedStraight)
{
    const Outcome r = solve("config/generality/plate_chamber.yaml", 20.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << joined(r.planner->stepReports());
    const auto &steps = r.planner->stepReports();
    ASSERT_EQ(steps.size(), 4u) << joined(steps);
    EXPECT_THAT(steps[1], HasSubstr("straight through H_PLATE along its axis"));
    EXPECT_EQ(r.planner->runProperties().at("key configuration 1 found BOOLEAN"), "1");
    // The first key configuration (the state reached by step 1) points the peg down the plate hole's axis.
    const auto &path = *r.setup->getQuery()->getSolutionPath()->as<og::PathGeometric>();
    const PassageSpec &p = r.setup->getQuery()->passages.at(0);
    const Eigen::Quaterniond q(stateToPose(path.getState(1)).linear());
    EXPECT_LT(p.orientation.primaryError(q), 1e-6);
    EXPECT_TRUE(revalidated(*r.setup));
}

TEST(Passages, GtoSolvesAChainOfThreeNarrowBorders)
{
    const Outcome r = solve("config/generality/three_plates.yaml", 30.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << joined(r.planner->stepReports());
    EXPECT_EQ(r.planner->runProperties().at("topological steps INTEGER"), "6");
    const std::string report = joined(r.planner->stepReports());
    EXPECT_THAT(report, HasSubstr("straight through H_TOP"));
    EXPECT_THAT(report, HasSubstr("straight through H_MID"));
    EXPECT_THAT(report, HasSubstr("straight insertion into H_GOAL"));
    EXPECT_TRUE(revalidated(*r.setup));
}

namespace
{
    // A sorter-like hole under a lid 25 mm above the block: an inserted peg (its top 4-20 mm out of the hole)
    // fits under it, but no aligned key configuration (the whole peg above the opening) exists, whatever the
    // number of tries.
    const char *kCoveredScene = R"(name: covered_hole
workspace: {min: [-0.12, -0.12, 0.0], max: [0.12, 0.12, 0.25]}
free_space: {octree_depth: 6}
bodies:
  - name: board
    class: ShapeSorter
    mobility: fixed
    geometry: {type: block, size: [0.1, 0.1, 0.05], holes: [{name: h, section: {shape: rectangle, size: [0.0308, 0.0208]}, at: [0, 0], depth: 0.04}]}
    pose: {position: [0, 0, 0.025]}
  - name: lid
    class: Wall
    mobility: fixed
    geometry: {type: box, size: [0.05, 0.05, 0.004]}
    pose: {position: [0, 0, 0.077]}
  - name: peg
    class: ShapedObject
    mobility: movable
    geometry: {type: box, size: [0.03, 0.02, 0.04]}
    pose: {position: [0.07, 0.07, 0.17], orientation: [0.9238795325112867, 0.3826834323650898, 0.0, 0.0]}
places:
  - {name: P2, hole: {body: board, hole: h}}
)";
    const char *kCoveredExperiment =
        "scene: scene.yaml\n"
        "actions: [{id: insert_peg, identity: insert, object: peg, reference: board, constraints: [shape_aligned]}]\n";
}  // namespace

TEST(Passages, AFailedStepSaysWhichBorderAndWhyAndKeySearchUsesTheTimeItHas)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl_semantic_test::ScratchDir dir;
    dir.write("scene.yaml", kCoveredScene);
    QuerySetupPtr setup = makeQuerySetup(dir.write("plan.yaml", kCoveredExperiment));
    for (const char *strategy : {"GTO", "GT"})
    {
        SCOPED_TRACE(strategy);
        auto planner = std::static_pointer_cast<MultiLevelPlanner>(setup->allocateStrategy(strategy));
        planner->setProblemDefinition(setup->getQuery());
        planner->setup();
        const double limit = 1.0;
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(limit));
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
        ASSERT_FALSE(planner->stepReports().empty());
        const std::string &last = planner->stepReports().back();
        EXPECT_THAT(last, HasSubstr("configuration found at border B_P1_P2"));
        EXPECT_THAT(last, HasSubstr("(time limit)"));
        if (std::string(strategy) == "GTO")
            EXPECT_THAT(last, HasSubstr("no collision-free aligned configuration"));
        // No fixed give-up: the search went on until the limit (it used to stop after 200 tries, in milliseconds).
        EXPECT_GE(elapsed, 0.9 * limit);
        EXPECT_GT(std::stoull(planner->runProperties().at("key configuration 1 tries INTEGER")), 200u);
        // A bound, when a user sets one, is still obeyed, and the report says it was the bound.
        planner->setKeyAttempts(50);
        planner->clear();
        EXPECT_EQ(planner->solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::ABORT);
        EXPECT_THAT(planner->stepReports().back(), HasSubstr("in 50 tries (key_attempts)"));
    }
}
