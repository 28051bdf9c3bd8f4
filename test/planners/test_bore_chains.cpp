// Issue 22: an object in several bores at once (scenes/bore_chains, scripts/make_bore_chains.py): the chain of
// coaxial bores before a hole (BoreChain), GTO's steps through it (the chain's key configuration, the crossing that
// goes straight on into the next bore), the order of the ways a step impossible as posed falls back to, and the
// scenes end to end with their paths re-validated.
#include <fstream>
#include <iterator>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "../environment/TestUtil.h"
#include "ompl_semantic/planners/BoreChain.h"
#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/setup/QuerySetup.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

using namespace ompl_semantic;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using ::testing::HasSubstr;
using ::testing::Not;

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
        std::string report;
    };

    Outcome solve(QuerySetupPtr setup, double seconds, const std::string &strategy = "GTO")
    {
        Outcome r;
        r.setup = std::move(setup);
        r.planner = std::static_pointer_cast<MultiLevelPlanner>(r.setup->allocateStrategy(strategy));
        r.planner->setProblemDefinition(r.setup->getQuery());
        r.planner->setup();
        r.status = r.planner->solve(ob::timedPlannerTerminationCondition(seconds));
        for (const auto &l : r.planner->stepReports())
            r.report += l + "\n";
        return r;
    }

    Outcome solve(const std::string &experiment, double seconds)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        return solve(makeQuerySetup(source(experiment)), seconds);
    }

    /** The path valid at a tenth of the planning resolution, judged by validators that are not the planner's. */
    bool revalidated(const QuerySetup &setup)
    {
        const Environment &env = *setup.getEnvironment();
        const auto &path = *setup.getQuery()->getSolutionPath()->as<og::PathGeometric>();
        return revalidatePath(env, setup.getQuery()->object, path, env.motionResolution() / 10).valid;
    }

    const og::PathGeometric &pathOf(const Outcome &r)
    {
        return *r.setup->getQuery()->getSolutionPath()->as<og::PathGeometric>();
    }

    /** The heights of the object's ends (along its pointing direction) at \a state. */
    std::pair<double, double> endHeights(const QuerySetup &setup, const ob::State *state)
    {
        const PathPlanningQuery &q = *setup.getQuery();
        const RigidBody &body = *setup.getEnvironment()->scene().body(q.object);
        const Eigen::Vector3d pointing = q.region.leadBody.normalized();
        const Eigen::Isometry3d pose = stateToPose(state);
        const Eigen::Vector3d lead = pose * q.region.leadBody;
        const double length = body.extentAlong(pointing) + body.extentAlong(-pointing);
        const Eigen::Vector3d tail = lead - pose.linear() * pointing * length;
        return {std::min(lead.z(), tail.z()), std::max(lead.z(), tail.z())};
    }
}  // namespace

TEST(BoreChain, FindsTheCoaxialThroughBoresBeforeTheGoalHoleAndNoneForOffsetHoles)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    struct Case
    {
        const char *experiment;
        std::string chain;
    };
    for (const Case &c : {Case{"config/bore_chains/coaxial_bores.yaml", "H_UP"},
                          Case{"config/bore_chains/pin_bracket.yaml", "H_BRACKET"},
                          Case{"config/bore_chains/coaxial_bores_gap70.yaml", "H_UP"},
                          Case{"config/generality/plate_chamber.yaml", ""},
                          Case{"config/generality/three_plates.yaml", ""}})
    {
        SCOPED_TRACE(c.experiment);
        QuerySetupPtr setup = makeQuerySetup(source(c.experiment));
        const PathPlanningQuery &q = *setup->getQuery();
        const BoreChain chain(setup->getSpaceInformation(), setup->getEnvironment()->scene());
        const std::vector<BoreChain::Bore> bores = chain.before(q.region, q.goalPlaceIndex);
        EXPECT_EQ(chain.names(bores), c.chain);
        for (const BoreChain::Bore &b : bores)
        {
            // Wholly before the goal hole's opening, met on the way in.
            EXPECT_TRUE(b.through);
            EXPECT_LT(b.nearAt, b.farAt);
            EXPECT_LE(b.farAt, 0.0);
        }
    }
}

