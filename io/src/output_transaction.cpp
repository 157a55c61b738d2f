// The output policy (rubicon/io/output.hpp): checking targets, staging, and committing all or
// nothing.
#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>

#include "rubicon/io/interrupt.hpp"
#include "rubicon/io/output.hpp"

namespace rubicon::io {

namespace fs = std::filesystem;

namespace {

std::atomic<unsigned> stagingCounter{0};

std::string errnoText(int code) { return std::strerror(code); }

// What a path is, for messages.
std::string kindOf(const fs::file_status& st) {
    switch (st.type()) {
        case fs::file_type::regular: return "a file";
        case fs::file_type::directory: return "a folder";
        case fs::file_type::character: return "a character device";
        case fs::file_type::block: return "a block device";
        case fs::file_type::fifo: return "a FIFO";
        case fs::file_type::socket: return "a socket";
        default: return "not a file";
    }
}

// The path as written, made absolute and with symlinks resolved where they exist, so that two
// spellings of one place compare equal.
fs::path resolved(const fs::path& path) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (ec) p = fs::absolute(path).lexically_normal();
    return p;
}

std::string firstBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), static_cast<std::streamsize>(head.size()));
    head.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
    return head;
}

void writeAll(int fd, std::string_view bytes, const fs::path& shownAs) {
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            if (errno == EAGAIN || errno == EWOULDBLOCK) {
                pollfd p{fd, POLLOUT, 0};
                if (::poll(&p, 1, static_cast<int>(kIdleWait.count())) <= 0)
                    throw OutputError(
                        fmt::format("cannot write '{}': nothing took what was written for {} s", shownAs.string(), kIdleWait.count() / 1000));
                continue;
            }
            throw OutputError(fmt::format("cannot write '{}': {}", shownAs.string(), errnoText(errno)));
        }
        done += static_cast<std::size_t>(n);
    }
}

void writeNewFile(const fs::path& path, std::string_view bytes, const fs::path& shownAs) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) throw OutputError(fmt::format("cannot write '{}': {}", shownAs.string(), errnoText(errno)));
    try {
        writeAll(fd, bytes, shownAs);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0) throw OutputError(fmt::format("cannot write '{}': {}", shownAs.string(), errnoText(errno)));
}

bool processIsGone(long pid) { return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

const std::regex& stagingPattern() {
    static const std::regex pattern(R"(\.rubicon-(staging|old|partial)-(\d+)-\d+$)");
    return pattern;
}

bool isStagingName(const std::string& name) { return std::regex_search(name, stagingPattern()); }

// An exclusive lock on a folder (flock on the folder itself) while its files are swapped, so that
// two commits into one folder happen one after the other.
class FolderLock {
public:
    explicit FolderLock(const fs::path& folder) {
        fd_ = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
        if (fd_ < 0) throw OutputError(fmt::format("cannot open '{}': {}", folder.string(), errnoText(errno)));
        while (::flock(fd_, LOCK_EX) != 0) {
            if (errno == EINTR) continue;
            const int code = errno;
            ::close(fd_);
            fd_ = -1;
            throw OutputError(fmt::format("cannot lock '{}': {}", folder.string(), errnoText(code)));
        }
    }
    ~FolderLock() {
        if (fd_ >= 0) ::close(fd_);  // releases the lock
    }
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

private:
    int fd_ = -1;
};

}  // namespace

std::string stagingName(std::string_view name, std::string_view what) {
    const unsigned n = stagingCounter++;
    if (name.empty()) return fmt::format(".rubicon-{}-{}-{}", what, ::getpid(), n);
    return fmt::format(".{}.rubicon-{}-{}-{}", name, what, ::getpid(), n);
}

void removeStaleStaging(const fs::path& folder) {
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::smatch m;
        if (!std::regex_search(name, m, stagingPattern())) continue;
        if (!processIsGone(std::stol(m[2].str()))) continue;
        std::error_code ignored;
        fs::remove_all(it->path(), ignored);
    }
}

// ---- InputSet -----------------------------------------------------------------------------------

void InputSet::add(const fs::path& path) {
    if (auto id = identityOf(path)) {
        if (std::find(identities_.begin(), identities_.end(), *id) != identities_.end()) return;
        identities_.push_back(*id);
        paths_.push_back(path);
    }
}

