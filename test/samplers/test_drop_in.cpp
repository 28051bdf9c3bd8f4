// The README's example of dropping a sampler into an existing OMPL program: a stock SimpleSetup with a
// stock RRTConnect on a peg-in-hole problem with 5 % clearance; the only change is the state
// sampler allocator of the space. Plus the PRM family through the ValidStateSampler wrapper.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "ompl_semantic/samplers/FunnelValidStateSampler.h"
#include "ompl_semantic/samplers/OrientationFunnelSampler.h"

#include "PegInHole.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ss = ompl_semantic::samplers;

namespace
{
    // A stock set-up of the peg-in-hole problem: start above the slab, lying on its side; goal inserted.
    std::shared_ptr<og::SimpleSetup> problem(const peg_in_hole::World &world)
    {
        auto space = world.space();
        auto setup = std::make_shared<og::SimpleSetup>(space);
        setup->setStateValidityChecker(world.checker());
        // Motion step well under the 0.5 mm radial clearance.
        setup->getSpaceInformation()->setStateValidityCheckingResolution(0.0004 / space->getMaximumExtent());

        ob::ScopedState<ob::SE3StateSpace> start(space), goal(space);
        start->setXYZ(0.06, -0.05, 0.22);
        start->rotation().setAxisAngle(1.0, 0.3, 0.0, 1.4);
        goal->setXYZ(world.goal.x(), world.goal.y(), world.goal.z());
        goal->rotation().setIdentity();
        setup->setStartAndGoalStates(start, goal);
        return setup;
    }

    // Re-check a path at a finer resolution than the planner used.
    bool pathIsValid(const peg_in_hole::World &world, og::PathGeometric path, double step)
    {
        if (!path.check())
            return false;
        const auto &si = path.getSpaceInformation();
        unsigned n = 0;
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            n += static_cast<unsigned>(std::ceil(si->distance(path.getState(i), path.getState(i + 1)) / step));
        path.interpolate(n + path.getStateCount());
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            if (!world.valid(ss::se3Position(path.getState(i)), ss::se3Rotation(path.getState(i))))
                return false;
        return true;
    }
}

namespace
{
    // Generous limits, scaled for instrumented builds (several times slower): these tests check that the
    // drop-in works in stock planners, not how fast.
#if defined(__SANITIZE_ADDRESS__)
    constexpr double kSlowdown = 4.0;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    constexpr double kSlowdown = 4.0;
#else
    constexpr double kSlowdown = 1.0;
#endif
#else
    constexpr double kSlowdown = 1.0;
#endif
}  // namespace

TEST(PegInHoleWorld, CheckerIsNarrowAndRejectsMisalignment)
{
    const peg_in_hole::World w;
    const Eigen::Quaterniond id = Eigen::Quaterniond::Identity();
    EXPECT_TRUE(w.valid(w.goal, id));
    EXPECT_TRUE(w.valid(w.goal + Eigen::Vector3d(0.0004, -0.0004, 0.0), id));
    EXPECT_FALSE(w.valid(w.goal + Eigen::Vector3d(0.0008, 0.0, 0.0), id));
    // Tilted or rolled in the hole: the corners hit the walls.
    EXPECT_FALSE(w.valid(w.goal, Eigen::Quaterniond(Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitX()))));
    EXPECT_FALSE(w.valid(w.goal, Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()))));
    // The 4-fold symmetric roll fits again.
    EXPECT_TRUE(w.valid(w.goal, Eigen::Quaterniond(Eigen::AngleAxisd(3.14159265358979323846 / 2, Eigen::Vector3d::UnitZ()))));
    // Buried in the material, on the rim, and free above.
    EXPECT_FALSE(w.valid({0.05, 0.05, 0.05}, id));
    EXPECT_FALSE(w.valid({0.015, 0.0, 0.12}, id));
    EXPECT_TRUE(w.valid({0.05, 0.05, 0.2}, id));
}

