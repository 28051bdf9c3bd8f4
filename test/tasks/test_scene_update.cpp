// A task's scene update (Environment::withBodyAt) against a fresh build of the updated scene: every octree leaf,
// border, arc of the topological graph and clearance must be the same, on the paper's scenes, the generality suite
// and a mesh made by others; and it must classify fewer cells than a fresh build does.
#include <gtest/gtest.h>

#include "TaskTestUtil.h"
#include "ompl_semantic/environment/Occupancy.h"

using namespace ompl_semantic;
using ompl_semantic_test::movedScene;
using ompl_semantic_test::seated;
using ompl_semantic_test::source;

namespace
{
    void expectSameModel(const Environment &updated, const Environment &fresh)
    {
        const auto &a = updated.freeSpace(), &b = fresh.freeSpace();
        ASSERT_EQ(a.cells().size(), b.cells().size());
        for (std::size_t i = 0; i < a.cells().size(); ++i)
        {
            const Cell &x = a.cells()[i], &y = b.cells()[i];
            ASSERT_TRUE(x.box.min().isApprox(y.box.min(), 1e-12) && x.box.max().isApprox(y.box.max(), 1e-12)) << "cell " << i;
            ASSERT_EQ(x.state, y.state) << "cell " << i;
            ASSERT_EQ(x.place, y.place) << "cell " << i;
            ASSERT_EQ(x.depth, y.depth) << "cell " << i;
        }
        ASSERT_EQ(a.borders().size(), b.borders().size());
        for (std::size_t i = 0; i < a.borders().size(); ++i)
        {
            const Border &x = a.borders()[i], &y = b.borders()[i];
            EXPECT_EQ(x.name, y.name);
            EXPECT_EQ(x.placeA, y.placeA);
            EXPECT_EQ(x.placeB, y.placeB);
            EXPECT_NEAR((x.center - y.center).norm(), 0.0, 1e-12) << x.name;
            EXPECT_DOUBLE_EQ(x.extent, y.extent) << x.name;
        }
        ASSERT_EQ(a.edges().size(), b.edges().size());
        for (std::size_t i = 0; i < a.edges().size(); ++i)
        {
            EXPECT_EQ(a.edges()[i].from, b.edges()[i].from);
            EXPECT_EQ(a.edges()[i].to, b.edges()[i].to);
            EXPECT_DOUBLE_EQ(a.edges()[i].distance, b.edges()[i].distance);
        }
        ASSERT_EQ(updated.clearances().size(), fresh.clearances().size());
        for (std::size_t i = 0; i < fresh.clearances().size(); ++i)
        {
            const Clearance &x = updated.clearances()[i], &y = fresh.clearances()[i];
            EXPECT_EQ(x.body + "/" + x.place, y.body + "/" + y.place);
            EXPECT_DOUBLE_EQ(x.section, y.section);
            EXPECT_NEAR(x.measured, y.measured, 1e-12) << x.body << " in " << x.place;
        }
        EXPECT_DOUBLE_EQ(updated.motionResolution(), fresh.motionResolution());
    }

    /** Moves \a body into \a place and checks the update against a fresh build; returns the update. */
    SceneUpdate checkSeating(const std::shared_ptr<const Environment> &env, const std::string &body,
                             const std::string &place, std::shared_ptr<const Environment> *after = nullptr)
    {
        const Eigen::Isometry3d pose = seated(*env, body, place);
        SceneUpdate u;
        std::shared_ptr<const Environment> moved = env->withBodyAt(body, pose, &u);
        const Environment fresh(movedScene(*env, body, pose));
        expectSameModel(*moved, fresh);
        EXPECT_FALSE(u.fullRebuild);
        EXPECT_GT(u.cellsKept, 0u);
        EXPECT_LT(u.cellsClassified, fresh.freeSpace().cells().size());
        if (after)
            *after = moved;
        return u;
    }

