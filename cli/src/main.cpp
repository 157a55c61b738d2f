// rubicon: a simulator of robots in building construction (docs/cli.md).
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <map>

#include "audit_command.hpp"
#include "choice_option.hpp"
#include "completion.hpp"
#include "console.hpp"
#include "exit_codes.hpp"
#include "explain_command.hpp"
#include "generate_command.hpp"
#include "import_command.hpp"
#include "plan_commands.hpp"
#include "render_command.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/io/interrupt.hpp"
#include "rubicon/io/output.hpp"
#include "rubicon/render/render_error.hpp"
#include "steps_command.hpp"
#include "study_command.hpp"
#include "usage_errors.hpp"
#include "validate_command.hpp"
#include "view_command.hpp"

int main(int argc, char** argv) {
    using namespace rubicon::cli;
    // Named, so that usage says "rubicon", not the path it was started by.
    CLI::App app{"rubicon: turns construction task plans into collision-free robot motion, with time and cost", "rubicon"};
    ChoiceOptions choices;
    app.require_subcommand(1);
    app.fallthrough();  // global flags such as --quiet may follow the subcommand
    bool quiet = false;
    app.add_flag("-q,--quiet", quiet, "print only errors and the final summary");
    bool force = false;
    app.add_flag("--force", force, "replace an existing file of another kind, or write into a folder rubicon did not write (never over an input)");
    app.set_version_flag("--version", "rubicon " RUBICON_VERSION);

    std::vector<std::filesystem::path> validateFiles;
    std::filesystem::path validateRobot;
    CLI::App* validate = app.add_subcommand("validate", "check input files (task plans, robot files, behaviour scripts) without simulating");
    validate->add_option("files", validateFiles, "files to check")->required();
    validate->add_option("--robot", validateRobot, "the robot file to check behaviour scripts against")->check(CLI::ExistingFile);

    StepsOptions stepsOptions;
    CLI::App* steps = app.add_subcommand("steps", "try a step script: robots on a small site, one motion step at a time");
    steps->add_option("script", stepsOptions.script, "the step script (docs/step-scripts.md)")->required();
    steps->add_option("-o,--out", stepsOptions.outputDirectory, "folder for steps.csv and summary.txt")->required();

    SimulateOptions simulateOptions;
    CLI::App* simulate = app.add_subcommand("simulate", "simulate a task plan: every task's motion, time, cost and feasibility");
    simulate->add_option("plan", simulateOptions.plan, "the task plan (docs/task-plans.md)")->required();
    simulate->add_option("-o,--out", simulateOptions.outputDirectory, "folder for report.json, timeline.csv, summary.txt, replay.rbr")->required();
    simulate->add_flag("--json", simulateOptions.json, "print report.json instead of the summary");
    bool noReplay = false;
    simulate->add_flag("--no-replay", noReplay, "do not write replay.rbr");
    simulate->add_flag("--trace", simulateOptions.trace,
                       "also write trace.jsonl: every decision of every behaviour (docs/trace-format.md; `rubicon explain` reads it)");

    CheckOptions checkOptions;
    CLI::App* check = app.add_subcommand("check", "check every task's feasibility (reach, capacity, placement) without motion, fast");
    check->add_option("plan", checkOptions.plan, "the task plan")->required();
    check->add_flag("--json", checkOptions.json, "print the report as JSON");

    CompareOptions compareOptions;
    CLI::App* compare = app.add_subcommand("compare", "simulate plan variants and compare makespan, cost and rejected tasks");
    compare->add_option("plans", compareOptions.plans, "the task plans")->required();
    compare->add_option("--csv", compareOptions.csv, "also write the table to this CSV file");
    compare->add_option("-j,--jobs", compareOptions.jobs, "plans simulated at once (default: one per core)");

    GenerateOptions generateOptions;
    CLI::App* generate = app.add_subcommand("generate-building", "write the demonstration building's task plan (docs/demo-building.md)");
    generate->add_option("-o,--out", generateOptions.output, "the plan file to write")->required();
    rubicon::scenes::BuildingParameters& building = generateOptions.building;
    generate->add_option("--name", building.name, "the plan's name")->capture_default_str();
    generate->add_option("--stories", building.stories, "stories")->capture_default_str();
    generate->add_option("--units", building.unitsPerFloor, "units a floor")->capture_default_str();
    generate->add_option("--unit-width", building.unitWidth, "unit width, m (party wall to party wall)")->capture_default_str();
    generate->add_option("--unit-depth", building.unitDepth, "unit depth, m")->capture_default_str();
    generate->add_option("--story-height", building.storyHeight, "floor to floor, m")->capture_default_str();
    generate->add_option("--cranes", building.cranes, "tower cranes: 1 or 2")->capture_default_str();
    generate->add_option("--crew", building.crewASize, "people in the erection crew")->capture_default_str();
    generate->add_option("--grouting-crew", building.crewBSize, "people in the crew that stages pallets and grouts")->capture_default_str();
    generate->add_flag("--crew-per-crane", building.crewPerCrane, "with 2 cranes: a second erection crew for crane 2");
    generate->add_option("--crane", generateOptions.crane, "the cranes' robot file (default: the shipped tower crane)");
    generate->add_option("--tow-motor", generateOptions.towMotor, "the tow-motor's robot file (default: the shipped one)");
    using Order = rubicon::scenes::BuildingParameters::Order;
    choices.add<Order>(generate, "--order", building.order,
                       {{"farthest-first", Order::farthest_first}, {"along-the-building", Order::along_the_building}},
                       "the order each floor's pieces go up in", "farthest-first");

    RenderCommandOptions renderOptions;
    CLI::App* renderCommand = app.add_subcommand("render", "pictures of a simulated run: MP4 video, stills of a task's phases, an overview");
    renderCommand->add_option("run", renderOptions.run, "the folder `rubicon simulate` wrote (report.json, replay.rbr)")
        ->required()
        ->check(CLI::ExistingDirectory);
    renderCommand->add_option("--video", renderOptions.video, "write the construction sequence as MP4 (H.264) to this file");
    renderCommand->add_option("--stills", renderOptions.stillsTask, "write a PNG at the start and at each phase's end of this task into RUN/stills/");
    renderCommand->add_flag("--overview", renderOptions.overview, "write RUN/stills/overview.png: the finished building");
    auto addPictureOptions = [&choices](CLI::App* command, rubicon::render::PictureOptions& picture) {
        command->add_option("--width", picture.width, "picture width, pixels (even)")->capture_default_str();
        command->add_option("--height", picture.height, "picture height, pixels (even)")->capture_default_str();
        using rubicon::render::CameraPreset;
        choices.add<CameraPreset>(
            command, "--camera", picture.camera,
            {{"overview", CameraPreset::overview}, {"operator", CameraPreset::crane_operator}, {"follow", CameraPreset::follow_load}},
            "overview, operator (from the crane's cab) or follow (the load)", "overview");
        command->add_flag("--fast", picture.fast, "without the robots: the paper's fast play");
        addOffFlag(command, "--no-grid", picture.grid, "no grid on the ground");
        command->add_option("--grid-spacing", picture.gridSpacing, "metres between grid lines")->capture_default_str();
        addOffFlag(command, "--no-overlay", picture.overlay,
                   "no overlay (process time, progress, tasks), title card or close-up of the load: the scene alone");
        using rubicon::render::GlBackend;
        choices.add<GlBackend>(command, "--gl", picture.backend,
                               {{"auto", GlBackend::automatic}, {"osmesa", GlBackend::osmesa}, {"egl", GlBackend::egl}},
                               "the offscreen GL: auto, osmesa or egl", "auto");
    };
    addPictureOptions(renderCommand, renderOptions.settings.picture);
    renderCommand->add_option("--fps", renderOptions.settings.fps, "video frames a second")->capture_default_str();
    renderCommand->add_option("--speed", renderOptions.settings.speed, "simulated seconds a second of video")->capture_default_str();
    renderCommand->add_option("--from-task", renderOptions.settings.fromTask, "start the video where this task starts");
    renderCommand->add_option("--to-task", renderOptions.settings.toTask, "end the video where this task ends");
    std::vector<std::pair<std::string, std::string>> presets;
    for (const std::string& preset : kX264Presets) presets.emplace_back(preset, preset);
    choices.add<std::string>(renderCommand, "--preset", renderOptions.settings.preset, presets, "libx264 speed preset (faster: bigger)",
                             renderOptions.settings.preset);
    renderCommand->add_option("--crf", renderOptions.settings.crf, "libx264 quality (lower: better, bigger)")->capture_default_str();

    ExportCommandOptions exportOptions;
    bool exportFast = false;
    CLI::App* exportCommand =
        app.add_subcommand("export", "export a simulated run: as glTF 2.0 (.glb) with its animation, or its schedule as MS Project XML and CSV");
    exportCommand->add_option("run", exportOptions.run, "the folder `rubicon simulate` wrote")->required()->check(CLI::ExistingDirectory);
    exportCommand->add_option("--gltf", exportOptions.gltf, "the .glb file to write");
    exportCommand->add_option("--msproject", exportOptions.schedule.msproject, "write the simulated schedule as MS Project XML (MSPDI) to this file");
    exportCommand->add_option("--csv", exportOptions.schedule.csv, "write the simulated schedule as CSV to this file");
    exportCommand->add_option(
        "--start", exportOptions.schedule.start,
        fmt::format("with --msproject or --csv: the date and time the schedule starts, YYYY-MM-DDThh:mm (default {})", kDefaultExportStart));
    exportCommand->add_option("--speed", exportOptions.gltfOptions.speed, "simulated seconds a second of animation")->capture_default_str();
    exportCommand->add_flag("--fast", exportFast, "without the robots");

    simulate->add_option("--video", simulateOptions.video, "also render the run as MP4 to this file (as `rubicon render OUTDIR --video`)");
    simulate->add_option("--speed", simulateOptions.videoSettings.speed, "with --video: simulated seconds a second of video")->capture_default_str();

    ViewCommandOptions viewOptions;
    CLI::App* viewCommand = app.add_subcommand("view", "write an interactive viewer of a simulated run: RUN/viewer/index.html (docs/viewer.md)");
    viewCommand->add_option("run", viewOptions.run, "the folder `rubicon simulate` wrote (report.json, replay.rbr)")
        ->required()
        ->check(CLI::ExistingDirectory);
    viewCommand->add_option("-o,--out", viewOptions.folder, "the viewer's folder (default: RUN/viewer)");
    ReportCommandOptions reportOptions;
    CLI::App* reportCommand = app.add_subcommand("report", "write a simulated run's HTML report: RUN/report.html (docs/viewer.md)");
    reportCommand->add_option("run", reportOptions.run, "the folder `rubicon simulate` wrote (report.json)")
        ->required()
        ->check(CLI::ExistingDirectory);
    reportCommand->add_option("-o,--out", reportOptions.file, "the HTML file (default: RUN/report.html)");
    ExplainOptions explainOptions;
    CLI::App* explainCommand =
        app.add_subcommand("explain", "print why a task's robot moved as it did, from a run simulated with --trace (docs/trace-format.md)");
    explainCommand->add_option("run", explainOptions.run, "the folder `rubicon simulate --trace` wrote")->required();
    explainCommand->add_option("task", explainOptions.task, "the id of one of its plan's tasks")->required();
    AuditOptions auditOptions;
    CLI::App* auditCommand =
        app.add_subcommand("audit", "re-check a simulated run as its replay shows it, at fine sub-steps: every penetration (docs/audit.md)");
    auditCommand->add_option("run", auditOptions.run, "the folder `rubicon simulate` wrote (replay.rbr)")->required();
    auditCommand->add_option("--tolerance", auditOptions.toleranceMm, "penetrations deeper than this are reported, mm")->capture_default_str();
    auditCommand->add_option("--resolution", auditOptions.resolutionMm, "no point moves farther than this between two samples, mm")
        ->capture_default_str();
    auditCommand->add_flag("--json", auditOptions.json, "print the findings as one JSON object");
    bool simulateViewer = false;
    simulate->add_flag("--viewer", simulateViewer, "also write the interactive viewer into OUTDIR/viewer (as `rubicon view OUTDIR`)");
    bool simulateReport = false;
    simulate->add_flag("--report", simulateReport, "also write OUTDIR/report.html (as `rubicon report OUTDIR`)");

    ImportOptions importOptions;
    CLI::App* importCommand = addImportCommand(app, choices, importOptions);
    StudyOptions studyOptions;
    CLI::App* studyCommand = addStudyCommand(app, studyOptions);

    std::string helpTopic;
    CLI::App* helpCommand = app.add_subcommand("help", "list the commands, or print one command's options: rubicon help simulate");
    helpCommand->add_option("command", helpTopic, "the command");
    std::string completionShell;
    CLI::App* completionCommand =
        app.add_subcommand("completion", "print a shell completion script: source <(rubicon completion bash) (docs/cli.md)");
    choices.add<std::string>(completionCommand, "shell", completionShell, {{"bash", "bash"}}, "the shell", "")->required();

    rubicon::io::installInterruptHandlers();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return reportUsageError(app, e, std::vector<std::string>(argv + std::min(argc, 1), argv + argc));
    }
    if (*helpCommand) {
        if (helpTopic.empty()) {
            // Not app.help(): that would describe the parsed command, `help` itself.
            out(app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal));
        } else {
            const std::vector<std::string> commands = commandNames(app);
            if (std::find(commands.begin(), commands.end(), helpTopic) == commands.end()) {
                complain("rubicon help: {}\n", unknownCommandMessage(app, helpTopic));
                return kExitBadInput;
            }
            out(app.get_subcommand(helpTopic)->help(app.get_name()));
        }
        return outputFailed() ? kExitBadInput : kExitOk;
    }
    if (*completionCommand) {
        out(bashCompletion(app, choices, {{"help", commandNames(app)}, {"completion", {"bash"}}}));
        return outputFailed() ? kExitBadInput : kExitOk;
    }
    const int status = [&]() -> int {
        try {
            if (*validate) return runValidate(validateFiles, validateRobot, quiet);
            if (*steps) {
                stepsOptions.quiet = quiet;
                stepsOptions.force = force;
                return runSteps(stepsOptions);
            }
            if (*simulate) {
                simulateOptions.quiet = quiet;
                simulateOptions.force = force;
                simulateOptions.replay = !noReplay;
                simulateOptions.viewer = simulateViewer;
                simulateOptions.report = simulateReport;
                return runSimulate(simulateOptions);
            }
            if (*renderCommand) {
                renderOptions.quiet = quiet;
                renderOptions.force = force;
                return runRender(renderOptions);
            }
            if (*exportCommand) {
                exportOptions.gltfOptions.robots = !exportFast;
                exportOptions.quiet = quiet;
                exportOptions.force = force;
                return runExport(exportOptions);
            }
            if (*viewCommand) {
                viewOptions.quiet = quiet;
                viewOptions.force = force;
                return runView(viewOptions);
            }
            if (*reportCommand) {
                reportOptions.quiet = quiet;
                reportOptions.force = force;
                return runReport(reportOptions);
            }
            if (*explainCommand) return runExplain(explainOptions);
            if (*auditCommand) {
                auditOptions.quiet = quiet;
                return runAudit(auditOptions);
            }
            if (*generate) {
                generateOptions.quiet = quiet;
                generateOptions.force = force;
                return runGenerateBuilding(generateOptions);
            }
            if (*importCommand) {
                importOptions.quiet = quiet;
                importOptions.force = force;
                return runImport(importOptions);
            }
            if (*studyCommand) {
                studyOptions.quiet = quiet;
                studyOptions.force = force;
                return runStudy(studyOptions);
            }
            if (*check) {
                checkOptions.quiet = quiet;
                return runCheck(checkOptions);
            }
            if (*compare) {
                compareOptions.quiet = quiet;
                compareOptions.force = force;
                return runCompare(compareOptions);
            }
        } catch (const rubicon::InputError& e) {
            err(e.diagnostics().formatAll());
            return kExitBadInput;
        } catch (const rubicon::render::RenderError& e) {
            complain("rubicon: {}\n", rubicon::printable(e.what()));
            return kExitBadInput;
        } catch (const rubicon::io::OutputError& e) {
            complain("rubicon: {}\n", rubicon::printable(e.what()));
            return kExitBadInput;
        } catch (const ArgumentError& e) {
            complain("rubicon {}: {}\n", app.get_subcommands().empty() ? std::string("") : app.get_subcommands().front()->get_name(),
                     rubicon::printable(e.what()));
            return kExitBadInput;
        } catch (const rubicon::io::Interrupted& e) {
            complain("rubicon: {}; nothing was written, and what was there is as it was\n", e.what());
            return 128 + e.signal;
        } catch (const std::exception& e) {
            complain("rubicon: internal error: {}\nPlease report this with the input files.\n", rubicon::printable(e.what()));
            return kExitInternalError;
        }
        return kExitOk;
    }();
    // What could not be printed to standard output was not delivered: that is a failure too.
    if (outputFailed() && status < kExitBadInput) {
        err("rubicon: cannot write to standard output\n");
        return kExitBadInput;
    }
    return status;
}
