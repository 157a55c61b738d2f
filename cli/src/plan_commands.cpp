#include "plan_commands.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <fstream>
#include <optional>
#include <mutex>
#include <sstream>
#include <thread>

#include "exit_codes.hpp"
#include "output_folder.hpp"
#include "progress_bar.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/scenes/report.hpp"
#include "rubicon/scenes/simulation.hpp"

namespace rubicon::cli {

using scenes::csvField;

namespace {

std::string processTime(double seconds) { return fmt::format("process time {:.1f} h", seconds / 3600.0); }

// What loading found worth saying but not wrong (a mesh simplified, say), on standard error so
// that --json output stays JSON.
void printWarnings(const scenes::TaskPlan& plan) {
    if (!plan.warnings.all().empty()) std::fputs(plan.warnings.formatAll().c_str(), stderr);
}

}  // namespace

int runSimulate(const SimulateOptions& options) {
    const scenes::TaskPlan plan = scenes::loadTaskPlan(options.plan);
    printWarnings(plan);
    OutputFolder out(options.outputDirectory);
    // The replay streams to its staged file as the simulation goes.
    std::ofstream replayFile;
    std::optional<scenes::ReplayFileSink> replay;
    if (options.replay) {
        const auto path = out.stage("replay.rbr");
        replayFile.open(path, std::ios::binary | std::ios::trunc);
        if (!replayFile) throw OutputError(fmt::format("cannot write '{}'", (options.outputDirectory / "replay.rbr").string()));
        replay.emplace(replayFile, plan);
    }
    scenes::SimulationResult result;
    {
        ProgressBar bar("tasks", !options.quiet && !options.json);
        scenes::SimulationOptions simulation;
        simulation.recordReplay = options.replay;
        if (replay) simulation.replaySink = &*replay;
        simulation.progress = [&bar](std::size_t done, std::size_t total, double time) { bar.update(done, total, processTime(time)); };
        result = scenes::simulate(plan, simulation);
    }
    if (replay) {
        replay->finish();
        replayFile.close();
        if (!replayFile) throw OutputError(fmt::format("cannot write '{}'", (options.outputDirectory / "replay.rbr").string()));
    }
    const std::string report = scenes::reportJson(plan, result);
    const std::string summary = scenes::summaryText(plan, result);
    out.write("report.json", report);
    out.write("timeline.csv", scenes::timelineCsv(result));
    out.write("summary.txt", summary);
    out.commit();

    if (options.json) {
        std::fputs(report.c_str(), stdout);
    } else {
        std::fputs(summary.c_str(), stdout);
        if (!options.quiet)
            fmt::print("wrote {}: report.json, timeline.csv, summary.txt{}\n", options.outputDirectory.string(),
                       options.replay ? ", replay.rbr" : "");
    }
    return result.rejected > 0 ? kExitRejected : kExitOk;
}

int runCheck(const CheckOptions& options) {
    const scenes::TaskPlan plan = scenes::loadTaskPlan(options.plan);
    printWarnings(plan);
    const scenes::SimulationResult result = scenes::checkFeasibility(plan);
    if (options.json) std::fputs(scenes::reportJson(plan, result).c_str(), stdout);
    else std::fputs(scenes::summaryText(plan, result).c_str(), stdout);
    return result.rejected > 0 ? kExitRejected : kExitOk;
}

int runCompare(const CompareOptions& options) {
    struct Row {
        std::string name;
        std::size_t tasks = 0, rejected = 0;
        double makespan = 0.0, cost = 0.0;
        std::string currency;
    };
    // Every plan is loaded first, so that bad input stops the comparison before any simulation.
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

    std::size_t totalTasks = 0;
    for (const auto& p : plans) totalTasks += p.tasks.size();
    std::vector<Row> rows(plans.size());
    std::vector<std::exception_ptr> failures(plans.size());
    {
        ProgressBar bar(fmt::format("tasks of {} plans", plans.size()), !options.quiet);
        std::atomic<std::size_t> done{0}, next{0};
        const unsigned jobs = std::max(1u, std::min<unsigned>(options.jobs ? options.jobs : std::thread::hardware_concurrency(),
                                                              static_cast<unsigned>(plans.size())));
        auto worker = [&] {
            for (std::size_t i = next++; i < plans.size(); i = next++) {
                try {
                    scenes::SimulationOptions simulation;
                    simulation.recordReplay = false;
                    simulation.progress = [&](std::size_t, std::size_t, double) { bar.update(++done, totalTasks); };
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
    for (const Row& r : rows) nameWidth = std::max(nameWidth, r.name.size());
    std::string table = fmt::format("{:<{}}  {:>12}  {:>16}  {:>8}  {:>5}\n", "plan", nameWidth, "makespan (h)", "cost", "rejected", "tasks");
    std::string csv = "plan,file,makespan_s,makespan_h,cost,currency,tasks,rejected\n";
    bool anyRejected = false;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        table += fmt::format("{:<{}}  {:>12.2f}  {:>12.0f} {:<3}  {:>8}  {:>5}\n", r.name, nameWidth, r.makespan / 3600.0, r.cost, r.currency,
                             r.rejected, r.tasks);
        csv += fmt::format("{},{},{:.3f},{:.4f},{:.2f},{},{},{}\n", csvField(r.name), csvField(options.plans[i].string()), r.makespan, r.makespan / 3600.0,
                           r.cost, r.currency, r.tasks, r.rejected);
        anyRejected = anyRejected || r.rejected > 0;
    }
    if (!options.csv.empty()) writeFileAtomically(options.csv, csv);
    std::fputs(table.c_str(), stdout);
    return anyRejected ? kExitRejected : kExitOk;
}

}  // namespace rubicon::cli
