// mount (docs/onto.md): a part with a bore onto a fixed shaft - the shaft place and its opening border above the
// tip, the rules (goal place, fit, roll, denials), the goal region (bore axis on the shaft axis, seated 0.1 mm
// before contact, on the plate or on a gear already there) and GTO's plan of the gear scene, re-validated.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "ompl_semantic/query/OntoGoals.h"
#include "ompl_semantic/query/QueryConstructor.h"
#include "ompl_semantic/tasks/ActionRun.h"

using namespace ompl_semantic;

namespace
{
    std::string source(const std::string &relative)
    {
        return std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/" + relative;
    }

    std::shared_ptr<const Environment> scene(const std::string &name)
    {
        return Environment::load(source("scenes/onto/" + name + "/scene.yaml"));
    }

    ActionSpec mount(const std::string &object, const std::string &reference)
    {
        ActionSpec a;
        a.id = "m";
        a.identity = "mount";
        a.object = object;
        a.reference = reference;
        a.where = {"test", 1, 1};
        return a;
    }

    std::vector<std::string> answers(const datalog::KnowledgeBase &kb, const std::string &query, std::size_t column = 0)
    {
        std::vector<std::string> out;
        for (const auto &row : kb.query(query))
            out.push_back(row[column].second.str());
        return out;
    }

    /** The gear scene with its text changed by \a edit (from, to), written to the scratch directory. */
    std::string editedGearScene(const std::string &name, const std::string &from, const std::string &to)
    {
        std::ifstream in(source("scenes/onto/gear_shaft/scene.yaml"));
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        text.replace(at, from.size(), to);
        const auto dir = std::filesystem::temp_directory_path() / "ompl_semantic_test_mount";
        std::filesystem::create_directories(dir);
        const auto file = dir / (name + ".yaml");
        std::ofstream(file) << text;
        return file.string();
    }

