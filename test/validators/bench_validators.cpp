// Google Benchmark of one validity check inside a hole and of the motion validators (not a ctest):
//   build/test/validators/bench_validators --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Cases: the pen in its slot, the sorter's cylinder O2 and cuboid O4 in theirs. Motions: the straight insertion
// (2 mm above the opening to the bottom), the campaign's oracle (straight approach from the start pose, which
// turns, then the insertion), and 20 seeded random translations near and inside the hole.
#include <benchmark/benchmark.h>

#include <map>
#include <random>

#include <fcl/narrowphase/collision.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>

#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/query/QueryConstructor.h"
#include "ompl_semantic/validators/SweptMotionValidator.h"

using namespace ompl_semantic;
namespace ob = ompl::base;

namespace
{
    struct Case
    {
        std::string scene, body, place;
    };
    const std::vector<Case> &cases()
    {
        static const std::vector<Case> c = {{"pen_penbox", "pen1", "P2"}, {"shape_sorter", "O2", "P2"},
                                            {"shape_sorter", "O4", "P3"}};
        return c;
    }

    const Environment &environment(const std::string &scene)
    {
        static std::map<std::string, std::unique_ptr<Environment>> cache;
        auto &e = cache[scene];
        if (!e)
            e = Environment::load(std::string(OMPL_SEMANTIC_SOURCE_DIR) + "/scenes/" + scene + "/scene.yaml");
        return *e;
    }

    struct Setup
    {
        const Environment *env;
        ob::SpaceInformationPtr si;
        std::shared_ptr<const CollisionWorld> world;
        Eigen::Isometry3d start, above, inside, mid;
        std::shared_ptr<ob::MotionValidator> discrete, conservative, swept;
    };

    Setup &setup(std::size_t i)
    {
        static std::map<std::size_t, Setup> cache;
        auto it = cache.find(i);
        if (it != cache.end())
            return it->second;
        const Case &c = cases()[i];
        Setup s;
        s.env = &environment(c.scene);
        s.si = makeSpaceInformation(*s.env, c.body);
        s.world = s.env->collisionWorld(c.body);
        const RigidBody &b = *s.env->scene().body(c.body);
        const Place &p = *s.env->scene().place(c.place);
        const double roll = s.env->clearance(c.body, c.place)->roll;
        const double depth = p.zMax - p.zMin;
        s.start = b.pose;
        s.above = s.env->insertedPose(b, p, -0.002, roll);
        s.inside = s.env->insertedPose(b, p, depth - 1e-3, roll);
        s.mid = s.env->insertedPose(b, p, 0.5 * depth, roll);
        const double res = s.env->motionResolution();
        s.discrete = std::make_shared<ob::DiscreteMotionValidator>(s.si);  // at the longest valid segment
        s.conservative = std::make_shared<ClearanceMotionValidator>(s.si, s.world, res);
        s.swept = std::make_shared<SweptMotionValidator>(s.si, s.world, res);
        return cache.emplace(i, std::move(s)).first->second;
    }

    std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> plainModel(const TriangleMesh &mesh)
    {
        auto g = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        std::vector<fcl::Vector3d> ps(mesh.vertices.begin(), mesh.vertices.end());
        std::vector<fcl::Triangle> ts;
        for (const auto &t : mesh.triangles)
            ts.emplace_back(t[0], t[1], t[2]);
        g->beginModel();
        g->addSubModel(ps, ts);
        g->endModel();
        return g;
    }

    const ob::MotionValidator &validator(Setup &s, int kind)
    {
        return kind == 0 ? *s.discrete : kind == 1 ? *s.conservative : *s.swept;
    }
    const char *kindName(int kind)
    {
        return kind == 0 ? "discrete" : kind == 1 ? "conservative" : "swept";
    }
}  // namespace

/** One CollisionWorld::isValid with the body halfway into its hole. */
static void BM_IsValidInHole(benchmark::State &state)
{
    Setup &s = setup(static_cast<std::size_t>(state.range(0)));
    state.SetLabel(cases()[state.range(0)].body);
    for (auto _ : state)
        benchmark::DoNotOptimize(s.world->isValid(s.mid));
}
BENCHMARK(BM_IsValidInHole)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

/** A plain FCL collide of the body's mesh and the holed block's mesh at the same pose, OBBRSS as in a stock
    program: the reference of the 1.5x target. */
