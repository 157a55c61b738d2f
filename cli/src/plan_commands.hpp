#pragma once
// The commands on task plans (docs/cli.md): simulate, check and compare.

#include <filesystem>
#include <vector>

#include "render_command.hpp"

namespace rubicon::cli {

struct SimulateOptions {
    std::filesystem::path plan;
    std::filesystem::path outputDirectory;
    bool json = false;  // print report.json instead of the summary
    bool quiet = false;
    bool force = false;
    bool replay = true;           // write replay.rbr
    bool trace = false;           // also write trace.jsonl (docs/trace-format.md)
    bool viewer = false;          // also write OUTDIR/viewer
    bool report = false;          // also write OUTDIR/report.html
    std::filesystem::path video;  // also render the run to this MP4
    VideoSettings videoSettings;
};
// Simulates the plan; writes report.json, timeline.csv, summary.txt and replay.rbr, and whatever
// else was asked for (viewer, report, video), all at once: all of it, or nothing.
int runSimulate(const SimulateOptions& options);

struct CheckOptions {
    std::filesystem::path plan;
    bool json = false;
    bool quiet = false;
};
// The feasibility of every task without motion: reach, capacity, placement, predecessors.
int runCheck(const CheckOptions& options);

struct CompareOptions {
    std::vector<std::filesystem::path> plans;
    std::filesystem::path csv;  // also write the table here (empty: no)
    unsigned jobs = 0;          // plans simulated at once (0: as many as there are cores)
    bool quiet = false;
    bool force = false;
};
// Simulates each plan (in parallel, each in its own world) and prints makespan, cost and rejected
// tasks side by side.
int runCompare(const CompareOptions& options);

}  // namespace rubicon::cli
