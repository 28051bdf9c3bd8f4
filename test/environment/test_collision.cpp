// Collision checking of the shipped scenes (ompl_semantic/environment/CollisionWorld.h, Environment.h).
#include <cmath>
#include <map>
#include <memory>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "TestUtil.h"
#include "ompl_semantic/environment/CollisionWorld.h"
#include "ompl_semantic/environment/Environment.h"

using namespace ompl_semantic;
namespace ob = ompl::base;

namespace
{
    const Environment &env(const std::string &path)
    {
        return ompl_semantic_test::cachedEnvironment(path);
    }
    const Environment &pen()
    {
        return env(ompl_semantic_test::penScene());
    }
    const Environment &sorter()
    {
        return env(ompl_semantic_test::sorterScene());
    }

    struct Fit
    {
        std::string body, place;
    };

    Eigen::Isometry3d inserted(const Environment &e, const std::string &body, const std::string &place)
    {
        const RigidBody *b = e.scene().body(body);
        const Place *p = e.scene().place(place);
        const Clearance *c = e.clearance(body, place);
        EXPECT_NE(b, nullptr);
        EXPECT_NE(p, nullptr);
        EXPECT_NE(c, nullptr);
        if (!b || !p || !c)
            return Eigen::Isometry3d::Identity();
        const double depth = 0.5 * (p->zMax - p->zMin);
        return e.insertedPose(*b, *p, depth, c->roll);
    }

    /** A fixed/movable body from a mesh, for scenes built in code. */
    RigidBody makeBody(const std::string &name, const TriangleMesh &mesh, const Eigen::Vector3d &position, bool movable)
    {
        RigidBody b;
        b.name = name;
        b.className = "Thing";
        b.mesh = mesh;
        b.pose.translation() = position;
        b.movable = movable;
        b.geometryType = "box";
        return b;
    }
}  // namespace

class InsertedPose : public ::testing::TestWithParam<std::pair<std::string, Fit>>
{
protected:
    const Environment &environment() const
    {
        return GetParam().first == "pen" ? pen() : sorter();
    }
};

TEST_P(InsertedPose, ValidOnAxisInvalidOneMillimetreOff)
{
    const Environment &e = environment();
    const Fit fit = GetParam().second;
    const Clearance *c = e.clearance(fit.body, fit.place);
    ASSERT_NE(c, nullptr);
    EXPECT_TRUE(c->sameShape);
    EXPECT_GT(c->section, 0.0);
    const Eigen::Isometry3d pose = inserted(e, fit.body, fit.place);
    const auto world = e.collisionWorld(fit.body);
    EXPECT_TRUE(world->isValid(pose)) << "collides with '" << world->collidingObstacle(pose) << "'";
    EXPECT_GT(world->distance(pose), 0.0);
    EXPECT_LE(world->distance(pose), c->section * 1.05);

    // The body really is in the hole: its centre lies in the hole region.
    const Place *place = e.scene().place(fit.place);
    ASSERT_NE(place, nullptr);
    // Axis aligned with the hole's: the body's pointing direction goes against the opening direction.
    const RigidBody *body = e.scene().body(fit.body);
    ASSERT_TRUE(body->elements.pointingDirection);
    // The body's leading point lies half the hole's depth below the opening, on the axis; the part of the body
    // just behind it is in the hole region.
    const Eigen::Vector3d axis = *body->elements.pointingDirection;
    double lead = -1e300;
    for (const auto &v : body->mesh.vertices)
        lead = std::max(lead, v.dot(axis));
    const Eigen::Vector3d leadWorld = pose * (axis * lead);
    EXPECT_TRUE(leadWorld.isApprox(place->openingCenter() - 0.5 * (place->zMax - place->zMin) * place->openingDirection(), 1e-9));
    EXPECT_TRUE(place->contains(pose * (axis * (lead - 0.002))));
    EXPECT_TRUE(place->contains(pose * (axis * (lead - 0.02))));
    EXPECT_NEAR((pose.linear() * *body->elements.pointingDirection).dot(-place->openingDirection()), 1.0, 1e-9);

    // 1 mm off the hole's axis, in several directions perpendicular to the opening direction.
    const Eigen::Vector3d n = place->openingDirection();
    const Eigen::Vector3d u = place->symmetricVector().normalized();
    const Eigen::Vector3d v = n.cross(u).normalized();
    for (double angle = 0.0; angle < 2 * M_PI - 1e-9; angle += M_PI / 4)
    {
        SCOPED_TRACE(angle);
        const Eigen::Vector3d dir = std::cos(angle) * u + std::sin(angle) * v;
        EXPECT_NEAR(dir.dot(n), 0.0, 1e-12);
        Eigen::Isometry3d off = pose;
        off.translation() += 0.001 * dir;
        EXPECT_FALSE(world->isValid(off));
        EXPECT_FALSE(world->collidingObstacle(off).empty());
    }
}

