// The output policy (docs/cli.md, "Outputs") as a table: every output of every command that
// writes, run through each way a user's files could be lost: the output is one of the inputs, a
// folder of someone else's, a device, under a folder that does not exist, in a folder the user may
// not write, the command is stopped by a signal mid-run, and two runs write it at once. The real
// `rubicon` is run each time. A command that writes and is in no row fails
// OutputSafety.EveryCommandIsInTheTable, so a new command cannot skip the policy.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "rubicon_process.hpp"
#include "test_support.hpp"

using namespace rubicon;
namespace fs = std::filesystem;

namespace {

// What the rows read: made once per test.
struct Workspace {
    fs::path root;
    fs::path plan;      // the paper's panel, its paths absolute
    fs::path steps;     // a step script, its paths absolute
    fs::path run;       // a run folder of the plan
    fs::path building;  // the demonstration building (slow: for signals mid-run)
    fs::path table;     // the import example's components table, its base plan (paths absolute) and areas beside it
    fs::path fresh(const std::string& name) const { return root / "made" / name; }
};

enum class Shape { file, folder };

struct Output {
    std::string name;     // as tests are named: "simulate -o"
    std::string command;  // the subcommand
    Shape shape = Shape::file;
    bool stream = false;      // may be written straight to a character device or a FIFO
    std::string writes;       // folders: a file it writes there
    bool fixedPlace = false;  // where it goes is not an argument (render's RUN/stills)
    std::function<std::vector<std::string>(const Workspace&, const fs::path& at)> args;
    std::function<fs::path(const Workspace&)> input;  // one of its inputs (none: it reads none)
    std::function<fs::path(const Workspace&)> place;  // fixed-place outputs: where it goes
    // The same output made slowly (seconds), for a signal to arrive mid-run; none: the normal run.
    std::function<std::vector<std::string>(const Workspace&, const fs::path& at)> slow;
};

void PrintTo(const Output& o, std::ostream* os) { *os << o.name; }

fs::path inputPlan(const Workspace& w) { return w.plan; }
fs::path inputReport(const Workspace& w) { return w.run / "report.json"; }
// A study of two variants of the panel's plan (docs/studies.md), beside the workspace's inputs.
fs::path inputStudy(const Workspace& w) {
    const fs::path study = w.root / "study-input" / "panel.study.yaml";
    if (!fs::exists(study))
        test::writeBytes(study, fmt::format("study: panel\nbase: {}\naxes:\n  - {{path: agents.crew.crew, values: [3, 4]}}\n", w.plan.string()));
    return study;
}

std::vector<Output> table() {
    using Args = std::vector<std::string>;
    static int unique = 0;
    return {
        {"simulate -o",
         "simulate",
         Shape::folder,
         false,
         "report.json",
         false,
         [](const Workspace& w, const fs::path& at) {
             return Args{"simulate", w.plan.string(), "-o", at.string(), "-q"};
         },
         inputPlan,
         {},
         [](const Workspace& w, const fs::path& at) {
             return Args{"simulate", w.building.string(), "-o", at.string(), "-q"};
         }},
        {"simulate --trace",
         "simulate",
         Shape::folder,
         false,
         "trace.jsonl",
         false,
         [](const Workspace& w, const fs::path& at) { return Args{"simulate", w.plan.string(), "-o", at.string(), "--trace", "-q"}; },
         inputPlan,
         {},
         [](const Workspace& w, const fs::path& at) { return Args{"simulate", w.building.string(), "-o", at.string(), "--trace", "-q"}; }},
        {"simulate --video",
         "simulate",
         Shape::file,
         false,
         "",
         false,
         [](const Workspace& w, const fs::path& at) {
             return Args{"simulate", w.plan.string(), "-o", w.fresh(fmt::format("video-run-{}", unique++)).string(), "--video", at.string(),
                         "--speed",  "600",           "-q"};
         },
         inputPlan,
         {},
         [](const Workspace& w, const fs::path& at) {
             return Args{"simulate", w.building.string(), "-o", w.fresh(fmt::format("video-run-{}", unique++)).string(),
                         "--video",  at.string(),         "-q"};
         }},
        {"simulate --viewer",
         "simulate",
         Shape::folder,
         false,
         "index.html",
         true,
         [](const Workspace& w, const fs::path&) { return Args{"simulate", w.plan.string(), "-o", w.run.string(), "--viewer", "-q"}; },
         inputPlan,
         [](const Workspace& w) { return w.run / "viewer"; },
         {}},
        {"steps -o",
         "steps",
         Shape::folder,
         false,
         "steps.csv",
         false,
         [](const Workspace& w, const fs::path& at) {
             return Args{"steps", w.steps.string(), "-o", at.string(), "-q"};
         },
         [](const Workspace& w) { return w.steps; },
         {},
         {}},
        {"compare --csv",
         "compare",
         Shape::file,
         true,
         "",
         false,
         [](const Workspace& w, const fs::path& at) {
             return Args{"compare", w.plan.string(), "--csv", at.string(), "-q"};
         },
         inputPlan,
         {},
         [](const Workspace& w, const fs::path& at) {
             return Args{"compare", w.building.string(), "--csv", at.string(), "-q"};
         }},
        {"generate-building -o",
         "generate-building",
         Shape::file,
         true,
         "",
         false,
         [](const Workspace&, const fs::path& at) {
             return Args{"generate-building", "-o", at.string(), "-q"};
         },
         {},
         {},
         {}},
        {"study -o",
         "study",
         Shape::folder,
         false,
         "study.csv",
         false,
         [](const Workspace& w, const fs::path& at) {
             return Args{"study", inputStudy(w).string(), "-o", at.string(), "-q"};
         },
         inputStudy,
         {},
         {}},
        {"import csv -o",
         "import",
         Shape::file,
         true,
         "",
         false,
         [](const Workspace& w, const fs::path& at) {
             const fs::path folder = w.table.parent_path();
             return Args{"import",
                         "csv",
                         w.table.string(),
                         "--base",
                         (folder / "import-base.plan.yaml").string(),
                         "--delivery-areas",
                         (folder / "delivery-areas.csv").string(),
                         "-o",
                         at.string(),
                         "-q"};
         },
         [](const Workspace& w) { return w.table; },
         {},
         {}},
        {"render --video",
         "render",
         Shape::file,
         false,
         "",
         false,
         [](const Workspace& w, const fs::path& at) {
             return Args{"render", w.run.string(), "--video", at.string(), "--speed", "600", "--width", "320", "--height", "180", "-q"};
         },
         inputReport,
         {},
         [](const Workspace& w, const fs::path& at) { return Args{"render", w.run.string(), "--video", at.string(), "--speed", "1", "-q"}; }},
        {"render --overview",
         "render",
         Shape::folder,
         false,
         "overview.png",
         true,
         [](const Workspace& w, const fs::path&) { return Args{"render", w.run.string(), "--overview", "--width", "320", "--height", "180", "-q"}; },
         inputReport,
         [](const Workspace& w) { return w.run / "stills"; },
         {}},
        {"export --gltf",
         "export",
         Shape::file,
         false,
         "",
         false,
         [](const Workspace& w, const fs::path& at) {
             return Args{"export", w.run.string(), "--gltf", at.string(), "-q"};
         },
         inputReport,
         {},
         {}},
        {"export --msproject",
         "export",
         Shape::file,
         true,
         "",
         false,
         [](const Workspace& w, const fs::path& at) {
             return Args{"export", w.run.string(), "--msproject", at.string(), "-q"};
         },
         inputReport,
         {},
         {}},
        {"export --csv",
         "export",
         Shape::file,
         true,
         "",
         false,
         [](const Workspace& w, const fs::path& at) {
             return Args{"export", w.run.string(), "--csv", at.string(), "-q"};
         },
         inputReport,
         {},
         {}},
        {"view -o",
         "view",
         Shape::folder,
         false,
         "index.html",
         false,
         [](const Workspace& w, const fs::path& at) {
             return Args{"view", w.run.string(), "-o", at.string(), "-q"};
         },
         inputReport,
         {},
         {}},
        {"report -o",
         "report",
         Shape::file,
         true,
         "",
         false,
         [](const Workspace& w, const fs::path& at) {
             return Args{"report", w.run.string(), "-o", at.string(), "-q"};
         },
         inputReport,
         {},
         {}},
    };
}

// The commands that write nothing.
const std::set<std::string> kReadOnlyCommands{"validate", "check", "explain", "audit", "help", "completion"};

std::string caseName(const ::testing::TestParamInfo<Output>& info) {
    std::string name = info.param.name;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

// Names rubicon stages under; none may be left anywhere once a command has ended.
std::vector<std::string> stagingLeft(const fs::path& folder) {
    static const std::regex staging(R"(\.rubicon-(staging|old|partial)-\d+-\d+$)");
    std::vector<std::string> left;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
        if (std::regex_search(it->path().filename().string(), staging)) left.push_back(it->path().string());
    return left;
}

class OutputPolicy : public ::testing::TestWithParam<Output> {
protected:
    void SetUp() override {
        w_.root = test::temporaryFolder();
        w_.plan = w_.root / "inputs" / "panel.plan.yaml";
        test::writeBytes(w_.plan, test::goodPlan());
        std::string steps = test::readBytes(test::sourceRoot() / "scenes/engine-demo/steps.yaml");
        for (std::size_t at; (at = steps.find("../../robots/")) != std::string::npos;)
            steps.replace(at, 13, (test::sourceRoot() / "robots").string() + "/");
        w_.steps = w_.root / "inputs" / "demo.steps.yaml";
        test::writeBytes(w_.steps, steps);
        w_.run = w_.root / "inputs" / "run";
        const auto sim = test::runRubicon({"simulate", w_.plan.string(), "-o", w_.run.string(), "-q"});
        ASSERT_EQ(sim.status, 0) << sim.err;
        w_.building = test::sourceRoot() / "scenes/demo-building/building.plan.yaml";
        const fs::path example = test::sourceRoot() / "scenes/import-example";
        w_.table = w_.root / "inputs" / "components.csv";
        test::writeBytes(w_.table, test::readBytes(example / "components.csv"));
        test::writeBytes(w_.root / "inputs" / "delivery-areas.csv", test::readBytes(example / "delivery-areas.csv"));
        std::string base = test::readBytes(example / "base.plan.yaml");
        for (std::size_t at; (at = base.find("../../")) != std::string::npos;) base.replace(at, 6, test::sourceRoot().string() + "/");
        test::writeBytes(w_.root / "inputs" / "import-base.plan.yaml", base);
        // Where outputs go; anyone may make folders in it (as in /tmp), for the runs as nobody.
        fs::create_directories(w_.root / "made");
        ::chmod((w_.root / "made").c_str(), 01777);
        inputsBefore_ = test::snapshot(w_.root / "inputs");
    }
    void TearDown() override {
        // Whatever a case did, the inputs are as they were (a fixed-place output lives among them)
        // and nothing staged is left.
        const Output& o = GetParam();
        auto after = test::snapshot(w_.root / "inputs");
        if (o.fixedPlace) {
            const std::string prefix = fs::relative(o.place(w_), w_.root / "inputs").generic_string() + "/";
            auto drop = [&](std::map<std::string, std::string>& m) {
                for (auto it = m.begin(); it != m.end();) it = it->first.starts_with(prefix) ? m.erase(it) : std::next(it);
                m.erase("run/rubicon-manifest.json");  // a fixed-place output registers with its run folder
            };
            drop(after);
            drop(inputsBefore_);
        }
        EXPECT_EQ(test::differences(inputsBefore_, after), "") << "the inputs changed";
        EXPECT_EQ(stagingLeft(w_.root), std::vector<std::string>{});
    }
    // Where this row's output goes in this case: the row's fixed place, or `otherwise`.
    fs::path target(const fs::path& otherwise) const { return GetParam().fixedPlace ? GetParam().place(w_) : otherwise; }
    std::vector<std::string> args(const fs::path& at, std::vector<std::string> extra = {}) const {
        std::vector<std::string> a = GetParam().args(w_, at);
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    }

    Workspace w_;
    std::map<std::string, std::string> inputsBefore_;
};

// ---- the output is one of the inputs -----------------------------------------------------------

TEST_P(OutputPolicy, AnInputIsNeverWrittenOverNotEvenWithForce) {
    const Output& o = GetParam();
    if (!o.input) GTEST_SKIP() << o.name << " reads no input";
    const fs::path input = o.input(w_);
    if (o.shape == Shape::file) {
        // The input itself, and another name of it (a hard link elsewhere).
        const fs::path link = w_.root / "made" / "link-to-input";
        fs::create_hard_link(input, link);
        for (const fs::path& at : {input, link}) {
            for (bool force : {false, true}) {
                const auto r = test::runRubicon(args(at, force ? std::vector<std::string>{"--force"} : std::vector<std::string>{}));
                EXPECT_EQ(r.status, 2) << r.command << "\n" << r.err;
                EXPECT_NE(r.err.find("is an input of this command"), std::string::npos) << r.err;
            }
        }
        EXPECT_EQ(test::readBytes(link), test::readBytes(input));
        return;
    }
    // A folder: the input given as the folder, and the input inside the folder under a name the
    // command writes there, with --force.
    if (!o.fixedPlace) {
        const auto r = test::runRubicon(args(input));
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_NE(r.err.find("it is written as a folder"), std::string::npos) << r.err;
    }
    const fs::path folder = target(w_.root / "made" / "holds-input");
    fs::create_directories(folder);
    fs::create_hard_link(input, folder / o.writes);
    const auto r = test::runRubicon(args(folder, {"--force"}));
    EXPECT_EQ(r.status, 2) << r.command << "\n" << r.err;
    EXPECT_NE(r.err.find("is an input of this command"), std::string::npos) << r.err;
    EXPECT_EQ(test::readBytes(folder / o.writes), test::readBytes(input));
    fs::remove(folder / o.writes);
    if (o.fixedPlace) fs::remove_all(folder);
}

// ---- a folder of someone else's ----------------------------------------------------------------

TEST_P(OutputPolicy, AFolderOfSomeoneElsesIsNeverEmptiedOrWrittenIntoUnasked) {
    const Output& o = GetParam();
    const fs::path folder = target(w_.root / "made" / "documents");
    test::writeBytes(folder / "letter.txt", "my own words\n");
    test::writeBytes(folder / "notes" / "todo.txt", "more\n");
    const auto before = test::snapshot(folder);
    const auto r = test::runRubicon(args(folder));
    EXPECT_EQ(r.status, 2) << r.command << "\n" << r.err;
    EXPECT_EQ(test::differences(before, test::snapshot(folder)), "");
    if (o.shape == Shape::file) {
        EXPECT_NE(r.err.find("is a folder"), std::string::npos) << r.err;
        return;
    }
    EXPECT_NE(r.err.find("was not written by rubicon"), std::string::npos) << r.err;
    // With --force it writes beside them, and takes nothing of theirs.
    const auto forced = test::runRubicon(args(folder, {"--force"}));
    EXPECT_EQ(forced.status, 0) << forced.command << "\n" << forced.err;
    EXPECT_TRUE(fs::exists(folder / o.writes)) << o.writes;
    for (const auto& [name, bytes] : before)
        if (!name.ends_with("/")) {
            EXPECT_EQ(test::readBytes(folder / name), bytes) << name;
        }
    // ... and a later run there replaces only what it wrote.
    const auto again = test::runRubicon(args(folder));
    EXPECT_EQ(again.status, 0) << again.err;
    for (const auto& [name, bytes] : before)
        if (!name.ends_with("/")) {
            EXPECT_EQ(test::readBytes(folder / name), bytes) << name;
        }
    if (o.fixedPlace) fs::remove_all(folder);
}

// ---- a device, a FIFO ----------------------------------------------------------------------------

TEST_P(OutputPolicy, ADeviceIsWrittenToOrRefusedButNeverReplacedByRootOrAnyone) {
    const Output& o = GetParam();
    fs::path at = "/dev/null";
    if (o.fixedPlace) {
        at = o.place(w_);
        fs::create_symlink("/dev/null", at);
    }
    for (bool nobody : {false, true}) {
        SCOPED_TRACE(nobody ? "as nobody" : "as this user");
        test::RunningRubicon running(args(at), nobody);
        const auto r = running.wait();
        EXPECT_TRUE(fs::is_character_file("/dev/null"));
        if (o.stream && o.shape == Shape::file) {
            EXPECT_EQ(r.status, 0) << r.command << "\n" << r.err;
        } else {
            EXPECT_EQ(r.status, 2) << r.command << "\n" << r.err;
            // As nobody, a fixed-place output's run folder (root's) is the first thing it may not write.
            const bool either = nobody && o.fixedPlace && r.err.find("Permission denied") != std::string::npos;
            EXPECT_TRUE(either || r.err.find("is a character device") != std::string::npos) << r.err;
        }
    }
    if (o.fixedPlace) fs::remove(at);
    if (!o.stream || o.shape != Shape::file) return;
    // A device that takes nothing: the error is the device's, and the status 2.
    const auto full = test::runRubicon(args("/dev/full"));
    EXPECT_EQ(full.status, 2) << full.err;
    EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
    // A FIFO that nothing reads: refused at once, not waited on.
    const fs::path fifo = w_.root / "made" / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    const auto lonely = test::runRubicon(args(fifo), std::chrono::seconds(20));
    EXPECT_EQ(lonely.status, 2) << lonely.err;
    EXPECT_NE(lonely.err.find("nothing reads from"), std::string::npos) << lonely.err;
    // ... and one that is read takes the output.
    std::string received;
    std::thread reader([&] { received = test::readBytes(fifo); });
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the reader opens first
    const auto read = test::runRubicon(args(fifo));
    reader.join();
    EXPECT_EQ(read.status, 0) << read.err;
    EXPECT_FALSE(received.empty());
    EXPECT_TRUE(fs::is_fifo(fifo));
}

// ---- a folder that does not exist, one that may not be written -------------------------------------

TEST_P(OutputPolicy, AMissingFolderIsMadeAndAFailedRunTakesItAwayAgain) {
    const Output& o = GetParam();
    if (o.fixedPlace) GTEST_SKIP() << o.name << " goes into its run folder";
    const fs::path at = w_.root / "made" / "not" / "yet" / (o.shape == Shape::file ? "out.file" : "out");
    const auto r = test::runRubicon(args(at));
    EXPECT_EQ(r.status, 0) << r.command << "\n" << r.err;
    EXPECT_TRUE(fs::exists(at));
    // A run that fails (its input is broken now) leaves no folder it made.
    fs::remove_all(w_.root / "made" / "not");
    const fs::path input = o.input ? o.input(w_) : fs::path();
    if (input.empty()) return;
    const std::string bytes = test::readBytes(input);
    test::writeBytes(input, "{broken: [");
    const auto failed = test::runRubicon(args(at));
    test::writeBytes(input, bytes);
    EXPECT_EQ(failed.status, 2) << failed.err;
    EXPECT_FALSE(fs::exists(w_.root / "made" / "not")) << "a failed run left the folders it made";
}

TEST_P(OutputPolicy, AFolderThatMayNotBeWrittenIsAnErrorAndNothingChanges) {
    const Output& o = GetParam();
    // As nobody, in a folder of root's that only root may write (root itself writes anywhere).
    fs::path folder = w_.root / "made" / "locked";
    fs::create_directories(folder);
    fs::path at = folder / (o.shape == Shape::file ? "out.file" : "out");
    if (o.fixedPlace) {
        folder = o.place(w_).parent_path();
        at = o.place(w_);
    }
    const auto before = test::snapshot(folder);
    ::chmod(folder.c_str(), 0555);
    test::RunningRubicon running(args(at), /*asNobody=*/true);
    const auto r = running.wait();
    ::chmod(folder.c_str(), 0755);
    EXPECT_EQ(r.status, 2) << r.command << "\n" << r.err;
    EXPECT_NE(r.err.find("Permission denied"), std::string::npos) << r.err;
    EXPECT_EQ(test::differences(before, test::snapshot(folder)), "");
}

// ---- stopped mid-run -----------------------------------------------------------------------------

TEST_P(OutputPolicy, ASignalMidRunLeavesTheEarlierOutputAsItWasAndNothingStaged) {
    const Output& o = GetParam();
    const fs::path at = target(w_.root / "made" / (o.shape == Shape::file ? "earlier.out" : "earlier"));
    // An earlier output, to be kept.
    const auto first = test::runRubicon(args(at));
    ASSERT_EQ(first.status, 0) << first.command << "\n" << first.err;
    const fs::path watched = o.shape == Shape::file ? at.parent_path() : at;
    const auto before = test::snapshot(watched);
    for (int signal : {SIGINT, SIGTERM}) {
        SCOPED_TRACE(signal == SIGINT ? "SIGINT" : "SIGTERM");
        const bool slow = static_cast<bool>(o.slow);
        test::RunningRubicon running(slow ? o.slow(w_, at) : args(at));
        std::this_thread::sleep_for(std::chrono::milliseconds(slow ? 1000 : 20));
        running.signal(signal);
        const auto r = running.wait();
        if (slow) {
            EXPECT_EQ(r.status, 128 + signal) << r.command << "\n" << r.err;
            EXPECT_NE(r.err.find("interrupted by"), std::string::npos) << r.err;
        }
        // Stopped: as it was; or, a fast command that had finished: the same run again.
        if (r.status == 128 + signal) {
            EXPECT_EQ(test::differences(before, test::snapshot(watched)), "");
        } else {
            EXPECT_EQ(r.status, 0) << r.err;
        }
        EXPECT_EQ(stagingLeft(w_.root), std::vector<std::string>{});
    }
}

// ---- two runs at once ------------------------------------------------------------------------------

TEST_P(OutputPolicy, TwoRunsIntoOneOutputLeaveOneWholeOutput) {
    const Output& o = GetParam();
    const fs::path alone = target(w_.root / "made" / (o.shape == Shape::file ? "alone.out" : "alone"));
    const auto reference = test::runRubicon(args(alone));
    ASSERT_EQ(reference.status, 0) << reference.err;
    const auto expected = o.shape == Shape::file ? std::map<std::string, std::string>{{"", test::readBytes(alone)}} : test::snapshot(alone);
    if (o.fixedPlace) fs::remove_all(alone);
    const fs::path at = target(w_.root / "made" / (o.shape == Shape::file ? "both.out" : "both"));
    test::RunningRubicon a(args(at)), b(args(at));
    const auto ra = a.wait(), rb = b.wait();
    EXPECT_EQ(ra.status, 0) << ra.err;
    EXPECT_EQ(rb.status, 0) << rb.err;
    // The same inputs give the same bytes, so whichever came last, the output is the whole of one run.
    const auto got = o.shape == Shape::file ? std::map<std::string, std::string>{{"", test::readBytes(at)}} : test::snapshot(at);
    EXPECT_EQ(test::differences(expected, got), "");
    if (o.fixedPlace) fs::remove_all(at);
}

INSTANTIATE_TEST_SUITE_P(EveryOutput, OutputPolicy, ::testing::ValuesIn(table()), caseName);

// Every command that writes has its outputs in the table: the commands the program lists are the
// table's and the read-only ones.
TEST(OutputSafety, EveryCommandIsInTheTable) {
    const auto help = test::runRubicon({"--help"});
    ASSERT_EQ(help.status, 0) << help.err;
    std::set<std::string> listed, covered(kReadOnlyCommands);
    for (const Output& o : table()) covered.insert(o.command);
    std::istringstream in(help.out);
    bool inCommands = false;
    for (std::string line; std::getline(in, line);) {
        if (line.starts_with("Subcommands:")) inCommands = true;
        else if (inCommands && line.size() > 2 && line[0] == ' ' && line[2] != ' ') listed.insert(line.substr(2, line.find(' ', 2) - 2));
    }
    ASSERT_FALSE(listed.empty()) << help.out;
    for (const std::string& command : listed) EXPECT_TRUE(covered.count(command)) << "'" << command << "' writes? it is in no row of the table";
}

}  // namespace
