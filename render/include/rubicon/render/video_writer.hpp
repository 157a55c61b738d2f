#pragma once
// MP4 video (H.264, yuv420p, the index at the front for streaming) through FFmpeg's libraries,
// and PNG pictures through libavcodec's PNG codec; and the readers tests use to check them.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "rubicon/render/image.hpp"
#include "rubicon/render/render_error.hpp"

namespace rubicon::render {

struct VideoOptions {
    int width = 1280, height = 720;  // even
    int fps = 30;
    std::string preset = "veryfast";  // libx264's speed preset
    int crf = 23;                     // quality: lower is better and bigger
    int threads = 2;                  // the encoder's; pinned, since the bytes depend on it
};

// Writes frames as they come. The encoder runs on its own thread, so that rendering the next
// frame and encoding this one overlap; write() blocks only when a few frames are waiting.
// Throws RenderError (no H.264 encoder, a file that cannot be written, a frame of the wrong size).
// The file is always MP4, whatever its name ends with. Not for use from several threads at once.
class VideoWriter {
public:
    // Checks the options and opens the encoder before creating the file; creates it (or empties
    // an existing one) so that an unwritable path fails here, before any frame is rendered.
    VideoWriter(const std::filesystem::path& file, const VideoOptions& options);
    // Without finish(): stops the encoder thread, drops the frames still waiting and leaves what
    // was written, without its index (the caller removes it); if no frame was ever accepted, the
    // file is removed. Never throws.
    ~VideoWriter();
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    // Copies the frame into the queue. A frame of the wrong size is refused before anything of it
    // is written, and the writer stays usable; an earlier encoding failure is thrown here too.
    void write(const Image& frame);
    // Flushes the encoder and writes the file's index. Throws RenderError if encoding failed.
    // A second call does nothing; write() after it throws.
    void finish();
    // Frames accepted by write(); after finish(), all of them are in the file.
    std::int64_t framesWritten() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// What a video file holds, by decoding it.
struct VideoInfo {
    std::string codec;        // "h264"
    std::string pixelFormat;  // "yuv420p"
    int width = 0, height = 0;
    std::int64_t frames = 0;  // decoded
    double duration = 0.0;    // seconds, from the container
    double fps = 0.0;
};
VideoInfo readVideoInfo(const std::filesystem::path& file);
// The n-th frame of a video (0 first), decoded to RGB.
Image readVideoFrame(const std::filesystem::path& file, std::int64_t index);

// PNG bytes of an image, and back.
std::string encodePng(const Image& image);
Image decodePng(const std::string& bytes);

}  // namespace rubicon::render