INSTANTIATE_TEST_SUITE_P(ShippedScenes, InsertedPose,
                         ::testing::Values(std::make_pair(std::string("pen"), Fit{"pen1", "P2"}),
                                           std::make_pair(std::string("sorter"), Fit{"O2", "P2"}),
                                           std::make_pair(std::string("sorter"), Fit{"O4", "P3"}),
                                           std::make_pair(std::string("sorter"), Fit{"O5", "P4"}),
                                           std::make_pair(std::string("sorter"), Fit{"O3", "P5"})),
                         [](const auto &info) { return info.param.second.body + "_in_" + info.param.second.place; });

TEST(Collision, StartPosesAreValid)
{
    for (const Environment *e : {&pen(), &sorter()})
        for (const auto &name : e->scene().movableBodies())
        {
            SCOPED_TRACE(name);
            const RigidBody *b = e->scene().body(name);
            const auto world = e->collisionWorld(name);
            EXPECT_TRUE(world->isValid(b->pose));
            EXPECT_GT(world->distance(b->pose), 0.01);
        }
    EXPECT_EQ(pen().scene().movableBodies().size(), 1u);
    EXPECT_EQ(sorter().scene().movableBodies().size(), 4u);
}

TEST(Collision, PenFarAwayIsValidAndTouchingIsNot)
{
    const auto world = pen().collisionWorld("pen1");
    Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
    far.translation() = Eigen::Vector3d(0.1, 0.1, 0.2);
    EXPECT_TRUE(world->isValid(far));
    EXPECT_TRUE(world->collidingObstacle(far).empty());
    EXPECT_NEAR(world->distance(far), std::hypot(0.1 - 0.02, 0.1 - 0.02) - 0.005, 2e-3);
    // Straight through the box's side wall.
    Eigen::Isometry3d through = Eigen::Isometry3d::Identity();
    through.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    through.translation() = Eigen::Vector3d(0.0, 0.0, 0.05);
    EXPECT_FALSE(world->isValid(through));
    EXPECT_THAT(world->collidingObstacle(through), ::testing::HasSubstr("penbox1"));
    EXPECT_EQ(world->distance(through), 0.0);
}

TEST(Collision, BodyBuriedInTheWallIsInvalid)
{
    // A 2 mm cube in the middle of the penbox wall (the wall spans 5.15 .. 20 mm from the axis).
    Scene scene = loadScene(ompl_semantic_test::penScene());
    scene.bodies.push_back(makeBody("grain", makeBox({0.002, 0.002, 0.002}), {0.3, 0.3, 0.3}, true));
    CollisionWorld world(scene, "grain");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (const Eigen::Vector3d &where : {Eigen::Vector3d(0.0125, 0.0, 0.06), Eigen::Vector3d(0.0, -0.0125, 0.09),
                                         Eigen::Vector3d(0.015, 0.015, 0.03), Eigen::Vector3d(0.0, 0.0, 0.005)})
    {
        SCOPED_TRACE(where.transpose());
        pose.translation() = where;
        // FCL alone sees no surface contact ...
        EXPECT_TRUE(world.collidingObstacle(pose).empty());
        // ... the containment test catches it.
        EXPECT_FALSE(world.isValid(pose));
    }
    // In the empty slot: valid.
    pose.translation() = Eigen::Vector3d(0.0, 0.0, 0.06);
    EXPECT_TRUE(world.isValid(pose));
    // Just above the box: valid.
    pose.translation() = Eigen::Vector3d(0.0125, 0.0, 0.112);
    EXPECT_TRUE(world.isValid(pose));
}

