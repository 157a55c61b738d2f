#include "rubicon/interchange/csv_import.hpp"

#include <fmt/format.h>

#include <set>

#include "rubicon/interchange/component_rows.hpp"
#include "rubicon/interchange/csv_reader.hpp"
#include "rubicon/interchange/plan_writer.hpp"
#include "rubicon/scenes/task_plan.hpp"

namespace rubicon::interchange {

namespace fs = std::filesystem;

namespace {

// The folder a file is in (its own name not followed: `-o /dev/stdout` is in /dev).
fs::path folderOf(const fs::path& file) { return fs::weakly_canonical(fs::absolute(file).parent_path()); }

CsvTable readTable(const fs::path& path, Diagnostics& d) {
    std::shared_ptr<const SourceText> source = text::readSourceFile(path, d);
    if (!source) throw InputError(d);
    CsvTable table = readCsv(source, d);
    if (d.hasErrors()) throw InputError(d);
    return table;
}

// A message about the written plan, moved to where its line came from; the plan's own line is
// kept in the message, since the place it points at shows the cause, not the whole of it.
Diagnostics relocated(const Diagnostics& found, const WrittenPlan& plan, const std::string& planPath) {
    Diagnostics out;
    for (const Diagnostic& diagnostic : found.all()) {
        Diagnostic moved = diagnostic;
        const bool inPlan = diagnostic.where.source != nullptr && diagnostic.where.source->path == planPath;
        if (inPlan && diagnostic.where.line >= 1 && diagnostic.where.line <= plan.origins.size() && plan.origins[diagnostic.where.line - 1].known()) {
            moved.where = plan.origins[diagnostic.where.line - 1];
            // Inside a quoted pose that came from one cell: the same place in the cell.
            const std::string_view line = diagnostic.where.source->lineText(diagnostic.where.line);
            const std::size_t quote = line.find(": \"");
            if (plan.verbatim[diagnostic.where.line - 1] && quote != std::string_view::npos && line.find('\\') == std::string_view::npos) {
                const std::uint32_t textColumn = codePointCount(line.substr(0, quote + 3)) + 1;
                if (diagnostic.where.column >= textColumn)
                    moved.where = moved.where.shifted(diagnostic.where.column - textColumn, diagnostic.where.length);
            }
            moved.message = fmt::format("{} (in the plan it makes, line {}: {})", diagnostic.message, diagnostic.where.line,
                                        diagnostic.where.source->lineText(diagnostic.where.line));
        }
        if (moved.severity == Severity::error) out.error(moved.where, moved.message);
        else if (moved.severity == Severity::warning) out.warning(moved.where, moved.message);
        else out.note(moved.where, moved.message);
    }
    return out;
}

}  // namespace

CsvImport importCsv(const CsvImportOptions& options) {
    const ImportUnits units = options.units.empty() ? ImportUnits{} : parseUnitList(options.units);
    Diagnostics d;
    // The base plan is checked as a plan of its own first, so that its problems are told in it.
    const std::optional<text::YamlFile> base = text::YamlFile::load(options.base, d);
    if (!base) throw InputError(d);
    const scenes::TaskPlan basePlan = scenes::loadTaskPlan(*base);
    if (const YAML::Node baseUnits = base->root()["units"])
        d.error(base->locate(baseUnits), "a base plan for `import csv` may not change the units of bare numbers: write its numbers with their units");
    // Not dropped without a word: a schedule links tasks by their components' ids, which are the table's.
    if (const YAML::Node schedule = base->root()["schedule"])
        d.error(base->locate(schedule),
                "a base plan's schedule is not imported (the table's tasks it would link are not in the base plan): give the "
                "table's 'after' instead, or add the schedule to the plan written (docs/import.md)");
    if (d.hasErrors()) throw InputError(d);

    RowContext context;
    context.units = units;
    for (const scenes::RobotAgent& robot : basePlan.robots)
        context.robots.push_back({robot.id, robot.placement.translation().x(), robot.placement.translation().y()});
    for (const scenes::CrewAgent& crew : basePlan.crews) context.crews.push_back(crew.id);
    for (const scenes::ComponentSpec& component : basePlan.components) context.baseComponents.push_back(component.id);
    for (const scenes::TaskSpec& task : basePlan.tasks) context.baseTasks.push_back(task.id);
    if (!options.deliveryAreas.empty()) {
        const CsvTable areas = readTable(options.deliveryAreas, d);
        context.areas = readDeliveryAreas(areas, units, d);
        if (d.hasErrors()) throw InputError(d);
    }
    const CsvTable table = readTable(options.table, d);
    const ImportedRows rows = readComponentRows(table, context, d);
    if (d.hasErrors()) throw InputError(d);
    if (rows.rows.empty()) throw InputError(SourceLocation{table.source, 1, 1, 1}, "the table has a header but no rows: nothing to import");

    PlanSources sources;
    sources.base = &*base;
    sources.baseFolder = folderOf(options.base);
    sources.tableFolder = folderOf(options.table);
    sources.planFolder = folderOf(options.output);
    sources.tableName = options.table.filename().string();
    sources.baseName = options.base.filename().string();
    WrittenPlan written = writePlan(sources, rows);

    // Checked as `rubicon validate` would check the file, read from where it will be.
    const std::string planPath = (sources.planFolder / options.output.filename()).string();
    const auto source = std::make_shared<const SourceText>(SourceText{planPath, written.text});
    Diagnostics warnings;
    try {
        Diagnostics syntax;
        const std::optional<text::YamlFile> file = text::YamlFile::parse(source, syntax);
        if (!file) throw InputError(syntax);
        warnings = relocated(scenes::loadTaskPlan(*file).warnings, written, planPath);
    } catch (const InputError& e) {
        throw InputError(relocated(e.diagnostics(), written, planPath));
    }
    std::set<long long> floors;
    for (const ImportedRow& row : rows.rows) floors.insert(row.floor);
    return {std::move(written.text), rows.rows.size(), floors.size(), std::move(warnings)};
}

}  // namespace rubicon::interchange
