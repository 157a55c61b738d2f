#pragma once
#include <filesystem>

namespace rubicon::cli {

struct StepsOptions {
    std::filesystem::path script;
    std::filesystem::path outputDirectory;
    bool quiet = false;
    bool force = false;
};

// rubicon steps SCRIPT -o DIR: runs a step script and writes steps.csv and summary.txt.
int runSteps(const StepsOptions& options);

}  // namespace rubicon::cli
