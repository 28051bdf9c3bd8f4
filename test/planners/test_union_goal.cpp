// Several goal places are one goal: on a board of four identical holes the query's goal is their union, the
// topological strategies try the holes in goal_rank order and fall back to the next, occupied holes are left
// out with their reason, a user's rule file replaces the preference, and several_goals: refuse gives the old error.
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <sys/wait.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "../environment/TestUtil.h"
#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/planners/MultiLevelPlanner.h"
#include "ompl_semantic/query/QueryConstructor.h"
#include "ompl_semantic/setup/QuerySetup.h"

#include "CliTestUtil.h"

using namespace ompl_semantic;
using ::testing::HasSubstr;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** The places' holes as board() makes them, in world coordinates: P(i + 2) at x = kHoleX[i], y = 0, its
        opening in the block's top face (z = 0.05), 40 mm deep. */
    const double kHoleX[] = {-0.09, -0.03, 0.03, 0.09};
    constexpr double kBoardTop = 0.05, kHoleDepth = 0.04;

    /** A block with four cuboid holes in a row (x = -0.09, -0.03, 0.03, 0.09; places P2..P5) and a cuboid peg
        above its +x end, so that P5 is the nearest hole and P2 the farthest. \a extraBodies go under bodies. */
    std::string board(const std::string &extraBodies = "", const std::string &holeSize = "[0.0308, 0.0208]")
    {
        std::string s = "name: four_holes\nunits: metres\n"
                        "workspace: {min: [-0.3, -0.2, 0.0], max: [0.3, 0.2, 0.3]}\n"
                        "default_place: {name: P1, complexity: free}\nfree_space: {octree_depth: 7}\n"
                        "bodies:\n"
                        "  - name: B\n    class: ShapeSorter\n    mobility: fixed\n"
                        "    geometry:\n      type: block\n      size: [0.24, 0.1, 0.05]\n      holes:\n";
        for (int i = 0; i < 4; ++i)
            s += "        - {name: h" + std::to_string(i + 1) + ", section: {shape: rectangle, size: " + holeSize +
                 "}, at: [" + std::to_string(kHoleX[i]) + ", 0.0], depth: " + std::to_string(kHoleDepth) + "}\n";
        s += "    pose: {position: [0.0, 0.0, 0.025]}\n    semantics: {shape: cuboid}\n"
             "  - name: peg\n    class: ShapedObject\n    mobility: movable\n"
             "    geometry: {type: box, size: [0.03, 0.02, 0.04]}\n"
             "    pose: {position: [0.2, 0.0, 0.2], orientation: [0.7071067811865476, 0.7071067811865476, 0.0, 0.0]}\n" +
             extraBodies + "places:\n";
        for (int i = 0; i < 4; ++i)
            s += "  - {name: P" + std::to_string(i + 2) + ", hole: {body: B, hole: h" + std::to_string(i + 1) + "}}\n";
        return s;
    }

    std::string experiment(const std::string &constraints = "[shape_aligned]", const std::string &extra = "",
                           const std::string &knowledge = "")
    {
        return "scene: scene.yaml\n" + knowledge +
               "actions: [{id: insert_peg, identity: insert, object: peg, reference: B, constraints: " + constraints +
               extra + "}]\n";
    }

    std::vector<std::string> ranking(const PathPlanningQuery &q)
    {
        std::vector<std::string> r;
        for (const auto &c : q.candidates)
            r.push_back(c.place);
        return r;
    }

    struct Outcome
    {
        QuerySetupPtr setup;
        std::shared_ptr<MultiLevelPlanner> planner;
        ob::PlannerStatus status;
        std::string property(const std::string &key) const
        {
            auto it = planner->runProperties().find(key);
            return it == planner->runProperties().end() ? "" : it->second;
        }
    };

    Outcome plan(const std::string &experimentFile, const std::string &strategy = "GTO", double seconds = 20.0,
                 unsigned keyAttempts = 0, double candidateTime = 0.0)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        Outcome r;
        r.setup = makeQuerySetup(experimentFile);
        r.planner = std::static_pointer_cast<MultiLevelPlanner>(r.setup->allocateStrategy(strategy));
        if (keyAttempts > 0)
            r.planner->setKeyAttempts(keyAttempts);
        r.planner->setCandidateTime(candidateTime);
        r.planner->setTimeLimit(seconds);
        r.planner->setProblemDefinition(r.setup->getQuery());
        r.planner->setup();
        r.status = r.planner->solve(ob::timedPlannerTerminationCondition(seconds));
        return r;
    }


    /** The place whose hole the peg is inserted in at the path's end, found from the scene's geometry alone (not from
        the query's goal): every vertex of the peg below the board's top lies inside that hole's box, and its whole
        bottom face (four vertices) at least 15 mm deep; empty when there is none. */
    std::string holeReached(const Outcome &r, double holeWidth, double holeHeight)
    {
        auto path = std::dynamic_pointer_cast<og::PathGeometric>(r.setup->getQuery()->getSolutionPath());
        if (!path || path->getStateCount() == 0)
            return "";
        const Eigen::Isometry3d pose = stateToPose(path->getStates().back());
        const RigidBody &peg = *r.setup->getEnvironment()->scene().body("peg");
        for (int i = 0; i < 4; ++i)
        {
            bool inside = true;
            int deep = 0;
            for (const Eigen::Vector3d &v : peg.mesh.vertices)
            {
                const Eigen::Vector3d w = pose * v;
                if (w.z() >= kBoardTop)
                    continue;
                inside = inside && std::abs(w.x() - kHoleX[i]) <= 0.5 * holeWidth && std::abs(w.y()) <= 0.5 * holeHeight &&
                         w.z() >= kBoardTop - kHoleDepth;
                deep += w.z() <= kBoardTop - 0.015;
            }
            if (inside && deep >= 4)
                return "P" + std::to_string(i + 2);
        }
        return "";
    }

    /** The goal places in the order the planner tried them, from its step reports ("goal place P5 (rank 1 of 4)"). */
    std::vector<std::pair<std::string, int>> triedInOrder(const MultiLevelPlanner &planner)
    {
        std::vector<std::pair<std::string, int>> tried;
        for (const std::string &line : planner.stepReports())
        {
            char place[32] = "";
            int rank = 0, of = 0;
            if (std::sscanf(line.c_str(), "goal place %31s (rank %d of %d)", place, &rank, &of) == 3)
                tried.emplace_back(place, rank);
        }
        return tried;
    }

    /** A fixed plate 25 mm above the opening of the hole at \a x: no aligned approach from above reaches the hole,
        and the inserted poses (the peg sticks out by at most 20 mm) fit under it, so the hole stays a candidate. */
    std::string lidAbove(const std::string &name, const std::string &x)
    {
        return "  - name: " + name + "\n    class: ShapedObject\n    mobility: fixed\n"
               "    geometry: {type: box, size: [0.05, 0.04, 0.004]}\n"
               "    pose: {position: [" + x + ", 0.0, 0.077]}\n";
    }

    /** The solved path ends in the goal region of \a place alone. */
    bool endsIn(const Outcome &r, const std::string &place)
    {
        const auto &q = *r.setup->getQuery();
        auto path = std::dynamic_pointer_cast<og::PathGeometric>(q.getSolutionPath());
        if (!path)
            return false;
        for (const auto &c : q.candidates)
            if (c.place == place)
                return c.goal->isSatisfied(path->getStates().back());
        return false;
    }
}  // namespace

