#pragma once
// A run folder: what `rubicon simulate` writes, read back by every command that reads a run
// (render, export, view, report). Its manifest (rubicon-manifest.json) lists each file with its
// size and hash and names the run (its run id); report.json and replay.rbr name the run too. A
// folder whose files do not all belong to the one run its manifest names is refused, with the
// file at fault (docs/cli.md, "Run folders").

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "rubicon/io/hash.hpp"
#include "rubicon/io/manifest.hpp"

namespace rubicon::scenes {

// The files of a run folder.
inline constexpr const char* kReportFile = "report.json";
inline constexpr const char* kTimelineFile = "timeline.csv";
inline constexpr const char* kSummaryFile = "summary.txt";
inline constexpr const char* kReplayFile = "replay.rbr";
inline constexpr const char* kTraceFile = "trace.jsonl";  // with --trace (docs/trace-format.md)
// What the first line of a trace says it is.
inline constexpr const char* kTraceFormat = "rubicon trace 1";
// What a run folder's manifest calls it.
inline constexpr const char* kRunFolderKind = "run";

class RunFolder {
public:
    // Checks the folder: a run folder's manifest, every file it lists present with its bytes, and
    // report.json naming the same run. Throws InputError, located at the file at fault.
    static RunFolder open(const std::filesystem::path& folder);

    const std::filesystem::path& folder() const { return folder_; }
    const io::Digest& runId() const { return runId_; }
    bool hasReplay() const;
    std::filesystem::path report() const;
    // Throws InputError for a run simulated with --no-replay.
    std::filesystem::path replay() const;
    bool hasTrace() const;
    // Throws InputError for a run simulated without --trace.
    std::filesystem::path trace() const;
    // Every file the run is made of (the manifest too): what a command reading it reads.
    std::vector<std::filesystem::path> files() const;

private:
    std::filesystem::path folder_;
    io::Manifest manifest_;
    io::Digest runId_;
};

// A run's id: a hash of what made it (the rubicon that ran, the command's settings, the input
// files' bytes) and of what it made (every output's bytes, before the id is written into them).
class RunIdBuilder {
public:
    explicit RunIdBuilder(std::string_view program);
    void setting(std::string_view name, std::string_view value);
    void inputFile(const std::filesystem::path& path);  // its bytes (throws when it cannot be read)
    void output(std::string_view name, std::string_view bytes);
    void outputHash(std::string_view name, const io::Digest& hash);  // a large output, hashed on its own
    io::Digest finish() const { return hasher_.digest(); }

private:
    io::Hasher hasher_;
};

// The run id report.json carries (its "run_id", among the first keys), or "" when it has none.
std::string reportedRunId(std::string_view reportJson);

}  // namespace rubicon::scenes
