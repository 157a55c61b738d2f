// Determinism (docs/reliability.md): the same plan simulated twice by the real `rubicon` gives
// byte-identical report.json, timeline.csv, summary.txt and replay.rbr, also when two runs go at
// once, and `compare -j2` (plans simulated in parallel threads) gives what `simulate` gave for
// each plan alone. scenes_tests and cli_tests check the same for small plans in one process;
// these run the demonstration building and each of its variants.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <future>
#include <sstream>
#include <string>
#include <vector>

#include "rubicon_process.hpp"
#include "test_support.hpp"

using namespace rubicon;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kOutputs{"report.json", "timeline.csv", "summary.txt", "replay.rbr"};

// Two simulations of `plan` at the same time, into two folders; both must succeed.
void simulateTwiceAtOnce(const fs::path& plan, const fs::path& a, const fs::path& b) {
    auto run = [&](const fs::path& out) { return test::runRubicon({"simulate", plan.string(), "-o", out.string(), "-q"}); };
    auto second = std::async(std::launch::async, run, b);
    const auto first = run(a);
    const auto other = second.get();
    EXPECT_EQ(first.status, 0) << first.err;
    EXPECT_EQ(other.status, 0) << other.err;
}

void expectSameBytes(const fs::path& a, const fs::path& b) {
    for (const std::string& name : kOutputs) {
        const std::string x = test::readBytes(a / name), y = test::readBytes(b / name);
        EXPECT_FALSE(x.empty()) << name;
        EXPECT_TRUE(x == y) << name << " differs: " << x.size() << " and " << y.size() << " bytes";
    }
}

// The row compare's CSV has for a plan, made from that plan's report.json.
std::string csvRowOf(const fs::path& report, const fs::path& plan) {
    const nlohmann::json r = nlohmann::json::parse(test::readBytes(report));
    const auto& t = r["totals"];
    const double makespan = t["makespan_s"].get<double>(), cost = t["cost"].get<double>();
    return fmt::format("{},{},{:.3f},{:.4f},{:.2f},{},{},{}", r["plan"].get<std::string>(), plan.string(), makespan, makespan / 3600.0, cost,
                       r["currency"].get<std::string>(), t["tasks"].get<int>(), t["rejected"].get<int>());
}

TEST(Determinism, TheDemoBuildingSimulatedTwiceAtOnceGivesTheSameBytes) {
    const fs::path work = test::temporaryFolder();
    const fs::path plan = test::sourceRoot() / "scenes/demo-building/building.plan.yaml";
    simulateTwiceAtOnce(plan, work / "a", work / "b");
    expectSameBytes(work / "a", work / "b");
}

// Every variant of the building (docs/demo-building.md), generated two stories of four units
// high so that each runs in a fraction of a second: simulated twice at once, then all of them
// with compare -j2, whose rows must be those of the reports. (The two cranes' variant is the one
// most exposed to an order that is not fixed: they interleave their steps and wait for each other.)
TEST(Determinism, EveryVariantTwiceAndUnderCompareInParallel) {
    const fs::path work = test::temporaryFolder();
    struct Variant {
        const char* name;
        std::vector<std::string> options;
    };
    const std::vector<Variant> variants{
        {"one-crane", {}},
        {"two-cranes", {"--cranes", "2"}},
        {"two-cranes-two-crews", {"--cranes", "2", "--crew-per-crane"}},
        {"crew-of-6", {"--crew", "6"}},
        {"along-the-building", {"--order", "along-the-building"}},
    };
    std::vector<std::string> compare{"compare"};
    std::vector<fs::path> plans;
    for (const Variant& v : variants) {
        SCOPED_TRACE(v.name);
        const fs::path plan = work / fmt::format("{}.plan.yaml", v.name);
        std::vector<std::string> args{"generate-building", "-o", plan.string(), "--stories", "2", "--units", "4", "--name", v.name, "-q"};
        args.insert(args.end(), v.options.begin(), v.options.end());
        const auto generated = test::runRubicon(args);
        ASSERT_EQ(generated.status, 0) << generated.err;
        simulateTwiceAtOnce(plan, work / v.name / "a", work / v.name / "b");
        expectSameBytes(work / v.name / "a", work / v.name / "b");
        compare.push_back(plan.string());
        plans.push_back(plan);
    }
    compare.insert(compare.end(), {"-j2", "--csv", (work / "compare.csv").string(), "-q"});
    const auto r = test::runRubicon(compare);
    EXPECT_EQ(r.status, 0) << r.err;
    std::istringstream csv(test::readBytes(work / "compare.csv"));
    std::string line;
    std::getline(csv, line);  // the heading
    for (std::size_t i = 0; i < plans.size(); ++i) {
        ASSERT_TRUE(std::getline(csv, line));
        EXPECT_EQ(line, csvRowOf(work / variants[i].name / "a/report.json", plans[i]));
    }
}

}  // namespace
