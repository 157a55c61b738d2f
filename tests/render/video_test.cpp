// MP4 writing and reading back, and PNG through libavcodec (render/src/video_writer.cpp).

#include "rubicon/render/video_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace rubicon::render {
namespace {
namespace fs = std::filesystem;
using test::temporaryFolder;

using Colour = std::array<std::uint8_t, 3>;

// A coloured square moving across a flat background, 48 frames at 24 fps.
constexpr int frameWidth = 320, frameHeight = 240, frameCount = 48, framesPerSecond = 24, squareSide = 48;
constexpr Colour background{40, 60, 90}, squareColour{230, 180, 30};

int squareLeft(int k) { return 10 + 5 * k; }
int squareTop(int k) { return 40 + 2 * k; }

Image movingSquareFrame(int k) {
    Image image(frameWidth, frameHeight);
    for (int y = 0; y < frameHeight; ++y)
        for (int x = 0; x < frameWidth; ++x) {
            const bool inSquare = x >= squareLeft(k) && x < squareLeft(k) + squareSide && y >= squareTop(k) && y < squareTop(k) + squareSide;
            const Colour& colour = inSquare ? squareColour : background;
            std::copy(colour.begin(), colour.end(), image.pixel(x, y));
        }
    return image;
}

VideoOptions smallVideo() {
    VideoOptions options;
    options.width = frameWidth;
    options.height = frameHeight;
    options.fps = framesPerSecond;
    return options;
}

fs::path writeMovingSquare(const fs::path& file, const VideoOptions& options = smallVideo()) {
    VideoWriter writer(file, options);
    for (int k = 0; k < frameCount; ++k) writer.write(movingSquareFrame(k));
    EXPECT_EQ(writer.framesWritten(), frameCount);
    writer.finish();
    EXPECT_EQ(writer.framesWritten(), frameCount);
    return file;
}

std::string fileBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The types of an ISO media file's top-level boxes, in order.
std::vector<std::string> topLevelBoxes(const std::string& bytes) {
    std::vector<std::string> types;
    std::size_t at = 0;
    auto bigEndian = [&bytes](std::size_t from, int count) {
        std::uint64_t value = 0;
        for (int i = 0; i < count; ++i) value = value << 8 | static_cast<unsigned char>(bytes[from + static_cast<std::size_t>(i)]);
        return value;
    };
    while (at + 8 <= bytes.size()) {
        std::uint64_t size = bigEndian(at, 4);
        types.push_back(bytes.substr(at + 4, 4));
        if (size == 1 && at + 16 <= bytes.size()) size = bigEndian(at + 8, 8);
        if (size == 0) break;  // to the end of the file
        if (size < 8) {
            types.push_back("(bad size)");
            break;
        }
        at += size;
    }
    return types;
}

bool near(const std::uint8_t* pixel, const Colour& colour, int tolerance) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(pixel[c] - colour[static_cast<std::size_t>(c)]) > tolerance) return false;
    return true;
}

TEST(VideoWriterTest, DecodesToTheFramesWritten) {
    const fs::path video = writeMovingSquare(temporaryFolder() / "square.mp4");
    const VideoInfo info = readVideoInfo(video);
    EXPECT_EQ(info.codec, "h264");
    EXPECT_EQ(info.pixelFormat, "yuv420p");
    EXPECT_EQ(info.width, frameWidth);
    EXPECT_EQ(info.height, frameHeight);
    EXPECT_EQ(info.frames, frameCount);
    EXPECT_NEAR(info.fps, framesPerSecond, 1e-6);
    EXPECT_NEAR(info.duration, static_cast<double>(frameCount) / framesPerSecond, 1.0 / framesPerSecond);
}

