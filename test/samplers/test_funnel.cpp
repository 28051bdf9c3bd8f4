// Properties of the orientation funnel: the angle bound at each distance, the profile, the spread
// outside the radius, the approach-line bias and the allocator's seeding.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_semantic/samplers/FunnelValidStateSampler.h"
#include "ompl_semantic/samplers/OrientationFunnelSampler.h"

namespace ob = ompl::base;
namespace ss = ompl_semantic::samplers;

namespace
{
    constexpr double pi = 3.14159265358979323846;

    std::shared_ptr<ob::SE3StateSpace> unitSpace()
    {
        auto space = std::make_shared<ob::SE3StateSpace>();
        ob::RealVectorBounds b(3);
        b.setLow(-1.0);
        b.setHigh(1.0);
        space->setBounds(b);
        return space;
    }

    ss::FunnelSpec spec(ss::FunnelSpec::Profile profile, bool secondary)
    {
        ss::FunnelSpec f;
        f.goalPosition = Eigen::Vector3d(0.1, -0.2, 0.0);
        f.orientation.primary = {Eigen::Vector3d::UnitX(), Eigen::Vector3d(0, 0, -1)};
        if (secondary)
        {
            f.orientation.secondary = ss::AxisConstraint{Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY()};
            f.orientation.symmetryOrder = 3;
        }
        f.radius = 0.6;
        f.angleAtRadius = pi / 2;
        f.angleAtGoal = 0.02;
        f.profile = profile;
        f.uniformProbability = 0.0;
        f.approachAxis = Eigen::Vector3d(0, 0, -1);
        f.approachLength = 0.5;
        f.axisProbability = 0.3;
        return f;
    }

    struct Case
    {
        const char *name;
        ss::FunnelSpec::Profile profile;
        bool secondary;
    };

    class FunnelBound : public ::testing::TestWithParam<Case>
    {
    };
}

TEST_P(FunnelBound, AngleBoundHoldsAtEveryDistanceInsideTheRadius)
{
    // For samples at distance d < R from the goal, every constraint's angle must not exceed halfAngle(d).
    const Case c = GetParam();
    auto space = unitSpace();
    const ss::FunnelSpec f = spec(c.profile, c.secondary);
    ss::OrientationFunnelSampler sampler(space.get(), f);
    sampler.setLocalSeed(7);
    ob::ScopedState<ob::SE3StateSpace> state(space);
    int inside = 0, outside = 0;
    double outsideDot = 0.0;
    for (int i = 0; i < 20000; ++i)
    {
        sampler.sampleUniform(state.get());
        const Eigen::Vector3d p = ss::se3Position(state.get());
        const Eigen::Quaterniond q = ss::se3Rotation(state.get());
        const double d = (p - f.goalPosition).norm();
        ASSERT_NE(sampler.lastDrawKind(), ss::DrawKind::Uniform);
        if (d < f.radius)
        {
            ++inside;
            ASSERT_EQ(sampler.lastDrawKind(), ss::DrawKind::Funnel);
            ASSERT_LE(f.orientation.angularError(q), f.halfAngle(d) + 1e-9) << "sample " << i << " at d = " << d;
            ASSERT_LE(f.orientation.primaryError(q), f.halfAngle(d) + 1e-9);
        }
        else
        {
            ++outside;
            outsideDot += std::abs((q * f.orientation.primary.bodyAxis).dot(f.orientation.primary.worldTarget));
        }
    }
    EXPECT_GT(inside, 2000);
    ASSERT_GT(outside, 2000);
    // Uniform orientation: |cos| of the axis with any fixed direction is U[0, 1].
    EXPECT_NEAR(outsideDot / outside, 0.5, 0.02);
    EXPECT_EQ(sampler.counters().samples, 20000u);
    EXPECT_EQ(sampler.counters().funnel, static_cast<std::uint64_t>(inside));
    EXPECT_NEAR(sampler.counters().axis / 20000.0, 0.3, 0.02);
}

