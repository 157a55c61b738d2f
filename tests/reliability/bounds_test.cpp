// Bounds on everything a file or an argument can make large (docs/reliability.md, "Bounds"):
// each at its number, accepted, and one past it, refused with its located error; text from inputs
// made safe where it lands (terminals, summary.txt, CSV); streams that cannot be written.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include "rubicon/engine/shapes.hpp"
#include "rubicon/io/input_file.hpp"
#include "rubicon/robots/mesh_import.hpp"
#include "rubicon/robots/robot_file.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "rubicon_process.hpp"
#include "test_support.hpp"

using namespace rubicon;
namespace fs = std::filesystem;

namespace {

#if defined(__SANITIZE_ADDRESS__)
// The bounds of sizes are the same in an instrumented build, but reading a 64 MiB plan or a
// million-vertex mesh there takes minutes: the first run of the suite checks them, and the
// instrumented one gives inputs past the bounds of what is printed a fifth as big.
#define SKIP_WHEN_INSTRUMENTED() GTEST_SKIP() << "sizes at their bounds are checked by the uninstrumented run"
constexpr int kInputShrink = 5;
#else
#define SKIP_WHEN_INSTRUMENTED() (void)0
constexpr int kInputShrink = 1;
#endif

std::string firstError(const test::ProcessResult& r) {
    const std::size_t at = r.err.find(": error: ");
    if (at == std::string::npos) return r.err;
    const std::size_t start = r.err.rfind('\n', at);
    return r.err.substr(start == std::string::npos ? 0 : start + 1, r.err.find('\n', at) - (start == std::string::npos ? 0 : start + 1));
}

// A plan of one crew task of `duration`, its crew at `hourlyCost` a person.
std::string crewPlan(const std::string& duration, const std::string& hourlyCost = "1000", const std::string& name = "crew-only") {
    return fmt::format(
        "plan: {}\nsite: {{}}\ncomponents: {{}}\nagents:\n  crew: {{crew: 2, hourly_cost: {}}}\ntasks:\n  - {{id: G-1, crew: crew, "
        "duration: {}}}\n",
        name, hourlyCost, duration);
}

test::ProcessResult validate(const fs::path& file) { return test::runRubicon({"validate", file.string()}); }

// ---- inputs of any kind, to their size ------------------------------------------------------------

TEST(Bounds, ATextInputOf64MiBIsReadAndOneByteMoreIsNot) {
    SKIP_WHEN_INSTRUMENTED();
    const fs::path work = test::temporaryFolder();
    std::string plan = test::goodPlan();
    const std::string filler = "# " + std::string(77, '.') + "\n";
    plan.reserve(io::kMaxTextInputBytes + 1);
    while (plan.size() + filler.size() <= io::kMaxTextInputBytes) plan += filler;
    plan += std::string(io::kMaxTextInputBytes - plan.size() - 1, '#') + "\n";
    ASSERT_EQ(plan.size(), io::kMaxTextInputBytes);
    test::writeBytes(work / "at.plan.yaml", plan);
    const auto at = validate(work / "at.plan.yaml");
    EXPECT_EQ(at.status, 0) << at.err.substr(0, 2000);
    test::writeBytes(work / "past.plan.yaml", plan + "\n");
    const auto past = validate(work / "past.plan.yaml");
    EXPECT_EQ(past.status, 2);
    EXPECT_NE(firstError(past).find("past.plan.yaml: error: file is 64 MiB; rubicon reads input files of at most 64 MiB"), std::string::npos)
        << past.err;
    fs::remove(work / "at.plan.yaml");
    fs::remove(work / "past.plan.yaml");
}

TEST(Bounds, ADeviceOrAFifoIsReadToTheSameLimitAndNeverWaitedOnForever) {
    // /dev/zero never ends: read to the limit, refused.
    const auto zero = test::runRubicon({"check", "/dev/zero"});
    EXPECT_EQ(zero.status, 2) << zero.err;
    EXPECT_NE(zero.err.find("/dev/zero: error: more than 64 MiB came from it; rubicon reads inputs of at most 64 MiB"), std::string::npos)
        << zero.err;
    EXPECT_LT(zero.cpuSeconds, 30.0) << "wall " << zero.seconds << " s";
    // A FIFO nothing writes to: given up on.
    const fs::path fifo = test::temporaryFolder() / "plan.fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    const auto lonely = test::runRubicon({"validate", fifo.string()}, std::chrono::seconds(60));
    EXPECT_EQ(lonely.status, 2) << lonely.err;
    EXPECT_NE(lonely.err.find("nothing came from it for 5 s"), std::string::npos) << lonely.err;
    // A FIFO fed a plan is read as one; fed more than the limit, refused (the pipe's way past it).
    std::thread writer([&] { test::writeBytes(fifo, test::goodPlan()); });
    const auto fed = test::runRubicon({"validate", fifo.string()});
    writer.join();
    EXPECT_EQ(fed.status, 0) << fed.err;
    std::signal(SIGPIPE, SIG_IGN);  // the writer finds the FIFO closed once rubicon has had enough
    std::thread flood([&] {
        std::ofstream out(fifo, std::ios::binary);
        const std::string block(1 << 20, '#');
        for (int i = 0; i < 70 && out; ++i) out << block;
    });
    const auto flooded = test::runRubicon({"validate", fifo.string()});
    flood.join();
    EXPECT_EQ(flooded.status, 2);
    EXPECT_NE(flooded.err.find("more than 64 MiB came from it"), std::string::npos) << flooded.err;
}

// ---- times and costs ----------------------------------------------------------------------------

TEST(Bounds, ADurationOf365DaysIsTakenAndOneSecondMoreIsLocated) {
    const fs::path work = test::temporaryFolder();
    test::writeBytes(work / "at.plan.yaml", crewPlan("365 d"));
    const auto at = test::runRubicon({"simulate", (work / "at.plan.yaml").string(), "-o", (work / "run").string(), "--json"});
    EXPECT_EQ(at.status, 0) << at.err;
    EXPECT_NE(at.out.find("\"makespan_s\": 31536000.0"), std::string::npos) << at.out;
    for (const std::string& past : {std::string("31536001 s"), std::string("1e30 s")}) {
        test::writeBytes(work / "past.plan.yaml", crewPlan(past));
        const auto r = validate(work / "past.plan.yaml");
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(firstError(r).find("past.plan.yaml:7:37: error: 'duration' is"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("rubicon takes durations of at most 365 days (31536000 s)"), std::string::npos) << r.err;
    }
    // Beyond what a double holds once it is seconds: out of range, at the same place.
    test::writeBytes(work / "past.plan.yaml", crewPlan("1e308 h"));
    const auto huge = validate(work / "past.plan.yaml");
    EXPECT_EQ(huge.status, 2);
    EXPECT_NE(firstError(huge).find("past.plan.yaml:7:37: error: 'duration' must be a time; '1e308 h' is out of range"), std::string::npos)
        << huge.err;
    // The wait limit too.
    std::string plan = crewPlan("1 h");
    plan.insert(plan.find("site:"), "wait_limit: 365 d\n");
    test::writeBytes(work / "wait.plan.yaml", plan);
    EXPECT_EQ(validate(work / "wait.plan.yaml").status, 0);
    plan.replace(plan.find("365 d"), 5, "366 d");
    test::writeBytes(work / "wait.plan.yaml", plan);
    const auto wait = validate(work / "wait.plan.yaml");
    EXPECT_EQ(wait.status, 2);
    EXPECT_NE(firstError(wait).find("wait.plan.yaml:2:13: error: 'wait_limit' is 31622400 s"), std::string::npos) << wait.err;
}

TEST(Bounds, AnHourlyCostOfABillionIsTakenAndMoreIsLocated) {
    const fs::path work = test::temporaryFolder();
    test::writeBytes(work / "at.plan.yaml", crewPlan("365 d", "1e9"));
    const auto at = test::runRubicon({"simulate", (work / "at.plan.yaml").string(), "-o", (work / "run").string(), "--json"});
    EXPECT_EQ(at.status, 0) << at.err;
    // Two people a year at a billion an hour: a number, not null.
    EXPECT_NE(at.out.find("\"cost\": 17520000000000.0"), std::string::npos) << at.out.substr(0, 1500);
    for (const char* past : {"1000000001", "1e308"}) {
        test::writeBytes(work / "past.plan.yaml", crewPlan("1 h", past));
        const auto r = validate(work / "past.plan.yaml");
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(firstError(r).find("past.plan.yaml:5:32: error: an hourly cost is"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("at most 1000000000"), std::string::npos) << r.err;
    }
}

TEST(Bounds, AMotionStepOfAnHourIsTakenAndMoreIsLocated) {
    const fs::path work = test::temporaryFolder();
    const std::string crane = test::readBytes(test::sourceRoot() / "robots/tower-crane.robot.yaml");
    ASSERT_NE(crane.find("time_step:"), std::string::npos);
    auto withStep = [&](const std::string& step) {
        std::string text = crane;
        const std::size_t at = text.find("time_step:");
        text.replace(at, text.find('\n', at) - at, "time_step: " + step);
        return text;
    };
    test::writeBytes(work / "at.robot.yaml", withStep("3600 s"));
    EXPECT_EQ(validate(work / "at.robot.yaml").status, 0);
    test::writeBytes(work / "past.robot.yaml", withStep("3601 s"));
    const auto r = validate(work / "past.robot.yaml");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("'time_step' is 3601 s; rubicon takes time steps of at most 3600 s"), std::string::npos) << r.err;
}

// ---- pieces and meshes ------------------------------------------------------------------------------

// A plan of `components` components of `boxes` boxes each (one list of boxes, aliased), and one
// more of one box if `extra`.
std::string piecesPlan(int components, int boxes, bool extra = false) {
    std::string out = "plan: pieces\nsite:\n  ground: {size: [100, 100]}\ncomponents:\n  C-0:\n    kind: block\n    boxes: &many\n";
    for (int i = 0; i < boxes; ++i) out += fmt::format("      - {{box: [0.1, 0.1, 0.1], pose: \"translate({}, 0, 0)\"}}\n", i * 0.2);
    out += "    mass: 1 t\n    delivery: \"translate(0, 0, 1)\"\n    placement: \"translate(0, 0, 1)\"\n";
    for (int c = 1; c < components; ++c)
        out +=
            fmt::format("  C-{}: {{kind: block, boxes: *many, mass: 1 t, delivery: \"translate(0, 0, 1)\", placement: \"translate(0, 0, 1)\"}}\n", c);
    if (extra) out += "  C-extra: {kind: block, box: [1, 1, 1], mass: 1 t, delivery: \"translate(0, 0, 1)\", placement: \"translate(0, 0, 1)\"}\n";
    out += fmt::format("agents:\n  crane: {{robot: {}, behaviour: {}}}\ntasks:\n", (test::sourceRoot() / "robots/tower-crane.robot.yaml").string(),
                       (test::sourceRoot() / "behaviours/tower-crane.paper.motion").string());
    for (int c = 0; c < components; ++c) out += fmt::format("  - {{id: T-{}, component: C-{}, robot: crane}}\n", c, c);
    if (extra) out += "  - {id: T-extra, component: C-extra, robot: crane}\n";
    return out;
}

TEST(Bounds, AComponentOfAThousandPiecesIsTakenAndOneMoreIsLocated) {
    const fs::path work = test::temporaryFolder();
    test::writeBytes(work / "at.plan.yaml", piecesPlan(2, static_cast<int>(engine::kMaxPiecesPerBody)));
    const auto at = validate(work / "at.plan.yaml");
    EXPECT_EQ(at.status, 0) << at.err.substr(0, 2000);
    test::writeBytes(work / "past.plan.yaml", piecesPlan(2, static_cast<int>(engine::kMaxPiecesPerBody) + 1));
    const auto past = validate(work / "past.plan.yaml");
    EXPECT_EQ(past.status, 2);
    EXPECT_NE(firstError(past).find("past.plan.yaml:7:12: error: component 'C-0' has 1001 boxes; rubicon takes at most 1000 pieces for one body"),
              std::string::npos)
        << past.err.substr(0, 3000);
}

TEST(Bounds, APlanOfAMillionPiecesIsTakenAndOneMoreIsLocated) {
    SKIP_WHEN_INSTRUMENTED();
    // A file of 220 KB: a thousand components of one aliased list of a thousand boxes.
    const fs::path work = test::temporaryFolder();
    test::writeBytes(work / "at.plan.yaml", piecesPlan(1000, 1000));
    const auto at = validate(work / "at.plan.yaml");
    EXPECT_EQ(at.status, 0) << at.err.substr(0, 2000);
    test::writeBytes(work / "past.plan.yaml", piecesPlan(1000, 1000, true));
    const auto past = validate(work / "past.plan.yaml");
    EXPECT_EQ(past.status, 2);
    EXPECT_NE(firstError(past).find("error: with component 'C-extra' the plan has more than 1000000 convex pieces in all"), std::string::npos)
        << past.err.substr(0, 3000);
}

// A cone of `vertices` vertices: its apex and the rest on the circle of its base, one connected
// convex mesh (one piece).
void writeCone(const fs::path& file, std::size_t vertices) {
    std::ofstream out(file);
    out << "v 0 0 1\n";
    const std::size_t rim = vertices - 1;
    for (std::size_t i = 0; i < rim; ++i) {
        const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(rim);
        out << fmt::format("v {:.9f} {:.9f} 0\n", std::cos(a), std::sin(a));
    }
    for (std::size_t i = 0; i < rim; ++i) out << fmt::format("f 1 {} {}\n", i + 2, (i + 1) % rim + 2);
    for (std::size_t i = 1; i + 1 < rim; ++i) out << fmt::format("f 2 {} {}\n", i + 3, i + 2);
}

TEST(Bounds, AMeshOfAMillionVerticesIsTakenAndOneMoreIsLocated) {
    SKIP_WHEN_INSTRUMENTED();
    const fs::path work = test::temporaryFolder();
    auto planWith = [&](const fs::path& mesh) {
        std::string plan = test::goodPlan();
        plan.replace(plan.find("box: [5, 0.18, 2.7]"), 19, fmt::format("mesh: {{file: {}}}", mesh.string()));
        plan.replace(plan.find("density: 2400 kg/m3"), 19, "mass: 2 t");
        return plan;
    };
    writeCone(work / "at.obj", robots::kMaxMeshVertices);
    test::writeBytes(work / "at.plan.yaml", planWith(work / "at.obj"));
    const auto at = validate(work / "at.plan.yaml");
    EXPECT_EQ(at.status, 0) << at.err.substr(0, 2000);
    fs::remove(work / "at.obj");
    writeCone(work / "past.obj", robots::kMaxMeshVertices + 1);
    test::writeBytes(work / "past.plan.yaml", planWith(work / "past.obj"));
    const auto past = validate(work / "past.plan.yaml");
    EXPECT_EQ(past.status, 2);
    EXPECT_NE(past.err.find("has 1000001 vertices; rubicon takes meshes of at most 1000000"), std::string::npos) << past.err.substr(0, 2000);
    fs::remove(work / "past.obj");
}

TEST(Bounds, AMeshVertexFartherThan10KmIsLocated) {
    const fs::path work = test::temporaryFolder();
    test::writeBytes(work / "far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 20000\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n");
    std::string plan = test::goodPlan();
    plan.replace(plan.find("box: [5, 0.18, 2.7]"), 19, fmt::format("mesh: {{file: {}}}", (work / "far.obj").string()));
    test::writeBytes(work / "far.plan.yaml", plan);
    const auto r = validate(work / "far.plan.yaml");
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("has a vertex 20000 m from its origin; rubicon takes lengths of at most 10 km"), std::string::npos) << r.err;
}

// ---- video frames --------------------------------------------------------------------------------

TEST(Bounds, AVideoOfMoreThanAMillionFramesIsRefusedBeforeAnyIsDrawn) {
    const fs::path work = test::temporaryFolder();
    const auto sim =
        test::runRubicon({"simulate", (test::sourceRoot() / "scenes/paper-panel/panel.plan.yaml").string(), "-o", (work / "run").string(), "-q"});
    ASSERT_EQ(sim.status, 0) << sim.err;
    const auto before = test::snapshot(work);
    const auto r = test::runRubicon({"render", (work / "run").string(), "--video", (work / "new" / "far.mp4").string(), "--speed", "1e-6"});
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("this video would have 36369540001 frames"), std::string::npos) << r.err;
    EXPECT_LT(r.cpuSeconds, 10.0) << "wall " << r.seconds << " s";
    EXPECT_EQ(test::differences(before, test::snapshot(work)), "") << "a refused video made its folder or file";
    // An unknown task found after the video's folder was made: it goes again.
    const auto task = test::runRubicon({"render", (work / "run").string(), "--video", (work / "new" / "x.mp4").string(), "--from-task", "T-none"});
    EXPECT_EQ(task.status, 2);
    EXPECT_EQ(test::differences(before, test::snapshot(work)), "");
}

