// The date in a video's overlay and title card (docs/rendering.md, "Overlay"): the text, from a
// run's report with and without a calendar; and the pictures: a still and a video's title card of
// the paper's panel on a calendar against the same run with its report's calendar taken out,
// which differ only where the date is written.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "rubicon/render/overlay_text.hpp"
#include "rubicon/render/sequence.hpp"
#include "rubicon/render/video_writer.hpp"
#include "rubicon/scenes/run_report.hpp"
#include "rubicon/scenes/task_plan.hpp"
#include "run_folders.hpp"
#include "test_support.hpp"

using namespace rubicon;
namespace fs = std::filesystem;

namespace {

// A run of crew work alone (no replay needed for the text) from Friday 16:00 in Paris.
scenes::RunReport crewRunReport(bool withCalendar) {
    const std::string calendar = withCalendar ? "calendar:\n  start: 2027-04-30T16:00\n  time_zone: Europe/Paris\n" : "";
    const std::string text = "plan: overlay-dates\n" + calendar +
        "site:\n  ground: {size: [10, 10]}\ncomponents: {}\nagents:\n  crew-a: {crew: 1, hourly_cost: 1000}\ntasks:\n"
        "  - {id: G, crew: crew-a, duration: 2 h}\n";
    const scenes::TaskPlan plan = scenes::loadTaskPlan(test::writeFile("overlay-dates.plan.yaml", text));
    const fs::path run = test::writeRunFolder(plan, test::temporaryFolder() / (withCalendar ? "dated-run" : "undated-run"), false);
    return scenes::readRunReport(run / "report.json");
}

render::PictureOptions smallPicture() {
    render::PictureOptions p;
    p.width = 320;
    p.height = 180;
    return p;
}

// The paper's panel on its calendar (scenes/calendar), simulated once; and a copy of its run
// folder whose report.json has no calendar: the same replay, the same times, no dates.
const fs::path& datedPanelRun() {
    static const fs::path folder = [] {
        const auto plan = scenes::loadTaskPlan(test::sourceRoot() / "scenes/calendar/panel-shift.plan.yaml");
        return test::writeRunFolder(plan, fs::temp_directory_path() / fmt::format("rubicon-render-dated-{}", ::getpid()));
    }();
    return folder;
}
const fs::path& undatedPanelRun() {
    static const fs::path folder = [] {
        const fs::path copy = fs::temp_directory_path() / fmt::format("rubicon-render-undated-{}", ::getpid());
        fs::remove_all(copy);
        fs::copy(datedPanelRun(), copy, fs::copy_options::recursive);
        std::ifstream in(copy / "report.json");
        nlohmann::ordered_json report = nlohmann::ordered_json::parse(in);
        in.close();
        report.erase("calendar");
        std::ofstream(copy / "report.json") << report.dump(2) << '\n';
        test::resealRunFolder(copy);
        return copy;
    }();
    return folder;
}

// Pixels that differ between two pictures of one size, in rows [y0, y1).
int differingPixels(const render::Image& a, const render::Image& b, int y0, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < a.width; ++x)
            if (a.pixel(x, y)[0] != b.pixel(x, y)[0] || a.pixel(x, y)[1] != b.pixel(x, y)[1] || a.pixel(x, y)[2] != b.pixel(x, y)[2]) ++n;
    return n;
}

// Wide enough for the overlay's first line with its date (at 320 pixels the date is cut off).
render::Image overviewStill(const fs::path& run, const fs::path& folder) {
    render::StillsJob job;
    job.run = run;
    job.picture.width = 640;
    job.picture.height = 360;
    fs::create_directories(folder);
    job.place = [&](const std::string& name) { return folder / name; };
    const std::vector<std::string> names = render::renderStills(job);
    std::ifstream in(folder / names.at(0), std::ios::binary);
    return render::decodePng(std::string(std::istreambuf_iterator<char>(in), {}));
}

}  // namespace

TEST(OverlayDates, TheOverlaysTimeLineHasTheCalendarsDateAndTimeAndNoneWithoutACalendar) {
    const scenes::RunReport dated = crewRunReport(true);
    EXPECT_EQ(render::overlayTimeLine(dated, 0.0), "overlay-dates   process time 0:00:00   Fri 2027-04-30 16:00 CEST");
    // The work's second hour: Monday 08:00-09:00, 64 hours on.
    EXPECT_EQ(render::overlayTimeLine(dated, 64.5 * 3600.0), "overlay-dates   process time 64:30:00   Mon 2027-05-03 08:30 CEST");
    const scenes::RunReport undated = crewRunReport(false);
    EXPECT_EQ(render::overlayTimeLine(undated, 1800.0), "overlay-dates   process time 0:30:00");
}

TEST(OverlayDates, TheTitleCardGivesTheRunsFirstAndLastDates) {
    const std::vector<std::string> dated = render::titleCardLines(crewRunReport(true), 0);
    const std::vector<std::string> expected{"overlay-dates",
                                            "",
                                            "0 components, 1 task",
                                            "process time 0:00:00 to 65:00:00",
                                            "Fri 2027-04-30 16:00 CEST to Mon 2027-05-03 09:00 CEST",
                                            "",
                                            "simulated by rubicon"};
    EXPECT_EQ(dated, expected);
    const std::vector<std::string> undated = render::titleCardLines(crewRunReport(false), 0);
    const std::vector<std::string> expectedUndated{"overlay-dates",       "", "0 components, 1 task", "process time 0:00:00 to 2:00:00", "",
                                                   "simulated by rubicon"};
    EXPECT_EQ(undated, expectedUndated);
}

TEST(OverlayDates, AStillOfACalendarRunDiffersFromOneWithoutOnlyInTheOverlaysFirstLine) {
    const fs::path dir = test::temporaryFolder();
    const render::Image dated = overviewStill(datedPanelRun(), dir / "dated");
    const render::Image undated = overviewStill(undatedPanelRun(), dir / "undated");
    ASSERT_EQ(dated.width, undated.width);
    ASSERT_EQ(dated.height, undated.height);
    // The overlay's box at the top left: its first line is longer by the date, and the box wider.
    EXPECT_GT(differingPixels(dated, undated, 0, dated.height / 8), 100);
    EXPECT_EQ(differingPixels(dated, undated, dated.height / 2, dated.height), 0);
}

TEST(OverlayDates, AVideosTitleCardOfACalendarRunHasTheDatesLine) {
    const fs::path dir = test::temporaryFolder();
    render::VideoJob job;
    job.picture = smallPicture();
    job.fps = 10;
    job.speed = 36000.0;  // the run is 88 hours: 88 frames
    job.run = datedPanelRun();
    job.video = dir / "dated.mp4";
    render::renderVideo(job);
    job.run = undatedPanelRun();
    job.video = dir / "undated.mp4";
    render::renderVideo(job);
    const render::Image dated = render::readVideoFrame(dir / "dated.mp4", 0);
    const render::Image undated = render::readVideoFrame(dir / "undated.mp4", 0);
    const auto whiteRows = [](const render::Image& image) {
        int rows = 0;
        for (int y = 0; y < image.height; ++y) {
            bool white = false;
            for (int x = 0; x < image.width && !white; ++x)
                white = image.pixel(x, y)[0] > 200 && image.pixel(x, y)[1] > 200 && image.pixel(x, y)[2] > 200;
            rows += white ? 1 : 0;
        }
        return rows;
    };
    // One more centred line of letters on the card: more rows with white in them.
    EXPECT_GT(whiteRows(dated), whiteRows(undated) + 3);
}
