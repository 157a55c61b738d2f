#pragma once
// What the commands know of their outputs, beside the policy every one of them follows
// (rubicon/io/output.hpp, docs/cli.md "Outputs"): which existing files each may replace, by
// their first bytes.

#include <filesystem>
#include <string_view>
#include <vector>

#include "rubicon/io/output.hpp"

namespace rubicon::cli {

inline constexpr std::string_view kCompareCsvHeader = "plan,file,makespan_s,makespan_h,cost,currency,tasks,rejected\n";

bool isMp4(std::string_view firstBytes);
bool isGlb(std::string_view firstBytes);
bool isCompareCsv(std::string_view firstBytes);
bool isGeneratedPlan(std::string_view firstBytes);

// The files a command read, as the policy compares outputs against them.
io::InputSet inputSet(const std::vector<std::filesystem::path>& paths);

// "rubicon 0.1.0", for run ids.
std::string_view programVersion();

}  // namespace rubicon::cli