// ---- what a message shows of its input ---------------------------------------------------------

TEST(Bounds, AnErrorOnALongLineQuotesAWindowOfIt) {
    const fs::path work = test::temporaryFolder();
    // A 20 MB line where a number belongs: the message quotes what it found, cut; the line is
    // quoted around its place only.
    std::string plan = test::goodPlan();
    plan.replace(plan.find("hourly_cost: 25000"), 18, "hourly_cost: " + std::string((20 << 20) / kInputShrink, 'x'));
    test::writeBytes(work / "long.plan.yaml", plan);
    const auto r = validate(work / "long.plan.yaml");
    EXPECT_EQ(r.status, 2);
    EXPECT_LT(r.err.size(), 16u * 1024u) << "a 20 MB line printed " << r.err.size() << " bytes";
    EXPECT_NE(r.err.find("long.plan.yaml:22:18: error: an hourly cost must be a number, like '2' or '0.5'; found 'xxxx"), std::string::npos)
        << r.err.substr(0, 600);
    EXPECT_NE(r.err.find("more characters)"), std::string::npos) << r.err.substr(0, 3000);
    EXPECT_NE(r.err.find("   22 |     hourly_cost: xxx"), std::string::npos) << r.err.substr(0, 3000);
    // A syntax error at the end of a 20 MB line: the window is where the error is.
    plan = test::goodPlan() + "oops: " + std::string((20 << 20) / kInputShrink, 'y') + ": 1\n";
    test::writeBytes(work / "syntax.plan.yaml", plan);
    const auto syntax = validate(work / "syntax.plan.yaml");
    EXPECT_EQ(syntax.status, 2);
    EXPECT_LT(syntax.err.size(), 16u * 1024u);
    EXPECT_NE(syntax.err.find("error: YAML syntax"), std::string::npos) << syntax.err.substr(0, 600);
    EXPECT_NE(syntax.err.find("| ...yyy"), std::string::npos) << syntax.err.substr(0, 3000);
}

