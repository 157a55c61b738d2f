#include "study_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "console.hpp"
#include "exit_codes.hpp"
#include "outputs.hpp"
#include "progress_bar.hpp"
#include "render_command.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/io/input_file.hpp"
#include "rubicon/io/interrupt.hpp"
#include "rubicon/io/output.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/studies/figures.hpp"
#include "rubicon/studies/study_table.hpp"

namespace rubicon::cli {

namespace fs = std::filesystem;
using namespace studies;

CLI::App* addStudyCommand(CLI::App& app, StudyOptions& options) {
    CLI::App* command =
        app.add_subcommand("study", "run every variant of a study (a base plan and the axes that vary), here or on Slurm, into one table");
    command->add_option("study", options.study, "the study file (docs/studies.md)");
    command->add_option("-o,--out", options.out, "the results folder: variants/, study.csv, study.json, study.html");
    command->add_option("-j,--jobs", options.jobs, "variants simulated at once (default: one per core)");
    command->add_option("--collect", options.collect, "write the table of the results folder OUT (after a Slurm job), run nothing");
    command->add_option("--slice", options.slice, "I/N: run slice I of N of the variants without a result (what each Slurm array task runs)");
    command->add_option("--print-variant", options.printVariant, "print the plan of the variant with this number (v000012: 12), run nothing");
    command->add_flag("--slurm", options.slurm, "submit the variants without a result as a Slurm job array, wait for it, and write the table");
    command->add_flag("--no-wait", options.noWait, "with --slurm: return once the job is submitted (then rubicon study --collect OUT)");
    command->add_option("--partition", options.slurmOptions.partition, "with --slurm: the partition to submit to");
    command->add_option("--time-limit", options.slurmOptions.timeLimit, "with --slurm: each array task's time limit, as sbatch --time takes it");
    command->add_option("--array-size", options.slurmOptions.arraySize,
                        fmt::format("with --slurm: array tasks to share the variants among (default: one a variant, at most {})", kDefaultArraySize));
    command->add_option("--sbatch-arg", options.slurmOptions.sbatchArgs, "with --slurm: an argument passed to sbatch as it is (repeatable)")
        ->allow_extra_args(false);
    return command;
}

namespace study_detail {

std::vector<Variant> missingVariants(const StudyFolder& folder, const std::vector<Variant>& variants) {
    std::vector<Variant> missing;
    for (const Variant& v : variants)
        if (!folder.has(v.id)) missing.push_back(v);
    return missing;
}

TableOutputs::TableOutputs(const StudyFolder& folder, const std::vector<fs::path>& inputs, bool force) : transaction(inputSet(inputs), force) {
    csv = transaction.file({folder.path() / "study.csv", "the table (study.csv)", isStudyCsv});
    json = transaction.file({folder.path() / "study.json", "the table (study.json)", isStudyJson});
    page = transaction.file({folder.path() / "study.html", "the page (study.html)", isStudyPage});
}

int writeTables(const Study& study, const StudyFolder& folder, const std::vector<Variant>& variants, const std::vector<fs::path>& inputs,
                const StudyOptions& options, TableOutputs* tables) {
    std::vector<StudyRow> rows;
    std::vector<std::uint64_t> missing;
    for (const Variant& v : variants) {
        if (auto result = folder.read(v.id)) rows.push_back({v, std::move(*result)});
        else missing.push_back(v.id);
    }
    if (!missing.empty()) {
        const auto slices = submittedSlices(folder);
        std::map<std::size_t, std::vector<std::string>> byTask;
        std::vector<std::string> unsubmitted;
        for (std::uint64_t id : missing) {
            bool found = false;
            for (std::size_t task = 0; task < slices.size() && !found; ++task)
                if (std::find(slices[task].begin(), slices[task].end(), id) != slices[task].end()) {
                    byTask[task].push_back(variantName(id));
                    found = true;
                }
            if (!found) unsubmitted.push_back(variantName(id));
        }
        for (const auto& [task, names] : byTask)
            complain("rubicon study: array task {} (its log: {}) left {} variant{} without a result: {}\n", task,
                     printable((slurmFolder(folder) / fmt::format("task-{}.log", task)).string()), names.size(), names.size() == 1 ? "" : "s",
                     fmt::join(names, ", "));
        if (!unsubmitted.empty())
            complain("rubicon study: {} variant{} have no result: {}\n", unsubmitted.size(), unsubmitted.size() == 1 ? "" : "s",
                     fmt::join(unsubmitted, ", "));
        complain(
            "rubicon study: the table is not written until every variant has a result; run the study again (with --slurm to resubmit) "
            "and it does only these\n");
        return kExitRejected;
    }
    std::optional<TableOutputs> declaredNow;
    if (!tables) tables = &declaredNow.emplace(folder, inputs, options.force);
    tables->transaction.write(tables->csv, studyCsv(study, rows));
    tables->transaction.write(tables->json, studyJson(study, rows));
    tables->transaction.write(tables->page, studyPage(study, rows));
    tables->transaction.commit();
    if (!options.quiet)
        say("wrote {}: study.csv, study.json, study.html ({} variant{})\n", printable(folder.path().string()), rows.size(),
            rows.size() == 1 ? "" : "s");
    return kExitOk;
}

}  // namespace study_detail

namespace {

using namespace study_detail;

// "I/N" with 0 <= I < N.
std::pair<std::size_t, std::size_t> parseSlice(const std::string& text) {
    std::size_t i = 0, n = 0;
    const auto slash = text.find('/');
    auto number = [](std::string_view s, std::size_t& value) {
        auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
        return !s.empty() && ec == std::errc() && end == s.data() + s.size();
    };
    if (slash == std::string::npos || !number(std::string_view(text).substr(0, slash), i) || !number(std::string_view(text).substr(slash + 1), n) ||
        n == 0 || i >= n)
        throw ArgumentError(fmt::format("--slice '{}': expected I/N with 0 <= I < N, e.g. 0/4", printable(text)));
    return {i, n};
}

unsigned workers(unsigned asked, std::size_t work) {
    return std::max(1u, std::min<unsigned>(asked ? asked : std::thread::hardware_concurrency(), static_cast<unsigned>(work)));
}

// Runs job(i) for every i below `count` on `jobs` threads (this one among them).
template <class Job>
void inParallel(std::size_t count, unsigned jobs, Job job) {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i = next++; i < count; i = next++) job(i);
    };
    std::vector<std::thread> threads;
    for (unsigned j = 1; j < jobs; ++j) threads.emplace_back(worker);
    worker();
    for (auto& t : threads) t.join();
}

