#pragma once
// A folder's manifest (rubicon-manifest.json): what rubicon wrote there, so that it knows which
// files are its own (and may replace or remove them) and a reader knows the files belong
// together (docs/cli.md, "Outputs").

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rubicon/io/hash.hpp"

namespace rubicon::io {

inline constexpr const char* kManifestName = "rubicon-manifest.json";
inline constexpr const char* kManifestFormat = "rubicon manifest 1";

struct ManifestFile {
    std::string name;
    std::uint64_t bytes = 0;
    Digest hash;
};

struct Manifest {
    std::string kind;                 // "run", "viewer", "stills", "steps"
    std::string runId;                // the run the files come from ("" for a folder of no run)
    std::vector<ManifestFile> files;  // what the command that wrote the folder put there
    // Outputs other commands wrote into the folder later (a viewer, a video), by name: rubicon's
    // own, so a later run may remove them.
    std::vector<std::string> derived;

    const ManifestFile* find(const std::string& name) const;
    bool lists(const std::string& name) const;  // among files or derived
    std::string toJson() const;
};

// A manifest that cannot be read as one.
struct ManifestFault : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The manifest of `folder`, or nullopt when it has none. Throws ManifestFault.
std::optional<Manifest> readManifest(const std::filesystem::path& folder);

}  // namespace rubicon::io
