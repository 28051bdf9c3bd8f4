// Key configurations on a border: valid per the checker, on the disc, orientation exact up to symmetry.
#include <cmath>
#include <memory>
#include <set>

#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "ompl_semantic/samplers/KeyConfigurationSampler.h"
#include "ompl_semantic/samplers/OrientationFunnelSampler.h"

#include "PegInHole.h"

namespace ob = ompl::base;
namespace ss = ompl_semantic::samplers;

namespace
{
    ob::SpaceInformationPtr pegWorld(const peg_in_hole::World &world)
    {
        auto si = std::make_shared<ob::SpaceInformation>(world.space());
        si->setStateValidityChecker(world.checker());
        si->setup();
        return si;
    }

    void expectOnBorder(const ss::KeyConfigurationSampler &sampler, const ob::State *s, double orientationTol)
    {
        const ss::BorderSpec &b = sampler.border();
        const Eigen::Vector3d n = b.normal.normalized();
        const Eigen::Vector3d rel = ss::se3Position(s) - b.center;
        const double along = rel.dot(n);
        EXPECT_LE(std::abs(along), sampler.maxNormalOffset() + 1e-12);
        EXPECT_LE((rel - along * n).norm(), b.radius + 1e-12);
        EXPECT_LE(sampler.orientation().angularError(ss::se3Rotation(s)), orientationTol);
    }
}

TEST(KeyConfigurationSampler, StatesAreValidAndOnTheBorderDisc)
{
    // The border is the hole's mouth: a disc at the top of the slab, smaller than the clearance, so
    // only exactly aligned orientations are valid there.
    peg_in_hole::World world;
    auto si = pegWorld(world);
    ss::BorderSpec border{{0.0, 0.0, world.slabTop}, {0.0, 0.0, -1.0}, 0.0004};
    ss::KeyConfigurationSampler sampler(si, border, world.orientation());
    sampler.setLocalSeed(9);
    const auto states = sampler.sampleMany(50, ob::timedPlannerTerminationCondition(5.0), 20);
    ASSERT_EQ(states.size(), 50u);
    for (const auto &s : states)
    {
        EXPECT_TRUE(world.valid(ss::se3Position(s.get()), ss::se3Rotation(s.get())));
        EXPECT_TRUE(si->isValid(s.get()));
        expectOnBorder(sampler, s.get(), 1e-9);
    }
    // All four symmetric targets appear.
    std::set<int> rolls;
    for (const auto &s : states)
    {
        const Eigen::Vector3d x = ss::se3Rotation(s.get()) * Eigen::Vector3d::UnitX();
        rolls.insert(static_cast<int>(std::lround(std::atan2(x.y(), x.x()) / (3.14159265358979323846 / 2))) & 3);
    }
    EXPECT_EQ(rolls.size(), 4u);
    EXPECT_EQ(sampler.successes(), 50u);
    EXPECT_GE(sampler.attempts(), 50u);
}

TEST(KeyConfigurationSampler, LocalSearchAlongTheNormalRescuesABlockedCandidate)
{
    // A border in free space above the slab whose plane is blocked for x > 0 by a thin obstacle
    // (added to the checker below): candidates there must be rescued by stepping along the normal,
    // and what is returned stays within the local search's reach of the plane.
    peg_in_hole::World world;
    auto si = pegWorld(world);
    ss::BorderSpec border{{0.0, 0.0, 0.2}, {0.0, 0.0, -1.0}, 0.05};
    ss::KeySearchParams params;
    params.normalStep = 0.01;
    params.normalSteps = 3;
    ss::KeyConfigurationSampler sampler(si, border, world.orientation(), params);
    sampler.setLocalSeed(4);
    auto base = world.checker();
    si->setStateValidityChecker([base](const ob::State *s) {
        const Eigen::Vector3d p = ss::se3Position(s);
        if (std::abs(p.z() - 0.2) < 0.005 && p.x() > 0.0)
            return false;
        return base(s);
    });
    int localHits = 0;
    for (int i = 0; i < 40; ++i)
    {
        ob::ScopedState<ob::SE3StateSpace> s(si->getStateSpace());
        ASSERT_TRUE(sampler.sample(s.get(), ob::plannerNonTerminatingCondition(), 10));
        EXPECT_TRUE(si->isValid(s.get()));
        expectOnBorder(sampler, s.get(), 1e-9);
        if (std::abs(s->getZ() - 0.2) > 1e-9)
            ++localHits;
    }
    EXPECT_GT(localHits, 0);
    EXPECT_EQ(sampler.localSearchSuccesses(), static_cast<std::uint64_t>(localHits));
}

