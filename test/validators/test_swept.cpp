// The swept-volume motion validator (ompl_semantic/validators/SweptMotionValidator.h) on constructed cases
// whose answer is known in closed form, and on the shipped pen.
#include <cmath>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

#include "ValidatorTestUtil.h"
#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/query/QueryConstructor.h"

using namespace ompl_semantic;
using namespace ompl_semantic_test;
namespace ob = ompl::base;

namespace
{
    const Eigen::AlignedBox3d kWorkspace(Eigen::Vector3d(-0.2, -0.2, -0.2), Eigen::Vector3d(0.2, 0.2, 0.2));

    void setPose(const ob::SpaceInformationPtr &si, ob::State *s, const Eigen::Isometry3d &pose)
    {
        (void)si;
        poseToState(pose, s);
    }
}  // namespace

TEST(SweptMotionValidator, TranslationTowardAWallStopsJustBeforeContact)
{
    // A 10 mm cube moving along +x toward a 20 mm cube: contact when the centres are 15 mm apart.
    const Scene s = scene({body("wall", makeBox({0.02, 0.02, 0.02}), at({0.05, 0, 0}), false)},
                          body("peg", makeBox({0.01, 0.01, 0.01}), at({0, 0, 0}), true), kWorkspace);
    const double res = 1e-4;
    auto v = validators(s, "peg", res, res);
    ob::ScopedState<> a(v.si), b(v.si), free(v.si);
    setPose(v.si, a.get(), at({0, 0, 0}));
    setPose(v.si, b.get(), at({0.05, 0, 0}));
    setPose(v.si, free.get(), at({0.0349, 0, 0}));
    EXPECT_TRUE(v.swept->checkMotion(a.get(), free.get()));
    EXPECT_FALSE(v.swept->checkMotion(a.get(), b.get()));
    EXPECT_EQ(v.swept->translations(), 2u);

    ob::ScopedState<> last(v.si);
    std::pair<ob::State *, double> lv(last.get(), -1.0);
    EXPECT_FALSE(v.swept->checkMotion(a.get(), b.get(), lv));
    const double contact = 0.035 / 0.05;
    EXPECT_LE(lv.second, contact);
    EXPECT_GE(lv.second, contact - 1.01 * res / 0.05);
    EXPECT_TRUE(v.si->isValid(last.get()));
    EXPECT_NEAR(stateToPose(last.get()).translation().x(), 0.05 * lv.second, 1e-12);

    // The discrete validator at the same resolution gives the same answer, the last valid state within a step.
    std::pair<ob::State *, double> ld(nullptr, -1.0);
    EXPECT_FALSE(v.discrete->checkMotion(a.get(), b.get(), ld));
    EXPECT_NEAR(ld.second, lv.second, 2.0 * res / 0.05);
}

TEST(SweptMotionValidator, CatchesAGrazeThinnerThanTheResolution)
{
    // A 10 mm cube moving diagonally past the vertical edge of a fixed cube, clipping it by 5 um: the overlap
    // lasts 10 um of the 141 mm motion, far less than the 0.5 mm resolution.
    const double graze = 5e-6, res = 5e-4;
    const Scene s = scene({body("post", makeBox({0.02, 0.02, 0.02}), at({0, 0, 0}), false)},
                          body("peg", makeBox({0.01, 0.01, 0.01}), at({-0.1, 0, 0}), true), kWorkspace);
    auto v = validators(s, "peg", res, res);
    // Minkowski square of half-size 15 mm around the post: the peg's centre passes its corner (15, 15) at
    // distance -graze along the line x - y = c.
    const double c = 2 * 0.015 - std::sqrt(2.0) * graze;  // the line x + y = c passes inside the corner (15, 15)
    ob::ScopedState<> a(v.si), b(v.si);
    setPose(v.si, a.get(), at({c / 2 - 0.05, c / 2 + 0.05, 0}));
    setPose(v.si, b.get(), at({c / 2 + 0.05, c / 2 - 0.05, 0}));
    ASSERT_TRUE(v.si->isValid(a.get()));
    ASSERT_TRUE(v.si->isValid(b.get()));
    // A fine discrete sweep finds the overlap, and it is shorter than the resolution.
    int inside = 0;
    const int n = 100000;
    ob::ScopedState<> s1(v.si);
    for (int k = 0; k <= n; ++k)
    {
        v.si->getStateSpace()->interpolate(a.get(), b.get(), double(k) / n, s1.get());
        inside += v.si->isValid(s1.get()) ? 0 : 1;
    }
    EXPECT_GT(inside, 0);
    EXPECT_LT(inside * std::sqrt(2.0) * 0.1 / n, res);
    EXPECT_FALSE(v.swept->checkMotion(a.get(), b.get()));
    // Moved 10 um outward, the motion is free and the swept test says so.
    setPose(v.si, a.get(), at({c / 2 - 0.05 + 1e-5, c / 2 + 0.05 + 1e-5, 0}));
    setPose(v.si, b.get(), at({c / 2 + 0.05 + 1e-5, c / 2 - 0.05 + 1e-5, 0}));
    EXPECT_TRUE(v.swept->checkMotion(a.get(), b.get()));
}

