#include "run_folders.hpp"

#include <fstream>
#include <iterator>

#include "report_collector.hpp"
#include "rubicon/io/output.hpp"
#include "rubicon/scenes/run_writer.hpp"

namespace rubicon::test {

std::filesystem::path writeRunFolder(const scenes::TaskPlan& plan, const std::filesystem::path& folder, bool replay, bool trace) {
    io::OutputTransaction outputs(io::InputSet{}, false);
    io::StagedFolder& run = outputs.folder({folder, "the test's run folder", scenes::kRunFolderKind});
    scenes::RunWriterOptions options;
    options.replay = replay;
    options.trace = trace;
    scenes::RunWriter writer(run, plan, {plan.file}, options);
    scenes::SimulationOptions simulation;
    simulation.recordReplay = replay;
    simulation.replaySink = writer.replaySink();
    simulation.trace = writer.traceWriter();
    writer.finish(scenes::simulate(plan, simulation));
    outputs.commit();
    keepReports(folder);
    return folder;
}

void resealRunFolder(const std::filesystem::path& folder) {
    io::Manifest m = *io::readManifest(folder);
    for (io::ManifestFile& f : m.files) {
        f.bytes = std::filesystem::file_size(folder / f.name);
        f.hash = io::hashFile(folder / f.name);
    }
    std::ofstream(folder / io::kManifestName, std::ios::binary | std::ios::trunc) << m.toJson();
}

void standInReplay(const std::filesystem::path& folder, const std::filesystem::path& replay) {
    namespace fs = std::filesystem;
    if (!fs::exists(replay)) {
        fs::remove(folder / "replay.rbr");
        return;
    }
    fs::copy_file(replay, folder / "replay.rbr", fs::copy_options::overwrite_existing);
    std::ifstream in(replay, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    io::Digest id;
    if (bytes.size() >= 17 && bytes[bytes.size() - 17] == 0)
        for (std::size_t i = 0; i < 16; ++i) id.bytes[i] = static_cast<std::uint8_t>(bytes[bytes.size() - 16 + i]);
    io::Manifest m = *io::readManifest(folder);
    std::ifstream reportIn(folder / "report.json", std::ios::binary);
    std::string report((std::istreambuf_iterator<char>(reportIn)), std::istreambuf_iterator<char>());
    reportIn.close();
    for (std::size_t at; (at = report.find(m.runId)) != std::string::npos;) report.replace(at, m.runId.size(), id.hex());
    std::ofstream(folder / "report.json", std::ios::binary | std::ios::trunc) << report;
    m.runId = id.hex();
    std::ofstream(folder / io::kManifestName, std::ios::binary | std::ios::trunc) << m.toJson();
    resealRunFolder(folder);
}

}  // namespace rubicon::test
