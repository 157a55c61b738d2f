// How fast the renderer draws the 40-unit demonstration building at 1280x720, without encoding
// (docs/performance.md): the run is simulated once, the replay played to a moment, and the same
// state drawn from the overview camera again and again, with and without the robots.
//
//   render_bench --benchmark_counters_tabular=true
//
// The moment is given as the share of the run's makespan (50 and 100: half built, finished), the
// backend as 1 (OSMesa) or 2 (EGL), the camera as 1 (the video's framing) or 0 (the whole scene).
// fps is frames a second of wall time.

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rubicon/render/gl_context.hpp"
#include "rubicon/render/renderer.hpp"
#include "rubicon/render/sequence.hpp"
#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "run_folders.hpp"

namespace {
namespace fs = std::filesystem;
using namespace rubicon;

const fs::path& buildingRun() {
    static const fs::path folder = [] {
        const auto plan = scenes::loadTaskPlan(fs::path(RUBICON_SOURCE_ROOT) / "scenes/demo-building/building.plan.yaml");
        return test::writeRunFolder(plan, fs::temp_directory_path() / ("rubicon-render-bench-" + std::to_string(::getpid())));
    }();
    return folder;
}

void BM_RenderBuilding(benchmark::State& state) {
    const double share = static_cast<double>(state.range(0)) / 100.0;
    const bool robots = state.range(1) != 0;
    const auto backend = static_cast<render::GlBackend>(state.range(2));
    const scenes::RunReport report = scenes::readRunReport(buildingRun() / "report.json");
    render::ReplayPlayer player(scenes::RunFolder::open(buildingRun()));
    player.advanceTo(share * report.makespan);
    const auto context = render::GlContext::create(backend, 1280, 720);
    render::Renderer renderer(*context, player.header());
    // 0: everything visible in view, the ground included (before issue 16); 1: the video's
    // framing, the building filling the picture (what `rubicon render --video` draws now).
    const bool work = state.range(3) != 0;
    const render::VideoFraming framing = render::videoFraming(scenes::RunFolder::open(buildingRun()), report, 1280.0 / 720.0);
    const render::Camera base = work ? render::overviewCamera(framing.bounds, 1280.0 / 720.0, framing.side)
                                     : render::overviewCamera(render::sceneBounds(player.header(), player.state()), 1280.0 / 720.0);
    render::RenderOptions options;
    options.robots = robots;
    options.overlay = {"demo-building   process time 56:41:35", "T-W-F3-U01-U02-2  (crane-1, crew-a)"};
    render::Image image;
    std::int64_t frame = 0;
    for (auto _ : state) {
        // A slow pan, as a video's camera would not stand still: nothing may be cached per view.
        render::Camera camera = base;
        camera.eye += Eigen::Vector3d(0.01 * static_cast<double>(frame++ % 100), 0, 0);
        renderer.render(player.state(), camera, options, image);
        benchmark::DoNotOptimize(image.rgb.data());
    }
    state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.SetLabel(
        fmt::format("{}% built, {}, {}, {}", state.range(0), robots ? "robots" : "fast", context->backend(), work ? "video framing" : "whole scene"));
}
BENCHMARK(BM_RenderBuilding)
    ->ArgsProduct({{50, 100}, {1, 0}, {1}, {1}})
    ->Args({100, 1, 2, 1})
    ->Args({100, 1, 1, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);

}  // namespace

BENCHMARK_MAIN();
