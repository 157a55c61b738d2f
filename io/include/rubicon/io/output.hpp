#pragma once
// The one output policy of every rubicon command that writes (docs/cli.md, "Outputs"):
//
// - An output is never one of the command's inputs (the same file, by device and inode, however
//   it is spelt), not even with --force.
// - An existing file is replaced only when it is of the kind the command writes there (an MP4 for
//   a video, rubicon's CSV for a table), or with --force.
// - A folder is written only when it is new, empty, or one rubicon wrote for the same purpose (its
//   manifest says so), or with --force; and in it rubicon removes only what its manifest lists.
// - A device, FIFO or socket is never replaced: a text output may be written straight to a
//   character device or a FIFO (/dev/stdout, /dev/null); anything else there is refused.
// - Everything is staged under names unique to the process and committed at the end, as one
//   unit: all of it or, if any part fails, none of it (what was there before is put back).
// - Every target is checked when it is declared, before any work is done.
//
// An OutputTransaction that is destroyed without commit() (an error, an exception, SIGINT)
// removes everything it staged and the folders it created, and changes nothing else.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rubicon/io/input_file.hpp"
#include "rubicon/io/manifest.hpp"

namespace rubicon::io {

// An output that may not or cannot be written: the user's argument or machine, not a bug.
struct OutputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The files a command reads.
class InputSet {
public:
    // Records the file if it exists (its identity, and the path for messages).
    void add(const std::filesystem::path& path);
    // The input that is the same file as `path`, if any.
    std::optional<std::filesystem::path> sameFileAs(const std::filesystem::path& path) const;
    const std::vector<std::filesystem::path>& paths() const { return paths_; }

private:
    std::vector<std::filesystem::path> paths_;
    std::vector<FileIdentity> identities_;
};

// Whether an existing file, by its first bytes (up to 4 KiB), is of the kind an output writes.
using Recogniser = std::function<bool(std::string_view firstBytes)>;

struct FileTarget {
    std::filesystem::path path;
    std::string what;      // for messages: "the video (--video)"
    Recogniser recognise;  // an existing file it may replace without --force (none: only new files)
    bool stream = false;   // text that may go straight to a character device or a FIFO
};

struct FolderTarget {
    std::filesystem::path path;
    std::string what;  // for messages: "the run folder (-o)"
    std::string kind;  // what its manifest says it is: "run", "viewer", "stills", "steps"
    // A folder that collects the outputs of several commands (stills of one task, then of
    // another): what it listed stays, unless rewritten. Otherwise a commit replaces the folder's
    // listed files as a whole set (what the new one does not write again is removed).
    bool accumulate = false;
};

// A folder being written: its files go into a staging folder inside it, which is a complete
// folder of that kind (manifest included, after seal()) before it is committed, so that later
// outputs of the same command can read it.
class StagedFolder {
public:
    const std::filesystem::path& target() const { return target_; }
    const std::filesystem::path& staging() const { return staging_; }
    // Where to write the file `name` (a plain name, no folders) now.
    std::filesystem::path stage(const std::string& name);
    void write(const std::string& name, std::string_view contents);
    void setRunId(std::string runId) { runId_ = std::move(runId); }
    // Writes the manifest of what is staged (hashes included) into the staging folder.
    void seal();

private:
    friend class OutputTransaction;
    std::filesystem::path target_, staging_;
    std::string what_, kind_, runId_;
    std::vector<std::string> names_;
    bool sealed_ = false;
    bool foreign_ = false;  // a non-empty folder that is not rubicon's, written into with --force
    bool accumulate_ = false;
};

class OutputTransaction {
public:
    // `force`: replace files of another kind and write into folders that are not rubicon's.
    OutputTransaction(InputSet inputs, bool force);
    ~OutputTransaction();
    OutputTransaction(const OutputTransaction&) = delete;
    OutputTransaction& operator=(const OutputTransaction&) = delete;

    // Checks a file target now and returns the path to write it to: a staged file beside it, or
    // for a stream target on a device or FIFO, the device itself (write it with write()). Throws
    // OutputError.
    std::filesystem::path file(const FileTarget& target);
    // Writes the whole of a file target whose path file() returned; throws OutputError.
    void write(const std::filesystem::path& staged, std::string_view contents);
    // Checks a folder target now (creating it if it is new) and returns where to write it.
    StagedFolder& folder(const FolderTarget& target);
    // Puts everything in place, all or nothing; throws OutputError (and then nothing changed).
    void commit();

    const InputSet& inputs() const { return inputs_; }

private:
    struct StagedFile {
        std::filesystem::path target, staged;
        std::string what;
        bool direct = false;  // written straight to a device or FIFO
        int fd = -1;          // direct: kept open from the check (a FIFO's reader sees no early end)
    };
    struct Undo;

    void checkNotInput(const std::filesystem::path& path, const std::string& what) const;
    void checkNotTargeted(const std::filesystem::path& path, const std::string& what);
    void createParents(const std::filesystem::path& folder, const std::string& what);
    void commitFolder(StagedFolder& folder, Undo& undo);
    void commitFile(StagedFile& file, Undo& undo);
    void registerDerived();
    bool isTarget(const std::filesystem::path& path) const;

    InputSet inputs_;
    bool force_;
    bool committed_ = false;
    std::vector<std::unique_ptr<StagedFolder>> folders_;
    std::vector<StagedFile> files_;
    std::vector<std::filesystem::path> createdFolders_;  // in the order made
    std::vector<std::filesystem::path> targets_;         // absolute, normalised
    std::vector<std::filesystem::path> backups_;         // removed once everything is in place
};

// A name unique to this process and call, for staged files and folders: ".NAME.rubicon-PID-N".
std::string stagingName(std::string_view name, std::string_view what);

// Removes what a process that no longer runs left staged in `folder` (named by stagingName).
void removeStaleStaging(const std::filesystem::path& folder);

}  // namespace rubicon::io
