#pragma once
// Reading inputs with a bound, whatever kind of file names them: a regular file is refused when it
// is larger than the limit, before it is read; a pipe, a FIFO or a character device (/dev/zero) is
// read up to the limit and refused past it, and never waited on longer than kIdleWait for data
// (a FIFO with no writer). Folders, block devices and sockets are refused.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rubicon::io {

// Text inputs (task plans, robot files, scripts, reports) are at most this large.
inline constexpr std::uint64_t kMaxTextInputBytes = 64ull << 20;
// How long a pipe or a FIFO may send nothing before it is given up on.
inline constexpr std::chrono::milliseconds kIdleWait{5000};

// The file a path names (symlinks followed): two paths name the same file when their identities
// are equal, whatever their spelling (hard links, "./", symlinks).
struct FileIdentity {
    std::uint64_t device = 0;
    std::uint64_t inode = 0;
    friend bool operator==(const FileIdentity&, const FileIdentity&) = default;
};
std::optional<FileIdentity> identityOf(const std::filesystem::path& path);

// Why an input cannot be read. The message names no path: the caller says which file (and where
// it was named) in its own located error.
struct InputFault : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The whole of an input, at most `limit` bytes; throws InputFault. Interruptible (Interrupted).
std::string readInput(const std::filesystem::path& path, std::uint64_t limit = kMaxTextInputBytes);
// The same for rubicon's own bookkeeping (a folder's manifest): not an input of the command, so
// not recorded by an InputLog.
std::string readBookkeeping(const std::filesystem::path& path, std::uint64_t limit);

// For an input another library opens itself (a mesh, through assimp) or that is read a piece at a
// time (a replay): it must be a regular file of at most `limit` bytes; throws InputFault.
void requireRegularFile(const std::filesystem::path& path, std::uint64_t limit);

// Records every input this thread reads through readInput() and requireRegularFile() while it
// lives (logs nest: each sees everything read in its lifetime), so that a command knows all the
// files it read (a plan, the robot files and scripts it names, their meshes) without each loader
// keeping its own list: its outputs must not be any of them.
class InputLog {
public:
    InputLog();
    ~InputLog();
    InputLog(const InputLog&) = delete;
    InputLog& operator=(const InputLog&) = delete;
    const std::vector<std::filesystem::path>& paths() const { return paths_; }
    // Called by the readers.
    static void record(const std::filesystem::path& path);

private:
    std::vector<std::filesystem::path> paths_;
    InputLog* outer_;
};

// "64 MiB", "1.5 GiB", "812 bytes".
std::string describeSize(std::uint64_t bytes);

}  // namespace rubicon::io