TEST(Collision, BuriedInAnyOfSeveralBodiesIsInvalid)
{
    // The containment probe runs only for the obstacles whose bounding box the body's overlaps: a grain inside
    // the sorter block's material, or inside another (movable) body, must still be caught among five bodies.
    Scene scene = loadScene(ompl_semantic_test::sorterScene());
    scene.bodies.push_back(makeBody("grain", makeBox({0.002, 0.002, 0.002}), {0.0, 0.0, 0.28}, true));
    CollisionWorld world(scene, "grain");
    const Eigen::Vector3d o2 = scene.body("O2")->pose.translation();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (const Eigen::Vector3d &where : {Eigen::Vector3d(0.0, 0.0, 0.03), Eigen::Vector3d(0.09, 0.09, 0.01), o2})
    {
        SCOPED_TRACE(where.transpose());
        pose.translation() = where;
        EXPECT_TRUE(world.collidingObstacle(pose).empty());
        EXPECT_FALSE(world.isValid(pose));
    }
    // In a hole, above the block and beside O2: valid.
    for (const Eigen::Vector3d &where : {Eigen::Vector3d(-0.05, -0.05, 0.03), Eigen::Vector3d(0.0, 0.0, 0.065),
                                         Eigen::Vector3d(o2 + Eigen::Vector3d(0.0, 0.0, 0.04))})
    {
        SCOPED_TRACE(where.transpose());
        pose.translation() = where;
        EXPECT_TRUE(world.isValid(pose));
    }
}

TEST(Collision, ObstacleInsideTheMovingBodyIsInvalid)
{
    Scene scene = loadScene(ompl_semantic_test::penScene());
    scene.bodies.push_back(makeBody("grain", makeBox({0.002, 0.002, 0.002}), {0.1, 0.1, 0.2}, false));
    scene.bodies.push_back(makeBody("shell", makeBox({0.02, 0.02, 0.02}), {-0.1, -0.1, 0.2}, true));
    CollisionWorld world(scene, "shell");
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.1, 0.1, 0.2);  // swallowing the grain
    EXPECT_TRUE(world.collidingObstacle(pose).empty());
    EXPECT_FALSE(world.isValid(pose));
    pose.translation() = Eigen::Vector3d(-0.1, -0.1, 0.2);
    EXPECT_TRUE(world.isValid(pose));
}

TEST(Collision, CountsChecks)
{
    const auto world = pen().collisionWorld("pen1");
    const_cast<CollisionWorld &>(*world).resetChecks();
    Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
    far.translation() = Eigen::Vector3d(0.1, 0.1, 0.2);
    for (int i = 0; i < 5; ++i)
        world->isValid(far);
    EXPECT_EQ(world->checks(), 5u);
}

TEST(PointInMesh, Box)
{
    const Eigen::Vector3d size(0.03, 0.02, 0.04);
    const TriangleMesh box = makeBox(size);
    PointInMesh inside(box);
    EXPECT_TRUE(inside.contains(Eigen::Vector3d::Zero()));
    EXPECT_TRUE(inside.bounds().isApprox(box.bounds()));
    // A grid of points, kept off the faces.
    int n = 0;
    for (double x = -0.02; x <= 0.02; x += 0.0013)
        for (double y = -0.015; y <= 0.015; y += 0.0011)
            for (double z = -0.025; z <= 0.025; z += 0.0017)
            {
                const Eigen::Vector3d p(x, y, z);
                const Eigen::Vector3d d = (p.cwiseAbs() - size / 2).cwiseAbs();
                if (d.minCoeff() < 1e-6)
                    continue;
                const bool expected = (p.cwiseAbs().array() < (size / 2).array()).all();
                ASSERT_EQ(inside.contains(p), expected) << p.transpose();
                ++n;
            }
    EXPECT_GT(n, 1000);
    // On the grid lines of the bucketing and on the box's own edges' xy.
    EXPECT_TRUE(inside.contains(Eigen::Vector3d(0.0, 0.0, 0.019)));
    EXPECT_FALSE(inside.contains(Eigen::Vector3d(0.0, 0.0, 0.021)));
    EXPECT_FALSE(inside.contains(Eigen::Vector3d(0.0, 0.0, -0.021)));
    EXPECT_FALSE(inside.contains(Eigen::Vector3d(1.0, 0.0, 0.0)));
}