TEST(SweptMotionValidator, ObstacleSwallowedByTheSweepAndSweepInsideMaterialAreRejected)
{
    // A 2 mm grain lies on the path of a 20 mm cube: at neither end pose does the cube touch it.
    const Scene s = scene({body("grain", makeBox({0.002, 0.002, 0.002}), at({0.05, 0, 0}), false),
                           body("slab", makeBox({0.1, 0.1, 0.02}), at({0, 0, -0.1}), false)},
                          body("peg", makeBox({0.02, 0.02, 0.02}), at({0, 0, 0}), true), kWorkspace);
    auto v = validators(s, "peg", 1e-4, 1e-4);
    ob::ScopedState<> a(v.si), b(v.si);
    setPose(v.si, a.get(), at({0, 0, 0}));
    setPose(v.si, b.get(), at({0.1, 0, 0}));
    ASSERT_TRUE(v.si->isValid(a.get()));
    ASSERT_TRUE(v.si->isValid(b.get()));
    EXPECT_FALSE(v.swept->sweepFree(stateToPose(a.get()), Eigen::Vector3d(0.1, 0, 0)));
    EXPECT_FALSE(v.swept->checkMotion(a.get(), b.get()));
    EXPECT_FALSE(v.discrete->checkMotion(a.get(), b.get()));

    // A 2 mm cube moving inside the slab's material: no surface is touched, so the sweep alone looks free; the
    // end poses' containment test rejects the motion.
    const Scene t = scene({body("slab", makeBox({0.1, 0.1, 0.02}), at({0, 0, -0.1}), false)},
                          body("peg", makeBox({0.002, 0.002, 0.002}), at({0, 0, 0}), true), kWorkspace);
    auto w = validators(t, "peg", 1e-4, 1e-4);
    ob::ScopedState<> c(w.si), d(w.si);
    setPose(w.si, c.get(), at({-0.02, 0, -0.1}));
    setPose(w.si, d.get(), at({0.02, 0, -0.1}));
    EXPECT_TRUE(w.swept->sweepFree(stateToPose(c.get()), Eigen::Vector3d(0.04, 0, 0)));
    EXPECT_FALSE(w.swept->checkMotion(c.get(), d.get()));
    std::pair<ob::State *, double> lv(nullptr, -1.0);
    EXPECT_FALSE(w.swept->checkMotion(c.get(), d.get(), lv));
    EXPECT_EQ(lv.second, 0.0);
}

TEST(SweptMotionValidator, NonConvexBodyUsesItsPiecesNotItsHull)
{
    // A cup (a block with a blind hole, opening downward) lowered over a post that fits in its cavity: the
    // cup's hull would hit the post, the cup itself does not.
    HoleCut h;
    h.name = "cavity";
    h.section = Section2D::rectangle(0.02, 0.02);
    h.depth = 0.03;
    Eigen::Isometry3d down = Eigen::Isometry3d::Identity();
    down.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const TriangleMesh cup = makeBlockWithHoles({0.04, 0.04, 0.04}, {h}).transformed(down);
    for (double postWidth : {0.016, 0.024})
    {
        SCOPED_TRACE(postWidth);
        const Scene s = scene({body("post", makeBox({postWidth, postWidth, 0.04}), at({0, 0, -0.05}), false)},
                              body("peg", cup, at({0, 0, 0.05}), true), kWorkspace);
        auto v = validators(s, "peg", 1e-4, 1e-4);
        EXPECT_EQ(v.swept->pieces().kind, ConvexPieces::Kind::SurfaceTriangles);
        ob::ScopedState<> a(v.si), b(v.si);
        setPose(v.si, a.get(), at({0, 0, 0.05}));
        // The cup's rim (z = -0.02 in its frame) comes down to z = -0.055, 15 mm above the post's foot; the
        // cavity's floor (z = 0.01) stays 5 mm above the post's top (z = -0.03).
        setPose(v.si, b.get(), at({0, 0, -0.035}));
        const bool fits = postWidth < 0.02;
        ASSERT_EQ(v.si->isValid(b.get()), fits);
        EXPECT_EQ(v.swept->checkMotion(a.get(), b.get()), fits);
        EXPECT_EQ(v.discrete->checkMotion(a.get(), b.get()), fits);
        // Sideways from there, the cup's wall meets the post.
        EXPECT_FALSE(v.swept->sweepFree(stateToPose(b.get()), Eigen::Vector3d(0.05, 0, 0)));
    }
}