std::optional<fs::path> InputSet::sameFileAs(const fs::path& path) const {
    const auto id = identityOf(path);
    if (!id) return std::nullopt;
    for (std::size_t i = 0; i < identities_.size(); ++i)
        if (identities_[i] == *id) return paths_[i];
    return std::nullopt;
}

// ---- StagedFolder -------------------------------------------------------------------------------

fs::path StagedFolder::stage(const std::string& name) {
    if (name.empty() || name.find('/') != std::string::npos || name == "." || name == ".." || name == kManifestName)
        throw std::invalid_argument(fmt::format("'{}' is not a plain file name for a staged folder", name));
    if (std::find(names_.begin(), names_.end(), name) == names_.end()) names_.push_back(name);
    sealed_ = false;
    return staging_ / name;
}

void StagedFolder::write(const std::string& name, std::string_view contents) { writeNewFile(stage(name), contents, target_ / name); }

void StagedFolder::seal() {
    Manifest m;
    m.kind = kind_;
    m.runId = runId_;
    for (const std::string& name : names_) {
        const fs::path p = staging_ / name;
        std::error_code ec;
        const auto bytes = fs::file_size(p, ec);
        if (ec) throw OutputError(fmt::format("cannot write '{}': it was not made", (target_ / name).string()));
        Digest digest;
        try {
            digest = hashFile(p);
        } catch (const std::exception& e) {
            throw OutputError(e.what());
        }
        m.files.push_back({name, static_cast<std::uint64_t>(bytes), digest});
    }
    writeNewFile(staging_ / kManifestName, m.toJson(), target_ / kManifestName);
    sealed_ = true;
}

// ---- OutputTransaction --------------------------------------------------------------------------

// What to do, in reverse, to put things back as they were.
struct OutputTransaction::Undo {
    std::vector<std::pair<fs::path, fs::path>> renames;  // each (from, to) rename to make, last first
    // A rename from -> to was done: undone by to -> from.
    void renamed(const fs::path& from, const fs::path& to) { renames.emplace_back(to, from); }
    // Undone by renaming `from` to `to` (a hard-linked backup back over its file).
    void restore(const fs::path& from, const fs::path& to) { renames.emplace_back(from, to); }
    void rollback() noexcept {
        for (auto it = renames.rbegin(); it != renames.rend(); ++it) {
            std::error_code ec;
            fs::rename(it->first, it->second, ec);
        }
        renames.clear();
    }
};

OutputTransaction::OutputTransaction(InputSet inputs, bool force) : inputs_(std::move(inputs)), force_(force) {}

OutputTransaction::~OutputTransaction() {
    std::error_code ec;
    for (StagedFile& f : files_) {
        if (f.fd >= 0) ::close(f.fd);
        if (!f.direct && !committed_) fs::remove(f.staged, ec);
    }
    for (const auto& folder : folders_) fs::remove_all(folder->staging_, ec);
    for (const fs::path& b : backups_) fs::remove_all(b, ec);
    if (!committed_) {
        // Deepest first; only what is empty now (a folder we made holds nothing of anyone else's).
        for (auto it = createdFolders_.rbegin(); it != createdFolders_.rend(); ++it) {
            if (fs::is_directory(*it, ec) && fs::is_empty(*it, ec)) fs::remove(*it, ec);
        }
    }
}

void OutputTransaction::checkNotInput(const fs::path& path, const std::string& what) const {
    if (auto input = inputs_.sameFileAs(path))
        throw OutputError(fmt::format("{} '{}' is an input of this command (the same file as '{}'); rubicon never writes over its inputs", what,
                                      path.string(), input->string()));
}

bool OutputTransaction::isTarget(const fs::path& path) const { return std::find(targets_.begin(), targets_.end(), resolved(path)) != targets_.end(); }

void OutputTransaction::checkNotTargeted(const fs::path& path, const std::string& what) {
    if (isTarget(path)) throw OutputError(fmt::format("{} '{}' is given as another output of this command too", what, path.string()));
    targets_.push_back(path);
}

