#include "rubicon/interchange/plan_writer.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include "decimal_text.hpp"

namespace rubicon::interchange {

namespace fs = std::filesystem;

namespace {

using detail::decimalText;

// A YAML double-quoted scalar: whatever the cell held, it stays one string.
std::string yamlQuoted(std::string_view s) {
    std::string out = "\"";
    for (const char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') out += fmt::format("\\{}", c);
        else if (u < 0x20 || u == 0x7f) out += fmt::format("\\x{:02x}", u);
        else out += c;
    }
    return out + "\"";
}

// A relative path of `from`'s folder as the plan's folder sees it; absolute paths stay.
std::string rebased(const std::string& path, const fs::path& from, const fs::path& planFolder) {
    const fs::path p(path);
    if (p.is_absolute()) return path;
    return fs::relative(fs::weakly_canonical(from / p), fs::weakly_canonical(planFolder)).generic_string();
}

class Writer {
public:
    explicit Writer(WrittenPlan& plan) : plan_(plan) {}
    // Appends text (whole lines), each line coming from `origin`.
    void lines(std::string_view text, const SourceLocation& origin = {}, bool verbatim = false) {
        plan_.text += text;
        for (const char c : text) {
            if (c != '\n') continue;
            plan_.origins.push_back(origin);
            plan_.verbatim.push_back(verbatim);
        }
    }
    // A base plan's node under `key`, as YAML the emitter writes, each line from the base's key.
    void node(std::string_view key, const YAML::Node& value, const SourceLocation& origin) {
        YAML::Emitter e;
        e.SetIndent(2);
        e << YAML::BeginMap << YAML::Key << std::string(key) << YAML::Value << value << YAML::EndMap;
        lines(std::string(e.c_str()) + "\n", origin);
    }
    // The entries of a base plan's map or list under `key:` written already, in block style, so
    // that the table's entries may follow them; each line from the base's node.
    void entries(std::string_view key, const YAML::Node& value, const SourceLocation& origin) {
        if (!value || value.size() == 0) return;
        YAML::Node copy = YAML::Clone(value);
        copy.SetStyle(YAML::EmitterStyle::Block);
        YAML::Emitter e;
        e.SetIndent(2);
        e << YAML::BeginMap << YAML::Key << std::string(key) << YAML::Value << copy << YAML::EndMap;
        const std::string text = e.c_str();
        lines(text.substr(text.find('\n') + 1) + "\n", origin);
    }

private:
    WrittenPlan& plan_;
};

// `, units: mm, scale: 2, up: y`: what the table gives of them.
std::string meshReadingText(const MeshReading& reading) {
    std::string text;
    if (reading.units) text += fmt::format(", units: {}", yamlQuoted(*reading.units));
    if (reading.scale) text += fmt::format(", scale: {}", decimalText(*reading.scale, 6));
    if (reading.up) text += fmt::format(", up: {}", *reading.up);
    return text;
}

std::string predecessorsText(const ImportedRows& rows, const std::vector<Predecessor>& after) {
    std::string text;
    for (const Predecessor& p : after) text += (text.empty() ? "" : ", ") + rows.taskOf(p);
    return text;
}

void writeTasks(Writer& w, const ImportedRows& rows, const ImportedRow& row) {
    const SourceLocation& at = row.origin(RowPart::row);
    auto pose = [&](std::string_view key, const std::string& value, RowPart part) {
        w.lines(fmt::format("    {}: {}\n", key, yamlQuoted(value)), row.origin(part), row.verbatim[static_cast<std::size_t>(part)]);
    };
    auto crewSteps = [&](bool align) {
        if (row.crew) w.lines(fmt::format("    crew: {}\n", *row.crew), at);
        if (row.connect > 0.0) w.lines(fmt::format("    connect: {}\n", durationText(row.connect)), at);
        if (align && row.align > 0.0) w.lines(fmt::format("    align: {}\n", durationText(row.align)), at);
        if (row.disconnect > 0.0) w.lines(fmt::format("    disconnect: {}\n", durationText(row.disconnect)), at);
    };
    const std::string after = predecessorsText(rows, row.after);
    if (row.stage) {
        // Set down where it is staged, as it came off the truck: the crew rigs and unrigs it, and
        // turns it only at its own lift.
        const SourceLocation& stageAt = row.origin(RowPart::stage);
        w.lines(fmt::format("  - id: {}\n    component: {}\n    robot: {}\n", row.stage->task, row.id, row.stage->robot), stageAt);
        crewSteps(false);
        pose("place", row.stage->place, RowPart::stage);
        if (row.stage->hold) pose("hold", *row.stage->hold, RowPart::stageHold);
        w.lines("    final: false\n", stageAt);
        if (!after.empty()) w.lines(fmt::format("    after: [{}]\n", after), row.origin(RowPart::after));
    }
    w.lines(fmt::format("  - id: {}\n    component: {}\n    robot: {}\n", row.task, row.id, row.robot), at);
    crewSteps(true);
    if (row.taskHold) pose("hold", *row.taskHold, RowPart::taskHold);
    const std::string liftAfter = row.stage ? (after.empty() ? row.stage->task : after + ", " + row.stage->task) : after;
    if (!liftAfter.empty()) w.lines(fmt::format("    after: [{}]\n", liftAfter), row.origin(RowPart::after));
    if (row.work) {
        const SourceLocation& workAt = row.origin(RowPart::work);
        w.lines(fmt::format("  - id: {}\n    crew: {}\n    duration: {}\n    after: [{}]\n", row.work->task, row.work->crew,
                            durationText(row.work->duration), row.task),
                workAt);
    }
}

}  // namespace

std::string durationText(double seconds) {
    const double rounded = std::round(seconds * 1000.0) / 1000.0;
    if (rounded != 0.0 && std::fmod(rounded, 60.0) == 0.0) return fmt::format("{} min", decimalText(rounded / 60.0, 0));
    return fmt::format("{} s", decimalText(rounded, 3));
}

std::string massText(double kilograms) { return fmt::format("{} t", decimalText(kilograms / 1000.0, 4)); }

WrittenPlan writePlan(const PlanSources& sources, const ImportedRows& rows) {
    WrittenPlan plan;
    Writer w(plan);
    const text::YamlFile& base = *sources.base;
    const YAML::Node& root = base.root();
    w.lines(fmt::format("{} from {} and {} (docs/import.md)\n", kImportedPlanHeading, sources.tableName, sources.baseName));
    // The base plan's own keys, in the order of the format's documentation; its components and
    // tasks are the table's.
    for (const char* key : {"plan", "description", "currency", "planner_seed", "wait_limit", "calendar", "site"}) {
        if (const YAML::Node value = root[key]) w.node(key, value, base.locate(value));
    }
    w.lines("components:\n");
    // The base plan's own components and tasks come first, as it has them; mesh files named
    // from the plan's folder.
    if (YAML::Node components = root["components"]; components && components.IsMap()) {
        YAML::Node copy = YAML::Clone(components);
        for (auto entry : copy) {
            YAML::Node mesh = entry.second["mesh"];
            if (mesh && mesh.IsMap() && mesh["file"] && mesh["file"].IsScalar())
                mesh["file"] = rebased(mesh["file"].Scalar(), sources.baseFolder, sources.planFolder);
        }
        w.entries("components", copy, base.locate(components));
    }
    for (const ImportedRow& row : rows.rows) {
        const SourceLocation& at = row.origins[static_cast<int>(RowPart::row)];
        w.lines(fmt::format("  {}:\n    kind: {}\n", row.id, isPlanId(row.kind) ? row.kind : yamlQuoted(row.kind)), at);
        if (row.box)
            w.lines(
                fmt::format("    box: [{}, {}, {}]\n", decimalText((*row.box)[0], 4), decimalText((*row.box)[1], 4), decimalText((*row.box)[2], 4)),
                row.origins[static_cast<int>(RowPart::shape)]);
        else
            w.lines(fmt::format("    mesh: {{file: {}{}}}\n", yamlQuoted(rebased(*row.mesh, sources.tableFolder, sources.planFolder)),
                                meshReadingText(row.meshReading)),
                    row.origins[static_cast<int>(RowPart::shape)]);
        if (row.mass) w.lines(fmt::format("    mass: {}\n", massText(*row.mass)), at);
        else w.lines(fmt::format("    density: {} kg/m3\n", decimalText(*row.density, 3)), at);
        w.lines(fmt::format("    delivery: {}\n", yamlQuoted(row.delivery)), row.origins[static_cast<int>(RowPart::delivery)],
                row.verbatim[static_cast<int>(RowPart::delivery)]);
        w.lines(fmt::format("    placement: {}\n", yamlQuoted(row.placement)), row.origins[static_cast<int>(RowPart::placement)],
                row.verbatim[static_cast<int>(RowPart::placement)]);
        if (row.hold)
            w.lines(fmt::format("    hold: {}\n", yamlQuoted(*row.hold)), row.origins[static_cast<int>(RowPart::hold)],
                    row.verbatim[static_cast<int>(RowPart::hold)]);
        if (row.colour) w.lines(fmt::format("    colour: {}\n", yamlQuoted(*row.colour)), at);
        if (row.source)
            w.lines(fmt::format("    source: {{file: {}, global_id: {}, name: {}, entity: {}}}\n", yamlQuoted(row.source->file),
                                yamlQuoted(row.source->globalId), yamlQuoted(row.source->name), yamlQuoted(row.source->entity)),
                    at);
    }
    if (const YAML::Node agents = root["agents"]) {
        // Robot files and scripts are named relative to the plan: from the base's folder to the new plan's.
        YAML::Node copy = YAML::Clone(agents);
        for (auto entry : copy) {
            YAML::Node agent = entry.second;
            for (const char* key : {"robot", "behaviour"})
                if (agent[key] && agent[key].IsScalar()) agent[key] = rebased(agent[key].Scalar(), sources.baseFolder, sources.planFolder);
        }
        w.node("agents", copy, base.locate(agents));
    }
    for (const char* key : {"keep_out", "priority", "lifts"}) {
        if (const YAML::Node value = root[key]) w.node(key, value, base.locate(value));
    }
    w.lines("tasks:\n");
    w.entries("tasks", root["tasks"], base.locate(root["tasks"]));
    for (const ImportedRow& row : rows.rows) writeTasks(w, rows, row);
    return plan;
}

}  // namespace rubicon::interchange