TEST(VideoWriterTest, PutsTheIndexBeforeTheFrames) {
    const std::vector<std::string> boxes = topLevelBoxes(fileBytes(writeMovingSquare(temporaryFolder() / "square.mp4")));
    ASSERT_FALSE(boxes.empty());
    EXPECT_EQ(boxes.front(), "ftyp");
    const auto moov = std::find(boxes.begin(), boxes.end(), "moov");
    const auto mdat = std::find(boxes.begin(), boxes.end(), "mdat");
    ASSERT_NE(moov, boxes.end());
    ASSERT_NE(mdat, boxes.end());
    EXPECT_LT(moov, mdat) << "movflags=+faststart puts moov first";
}

TEST(VideoWriterTest, FramesShowTheSquareWhereItWas) {
    const fs::path video = writeMovingSquare(temporaryFolder() / "square.mp4");
    for (int k : {0, 1, 17, 30, frameCount - 1}) {
        SCOPED_TRACE(k);
        const Image frame = readVideoFrame(video, k);
        ASSERT_EQ(frame.width, frameWidth);
        ASSERT_EQ(frame.height, frameHeight);
        // H.264 is lossy and yuv420p halves the colour's resolution: compare colours loosely and
        // find the square as the centre of the pixels that have its colour.
        double sumX = 0, sumY = 0, count = 0;
        for (int y = 0; y < frameHeight; ++y)
            for (int x = 0; x < frameWidth; ++x)
                if (near(frame.pixel(x, y), squareColour, 40)) {
                    sumX += x;
                    sumY += y;
                    ++count;
                }
        ASSERT_GT(count, 0.8 * squareSide * squareSide);
        EXPECT_LT(count, 1.2 * squareSide * squareSide);
        EXPECT_NEAR(sumX / count, squareLeft(k) + (squareSide - 1) / 2.0, 1.0);
        EXPECT_NEAR(sumY / count, squareTop(k) + (squareSide - 1) / 2.0, 1.0);
        EXPECT_TRUE(near(frame.pixel(squareLeft(k) + squareSide / 2, squareTop(k) + squareSide / 2), squareColour, 16));
        EXPECT_TRUE(near(frame.pixel(frameWidth - 5, frameHeight - 5), background, 16));
    }
}

TEST(VideoWriterTest, SameFramesGiveTheSameBytes) {
    for (int threads : {1, 2}) {
        SCOPED_TRACE(threads);
        VideoOptions options = smallVideo();
        options.threads = threads;
        const std::string first = fileBytes(writeMovingSquare(temporaryFolder() / "first.mp4", options));
        const std::string second = fileBytes(writeMovingSquare(temporaryFolder() / "second.mp4", options));
        ASSERT_GT(first.size(), 1000u);
        EXPECT_TRUE(first == second) << "the encoder's output changed between two runs of the same frames";
    }
}

TEST(VideoWriterTest, WritesWhateverTheFileIsNamed) {
    // The command writes under a temporary name and renames the file at the end.
    const fs::path video = writeMovingSquare(temporaryFolder() / ".square.mp4.partial");
    EXPECT_EQ(readVideoInfo(video).frames, frameCount);
    // A relative name with a colon is not a libav protocol ("pipe:", "http:").
    const fs::path before = fs::current_path();
    fs::current_path(temporaryFolder());
    EXPECT_EQ(readVideoInfo(writeMovingSquare("run:1.mp4")).frames, frameCount);
    fs::current_path(before);
    EXPECT_TRUE(fs::exists(temporaryFolder() / "run:1.mp4"));
}

TEST(VideoWriterTest, RefusesAFrameOfTheWrongSizeBeforeWritingIt) {
    const fs::path video = temporaryFolder() / "wrong.mp4";
    {
        VideoWriter writer(video, smallVideo());
        try {
            writer.write(Image(640, 480));
            FAIL() << "a frame of the wrong size was accepted";
        } catch (const RenderError& error) {
            EXPECT_STREQ(error.what(), "a frame of 640x480 for a 320x240 video");
        }
        EXPECT_EQ(writer.framesWritten(), 0);
    }
    EXPECT_FALSE(fs::exists(video)) << "nothing was written, so nothing is left";
}