void OutputTransaction::createParents(const fs::path& folder, const std::string& what) {
    std::vector<fs::path> missing;
    fs::path p = folder;
    std::error_code ec;
    while (!p.empty() && !fs::exists(fs::symlink_status(p, ec))) {
        missing.push_back(p);
        if (p == p.parent_path()) break;
        p = p.parent_path();
    }
    if (!p.empty() && fs::exists(p, ec) && !fs::is_directory(p, ec))
        throw OutputError(
            fmt::format("{} '{}' cannot be made: '{}' is {}, not a folder", what, folder.string(), p.string(), kindOf(fs::status(p, ec))));
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        if (!fs::create_directory(*it, ec) && ec)
            throw OutputError(fmt::format("cannot make the folder '{}' for {}: {}", it->string(), what, ec.message()));
        createdFolders_.push_back(*it);
    }
}

fs::path OutputTransaction::file(const FileTarget& target) {
    const std::string& what = target.what;
    if (target.path.empty()) throw OutputError(fmt::format("{}: no file name given", what));
    const std::string spelt = target.path.string();
    if (spelt.back() == '/') throw OutputError(fmt::format("{} '{}' names a folder; give a file name", what, spelt));
    const fs::path path = resolved(target.path);
    checkNotTargeted(path, what);
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    StagedFile staged;
    staged.target = path;
    staged.what = what;
    if (fs::exists(st)) {
        checkNotInput(path, what);
        if (fs::is_directory(st)) throw OutputError(fmt::format("{} '{}' is a folder; it is written as a file", what, spelt));
        if (fs::is_regular_file(st)) {
            const std::string head = firstBytes(path);
            const bool empty = fs::file_size(path, ec) == 0;
            if (!empty && !force_ && !(target.recognise && target.recognise(head)))
                throw OutputError(
                    fmt::format("{} '{}' exists and is not a file rubicon writes there; rubicon does not replace it: "
                                "give another name, or --force to replace it",
                                what, spelt));
        } else if ((fs::is_character_file(st) || fs::is_fifo(st)) && target.stream) {
            staged.direct = true;
            staged.staged = path;
            staged.fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
            if (staged.fd < 0) {
                const int code = errno;
                if (code == ENXIO) throw OutputError(fmt::format("{} '{}' is a FIFO that nothing reads from", what, spelt));
                throw OutputError(fmt::format("cannot write {} '{}': {}", what, spelt, errnoText(code)));
            }
            files_.push_back(staged);
            return path;
        } else {
            throw OutputError(fmt::format("{} '{}' is {}; it is written only to a regular file{}", what, spelt, kindOf(st),
                                          target.stream ? ", a character device or a FIFO" : ""));
        }
    } else {
        createParents(path.parent_path(), what);
    }
    removeStaleStaging(path.parent_path());
    staged.staged = path.parent_path() / stagingName(path.filename().string(), "partial");
    const int fd = ::open(staged.staged.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) throw OutputError(fmt::format("cannot write {} in '{}': {}", what, path.parent_path().string(), errnoText(errno)));
    ::close(fd);
    files_.push_back(staged);
    return staged.staged;
}

void OutputTransaction::write(const fs::path& returned, std::string_view contents) {
    for (StagedFile& f : files_) {
        if (f.staged != returned) continue;
        if (f.direct) {
            // Blocking from here on: a FIFO's reader takes it at its own pace.
            const int flags = ::fcntl(f.fd, F_GETFL);
            if (flags >= 0) ::fcntl(f.fd, F_SETFL, flags & ~O_NONBLOCK);
            writeAll(f.fd, contents, f.target);
            return;
        }
        writeNewFile(f.staged, contents, f.target);
        return;
    }
    throw std::logic_error(fmt::format("'{}' is not a file of this output transaction", returned.string()));
}