TEST(SweptMotionValidator, RotationsGoToConservativeAdvancement)
{
    const Scene s = scene({body("wall", makeBox({0.02, 0.02, 0.02}), at({0.05, 0, 0}), false)},
                          body("peg", makeBox({0.01, 0.01, 0.01}), at({0, 0, 0}), true), kWorkspace);
    auto v = validators(s, "peg", 1e-4, 1e-4);
    ob::ScopedState<> a(v.si), b(v.si), c(v.si);
    Eigen::Isometry3d turned = at({0.03, 0, 0});
    turned.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    setPose(v.si, a.get(), at({0, 0, 0}));
    setPose(v.si, b.get(), turned);
    turned.translation().x() = 0.05;
    setPose(v.si, c.get(), turned);
    EXPECT_FALSE(v.swept->isTranslation(stateToPose(a.get()), stateToPose(b.get())));
    EXPECT_TRUE(v.swept->checkMotion(a.get(), b.get()));
    EXPECT_FALSE(v.swept->checkMotion(a.get(), c.get()));
    EXPECT_EQ(v.swept->translations(), 0u);
    EXPECT_EQ(v.swept->sweptTests(), 0u);
}

TEST(SweptMotionValidator, PenInsertionIsOneTestAndAgreesWithTheDiscreteValidator)
{
    const auto env = Environment::load(std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/scenes/pen_penbox/scene.yaml");
    auto si = makeSpaceInformation(*env, "pen1");
    auto swept = std::dynamic_pointer_cast<SweptMotionValidator>(si->getMotionValidator());
    ASSERT_TRUE(swept);
    EXPECT_EQ(swept->pieces().kind, ConvexPieces::Kind::Convex);
    const RigidBody &pen = *env->scene().body("pen1");
    const Place &slot = *env->scene().place("P2");
    const double roll = env->clearance("pen1", "P2")->roll;
    ob::ScopedState<> above(si), inside(si), off(si);
    poseToState(env->insertedPose(pen, slot, -0.002, roll), above.get());
    poseToState(env->insertedPose(pen, slot, 0.099, roll), inside.get());
    Eigen::Isometry3d o = env->insertedPose(pen, slot, 0.099, roll);
    o.translation() += 0.0003 * slot.symmetricVector();
    poseToState(o, off.get());
    EXPECT_TRUE(si->checkMotion(above.get(), inside.get()));
    EXPECT_EQ(swept->sweptTests(), 1u);
    EXPECT_FALSE(si->checkMotion(above.get(), off.get()));
    ClearanceMotionValidator discrete(si, env->collisionWorld("pen1"), env->motionResolution());
    EXPECT_TRUE(discrete.checkMotion(above.get(), inside.get()));
    std::pair<ob::State *, double> ls(nullptr, 0), ld(nullptr, 0);
    EXPECT_FALSE(discrete.checkMotion(above.get(), off.get(), ld));
    EXPECT_FALSE(swept->checkMotion(above.get(), off.get(), ls));
    EXPECT_NEAR(ls.second, ld.second, 3.0 * env->motionResolution() / 0.101);

    // The independent re-validation judges the same path with the discrete validator only.
    ompl::geometric::PathGeometric path(si, above.get(), inside.get());
    EXPECT_TRUE(revalidatePath(*env, "pen1", path, env->motionResolution() / 10.0).valid);
    ompl::geometric::PathGeometric bad(si, above.get(), off.get());
    const PathRevalidation r = revalidatePath(*env, "pen1", bad, env->motionResolution() / 10.0);
    EXPECT_FALSE(r.valid);
    EXPECT_NE(r.problem.find("state 1"), std::string::npos) << r.problem;
}