TEST(VideoWriterTest, StaysUsableAfterARefusedFrame) {
    const fs::path video = temporaryFolder() / "refused.mp4";
    VideoWriter writer(video, smallVideo());
    writer.write(movingSquareFrame(0));
    EXPECT_THROW(writer.write(Image(frameWidth, frameHeight + 2)), RenderError);
    Image truncated = movingSquareFrame(1);
    truncated.rgb.resize(100);
    EXPECT_THROW(writer.write(truncated), RenderError);
    writer.write(movingSquareFrame(1));
    writer.finish();
    EXPECT_EQ(writer.framesWritten(), 2);
    EXPECT_EQ(readVideoInfo(video).frames, 2);
}

TEST(VideoWriterTest, RefusesBadOptionsBeforeCreatingTheFile) {
    const fs::path video = temporaryFolder() / "bad.mp4";
    auto messageFor = [&video](const VideoOptions& options) -> std::string {
        try {
            VideoWriter writer(video, options);
        } catch (const RenderError& error) {
            return error.what();
        }
        return "(accepted)";
    };
    VideoOptions odd = smallVideo();
    odd.width = 321;
    EXPECT_EQ(messageFor(odd), "a video's width and height must be even numbers from 16 to 8192 (got 321x240)");
    VideoOptions oddHeight = smallVideo();
    oddHeight.height = 239;
    EXPECT_NE(messageFor(oddHeight).find("even"), std::string::npos);
    VideoOptions stopped = smallVideo();
    stopped.fps = 0;
    EXPECT_EQ(messageFor(stopped), "a video's frame rate must be from 1 to 1000 frames a second (got 0)");
    VideoOptions unknownPreset = smallVideo();
    unknownPreset.preset = "quick";
    EXPECT_NE(messageFor(unknownPreset).find("'quick' is not a libx264 preset (ultrafast, superfast"), std::string::npos);
    VideoOptions machineThreads = smallVideo();
    machineThreads.threads = 0;
    EXPECT_NE(messageFor(machineThreads).find("threads must be from 1"), std::string::npos);
    VideoOptions badQuality = smallVideo();
    badQuality.crf = 60;
    EXPECT_NE(messageFor(badQuality).find("crf"), std::string::npos);
    EXPECT_FALSE(fs::exists(video));
}

TEST(VideoWriterTest, SaysWhyAFileCannotBeWritten) {
    const fs::path missingFolder = temporaryFolder() / "no-such-folder" / "out.mp4";
    try {
        VideoWriter writer(missingFolder, smallVideo());
        FAIL() << "a video was opened in a folder that does not exist";
    } catch (const RenderError& error) {
        EXPECT_EQ(std::string(error.what()), "cannot write '" + missingFolder.string() + "': No such file or directory");
    }
    EXPECT_THROW(VideoWriter(temporaryFolder(), smallVideo()), RenderError);  // a folder

    if (geteuid() != 0) {  // root may write anywhere
        const fs::path readOnly = temporaryFolder() / "read-only";
        fs::create_directories(readOnly);
        fs::permissions(readOnly, fs::perms::owner_read | fs::perms::owner_exec);
        try {
            VideoWriter writer(readOnly / "out.mp4", smallVideo());
            ADD_FAILURE() << "a video was opened in a read-only folder";
        } catch (const RenderError& error) {
            EXPECT_EQ(std::string(error.what()), "cannot write '" + (readOnly / "out.mp4").string() + "': Permission denied");
        }
        fs::permissions(readOnly, fs::perms::owner_all);
    }
}

