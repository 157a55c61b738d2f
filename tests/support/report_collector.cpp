#include "report_collector.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <system_error>

#include "rubicon/io/manifest.hpp"

namespace rubicon::test {

namespace fs = std::filesystem;

namespace {

fs::path keptReportsFolder() {
    const char* kept = std::getenv("RUBICON_TEST_REPORTS");
    return kept && *kept ? fs::path(kept) : fs::path();
}

void keepOne(const fs::path& report, const fs::path& destination) {
    std::error_code ec;
    fs::create_directories(destination, ec);
    for (const fs::path& file : {report, report.parent_path() / io::kManifestName})
        if (!ec) fs::copy_file(file, destination / file.filename(), fs::copy_options::overwrite_existing, ec);
    // A copy that fails leaves a report unchecked, which the check's count shows; it fails no test.
    if (ec) std::cerr << fmt::format("note: {} not kept for the schema check: {}\n", report.string(), ec.message());
}

// Copies each report.json under `folder` that has a manifest beside it to the same place under
// `destination`.
void keepReportsIn(const fs::path& folder, const fs::path& destination) {
    std::error_code ec;
    for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        // A staging or backup folder of an output transaction (.rubicon-*) is not an output.
        if (it->is_directory(ec) && it->path().filename().string().starts_with(".rubicon-")) {
            it.disable_recursion_pending();
            continue;
        }
        if (it->path().filename() != "report.json" || !fs::is_regular_file(it->path().parent_path() / io::kManifestName, ec)) continue;
        const fs::path relative = fs::relative(it->path().parent_path(), folder, ec);
        if (!ec) keepOne(it->path(), destination / relative);
    }
}

fs::path keptFolderOfThisTest() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? fmt::format("{}.{}", info->test_suite_name(), info->name()) : "outside-a-test";
    for (char& c : name)
        if (c == '/') c = '_';
    return keptReportsFolder() / name;
}

}  // namespace

void keepReports(const fs::path& folder) {
    if (!keptReportsFolder().empty()) keepReportsIn(folder, keptFolderOfThisTest() / folder.filename());
}

}  // namespace rubicon::test
