#include "rubicon_process.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <grp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "report_collector.hpp"

namespace rubicon::test {

namespace fs = std::filesystem;

namespace {

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// A scratch folder of this process for captured output.
fs::path captureFolder() {
    static const fs::path folder = [] {
        fs::path f = fs::temp_directory_path() / fmt::format("rubicon-reliability-{}", ::getpid());
        fs::create_directories(f);
        return f;
    }();
    return folder;
}

// User and system time of every child process waited for so far (system() waits for its shell,
// which waits for rubicon).
double childrenCpuSeconds() {
    struct rusage usage {};
    ::getrusage(RUSAGE_CHILDREN, &usage);
    const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

}  // namespace

fs::path rubiconProgram() { return fs::path(RUBICON_PROGRAM); }

ProcessResult runRubicon(const std::vector<std::string>& args, std::chrono::seconds limit, const std::string& shellPrefix) {
    static std::atomic<unsigned> counter{0};
    const unsigned n = counter++;
    const fs::path out = captureFolder() / fmt::format("out.{}", n), err = captureFolder() / fmt::format("err.{}", n);
    ProcessResult r;
    r.command = quoted(rubiconProgram().string());
    for (const std::string& a : args) r.command += " " + quoted(a);
    // coreutils' timeout stops a hang; its own status for that is 124.
    const std::string shell =
        fmt::format("{} timeout -k 5 {} {} </dev/null >{} 2>{}", shellPrefix, limit.count(), r.command, quoted(out.string()), quoted(err.string()));
    const auto start = std::chrono::steady_clock::now();
    const double cpuBefore = childrenCpuSeconds();
    const int raw = std::system(shell.c_str());
    r.cpuSeconds = childrenCpuSeconds() - cpuBefore;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + (WIFSIGNALED(raw) ? WTERMSIG(raw) : 0);
    r.out = readBytes(out);
    r.err = readBytes(err);
    std::error_code ec;
    fs::remove(out, ec);
    fs::remove(err, ec);
    for (std::size_t i = 0; i + 1 < args.size(); ++i)
        if (args[i] == "-o" || args[i] == "--output") keepReports(args[i + 1]);
    return r;
}

RunningRubicon::RunningRubicon(const std::vector<std::string>& args, bool asNobody, const Redirects& redirects) {
    static std::atomic<unsigned> counter{0};
    const unsigned n = counter++;
    out_ = captureFolder() / fmt::format("bg-out.{}", n);
    err_ = captureFolder() / fmt::format("bg-err.{}", n);
    command_ = quoted(rubiconProgram().string());
    for (const std::string& a : args) command_ += " " + quoted(a);
    std::vector<std::string> argv{rubiconProgram().string()};
    argv.insert(argv.end(), args.begin(), args.end());
    start_ = std::chrono::steady_clock::now();
    pid_ = ::fork();
    if (pid_ == 0) {
        const int in = ::open("/dev/null", O_RDONLY);
        const fs::path outPath = redirects.out.empty() ? out_ : redirects.out;
        const fs::path errPath = redirects.err.empty() ? err_ : redirects.err;
        const int o = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
        const int e = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
        ::dup2(in, 0);
        ::dup2(o, 1);
        ::dup2(e, 2);
        if (asNobody && (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(125);
        std::vector<char*> raw;
        for (std::string& a : argv) raw.push_back(a.data());
        raw.push_back(nullptr);
        ::execv(raw[0], raw.data());
        ::_exit(126);
    }
}

RunningRubicon::~RunningRubicon() {
    if (pid_ > 0) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
    }
}

void RunningRubicon::signal(int s) const {
    if (pid_ > 0) ::kill(pid_, s);
}

ProcessResult RunningRubicon::wait(std::chrono::seconds limit) {
    ProcessResult r;
    r.command = command_;
    int raw = 0;
    bool killed = false;
    for (;;) {
        const pid_t done = ::waitpid(pid_, &raw, WNOHANG);
        if (done == pid_) break;
        if (std::chrono::steady_clock::now() - start_ > limit && !killed) {
            ::kill(pid_, SIGKILL);
            killed = true;
        }
        ::usleep(10000);
    }
    pid_ = -1;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    r.status = killed ? 124 : WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + (WIFSIGNALED(raw) ? WTERMSIG(raw) : 0);
    r.out = readBytes(out_);
    r.err = readBytes(err_);
    std::error_code ec;
    fs::remove(out_, ec);
    fs::remove(err_, ec);
    return r;
}

long peakChildMemory() {
    struct rusage usage {};
    ::getrusage(RUSAGE_CHILDREN, &usage);
    return usage.ru_maxrss * 1024L;
}

std::map<std::string, std::string> snapshot(const fs::path& folder) {
    std::map<std::string, std::string> files;
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return files;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
        const std::string name = fs::relative(entry.path(), folder).generic_string();
        if (entry.is_directory()) files[name + "/"] = "";
        else files[name] = readBytes(entry.path());
    }
    return files;
}

std::set<std::string> names(const fs::path& folder) {
    std::set<std::string> all;
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return all;
    for (const auto& entry : fs::recursive_directory_iterator(folder))
        all.insert(fs::relative(entry.path(), folder).generic_string() + (entry.is_directory() ? "/" : ""));
    return all;
}

std::string differences(const std::map<std::string, std::string>& before, const std::map<std::string, std::string>& after) {
    std::string d;
    for (const auto& [name, bytes] : before) {
        auto it = after.find(name);
        if (it == after.end()) d += fmt::format(" '{}' is gone;", name);
        else if (it->second != bytes) d += fmt::format(" '{}' changed ({} bytes, was {});", name, it->second.size(), bytes.size());
    }
    for (const auto& [name, bytes] : after)
        if (!before.count(name)) d += fmt::format(" '{}' appeared;", name);
    return d;
}

std::string goodPlan(const std::string& replace, const std::string& with) {
    std::string text = readBytes(fs::path(RUBICON_SOURCE_ROOT) / "tests/data/bad-input/plan/good.plan.yaml");
    const std::string root = std::string(RUBICON_SOURCE_ROOT) + "/";
    for (std::size_t at; (at = text.find("../../../../")) != std::string::npos;) text.replace(at, 12, root);
    if (!replace.empty()) {
        const std::size_t at = text.find(root + replace);
        if (at == std::string::npos) throw std::runtime_error("the good plan has no " + replace);
        text.replace(at, root.size() + replace.size(), with);
    }
    return text;
}

std::string readBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeBytes(const fs::path& file, const std::string& bytes) {
    if (file.has_parent_path()) fs::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << bytes;
    if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace rubicon::test
