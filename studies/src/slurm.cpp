#include "rubicon/studies/slurm.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdlib>

extern char** environ;

namespace rubicon::studies {

namespace fs = std::filesystem;

namespace {

std::string firstLine(const std::string& text) {
    const auto end = text.find('\n');
    return text.substr(0, end);
}

// Single quotes for sh: 'it'\''s'.
std::string shellQuoted(const std::string& text) {
    std::string s = "'";
    for (char c : text) s += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return s + "'";
}

bool onPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::string all = path;
    std::string::size_type start = 0;
    while (start <= all.size()) {
        const auto colon = all.find(':', start);
        const std::string folder = all.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
        if (!folder.empty() && ::access((fs::path(folder) / program).c_str(), X_OK) == 0) return true;
        if (colon == std::string::npos) break;
        start = colon + 1;
    }
    return false;
}

}  // namespace

ProgramRun runProgram(const std::vector<std::string>& arguments, std::chrono::seconds deadline) {
    ProgramRun run;
    int outPipe[2], errPipe[2];
    if (::pipe2(outPipe, O_CLOEXEC) != 0) return run;
    if (::pipe2(errPipe, O_CLOEXEC) != 0) {
        ::close(outPipe[0]), ::close(outPipe[1]);
        return run;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, outPipe[1], 1);
    posix_spawn_file_actions_adddup2(&actions, errPipe[1], 2);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    std::vector<char*> argv;
    for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int spawned = ::posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(outPipe[1]), ::close(errPipe[1]);
    if (spawned != 0) {
        ::close(outPipe[0]), ::close(errPipe[0]);
        run.err = fmt::format("cannot start {}", arguments.front());
        return run;
    }
    const auto end = std::chrono::steady_clock::now() + deadline;
    std::array<pollfd, 2> fds{{{outPipe[0], POLLIN, 0}, {errPipe[0], POLLIN, 0}}};
    bool late = false;
    while (fds[0].fd >= 0 || fds[1].fd >= 0) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now()).count();
        if (left <= 0) {
            late = true;
            ::kill(pid, SIGKILL);
            break;
        }
        if (::poll(fds.data(), fds.size(), static_cast<int>(std::min<long long>(left, 1000))) < 0 && errno != EINTR) break;
        for (std::size_t i = 0; i < fds.size(); ++i) {
            if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
            char buffer[4096];
            const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
            if (n > 0) (i == 0 ? run.out : run.err).append(buffer, static_cast<std::size_t>(n));
            else if (n == 0 || errno != EINTR) {
                ::close(fds[i].fd);
                fds[i].fd = -1;
            }
        }
    }
    for (const pollfd& f : fds)
        if (f.fd >= 0) ::close(f.fd);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    run.status = !late && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (late) run.err += fmt::format("{} did not answer within {} s", arguments.front(), deadline.count());
    return run;
}

void requireSlurm() {
    for (const char* program : {"sbatch", "squeue"})
        if (!onPath(program))
            throw SlurmUnreachable(
                fmt::format("Slurm is not reachable: '{}' is not on PATH. Run the study where Slurm's client programs are "
                            "(a cluster's login node; on Debian: apt-get install slurm-client), or without --slurm to run it here",
                            program));
    const ProgramRun run = runProgram({"squeue", "-h", "-o", "%i"}, std::chrono::seconds(30));
    if (run.status != 0)
        throw SlurmUnreachable(
            fmt::format("Slurm is not reachable: its controller does not answer (squeue: {}). Start it (slurmctld, and slurmd "
                        "on the nodes; `sinfo` shows them), or run the study without --slurm to run it here",
                        firstLine(run.err.empty() ? run.out : run.err)));
}

std::string jobScript(const JobScript& job) {
    return fmt::format(
        "#!/bin/sh\n"
        "# Written by `rubicon study --slurm` (docs/studies.md, \"On Slurm\"): array task I of the job runs\n"
        "# slice I of {} of the study's variants that had no result when it was submitted.\n"
        "#SBATCH --job-name={}\n"
        "#SBATCH --output={}/task-%a.log\n"
        "exec {} study {} -o {} --slice \"$SLURM_ARRAY_TASK_ID/{}\" -j \"${{SLURM_CPUS_PER_TASK:-1}}\" --quiet\n",
        job.slices, job.name, job.logs.string(), shellQuoted(job.program.string()), shellQuoted(job.study.string()), shellQuoted(job.folder.string()),
        job.slices);
}

std::string submitArray(const fs::path& script, unsigned slices, const SlurmOptions& options) {
    std::vector<std::string> arguments{"sbatch", "--parsable", fmt::format("--array=0-{}", slices - 1)};
    if (!options.partition.empty()) arguments.push_back("--partition=" + options.partition);
    if (!options.timeLimit.empty()) arguments.push_back("--time=" + options.timeLimit);
    for (const std::string& a : options.sbatchArgs) arguments.push_back(a);
    arguments.push_back(script.string());
    const ProgramRun run = runProgram(arguments, std::chrono::seconds(60));
    if (run.status != 0) throw SlurmUnreachable(fmt::format("sbatch refused the job: {}", firstLine(run.err.empty() ? run.out : run.err)));
    // --parsable: "JOBID" or "JOBID;CLUSTER".
    std::string id = firstLine(run.out);
    if (const auto semicolon = id.find(';'); semicolon != std::string::npos) id.resize(semicolon);
    if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
        throw SlurmUnreachable(fmt::format("sbatch did not say the job's id (it said '{}')", firstLine(run.out)));
    return id;
}

bool jobListed(const std::string& jobId) {
    const ProgramRun run = runProgram({"squeue", "-h", "-j", jobId, "-o", "%i"}, std::chrono::seconds(30));
    // A job that has ended is, after a while, unknown to squeue (which then fails).
    return run.status == 0 && run.out.find_first_not_of(" \n") != std::string::npos;
}

}  // namespace rubicon::studies