TEST(Bounds, OfAHundredThousandErrorsTheFirstFiftyArePrintedAndTheRestCounted) {
    const fs::path work = test::temporaryFolder();
    std::string plan = test::goodPlan();
    std::string tasks;
    const int errors = 100000 / kInputShrink;
    for (int i = 0; i < errors; ++i) tasks += fmt::format("  - {{id: X-{}, component: nothing, robot: crane}}\n", i);
    plan += tasks;
    test::writeBytes(work / "many.plan.yaml", plan);
    const auto r = validate(work / "many.plan.yaml");
    EXPECT_EQ(r.status, 2);
    std::size_t printed = 0;
    for (std::size_t at = 0; (at = r.err.find(": error: ", at)) != std::string::npos; ++at) ++printed;
    EXPECT_EQ(printed, 50u);
    EXPECT_NE(r.err.find(fmt::format("many.plan.yaml: ... and {} more errors not shown (the first 50 are)", errors - 50)), std::string::npos)
        << r.err.substr(r.err.size() > 400 ? r.err.size() - 400 : 0);
    EXPECT_LT(r.err.size(), 64u * 1024u);
}

// ---- text that leaves rubicon ------------------------------------------------------------------

TEST(Bounds, ControlCharactersOfAPlanReachNoTerminalAndNoSummary) {
    const fs::path work = test::temporaryFolder();
    // A name that would clear the screen, and a line break that forges a line of the summary.
    test::writeBytes(work / "evil.plan.yaml", crewPlan("1 h", "1000", "\"\\e[2J\\e]0;owned\\a\\nrejected: 0 of 0 tasks\\u202e\""));
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"simulate", (work / "evil.plan.yaml").string(), "-o", (work / "run").string()},
          std::vector<std::string>{"check", (work / "evil.plan.yaml").string()},
          std::vector<std::string>{"validate", (work / "evil.plan.yaml").string()},
          std::vector<std::string>{"compare", (work / "evil.plan.yaml").string()}}) {
        const auto r = test::runRubicon(args);
        SCOPED_TRACE(r.command);
        EXPECT_EQ(r.status, 0) << r.err;
        for (const std::string* text : {&r.out, &r.err}) {
            EXPECT_EQ(text->find('\x1b'), std::string::npos) << *text;
            EXPECT_EQ(text->find('\a'), std::string::npos);
            EXPECT_EQ(text->find("\xe2\x80\xae"), std::string::npos);  // U+202E, right-to-left override
            EXPECT_EQ(text->find("\nrejected: 0 of 0 tasks"), std::string::npos) << *text;
        }
        EXPECT_NE((r.out + r.err).find("\\x1b[2J"), std::string::npos) << r.out;
    }
    const std::string summary = test::readBytes(work / "run" / "summary.txt");
    EXPECT_EQ(summary.find('\x1b'), std::string::npos);
    EXPECT_NE(summary.find("plan: \\x1b[2J\\x1b]0;owned\\x07\\nrejected: 0 of 0 tasks\\u202e (0 robot tasks"), std::string::npos) << summary;
}