TEST(PointInMesh, BlockWithHole)
{
    HoleCut h;
    h.name = "slot";
    h.section = Section2D::circle(0.00515, 32);
    h.depth = 0.1;
    const TriangleMesh block = makeBlockWithHoles({0.04, 0.04, 0.11}, {h});
    PointInMesh inside(block);
    EXPECT_FALSE(inside.contains(Eigen::Vector3d(0, 0, 0.0)));      // in the slot
    EXPECT_FALSE(inside.contains(Eigen::Vector3d(0.003, 0, 0.05)));  // in the slot
    EXPECT_TRUE(inside.contains(Eigen::Vector3d(0, 0, -0.05)));      // under the slot's floor
    EXPECT_TRUE(inside.contains(Eigen::Vector3d(0.012, 0, 0.0)));    // in the wall
    EXPECT_TRUE(inside.contains(Eigen::Vector3d(-0.019, 0.019, 0.054)));
    EXPECT_FALSE(inside.contains(Eigen::Vector3d(0.012, 0, 0.056)));  // above
}

TEST(ValidityChecker, SE3CountsChecks)
{
    const Environment &e = sorter();
    auto space = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds bounds(3);
    for (int a = 0; a < 3; ++a)
    {
        bounds.setLow(a, e.scene().workspace.min()[a]);
        bounds.setHigh(a, e.scene().workspace.max()[a]);
    }
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto checker = std::make_shared<SceneValidityChecker>(si, e.collisionWorld("O4"));
    si->setStateValidityChecker(checker);
    si->setStateValidityCheckingResolution(0.001);
    si->setup();

    ob::ScopedState<ob::SE3StateSpace> start(space), in(space), off(space), outside(space);
    poseToState(e.scene().body("O4")->pose, start.get());
    const Eigen::Isometry3d insertedPose = inserted(e, "O4", "P3");
    poseToState(insertedPose, in.get());
    Eigen::Isometry3d o = insertedPose;
    o.translation().x() += 0.001;
    poseToState(o, off.get());
    Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
    far.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);  // above the workspace
    poseToState(far, outside.get());

    EXPECT_TRUE(stateToPose(in.get()).isApprox(insertedPose, 1e-9));
    EXPECT_EQ(checker->checks(), 0u);
    EXPECT_TRUE(si->isValid(start.get()));
    EXPECT_TRUE(si->isValid(in.get()));
    EXPECT_FALSE(si->isValid(off.get()));
    EXPECT_FALSE(si->isValid(outside.get()));
    EXPECT_EQ(checker->checks(), 4u);
    EXPECT_GT(checker->clearance(start.get()), 0.01);
    EXPECT_EQ(checker->clearance(off.get()), 0.0);
    checker->resetChecks();
    EXPECT_EQ(checker->checks(), 0u);

    // A motion from the start to a point above the hole is checked in several states.
    ob::ScopedState<ob::SE3StateSpace> above(space);
    Eigen::Isometry3d a = insertedPose;
    a.translation().z() += 0.1;
    poseToState(a, above.get());
    EXPECT_TRUE(si->checkMotion(start.get(), above.get()));
    EXPECT_GT(checker->checks(), 10u);
    EXPECT_FALSE(si->checkMotion(above.get(), off.get()));
}

TEST(MotionResolution, LongestValidSegmentBelowMotionResolution)
{
    for (const Environment *e : {&pen(), &sorter()})
    {
        const double res = e->motionResolution();
        ASSERT_TRUE(e->minClearance());
        EXPECT_NEAR(res, *e->minClearance() / 2, 1e-12);
        EXPECT_GT(res, 0.0);
        for (const auto &b : e->scene().bodies)
        {
            SCOPED_TRACE(b.name);
            const double seg = e->longestValidSegment(b.name);
            EXPECT_GT(seg, 0.0);
            EXPECT_LE(seg, res);
            EXPECT_NEAR(seg, res / std::max(1.0, 2.0 * b.mesh.radius()), 1e-15);
        }
    }
    // Pen: 0.15 mm radial clearance.
    EXPECT_NEAR(*pen().minClearance(), 0.00015 * std::cos(M_PI / 32), 2e-6);
}
