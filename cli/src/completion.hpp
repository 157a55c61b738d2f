#pragma once
// `rubicon completion bash`: a bash completion script made from the command line's own
// definition, so that it completes what this rubicon accepts: commands, each command's options,
// the names an option takes (--camera overview|operator|follow), and file names elsewhere.

#include <CLI/CLI.hpp>

#include <map>
#include <string>
#include <vector>

#include "choice_option.hpp"

namespace rubicon::cli {

// `positionalWords`: for a command whose arguments are words rather than files (`help` takes a
// command), those words.
std::string bashCompletion(const CLI::App& app, const ChoiceOptions& choices, const std::map<std::string, std::vector<std::string>>& positionalWords);

}  // namespace rubicon::cli
