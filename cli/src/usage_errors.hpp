#pragma once
// What rubicon says about a command line it cannot run: an unknown command or option gets the
// nearest name ("did you mean 'simulate'?") or the list to choose from, and every message names
// the command and where to read about it. CLI11 alone says "A subcommand is required" to all.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace rubicon::cli {

// Prints what is wrong with the command line (or the help or version CLI11 was asked for) and
// returns the exit status: 0 for help and version, 2 otherwise.
int reportUsageError(CLI::App& app, const CLI::ParseError& error, const std::vector<std::string>& arguments);

// "unknown command 'simulat'; did you mean 'simulate'?", or the commands there are.
std::string unknownCommandMessage(const CLI::App& app, const std::string& word);

// The names of `command`'s options, long and short ("--video", "-o"), in the order defined.
std::vector<std::string> optionNames(const CLI::App& command);

// The commands of `app`, in the order defined.
std::vector<std::string> commandNames(const CLI::App& app);

}  // namespace rubicon::cli
