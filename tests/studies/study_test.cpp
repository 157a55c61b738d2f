// The study library (docs/studies.md): the grid and its seeded sample, axis paths applied to the
// base plan's YAML ('*' and ids), the figures collected from a run, and the results folder's
// refusal of another study.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <set>

#include "rubicon/io/output.hpp"
#include "rubicon/scenes/simulation.hpp"
#include "rubicon/studies/figures.hpp"
#include "rubicon/studies/study_file.hpp"
#include "rubicon/studies/study_folder.hpp"
#include "rubicon/studies/study_table.hpp"
#include "rubicon/studies/variants.hpp"
#include "test_support.hpp"

using namespace rubicon;
using namespace rubicon::studies;
namespace fs = std::filesystem;

namespace {

fs::path panelPlan() { return test::sourceRoot() / "scenes/paper-panel/panel.plan.yaml"; }

Study studyOf(const std::string& axesAndMore, const std::string& name = "s.study.yaml") {
    return loadStudy(test::writeFile(name, fmt::format("study: s\nbase: {}\n{}", panelPlan().string(), axesAndMore)));
}

std::string errorsOf(const std::string& axesAndMore) {
    try {
        const Study study = studyOf(axesAndMore);
        VariantMaker maker(study);
        for (const Variant& v : studyVariants(study)) (void)maker.load(v);
    } catch (const InputError& e) {
        return e.diagnostics().formatAll();
    }
    return "";
}

}  // namespace

TEST(StudyGrid, FirstAxisSlowestAndEveryVariantOnce) {
    const Study study = studyOf("axes:\n  - {path: agents.crew.crew, values: [2, 3, 4]}\n  - {path: wait_limit, values: [1 min, 2 min]}\n");
    EXPECT_EQ(gridSize(study), 6u);
    const std::vector<Variant> variants = studyVariants(study);
    ASSERT_EQ(variants.size(), 6u);
    EXPECT_EQ(variants[1].choice, (std::vector<std::size_t>{0, 1}));
    EXPECT_EQ(variants[2].choice, (std::vector<std::size_t>{1, 0}));
    EXPECT_EQ(variants[5].choice, (std::vector<std::size_t>{2, 1}));
    EXPECT_EQ(variantName(5), "v000005");
}

TEST(StudyGrid, SampleIsSeededDistinctAndWithinTheGrid) {
    const std::string axes =
        "axes:\n  - {path: agents.crew.crew, values: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}\n  - {path: wait_limit, values: [1 min, 2 min, 3 min]}\n";
    const auto ids = [](const Study& s) {
        std::vector<std::uint64_t> out;
        for (const Variant& v : studyVariants(s)) out.push_back(v.id);
        return out;
    };
    const auto a = ids(studyOf(axes + "sample: {count: 7, seed: 3}\n"));
    const auto b = ids(studyOf(axes + "sample: {count: 7, seed: 3}\n"));
    const auto c = ids(studyOf(axes + "sample: {count: 7, seed: 4}\n"));
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    EXPECT_EQ(a.size(), 7u);
    EXPECT_EQ(std::set<std::uint64_t>(a.begin(), a.end()).size(), 7u);
    for (std::uint64_t id : a) EXPECT_LT(id, 30u);
    EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
}

TEST(StudyVariants, StarAndIdsSetTheFieldsTheyName) {
    const Study study = studyOf("axes:\n  - {path: tasks.*.align, values: [7 min]}\n  - {path: tasks.T-panel.connect, values: [11 min]}\n");
    VariantMaker maker(study);
    const scenes::TaskPlan plan = maker.load(studyVariants(study)[0]);
    ASSERT_EQ(plan.tasks.size(), 2u);
    const std::string text = maker.text(studyVariants(study)[0]);
    EXPECT_EQ(text.find("align: 2 min"), std::string::npos) << text;  // every task's align is set
    EXPECT_NE(text.find("connect: 11 min"), std::string::npos) << text;
    EXPECT_NE(text.find("connect: 3 min"), std::string::npos) << text;  // the other task keeps its own
}

TEST(StudyVariants, ErrorsAreLocatedInTheStudyFile) {
    EXPECT_NE(errorsOf("axes:\n  - {path: agents.crane.hourly_cots, values: [1]}\n")
                  .find("s.study.yaml:4:12: error: the base plan has no field 'hourly_cots' in agents.crane; did you mean 'hourly_cost'?"),
              std::string::npos);
    const std::string unit = errorsOf("axes:\n  - path: wait_limit\n    values: [5 kg]\n");
    EXPECT_NE(unit.find("s.study.yaml:5:14: error: "), std::string::npos) << unit;
    EXPECT_NE(unit.find("(in variant v000000: wait_limit = 5 kg)"), std::string::npos) << unit;
    EXPECT_NE(errorsOf("axes:\n  - {path: tasks.T-pannel.connect, values: [1 min]}\n").find("did you mean 'T-panel'?"), std::string::npos);
    EXPECT_NE(errorsOf("axes:\n  - {path: plan.name, values: [x]}\n").find("plan is a single value in the base plan"), std::string::npos);
}

TEST(StudyFigures, CollectedFromTheReport) {
    const Study study = studyOf(
        "axes:\n  - {path: agents.crew.crew, values: [4]}\ncollect: [makespan, cost, rejected, tasks, utilisation, "
        "totals.cost_by_agent.crane, totals.nothing]\n");
    VariantMaker maker(study);
    const scenes::TaskPlan plan = maker.load(studyVariants(study)[0]);
    scenes::SimulationOptions options;
    options.recordReplay = false;
    const scenes::SimulationResult result = scenes::simulate(plan, options);
    const std::vector<std::string> figures = collectFigures(study, plan, result);
    ASSERT_EQ(figures.size(), 7u);
    EXPECT_EQ(figures[0], fmt::format("{}", std::round(result.makespan * 1000.0) / 1000.0));
    EXPECT_EQ(figures[2], "0");
    EXPECT_EQ(figures[3], "2");
    const double utilisation = std::stod(figures[4]);
    EXPECT_GT(utilisation, 0.5);
    EXPECT_LE(utilisation, 1.0);
    EXPECT_NE(figures[5], "null");
    EXPECT_EQ(figures[6], "null");
    EXPECT_EQ(figureColumn("makespan"), "makespan_s");
}

TEST(StudyFolderTest, RefusesAnotherStudysFolderAndKeepsResultsWhole) {
    const Study one = studyOf("axes:\n  - {path: agents.crew.crew, values: [4, 5]}\n", "one.study.yaml");
    const Study two = studyOf("axes:\n  - {path: agents.crew.crew, values: [4, 6]}\n", "two.study.yaml");
    const fs::path out = test::temporaryFolder() / "out";
    StudyFolder folder(out, one);
    folder.prepare();
    folder.write({1, {"1.5", "\"x\"", "null"}});
    EXPECT_TRUE(folder.has(1));
    EXPECT_FALSE(folder.has(0));
    EXPECT_EQ(folder.read(1)->figures, (std::vector<std::string>{"1.5", "\"x\"", "null"}));
    EXPECT_THROW(StudyFolder(out, two), io::OutputError);
    EXPECT_NO_THROW(StudyFolder(out, one));
    EXPECT_EQ(StudyFolder::studyFileOf(out).filename(), "one.study.yaml");
    // No staging left beside the result.
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(out / kVariantsFolder)) files += entry.is_regular_file();
    EXPECT_EQ(files, 1u);
}
