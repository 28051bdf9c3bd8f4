// Symmetry of GoalOrientationSpec: target sets and angularError for the shapes of the shape sorter.
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "ompl_semantic/samplers/GoalOrientationSpec.h"

namespace ss = ompl_semantic::samplers;

namespace
{
    constexpr double pi = 3.14159265358979323846;

    // A prism whose symmetry axis is body x, inserted tip-first into a hole opening along world +y,
    // its body z (a symmetric face normal) aligned with world x.
    ss::GoalOrientationSpec prism(unsigned order)
    {
        ss::GoalOrientationSpec o;
        o.primary = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitY()};
        o.secondary = ss::AxisConstraint{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX()};
        o.symmetryOrder = order;
        return o;
    }

    struct Shape
    {
        const char *name;
        unsigned order;
        std::size_t expectedTargets;
    };

    class Symmetry : public ::testing::TestWithParam<Shape>
    {
    };
}

TEST_P(Symmetry, TargetSetHasOneRotationPerSymmetricRoll)
{
    const Shape shape = GetParam();
    const ss::GoalOrientationSpec spec = prism(shape.order);
    const auto targets = spec.targetRotations();
    ASSERT_EQ(targets.size(), shape.expectedTargets) << shape.name;
    for (std::size_t i = 0; i < targets.size(); ++i)
    {
        const Eigen::Quaterniond &q = targets[i];
        EXPECT_NEAR(q.norm(), 1.0, 1e-12);
        // Primary exactly; the secondary up to the symmetric roll (for a constrained roll).
        EXPECT_LT(ss::angleBetween(q * spec.primary.bodyAxis, spec.primary.worldTarget), 1e-9) << shape.name << " " << i;
        EXPECT_LT(spec.angularError(q), 1e-9) << shape.name << " " << i;
        for (std::size_t j = 0; j < i; ++j)
            EXPECT_GT(q.angularDistance(targets[j]), 1e-3) << shape.name << ": targets " << i << " and " << j
                                                           << " coincide";
    }
    if (shape.order >= 1)
    {
        // Target k undone by its roll 2 pi k / n satisfies the secondary constraint literally.
        for (std::size_t k = 0; k < targets.size(); ++k)
        {
            const Eigen::Quaterniond unrolled =
                targets[k] * Eigen::AngleAxisd(-2.0 * pi * k / shape.order, spec.primary.bodyAxis);
            EXPECT_LT(ss::angleBetween(unrolled * spec.secondary->bodyAxis, spec.secondary->worldTarget), 1e-9);
        }
    }
}

TEST_P(Symmetry, AngularErrorIsInvariantUnderTheSymmetricRoll)
{
    const Shape shape = GetParam();
    const ss::GoalOrientationSpec spec = prism(shape.order);
    const Eigen::Vector3d axis = spec.primary.bodyAxis;
    const unsigned n = shape.order == 0 ? 7 : shape.order;  // order 0: any roll, try a few
    const Eigen::Quaterniond perturbed =
        Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 2, 3).normalized()) * spec.targetRotations()[0];
    const double e = spec.angularError(perturbed);
    EXPECT_GT(e, 0.0);
    for (unsigned k = 1; k < n; ++k)
    {
        const Eigen::Quaterniond rolled = perturbed * Eigen::AngleAxisd(2.0 * pi * k / n, axis);
        EXPECT_NEAR(spec.angularError(rolled), e, 1e-9) << shape.name << " roll " << k;
    }
    // A roll that is not a symmetry changes the error (for a constrained roll).
    if (shape.order >= 2)
    {
        const Eigen::Quaterniond off = spec.targetRotations()[0] * Eigen::AngleAxisd(pi / n, axis);
        EXPECT_NEAR(spec.angularError(off), pi / n, 1e-9) << shape.name;
    }
}

INSTANTIATE_TEST_SUITE_P(Shapes, Symmetry,
                         ::testing::Values(Shape{"cylinder", 0, 1}, Shape{"cuboid_square", 4, 4},
                                           Shape{"triangular_prism", 3, 3}, Shape{"pentagonal_prism", 5, 5},
                                           Shape{"asymmetric", 1, 1}),
                         [](const ::testing::TestParamInfo<Shape> &p) { return std::string(p.param.name); });

TEST(GoalOrientationSpec, WithoutSecondaryTheRollIsFree)
{
    ss::GoalOrientationSpec spec;
    spec.primary = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 1, 0).normalized()};
    spec.symmetryOrder = 4;
    const auto targets = spec.targetRotations();
    ASSERT_EQ(targets.size(), 1u);
    EXPECT_LT(spec.angularError(targets[0]), 1e-12);
    for (double roll : {0.3, 1.0, 2.5})
        EXPECT_LT(spec.angularError(targets[0] * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ())), 1e-9);
    EXPECT_NEAR(spec.angularError(Eigen::AngleAxisd(0.25, spec.primary.worldTarget.unitOrthogonal()) * targets[0]),
                0.25, 1e-9);
}

TEST(GoalOrientationSpec, AntiparallelPrimaryHasATarget)
{
    ss::GoalOrientationSpec spec;
    spec.primary = {Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
    const auto targets = spec.targetRotations();
    ASSERT_EQ(targets.size(), 1u);
    EXPECT_LT(spec.angularError(targets[0]), 1e-9);
}

TEST(GoalOrientationSpec, ParallelSecondaryIsRejectedWithTheValue)
{
    ss::GoalOrientationSpec spec;
    spec.primary = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};
    spec.secondary = ss::AxisConstraint{Eigen::Vector3d(0, 0, 2), Eigen::Vector3d::UnitX()};
    spec.symmetryOrder = 4;
    try
    {
        spec.targetRotations();
        FAIL() << "expected std::invalid_argument";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("secondary.bodyAxis (0, 0, 2)"), std::string::npos) << e.what();
    }
}
