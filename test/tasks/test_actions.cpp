// The primitive actions of tasks besides insert (extract, put, move): their rules, their goal regions, and
// planning them with GTO; what occupies a hole; the denials a user gets.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "TaskTestUtil.h"
#include "ompl_semantic/environment/Occupancy.h"
#include "ompl_semantic/query/QueryConstructor.h"
#include "ompl_semantic/tasks/ActionRun.h"

using namespace ompl_semantic;
using ompl_semantic_test::seated;
using ompl_semantic_test::source;

namespace
{
    ActionSpec action(const std::string &id, const std::string &identity, const std::string &object,
                      const std::string &reference)
    {
        ActionSpec a;
        a.id = id;
        a.identity = identity;
        a.object = object;
        a.reference = reference;
        a.where = {"test", 1, 1};
        return a;
    }

    tasks::PlanSettings gto(double seconds = 10.0)
    {
        tasks::PlanSettings s;
        s.strategy = "GTO";
        s.time = seconds;
        return s;
    }

    std::shared_ptr<const Environment> trays()
    {
        return Environment::load(source("scenes/tasks/sorter_trays/scene.yaml"));
    }

    std::vector<std::string> answers(const datalog::KnowledgeBase &kb, const std::string &query)
    {
        std::vector<std::string> out;
        for (const auto &row : kb.query(query))
            out.push_back(row[0].second.str());
        return out;
    }

    /** A scene file written from \a text into the test's scratch directory. */
    std::string writeScene(const std::string &name, const std::string &text)
    {
        const auto dir = std::filesystem::temp_directory_path() / "ompl_semantic_test_actions";
        std::filesystem::create_directories(dir);
        const auto file = dir / name;
        std::ofstream(file) << text;
        return file.string();
    }

    double angle(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b)
    {
        return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
    }
}  // namespace

TEST(Extract, TheRulesFindTheHoleTheObjectIsInAndThePlaceBeyondItsOpening)
{
    auto env = trays();
    env = env->withBodyAt("O4", seated(*env, "O4", "P3"));
    const auto kb = buildKnowledge(*env, {action("out", "extract", "O4", "O1")});
    EXPECT_EQ(answers(kb, "extracted_from(out, ?h)"), std::vector<std::string>{"P3"});
    EXPECT_EQ(answers(kb, "goal_place(out, ?p)"), std::vector<std::string>{"P1"});
}

TEST(Extract, GtoWithdrawsTheObjectStraightAlongTheHoleAxisKeepingItsOrientation)
{
    auto env = trays();
    env = env->withBodyAt("O4", seated(*env, "O4", "P3"));
    const RigidBody &o4 = *env->scene().body("O4");
    const Place &hole = *env->scene().place("P3");
    const tasks::ActionOutcome r = tasks::planAction(env, action("out", "extract", "O4", "O1"), gto(), 1);
    ASSERT_TRUE(r.solved) << r.failure;
    const Eigen::Isometry3d &end = r.path.back();
    EXPECT_LT(angle(end, o4.pose), 1e-9) << "a withdrawal does not turn the object";
    // Every vertex is out of the hole, above its opening, and the motion was along the axis.
    const Eigen::Vector3d out = hole.openingDirection();
    for (const auto &v : o4.mesh.vertices)
        EXPECT_GT((end * v - hole.openingCenter()).dot(out), 0.0);
    const Eigen::Vector3d moved = end.translation() - o4.pose.translation();
    EXPECT_LT((moved - moved.dot(out) * out).norm(), 1e-9);
    EXPECT_GT(r.minClearance, 0.0);
}

TEST(Extract, AnObjectInNoHoleIsDeniedByTheRules)
{
    auto env = trays();
    try
    {
        buildKnowledge(*env, {action("out", "extract", "O4", "O1")});
        FAIL() << "expected the rules to deny the extract";
    }
    catch (const InputError &e)
    {
        EXPECT_NE(std::string(e.what()).find("extract O4 from O1: O4 is in no hole of O1"), std::string::npos) << e.what();
    }
}

TEST(Put, GtoRestsTheObjectOnTheTrayFloorInsideTheTray)
{
    auto env = trays();
    const tasks::ActionOutcome r = tasks::planAction(env, action("aside", "put", "O2", "TRAY_E"), gto(), 1);
    ASSERT_TRUE(r.solved) << r.failure;
    const Place &tray = *env->scene().place("TRAY_E");
    const RigidBody &o2 = *env->scene().body("O2");
    double lowest = 1.0;
    for (const auto &v : o2.mesh.vertices)
    {
        const Eigen::Vector3d w = r.path.back() * v;
        EXPECT_TRUE(tray.contains(w)) << "vertex at " << w.transpose();
        lowest = std::min(lowest, w.z());
    }
    EXPECT_GT(lowest, 0.0);
    EXPECT_LE(lowest, 3.0 * env->motionResolution() + 1e-6) << "it rests on the tray's floor (z = 0)";
}

