#include "import_command.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "console.hpp"
#include "exit_codes.hpp"
#include "outputs.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/interchange/plan_writer.hpp"
#include "rubicon/io/output.hpp"

namespace rubicon::cli {

namespace fs = std::filesystem;

CLI::App* addImportCommand(CLI::App& app, ChoiceOptions& choices, ImportOptions& options) {
    CLI::App* command = app.add_subcommand("import", "write a task plan from another program's file: a CSV table of components (docs/import.md)");
    choices.add<std::string>(command, "format", options.format, {{"csv", "csv"}}, "the file's format", "")->required();
    command->add_option("file", options.csv.table, "the table of components (docs/import.md)")->required();
    command->add_option("--base", options.csv.base, "the plan whose site, agents, keep-out zones, components and tasks the plan takes")->required();
    command->add_option("-o,--out", options.csv.output, "the plan file to write")->required();
    command->add_option("--delivery-areas", options.csv.deliveryAreas, "a CSV table of named delivery areas (name,x,y,z,yaw) the rows may name");
    command->add_option("--units", options.csv.units, "units of the columns whose header gives none, e.g. mm,t,min (default: m,deg,s,kg,kg_m3)");
    return command;
}

int runImport(const ImportOptions& options) {
    // The output is checked, and its folders made, before any work: the plan is checked where it
    // will be, so that what it names relative to its folder is found.
    io::InputSet given;
    for (const fs::path& input : {options.csv.table, options.csv.base, options.csv.deliveryAreas})
        if (!input.empty()) given.add(input);
    io::OutputTransaction outputs(std::move(given), options.force);
    const fs::path staged =
        outputs.file({options.csv.output, "the plan (-o)", [](std::string_view b) { return b.starts_with(interchange::kImportedPlanHeading); },
                      /*stream=*/true});
    interchange::CsvImport imported;
    io::InputLog read;  // the robot files, scripts and meshes the plan names, read while it is checked
    try {
        imported = interchange::importCsv(options.csv);
    } catch (const std::invalid_argument& e) {
        complain("rubicon import: --units: {}\n", printable(e.what()));
        return kExitBadInput;
    }
    if (!imported.warnings.all().empty()) err(imported.warnings.formatAll());
    if (const auto input = inputSet(read.paths()).sameFileAs(options.csv.output))
        throw io::OutputError(
            fmt::format("the plan (-o) '{}' is an input of this command (the same file as '{}'); rubicon never writes over its inputs",
                        options.csv.output.string(), input->string()));
    outputs.write(staged, imported.plan);
    outputs.commit();
    if (!options.quiet)
        say("wrote {}: {} components and their tasks on {} floor{}\n", printable(options.csv.output.string()), imported.components, imported.floors,
            imported.floors == 1 ? "" : "s");
    return kExitOk;
}

}  // namespace rubicon::cli
