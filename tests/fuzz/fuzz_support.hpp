#pragma once
// What the libFuzzer targets share: a scratch folder laid out like the source tree, for loaders
// that read a file (and the files it names) from disk, and the rule on errors. The only expected
// failure is an InputError whose every error is located; anything else (another exception, a
// crash, a sanitizer report, a hang, gigabytes of memory) is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "rubicon/engine/diagnostics.hpp"

namespace rubicon::fuzz {

// A fresh folder, removed at exit: <tmp>/scenes/fuzz/input/ is where inputs are written, and
// robots/, behaviours/ and tests/ link to the source tree's both at the top and inside scenes/, so
// that the shipped plans' "../../robots/..." (scenes/x/) and "../../../robots/..."
// (scenes/x/variants/) resolve from there; meshes/ beside the input is tests/data/meshes.
inline const std::filesystem::path& inputFolder() {
    static const std::filesystem::path folder = [] {
        namespace fs = std::filesystem;
        std::string pattern = (fs::temp_directory_path() / "rubicon-fuzz-XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr) {
            std::perror("rubicon fuzz: mkdtemp");
            std::abort();
        }
        static const fs::path root = pattern;
        const fs::path source = RUBICON_SOURCE_ROOT;
        const fs::path input = root / "scenes" / "fuzz" / "input";
        fs::create_directories(input);
        for (const char* name : {"robots", "behaviours", "tests"}) {
            fs::create_directory_symlink(source / name, root / name);
            fs::create_directory_symlink(source / name, root / "scenes" / name);
        }
        fs::create_directory_symlink(source / "tests" / "data" / "meshes", input / "meshes");
        std::atexit([] {
            std::error_code ec;
            fs::remove_all(root, ec);  // removes the links, not what they point to
        });
        return input;
    }();
    return folder;
}

// Writes the input to inputFolder()/name and returns its path.
inline std::filesystem::path writeInput(std::string_view name, const std::uint8_t* data, std::size_t size) {
    std::filesystem::path path = inputFolder() / std::string(name);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
        std::perror("rubicon fuzz: writing the input");
        std::abort();
    }
    return path;
}

[[noreturn]] inline void bug(const std::string& what) {
    std::fprintf(stderr, "rubicon fuzz: BUG: %s\n", what.c_str());
    std::abort();
}

// Every error must name its file, and its line and column unless it is about the whole file
// ("is a binary file") or, in a replay, a byte offset; formatting them must work too.
inline void checkLocated(const Diagnostics& diagnostics) {
    if (!diagnostics.hasErrors()) bug("a failure without an error diagnostic");
    for (const Diagnostic& d : diagnostics.all())
        if (d.severity == Severity::error && (d.where.source == nullptr || d.where.source->path.empty()))
            bug("an error that names no file: " + d.message);
    (void)diagnostics.formatAll();
}

}  // namespace rubicon::fuzz