TEST_P(FunnelBound, BoundIsTightNearTheGoal)
{
    // Samples in a thin shell around a distance use most of the cone, not a fraction of it.
    const Case c = GetParam();
    auto space = unitSpace();
    ss::FunnelSpec f = spec(c.profile, c.secondary);
    f.approachLength = 0.0;
    ss::OrientationFunnelSampler sampler(space.get(), f);
    sampler.setLocalSeed(11);
    ob::ScopedState<ob::SE3StateSpace> near(space), state(space);
    near->setXYZ(f.goalPosition.x(), f.goalPosition.y(), f.goalPosition.z());
    near->rotation().setIdentity();
    double maxRatio = 0.0;
    for (int i = 0; i < 2000; ++i)
    {
        sampler.sampleUniformNear(state.get(), near.get(), 0.05);
        const double d = (ss::se3Position(state.get()) - f.goalPosition).norm();
        ASSERT_LT(d, 0.05 + 1e-12);
        const double ratio = f.orientation.angularError(ss::se3Rotation(state.get())) / f.halfAngle(d);
        ASSERT_LE(ratio, 1.0 + 1e-9);
        maxRatio = std::max(maxRatio, ratio);
    }
    EXPECT_GT(maxRatio, 0.8);
}

INSTANTIATE_TEST_SUITE_P(Profiles, FunnelBound,
                         ::testing::Values(Case{"linear_free_roll", ss::FunnelSpec::Profile::Linear, false},
                                           Case{"linear_triangle", ss::FunnelSpec::Profile::Linear, true},
                                           Case{"quadratic_triangle", ss::FunnelSpec::Profile::Quadratic, true},
                                           Case{"exponential_free_roll", ss::FunnelSpec::Profile::Exponential, false}),
                         [](const ::testing::TestParamInfo<Case> &p) { return std::string(p.param.name); });

TEST(FunnelSpec, ProfilesAreMonotoneAndHitTheirEndpoints)
{
    for (auto profile : {ss::FunnelSpec::Profile::Linear, ss::FunnelSpec::Profile::Quadratic,
                         ss::FunnelSpec::Profile::Exponential})
    {
        const ss::FunnelSpec f = spec(profile, false);
        EXPECT_NEAR(f.halfAngle(0.0), f.angleAtGoal, 1e-12);
        EXPECT_NEAR(f.halfAngle(f.radius * (1.0 - 1e-12)), f.angleAtRadius, 1e-9);
        EXPECT_DOUBLE_EQ(f.halfAngle(f.radius), pi);
        EXPECT_DOUBLE_EQ(f.halfAngle(10.0), pi);
        double last = f.halfAngle(0.0);
        for (int i = 1; i <= 1000; ++i)
        {
            const double a = f.halfAngle(f.radius * 1.2 * i / 1000.0);
            EXPECT_GE(a, last);
            last = a;
        }
    }
}

TEST(FunnelSpec, InvalidFieldsAreRejectedWithTheirName)
{
    auto space = unitSpace();
    ss::FunnelSpec f = spec(ss::FunnelSpec::Profile::Linear, false);
    f.radius = -1.0;
    EXPECT_THROW(ss::OrientationFunnelSampler(space.get(), f), std::invalid_argument);
    try
    {
        ss::OrientationFunnelSampler::allocator(f);
        FAIL();
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("radius"), std::string::npos) << e.what();
    }
    f = spec(ss::FunnelSpec::Profile::Exponential, false);
    f.angleAtGoal = 0.0;
    EXPECT_THROW(f.validate(), std::invalid_argument);
    // Not an SE(3) space.
    auto so3 = std::make_shared<ob::SO3StateSpace>();
    EXPECT_THROW(ss::OrientationFunnelSampler(so3.get(), spec(ss::FunnelSpec::Profile::Linear, false)),
                 std::invalid_argument);
}

