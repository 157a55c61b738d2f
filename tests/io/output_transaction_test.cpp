// The output policy's mechanism (rubicon/io/output.hpp), below the command line: staging, commit
// and rollback, manifests, stale staging. The table of every command is in
// tests/reliability/output_safety_test.cpp.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "rubicon/io/hash.hpp"
#include "rubicon/io/interrupt.hpp"
#include "rubicon/io/manifest.hpp"
#include "rubicon/io/output.hpp"
#include "test_support.hpp"

using namespace rubicon;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void put(const fs::path& p, const std::string& bytes) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary | std::ios::trunc) << bytes;
}
bool anyStaging(const fs::path& folder) {
    for (const auto& e : fs::recursive_directory_iterator(folder))
        if (e.path().filename().string().find(".rubicon-") != std::string::npos) return true;
    return false;
}
io::FolderTarget run(const fs::path& p) { return {p, "the run folder", "run"}; }
bool anything(std::string_view) { return true; }

TEST(OutputTransaction, NothingIsInPlaceUntilCommitAndNothingStaysWithoutIt) {
    const fs::path dir = test::temporaryFolder();
    {
        io::OutputTransaction t({}, false);
        io::StagedFolder& f = t.folder(run(dir / "new" / "run"));
        f.write("a.txt", "a");
        const fs::path file = t.file({dir / "table.csv", "the table", anything});
        t.write(file, "x,y\n");
        EXPECT_FALSE(fs::exists(dir / "new" / "run" / "a.txt"));
        EXPECT_FALSE(fs::exists(dir / "table.csv"));
    }
    // Destroyed without commit: the folders it made are gone, and everything it staged.
    EXPECT_FALSE(fs::exists(dir / "new"));
    EXPECT_FALSE(anyStaging(dir));
    {
        io::OutputTransaction t({}, false);
        io::StagedFolder& f = t.folder(run(dir / "run"));
        f.write("a.txt", "a");
        f.setRunId("0123456789abcdef0123456789abcdef");
        t.commit();
    }
    EXPECT_EQ(read(dir / "run" / "a.txt"), "a");
    const std::optional<io::Manifest> m = io::readManifest(dir / "run");
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->kind, "run");
    EXPECT_EQ(m->runId, "0123456789abcdef0123456789abcdef");
    ASSERT_EQ(m->files.size(), 1u);
    EXPECT_EQ(m->files[0].bytes, 1u);
    EXPECT_EQ(m->files[0].hash, io::hashBytes("a"));
    EXPECT_FALSE(anyStaging(dir));
}

// A signal during work that no loop checked (a library's long call) still stops the command at
// its commit: what was there stays, and nothing staged is left.
TEST(OutputTransaction, ASignalThatCameBeforeTheCommitLeavesThePreviousOutputAsItWas) {
    const fs::path dir = test::temporaryFolder();
    { std::ofstream(dir / "plan.yaml") << "old\n"; }
    io::installInterruptHandlers();
    {
        io::OutputTransaction t({}, true);
        const fs::path file = t.file({dir / "plan.yaml", "the plan", anything});
        t.write(file, "new\n");
        std::raise(SIGTERM);
        EXPECT_THROW(t.commit(), io::Interrupted);
    }
    io::clearInterruption();
    EXPECT_EQ(read(dir / "plan.yaml"), "old\n");
    EXPECT_FALSE(anyStaging(dir));
}

TEST(OutputTransaction, ARunFolderReplacesWhatItListedAndKeepsWhatItDidNot) {
    const fs::path dir = test::temporaryFolder() / "run";
    {
        io::OutputTransaction t({}, false);
        io::StagedFolder& f = t.folder(run(dir));
        f.write("report.json", "1");
        f.write("replay.rbr", "1");
        t.commit();
    }
    put(dir / "notes.txt", "mine");
    {
        io::OutputTransaction t({}, false);
        io::StagedFolder& f = t.folder(run(dir));
        f.write("report.json", "2");  // no replay this time (--no-replay)
        t.commit();
    }
    EXPECT_EQ(read(dir / "report.json"), "2");
    EXPECT_FALSE(fs::exists(dir / "replay.rbr")) << "an old replay beside a new report would mix two runs";
    EXPECT_EQ(read(dir / "notes.txt"), "mine");
}

TEST(OutputTransaction, AFailureHalfWayThroughTheCommitPutsEverythingBack) {
    const fs::path dir = test::temporaryFolder();
    put(dir / "one.csv", "old one");
    put(dir / "two.csv", "old two");
    {
        io::OutputTransaction t({}, false);
        io::StagedFolder& f = t.folder(run(dir / "run"));
        f.write("report.json", "first");
        t.commit();
    }
    io::OutputTransaction t({}, false);
    io::StagedFolder& f = t.folder(run(dir / "run"));
    f.write("report.json", "second");
    const fs::path one = t.file({dir / "one.csv", "one", anything});
    const fs::path two = t.file({dir / "two.csv", "two", anything});
    t.write(one, "new one");
    t.write(two, "new two");
    // The last rename cannot be done: its staged file is gone.
    fs::remove(two);
    EXPECT_THROW(t.commit(), io::OutputError);
    EXPECT_EQ(read(dir / "one.csv"), "old one");
    EXPECT_EQ(read(dir / "two.csv"), "old two");
    EXPECT_EQ(read(dir / "run" / "report.json"), "first");
    EXPECT_TRUE(io::readManifest(dir / "run").has_value());
}

