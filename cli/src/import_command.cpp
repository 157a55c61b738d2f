#include "import_command.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "console.hpp"
#include "exit_codes.hpp"
#include "outputs.hpp"
#include "render_command.hpp"
#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/interchange/plan_writer.hpp"
#include "rubicon/io/output.hpp"
#include "shipped_data.hpp"

namespace rubicon::cli {

namespace fs = std::filesystem;

CLI::App* addImportCommand(CLI::App& app, ChoiceOptions& choices, ImportOptions& options) {
    CLI::App* command = app.add_subcommand(
        "import", "write a task plan from another program's file: a CSV table of components, or an IFC building model (docs/import.md)");
    choices.add<std::string>(command, "format", options.format, {{"csv", "csv"}, {"ifc", "ifc"}}, "the file's format", "")->required();
    command->add_option("file", options.csv.table, "the table of components, or the IFC model (docs/import.md)")->required();
    command->add_option(
        "--base", options.csv.base,
        "the plan whose site, agents, keep-out zones, components and tasks the plan takes (required for csv; for ifc, without it a site and a "
        "crane are made from the model)");
    command->add_option("-o,--out", options.csv.output, "the plan file to write")->required();
    command->add_option("--delivery-areas", options.csv.deliveryAreas, "csv: a CSV table of named delivery areas (name,x,y,z,yaw) the rows may name");
    command->add_option("--units", options.csv.units, "csv: units of the columns whose header gives none, e.g. mm,t,min (default: m,deg,s,kg,kg_m3)");
    command->add_option("--site", options.ifc.site, "ifc: a side file (YAML): delivery area, crane, densities, kinds and storeys, order");
    command->add_flag("--allow-partial", options.ifc.allowPartial,
                      "ifc: import the rest when elements cannot be (their bodies not closed solids), naming each left out");
    return command;
}

namespace {

// The options of one format given with the other: told, not ignored.
void checkFormatOptions(const ImportOptions& options) {
    const bool ifc = options.format == "ifc";
    if (!ifc && options.csv.base.empty()) throw ArgumentError("import csv needs --base PLAN.yaml: the plan whose site and agents the plan takes");
    if (ifc && !options.csv.deliveryAreas.empty()) throw ArgumentError("--delivery-areas is for import csv; for ifc, give 'delivery' in --site");
    if (ifc && !options.csv.units.empty()) throw ArgumentError("--units is for import csv; an IFC model states its own units");
    if (!ifc && !options.ifc.site.empty()) throw ArgumentError("--site is for import ifc");
    if (!ifc && options.ifc.allowPartial) throw ArgumentError("--allow-partial is for import ifc");
}

int runIfcImport(const ImportOptions& options) {
    interchange::IfcImportOptions ifc = options.ifc;
    ifc.model = options.csv.table;
    ifc.base = options.csv.base;
    ifc.output = options.csv.output;
    ifc.shippedData = shippedDataFolder();
    io::InputSet given;
    for (const fs::path& input : {ifc.model, ifc.base, ifc.site})
        if (!input.empty()) given.add(input);
    // The plan and its mesh folder are one output: both or neither.
    io::OutputTransaction outputs(std::move(given), options.force);
    const fs::path staged = outputs.file(
        {ifc.output, "the plan (-o)", [](std::string_view b) { return b.starts_with(interchange::kImportedIfcPlanHeading); }, /*stream=*/false});
    const fs::path meshFolder = fs::absolute(ifc.output).parent_path() / interchange::ifcMeshFolderName(ifc.output);
    io::StagedFolder& meshes = outputs.folder({meshFolder, "the plan's meshes", "ifc-meshes"});
    const interchange::IfcImport imported = interchange::importIfc(ifc, [&](const std::vector<interchange::IfcMeshFile>& files) {
        for (const interchange::IfcMeshFile& file : files) meshes.write(file.name, file.text);
        return meshes.staging();
    });
    if (!imported.warnings.all().empty()) err(imported.warnings.formatAll());
    meshes.seal();
    outputs.write(staged, imported.plan);
    outputs.commit();
    if (!options.quiet) {
        std::size_t units = 0;
        std::string kinds;
        for (const auto& [kind, count] : imported.unitsByKind)
            units += count, kinds += fmt::format("{}{} {}", kinds.empty() ? "" : ", ", count, kind);
        say("wrote {} and {}/: {} lift units ({}) and their crane tasks on {} storey{}\n", printable(ifc.output.string()),
            printable((ifc.output.parent_path() / imported.meshFolder).string()), units, kinds, imported.storeys, imported.storeys == 1 ? "" : "s");
    }
    return kExitOk;
}

}  // namespace

int runImport(const ImportOptions& options) {
    checkFormatOptions(options);
    if (options.format == "ifc") return runIfcImport(options);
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