StagedFolder& OutputTransaction::folder(const FolderTarget& target) {
    const std::string& what = target.what;
    if (target.path.empty()) throw OutputError(fmt::format("{}: no folder given", what));
    const fs::path path = resolved(target.path);
    const std::string spelt = target.path.string();
    checkNotTargeted(path, what);
    auto folder = std::make_unique<StagedFolder>();
    folder->target_ = path;
    folder->what_ = what;
    folder->kind_ = target.kind;
    folder->accumulate_ = target.accumulate;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (fs::exists(st)) {
        if (!fs::is_directory(st)) throw OutputError(fmt::format("{} '{}' is {}; it is written as a folder", what, spelt, kindOf(st)));
        removeStaleStaging(path);
        std::optional<Manifest> manifest;
        bool damaged = false;
        try {
            manifest = readManifest(path);
        } catch (const ManifestFault&) {
            damaged = true;
        }
        if (manifest && manifest->kind != target.kind && !force_)
            throw OutputError(
                fmt::format("{} '{}' holds rubicon's {} output, not a {} folder (its {} says so); give another folder, "
                            "or --force to write into it",
                            what, spelt, manifest->kind, target.kind, kManifestName));
        if (damaged && !force_)
            throw OutputError(
                fmt::format("{} '{}' has a {} that is damaged, so rubicon cannot tell which files are its own; give "
                            "another folder, or --force to write into it",
                            what, spelt, kManifestName));
        if (!manifest || manifest->kind != target.kind) {
            bool empty = true;
            for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
                if (!isStagingName(it->path().filename().string())) empty = false;
            if (!empty && !force_)
                throw OutputError(
                    fmt::format("{} '{}' is not empty and was not written by rubicon (it has no {}): rubicon writes only "
                                "into a new or empty folder, or one it wrote itself, and never empties a folder of yours; "
                                "give another folder, or --force to write beside what is there",
                                what, spelt, kManifestName));
            folder->foreign_ = !empty || manifest.has_value() || damaged;
        }
    } else {
        createParents(path, what);
    }
    folder->staging_ = path / stagingName("", "staging");
    if (!fs::create_directory(folder->staging_, ec) || ec)
        throw OutputError(fmt::format("cannot write {} in '{}': {}", what, spelt, ec ? ec.message() : std::string("it exists")));
    folders_.push_back(std::move(folder));
    return *folders_.back();
}

void OutputTransaction::commitFolder(StagedFolder& f, Undo& undo) {
    if (!f.sealed_) f.seal();
    const FolderLock lock(f.target_);
    std::optional<Manifest> old;
    try {
        old = readManifest(f.target_);
    } catch (const ManifestFault&) {
        if (!force_) throw OutputError(fmt::format("{} '{}': its {} was damaged meanwhile", f.what_, f.target_.string(), kManifestName));
    }
    const bool ours = old && old->kind == f.kind_ && !f.foreign_;
    std::error_code ec;
    // What goes: the new files' names where they exist, and what the old manifest listed (its
    // files, and what later commands added) unless another output of this command rewrites it,
    // or the folder collects (then what was listed stays listed).
    std::vector<std::string> clear = f.names_;
    if (ours && f.accumulate_) {
        Manifest merged = *readManifest(f.staging_);
        for (const ManifestFile& file : old->files)
            if (!merged.find(file.name) && fs::exists(fs::symlink_status(f.target_ / file.name, ec))) merged.files.push_back(file);
        for (const std::string& name : old->derived)
            if (!merged.lists(name)) merged.derived.push_back(name);
        std::sort(merged.files.begin(), merged.files.end(), [](const ManifestFile& a, const ManifestFile& b) { return a.name < b.name; });
        writeNewFile(f.staging_ / kManifestName, merged.toJson(), f.target_ / kManifestName);
    } else if (ours) {
        auto consider = [&](const std::string& name) {
            if (std::find(clear.begin(), clear.end(), name) != clear.end()) return;
            if (isTarget(f.target_ / name)) return;
            clear.push_back(name);
        };
        for (const ManifestFile& file : old->files) consider(file.name);
        for (const std::string& name : old->derived) consider(name);
    }
    for (const std::string& name : clear) {
        const fs::path p = f.target_ / name;
        if (fs::exists(fs::symlink_status(p, ec))) checkNotInput(p, fmt::format("'{}' in {}", name, f.what_));
    }
    const fs::path backup = f.target_ / stagingName("", "old");
    if (!fs::create_directory(backup, ec) || ec)
        throw OutputError(fmt::format("cannot write {} in '{}': {}", f.what_, f.target_.string(), ec.message()));
    backups_.push_back(backup);
    auto move = [&](const fs::path& from, const fs::path& to) {
        std::error_code e;
        fs::rename(from, to, e);
        if (e) throw OutputError(fmt::format("cannot put {} in place in '{}': {}", f.what_, f.target_.string(), e.message()));
        undo.renamed(from, to);
    };
    // A listed folder (a viewer in a run folder) goes whole when it holds only what its own
    // manifest lists; otherwise only that goes, and what someone else put there stays.
    auto moveAside = [&](const std::string& name) {
        const fs::path p = f.target_ / name;
        if (!fs::exists(fs::symlink_status(p, ec))) return;
        if (!fs::is_directory(fs::symlink_status(p, ec))) return move(p, backup / name);
        std::optional<Manifest> inner;
        try {
            inner = readManifest(p);
        } catch (const ManifestFault&) {}
        if (!inner) return;  // not provably rubicon's: left alone
        bool onlyListed = true;
        for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
            const std::string entry = it->path().filename().string();
            if (entry != kManifestName && !inner->lists(entry) && !isStagingName(entry)) onlyListed = false;
        }
        if (onlyListed) return move(p, backup / name);
        fs::create_directory(backup / name, ec);
        for (const ManifestFile& file : inner->files)
            if (fs::exists(fs::symlink_status(p / file.name, ec))) move(p / file.name, backup / name / file.name);
        move(p / kManifestName, backup / name / kManifestName);
    };
    // The manifest goes first and comes back last, so that a reader never sees a manifest beside
    // files of another run.
    if (fs::exists(fs::symlink_status(f.target_ / kManifestName, ec))) move(f.target_ / kManifestName, backup / kManifestName);
    for (const std::string& name : clear) moveAside(name);
    for (const std::string& name : f.names_) move(f.staging_ / name, f.target_ / name);
    move(f.staging_ / kManifestName, f.target_ / kManifestName);
}

