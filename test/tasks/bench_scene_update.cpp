// A task's scene update (Environment::withBodyAt) against a full rebuild of the updated scene (issue 21's target:
// at most 10 %), on the paper's scenes, a task scene with a region place and a mesh made by others. Each
// iteration times both, one after the other, so that the ratio is measured side by side.
//   bench_scene_update [--benchmark_filter=Pen] [--benchmark_repetitions=5]
// Counters: update_ms and rebuild_ms (medians over the iterations), ratio = update / rebuild, and the leaves the
// update classified anew (cells_new) and took over (cells_kept).
#include <algorithm>
#include <chrono>
#include <vector>

#include <benchmark/benchmark.h>

#include "TaskTestUtil.h"

using namespace ompl_semantic;
using ompl_semantic_test::movedScene;
using ompl_semantic_test::seated;
using ompl_semantic_test::source;

namespace
{
    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : (v[(v.size() - 1) / 2] + v[v.size() / 2]) / 2;
    }

    void updateAgainstRebuild(benchmark::State &state, const std::string &scene, const std::string &body,
                              const std::string &place)
    {
        const std::shared_ptr<const Environment> env = Environment::load(source(scene));
        const Eigen::Isometry3d pose = seated(*env, body, place);
        const Scene after = movedScene(*env, body, pose);
        std::vector<double> update, rebuild;
        SceneUpdate u;
        for (auto _ : state)
        {
            const auto t0 = std::chrono::steady_clock::now();
            auto moved = env->withBodyAt(body, pose, &u);
            const auto t1 = std::chrono::steady_clock::now();
            Environment fresh(after);
            const auto t2 = std::chrono::steady_clock::now();
            benchmark::DoNotOptimize(moved);
            benchmark::DoNotOptimize(fresh);
            update.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
            rebuild.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
        }
        state.counters["update_ms"] = median(update);
        state.counters["rebuild_ms"] = median(rebuild);
        state.counters["ratio"] = median(update) / median(rebuild);
        state.counters["cells_new"] = static_cast<double>(u.cellsClassified);
        state.counters["cells_kept"] = static_cast<double>(u.cellsKept);
    }
}  // namespace

BENCHMARK_CAPTURE(updateAgainstRebuild, ShapeSorterO2IntoP2, "scenes/shape_sorter/scene.yaml", "O2", "P2")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(updateAgainstRebuild, PenIntoItsBox, "scenes/pen_penbox/scene.yaml", "pen1", "P2")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(updateAgainstRebuild, PenMaintenanceIntoItsBox, "scenes/tasks/pen_maintenance/scene.yaml", "pen1", "P2")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(updateAgainstRebuild, GeneralityCylIntoRack, "scenes/generality/several_movables/scene.yaml", "cyl",
                  "H_CYL")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(updateAgainstRebuild, FactoryRoundPeg, "scenes/external/factory_round_8mm_loose.yaml", "peg", "P2")
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