TEST(OrientationFunnelSampler, ApproachLineSamplesHugTheAxisNearTheGoal)
{
    auto space = unitSpace();
    ss::FunnelSpec f = spec(ss::FunnelSpec::Profile::Linear, false);
    f.axisProbability = 1.0;
    f.axisRadialSlope = 0.05;
    f.axisRadialFloor = 1e-3;
    ss::OrientationFunnelSampler sampler(space.get(), f);
    sampler.setLocalSeed(3);
    ob::ScopedState<ob::SE3StateSpace> state(space);
    for (int i = 0; i < 5000; ++i)
    {
        sampler.sampleUniform(state.get());
        const Eigen::Vector3d rel = ss::se3Position(state.get()) - f.goalPosition;
        const double s = -rel.dot(f.approachAxis);  // distance along the line, from the goal outward
        const double radial = (rel + s * f.approachAxis).norm();
        ASSERT_GE(s, -1e-12);
        ASSERT_LE(s, f.approachLength + 1e-12);
        // 6 sigma of a 2-D Gaussian: never reached in 5000 draws.
        ASSERT_LE(radial, 6.0 * std::max(f.axisRadialFloor, f.axisRadialSlope * s)) << i;
    }
    EXPECT_EQ(sampler.counters().axis, 5000u);
}

TEST(OrientationFunnelSampler, UniformFallbackIsCountedAndFlagged)
{
    auto space = unitSpace();
    ss::FunnelSpec f = spec(ss::FunnelSpec::Profile::Linear, true);
    f.uniformProbability = 0.2;
    ss::OrientationFunnelSampler sampler(space.get(), f);
    sampler.setLocalSeed(5);
    ob::ScopedState<ob::SE3StateSpace> state(space);
    std::uint64_t flagged = 0;
    for (int i = 0; i < 10000; ++i)
    {
        sampler.sampleUniform(state.get());
        if (sampler.lastDrawKind() == ss::DrawKind::Uniform)
            ++flagged;
        else
        {
            const double d = (ss::se3Position(state.get()) - f.goalPosition).norm();
            if (d < f.radius)
            {
                ASSERT_LE(f.orientation.angularError(ss::se3Rotation(state.get())), f.halfAngle(d) + 1e-9);
            }
        }
    }
    EXPECT_EQ(flagged, sampler.counters().uniform);
    EXPECT_NEAR(flagged / 10000.0, 0.2, 0.02);
}

TEST(OrientationFunnelSampler, SeededAllocatorGivesDistinctReproducibleSamplers)
{
    auto space = unitSpace();
    const ss::FunnelSpec f = spec(ss::FunnelSpec::Profile::Linear, true);
    auto draw = [&](const ob::StateSamplerPtr &s) {
        ob::ScopedState<ob::SE3StateSpace> st(space);
        s->sampleUniform(st.get());
        return ss::se3Position(st.get());
    };
    auto a = ss::OrientationFunnelSampler::allocator(f, 42u);
    auto b = ss::OrientationFunnelSampler::allocator(f, 42u);
    const auto a0 = a(space.get()), a1 = a(space.get());
    const auto b0 = b(space.get()), b1 = b(space.get());
    EXPECT_EQ(std::dynamic_pointer_cast<ss::OrientationFunnelSampler>(a0)->getLocalSeed(), 42u);
    EXPECT_EQ(std::dynamic_pointer_cast<ss::OrientationFunnelSampler>(a1)->getLocalSeed(), 43u);
    const Eigen::Vector3d pa0 = draw(a0), pa1 = draw(a1), pb0 = draw(b0), pb1 = draw(b1);
    EXPECT_EQ(pa0, pb0);
    EXPECT_EQ(pa1, pb1);
    EXPECT_NE(pa0, pa1);
    // Installed through the space, as a planner would get it.
    space->setStateSamplerAllocator(ss::OrientationFunnelSampler::allocator(f, 42u));
    EXPECT_EQ(draw(space->allocStateSampler()), pa0);
    EXPECT_NE(std::dynamic_pointer_cast<ss::OrientationFunnelSampler>(space->allocStateSampler()), nullptr);
}
