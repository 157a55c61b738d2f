#include "rubicon/io/input_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "rubicon/io/interrupt.hpp"

namespace rubicon::io {

namespace fs = std::filesystem;

namespace {

std::string systemErrorText(int code) { return std::strerror(code); }

// A file descriptor that closes itself.
struct Descriptor {
    int fd = -1;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

[[noreturn]] void tooLarge(std::uint64_t limit, bool known, std::uint64_t size) {
    if (known) throw InputFault(fmt::format("file is {}; rubicon reads input files of at most {}", describeSize(size), describeSize(limit)));
    throw InputFault(fmt::format("more than {} came from it; rubicon reads inputs of at most {}", describeSize(limit), describeSize(limit)));
}

std::string kindRefused(mode_t mode) {
    if (S_ISDIR(mode)) return "is a folder, expected a file";
    if (S_ISBLK(mode)) return "is a block device; rubicon reads inputs from files, pipes and character devices";
    if (S_ISSOCK(mode)) return "is a socket; rubicon reads inputs from files, pipes and character devices";
    return "is not a file rubicon can read";
}

thread_local InputLog* innermostLog = nullptr;

}  // namespace

InputLog::InputLog() : outer_(innermostLog) { innermostLog = this; }
InputLog::~InputLog() { innermostLog = outer_; }

void InputLog::record(const fs::path& path) {
    for (InputLog* log = innermostLog; log; log = log->outer_)
        if (std::find(log->paths_.begin(), log->paths_.end(), path) == log->paths_.end()) log->paths_.push_back(path);
}

std::optional<FileIdentity> identityOf(const fs::path& path) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) return std::nullopt;
    return FileIdentity{static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino)};
}

std::string describeSize(std::uint64_t bytes) {
    if (bytes < 1024) return fmt::format("{} bytes", bytes);
    if (bytes < (1ull << 20)) return fmt::format("{:.3g} KiB", static_cast<double>(bytes) / 1024.0);
    if (bytes < (1ull << 30)) return fmt::format("{:.3g} MiB", static_cast<double>(bytes) / (1ull << 20));
    return fmt::format("{:.3g} GiB", static_cast<double>(bytes) / (1ull << 30));
}

void requireRegularFile(const fs::path& path, std::uint64_t limit) {
    InputLog::record(path);
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) {
        const int code = errno;
        throw InputFault(code == ENOENT ? std::string("no such file") : fmt::format("cannot read it: {}", systemErrorText(code)));
    }
    if (!S_ISREG(st.st_mode)) {
        if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) throw InputFault("is a pipe or a device; this input is read from a regular file only");
        throw InputFault(kindRefused(st.st_mode));
    }
    if (static_cast<std::uint64_t>(st.st_size) > limit) tooLarge(limit, true, static_cast<std::uint64_t>(st.st_size));
    if (::access(path.c_str(), R_OK) != 0) throw InputFault(fmt::format("cannot read it: {}", systemErrorText(errno)));
}

std::string readInput(const fs::path& path, std::uint64_t limit) {
    InputLog::record(path);
    return readBookkeeping(path, limit);
}

std::string readBookkeeping(const fs::path& path, std::uint64_t limit) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0) {
        const int code = errno;
        throw InputFault(code == ENOENT ? std::string("no such file") : fmt::format("cannot read it: {}", systemErrorText(code)));
    }
    const bool regular = S_ISREG(st.st_mode);
    const bool stream = S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode);
    if (!regular && !stream) throw InputFault(kindRefused(st.st_mode));
    if (regular && static_cast<std::uint64_t>(st.st_size) > limit) tooLarge(limit, true, static_cast<std::uint64_t>(st.st_size));

    Descriptor file;
    // Not blocking, so that opening a FIFO with no writer returns at once.
    file.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | (stream ? O_NONBLOCK : 0));
    if (file.fd < 0) throw InputFault(fmt::format("cannot open it for reading: {}", systemErrorText(errno)));

    std::string bytes;
    if (regular) bytes.reserve(static_cast<std::size_t>(st.st_size));
    char buffer[1 << 16];
    auto idleSince = std::chrono::steady_clock::now();
    for (;;) {
        if (stream) {
            const auto waited = std::chrono::steady_clock::now() - idleSince;
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(kIdleWait - waited);
            if (left.count() <= 0)
                throw InputFault(fmt::format("nothing came from it for {} s (a pipe or FIFO that nothing writes to?)", kIdleWait.count() / 1000));
            pollfd p{file.fd, POLLIN, 0};
            const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
            if (ready < 0) {
                if (errno == EINTR) {
                    checkInterrupted();
                    continue;
                }
                throw InputFault(fmt::format("cannot read it: {}", systemErrorText(errno)));
            }
            if (ready == 0) continue;  // the idle check above ends it
        }
        const ssize_t got = ::read(file.fd, buffer, sizeof buffer);
        if (got < 0) {
            if (errno == EINTR) {
                checkInterrupted();
                continue;
            }
            if (errno == EAGAIN || errno == EWOULDBLOCK) continue;
            throw InputFault(fmt::format("cannot read it: {}", systemErrorText(errno)));
        }
        if (got == 0) break;
        if (bytes.size() + static_cast<std::size_t>(got) > limit) tooLarge(limit, false, 0);
        bytes.append(buffer, static_cast<std::size_t>(got));
        idleSince = std::chrono::steady_clock::now();
    }
    return bytes;
}

}  // namespace rubicon::io