TEST(UnionGoal, SeveralFittingHolesAreOneGoalRankedByTopologicalCost)
{
    ompl_semantic_test::ScratchDir dir;
    dir.write("scene.yaml", board());
    const QuerySetupPtr setup = makeQuerySetup(dir.write("exp.yaml", experiment()));
    const PathPlanningQuery &q = *setup->getQuery();
    // Nearest first: the peg starts above the +x end of the row.
    EXPECT_EQ(ranking(q), (std::vector<std::string>{"P5", "P4", "P3", "P2"}));
    EXPECT_EQ(q.goalPlace, "P5");  // the single-place fields are the first candidate's
    for (std::size_t i = 1; i < q.candidates.size(); ++i)
        EXPECT_LT(q.candidates[i - 1].rankCost, q.candidates[i].rankCost);
    // The goal region samples every hole and is satisfied in any of them.
    auto goal = std::dynamic_pointer_cast<UnionGoal>(q.getGoal());
    ASSERT_TRUE(goal);
    ASSERT_EQ(goal->members().size(), 4u);
    std::set<int> hit;
    ob::ScopedState<> st(setup->getSpaceInformation());
    for (int k = 0; k < 200; ++k)
    {
        goal->sampleGoal(st.get());
        const int m = goal->memberSatisfiedBy(st.get());
        ASSERT_GE(m, 0);
        EXPECT_TRUE(goal->isSatisfied(st.get()));
        hit.insert(m);
    }
    EXPECT_EQ(hit.size(), 4u);
    // Each candidate has its own aligned region: the axis through its own opening.
    for (const auto &c : q.candidates)
        EXPECT_NEAR((c.region.openingCenter - setup->getEnvironment()->scene().place(c.place)->openingCenter()).norm(),
                    0.0, 1e-12);
}

