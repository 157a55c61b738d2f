#include "rubicon/studies/study_folder.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <system_error>

#include "rubicon/io/input_file.hpp"
#include "rubicon/io/output.hpp"
#include "rubicon/studies/variants.hpp"

namespace rubicon::studies {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kStudyIdFormat = "rubicon study folder 1";
constexpr const char* kVariantFormat = "rubicon study variant 1";

json readJson(const fs::path& file) {
    try {
        return json::parse(io::readBookkeeping(file, 1u << 20));
    } catch (const std::exception& e) {
        throw io::OutputError(fmt::format("'{}' cannot be read as a study's file: {}", printable(file.string()), e.what()));
    }
}

std::string kindOf(const fs::file_status& st) {
    switch (st.type()) {
        case fs::file_type::regular: return "a file";
        case fs::file_type::character: return "a character device";
        case fs::file_type::block: return "a block device";
        case fs::file_type::fifo: return "a FIFO";
        case fs::file_type::socket: return "a socket";
        default: return "not a folder";
    }
}

// What a writer that is still at work, or was stopped, has staged (io::stagingName).
bool isStaged(const std::string& name) { return name.starts_with('.') && name.find(".rubicon-") != std::string::npos; }

}  // namespace

void writeFileWhole(const fs::path& file, const std::string& contents) {
    const fs::path staged = file.parent_path() / io::stagingName(file.filename().string(), "partial");
    {
        std::ofstream out(staged, std::ios::binary | std::ios::trunc);
        out << contents;
        out.close();
        if (!out) {
            std::error_code ignored;
            fs::remove(staged, ignored);
            throw io::OutputError(fmt::format("cannot write '{}'", printable(file.string())));
        }
    }
    std::error_code ec;
    fs::rename(staged, file, ec);
    if (ec) {
        fs::remove(staged, ec);
        throw io::OutputError(fmt::format("cannot put '{}' in place: {}", printable(file.string()), ec.message()));
    }
}

StudyFolder::StudyFolder(fs::path folder, const Study& study, bool force) : folder_(std::move(folder)), study_(study) {
    std::error_code ec;
    const fs::file_status status = fs::status(folder_, ec);
    if (!fs::exists(status)) return;
    const std::string shown = printable(folder_.string());
    if (!fs::is_directory(status))
        throw io::OutputError(fmt::format("the results folder (-o) '{}' is {}; it is written as a folder", shown, kindOf(status)));
    bool empty = true;
    for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec))
        if (!isStaged(it->path().filename().string())) empty = false;
    if (ec) throw io::OutputError(fmt::format("cannot read the results folder (-o) '{}': {}", shown, ec.message()));
    if (empty) return;
    const fs::path id = folder_ / kStudyIdFile;
    if (!fs::is_regular_file(id)) {
        if (force) return;
        throw io::OutputError(
            fmt::format("the results folder (-o) '{}' is not empty and was not written by rubicon (it has no {}): it is not a "
                        "study's results folder; give a new or empty folder, or --force to write beside what is there",
                        shown, kStudyIdFile));
    }
    const json j = readJson(id);
    if (j.value("format", "") != kStudyIdFormat) throw io::OutputError(fmt::format("'{}' is not a study's results file", printable(id.string())));
    if (j.value("hash", "") != study.hash.hex())
        throw io::OutputError(
            fmt::format("'{}' holds the results of another study ('{}', from {}), or of an earlier version of this one; "
                        "nothing was changed: give a new folder, or remove that one to start again",
                        shown, printable(j.value("study", "")), printable(j.value("study_file", ""))));
}

fs::path StudyFolder::studyFileOf(const fs::path& folder) {
    const fs::path id = folder / kStudyIdFile;
    if (!fs::is_regular_file(id))
        throw io::OutputError(fmt::format("'{}' is not a study's results folder (it has no {})", printable(folder.string()), kStudyIdFile));
    const json j = readJson(id);
    if (j.value("format", "") != kStudyIdFormat || !j.contains("study_file"))
        throw io::OutputError(fmt::format("'{}' is not a study's results file", printable(id.string())));
    return j["study_file"].get<std::string>();
}

void StudyFolder::prepare() const {
    std::error_code ec;
    fs::create_directories(folder_, ec);
    if (ec) throw io::OutputError(fmt::format("cannot make the results folder (-o) '{}': {}", printable(folder_.string()), ec.message()));
    // The folder's identity first: another run that looks in meanwhile sees whose it is.
    if (!fs::exists(folder_ / kStudyIdFile)) {
        json j = json::object();
        j["format"] = kStudyIdFormat;
        j["study"] = study_.name;
        j["study_file"] = fs::absolute(study_.file).lexically_normal().string();
        j["hash"] = study_.hash.hex();
        writeFileWhole(folder_ / kStudyIdFile, j.dump(2) + "\n");
    }
    fs::create_directories(folder_ / kVariantsFolder, ec);
    if (ec) throw io::OutputError(fmt::format("cannot make '{}': {}", printable((folder_ / kVariantsFolder).string()), ec.message()));
    io::removeStaleStaging(folder_ / kVariantsFolder);
}

fs::path StudyFolder::variantFile(std::uint64_t id) const { return folder_ / kVariantsFolder / (variantName(id) + ".json"); }

bool StudyFolder::has(std::uint64_t id) const { return fs::is_regular_file(variantFile(id)); }

void StudyFolder::write(const VariantResult& result) const {
    std::string figures;
    for (const std::string& f : result.figures) figures += (figures.empty() ? "" : ", ") + f;
    writeFileWhole(variantFile(result.id),
                   fmt::format("{{\"format\": \"{}\", \"study\": \"{}\", \"variant\": \"{}\", \"figures\": [{}]}}\n", kVariantFormat,
                               study_.hash.hex(), variantName(result.id), figures));
}

std::optional<VariantResult> StudyFolder::read(std::uint64_t id) const {
    const fs::path file = variantFile(id);
    if (!fs::is_regular_file(file)) return std::nullopt;
    const json j = readJson(file);
    if (j.value("format", "") != kVariantFormat || j.value("study", "") != study_.hash.hex() || j.value("variant", "") != variantName(id) ||
        !j.contains("figures") || !j["figures"].is_array() || j["figures"].size() != study_.collect.size())
        throw io::OutputError(fmt::format("'{}' is not this study's result of {}; remove it and run the study again to redo it",
                                          printable(file.string()), variantName(id)));
    VariantResult result;
    result.id = id;
    for (const json& f : j["figures"]) result.figures.push_back(f.dump());
    return result;
}

}  // namespace rubicon::studies
