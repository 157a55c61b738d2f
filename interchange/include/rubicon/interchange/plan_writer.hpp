#pragma once
// Writing an imported plan's YAML (docs/import.md, "The plan it writes"): the base plan's site,
// agents and keep-out zones, then the rows' components and tasks, in rubicon's own units text
// (`2.4 t`, `3 min`). The same inputs give the same bytes.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "rubicon/interchange/component_rows.hpp"
#include "rubicon/text/yaml_reader.hpp"

namespace rubicon::interchange {

// The first line of every plan `rubicon import csv` writes, by which it knows one it may replace.
inline constexpr std::string_view kImportedPlanHeading = "# rubicon task plan (docs/task-plans.md), written by `rubicon import csv`";

struct PlanSources {
    const text::YamlFile* base = nullptr;  // the base plan, as read
    std::filesystem::path baseFolder, tableFolder, planFolder;
    std::string tableName, baseName;  // for the heading: the files' names alone
};

struct WrittenPlan {
    std::string text;
    // Per line of the text (index 0 is line 1): where what it says came from, for messages about
    // the plan to point at the table or the base plan instead (an unknown place where neither).
    std::vector<SourceLocation> origins;
    // Per line: its quoted value is a cell's text as written, so a place in it is the same place in the cell.
    std::vector<bool> verbatim;
};

WrittenPlan writePlan(const PlanSources& sources, const ImportedRows& rows);

// A duration as rubicon writes one: `3 min`, `90 s`, `1.5 s`.
std::string durationText(double seconds);
// A mass: `2.4 t`.
std::string massText(double kilograms);

}  // namespace rubicon::interchange
