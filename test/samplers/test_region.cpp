// RegionSampler: positions in the places' cells, places by weight and cells by volume, the fallback,
// and the funnel's bound on the orientation.
#include <memory>

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_semantic/samplers/OrientationFunnelSampler.h"
#include "ompl_semantic/samplers/RegionSampler.h"

namespace ob = ompl::base;
namespace ss = ompl_semantic::samplers;

namespace
{
    std::shared_ptr<ob::SE3StateSpace> space()
    {
        auto s = std::make_shared<ob::SE3StateSpace>();
        ob::RealVectorBounds b(3);
        b.setLow(-2.0);
        b.setHigh(2.0);
        s->setBounds(b);
        return s;
    }

    bool inBox(const ss::Box &b, const Eigen::Vector3d &p)
    {
        return (p.array() >= b.min.array()).all() && (p.array() <= b.max.array()).all();
    }

    ss::RegionSpec twoPlaces()
    {
        ss::RegionSpec r;
        // Place A: cells of volume 1 and 3; place B: one cell of volume 0.125, same weight as A.
        r.places.push_back({{ss::Box{{0, 0, 0}, {1, 1, 1}}, ss::Box{{-1.5, -1.5, -1.5}, {1.5, -0.5, -0.5}}}, 1.0});
        r.places.push_back({{ss::Box{{-1, 1, 1}, {-0.5, 1.5, 1.5}}}, 1.0});
        return r;
    }
}

TEST(RegionSampler, PlacesByWeightCellsByVolume)
{
    auto s = space();
    ss::RegionSpec r = twoPlaces();
    r.fallbackProbability = 0.1;
    ss::RegionSampler sampler(s.get(), r);
    sampler.setLocalSeed(17);
    ob::ScopedState<ob::SE3StateSpace> state(s);
    const int n = 20000;
    int counts[3] = {0, 0, 0}, fallback = 0;
    for (int i = 0; i < n; ++i)
    {
        sampler.sampleUniform(state.get());
        const Eigen::Vector3d p = ss::se3Position(state.get());
        if (sampler.lastWasFallback())
        {
            ++fallback;
            continue;
        }
        const bool a0 = inBox(r.places[0].cells[0], p), a1 = inBox(r.places[0].cells[1], p),
                   b0 = inBox(r.places[1].cells[0], p);
        ASSERT_TRUE(a0 || a1 || b0) << p.transpose();
        counts[a0 ? 0 : a1 ? 1 : 2]++;
    }
    const double drawn = n - fallback;
    EXPECT_NEAR(fallback / double(n), 0.1, 0.01);
    EXPECT_NEAR(counts[0] / drawn, 0.125, 0.015);
    EXPECT_NEAR(counts[1] / drawn, 0.375, 0.015);
    EXPECT_NEAR(counts[2] / drawn, 0.5, 0.015);
    EXPECT_EQ(sampler.fallbackDraws(), static_cast<std::uint64_t>(fallback));
    EXPECT_EQ(sampler.regionDraws() + sampler.fallbackDraws(), sampler.samples());
}

TEST(RegionSampler, FunnelBoundsTheOrientationInsideTheRadius)
{
    auto s = space();
    ss::RegionSpec r = twoPlaces();
    ss::FunnelSpec f;
    f.goalPosition = Eigen::Vector3d(0.5, 0.5, 0.5);
    f.orientation.primary = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
    f.orientation.secondary = ss::AxisConstraint{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()};
    f.orientation.symmetryOrder = 5;
    f.radius = 0.6;
    r.orientation = f;
    ss::RegionSampler sampler(s.get(), r);
    sampler.setLocalSeed(3);
    ob::ScopedState<ob::SE3StateSpace> state(s);
    int inside = 0;
    for (int i = 0; i < 10000; ++i)
    {
        sampler.sampleUniform(state.get());
        const double d = (ss::se3Position(state.get()) - f.goalPosition).norm();
        if (d < f.radius)
        {
            ++inside;
            ASSERT_LE(f.orientation.angularError(ss::se3Rotation(state.get())), f.halfAngle(d) + 1e-9);
        }
    }
    EXPECT_GT(inside, 500);
}

TEST(RegionSampler, RejectsEmptyOrBadRegions)
{
    auto s = space();
    EXPECT_THROW(ss::RegionSampler(s.get(), ss::RegionSpec{}), std::invalid_argument);
    ss::RegionSpec flat;
    flat.places.push_back({{ss::Box{{0, 0, 0}, {1, 1, 0}}}, 1.0});
    EXPECT_THROW(ss::RegionSampler::allocator(flat), std::invalid_argument);
    ss::RegionSpec inverted;
    inverted.places.push_back({{ss::Box{{1, 0, 0}, {0, 1, 1}}}, 1.0});
    try
    {
        inverted.validate();
        FAIL();
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("place 0, cell 0"), std::string::npos) << e.what();
    }
}
