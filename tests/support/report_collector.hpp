#pragma once
// Every report.json rubicon writes for a test is checked against docs/schemas/report.schema.json
// (ctest's schema_test_outputs, after the other tests). The tests leave their outputs in folders that
// are removed, reused or changed on purpose, so a copy of each is kept as soon as rubicon has written
// it, in the folder that $RUBICON_TEST_REPORTS names (ctest sets it), with the manifest beside it
// (the check takes a report only as the manifest lists it).

#include <filesystem>

namespace rubicon::test {

// Keeps a copy of every report.json under `folder` that has a manifest beside it, in
// $RUBICON_TEST_REPORTS/<the running test's name>/<folder's name>/; nothing when the variable is
// not set or `folder` is not a folder.
void keepReports(const std::filesystem::path& folder);

}  // namespace rubicon::test