TEST(VideoWriterTest, ReportsAFullDisk) {
    if (!fs::is_character_file("/dev/full")) GTEST_SKIP() << "no /dev/full here";
    bool failed = false;
    try {
        VideoWriter writer("/dev/full", smallVideo());
        for (int k = 0; k < frameCount; ++k) writer.write(movingSquareFrame(k));
        writer.finish();
    } catch (const RenderError& error) {
        failed = true;
        EXPECT_NE(std::string(error.what()).find("No space left on device"), std::string::npos) << error.what();
    }
    EXPECT_TRUE(failed) << "writing to a full disk did not fail";
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

TEST(VideoWriterTest, StopsWithoutFinishing) {
    const fs::path video = temporaryFolder() / "abandoned.mp4";
    {
        VideoWriter writer(video, smallVideo());
        for (int k = 0; k < 10; ++k) writer.write(movingSquareFrame(k));
    }  // the encoder thread is stopped and joined here, without throwing
    EXPECT_TRUE(fs::exists(video)) << "what was written is left for the caller to remove";

    const fs::path unused = temporaryFolder() / "unused.mp4";
    { VideoWriter writer(unused, smallVideo()); }
    EXPECT_FALSE(fs::exists(unused)) << "a writer that never got a frame leaves no file";
}

TEST(VideoWriterTest, FinishesOnce) {
    const fs::path video = temporaryFolder() / "once.mp4";
    VideoWriter writer(video, smallVideo());
    writer.write(movingSquareFrame(0));
    writer.finish();
    EXPECT_NO_THROW(writer.finish());
    EXPECT_THROW(writer.write(movingSquareFrame(1)), RenderError);
    EXPECT_EQ(readVideoInfo(video).frames, 1);
}

TEST(VideoReaderTest, SaysWhatItCannotRead) {
    const fs::path video = writeMovingSquare(temporaryFolder() / "square.mp4");
    EXPECT_THROW(readVideoFrame(video, frameCount), RenderError);
    EXPECT_THROW(readVideoFrame(video, -1), RenderError);
    try {
        readVideoInfo(temporaryFolder() / "missing.mp4");
        FAIL() << "a missing file was read";
    } catch (const RenderError& error) {
        EXPECT_NE(std::string(error.what()).find("cannot read"), std::string::npos) << error.what();
    }
    std::ofstream(temporaryFolder() / "text.mp4") << "not a video at all";
    EXPECT_THROW(readVideoInfo(temporaryFolder() / "text.mp4"), RenderError);
}

// Noise over a gradient, of odd size: nothing a PNG encoder could round off unnoticed.
Image busyPicture(int width, int height) {
    Image image(width, height);
    std::uint32_t state = 12345;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            state = state * 1664525u + 1013904223u;
            std::uint8_t* pixel = image.pixel(x, y);
            pixel[0] = static_cast<std::uint8_t>(x * 255 / width);
            pixel[1] = static_cast<std::uint8_t>(y * 255 / height);
            pixel[2] = static_cast<std::uint8_t>(state >> 24);
        }
    return image;
}

TEST(PngTest, RoundTripIsExact) {
    for (const auto& [width, height] : {std::pair{37, 23}, std::pair{1, 1}, std::pair{320, 240}}) {
        SCOPED_TRACE(testing::Message() << width << "x" << height);
        const Image picture = busyPicture(width, height);
        const std::string png = encodePng(picture);
        ASSERT_GT(png.size(), 8u);
        EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
        const Image back = decodePng(png);
        EXPECT_EQ(back.width, width);
        EXPECT_EQ(back.height, height);
        EXPECT_TRUE(back.rgb == picture.rgb);
    }
}

TEST(PngTest, FlatPicturesAreSmall) {
    const Image flat = movingSquareFrame(3);
    EXPECT_LT(encodePng(flat).size(), 4000u);
}

TEST(PngTest, GarbageIsAnError) {
    EXPECT_THROW(decodePng(""), RenderError);
    EXPECT_THROW(decodePng("definitely not a picture"), RenderError);
    std::string png = encodePng(busyPicture(64, 64));
    EXPECT_THROW(decodePng(png.substr(0, png.size() / 2)), RenderError) << "a truncated PNG";
    png[png.size() / 2] = static_cast<char>(png[png.size() / 2] ^ 0x5a);
    EXPECT_THROW(decodePng(png), RenderError) << "a damaged PNG";
    EXPECT_THROW(encodePng(Image()), RenderError);
}

}  // namespace
}  // namespace rubicon::render
