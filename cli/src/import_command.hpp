#pragma once
#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

#include "choice_option.hpp"

#include "rubicon/interchange/csv_import.hpp"

namespace rubicon::cli {

struct ImportOptions {
    std::string format;  // "csv"
    interchange::CsvImportOptions csv;
    bool quiet = false;
    bool force = false;
};

// Adds `import` and its options to the command line.
CLI::App* addImportCommand(CLI::App& app, ChoiceOptions& choices, ImportOptions& options);

// rubicon import csv TABLE --base PLAN -o FILE: writes the task plan the table and the base plan
// make (docs/import.md), checked as `rubicon validate` checks a plan; nothing is written if any
// of it is wrong.
int runImport(const ImportOptions& options);

}  // namespace rubicon::cli