TEST(Put, UprightPutsThePointingDirectionDown)
{
    auto env = trays();
    ActionSpec a = action("aside", "put", "O3", "TRAY_N");
    a.upright = true;
    const tasks::ActionOutcome r = tasks::planAction(env, a, gto(), 2);
    ASSERT_TRUE(r.solved) << r.failure;
    const Eigen::Vector3d p = env->scene().body("O3")->elements.pointingDirection.value_or(-Eigen::Vector3d::UnitZ());
    EXPECT_GT((r.path.back().linear() * p).dot(-Eigen::Vector3d::UnitZ()), 0.999);
}

TEST(Put, APlaceTooSmallIsDeniedWithItsReason)
{
    std::ifstream in(source("scenes/tasks/sorter_trays/scene.yaml"));
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text += "  - {name: CUP, region: {type: box, size: [0.02, 0.02, 0.06], pose: {position: [0.2, 0.2, 0.03]}}}\n";
    auto env = Environment::load(writeScene("cup.yaml", text));
    try
    {
        buildKnowledge(*env, {action("aside", "put", "O2", "CUP")});
        FAIL() << "expected the rules to deny the put";
    }
    catch (const InputError &e)
    {
        EXPECT_NE(std::string(e.what()).find("put O2 into CUP: CUP cannot take it (too_small"), std::string::npos) << e.what();
    }
}

TEST(Move, GtoTakesTheBarThroughTheSlotTurned)
{
    const Experiment e = loadExperiment(source("config/tasks/wall_slot_move.yaml"));
    std::shared_ptr<const Environment> env = Environment::load(e.scenePath);
    const tasks::ActionOutcome r = tasks::planAction(env, e.actions.front(), gto(), 1);
    ASSERT_TRUE(r.solved) << r.failure;
    EXPECT_EQ(r.borders.size(), 2u) << "in through one opening of the slot, out through the other";
    bool straight = false;
    for (const auto &s : r.steps)
        straight = straight || s.find("straight through SLOT") != std::string::npos;
    EXPECT_TRUE(straight) << "the slot is crossed along its axis";
    EXPECT_LT((r.path.back().translation() - Eigen::Vector3d(0.15, 0.0, 0.1)).norm(), env->motionResolution());
}

TEST(Move, AGoalPoseInCollisionIsLocatedAtThePose)
{
    const std::string file = writeScene("move_into_wall.yaml",
                                        "scene: " + source("scenes/tasks/wall_slot/scene.yaml") +
                                            "\nactions:\n  - id: m\n    identity: move\n    object: bar\n"
                                            "    pose: {position: [0.005, 0.05, 0.2]}\n");
    const Experiment e = loadExperiment(file);
    auto env = Environment::load(e.scenePath);
    const auto kb = buildKnowledge(*env, e.actions);
    auto si = makeSpaceInformation(*env, "bar");
    try
    {
        QueryConstructor(*env, kb).construct(e.actions.front(), si, 1);
        FAIL() << "expected the pose in collision to be refused";
    }
    catch (const InputError &err)
    {
        const std::string what = err.what();
        EXPECT_NE(what.find("move_into_wall.yaml:6:11"), std::string::npos) << what;
        EXPECT_NE(what.find("in collision with wall"), std::string::npos) << what;
    }
}

TEST(Occupancy, AFixedPegStandingInAHoleOccupiesIt)
{
    // Two cylindrical holes; an assembled fixed peg stands in the first, from its floor to above its opening (no
    // vertex of it inside the hole), and a movable peg of the same shape must be sent to the second.
    const std::string file = writeScene("assembled.yaml", R"(name: assembled
workspace: {min: [-0.15, -0.15, 0.0], max: [0.15, 0.15, 0.25]}
bodies:
  - name: plate
    class: Board
    geometry:
      type: block
      size: [0.2, 0.1, 0.04]
      holes:
        - {name: h_a, section: {shape: circle, radius: 0.0104, segments: 32}, at: [-0.05, 0.0], depth: 0.03}
        - {name: h_b, section: {shape: circle, radius: 0.0104, segments: 32}, at: [0.05, 0.0], depth: 0.03}
    pose: {position: [0.0, 0.0, 0.02]}
  - name: standing
    class: Peg
    geometry: {type: cylinder, radius: 0.01, length: 0.05, segments: 32}
    pose: {position: [-0.05, 0.0, 0.035]}
  - name: peg
    class: Peg
    mobility: movable
    geometry: {type: cylinder, radius: 0.01, length: 0.05, segments: 32}
    pose: {position: [0.0, 0.08, 0.15]}
places:
  - {name: H_A, hole: {body: plate, hole: h_a}}
  - {name: H_B, hole: {body: plate, hole: h_b}}
)");
    auto env = Environment::load(file);
    ASSERT_EQ(holeOccupants(env->scene()).size(), 1u);
    EXPECT_EQ(holeOccupants(env->scene()).front().body, "standing");
    ActionSpec a = action("ins", "insert", "peg", "plate");
    a.constraints.push_back({"shape_aligned", "peg", "plate", a.where});
    const auto kb = buildKnowledge(*env, {a});
    EXPECT_EQ(answers(kb, "goal_place(ins, ?p)"), std::vector<std::string>{"H_B"});
    EXPECT_EQ(answers(kb, "rejected_hole(ins, H_A, ?why)"), std::vector<std::string>{"occupied"});
}
