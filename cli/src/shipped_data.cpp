#include "shipped_data.hpp"

#include <system_error>

namespace rubicon::cli {

namespace fs = std::filesystem;

fs::path shippedDataFolder() {
    // The program's own file, not argv[0]: rubicon may be run from PATH or through a link.
    std::error_code error;
    const fs::path program = fs::canonical("/proc/self/exe", error);
    if (!error) {
        const fs::path installed = program.parent_path() / RUBICON_INSTALLED_DATA_FROM_PROGRAM;
        if (fs::is_directory(installed / "robots", error)) return installed.lexically_normal();
    }
    return RUBICON_SOURCE_ROOT;
}

}  // namespace rubicon::cli