TEST(Bounds, EveryCsvFieldIsQuotedWhereNeededAndNoFieldIsAFormula) {
    const fs::path work = test::temporaryFolder();
    std::string plan = crewPlan("1 h", "1000", "\"=HYPERLINK(\\\"http://example.com\\\", \\\"click\\\")\"");
    plan.insert(plan.find("site:"), "currency: \"JPY,forged\\n=1+1,row\"\n");
    test::writeBytes(work / "csv.plan.yaml", plan);
    const auto r = test::runRubicon({"compare", (work / "csv.plan.yaml").string(), "--csv", (work / "table.csv").string(), "-q"});
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string csv = test::readBytes(work / "table.csv");
    // Records, read as a spreadsheet reads them: a line break inside quotes does not end one.
    std::vector<std::vector<std::string>> records(1);
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < csv.size(); ++i) {
        const char c = csv[i];
        if (quoted) {
            if (c == '"' && i + 1 < csv.size() && csv[i + 1] == '"') field += '"', ++i;
            else if (c == '"') quoted = false;
            else field += c;
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            records.back().push_back(field), field.clear();
        } else if (c == '\n') {
            records.back().push_back(field), field.clear();
            records.emplace_back();
        } else {
            field += c;
        }
    }
    records.pop_back();  // after the last line break
    ASSERT_EQ(records.size(), 2u) << csv;
    ASSERT_EQ(records[1].size(), records[0].size()) << csv;
    EXPECT_EQ(records[1][0], "'=HYPERLINK(\"http://example.com\", \"click\")");
    EXPECT_EQ(records[1][5], "JPY,forged\n=1+1,row");
    for (const std::string& f : records[1]) EXPECT_TRUE(f.empty() || std::string_view("=+-@\t\r").find(f[0]) == std::string_view::npos) << f;
    // The timeline's fields too.
    const auto sim = test::runRubicon({"simulate", (work / "csv.plan.yaml").string(), "-o", (work / "run").string(), "-q"});
    ASSERT_EQ(sim.status, 0) << sim.err;
    EXPECT_NE(test::readBytes(work / "run" / "timeline.csv").find("\nG-1,crew,work,"), std::string::npos);
}