void OutputTransaction::commitFile(StagedFile& f, Undo& undo) {
    if (f.direct) return;
    checkNotInput(f.target, f.what);
    std::error_code ec;
    if (fs::exists(fs::symlink_status(f.target, ec))) {
        // A hard link keeps the old file in place until the new one replaces it, and lets it come
        // back if a later part of the commit fails.
        const fs::path backup = f.target.parent_path() / stagingName(f.target.filename().string(), "old");
        if (::link(f.target.c_str(), backup.c_str()) == 0) {
            backups_.push_back(backup);
            fs::rename(f.staged, f.target, ec);
            if (ec) throw OutputError(fmt::format("cannot put {} in place at '{}': {}", f.what, f.target.string(), ec.message()));
            undo.restore(backup, f.target);
            return;
        }
        fs::rename(f.target, backup, ec);
        if (ec) throw OutputError(fmt::format("cannot replace {} '{}': {}", f.what, f.target.string(), ec.message()));
        backups_.push_back(backup);
        undo.renamed(f.target, backup);
    }
    fs::rename(f.staged, f.target, ec);
    if (ec) throw OutputError(fmt::format("cannot put {} in place at '{}': {}", f.what, f.target.string(), ec.message()));
    undo.renamed(f.staged, f.target);
}

void OutputTransaction::registerDerived() {
    // An output placed in a folder rubicon wrote (a viewer in a run folder) is listed in that
    // folder's manifest, so that the folder's next run may take it away with the rest.
    for (const fs::path& target : targets_) {
        const fs::path parent = target.parent_path();
        const std::string name = target.filename().string();
        try {
            if (!readManifest(parent)) continue;
            const FolderLock lock(parent);
            std::optional<Manifest> m = readManifest(parent);
            if (!m || m->lists(name)) continue;
            m->derived.push_back(name);
            const fs::path staged = parent / stagingName(kManifestName, "partial");
            writeNewFile(staged, m->toJson(), parent / kManifestName);
            std::error_code ec;
            fs::rename(staged, parent / kManifestName, ec);
            if (ec) fs::remove(staged, ec);
        } catch (const std::exception&) {
            // Bookkeeping only: the output is in place either way.
        }
    }
}

void OutputTransaction::commit() {
    if (committed_) return;
    // A signal that came during work no loop of the command checked for (a library's long call:
    // IFC++ reading a model, the convex split of its meshes) still stops the command here: the
    // previous outputs stay as they were, and the caller's unwinding removes the staging.
    checkInterrupted();
    Undo undo;
    try {
        for (const auto& folder : folders_) commitFolder(*folder, undo);
        for (StagedFile& file : files_) commitFile(file, undo);
    } catch (...) {
        undo.rollback();
        throw;
    }
    committed_ = true;
    registerDerived();
}

}  // namespace rubicon::io
