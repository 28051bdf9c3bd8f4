// One conformance suite run over every sampler of the library: samples are valid SE(3) states
// (unit quaternion) within the bounds; the same seed gives the same sequence; different seeds differ.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_semantic/samplers/FunnelValidStateSampler.h"
#include "ompl_semantic/samplers/KeyConfigurationSampler.h"
#include "ompl_semantic/samplers/OrientationFunnelSampler.h"
#include "ompl_semantic/samplers/RegionSampler.h"

namespace ob = ompl::base;
namespace ss = ompl_semantic::samplers;

namespace
{
    // Everything the samplers need: a bounded SE(3) space, and a SpaceInformation whose checker rejects
    // the half-space x < -0.5 (so valid-state samplers have something to reject).
    struct World
    {
        std::shared_ptr<ob::SE3StateSpace> space;
        ob::SpaceInformationPtr si;
        ss::FunnelSpec funnel;

        World()
        {
            space = std::make_shared<ob::SE3StateSpace>();
            ob::RealVectorBounds b(3);
            b.setLow(0, -1.0);
            b.setHigh(0, 1.0);
            b.setLow(1, -0.5);
            b.setHigh(1, 0.5);
            b.setLow(2, 0.0);
            b.setHigh(2, 2.0);
            space->setBounds(b);
            si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker([](const ob::State *s) { return ss::se3Position(s).x() >= -0.5; });
            si->setup();

            funnel.goalPosition = Eigen::Vector3d(0.9, 0.4, 0.1);  // near a corner: clamping matters
            funnel.orientation.primary = {Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
            funnel.orientation.secondary = ss::AxisConstraint{Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
            funnel.orientation.symmetryOrder = 4;
            funnel.radius = 0.5;
            funnel.approachAxis = -Eigen::Vector3d::UnitZ();
            funnel.approachLength = 0.5;
            funnel.axisRadialSlope = 0.5;  // wide: pushes samples against the bounds
        }
    };

    // A sampler under test, reduced to "draw the next state".
    using Draw = std::function<void(ob::State *)>;
    struct Case
    {
        std::string name;
        std::function<Draw(const World &, std::uint_fast32_t seed)> make;
    };

    ob::ScopedState<ob::SE3StateSpace> fixedNear(const World &w)
    {
        ob::ScopedState<ob::SE3StateSpace> near(w.space);
        near->setXYZ(0.95, -0.45, 1.9);
        near->rotation().setAxisAngle(0, 1, 0, 0.7);
        return near;
    }

    std::vector<Case> cases()
    {
        std::vector<Case> out;
        out.push_back({"FunnelUniform", [](const World &w, std::uint_fast32_t seed) -> Draw {
                           auto s = std::make_shared<ss::OrientationFunnelSampler>(w.space.get(), w.funnel);
                           s->setLocalSeed(seed);
                           return [s](ob::State *st) { s->sampleUniform(st); };
                       }});
        out.push_back({"FunnelUniformNear", [](const World &w, std::uint_fast32_t seed) -> Draw {
                           auto s = std::make_shared<ss::OrientationFunnelSampler>(w.space.get(), w.funnel);
                           s->setLocalSeed(seed);
                           auto near = std::make_shared<ob::ScopedState<ob::SE3StateSpace>>(fixedNear(w));
                           return [s, near](ob::State *st) { s->sampleUniformNear(st, near->get(), 0.3); };
                       }});
        out.push_back({"FunnelGaussian", [](const World &w, std::uint_fast32_t seed) -> Draw {
                           auto s = std::make_shared<ss::OrientationFunnelSampler>(w.space.get(), w.funnel);
                           s->setLocalSeed(seed);
                           auto mean = std::make_shared<ob::ScopedState<ob::SE3StateSpace>>(fixedNear(w));
                           return [s, mean](ob::State *st) { s->sampleGaussian(st, mean->get(), 0.3); };
                       }});
        out.push_back({"FunnelAllocator", [](const World &w, std::uint_fast32_t seed) -> Draw {
                           auto s = ss::OrientationFunnelSampler::allocator(w.funnel, seed)(w.space.get());
                           return [s](ob::State *st) { s->sampleUniform(st); };
                       }});
        out.push_back({"FunnelValid", [](const World &w, std::uint_fast32_t seed) -> Draw {
                           auto s = ss::FunnelValidStateSampler::allocator(w.funnel, seed, 50)(w.si.get());
                           auto si = w.si;
                           return [s, si](ob::State *st) {
                               ASSERT_TRUE(s->sample(st));
                               ASSERT_TRUE(si->isValid(st));
                           };
                       }});
        auto region = [](const World &w, bool withFunnel) {
            ss::RegionSpec r;
            r.places.push_back({{ss::Box{{-1.0, -0.5, 0.0}, {-0.2, 0.5, 0.4}}, ss::Box{{0.5, 0.0, 0.0}, {1.5, 0.6, 0.2}}},
                                1.0});  // the second cell sticks out of the bounds: clamped
            r.places.push_back({{ss::Box{{0.0, 0.0, 1.0}, {0.1, 0.1, 1.1}}}, 0.5});
            if (withFunnel)
                r.orientation = w.funnel;
            r.fallbackProbability = 0.1;
            return r;
        };
        out.push_back({"RegionUniformOrientation", [region](const World &w, std::uint_fast32_t seed) -> Draw {
                           auto s = ss::RegionSampler::allocator(region(w, false), seed)(w.space.get());
                           return [s](ob::State *st) { s->sampleUniform(st); };
                       }});
        out.push_back({"RegionFunnel", [region](const World &w, std::uint_fast32_t seed) -> Draw {
                           auto s = std::make_shared<ss::RegionSampler>(w.space.get(), region(w, true));
                           s->setLocalSeed(seed);
                           return [s](ob::State *st) { s->sampleUniform(st); };
                       }});
        out.push_back({"RegionUniformNear", [region](const World &w, std::uint_fast32_t seed) -> Draw {
                           auto s = std::make_shared<ss::RegionSampler>(w.space.get(), region(w, true));
                           s->setLocalSeed(seed);
                           auto near = std::make_shared<ob::ScopedState<ob::SE3StateSpace>>(fixedNear(w));
                           return [s, near](ob::State *st) {
                               s->sampleUniformNear(st, near->get(), 0.2);
                               s->sampleGaussian(st, near->get(), 0.2);
                           };
                       }});
        out.push_back({"KeyConfiguration", [](const World &w, std::uint_fast32_t seed) -> Draw {
                           ss::BorderSpec border{{0.0, 0.0, 1.0}, {0.0, 0.0, -1.0}, 0.3};
                           ss::KeySearchParams params;
                           params.jitterAngle = 1e-3;
                           auto s = std::make_shared<ss::KeyConfigurationSampler>(w.si, border, w.funnel.orientation,
                                                                                  params);
                           s->setLocalSeed(seed);
                           return [s](ob::State *st) { ASSERT_TRUE(s->sample(st, ob::plannerNonTerminatingCondition(), 10)); };
                       }});
        return out;
    }

    class SamplerConformance : public ::testing::TestWithParam<Case>
    {
    protected:
        std::vector<std::vector<double>> run(std::uint_fast32_t seed, int n)
        {
            Draw draw = GetParam().make(world_, seed);
            ob::ScopedState<ob::SE3StateSpace> state(world_.space);
            std::vector<std::vector<double>> out;
            for (int i = 0; i < n; ++i)
            {
                draw(state.get());
                out.push_back(state.reals());
            }
            return out;
        }
        World world_;
    };
}

TEST_P(SamplerConformance, SamplesAreUnitQuaternionsWithinBounds)
{
    Draw draw = GetParam().make(world_, 1);
    ob::ScopedState<ob::SE3StateSpace> state(world_.space);
    for (int i = 0; i < 2000; ++i)
    {
        draw(state.get());
        const auto &r = state->rotation();
        const double norm = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w);
        ASSERT_NEAR(norm, 1.0, 1e-9) << "sample " << i;
        ASSERT_TRUE(world_.space->satisfiesBounds(state.get())) << "sample " << i << ": " << state;
        for (double v : state.reals())
            ASSERT_TRUE(std::isfinite(v));
    }
}

TEST_P(SamplerConformance, SameSeedGivesTheSameSequence)
{
    EXPECT_EQ(run(123, 200), run(123, 200));
}

TEST_P(SamplerConformance, DifferentSeedsDiffer)
{
    EXPECT_NE(run(123, 50), run(124, 50));
}

INSTANTIATE_TEST_SUITE_P(AllSamplers, SamplerConformance, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case> &p) { return p.param.name; });
