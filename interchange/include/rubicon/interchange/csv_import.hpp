#pragma once
// `rubicon import csv`: a task plan from a table of components and a base plan (docs/import.md).
// The table gives the components and their tasks, the base plan the site, the agents and the
// keep-out zones; the plan written is checked as `rubicon validate` checks one before it is
// returned, and a problem in it is reported where it came from (the table's row and column).

#include <filesystem>
#include <string>

#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::interchange {

struct CsvImportOptions {
    std::filesystem::path table;          // COMPONENTS.csv
    std::filesystem::path base;           // --base PLAN.yaml
    std::filesystem::path deliveryAreas;  // --delivery-areas AREAS.csv (may be empty)
    std::filesystem::path output;         // where the plan will be written: paths in it are relative to its folder, which must exist
    std::string units;                    // --units: bare columns' units ("mm,t"); empty: m, deg, s, kg, kg/m3
};

struct CsvImport {
    std::string plan;  // the YAML text
    std::size_t components = 0, floors = 0;
    // What checking the plan found worth saying but not wrong (a mesh simplified), told where it
    // came from as errors are.
    Diagnostics warnings;
};

// Throws InputError (every problem, located) or std::invalid_argument (an option's value).
CsvImport importCsv(const CsvImportOptions& options);

}  // namespace rubicon::interchange
