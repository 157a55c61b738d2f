#include "plan_commands.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "console.hpp"
#include "exit_codes.hpp"
#include "outputs.hpp"
#include "progress_bar.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/io/interrupt.hpp"
#include "rubicon/io/output.hpp"
#include "rubicon/render/viewer.hpp"
#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/run_writer.hpp"
#include "rubicon/scenes/simulation.hpp"

namespace rubicon::cli {

namespace fs = std::filesystem;
using scenes::csvField;

namespace {

std::string processTime(double seconds) { return fmt::format("process time {:.1f} h", seconds / 3600.0); }

// What loading found worth saying but not wrong (a mesh simplified, say), on standard error so
// that --json output stays JSON.
void printWarnings(const scenes::TaskPlan& plan) {
    if (!plan.warnings.all().empty()) err(plan.warnings.formatAll());
}

}  // namespace

int runSimulate(const SimulateOptions& options) {
    if (!options.video.empty()) checkVideoSettings(options.videoSettings);
    if (!options.replay && (!options.video.empty() || options.viewer))
        throw ArgumentError(fmt::format("{} needs the replay; drop --no-replay", options.video.empty() ? "--viewer" : "--video"));
    io::InputLog read;
    const scenes::TaskPlan plan = scenes::loadTaskPlan(options.plan);
    printWarnings(plan);

    // Every output is checked before the simulation starts, and staged; nothing is in place
    // until all of it is.
    const fs::path folder = options.outputDirectory;
    io::OutputTransaction outputs(inputSet(read.paths()), options.force);
    io::StagedFolder& run = outputs.folder({folder, "the run folder (-o)", scenes::kRunFolderKind});
    fs::path video, report;
    io::StagedFolder* viewer = nullptr;
    if (!options.video.empty()) video = outputs.file({options.video, "the video (--video)", isMp4});
    if (options.viewer) viewer = &outputs.folder({folder / "viewer", "the viewer (--viewer)", "viewer"});
    if (options.report) report = outputs.file({folder / "report.html", "the report (--report)", render::isReportHtml});

    scenes::RunWriterOptions writing;
    writing.replay = options.replay;
    writing.trace = options.trace;
    writing.program = std::string(programVersion());
    writing.settings = {{"replay", options.replay ? "yes" : "no"}};
    scenes::RunWriter writer(run, plan, read.paths(), writing);
    scenes::SimulationResult result;
    {
        ProgressBar bar("tasks", !options.quiet && !options.json);
        bar.update(0, plan.tasks.size());  // so that a log hears of it before the first task ends
        scenes::SimulationOptions simulation;
        simulation.recordReplay = options.replay;
        simulation.replaySink = writer.replaySink();
        simulation.trace = writer.traceWriter();
        simulation.progress = [&bar](std::size_t done, std::size_t total, double time) { bar.update(done, total, processTime(time)); };
        simulation.checkpoint = [] { io::checkInterrupted(); };
        result = scenes::simulate(plan, simulation);
    }
    const scenes::WrittenRun written = writer.finish(result);
    std::vector<std::string> made{scenes::kReportFile, scenes::kTimelineFile, scenes::kSummaryFile};
    if (options.replay) made.push_back(scenes::kReplayFile);
    if (options.trace) made.push_back(scenes::kTraceFile);
    std::string also;
    // What is drawn from the run reads it where it is staged.
    if (!video.empty()) {
        const render::VideoResult r = renderVideoTo(run.staging(), video, options.videoSettings, options.quiet || options.json);
        also += fmt::format("wrote {}: {} frame{} at {} fps, process time {} to {}\n", printable(options.video.string()), r.frames,
                            r.frames == 1 ? "" : "s", options.videoSettings.fps, render::clockText(r.from), render::clockText(r.to));
    }
    if (viewer) {
        for (const render::ViewerFile& file : render::viewerFiles(run.staging())) viewer->write(file.name, file.contents);
        viewer->setRunId(written.runId.hex());
        made.push_back("viewer/");
    }
    if (!report.empty()) {
        outputs.write(report, render::reportHtml(run.staging()));
        made.push_back("report.html");
    }
    // What is printed is part of the result: if it cannot be delivered, nothing is put in place.
    out(options.json ? written.report : written.summary);
    requireOutputDelivered();
    outputs.commit();
    if (!options.json && !options.quiet) {
        std::string names;
        for (const std::string& name : made) names += (names.empty() ? "" : ", ") + name;
        say("wrote {}: {} (run {})\n{}", printable(folder.string()), names, written.runId.hex(), also);
        if (viewer) say("open {} in a browser\n", printable((folder / "viewer" / "index.html").string()));
    }
    return result.rejected > 0 ? kExitRejected : kExitOk;
}

int runCheck(const CheckOptions& options) {
    const scenes::TaskPlan plan = scenes::loadTaskPlan(options.plan);
    printWarnings(plan);
    const scenes::SimulationResult result = scenes::checkFeasibility(plan);
    out(options.json ? scenes::reportJson(plan, result) : scenes::summaryText(plan, result));
    return result.rejected > 0 ? kExitRejected : kExitOk;
}

int runCompare(const CompareOptions& options) {
    struct Row {
        std::string name;
        std::size_t tasks = 0, rejected = 0;
        double makespan = 0.0, cost = 0.0;
        std::string currency;
    };
    // Every plan is loaded first, and the table's file checked, so that bad input stops the
    // comparison before any simulation.
    io::InputLog read;
    std::vector<scenes::TaskPlan> plans;
    Diagnostics all;
    for (const auto& path : options.plans) {
        try {
            plans.push_back(scenes::loadTaskPlan(path));
            printWarnings(plans.back());
        } catch (const InputError& e) {
            all.append(e.diagnostics());
        }
    }
    if (all.hasErrors()) throw InputError(std::move(all));
    io::OutputTransaction outputs(inputSet(read.paths()), options.force);
    fs::path csvFile;
    if (!options.csv.empty()) csvFile = outputs.file({options.csv, "the table (--csv)", isCompareCsv, /*stream=*/true});

    std::size_t totalTasks = 0;
    for (const auto& p : plans) totalTasks += p.tasks.size();
    std::vector<Row> rows(plans.size());
    std::vector<std::exception_ptr> failures(plans.size());
    {
        ProgressBar bar(fmt::format("tasks of {} plans", plans.size()), !options.quiet);
        bar.update(0, totalTasks);
        std::atomic<std::size_t> done{0}, next{0};
        const unsigned jobs =
            std::max(1u, std::min<unsigned>(options.jobs ? options.jobs : std::thread::hardware_concurrency(), static_cast<unsigned>(plans.size())));
        auto worker = [&] {
            for (std::size_t i = next++; i < plans.size(); i = next++) {
                try {
                    scenes::SimulationOptions simulation;
                    simulation.recordReplay = false;
                    simulation.progress = [&](std::size_t, std::size_t, double) { bar.update(++done, totalTasks); };
                    simulation.checkpoint = [] { io::checkInterrupted(); };
                    const scenes::SimulationResult r = scenes::simulate(plans[i], simulation);
                    rows[i] = Row{plans[i].name, plans[i].tasks.size(), r.rejected, r.makespan, r.totalCost, r.currency};
                } catch (...) {
                    failures[i] = std::current_exception();
                }
            }
        };
        std::vector<std::thread> threads;
        for (unsigned j = 1; j < jobs; ++j) threads.emplace_back(worker);
        worker();
        for (auto& t : threads) t.join();
    }
    for (const auto& f : failures)
        if (f) std::rethrow_exception(f);

    std::size_t nameWidth = 4;
    for (const Row& r : rows) nameWidth = std::max<std::size_t>(nameWidth, codePointCount(printable(r.name)));
    std::string table = fmt::format("{:<{}}  {:>12}  {:>16}  {:>8}  {:>5}\n", "plan", nameWidth, "makespan (h)", "cost", "rejected", "tasks");
    std::string csv(kCompareCsvHeader);
    bool anyRejected = false;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        table += fmt::format("{:<{}}  {:>12.2f}  {:>12.0f} {:<3}  {:>8}  {:>5}\n", printable(r.name), nameWidth, r.makespan / 3600.0, r.cost,
                             printable(r.currency), r.rejected, r.tasks);
        csv += fmt::format("{},{},{:.3f},{:.4f},{:.2f},{},{},{}\n", csvField(r.name), csvField(options.plans[i].string()), r.makespan,
                           r.makespan / 3600.0, r.cost, csvField(r.currency), r.tasks, r.rejected);
        anyRejected = anyRejected || r.rejected > 0;
    }
    if (!csvFile.empty()) outputs.write(csvFile, csv);
    out(table);
    requireOutputDelivered();
    outputs.commit();
    return anyRejected ? kExitRejected : kExitOk;
}

}  // namespace rubicon::cli