// ---- streams that cannot be written ----------------------------------------------------------

TEST(Bounds, AStreamThatCannotBeWrittenGivesStatusTwoAndNoCrash) {
    const fs::path work = test::temporaryFolder();
    test::writeBytes(work / "bad.plan.yaml", "plan: x\n");
    test::writeBytes(work / "good.plan.yaml", test::goodPlan());
    auto run = [&](std::vector<std::string> args, const fs::path& out, const fs::path& err) {
        test::RunningRubicon running(args, false, {out, err});
        return running.wait();
    };
    // Errors that cannot be printed still give their status.
    EXPECT_EQ(run({"validate", (work / "bad.plan.yaml").string()}, "", "/dev/full").status, 2);
    EXPECT_EQ(run({"simulate", (work / "bad.plan.yaml").string(), "-o", (work / "x").string()}, "", "/dev/full").status, 2);
    // A result that cannot be printed is a failure, and then nothing is written.
    const auto check = run({"check", (work / "good.plan.yaml").string()}, "/dev/full", "");
    EXPECT_EQ(check.status, 2);
    EXPECT_NE(check.err.find("cannot write to standard output"), std::string::npos) << check.err;
    const auto sim = run({"simulate", (work / "good.plan.yaml").string(), "-o", (work / "run").string()}, "/dev/full", "");
    EXPECT_EQ(sim.status, 2) << sim.err;
    EXPECT_FALSE(fs::exists(work / "run"));
    const auto help = run({"--help"}, "/dev/full", "/dev/full");
    EXPECT_TRUE(help.status == 0 || help.status == 2) << help.status;  // never an abort
    const auto both = run({"validate", (work / "good.plan.yaml").string()}, "/dev/full", "/dev/full");
    EXPECT_EQ(both.status, 2);
}

}  // namespace
