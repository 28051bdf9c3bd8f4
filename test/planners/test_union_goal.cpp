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
#include <ompl/util/Console.h>

#include "../environment/TestUtil.h"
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
        const char *xs[] = {"-0.09", "-0.03", "0.03", "0.09"};
        for (int i = 0; i < 4; ++i)
            s += "        - {name: h" + std::to_string(i + 1) +
                 ", section: {shape: rectangle, size: " + holeSize + "}, at: [" + xs[i] + ", 0.0], depth: 0.04}\n";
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
                 unsigned keyAttempts = 0)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        Outcome r;
        r.setup = makeQuerySetup(experimentFile);
        r.planner = std::static_pointer_cast<MultiLevelPlanner>(r.setup->allocateStrategy(strategy));
        if (keyAttempts > 0)
            r.planner->setKeyAttempts(keyAttempts);
        r.planner->setTimeLimit(seconds);
        r.planner->setProblemDefinition(r.setup->getQuery());
        r.planner->setup();
        r.status = r.planner->solve(ob::timedPlannerTerminationCondition(seconds));
        return r;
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
    dir.write("scene.yaml", board());
    const Outcome r = plan(dir.write("exp.yaml", experiment()), "GO", 30.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
    const std::string used = r.planner->usedGoalPlace();
    ASSERT_FALSE(used.empty());
    EXPECT_TRUE(endsIn(r, used));
    EXPECT_EQ(r.property("goal place index INTEGER"),
              std::to_string(r.setup->getQuery()->candidates[std::stoi(r.property("goal rank INTEGER")) - 1].placeIndex));
}

TEST(UnionGoal, GAndStockPlannersPlanIntoTheUnion)
{
    ompl_semantic_test::ScratchDir dir;
    // Loose holes (5 mm radial clearance, 25 %), which plain RRTConnect solves: its goal tree grows from samples
    // of every hole, and the path ends in one of them.
    dir.write("scene.yaml", board("", "[0.04, 0.03]"));
    const Outcome r = plan(dir.write("exp.yaml", experiment()), "G", 30.0);
    ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
    const std::string used = r.planner->usedGoalPlace();
    ASSERT_FALSE(used.empty());
    EXPECT_TRUE(endsIn(r, used));
    auto path = std::dynamic_pointer_cast<og::PathGeometric>(r.setup->getQuery()->getSolutionPath());
    EXPECT_TRUE(r.setup->getQuery()->getGoal()->isSatisfied(path->getStates().back()));
}

TEST(UnionGoal, FallsBackToTheNextHoleWhenTheNearestIsBlocked)
{
    ompl_semantic_test::ScratchDir dir;
    // A plate 25 mm above the nearest hole's opening: nothing of it is inside the hole (not occupied) and the
    // inserted poses fit under it (the peg sticks out by at most 20 mm), but no aligned key configuration above
    // the opening (the whole peg above it) is free.
    dir.write("scene.yaml", board("  - name: lid\n    class: ShapedObject\n    mobility: fixed\n"
                                  "    geometry: {type: box, size: [0.05, 0.04, 0.004]}\n"
                                  "    pose: {position: [0.09, 0.0, 0.077]}\n"));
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
