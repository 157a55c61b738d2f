#pragma once
// Runs the real `rubicon` program as a user would, and compares folders byte for byte: the
// reliability tests (docs/reliability.md) judge rubicon by what the command does.

#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace rubicon::test {

struct ProcessResult {
    int status = -1;  // the exit status; 124 when it was stopped for running too long
    std::string out, err;
    double seconds = 0.0;     // wall time
    double cpuSeconds = 0.0;  // processor time, user and system, of the run and what it started
    std::string command;      // as run, for messages
};

// The rubicon program this build made.
std::filesystem::path rubiconProgram();

// Runs `rubicon ARGS...` with stdout and stderr captured, stopped after `limit`; `shellPrefix`
// goes before it in the shell (`ulimit -s 1024;`).
ProcessResult runRubicon(const std::vector<std::string>& args, std::chrono::seconds limit = std::chrono::seconds(120),
                         const std::string& shellPrefix = "");

// A rubicon started in the background, with stdout and stderr captured: for signals mid-run, two
// runs at once, and runs as another user (`asNobody`: uid and gid 65534, for read-only folders,
// which root may write to).
struct Redirects {
    std::filesystem::path out, err;  // instead of capturing them (/dev/full)
};
class RunningRubicon {
public:
    explicit RunningRubicon(const std::vector<std::string>& args, bool asNobody = false, const Redirects& redirects = {});
    ~RunningRubicon();
    RunningRubicon(const RunningRubicon&) = delete;
    RunningRubicon& operator=(const RunningRubicon&) = delete;
    void signal(int signal) const;
    // Waits for it to end (killing it after `limit`: status 124).
    ProcessResult wait(std::chrono::seconds limit = std::chrono::seconds(120));

private:
    int pid_ = -1;
    std::filesystem::path out_, err_;
    std::string command_;
    std::chrono::steady_clock::time_point start_;
};

// The peak resident memory of the largest process this one has waited for, in bytes.
long peakChildMemory();

// Every file under `folder` (hidden ones too), by its path relative to it, with its bytes; a
// folder appears as "name/" with no bytes. Empty when the folder does not exist.
std::map<std::string, std::string> snapshot(const std::filesystem::path& folder);

// The relative paths of everything under `folder` (folders end in '/').
std::set<std::string> names(const std::filesystem::path& folder);

// The names where two snapshots differ ("" when they are the same).
std::string differences(const std::map<std::string, std::string>& before, const std::map<std::string, std::string>& after);

// The text of tests/data/bad-input/plan/good.plan.yaml (the paper's panel) with its paths made
// absolute and, if given, the path `replace` (relative to the source root) changed to `with`.
std::string goodPlan(const std::string& replace = "", const std::string& with = "");

std::string readBytes(const std::filesystem::path& file);
void writeBytes(const std::filesystem::path& file, const std::string& bytes);

}  // namespace rubicon::test