TEST(UnionGoal, EveryCandidateHoleEndsASolvedGtoPath)
{
    ompl_semantic_test::ScratchDir dir;
    dir.write("scene.yaml", board());
    // Unconstrained: the nearest hole.
    {
        const Outcome r = plan(dir.write("any.yaml", experiment()));
        ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(r.planner->usedGoalPlace(), "P5");
        EXPECT_EQ(r.property("goal rank INTEGER"), "1");
        EXPECT_TRUE(endsIn(r, "P5"));
    }
    // A spatial constraint naming one hole narrows the goal to it; each hole can be the end of a solved path.
    for (const std::string place : {"P2", "P3", "P4", "P5"})
    {
        const Outcome r = plan(dir.write("to_" + place + ".yaml",
                                         experiment("[{relation: shape_aligned, reference: " + place + "}]")));
        EXPECT_EQ(ranking(*r.setup->getQuery()), std::vector<std::string>{place});
        ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION) << place;
        EXPECT_EQ(r.planner->usedGoalPlace(), place);
        EXPECT_TRUE(endsIn(r, place)) << place;
    }
}

TEST(UnionGoal, GoTriesTheHolesInRankOrderAndSaysWhichItUsed)
{
    ompl_semantic_test::ScratchDir dir;
    // The two nearest holes, P5 and P4, are closed by lids (still candidates, first and second in rank): only the
    // third, P3, can be reached, so GO must have tried P5, then P4, then P3, each in its own share of the time.
    dir.write("scene.yaml", board(lidAbove("lid5", "0.09") + lidAbove("lid4", "0.03")));
    const std::string exp = dir.write("exp.yaml", experiment());
    ASSERT_EQ(ranking(*makeQuerySetup(exp)->getQuery()), (std::vector<std::string>{"P5", "P4", "P3", "P2"}))
        << "the lidded holes must still rank first, for the order to be exercised";
    const Outcome r = plan(exp, "GO", 60.0, 0, 4.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
    const std::vector<std::pair<std::string, int>> expected{{"P5", 1}, {"P4", 2}, {"P3", 3}};
    EXPECT_EQ(triedInOrder(*r.planner), expected);
    EXPECT_EQ(r.planner->usedGoalPlace(), "P3");
    EXPECT_EQ(r.property("goal rank INTEGER"), "3");
    EXPECT_EQ(r.property("goal candidates tried INTEGER"), "3");
    EXPECT_EQ(holeReached(r, 0.0308, 0.0208), "P3");
}

TEST(UnionGoal, GAndStockPlannersPlanIntoTheUnion)
{
    ompl_semantic_test::ScratchDir dir;
    // Loose holes (5 mm radial clearance, 25 %), which plain RRTConnect solves: its goal tree grows from samples
    // of every hole, and the path ends in one of them. Where it ends is found from the geometry, not the goal.
    dir.write("scene.yaml", board("", "[0.04, 0.03]"));
    const std::string exp = dir.write("exp.yaml", experiment());
    const Outcome g = plan(exp, "G", 30.0);
    ASSERT_EQ(g.status, ob::PlannerStatus::EXACT_SOLUTION);
    const std::string used = g.planner->usedGoalPlace();
    ASSERT_FALSE(used.empty());
    EXPECT_EQ(holeReached(g, 0.04, 0.03), used);

    // A stock OMPL planner on the same query, through the setup as SimpleSetup users plan.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const QuerySetupPtr setup = makeQuerySetup(exp);
    setup->setPlanner(std::make_shared<og::RRTConnect>(setup->getSpaceInformation()));
    ASSERT_TRUE(setup->solve(30.0));
    ASSERT_TRUE(setup->haveExactSolutionPath());
    const Outcome stock{setup, nullptr, ob::PlannerStatus::EXACT_SOLUTION};
    EXPECT_NE(holeReached(stock, 0.04, 0.03), "");
}

TEST(UnionGoal, FallsBackToTheNextHoleWhenTheNearestIsBlocked)
{
    ompl_semantic_test::ScratchDir dir;
    // A plate 25 mm above the nearest hole's opening (lidAbove): nothing of it is inside the hole (not occupied),
    // but no aligned key configuration above the opening (the whole peg above it) is free.
    dir.write("scene.yaml", board(lidAbove("lid", "0.09")));
    const std::string exp = dir.write("exp.yaml", experiment());
    const QuerySetupPtr setup = makeQuerySetup(exp);
    ASSERT_EQ(ranking(*setup->getQuery()), (std::vector<std::string>{"P5", "P4", "P3", "P2"}))
        << "the blocked hole must still rank first, for the fallback to be exercised";
    const Outcome r = plan(exp, "GTO", 20.0, 2000);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(r.planner->usedGoalPlace(), "P4");
    EXPECT_EQ(r.property("goal rank INTEGER"), "2");
    EXPECT_EQ(r.property("goal candidates tried INTEGER"), "2");
    EXPECT_TRUE(endsIn(r, "P4"));
    std::string reports;
    for (const auto &s : r.planner->stepReports())
        reports += s + "\n";
    EXPECT_THAT(reports, HasSubstr("goal place P5 failed: falling back to P4"));
    EXPECT_THAT(reports, HasSubstr("no collision-free aligned configuration found at border"));
}

TEST(UnionGoal, AHoleWithoutAFreeGoalPoseIsDroppedWithItsReason)
{
    ompl_semantic_test::ScratchDir dir;
    // The plate lies on the opening: even the inserted poses collide with it.
    dir.write("scene.yaml", board("  - name: lid\n    class: ShapedObject\n    mobility: fixed\n"
                                  "    geometry: {type: box, size: [0.05, 0.04, 0.004]}\n"
                                  "    pose: {position: [0.09, 0.0, 0.0521]}\n"));
    const std::string exp = dir.write("exp.yaml", experiment());
    const QuerySetupPtr setup = makeQuerySetup(exp);
    const PathPlanningQuery &q = *setup->getQuery();
    EXPECT_EQ(ranking(q), (std::vector<std::string>{"P4", "P3", "P2"}));
    ASSERT_EQ(q.droppedCandidates.size(), 1u);
    EXPECT_THAT(q.droppedCandidates[0], HasSubstr("P5: no collision-free goal configuration"));
    const Outcome r = plan(exp);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(r.planner->usedGoalPlace(), "P4");
}

TEST(UnionGoal, OccupiedHolesAreNoCandidatesAndTheRulesSayWhy)
{
    ompl_semantic_test::ScratchDir dir;
    // A second peg stands in the nearest hole.
    dir.write("scene.yaml", board("  - name: other\n    class: ShapedObject\n    mobility: movable\n"
                                  "    geometry: {type: box, size: [0.03, 0.02, 0.04]}\n"
                                  "    pose: {position: [0.09, 0.0, 0.04]}\n"));
    const std::string exp = dir.write("exp.yaml", experiment());
    const QuerySetupPtr setup = makeQuerySetup(exp);
    EXPECT_EQ(ranking(*setup->getQuery()), (std::vector<std::string>{"P4", "P3", "P2"}));
    const Experiment e = loadExperiment(exp);
    const datalog::KnowledgeBase kb = buildKnowledge(*setup->getEnvironment(), e.actions);
    EXPECT_FALSE(kb.query("rejected_hole(insert_peg, P5, occupied)").empty());
    EXPECT_TRUE(kb.query("goal_place(insert_peg, P5)").empty());
    EXPECT_TRUE(kb.query("goal_rank(insert_peg, P5, ?c)").empty());
    EXPECT_THAT(kb.why("rejected_hole(insert_peg, P5, occupied)"), HasSubstr("occupies(other, P5)"));
}

TEST(UnionGoal, AUserRuleFileReplacesThePreference)
{
    ompl_semantic_test::ScratchDir dir;
    dir.write("scene.yaml", board());
    dir.write("farthest.yaml", "doc: prefer the farthest hole\n"
                               "rules:\n"
                               "  - id: prefer_farthest\n"
                               "    rule: goal_preference(?a, ?p, ?c) :- goal_place(?a, ?p), topological_cost(?a, ?p, ?t), "
                               "?c = 0 - ?t.\n");
    const std::string exp = dir.write("exp.yaml", experiment("[shape_aligned]", "", "knowledge: [farthest.yaml]\n"));
    const QuerySetupPtr setup = makeQuerySetup(exp);
    EXPECT_EQ(ranking(*setup->getQuery()), (std::vector<std::string>{"P2", "P3", "P4", "P5"}));
    const Outcome r = plan(exp);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(r.planner->usedGoalPlace(), "P2");
    EXPECT_TRUE(endsIn(r, "P2"));
}

TEST(UnionGoal, AUserRuleWithAShippedRulesIdIsRefusedWithTheWayToReplaceThePreference)
{
    // The engine keeps both rules of the same id: a user who meant to replace the shipped ranking is told how.
    ompl_semantic_test::ScratchDir dir;
    dir.write("scene.yaml", board());
    dir.write("same_id.yaml", "rules:\n"
                              "  - id: goal_rank_default\n"
                              "    rule: goal_rank(?a, ?p, ?c) :- goal_place(?a, ?p), topological_cost(?a, ?p, ?t), "
                              "?c = 0 - ?t.\n");
    try
    {
        makeQuerySetup(dir.write("exp.yaml", experiment("[shape_aligned]", "", "knowledge: [same_id.yaml]\n")));
        FAIL() << "a rule with a shipped rule's id was accepted";
    }
    catch (const InputError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("same_id.yaml:2:9: rule 'goal_rank_default' has the id of a shipped rule"));
        EXPECT_THAT(e.what(), HasSubstr("goal_preference"));
    }
}