TEST(KeyConfigurationSampler, FreeRollAndJitterStayWithinTolerance)
{
    peg_in_hole::World world;
    auto si = pegWorld(world);
    ss::GoalOrientationSpec cylinder;
    cylinder.primary = {-Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
    cylinder.symmetryOrder = 0;
    ss::KeySearchParams params;
    params.jitterAngle = 0.01;
    ss::KeyConfigurationSampler sampler(si, {{0.05, 0.05, 0.25}, {0.0, 0.0, -1.0}, 0.02}, cylinder, params);
    sampler.setLocalSeed(2);
    const auto states = sampler.sampleMany(30, ob::plannerNonTerminatingCondition(), 5);
    ASSERT_EQ(states.size(), 30u);
    double rollSpread = 0.0;
    for (const auto &s : states)
    {
        expectOnBorder(sampler, s.get(), 0.01 + 1e-9);
        rollSpread = std::max(rollSpread, std::abs((ss::se3Rotation(s.get()) * Eigen::Vector3d::UnitX()).y()));
    }
    EXPECT_GT(rollSpread, 0.5);  // the roll is free, not fixed
}

TEST(KeyConfigurationSampler, HonoursTheTerminationConditionAndGivesUp)
{
    peg_in_hole::World world;
    auto si = pegWorld(world);
    // Inside the slab's material away from the hole: nothing is valid.
    ss::KeyConfigurationSampler sampler(si, {{0.05, 0.05, 0.05}, {0.0, 0.0, -1.0}, 0.01}, world.orientation());
    ob::ScopedState<> s(si->getStateSpace());
    EXPECT_FALSE(sampler.sample(s.get(), ob::plannerNonTerminatingCondition(), 7));
    EXPECT_EQ(sampler.attempts(), 7u);
    EXPECT_EQ(sampler.successes(), 0u);
    const auto before = sampler.attempts();
    EXPECT_FALSE(sampler.sample(s.get(), ob::plannerAlwaysTerminatingCondition(), 1000));
    EXPECT_EQ(sampler.attempts(), before);
    EXPECT_TRUE(sampler.sampleMany(5, ob::plannerAlwaysTerminatingCondition(), 10).empty());
}

TEST(KeyConfigurationSampler, AReferenceOrientationGivesTheLeastTurn)
{
    // Every other candidate takes, of the allowed orientations, the one nearest the reference: the nearest of
    // the four symmetric targets, or for a free roll the roll that leaves the least rotation; both found here by a
    // fine scan of the roll, not from the spec's own targetRotations().
    peg_in_hole::World world;
    auto si = pegWorld(world);
    const Eigen::Quaterniond reference =
        (Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 0).normalized()) * Eigen::AngleAxisd(2.2, Eigen::Vector3d::UnitZ()))
            .normalized();
    ss::GoalOrientationSpec cylinder;
    cylinder.primary = {-Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
    cylinder.symmetryOrder = 0;
    for (const ss::GoalOrientationSpec &spec : {world.orientation(), cylinder})
    {
        ss::KeyConfigurationSampler sampler(si, {{0.05, 0.05, 0.25}, {0.0, 0.0, -1.0}, 0.02}, spec);
        sampler.setLocalSeed(4);
        sampler.setReferenceOrientation(reference);
        ob::ScopedState<> s(si->getStateSpace());
        ASSERT_TRUE(sampler.sample(s.get(), ob::plannerNonTerminatingCondition(), 1));
        const Eigen::Quaterniond got = ss::se3Rotation(s.get());
        EXPECT_LE(spec.angularError(got), 1e-9);
        // The allowed orientations found without the library: the rotation taking the primary body axis to its
        // target, then every roll about the target; a roll is allowed when it takes the secondary body axis to its
        // target up to the symmetry (within half the scan's step), or always when the roll is free.
        const int rolls = 20000;
        const double step = 2 * M_PI / rolls;
        const Eigen::Vector3d axis = spec.primary.worldTarget.normalized();
        const Eigen::Quaterniond tilt = Eigen::Quaterniond::FromTwoVectors(spec.primary.bodyAxis, axis);
        auto allowed = [&](const Eigen::Quaterniond &t) {
            if (!spec.rollConstrained())
                return true;
            const Eigen::Vector3d secondary = (t * spec.secondary->bodyAxis).normalized();
            for (unsigned k = 0; k < spec.symmetryOrder; ++k)
            {
                const Eigen::Vector3d image = Eigen::AngleAxisd(2 * M_PI * k / spec.symmetryOrder, axis) *
                                              spec.secondary->worldTarget.normalized();
                if (std::atan2(secondary.cross(image).norm(), secondary.dot(image)) <= 0.5 * step + 1e-12)
                    return true;
            }
            return false;
        };
        double best = M_PI;
        int allowedRolls = 0;
        for (int k = 0; k < rolls; ++k)
        {
            const Eigen::Quaterniond t = Eigen::AngleAxisd(-M_PI + step * k, axis) * tilt;
            if (!allowed(t))
                continue;
            ++allowedRolls;
            best = std::min(best, t.angularDistance(reference));
        }
        // A constrained roll leaves one or two scanned rolls per symmetric target, a free one every roll.
        if (spec.rollConstrained())
            EXPECT_LE(allowedRolls, 2 * static_cast<int>(spec.symmetryOrder));
        EXPECT_GE(allowedRolls, static_cast<int>(std::max(1u, spec.symmetryOrder)));
        EXPECT_NEAR(got.angularDistance(reference), best, 1e-3) << "symmetry order " << spec.symmetryOrder;
        EXPECT_LT(best, M_PI / 2);
    }
}