    std::string denial(const Environment &env, const ActionSpec &a)
    {
        try
        {
            buildKnowledge(env, {a});
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        return "(no denial)";
    }

    /** The lowest z of \a body's vertices at \a pose. */
    double lowest(const RigidBody &body, const Eigen::Isometry3d &pose)
    {
        double z = INFINITY;
        for (const auto &v : body.mesh.vertices)
            z = std::min(z, (pose * v).z());
        return z;
    }

    /** Distance of \a p from the line through \a c along \a u. */
    double offAxis(const Eigen::Vector3d &p, const Eigen::Vector3d &c, const Eigen::Vector3d &u)
    {
        const Eigen::Vector3d d = p - c;
        return (d - d.dot(u) * u).norm();
    }
}  // namespace

TEST(ShaftPlace, IsTheSpaceAroundTheShaftWithAnOpeningBorderAtItsTip)
{
    const auto env = scene("gear_shaft");
    const Place &p = *env->scene().place("AROUND_SHAFT");
    EXPECT_TRUE(p.onto);
    EXPECT_EQ(p.body, "shaft");
    EXPECT_NEAR((p.openingCenter() - Eigen::Vector3d(0, 0, 0.07)).norm(), 0.0, 1e-12) << "the tip";
    int openings = 0;
    for (const auto &b : env->freeSpace().borders())
        if (b.opening && env->scene().places[b.placeB].name == "AROUND_SHAFT")
        {
            ++openings;
            EXPECT_NEAR((b.center - p.openingCenter()).norm(), 0.0, 1e-12);
            EXPECT_NEAR(b.normal.dot(-Eigen::Vector3d::UnitZ()), 1.0, 1e-12) << "into the place: down the shaft";
            EXPECT_EQ(env->scene().places[b.placeA].name, "P1");
        }
    EXPECT_EQ(openings, 1);
    // A shaft place is not a hole of the shaft: insert's rules do not see it.
    const auto kb = buildKnowledge(*env, {mount("gear", "shaft")});
    EXPECT_TRUE(kb.query("has_space_in_container(shaft, ?p)").empty());
    EXPECT_EQ(answers(kb, "shaft_of(?p, shaft)"), std::vector<std::string>{"AROUND_SHAFT"});
}

TEST(ShaftPlace, TheFitEntersTheMotionResolution)
{
    const auto env = scene("gear_shaft");
    const Clearance *c = env->clearance("gear", "AROUND_SHAFT");
    ASSERT_NE(c, nullptr);
    EXPECT_GT(c->section, 1e-4);
    EXPECT_LT(c->section, 2.1e-4);
    EXPECT_NEAR(env->motionResolution(), c->section / 2.0, 1e-12);
}

TEST(MountRules, TheGoalPlaceIsTheShaftPlaceTheBoreFitsWithTheRollFreeForARoundPair)
{
    const auto env = scene("gear_shaft");
    const auto kb = buildKnowledge(*env, {mount("gear", "shaft")});
    EXPECT_EQ(answers(kb, "goal_place(m, ?p)"), std::vector<std::string>{"AROUND_SHAFT"});
    EXPECT_EQ(answers(kb, "mount_bore(m, AROUND_SHAFT, ?h)"), std::vector<std::string>{"bore"});
    EXPECT_EQ(kb.query("mount_roll(m, AROUND_SHAFT, ?n)").front()[0].second.number(), 0.0);
    EXPECT_EQ(kb.query("mount_constraint(m, AROUND_SHAFT, collinear, bore_axis, shaft_axis)").size(), 1u);
    // The travel: from the tip (z 70 mm) down to the plate (z 10 mm) for the gear's bore floor.
    const double travel = kb.query("shaft_travel(m, AROUND_SHAFT, ?t)").front()[0].second.number();
    EXPECT_NEAR(travel, 0.06, 2e-5);
}

TEST(MountRules, AHexagonalPairGivesSixRolls)
{
    const auto env = scene("bushing_hex");
    const auto kb = buildKnowledge(*env, {mount("bushing", "hex_shaft")});
    EXPECT_EQ(answers(kb, "goal_place(m, ?p)"), std::vector<std::string>{"AROUND_HEX"});
    EXPECT_EQ(kb.query("mount_roll(m, AROUND_HEX, ?n)").front()[0].second.number(), 6.0);
}

TEST(MountRules, ABoreThatFitsNoShaftIsDeniedNamingEachShaftAndWhy)
{
    const auto env = Environment::load(editedGearScene("tight", "radius: 0.0102", "radius: 0.0098"));
    const std::string why = denial(*env, mount("gear", "shaft"));
    EXPECT_NE(why.find("mount gear onto shaft: no shaft fits a bore of gear"), std::string::npos) << why;
    EXPECT_NE(why.find("shaft AROUND_SHAFT rejected for bore bore: radial clearance -"), std::string::npos) << why;
}

TEST(MountRules, APartWithoutABoreIsDenied)
{
    const auto env = Environment::load(editedGearScene(
        "nobore", "      type: block\n      size: [0.06, 0.06, 0.02]\n      holes: [{name: bore, section: {shape: circle, "
                  "radius: 0.0102, segments: 32}, at: [0.0, 0.0], through: true}]",
        "      type: box\n      size: [0.06, 0.06, 0.02]"));
    const std::string why = denial(*env, mount("gear", "shaft"));
    EXPECT_NE(why.find("mount gear onto shaft: gear has no bore"), std::string::npos) << why;
}

TEST(MountRules, AShaftCappedAtItsTipHasNoFreeLength)
{
    const auto env = Environment::load(editedGearScene(
        "capped", "  - name: gear\n",
        "  - name: cap\n    class: Cap\n    geometry: {type: box, size: [0.04, 0.04, 0.005]}\n"
        "    pose: {position: [0.0, 0.0, 0.0725]}\n  - name: gear\n"));
    const std::string why = denial(*env, mount("gear", "shaft"));
    EXPECT_NE(why.find("no shaft fits a bore of gear and leaves it room"), std::string::npos) << why;
    EXPECT_NE(why.find("shaft AROUND_SHAFT rejected: no free length"), std::string::npos) << why;
}

TEST(MountRules, AReferenceThatIsNoShaftIsDenied)
{
    const auto env = scene("gear_shaft");
    const std::string why = denial(*env, mount("gear", "plate"));
    EXPECT_NE(why.find("mount gear onto plate: plate is no shaft"), std::string::npos) << why;
}

TEST(MountGoal, TheBoreAxisLiesOnTheShaftAxisSeatedJustAboveThePlate)
{
    const auto env = scene("gear_shaft");
    const auto kb = buildKnowledge(*env, {mount("gear", "shaft")});
    const Place &shaft = *env->scene().place("AROUND_SHAFT");
    const RigidBody &gear = *env->scene().body("gear");
    const ActionGoal g = mountGoal(*env, kb, mount("gear", "shaft"), shaft);
    const HoleInfo &bore = gear.holes.front();
    for (double f : {0.0, 0.5, 1.0})
        for (const auto &q : {g.region.orientation.targetRotations().front(),
                              Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ())) *
                                  g.region.orientation.targetRotations().front()})  // the roll is free
        {
            const Eigen::Isometry3d pose = g.region.pose(g.region.minDepth + f * (g.region.maxDepth - g.region.minDepth), q);
            const Eigen::Vector3d axis = pose.linear() * bore.frame.linear().col(2);
            EXPECT_NEAR(axis.dot(Eigen::Vector3d::UnitZ()), 1.0, 1e-9) << "bore axis along the shaft axis";
            for (double z : {bore.floor, bore.top})
                EXPECT_LT(offAxis(pose * (bore.frame * Eigen::Vector3d(0, 0, z)), shaft.openingCenter(), Eigen::Vector3d::UnitZ()),
                          1e-9);
            const double gap = lowest(gear, pose) - 0.01;  // the plate's top
            EXPECT_GE(gap, 1e-4 - 2e-5);
            EXPECT_LE(gap, 2e-4 + 2e-5);
            EXPECT_TRUE(env->collisionWorld("gear")->isValid(pose));
        }
}