TEST(DropIn, StockRRTConnectSolvesPegInHoleWithTheFunnel)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const peg_in_hole::World world;
    auto setup = problem(world);

    // The drop-in: one line, the rest of the program is stock OMPL.
    setup->getStateSpace()->setStateSamplerAllocator(ss::OrientationFunnelSampler::allocator(world.funnel(), 2024u));
    setup->setPlanner(std::make_shared<og::RRTConnect>(setup->getSpaceInformation()));

    const ob::PlannerStatus status = setup->solve(10.0 * kSlowdown);
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
    EXPECT_TRUE(pathIsValid(world, setup->getSolutionPath(), 1e-4));
    RecordProperty("solve_time_s", std::to_string(setup->getLastPlanComputationTime()));
    std::cout << "RRTConnect + funnel solved in " << setup->getLastPlanComputationTime() << " s\n";
}


TEST(DropIn, PRMWithTheValidStateSamplerWrapper)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const peg_in_hole::World world;
    auto setup = problem(world);
    const ss::FunnelSpec funnel = world.funnel();
    auto si = setup->getSpaceInformation();
    // Keep the samplers PRM allocates, to read their counters afterwards.
    auto allocated = std::make_shared<std::vector<std::shared_ptr<ss::FunnelValidStateSampler>>>();
    si->setValidStateSamplerAllocator(
        [inner = ss::FunnelValidStateSampler::allocator(funnel, 77u, 100), allocated](const ob::SpaceInformation *s) {
            auto sampler = std::dynamic_pointer_cast<ss::FunnelValidStateSampler>(inner(s));
            allocated->push_back(sampler);
            return sampler;
        });
    // PRM's random bounces use the space's state sampler: the funnel too.
    setup->getStateSpace()->setStateSamplerAllocator(ss::OrientationFunnelSampler::allocator(funnel, 78u));
    setup->setPlanner(std::make_shared<og::PRM>(si));

    const ob::PlannerStatus status = setup->solve(30.0 * kSlowdown);
    std::cout << "PRM + funnel: " << status.asString() << " in " << setup->getLastPlanComputationTime() << " s\n";
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << status.asString();
    EXPECT_TRUE(pathIsValid(world, setup->getSolutionPath(), 1e-4));
    ASSERT_FALSE(allocated->empty());
    std::uint64_t successes = 0;
    for (const auto &sampler : *allocated)
    {
        EXPECT_LE(sampler->successes(), sampler->calls());
        EXPECT_GE(sampler->draws(), sampler->successes());
        successes += sampler->successes();
    }
    EXPECT_GT(successes, 0u);
}

TEST(DropIn, PRMMilestonesAreFunnelConsistent)
{
    // Every valid state the wrapper hands to PRM obeys the funnel, except the uniform fallback's.
    const peg_in_hole::World world;
    auto setup = problem(world);
    const ss::FunnelSpec funnel = world.funnel();
    setup->setup();
    ss::FunnelValidStateSampler sampler(setup->getSpaceInformation().get(), funnel);
    sampler.setLocalSeed(5);
    sampler.setNrAttempts(100);
    ob::ScopedState<ob::SE3StateSpace> s(setup->getStateSpace());
    int inside = 0;
    for (int i = 0; i < 2000; ++i)
    {
        if (!sampler.sample(s.get()))
            continue;
        ASSERT_TRUE(world.valid(ss::se3Position(s.get()), ss::se3Rotation(s.get())));
        const double d = (ss::se3Position(s.get()) - funnel.goalPosition).norm();
        if (sampler.funnel().lastDrawKind() == ss::DrawKind::Funnel)
        {
            ++inside;
            ASSERT_LE(funnel.orientation.angularError(ss::se3Rotation(s.get())), funnel.halfAngle(d) + 1e-9);
        }
    }
    EXPECT_GT(inside, 500);
    EXPECT_GT(sampler.successes(), 1900u);
    EXPECT_TRUE(sampler.params().hasParam("nr_attempts"));
    EXPECT_TRUE(sampler.params().setParam("nr_attempts", "7"));
    EXPECT_EQ(sampler.getNrAttempts(), 7u);
}
