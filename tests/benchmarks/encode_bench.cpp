// How fast VideoWriter turns 1280x720 frames into MP4, per libx264 preset and thread count
// (docs/rendering.md). The frames look like a render: a sky, a ground, a facade of panels and a
// crane, with the camera panning, so that the encoder has edges and motion to work on.
//
//   encode_bench --benchmark_filter=Encode/ --benchmark_counters_tabular=true
//
// fps is frames a second of wall time; cpu_ms is the process's CPU time per frame (all the encoder's
// threads, the copy and the colour conversion), the share of the cores that rendering cannot have;
// kB is the file's size per frame.

#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "rubicon/render/video_writer.hpp"

namespace {
namespace fs = std::filesystem;
using rubicon::render::Image;
using rubicon::render::VideoOptions;
using rubicon::render::VideoWriter;

constexpr int width = 1280, height = 720, distinctFrames = 48, framesPerRun = 96;

void fill(Image& image, int left, int top, int right, int bottom, std::array<std::uint8_t, 3> colour) {
    for (int y = std::max(top, 0); y < std::min(bottom, image.height); ++y)
        for (int x = std::max(left, 0); x < std::min(right, image.width); ++x) std::copy(colour.begin(), colour.end(), image.pixel(x, y));
}

Image constructionFrame(int k) {
    Image image(width, height);
    const int horizon = 430;
    for (int y = 0; y < height; ++y) {
        const auto shade = static_cast<std::uint8_t>(y < horizon ? 150 + y * 90 / horizon : 110 - (y - horizon) / 8);
        const std::array<std::uint8_t, 3> colour = y < horizon
            ? std::array<std::uint8_t, 3>{static_cast<std::uint8_t>(shade / 2), static_cast<std::uint8_t>(shade - 20), shade}
            : std::array<std::uint8_t, 3>{shade, static_cast<std::uint8_t>(shade - 10), static_cast<std::uint8_t>(shade / 2)};
        fill(image, 0, y, width, y + 1, colour);
    }
    const int pan = -3 * k;  // the camera moves, so every block of the frame changes
    for (int floor = 0; floor < 6; ++floor)
        for (int bay = 0; bay < 14; ++bay) {
            if (floor == 5 && bay * 4 > k) continue;  // panels arrive as the video goes on
            const int left = 260 + pan + bay * 56, top = horizon - 40 - floor * 52;
            const auto tint = static_cast<std::uint8_t>(150 + (bay * 37 + floor * 23) % 60);
            fill(image, left, top, left + 52, top + 48, {tint, tint, static_cast<std::uint8_t>(tint - 25)});
            fill(image, left + 14, top + 12, left + 38, top + 30, {60, 80, 100});  // a window
        }
    const int mast = 1080 + pan;
    fill(image, mast, 60, mast + 16, horizon + 20, {220, 180, 20});
    fill(image, mast - 700, 60, mast + 120, 72, {220, 180, 20});
    const int hook = mast - 120 - 9 * (k % distinctFrames);
    fill(image, hook, 72, hook + 2, 260, {30, 30, 30});
    fill(image, hook - 40, 260, hook + 40, 300, {190, 190, 170});  // the load
    return image;
}

const std::vector<Image>& frames() {
    static const std::vector<Image> all = [] {
        std::vector<Image> made;
        for (int k = 0; k < distinctFrames; ++k) made.push_back(constructionFrame(k));
        return made;
    }();
    return all;
}

double processCpuSeconds() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

constexpr std::array<const char*, 3> presets = {"ultrafast", "superfast", "veryfast"};

// Spins the calling thread, standing in for the renderer's share of a frame.
void busyFor(std::chrono::microseconds span) {
    const auto until = std::chrono::steady_clock::now() + span;
    while (std::chrono::steady_clock::now() < until) {}
}

void encode(benchmark::State& state, std::chrono::microseconds renderingPerFrame) {
    VideoOptions options;
    options.width = width;
    options.height = height;
    options.fps = 30;
    options.preset = presets[static_cast<std::size_t>(state.range(0))];
    options.threads = static_cast<int>(state.range(1));
    state.SetLabel(options.preset + " threads " + std::to_string(options.threads));
    const fs::path file = fs::temp_directory_path() / "rubicon-encode-bench.mp4";
    const std::vector<Image>& input = frames();

    double cpu = 0;
    std::uintmax_t bytes = 0;
    for (auto _ : state) {
        const double cpuBefore = processCpuSeconds();
        VideoWriter writer(file, options);
        for (int k = 0; k < framesPerRun; ++k) {
            if (renderingPerFrame.count() > 0) busyFor(renderingPerFrame);
            writer.write(input[static_cast<std::size_t>(k % distinctFrames)]);
        }
        writer.finish();
        cpu += processCpuSeconds() - cpuBefore;
        bytes += fs::file_size(file);
    }
    const auto frameCount = static_cast<double>(state.iterations()) * framesPerRun;
    state.counters["fps"] = benchmark::Counter(frameCount, benchmark::Counter::kIsRate);
    state.counters["cpu_ms"] = cpu / frameCount * 1000.0;
    state.counters["kB"] = static_cast<double>(bytes) / frameCount / 1000.0;
    fs::remove(file);
}

void BM_Encode(benchmark::State& state) { encode(state, std::chrono::microseconds(0)); }
BENCHMARK(BM_Encode)->ArgsProduct({{0, 1, 2}, {1, 2}})->ArgNames({"preset", "threads"})->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The caller spends 16 ms a frame (about 60 fps) before each write(), as the renderer would: if
// encoding overlaps it, the pace stays near 60 fps; if not, it drops to 1 / (16 ms + encoding).
void BM_EncodeBesideRendering(benchmark::State& state) { encode(state, std::chrono::microseconds(16000)); }
BENCHMARK(BM_EncodeBesideRendering)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"preset", "threads"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