    bool occupied(const Scene &scene, const std::string &body, const std::string &place)
    {
        for (const auto &o : holeOccupants(scene))
            if (o.body == body && o.place == place)
                return true;
        return false;
    }
}  // namespace

TEST(SceneUpdate, ShapeSorterObjectsSeatedOneAfterAnotherEqualFreshBuilds)
{
    std::shared_ptr<const Environment> env = Environment::load(source("scenes/shape_sorter/scene.yaml"));
    const std::vector<std::pair<std::string, std::string>> seats = {{"O2", "P2"}, {"O4", "P3"}, {"O5", "P4"}, {"O3", "P5"}};
    for (const auto &[body, place] : seats)
    {
        SCOPED_TRACE(body);
        EXPECT_FALSE(occupied(env->scene(), body, place));
        checkSeating(env, body, place, &env);
        EXPECT_TRUE(occupied(env->scene(), body, place)) << body << " seated in " << place << " must occupy it";
    }
}

TEST(SceneUpdate, PenSeatedInItsBoxEqualsAFreshBuild)
{
    checkSeating(Environment::load(source("scenes/pen_penbox/scene.yaml")), "pen1", "P2");
}

TEST(SceneUpdate, GeneralitySceneWithAMovableBlockerEqualsAFreshBuild)
{
    // Three pegs and a movable blocker on a rack: seat two pegs in a row.
    std::shared_ptr<const Environment> env = Environment::load(source("scenes/generality/several_movables/scene.yaml"));
    checkSeating(env, "cyl", "H_CYL", &env);
    checkSeating(env, "hex", "H_HEX", &env);
    EXPECT_TRUE(occupied(env->scene(), "cyl", "H_CYL"));
    EXPECT_TRUE(occupied(env->scene(), "hex", "H_HEX"));
}

TEST(SceneUpdate, FactoryMeshPegSeatedEqualsAFreshBuild)
{
    // A socket and a peg made by others (NVIDIA Factory), their holes and pegs detected from the meshes.
    checkSeating(Environment::load(source("scenes/external/factory_round_8mm_loose.yaml")), "peg", "P2");
}

TEST(SceneUpdate, PenPutAsideIntoABoxPlaceAndBackEqualsFreshBuilds)
{
    // The region place ASIDE shares faces with the default place: moving the pen into it and out of it again
    // changes them only near the pen, and the borders found from the faces kept and found anew must be those of
    // a fresh build.
    auto env = Environment::load(source("scenes/tasks/pen_maintenance/scene.yaml"));
    Eigen::Isometry3d lying = Eigen::Isometry3d::Identity();
    lying.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    lying.translation() = Eigen::Vector3d(-0.09, 0.0, 0.0051);
    SceneUpdate u;
    std::shared_ptr<const Environment> aside = env->withBodyAt("pen1", lying, &u);
    expectSameModel(*aside, Environment(movedScene(*env, "pen1", lying)));
    EXPECT_FALSE(u.fullRebuild);
    EXPECT_GT(u.cellsKept, 0u);
    ASSERT_FALSE(aside->freeSpace().bordersOf(aside->freeSpace().placeAt(lying.translation())).empty());
    checkSeating(aside, "pen1", "P2");
}

TEST(SceneUpdate, ABodyThatOwnsHolesIsRebuiltWhole)
{
    auto env = Environment::load(source("scenes/shape_sorter/scene.yaml"));
    Eigen::Isometry3d pose = env->scene().body("O1")->pose;
    pose.translation().x() += 0.01;
    SceneUpdate u;
    auto moved = env->withBodyAt("O1", pose, &u);
    EXPECT_TRUE(u.fullRebuild);
    const Environment fresh(movedScene(*env, "O1", pose));
    expectSameModel(*moved, fresh);
}

TEST(SceneUpdate, UnknownBodyIsAnError)
{
    auto env = Environment::load(source("scenes/shape_sorter/scene.yaml"));
    EXPECT_THROW(env->withBodyAt("O9", Eigen::Isometry3d::Identity()), InputError);
}