// Every variant loaded by the plan loader before anything is simulated or written; an error an
// axis value causes is told once, at the value, however many variants take it.
void checkVariants(const VariantMaker& maker, const std::vector<Variant>& variants, unsigned jobs) {
    std::vector<std::optional<InputError>> errors(variants.size());
    inParallel(variants.size(), workers(jobs, variants.size()), [&](std::size_t i) {
        try {
            (void)maker.load(variants[i]);
        } catch (const InputError& e) {
            errors[i] = e;
        }
    });
    Diagnostics all;
    std::map<std::string, bool> told;
    for (const auto& error : errors) {
        if (error) {
            for (const Diagnostic& d : error->diagnostics().all()) {
                const std::string key = d.where.describe() + d.message.substr(0, d.message.find(" (in variant "));
                if (told.emplace(key, true).second) {
                    if (d.severity == Severity::error) all.error(d.where, d.message);
                    else if (d.severity == Severity::note) all.note(d.where, d.message);
                }
            }
        }
    }
    if (all.hasErrors()) throw InputError(std::move(all));
}

// Simulates each variant, `jobs` at once, each in its own world; writes each result as it ends.
int simulateVariants(const Study& study, const VariantMaker& maker, const StudyFolder& folder, const std::vector<Variant>& pending,
                     const StudyOptions& options) {
    std::vector<std::exception_ptr> failures(pending.size());
    std::exception_ptr interrupted;
    std::mutex failing;
    {
        ProgressBar bar(fmt::format("variants of {}", study.name), !options.quiet);
        bar.update(0, pending.size());
        std::atomic<std::size_t> done{0};
        // Each variant its own plan and its own world (one Bullet world a thread).
        inParallel(pending.size(), workers(options.jobs, pending.size()), [&](std::size_t i) {
            try {
                io::checkInterrupted();
                const scenes::TaskPlan plan = maker.load(pending[i]);
                scenes::SimulationOptions simulation;
                simulation.recordReplay = false;
                simulation.checkpoint = [] { io::checkInterrupted(); };
                const scenes::SimulationResult result = scenes::simulate(plan, simulation);
                folder.write({pending[i].id, collectFigures(study, plan, result)});
                bar.update(++done, pending.size());
            } catch (const io::Interrupted&) {
                const std::lock_guard lock(failing);
                interrupted = std::current_exception();
            } catch (...) {
                failures[i] = std::current_exception();
            }
        });
    }
    if (interrupted) {
        complain("rubicon study: stopped; the variants that ended are kept in {}, and a rerun does only the rest\n",
                 printable((folder.path() / kVariantsFolder).string()));
        std::rethrow_exception(interrupted);
    }
    int status = kExitOk;
    for (std::size_t i = 0; i < pending.size(); ++i) {
        if (!failures[i]) continue;
        try {
            std::rethrow_exception(failures[i]);
        } catch (const std::exception& e) {
            complain("rubicon study: {} failed: {}\n", variantName(pending[i].id), printable(e.what()));
        }
        status = kExitInternalError;
    }
    return status;
}

