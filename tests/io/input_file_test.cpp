// Reading inputs with a bound (rubicon/io/input_file.hpp), from every kind of file.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "rubicon/io/hash.hpp"
#include "rubicon/io/input_file.hpp"
#include "test_support.hpp"

using namespace rubicon;
namespace fs = std::filesystem;

namespace {

std::string faultOf(const fs::path& path, std::uint64_t limit) {
    try {
        io::readInput(path, limit);
    } catch (const io::InputFault& e) {
        return e.what();
    }
    return "";
}

TEST(ReadInput, ARegularFileUpToItsLimitAndNotAByteMore) {
    const fs::path dir = test::temporaryFolder();
    std::ofstream(dir / "at.txt") << std::string(1000, 'a');
    std::ofstream(dir / "past.txt") << std::string(1001, 'a');
    EXPECT_EQ(io::readInput(dir / "at.txt", 1000).size(), 1000u);
    EXPECT_EQ(faultOf(dir / "past.txt", 1000), "file is 1001 bytes; rubicon reads input files of at most 1000 bytes");
}

TEST(ReadInput, AFileTooLargeIsRefusedBeforeItIsRead) {
    // A sparse file of 65 GiB is refused at once, from its size.
    const fs::path file = test::temporaryFolder() / "sparse.yaml";
    { std::ofstream(file) << "x"; }
    fs::resize_file(file, 65ull << 30);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(faultOf(file, io::kMaxTextInputBytes), "file is 65 GiB; rubicon reads input files of at most 64 MiB");
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(ReadInput, ADeviceThatNeverEndsIsReadToTheLimitOnly) {
    EXPECT_EQ(faultOf("/dev/zero", 1 << 20), "more than 1 MiB came from it; rubicon reads inputs of at most 1 MiB");
    EXPECT_EQ(faultOf("/dev/urandom", 1 << 20), "more than 1 MiB came from it; rubicon reads inputs of at most 1 MiB");
    EXPECT_EQ(io::readInput("/dev/null", 1 << 20), "");
}

TEST(ReadInput, AFifoIsReadAsItComesAndNeverWaitedOnForever) {
    const fs::path fifo = test::temporaryFolder() / "plan.fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
    // Something writes to it: read whole.
    std::thread writer([&] {
        std::ofstream out(fifo);
        out << "plan: fed\n";
    });
    EXPECT_EQ(io::readInput(fifo, 1 << 20), "plan: fed\n");
    writer.join();
    // Past the limit through the FIFO: refused, however much more would come (the writer then
    // finds the FIFO closed: an error for it, not a signal that ends the test).
    std::signal(SIGPIPE, SIG_IGN);
    std::thread flood([&] {
        std::ofstream out(fifo);
        const std::string block(1 << 16, 'y');
        for (int i = 0; i < 32 && out; ++i) out << block;
    });
    EXPECT_EQ(faultOf(fifo, 1 << 20), "more than 1 MiB came from it; rubicon reads inputs of at most 1 MiB");
    flood.join();
    // Nothing writes to it: given up on after kIdleWait.
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(faultOf(fifo, 1 << 20), "nothing came from it for 5 s (a pipe or FIFO that nothing writes to?)");
    const auto waited = std::chrono::steady_clock::now() - start;
    EXPECT_GE(waited, io::kIdleWait - std::chrono::milliseconds(50));
    EXPECT_LT(waited, io::kIdleWait + std::chrono::seconds(3));
}

TEST(ReadInput, FoldersSocketsAndMissingFilesAreRefusedWithWhatTheyAre) {
    const fs::path dir = test::temporaryFolder();
    EXPECT_EQ(faultOf(dir, 1 << 20), "is a folder, expected a file");
    EXPECT_EQ(faultOf(dir / "nothing", 1 << 20), "no such file");
    const fs::path socketPath = dir / "s.sock";
    const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::snprintf(address.sun_path, sizeof address.sun_path, "%s", socketPath.c_str());
    ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    EXPECT_EQ(faultOf(socketPath, 1 << 20), "is a socket; rubicon reads inputs from files, pipes and character devices");
    ::close(s);
    EXPECT_THROW(io::requireRegularFile("/dev/zero", 1 << 20), io::InputFault);
}

TEST(ReadInput, AnInputLogRecordsWhatIsReadWhileItLives) {
    const fs::path dir = test::temporaryFolder();
    std::ofstream(dir / "a") << "a";
    std::ofstream(dir / "b") << "b";
    io::InputLog outer;
    io::readInput(dir / "a", 10);
    {
        io::InputLog inner;
        io::readInput(dir / "b", 10);
        io::readBookkeeping(dir / "a", 10);  // rubicon's own bookkeeping is no input
        EXPECT_EQ(inner.paths(), std::vector<fs::path>{dir / "b"});
    }
    EXPECT_EQ(outer.paths(), (std::vector<fs::path>{dir / "a", dir / "b"}));
}

TEST(Hash, IsXxh3OfTheBytesAndReadsBackFromHex) {
    const io::Digest d = io::hashBytes("rubicon");
    EXPECT_EQ(d.hex().size(), 32u);
    io::Digest back;
    ASSERT_TRUE(io::parseDigest(d.hex(), back));
    EXPECT_EQ(back, d);
    EXPECT_FALSE(io::parseDigest("xyz", back));
    EXPECT_NE(io::hashBytes("rubicon "), d);
    io::Hasher labelled, other;
    labelled.part("a", "bc");
    other.part("ab", "c");
    EXPECT_NE(labelled.digest(), other.digest());
}

}  // namespace
