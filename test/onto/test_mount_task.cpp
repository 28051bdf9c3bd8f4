// mount in whole tasks (docs/onto.md, docs/tasks.md): a part that a mount left on a shaft occupies the shaft's place,
// an extract takes it off over the tip (the reverse of the mount) and a task can mount it again; a part merely next
// to the shaft is on no shaft, and an extract of it is refused by the rules with a located message.
#include <cmath>

#include <gtest/gtest.h>

#include "ompl_semantic/environment/Occupancy.h"
#include "ompl_semantic/tasks/ActionRun.h"
#include "ompl_semantic/tasks/TaskPlanner.h"

using namespace ompl_semantic;

namespace
{
    std::string source(const std::string &relative)
    {
        return std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/" + relative;
    }

    bool occupies(const Scene &scene, const std::string &body, const std::string &place)
    {
        for (const auto &o : holeOccupants(scene))
            if (o.body == body && o.place == place)
                return true;
        return false;
    }

    /** The lowest point of \a body along world z at \a pose. */
    double lowest(const RigidBody &body, const Eigen::Isometry3d &pose)
    {
        double z = INFINITY;
        for (const auto &v : body.mesh.vertices)
            z = std::min(z, (pose * v).z());
        return z;
    }

    ActionSpec extract(const std::string &object, const std::string &reference)
    {
        ActionSpec a;
        a.id = "off";
        a.identity = "extract";
        a.object = object;
        a.reference = reference;
        a.where = {"test", 1, 1};
        return a;
    }
}  // namespace

TEST(MountTask, TheGearIsMountedTakenOffOverTheTipAndMountedAgain)
{
    const auto spec = tasks::loadTask(source("config/tasks/gear_service.yaml"));
    tasks::TaskPlanner planner(spec);
    const tasks::TaskOutcome out = planner.run();
    ASSERT_TRUE(out.solved) << (out.steps.empty() ? "" : out.steps.back().outcome.failure);
    ASSERT_EQ(out.steps.size(), 3u);
    EXPECT_EQ(out.order, (std::vector<std::string>{"mount_gear", "take_gear_off", "mount_gear_again"}));
    const RigidBody &gear = *out.initialEnvironment->scene().body("gear");
    const RigidBody &shaft = *out.initialEnvironment->scene().body("shaft");
    const double tip = shaft.pose.translation().z() + 0.5 * shaft.length;

    // After the first mount the gear is around the shaft: its place is occupied, for the rules and the report.
    const tasks::TaskStep &off = out.steps[1];
    EXPECT_EQ(off.outcome.goalPlace, "P1");
    const Eigen::Isometry3d mounted = off.outcome.path.front(), taken = off.outcome.path.back();
    EXPECT_LT(lowest(gear, mounted), tip) << "the extract starts with the gear on the shaft";
    // Off the shaft: the whole gear above its tip, on the shaft's axis, turned as it was.
    EXPECT_GT(lowest(gear, taken), tip);
    EXPECT_LT((taken.translation() - mounted.translation()).head<2>().norm(), 1e-3);
    EXPECT_TRUE(taken.linear().isApprox(mounted.linear(), 1e-6));
    EXPECT_EQ(off.outcome.status, "solved");
    EXPECT_TRUE(occupies(out.finalEnvironment->scene(), "gear", "AROUND_SHAFT")) << "mounted again at the end";
}

TEST(MountTask, APartBesideTheShaftIsOnNoShaftAndItsExtractIsDenied)
{
    auto env = Environment::load(source("scenes/onto/gear_shaft/scene.yaml"));
    EXPECT_FALSE(occupies(env->scene(), "gear", "AROUND_SHAFT"));
    // The gear flat on the plate with its edge 1 mm from the shaft: its vertices are within the shaft place's
    // radius, but its bore is not around the shaft.
    Eigen::Isometry3d beside = Eigen::Isometry3d::Identity();
    beside.translation() = Eigen::Vector3d(0.041, 0.0, 0.0201);
    const std::shared_ptr<const Environment> moved = env->withBodyAt("gear", beside);
    EXPECT_FALSE(occupies(moved->scene(), "gear", "AROUND_SHAFT"));
    tasks::PlanSettings settings;
    settings.time = 5;
    const tasks::ActionOutcome o = tasks::planAction(moved, extract("gear", "shaft"), settings, 1);
    EXPECT_FALSE(o.solved);
    EXPECT_EQ(o.status, "refused");
    EXPECT_NE(o.failure.find("extract gear from shaft: gear is in no hole of shaft and around no shaft of it"),
              std::string::npos) << o.failure;
}

TEST(MountTask, AStackComesOffTopFirstWhenTheGivenOrderTakesTheBottomGearFirst)
{
    // gear2 goes on above gear1; the file takes gear1 off first, which gear2 blocks: re-ordered, gear2 comes off
    // and aside first, and the report says which actions the order found moved before the failed one.
    const auto spec = tasks::loadTask(source("config/tasks/gear_stack_service.yaml"));
    tasks::TaskPlanner planner(spec);
    const tasks::TaskOutcome out = planner.run();
    ASSERT_TRUE(out.solved) << out.firstFailureWhy;
    EXPECT_TRUE(out.reordered);
    EXPECT_EQ(out.firstFailure, "take_off_bottom");
    EXPECT_EQ(out.order, (std::vector<std::string>{"mount_top", "take_off_top", "top_aside", "take_off_bottom"}));
    EXPECT_NE(out.reorderWhy.find("the order found does take_off_top, top_aside before take_off_bottom"), std::string::npos)
        << out.reorderWhy;
    EXPECT_FALSE(occupies(out.finalEnvironment->scene(), "gear1", "AROUND_SHAFT"));
    EXPECT_FALSE(occupies(out.finalEnvironment->scene(), "gear2", "AROUND_SHAFT"));
}