std::vector<Variant> sliceOf(const Study& study, const StudyFolder& folder, const std::vector<Variant>& variants, const std::string& sliceText) {
    const auto [index, count] = parseSlice(sliceText);
    std::vector<Variant> listed = variants;
    const auto slices = submittedSlices(folder);
    if (!slices.empty()) {
        if (slices.size() != count)
            throw ArgumentError(fmt::format("--slice {}: the job in {} was submitted in {} slices", printable(sliceText),
                                            printable(slurmFolder(folder).string()), slices.size()));
        listed.clear();
        for (std::uint64_t id : slices[index]) listed.push_back(variantOf(study, id));
        return listed;
    }
    std::vector<Variant> mine;
    for (std::size_t p = index; p < listed.size(); p += count) mine.push_back(listed[p]);
    return mine;
}

int collect(const StudyOptions& options) {
    if (!options.study.empty() || !options.out.empty() || options.slurm)
        throw ArgumentError("--collect OUT takes no study file, -o or --slurm: the folder knows its study");
    io::InputLog read;
    const fs::path studyFile = StudyFolder::studyFileOf(options.collect);
    const Study study = loadStudy(studyFile);
    const StudyFolder folder(options.collect, study);  // the study file must still be the one it was made with
    TableOutputs tables(folder, read.paths(), options.force);
    return writeTables(study, folder, studyVariants(study), read.paths(), options, &tables);
}

int runStudyHere(const StudyOptions& options) {
    if (!options.collect.empty()) return collect(options);
    if (options.study.empty()) throw ArgumentError("give the study file (rubicon study STUDY.yaml -o OUT), or --collect OUT");
    if (options.out.empty() && options.printVariant < 0) throw ArgumentError("give the results folder: -o OUT");
    if (options.noWait && !options.slurm) throw ArgumentError("--no-wait is for --slurm");
    if (options.slurm && !options.slice.empty()) throw ArgumentError("--slice is what each array task of --slurm runs; give one of them");
    io::InputLog read;
    const Study study = loadStudy(options.study);
    const VariantMaker maker(study);
    if (options.printVariant >= 0) {
        const auto id = static_cast<std::uint64_t>(options.printVariant);
        if (id >= gridSize(study))
            throw ArgumentError(fmt::format("the study has no variant {}: its grid has {} (0 to {})", id, gridSize(study), gridSize(study) - 1));
        out(maker.text(variantOf(study, id)));
        return kExitOk;
    }
    const StudyFolder folder(options.out, study, options.force);
    // The base plan alone first: its own errors are told in its own file.
    for (const fs::path& base : study.bases) (void)scenes::loadTaskPlan(base);
    const std::vector<Variant> variants = studyVariants(study);
    const std::vector<Variant> mine = options.slice.empty() ? variants : sliceOf(study, folder, variants, options.slice);
    if (options.slurm) requireSlurm();
    checkVariants(maker, missingVariants(folder, mine), options.jobs);
    // The table's files are checked before any work where the folder is there already (where it
    // is not, nothing in it can be an input or a device): an array task writes none.
    std::optional<TableOutputs> tables;
    const bool wanted = options.slice.empty() && !(options.slurm && options.noWait);
    if (wanted && fs::exists(options.out)) tables.emplace(folder, read.paths(), options.force);
    folder.prepare();
    if (wanted && !tables) tables.emplace(folder, read.paths(), options.force);
    TableOutputs* declared = tables ? &*tables : nullptr;
    if (options.slurm) return runOnSlurm(study, folder, variants, read.paths(), options, declared);
    const std::vector<Variant> pending = missingVariants(folder, mine);
    if (!options.quiet && pending.size() < mine.size())
        say("{} of {} variants have a result already in {}; running the other {}\n", mine.size() - pending.size(), mine.size(),
            printable(options.out.string()), pending.size());
    const int status = pending.empty() ? kExitOk : simulateVariants(study, maker, folder, pending, options);
    if (status != kExitOk || !options.slice.empty()) return status;
    return writeTables(study, folder, variants, read.paths(), options, declared);
}

}  // namespace

int runStudy(const StudyOptions& options) {
    try {
        return runStudyHere(options);
    } catch (const SlurmUnreachable& e) {
        complain("rubicon study: {}\n", printable(e.what()));
        return kExitBadInput;
    }
}

}  // namespace rubicon::cli
