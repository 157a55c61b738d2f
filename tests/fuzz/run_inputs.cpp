// The fuzz targets without libFuzzer: feeds every file named on the command line (folders:
// every file under them, in sorted order) to LLVMFuzzerTestOneInput once. The normal build runs
// each target this way over its corpus and its regressions (tests/fuzz/regressions/), so every
// input that once crashed stays a test without clang. A bug aborts, as under libFuzzer; an
// exception that escapes is reported with the file's name and fails.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i) {
        const fs::path arg = argv[i];
        if (fs::is_directory(arg)) {
            for (const fs::directory_entry& e : fs::recursive_directory_iterator(arg))
                if (e.is_regular_file() && e.path().filename().string().front() != '.') files.push_back(e.path());
        } else if (fs::is_regular_file(arg)) {
            files.push_back(arg);
        } else {
            std::fprintf(stderr, "%s: no such file or folder\n", arg.c_str());
            return 2;
        }
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
        std::ifstream in(file, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::fprintf(stderr, "running %s (%zu bytes)\n", file.c_str(), bytes.size());
        try {
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        } catch (const std::exception& e) {
            std::fprintf(stderr, "FAIL: %s: uncaught exception: %s\n", file.c_str(), e.what());
            return 1;
        } catch (...) {
            std::fprintf(stderr, "FAIL: %s: uncaught exception\n", file.c_str());
            return 1;
        }
    }
    std::printf("%zu inputs ran without a fault\n", files.size());
    return 0;
}
