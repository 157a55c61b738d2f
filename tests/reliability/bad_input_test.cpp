// The bad-input catalogue (docs/reliability.md, "Bad input"): every file under
// tests/data/bad-input/<format>/ that has a sidecar `<file>.expected` is one class of bad input
// for one format. The real `rubicon` is run on it the ways a user would (validate; simulate into
// a fresh folder and into the folder of an earlier good run; compare, once for all plans; export
// and render for replays); every run must exit 2 with the expected `file:line:column: message` as its
// first error, and must create or change no file.
//
// `<file>.expected` holds one `location: message fragment` a line (`#` starts a comment), where
// the location is `name:line:column`, or `name` alone for a fault of the whole file; the first
// line is the first error printed, the others must be printed too. Without `<file>` the case is
// a missing file; with `<file>.generate` instead, `<file>` is written at test time from it: its
// text, then filler lines to past the 64 MiB input limit (huge files are not committed).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "rubicon_process.hpp"
#include "run_folders.hpp"
#include "test_support.hpp"

using namespace rubicon;
namespace fs = std::filesystem;

namespace {

fs::path catalogue() { return test::sourceRoot() / "tests/data/bad-input"; }

struct Expected {
    std::string file;  // the name the message gives (its folder is not compared)
    int line = 0, column = 0;
    std::string fragment;
    std::string text;  // as written
};

struct Case {
    std::string format;  // plan, plan-json, robot, behaviour, replay
    std::string name;    // the file's name
    fs::path input;
    bool generated = false;
    std::vector<Expected> expected;
};

// How a case is named in test output (ctest lists it).
void PrintTo(const Case& c, std::ostream* os) { *os << c.format << "/" << c.name; }

std::vector<Expected> readExpected(const fs::path& file) {
    std::vector<Expected> all;
    std::istringstream in(test::readBytes(file));
    static const std::regex form(R"(^([^\s:]+)(?::(\d+):(\d+))?: (.+)$)");
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::smatch m;
        Expected e;
        e.text = line;
        if (std::regex_match(line, m, form)) {
            e.file = m[1];
            if (m[2].matched) e.line = std::stoi(m[2]), e.column = std::stoi(m[3]);
            e.fragment = m[4];
        }
        all.push_back(e);
    }
    return all;
}

std::vector<Case> allCases() {
    std::vector<Case> cases;
    for (const char* format : {"plan", "plan-json", "robot", "behaviour", "replay"}) {
        std::vector<fs::path> files;
        for (const auto& entry : fs::directory_iterator(catalogue() / format))
            if (entry.path().extension() == ".expected") files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        for (const fs::path& expected : files) {
            Case c;
            c.format = format;
            c.input = expected.parent_path() / expected.stem();
            c.name = c.input.filename().string();
            c.generated = fs::exists(c.input.string() + ".generate");
            c.expected = readExpected(expected);
            cases.push_back(std::move(c));
        }
    }
    return cases;
}

std::string escaped(const std::string& s) { return std::regex_replace(s, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)"); }

// The lines of `err` that are errors.
std::vector<std::string> errorLines(const std::string& err) {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);)
        if (line.find(": error: ") != std::string::npos) lines.push_back(line);
    return lines;
}

bool matches(const std::string& line, const Expected& e) {
    const std::string place = e.line ? fmt::format("{}:{}:{}", e.file, e.line, e.column) : e.file;
    return std::regex_search(line, std::regex("(^|/)" + escaped(place) + ": error: .*" + escaped(e.fragment)));
}

// The run was refused as bad input, with the expected messages.
void expectRefused(const test::ProcessResult& r, const Case& c) {
    SCOPED_TRACE(r.command);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    ASSERT_FALSE(c.expected.empty()) << "empty .expected";
    const std::vector<std::string> errors = errorLines(r.err);
    ASSERT_FALSE(errors.empty()) << "no error printed:\n" << r.err;
    EXPECT_TRUE(matches(errors.front(), c.expected.front()))
        << "expected first: " << c.expected.front().text << "\nprinted first: " << errors.front() << "\nall:\n"
        << r.err;
    for (std::size_t i = 1; i < c.expected.size(); ++i)
        EXPECT_TRUE(std::any_of(errors.begin(), errors.end(), [&](const std::string& l) { return matches(l, c.expected[i]); }))
            << "expected: " << c.expected[i].text << "\nprinted:\n"
            << r.err;
}

