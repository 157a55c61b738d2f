// rubicon study --slurm: the variants without a result as a Slurm job array (docs/studies.md, "On
// Slurm"), each array task a slice of them run by this same program on the same folder.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "console.hpp"
#include "exit_codes.hpp"
#include "progress_bar.hpp"
#include "render_command.hpp"
#include "rubicon/io/input_file.hpp"
#include "rubicon/io/interrupt.hpp"
#include "rubicon/io/output.hpp"
#include "study_command.hpp"

namespace rubicon::cli {

namespace fs = std::filesystem;
using namespace studies;

namespace study_detail {

fs::path slurmFolder(const StudyFolder& folder) { return folder.path() / "slurm"; }

// pending.txt: a line per array task, the ids of the variants it was given.
std::vector<std::vector<std::uint64_t>> submittedSlices(const StudyFolder& folder) {
    const fs::path file = slurmFolder(folder) / "pending.txt";
    std::vector<std::vector<std::uint64_t>> slices;
    if (!fs::is_regular_file(file)) return slices;
    std::istringstream in(io::readBookkeeping(file, 64u << 20));
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::vector<std::uint64_t> ids;
        std::uint64_t id = 0;
        while (words >> id) ids.push_back(id);
        slices.push_back(std::move(ids));
    }
    return slices;
}

namespace {

// The program that runs now, so that every array task runs the same one.
fs::path thisProgram() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    if (ec) throw ArgumentError("cannot tell where this rubicon program is (/proc/self/exe), for the array tasks to run it");
    return self;
}

std::chrono::milliseconds pollInterval() {
    if (const char* text = std::getenv("RUBICON_SLURM_POLL_SECONDS")) {
        char* end = nullptr;
        const double seconds = std::strtod(text, &end);
        if (end != text && *end == '\0' && seconds >= 0.1 && seconds <= 600) return std::chrono::milliseconds(static_cast<long>(seconds * 1000));
    }
    return std::chrono::seconds(2);
}

}  // namespace

int runOnSlurm(const Study& study, const StudyFolder& folder, const std::vector<Variant>& variants, const std::vector<fs::path>& inputs,
               const StudyOptions& options, TableOutputs* tables) {
    const std::vector<Variant> pending = missingVariants(folder, variants);
    if (pending.empty()) {
        if (!options.quiet) say("every variant has a result already; nothing to submit\n");
        return writeTables(study, folder, variants, inputs, options, tables);
    }
    // A job of this folder that is still queued or running would be given its variants twice.
    if (fs::is_regular_file(slurmFolder(folder) / "job-id")) {
        std::string earlier = io::readBookkeeping(slurmFolder(folder) / "job-id", 64);
        earlier.erase(earlier.find_last_not_of(" \n") + 1);
        if (!earlier.empty() && jobListed(earlier))
            throw io::OutputError(
                fmt::format("job {} of '{}' is still queued or running (squeue -j {}); wait for it to end, or stop it (scancel {}), "
                            "then run the study again",
                            earlier, printable(folder.path().string()), earlier, earlier));
    }
    const unsigned wanted = options.slurmOptions.arraySize ? options.slurmOptions.arraySize : kDefaultArraySize;
    const auto slices = static_cast<unsigned>(std::min<std::size_t>(wanted, pending.size()));
    const fs::path here = slurmFolder(folder);
    std::error_code ec;
    fs::create_directories(here, ec);
    if (ec) throw io::OutputError(fmt::format("cannot make '{}': {}", printable(here.string()), ec.message()));
    // Round robin, so that each slice has variants from all over the grid.
    std::vector<std::vector<std::uint64_t>> given(slices);
    for (std::size_t p = 0; p < pending.size(); ++p) given[p % slices].push_back(pending[p].id);
    std::string list = "# The variants each array task was given (line I: task I), by number; written by rubicon study --slurm\n";
    for (const auto& ids : given) list += fmt::format("{}\n", fmt::join(ids, " "));
    writeFileWhole(here / "pending.txt", list);
    JobScript job;
    job.name = "rubicon-study-" + study.name;
    job.program = thisProgram();
    job.study = fs::absolute(study.file).lexically_normal();
    job.folder = fs::absolute(folder.path()).lexically_normal();
    job.logs = fs::absolute(here).lexically_normal();
    job.slices = slices;
    const fs::path script = here / "job.sh";
    writeFileWhole(script, jobScript(job));
    ::chmod(script.c_str(), 0755);
    const std::string jobId = submitArray(fs::absolute(script), slices, options.slurmOptions);
    writeFileWhole(here / "job-id", jobId + "\n");
    if (!options.quiet)
        say("submitted job {}: {} variant{} in {} array task{} (the script: {})\n", jobId, pending.size(), pending.size() == 1 ? "" : "s", slices,
            slices == 1 ? "" : "s", printable(script.string()));
    if (options.noWait) {
        if (!options.quiet)
            say("when it has ended (squeue -j {} lists it no more): rubicon study --collect {}\n", jobId, printable(folder.path().string()));
        return kExitOk;
    }
    {
        ProgressBar bar(fmt::format("variants of {} on Slurm (job {})", study.name, jobId), !options.quiet);
        const auto interval = pollInterval();
        try {
            while (true) {
                bar.update(pending.size() - missingVariants(folder, pending).size(), pending.size());
                if (!jobListed(jobId)) break;
                for (auto slept = std::chrono::milliseconds(0); slept < interval; slept += std::chrono::milliseconds(100)) {
                    io::checkInterrupted();
                    std::this_thread::sleep_for(std::chrono::milliseconds(100));
                }
            }
        } catch (const io::Interrupted&) {
            complain(
                "rubicon study: stopped waiting; job {} goes on (scancel {} stops it); rubicon study --collect {} writes the table when it has "
                "ended\n",
                jobId, jobId, printable(folder.path().string()));
            throw;
        }
    }
    return writeTables(study, folder, variants, inputs, options, tables);
}

}  // namespace study_detail

}  // namespace rubicon::cli
