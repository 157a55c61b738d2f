#include "rubicon/io/manifest.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "rubicon/io/input_file.hpp"

namespace rubicon::io {

namespace fs = std::filesystem;

const ManifestFile* Manifest::find(const std::string& name) const {
    for (const ManifestFile& f : files)
        if (f.name == name) return &f;
    return nullptr;
}

bool Manifest::lists(const std::string& name) const {
    if (find(name)) return true;
    for (const std::string& d : derived)
        if (d == name) return true;
    return false;
}

std::string Manifest::toJson() const {
    nlohmann::ordered_json j;
    j["format"] = kManifestFormat;
    j["kind"] = kind;
    j["run_id"] = runId;
    j["files"] = nlohmann::ordered_json::array();
    for (const ManifestFile& f : files)
        j["files"].push_back(nlohmann::ordered_json{{"name", f.name}, {"bytes", f.bytes}, {"xxh3_128", f.hash.hex()}});
    j["derived"] = derived;
    return j.dump(2) + "\n";
}

std::optional<Manifest> readManifest(const fs::path& folder) {
    const fs::path path = folder / kManifestName;
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(path, ec))) return std::nullopt;
    std::string text;
    try {
        text = readBookkeeping(path, 16ull << 20);
    } catch (const InputFault& e) {
        throw ManifestFault(fmt::format("{}: {}", path.string(), e.what()));
    }
    try {
        const nlohmann::json j = nlohmann::json::parse(text);
        if (!j.is_object() || j.value("format", "") != kManifestFormat)
            throw ManifestFault(fmt::format("{}: not a rubicon manifest (expected \"format\": \"{}\")", path.string(), kManifestFormat));
        Manifest m;
        m.kind = j.at("kind").get<std::string>();
        m.runId = j.at("run_id").get<std::string>();
        for (const auto& f : j.at("files")) {
            ManifestFile file;
            file.name = f.at("name").get<std::string>();
            file.bytes = f.at("bytes").get<std::uint64_t>();
            if (!parseDigest(f.at("xxh3_128").get<std::string>(), file.hash))
                throw ManifestFault(fmt::format("{}: '{}' has no valid hash", path.string(), file.name));
            if (file.name.empty() || file.name.find('/') != std::string::npos || file.name == "." || file.name == "..")
                throw ManifestFault(fmt::format("{}: '{}' is not a file name", path.string(), file.name));
            m.files.push_back(std::move(file));
        }
        for (const auto& d : j.at("derived")) {
            std::string name = d.get<std::string>();
            if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
                throw ManifestFault(fmt::format("{}: '{}' is not a file name", path.string(), name));
            m.derived.push_back(std::move(name));
        }
        return m;
    } catch (const nlohmann::json::exception& e) {
        throw ManifestFault(fmt::format("{}: not a rubicon manifest: {}", path.string(), e.what()));
    }
}

}  // namespace rubicon::io