// The folders of earlier good runs: a simulation of the good plan, a compare CSV of it and its
// glTF export. Made once for each build of rubicon and kept (every case of every process uses it).
fs::path goodRun() {
    static const fs::path folder = [] {
        std::error_code ec;
        const auto stamp = fs::last_write_time(test::rubiconProgram(), ec).time_since_epoch().count();
        const fs::path f = fs::path(RUBICON_RELIABILITY_CACHE) / fmt::format("good-run-{}", stamp);
        if (fs::exists(f / "done")) return f;
        const fs::path staging = f.string() + fmt::format(".{}", ::getpid());
        fs::remove_all(staging);
        const auto sim = test::runRubicon({"simulate", (catalogue() / "plan/good.plan.yaml").string(), "-o", (staging / "run").string(), "-q"});
        EXPECT_EQ(sim.status, 0) << sim.err;
        const auto csv =
            test::runRubicon({"compare", (catalogue() / "plan/good.plan.yaml").string(), "--csv", (staging / "compare.csv").string(), "-q"});
        EXPECT_EQ(csv.status, 0) << csv.err;
        const auto glb = test::runRubicon({"export", (staging / "run").string(), "--gltf", (staging / "run.glb").string(), "-q"});
        EXPECT_EQ(glb.status, 0) << glb.err;
        test::writeBytes(staging / "done", "");
        fs::rename(staging, f, ec);  // another process may have made it first: then theirs is used
        if (ec) fs::remove_all(staging);
        return f;
    }();
    return folder;
}

// The good plan with every path made absolute, and one of its files replaced.
fs::path wrapperPlan(const fs::path& folder, const std::string& replace, const fs::path& with) {
    std::string text = test::readBytes(catalogue() / "plan/good.plan.yaml");
    const std::string root = test::sourceRoot().string() + "/";
    for (std::size_t at; (at = text.find("../../../../")) != std::string::npos;) text.replace(at, 12, root);
    const std::size_t at = text.find(root + replace);
    EXPECT_NE(at, std::string::npos) << replace;
    if (at != std::string::npos) text.replace(at, root.size() + replace.size(), with.string());
    const fs::path plan = folder / "wrapper.plan.yaml";
    test::writeBytes(plan, text);
    return plan;
}

class Catalogue : public ::testing::TestWithParam<Case> {};