TEST(MountGoal, TheSecondGearOfAStackStopsOnTheFirst)
{
    const auto env = scene("gear_stack");
    const auto kb = buildKnowledge(*env, {mount("gear2", "shaft")});
    const ActionGoal g = mountGoal(*env, kb, mount("gear2", "shaft"), *env->scene().place("AROUND_SHAFT"));
    const Eigen::Isometry3d pose = g.region.pose(g.region.maxDepth, g.region.orientation.targetRotations().front());
    const RigidBody &gear1 = *env->scene().body("gear1");
    double top1 = -INFINITY;
    for (const auto &v : gear1.mesh.vertices)
        top1 = std::max(top1, (gear1.pose * v).z());
    const double gap = lowest(*env->scene().body("gear2"), pose) - top1;
    EXPECT_GE(gap, 1e-4 - 2e-5);
    EXPECT_LE(gap, 1e-4 + 2e-5);
}

TEST(MountGoal, TheHexagonalBushingTakesOneOfSixRollsAndFits)
{
    const auto env = scene("bushing_hex");
    const auto kb = buildKnowledge(*env, {mount("bushing", "hex_shaft")});
    const ActionGoal g = mountGoal(*env, kb, mount("bushing", "hex_shaft"), *env->scene().place("AROUND_HEX"));
    const auto rolls = g.region.orientation.targetRotations();
    ASSERT_EQ(rolls.size(), 6u);
    for (const auto &q : rolls)
        EXPECT_TRUE(env->collisionWorld("bushing")->isValid(g.region.pose(g.region.maxDepth, q)));
    // Turned by half a sixth, the hexagonal bore no longer passes the hexagonal shaft.
    const Eigen::Quaterniond off = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitZ())) * rolls.front();
    EXPECT_FALSE(env->collisionWorld("bushing")->isValid(g.region.pose(0.5 * g.region.maxDepth, off)));
}

TEST(MountPlan, GtoPutsTheGearOntoTheShaftAlongAReValidatedPath)
{
    const auto env = scene("gear_shaft");
    tasks::PlanSettings s;
    s.strategy = "GTO";
    s.time = 20.0;
    const tasks::ActionOutcome r = tasks::planAction(env, mount("gear", "shaft"), s, 1);
    ASSERT_TRUE(r.solved) << r.failure;
    EXPECT_EQ(r.status, "solved");
    EXPECT_EQ(r.goalPlace, "AROUND_SHAFT");
    EXPECT_GT(r.minClearance, 0.0);
    const RigidBody &gear = *env->scene().body("gear");
    const Eigen::Isometry3d &end = r.path.back();
    const HoleInfo &bore = gear.holes.front();
    EXPECT_LT(offAxis(end * (bore.frame * Eigen::Vector3d(0, 0, bore.floor)), Eigen::Vector3d(0, 0, 0.07),
                      Eigen::Vector3d::UnitZ()), 2e-4);
    EXPECT_LT(lowest(gear, end) - 0.01, 1e-3) << "seated on the plate";
    ASSERT_EQ(r.steps.size(), 2u);
    EXPECT_NE(r.steps[0].find("key configuration at border B_P1_AROUND_SHAFT"), std::string::npos)
        << "aligned at the opening border above the tip: " << r.steps[0];
    EXPECT_NE(r.steps[1].find("straight insertion into AROUND_SHAFT"), std::string::npos)
        << "from the key configuration, straight down the shaft: " << r.steps[1];
    // The key configuration: the bore's floor on the axis, just above the tip, the bore's axis along the shaft's.
    ASSERT_GE(r.path.size(), 3u);
    const Eigen::Isometry3d &key = r.path[r.path.size() - 2];
    const Eigen::Vector3d lead = key * (bore.frame * Eigen::Vector3d(0, 0, bore.floor));
    EXPECT_LT(offAxis(lead, Eigen::Vector3d(0, 0, 0.07), Eigen::Vector3d::UnitZ()), 2e-4);
    EXPECT_GT(lead.z(), 0.07);
    EXPECT_LT(lead.z(), 0.07 + 0.01);
    EXPECT_GT((key.linear() * bore.frame.linear().col(2)).z(), 1.0 - 1e-3);
}
