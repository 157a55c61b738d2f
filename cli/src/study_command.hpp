#pragma once
// rubicon study (docs/studies.md): every variant of a study, here on all cores or as a Slurm job
// array, into one results folder and one table.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "rubicon/io/output.hpp"
#include "rubicon/studies/slurm.hpp"
#include "rubicon/studies/study_file.hpp"
#include "rubicon/studies/study_folder.hpp"
#include "rubicon/studies/variants.hpp"

namespace rubicon::cli {

struct StudyOptions {
    std::filesystem::path study;     // the study file
    std::filesystem::path out;       // the results folder (-o)
    std::filesystem::path collect;   // --collect OUT: only the table, from the results there
    unsigned jobs = 0;               // variants simulated at once (0: one per core)
    std::string slice;               // "I/N": what one array task runs
    std::int64_t printVariant = -1;  // --print-variant ID: print that variant's plan, run nothing
    bool slurm = false;
    bool noWait = false;
    studies::SlurmOptions slurmOptions;
    bool quiet = false;
    bool force = false;
};

// Adds `study` and its options to the command line.
CLI::App* addStudyCommand(CLI::App& app, StudyOptions& options);

int runStudy(const StudyOptions& options);

// What the local run and the Slurm run share (study_command.cpp, study_slurm.cpp).
namespace study_detail {
// The variants with no result in the folder.
std::vector<studies::Variant> missingVariants(const studies::StudyFolder& folder, const std::vector<studies::Variant>& variants);
// The table's files, declared to the output policy (checked, staged) before any work.
struct TableOutputs {
    TableOutputs(const studies::StudyFolder& folder, const std::vector<std::filesystem::path>& inputs, bool force);
    io::OutputTransaction transaction;
    std::filesystem::path csv, json, page;
};
// Writes study.csv, study.json and study.html when every variant has a result (to `tables`, or to
// outputs declared now); otherwise says which have none (with the array task that was to make
// each, where a Slurm job was) and returns 1.
int writeTables(const studies::Study& study, const studies::StudyFolder& folder, const std::vector<studies::Variant>& variants,
                const std::vector<std::filesystem::path>& inputs, const StudyOptions& options, TableOutputs* tables);
// Submits the variants that have no result as a job array and, unless --no-wait, waits for it
// and writes the table (study_slurm.cpp).
int runOnSlurm(const studies::Study& study, const studies::StudyFolder& folder, const std::vector<studies::Variant>& variants,
               const std::vector<std::filesystem::path>& inputs, const StudyOptions& options, TableOutputs* tables);
// OUT/slurm, where the job script, the list of what it runs and each array task's log go.
std::filesystem::path slurmFolder(const studies::StudyFolder& folder);
// The variants an array task was given, by slice, from OUT/slurm/pending.txt (empty: no job).
std::vector<std::vector<std::uint64_t>> submittedSlices(const studies::StudyFolder& folder);
}  // namespace study_detail

}  // namespace rubicon::cli
