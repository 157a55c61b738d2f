#pragma once
#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

#include "choice_option.hpp"

#include "rubicon/interchange/csv_import.hpp"
#include "rubicon/interchange/ifc_import.hpp"

namespace rubicon::cli {

struct ImportOptions {
    std::string format;                 // "csv" or "ifc"
    interchange::CsvImportOptions csv;  // the file, --base and -o of either format
    interchange::IfcImportOptions ifc;  // --site, --allow-partial
    bool quiet = false;
    bool force = false;
};

// Adds `import` and its options to the command line.
CLI::App* addImportCommand(CLI::App& app, ChoiceOptions& choices, ImportOptions& options);

// rubicon import csv TABLE --base PLAN -o FILE: writes the task plan the table and the base plan
// make (docs/import.md), checked as `rubicon validate` checks a plan; nothing is written if any
// of it is wrong. rubicon import ifc MODEL.ifc -o FILE [--site SIDE] [--base PLAN]: the plan and
// its mesh folder from a building model, both or neither.
int runImport(const ImportOptions& options);

}  // namespace rubicon::cli