TEST(UnionGoal, RefuseGivesTheOldErrorAndBadValuesAreLocated)
{
    ompl_semantic_test::ScratchDir dir;
    dir.write("scene.yaml", board());
    try
    {
        makeQuerySetup(dir.write("refuse.yaml", experiment("[shape_aligned]", ", several_goals: refuse")));
        FAIL() << "several_goals: refuse accepted several goal places";
    }
    catch (const InputError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("refuse.yaml:2:"));
        EXPECT_THAT(e.what(), HasSubstr("the rules give several goal places (P2, P3, P4, P5)"));
        EXPECT_THAT(e.what(), HasSubstr("add a spatial constraint that selects one"));
    }
    // refuse with one named hole is fine.
    EXPECT_EQ(makeQuerySetup(dir.write("one.yaml", experiment("[{relation: shape_aligned, reference: P3}]",
                                                              ", several_goals: refuse")))
                  ->getQuery()
                  ->goalPlace,
              "P3");
    try
    {
        loadExperiment(dir.write("bad.yaml", experiment("[shape_aligned]", ", several_goals: maybe")));
        FAIL() << "an unknown several_goals value was accepted";
    }
    catch (const InputError &e)
    {
        EXPECT_THAT(e.what(), HasSubstr("bad.yaml:2:"));
        EXPECT_THAT(e.what(), HasSubstr("maybe"));
    }
}