TEST(OutputTransaction, AFolderCollectingOutputsKeepsWhatEarlierRunsListed) {
    const fs::path dir = test::temporaryFolder() / "stills";
    for (const char* name : {"a.png", "b.png"}) {
        io::OutputTransaction t({}, false);
        io::StagedFolder& f = t.folder({dir, "the stills", "stills", /*accumulate=*/true});
        f.write(name, name);
        t.commit();
    }
    EXPECT_TRUE(fs::exists(dir / "a.png"));
    EXPECT_TRUE(fs::exists(dir / "b.png"));
    const io::Manifest m = *io::readManifest(dir);
    EXPECT_TRUE(m.find("a.png") && m.find("b.png"));
}

TEST(OutputTransaction, AnOutputInsideARubiconFolderIsListedAndGoesWithTheFoldersNextRun) {
    const fs::path dir = test::temporaryFolder() / "run";
    auto simulate = [&] {
        io::OutputTransaction t({}, false);
        t.folder(run(dir)).write("report.json", "r");
        t.commit();
    };
    simulate();
    {
        io::OutputTransaction t({}, false);
        io::StagedFolder& viewer = t.folder({dir / "viewer", "the viewer", "viewer"});
        viewer.write("index.html", "v");
        t.write(t.file({dir / "video.mp4", "the video", anything}), "mp4");
        t.commit();
    }
    const io::Manifest m = *io::readManifest(dir);
    EXPECT_TRUE(m.lists("viewer"));
    EXPECT_TRUE(m.lists("video.mp4"));
    // Someone's file in the viewer's folder stays when the run is made again.
    put(dir / "viewer" / "mine.txt", "mine");
    simulate();
    EXPECT_FALSE(fs::exists(dir / "video.mp4"));
    EXPECT_FALSE(fs::exists(dir / "viewer" / "index.html"));
    EXPECT_EQ(read(dir / "viewer" / "mine.txt"), "mine");
}

TEST(OutputTransaction, ChecksEachTargetWhenItIsDeclared) {
    const fs::path dir = test::temporaryFolder();
    put(dir / "plan.yaml", "plan");
    put(dir / "other.csv", "someone's table");
    put(dir / "documents" / "letter.txt", "mine");
    io::InputSet inputs;
    inputs.add(dir / "plan.yaml");
    io::OutputTransaction t(inputs, false);
    EXPECT_THROW(t.file({dir / "plan.yaml", "out", anything}), io::OutputError);
    EXPECT_THROW(t.file({dir / "other.csv", "out", [](std::string_view h) { return h.starts_with("plan,"); }}), io::OutputError);
    EXPECT_THROW(t.folder(run(dir / "documents")), io::OutputError);
    EXPECT_THROW(t.folder(run(dir / "plan.yaml")), io::OutputError);
    EXPECT_THROW(t.file({"/dev/null", "out", anything}), io::OutputError);  // not a stream output
    const fs::path ok = t.file({dir / "fresh.csv", "out", anything});
    EXPECT_THROW(t.file({dir / "." / "fresh.csv", "the same", anything}), io::OutputError);  // the same target twice
    EXPECT_NE(ok, dir / "fresh.csv");
    // An empty file holds nothing to lose.
    put(dir / "empty.csv", "");
    EXPECT_NO_THROW(t.file({dir / "empty.csv", "out", {}}));
    // With --force: another kind of file and a folder of someone's, never an input.
    io::OutputTransaction forced(inputs, true);
    EXPECT_NO_THROW(forced.file({dir / "other.csv", "out", {}}));
    EXPECT_NO_THROW(forced.folder(run(dir / "documents")));
    EXPECT_THROW(forced.file({dir / "plan.yaml", "out", anything}), io::OutputError);
}

TEST(OutputTransaction, WhatAProcessThatIsGoneLeftStagedIsCleanedAway) {
    const fs::path dir = test::temporaryFolder();
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ::waitpid(child, nullptr, 0);  // a process that no longer runs
    put(dir / fmt::format(".table.csv.rubicon-partial-{}-0", child), "half");
    put(dir / fmt::format(".table.csv.rubicon-partial-{}-0", ::getpid()), "ours, in use");
    io::removeStaleStaging(dir);
    EXPECT_FALSE(fs::exists(dir / fmt::format(".table.csv.rubicon-partial-{}-0", child)));
    EXPECT_TRUE(fs::exists(dir / fmt::format(".table.csv.rubicon-partial-{}-0", ::getpid())));
}

TEST(OutputTransaction, StagingNamesAreUniqueToTheProcessAndTheCall) {
    EXPECT_NE(io::stagingName("a", "partial"), io::stagingName("a", "partial"));
    EXPECT_NE(io::stagingName("a", "partial").find(std::to_string(::getpid())), std::string::npos);
}

TEST(Manifest, ADamagedManifestIsAFaultNotAGuess) {
    const fs::path dir = test::temporaryFolder();
    put(dir / io::kManifestName, "{\"format\": \"rubicon manifest 1\", \"kind\": \"run\"");
    EXPECT_THROW(io::readManifest(dir), io::ManifestFault);
    put(dir / io::kManifestName,
        R"({"format": "rubicon manifest 1", "kind": "run", "run_id": "", "files": [{"name": "../x", "bytes": 1, "xxh3_128": "00000000000000000000000000000000"}], "derived": []})");
    EXPECT_THROW(io::readManifest(dir), io::ManifestFault);
    EXPECT_FALSE(io::readManifest(test::temporaryFolder() / "nothing").has_value());
}

}  // namespace
