#pragma once
// A study's results folder (docs/studies.md, "The results folder"): study-id.json, which says
// which study the folder holds (the study file's hash, with its base plan's), and a file per
// variant in variants/, each written whole (a hidden name, then renamed), so that a study that was
// stopped, or an array task that failed, leaves only whole results and a rerun does the rest.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rubicon/studies/study_file.hpp"

namespace rubicon::studies {

inline constexpr const char* kStudyIdFile = "study-id.json";
inline constexpr const char* kVariantsFolder = "variants";

struct VariantResult {
    std::uint64_t id = 0;
    std::vector<std::string> figures;  // JSON values, in the study's collect order
};

// Writes a file under a hidden name beside it and renames it into place: a reader sees the whole
// file or none. Throws io::OutputError.
void writeFileWhole(const std::filesystem::path& file, const std::string& contents);

class StudyFolder {
public:
    // Checks that `folder` may hold this study's results: it does not exist, is empty, or holds
    // this study's (its study-id.json has the study's hash); with `force`, also a folder that is
    // not a study's (the results go beside what is there). Never one of another study's. Writes
    // nothing; throws io::OutputError with what is wrong and what to do.
    StudyFolder(std::filesystem::path folder, const Study& study, bool force = false);

    // The study file a results folder was made for (from its study-id.json); throws io::OutputError
    // for a folder that is not a study's.
    static std::filesystem::path studyFileOf(const std::filesystem::path& folder);

    // Makes the folder, variants/ and study-id.json where they are missing.
    void prepare() const;
    const std::filesystem::path& path() const { return folder_; }

    bool has(std::uint64_t id) const;
    // Writes one variant's result whole; throws io::OutputError.
    void write(const VariantResult& result) const;
    // Its result, or none; throws io::OutputError for a file that is not one of this study's.
    std::optional<VariantResult> read(std::uint64_t id) const;

    std::filesystem::path variantFile(std::uint64_t id) const;

private:
    std::filesystem::path folder_;
    const Study& study_;
};

}  // namespace rubicon::studies
