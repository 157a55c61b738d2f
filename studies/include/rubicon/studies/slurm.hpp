#pragma once
// A study on a Slurm cluster (docs/studies.md, "On Slurm"): rubicon writes a job script into the
// results folder and submits it as a job array with Slurm's own sbatch; each array task runs
// `rubicon study STUDY -o OUT --slice I/N` of the same program on the same (shared) folder. Slurm
// is an external program, never linked: rubicon runs sbatch and squeue as a user would.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace rubicon::studies {

// Slurm cannot be used from here: its programs are missing or its controller does not answer. The
// message says what to run.
struct SlurmUnreachable : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct SlurmOptions {
    std::string partition;                // --partition (empty: the cluster's default)
    std::string timeLimit;                // --time, as sbatch takes it ("30", "1:00:00")
    unsigned arraySize = 0;               // array tasks (0: one per variant, at most kDefaultArraySize)
    std::vector<std::string> sbatchArgs;  // passed to sbatch as they are
};

inline constexpr unsigned kDefaultArraySize = 32;

struct ProgramRun {
    int status = -1;  // the exit status; -1 when it could not start or was stopped at the deadline
    std::string out, err;
};
// Runs a program found on PATH with these arguments (no shell), its output captured; stopped after
// `deadline`.
ProgramRun runProgram(const std::vector<std::string>& arguments, std::chrono::seconds deadline);

// Throws SlurmUnreachable unless sbatch and squeue are on PATH and the controller answers.
void requireSlurm();

struct JobScript {
    std::string name;               // the job's name
    std::filesystem::path program;  // this rubicon, absolute
    std::filesystem::path study;    // the study file, absolute
    std::filesystem::path folder;   // the results folder, absolute
    std::filesystem::path logs;     // where each array task's output goes, absolute
    unsigned slices = 1;
};
std::string jobScript(const JobScript& job);

// Submits the script as an array of `slices` tasks; returns the job's id. Throws SlurmUnreachable
// with sbatch's message when it refuses.
std::string submitArray(const std::filesystem::path& script, unsigned slices, const SlurmOptions& options);

// Whether squeue still lists the job (pending or running).
bool jobListed(const std::string& jobId);

}  // namespace rubicon::studies
