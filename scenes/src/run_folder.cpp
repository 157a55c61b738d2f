// Reading a run folder back, checked against its manifest (rubicon/scenes/run_folder.hpp).
#include "rubicon/scenes/run_folder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <regex>
#include <system_error>

#include "rubicon/engine/diagnostics.hpp"
#include "rubicon/io/input_file.hpp"

namespace rubicon::scenes {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const fs::path& file, const std::string& message) {
    throw InputError(SourceLocation{std::make_shared<SourceText>(SourceText{file.string(), ""}), 0, 0, 1}, message);
}

}  // namespace

RunFolder RunFolder::open(const fs::path& folder) {
    std::error_code ec;
    if (!fs::exists(folder, ec)) refuse(folder, "no such folder; give the folder `rubicon simulate -o` wrote");
    if (!fs::is_directory(folder, ec)) refuse(folder, "not a folder; give the folder `rubicon simulate -o` wrote");
    RunFolder run;
    run.folder_ = folder;
    std::optional<io::Manifest> manifest;
    try {
        manifest = io::readManifest(folder);
    } catch (const io::ManifestFault& e) {
        refuse(folder / io::kManifestName, e.what());
    }
    if (!manifest)
        refuse(folder,
               fmt::format("not a complete rubicon run: it has no {} (`rubicon simulate` writes it when a run is complete; "
                           "a folder written by rubicon 0.1, or by a run that was interrupted, has none): simulate again",
                           io::kManifestName));
    if (manifest->kind != kRunFolderKind)
        refuse(folder, fmt::format("this is rubicon's {} folder, not a run folder (its {} says so)", manifest->kind, io::kManifestName));
    if (!io::parseDigest(manifest->runId, run.runId_)) refuse(folder / io::kManifestName, "its run id is not 32 hex digits");
    run.manifest_ = std::move(*manifest);
    if (!run.manifest_.find(kReportFile)) refuse(folder / io::kManifestName, fmt::format("it lists no {}", kReportFile));
    for (const io::ManifestFile& f : run.manifest_.files) {
        const fs::path path = folder / f.name;
        try {
            io::requireRegularFile(path, std::numeric_limits<std::uint64_t>::max());
        } catch (const io::InputFault& e) {
            refuse(path, fmt::format("{} ({} lists it, {})", e.what(), io::kManifestName, io::describeSize(f.bytes)));
        }
        const auto size = fs::file_size(path, ec);
        io::Digest hash;
        try {
            hash = io::hashFile(path);
        } catch (const std::exception& e) {
            refuse(path, e.what());
        }
        if (ec || size != f.bytes || hash != f.hash)
            refuse(path,
                   fmt::format("this is not the {} of run {}: its bytes differ from what {} lists, so the folder mixes files of "
                               "different runs or the file was changed since; simulate again",
                               f.name, run.manifest_.runId, io::kManifestName));
    }
    // report.json names its run near its start.
    std::string head(4096, '\0');
    {
        std::ifstream in(run.report(), std::ios::binary);
        in.read(head.data(), static_cast<std::streamsize>(head.size()));
        head.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
    }
    const std::string reported = reportedRunId(head);
    if (reported != run.manifest_.runId)
        refuse(run.report(), fmt::format("it belongs to run '{}', but the folder's {} to run {}", reported, io::kManifestName, run.manifest_.runId));
    return run;
}

bool RunFolder::hasReplay() const { return manifest_.find(kReplayFile) != nullptr; }

fs::path RunFolder::report() const { return folder_ / kReportFile; }

fs::path RunFolder::replay() const {
    if (!hasReplay())
        refuse(folder_ / kReplayFile, "this run was simulated with --no-replay, so it has no replay: simulate it again without --no-replay");
    return folder_ / kReplayFile;
}

bool RunFolder::hasTrace() const { return manifest_.find(kTraceFile) != nullptr; }

fs::path RunFolder::trace() const {
    if (!hasTrace()) refuse(folder_ / kTraceFile, "this run was simulated without --trace, so it has no trace: simulate it again with --trace");
    return folder_ / kTraceFile;
}

std::vector<fs::path> RunFolder::files() const {
    std::vector<fs::path> all{folder_ / io::kManifestName};
    for (const io::ManifestFile& f : manifest_.files) all.push_back(folder_ / f.name);
    return all;
}

RunIdBuilder::RunIdBuilder(std::string_view program) { hasher_.part("program", program); }

void RunIdBuilder::setting(std::string_view name, std::string_view value) {
    hasher_.part("setting", name);
    hasher_.part("value", value);
}

void RunIdBuilder::inputFile(const fs::path& path) {
    hasher_.part("input", path.filename().string());
    hasher_.part("bytes", io::hashFile(path).hex());
}

void RunIdBuilder::output(std::string_view name, std::string_view bytes) { outputHash(name, io::hashBytes(bytes)); }

void RunIdBuilder::outputHash(std::string_view name, const io::Digest& hash) {
    hasher_.part("output", name);
    hasher_.part("bytes", hash.hex());
}

std::string reportedRunId(std::string_view reportJson) {
    static const std::regex key(R"re("run_id"\s*:\s*"([0-9a-f]{32})")re");
    std::match_results<std::string_view::const_iterator> m;
    const std::string_view head = reportJson.substr(0, 4096);
    if (std::regex_search(head.begin(), head.end(), m, key)) return m[1].str();
    return {};
}

}  // namespace rubicon::scenes