TEST(UnionGoal, TheCommandLineShowsTheRankingWhyAHoleIsRejectedAndTheHoleUsed)
{
    ompl_semantic_test::ScratchDir dir;
    dir.write("scene.yaml", board("  - name: other\n    class: ShapedObject\n    mobility: movable\n"
                                  "    geometry: {type: box, size: [0.03, 0.02, 0.04]}\n"
                                  "    pose: {position: [0.09, 0.0, 0.04]}\n"));
    const std::string exp = dir.write("exp.yaml", experiment());
    int status = -1;
    EXPECT_THAT(ompl_semantic_test::runCli("query " + exp, status), HasSubstr("goal ranking of insert_peg: 1. P4 ("));
    EXPECT_EQ(status, 0);
    const std::string why = ompl_semantic_test::runCli("query " + exp + " --why 'rejected_hole(insert_peg, P5, occupied)'", status);
    EXPECT_EQ(status, 0);
    EXPECT_THAT(why, HasSubstr("occupies(other, P5)"));
    const std::string plan = ompl_semantic_test::runCli("plan " + exp + " --time 20 --out " + dir.path().string(), status);
    EXPECT_EQ(status, 0) << plan;
    EXPECT_THAT(plan, HasSubstr("goal place used: P4 (of 3 candidates)"));
    // The old behaviour: refused, exit 2.
    ompl_semantic_test::runCli("plan " + dir.write("refuse.yaml", experiment("[shape_aligned]", ", several_goals: refuse")) + " --time 1", status);
    EXPECT_EQ(status, 2);
}