TEST_P(Catalogue, IsRefusedWithItsLocationAndWritesNothing) {
    const Case& c = GetParam();
    const fs::path work = test::temporaryFolder();
    fs::path input = c.input;
    if (c.generated) {
        // The given text, then filler to past the 64 MiB limit.
        input = work / c.name;
        std::string bytes = test::readBytes(c.input.string() + ".generate");
        const std::string filler = c.format == "plan-json" ? std::string(79, ' ') + "\n" : "# " + std::string(77, '.') + "\n";
        bytes.reserve(65u << 20);
        while (bytes.size() < (65u << 20)) bytes += filler;
        test::writeBytes(input, bytes);
    }
    SCOPED_TRACE(input.string());
    const fs::path fresh = work / "fresh";
    // The output folder of an earlier good run, which a failed run must leave as it was.
    const fs::path existing = work / "existing";
    fs::copy(goodRun(), existing, fs::copy_options::recursive);
    fs::remove(existing / "done");
    const auto before = test::snapshot(existing);
    const auto workBefore = test::names(work);
    auto expectNothingWritten = [&](const std::string& what) {
        EXPECT_FALSE(fs::exists(fresh)) << what << " created its output folder";
        EXPECT_EQ(test::differences(before, test::snapshot(existing)), "") << what;
    };

    if (c.format == "plan" || c.format == "plan-json" || c.format == "robot" || c.format == "behaviour") {
        // The file itself (a missing plan too; a missing robot file's or script's case is the plan
        // that names it), then a plan that names it, simulated into a fresh folder and into the
        // folder of a good run.
        fs::path plan = input;
        if (c.format == "robot" && fs::exists(input)) expectRefused(test::runRubicon({"validate", input.string()}), c);
        else if (c.format == "behaviour" && fs::exists(input))
            expectRefused(test::runRubicon({"validate", "--robot", (test::sourceRoot() / "robots/tower-crane.robot.yaml").string(), input.string()}),
                          c);
        else if (c.format == "plan" || c.format == "plan-json") expectRefused(test::runRubicon({"validate", input.string()}), c);
        if (c.format == "robot") plan = wrapperPlan(work, "robots/tower-crane.robot.yaml", input);
        if (c.format == "behaviour") plan = wrapperPlan(work, "behaviours/tower-crane.paper.motion", input);
        expectRefused(test::runRubicon({"simulate", plan.string(), "-o", fresh.string()}), c);
        expectNothingWritten("simulate into a fresh folder");
        expectRefused(test::runRubicon({"simulate", plan.string(), "-o", (existing / "run").string()}), c);
        expectNothingWritten("simulate into the folder of a good run");
    } else {
        // A run folder with this replay in it, as if the run had written it (none for a missing one).
        const fs::path run = existing / "run";
        test::standInReplay(run, input);
        const auto withReplay = test::snapshot(existing);
        expectRefused(test::runRubicon({"export", run.string(), "--gltf", (run / "run.glb").string()}), c);
        EXPECT_EQ(test::differences(withReplay, test::snapshot(existing)), "") << "export into the run folder";
        expectRefused(test::runRubicon({"export", run.string(), "--gltf", (existing / "run.glb").string()}), c);
        EXPECT_EQ(test::differences(withReplay, test::snapshot(existing)), "") << "export over an earlier export";
        expectRefused(test::runRubicon({"render", run.string(), "--overview"}), c);
        EXPECT_EQ(test::differences(withReplay, test::snapshot(existing)), "") << "render --overview";
    }
    // Nothing else appeared beside the outputs either (staging files, partial outputs).
    auto workAfter = test::names(work);
    for (auto it = workAfter.begin(); it != workAfter.end();)
        it = it->starts_with("existing/") || *it == "wrapper.plan.yaml" ? workAfter.erase(it) : std::next(it);
    for (const std::string& name : workAfter) EXPECT_TRUE(workBefore.count(name)) << name << " appeared";
    if (c.generated) fs::remove(input);
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
    std::string name = info.param.format + "_" + info.param.name;
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(BadInput, Catalogue, ::testing::ValuesIn(allCases()), caseName);

// compare loads every plan before it simulates any: all the bad plans at once are refused, each
// with its own first error, and its CSV from an earlier run stays as it was.
TEST(BadInputCatalogue, CompareRefusesEveryBadPlanAndKeepsItsEarlierCsv) {
    const fs::path csv = test::temporaryFolder() / "compare.csv";
    fs::copy_file(goodRun() / "compare.csv", csv);
    const std::string before = test::readBytes(csv);
    std::vector<std::string> args{"compare", (catalogue() / "plan/good.plan.yaml").string()};
    std::vector<const Case*> plans;
    const std::vector<Case> cases = allCases();
    for (const Case& c : cases)
        if ((c.format == "plan" || c.format == "plan-json") && fs::exists(c.input) && !c.generated) {
            args.push_back(c.input.string());
            plans.push_back(&c);
        }
    args.insert(args.end(), {"--csv", csv.string()});
    const auto r = test::runRubicon(args);
    EXPECT_EQ(r.status, 2);
    const std::vector<std::string> errors = errorLines(r.err);
    for (const Case* c : plans)
        EXPECT_TRUE(std::any_of(errors.begin(), errors.end(), [&](const std::string& l) { return matches(l, c->expected.front()); }))
            << c->expected.front().text;
    EXPECT_EQ(test::readBytes(csv), before);
    EXPECT_EQ(test::names(csv.parent_path()), std::set<std::string>{"compare.csv"});
}

// Every format's good file, which each bad one is one change away from, is accepted.
TEST(BadInputCatalogue, TheGoodFileOfEachFormatIsAccepted) {
    const fs::path robot = test::sourceRoot() / "robots/tower-crane.robot.yaml";
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"validate", (catalogue() / "plan/good.plan.yaml").string()},
          std::vector<std::string>{"validate", (catalogue() / "plan-json/good.plan.json").string()},
          std::vector<std::string>{"validate", (catalogue() / "robot/good.robot.yaml").string()},
          std::vector<std::string>{"validate", "--robot", robot.string(), (catalogue() / "behaviour/good.motion").string()}}) {
        const auto r = test::runRubicon(args);
        EXPECT_EQ(r.status, 0) << r.command << "\n" << r.err;
    }
    const fs::path run = test::temporaryFolder() / "run";
    fs::copy(goodRun() / "run", run, fs::copy_options::recursive);
    test::standInReplay(run, catalogue() / "replay/good.rbr");
    const auto r = test::runRubicon({"export", run.string(), "--gltf", (run / "good.glb").string()});
    EXPECT_EQ(r.status, 0) << r.err;
}

// Each format has a case of each class that applies to it.
TEST(BadInputCatalogue, CoversEveryClassForEveryFormat) {
    const std::vector<std::string> classes{"syntax",  "unknown", "unit",      "range", "nan",  "infinity",
                                           "missing", "cycle",   "duplicate", "empty", "huge", "binary"};
    // What does not apply: scripts have no ids or cycles; a replay has no units, ids or cycles.
    const std::map<std::string, std::vector<std::string>> notApplicable{{"behaviour", {"cycle"}}, {"replay", {"unit", "cycle", "duplicate"}}};
    std::map<std::string, std::set<std::string>> found;
    for (const Case& c : allCases())
        for (const std::string& k : classes)
            if (c.name.starts_with(k)) found[c.format].insert(k);
    for (const char* format : {"plan", "plan-json", "robot", "behaviour", "replay"})
        for (const std::string& k : classes) {
            const auto& na = notApplicable.count(format) ? notApplicable.at(format) : std::vector<std::string>{};
            if (std::find(na.begin(), na.end(), k) != na.end()) continue;
            EXPECT_TRUE(found[format].count(k)) << format << " has no '" << k << "' case";
        }
}

}  // namespace