TEST(BoreChain, GtoReachesTheGoalHoleThroughTheBoreAboveItWithOnlyTheHolesDeclared)
{
    // The case: the coarse plan goes to the lower bore's opening, past the upper one (both openings of the
    // upper bore border the default place); the chain's key configuration is above the upper bore.
    const Outcome r = solve("config/bore_chains/coaxial_bores.yaml", 20.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << r.report;
    EXPECT_THAT(r.report, HasSubstr("to the key configuration of the bore chain H_UP, then straight along its axis"));
    EXPECT_THAT(r.report, HasSubstr("straight insertion into H_LOW"));
    EXPECT_EQ(r.planner->runProperties().at("bore chain steps INTEGER"), "1");
    EXPECT_EQ(r.planner->runProperties().count("inner planner steps INTEGER"), 1u);
    EXPECT_EQ(r.planner->runProperties().at("inner planner steps INTEGER"), "0");
    // The object ends in both bores at once: its tip in the base's bore (top at z 0.04), its other end still in
    // the plate's (bottom at z 0.08).
    const auto ends = endHeights(*r.setup, pathOf(r).getState(pathOf(r).getStateCount() - 1));
    EXPECT_LT(ends.first, 0.04);
    EXPECT_GT(ends.second, 0.08);
    EXPECT_TRUE(revalidated(*r.setup));
}

TEST(BoreChain, ACrossingWithNoRoomPastTheFarOpeningGoesStraightOnIntoTheNextBore)
{
    // The gap drawn as a region place: the plan crosses H_UP, then GAP, then goes into H_LOW; no configuration has
    // the whole peg past H_UP's far opening (the gap is 40 mm, the peg 60 mm).
    const Outcome r = solve("config/bore_chains/coaxial_bores_region.yaml", 20.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << r.report;
    const auto &steps = r.planner->stepReports();
    ASSERT_EQ(steps.size(), 4u) << r.report;
    EXPECT_THAT(steps[1], HasSubstr("every configuration just past its far opening B_GAP_H_UP is in collision"));
    EXPECT_THAT(steps[1], HasSubstr("then straight on along its axis to the opening of H_LOW"));
    EXPECT_THAT(steps[3], HasSubstr("straight insertion into H_LOW"));
    EXPECT_TRUE(revalidated(*r.setup));
}

TEST(BoreChain, ThePinGoesThroughTheBracketIntoTheBase)
{
    const Outcome r = solve("config/bore_chains/pin_bracket.yaml", 20.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << r.report;
    EXPECT_THAT(r.report, HasSubstr("the bore chain H_BRACKET"));
    EXPECT_TRUE(revalidated(*r.setup));
}

TEST(BoreChain, WithAGapLongerThanTheObjectTheCrossingIsUnchanged)
{
    // The control: the peg leaves the upper bore wholly before it enters the lower one, as before issue 22.
    const Outcome r = solve("config/bore_chains/coaxial_bores_gap70_region.yaml", 20.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << r.report;
    EXPECT_THAT(r.report, HasSubstr("straight through H_UP along its axis, out of B_GAP_H_UP"));
    EXPECT_THAT(r.report, Not(HasSubstr("bore chain")));
    EXPECT_TRUE(revalidated(*r.setup));
}

namespace
{
    // coaxial_bores_region with the base's bore 20 mm off the plate's axis: the crossing of the plate's bore has no
    // room past its far opening and no bore straight on (its bore 35 mm deep, so that the inserted peg is below the
    // plate).
    std::string offsetScene()
    {
        std::ifstream in(source("scenes/bore_chains/coaxial_bores_region/scene.yaml"));
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string from = "radius: 0.0052, segments: 32}, at: [0.0, 0.0], depth: 0.02}";
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos);
        text.replace(at, from.size(), "radius: 0.0052, segments: 32}, at: [0.02, 0.0], depth: 0.035}");
        return text;
    }
}  // namespace

TEST(BoreChain, AStepImpossibleAsPosedTriesTheChainThenAKeyAtTheBorderForTheInnerPlanner)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl_semantic_test::ScratchDir dir;
    dir.write("scene.yaml", offsetScene());
    const std::string experiment = dir.write(
        "plan.yaml", "scene: scene.yaml\nactions: [{id: insert_peg, identity: insert, object: peg, reference: base, "
                     "constraints: [shape_aligned]}]\n");
    const Outcome r = solve(makeQuerySetup(experiment), 1.0);
    EXPECT_NE(r.status, ob::PlannerStatus::EXACT_SOLUTION) << r.report;
    const auto &steps = r.planner->stepReports();
    ASSERT_GE(steps.size(), 2u) << r.report;
    // In this order: the crossing as posed, the chain, then a configuration at the border for the motions to it
    // (the inner planner last); it no longer stops at the first.
    const std::string &step2 = steps[1];
    const std::size_t posed = step2.find("every configuration just past its far opening B_GAP_H_UP is in collision");
    const std::size_t chain = step2.find("the bore chain: no bore on its axis beyond the far opening");
    const std::size_t next = step2.find("tried next: ");
    ASSERT_NE(posed, std::string::npos) << step2;
    ASSERT_NE(chain, std::string::npos) << step2;
    ASSERT_NE(next, std::string::npos) << step2;
    EXPECT_LT(posed, chain);
    EXPECT_LT(chain, next);
    EXPECT_EQ(r.planner->runProperties().count("key configuration 2 tries INTEGER"), 1u);
}