static void BM_PlainFclCollide(benchmark::State &state)
{
    Setup &s = setup(static_cast<std::size_t>(state.range(0)));
    const Case &c = cases()[state.range(0)];
    const RigidBody &b = *s.env->scene().body(c.body);
    const RigidBody &block = *s.env->scene().body(s.env->scene().place(c.place)->body);
    fcl::CollisionObjectd mover(plainModel(b.mesh), s.mid.linear(), s.mid.translation());
    fcl::CollisionObjectd fixed(plainModel(block.mesh), block.pose.linear(), block.pose.translation());
    mover.computeAABB();
    fixed.computeAABB();
    state.SetLabel(c.body);
    for (auto _ : state)
    {
        fcl::CollisionRequestd req;
        fcl::CollisionResultd res;
        benchmark::DoNotOptimize(fcl::collide(&mover, &fixed, req, res));
    }
}
BENCHMARK(BM_PlainFclCollide)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

/** The straight insertion from 2 mm above the opening to 1 mm above the bottom. */
static void BM_Insertion(benchmark::State &state)
{
    Setup &s = setup(static_cast<std::size_t>(state.range(0)));
    const int kind = static_cast<int>(state.range(1));
    ob::ScopedState<> a(s.si), b(s.si);
    poseToState(s.above, a.get());
    poseToState(s.inside, b.get());
    state.SetLabel(std::string(cases()[state.range(0)].body) + " " + kindName(kind));
    bool ok = true;
    for (auto _ : state)
        ok = validator(s, kind).checkMotion(a.get(), b.get()) && ok;
    if (!ok)
        state.SkipWithError("the valid insertion was rejected");
}
BENCHMARK(BM_Insertion)->ArgsProduct({{0, 1, 2}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

/** The campaign's oracle: the straight approach from the start pose (a rotation) and the insertion. */
static void BM_Oracle(benchmark::State &state)
{
    Setup &s = setup(static_cast<std::size_t>(state.range(0)));
    const int kind = static_cast<int>(state.range(1));
    ob::ScopedState<> start(s.si), a(s.si), b(s.si);
    poseToState(s.start, start.get());
    poseToState(s.above, a.get());
    poseToState(s.inside, b.get());
    state.SetLabel(std::string(cases()[state.range(0)].body) + " " + kindName(kind));
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(validator(s, kind).checkMotion(start.get(), a.get()));
        benchmark::DoNotOptimize(validator(s, kind).checkMotion(a.get(), b.get()));
    }
}
BENCHMARK(BM_Oracle)->ArgsProduct({{0, 1, 2}, {1, 2}})->Unit(benchmark::kMillisecond);

/** 20 seeded random translations near and inside the hole (up to two clearances off axis, up to the hole's
    depth along it); time per batch. */
static void BM_RandomTranslations(benchmark::State &state)
{
    Setup &s = setup(static_cast<std::size_t>(state.range(0)));
    const int kind = static_cast<int>(state.range(1));
    const Case &c = cases()[state.range(0)];
    const Place &p = *s.env->scene().place(c.place);
    const double gap = s.env->clearance(c.body, c.place)->section;
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<std::pair<ob::ScopedState<>, ob::ScopedState<>>> motions;
    const Eigen::Vector3d n = p.openingDirection(), x = p.symmetricVector().normalized(), y = n.cross(x);
    while (motions.size() < 20)
    {
        Eigen::Isometry3d a = s.mid;
        a.translation() += 2 * gap * (u(rng) * x + u(rng) * y) + 0.5 * (p.zMax - p.zMin) * u(rng) * n;
        if (!s.world->isValid(a))
            continue;
        Eigen::Isometry3d b = a;
        b.translation() += gap * (u(rng) * x + u(rng) * y) + 0.5 * (p.zMax - p.zMin) * u(rng) * n;
        ob::ScopedState<> sa(s.si), sb(s.si);
        poseToState(a, sa.get());
        poseToState(b, sb.get());
        motions.emplace_back(sa, sb);
    }
    state.SetLabel(std::string(c.body) + " " + kindName(kind));
    for (auto _ : state)
        for (auto &m : motions)
            benchmark::DoNotOptimize(validator(s, kind).checkMotion(m.first.get(), m.second.get()));
}
BENCHMARK(BM_RandomTranslations)->ArgsProduct({{0, 1, 2}, {0, 1, 2}})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
