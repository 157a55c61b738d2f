// MP4 video through libavformat and libx264 (encoded on a thread of its own), the readers that
// decode it back, and PNG pictures through libavcodec's PNG codec (docs/rendering.md).

#include "rubicon/render/video_writer.hpp"

#include <fmt/format.h>

#include <array>
#include <condition_variable>
#include <cstdarg>
#include <cstring>
#include <deque>
#include <mutex>
#include <new>
#include <string_view>
#include <system_error>
#include <thread>
#include <vector>

extern "C" {
#include <libavutil/error.h>
#include <libavutil/opt.h>
}

#include "libav.hpp"

#include "rubicon/render/render_error.hpp"

namespace rubicon::render {
namespace fs = std::filesystem;

namespace {

// libav writes to stderr by default, which breaks the command's progress bar. Its messages are
// swallowed instead; the last error a thread saw is kept so that a RenderError can repeat it.
thread_local std::string lastLibavError;

void keepLibavErrors(void* context, int level, const char* format, va_list arguments) {
    if (level > AV_LOG_ERROR) return;
    std::array<char, 1024> line{};
    int printPrefix = 0;  // "[libx264 @ 0x...]" means nothing to the user
    libav().av_log_format_line2(context, level, format, arguments, line.data(), static_cast<int>(line.size()), &printPrefix);
    std::string_view text(line.data());
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '.')) text.remove_suffix(1);
    if (!text.empty()) lastLibavError = std::string(text);
}

void quietLibav() {
    static std::once_flag once;
    std::call_once(once, [] { libav().av_log_set_callback(keepLibavErrors); });
}

std::string errorText(int code) {
    std::array<char, AV_ERROR_MAX_STRING_SIZE> text{};
    libav().av_strerror(code, text.data(), text.size());
    return text.data();
}

// What libav said last on this thread, else the error code's text.
std::string libavSays(int code) {
    std::string said = lastLibavError.empty() ? errorText(code) : lastLibavError;
    lastLibavError.clear();
    return said;
}

// libav reads "name:rest" as a protocol ("http:", "pipe:"); the file protocol keeps a path a path.
std::string fileUrl(const fs::path& file) { return "file:" + file.string(); }

struct FreeCodec {
    void operator()(AVCodecContext* codec) const { libav().avcodec_free_context(&codec); }
};
struct FreeFrame {
    void operator()(AVFrame* frame) const { libav().av_frame_free(&frame); }
};
struct FreePacket {
    void operator()(AVPacket* packet) const { libav().av_packet_free(&packet); }
};
struct FreeScaler {
    void operator()(SwsContext* scaler) const { libav().sws_freeContext(scaler); }
};
struct CloseInput {
    void operator()(AVFormatContext* input) const { libav().avformat_close_input(&input); }
};
struct CloseOutput {
    void operator()(AVFormatContext* output) const {
        if (output->pb) libav().avio_closep(&output->pb);
        libav().avformat_free_context(output);
    }
};
using CodecPtr = std::unique_ptr<AVCodecContext, FreeCodec>;
using FramePtr = std::unique_ptr<AVFrame, FreeFrame>;
using PacketPtr = std::unique_ptr<AVPacket, FreePacket>;
using ScalerPtr = std::unique_ptr<SwsContext, FreeScaler>;
using InputPtr = std::unique_ptr<AVFormatContext, CloseInput>;
using OutputPtr = std::unique_ptr<AVFormatContext, CloseOutput>;

struct Options {
    AVDictionary* entries = nullptr;
    Options() = default;
    Options(const Options&) = delete;
    Options& operator=(const Options&) = delete;
    ~Options() { libav().av_dict_free(&entries); }
    void set(const char* key, const std::string& value) { libav().av_dict_set(&entries, key, value.c_str(), 0); }
};

template <class T>
T* allocated(T* pointer) {
    if (!pointer) throw std::bad_alloc();
    return pointer;
}

FramePtr newFrame() { return FramePtr(allocated(libav().av_frame_alloc())); }
PacketPtr newPacket() { return PacketPtr(allocated(libav().av_packet_alloc())); }

std::size_t rgbBytes(int width, int height) { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3; }

void checkPicture(const Image& image, std::string_view what) {
    if (image.width <= 0 || image.height <= 0)
        throw RenderError(fmt::format("an empty picture ({}x{}) cannot be {}", image.width, image.height, what));
    if (image.rgb.size() != rgbBytes(image.width, image.height))
        throw RenderError(fmt::format("a {}x{} picture holds {} bytes of pixels instead of {}", image.width, image.height, image.rgb.size(),
                                      rgbBytes(image.width, image.height)));
}

constexpr std::array<std::string_view, 10> x264Presets = {"ultrafast", "superfast", "veryfast", "faster",   "fast",
                                                          "medium",    "slow",      "slower",   "veryslow", "placebo"};

void checkOptions(const VideoOptions& options) {
    if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192 || options.width % 2 != 0 ||
        options.height % 2 != 0)
        throw RenderError(fmt::format("a video's width and height must be even numbers from 16 to 8192 (got {}x{})", options.width, options.height));
    if (options.fps <= 0 || options.fps > 1000)
        throw RenderError(fmt::format("a video's frame rate must be from 1 to 1000 frames a second (got {})", options.fps));
    if (options.crf < 0 || options.crf > 51) throw RenderError(fmt::format("the video quality (crf) must be from 0 to 51 (got {})", options.crf));
    if (options.threads < 1 || options.threads > 64)
        throw RenderError(
            fmt::format("the encoder's threads must be from 1 to 64 (got {}): the video's bytes depend on them, so they are "
                        "never left to the machine",
                        options.threads));
    bool known = false;
    for (std::string_view preset : x264Presets) known = known || preset == options.preset;
    if (!known) throw RenderError(fmt::format("'{}' is not a libx264 preset ({})", options.preset, fmt::join(x264Presets, ", ")));
}

// Frames are tagged and converted as BT.709 (limited range), what players assume for HD video;
// untagged, some would show SD's BT.601 colours on HD frames and others not.
void useBt709(SwsContext* scaler, bool toYuv) {
    const int* bt709 = libav().sws_getCoefficients(SWS_CS_ITU709);
    if (toYuv) libav().sws_setColorspaceDetails(scaler, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
    else libav().sws_setColorspaceDetails(scaler, bt709, 0, bt709, 1, 0, 1 << 16, 1 << 16);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Writing

struct VideoWriter::Impl {
    // Enough to absorb the jitter between rendering and encoding times; libx264 keeps its own
    // look-ahead, so more would only hold memory (2.7 MB a 720p frame).
    static constexpr std::size_t framesWaitingAtMost = 3;

    fs::path file;
    VideoOptions options;
    OutputPtr muxer;
    CodecPtr encoder;
    AVStream* stream = nullptr;
    ScalerPtr toYuv;
    FramePtr picture;
    PacketPtr packet;
    std::int64_t accepted = 0;  // frames taken by write()
    std::int64_t encoded = 0;   // the encoder thread's
    bool finished = false;

    enum class Stop : unsigned char { no, finish, abandon };
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<Image> waiting;
    std::vector<Image> spare;  // buffers the encoder is done with, for write() to reuse
    Stop stop = Stop::no;
    std::string failure;  // the encoder thread's RenderError, passed on to the caller
    std::thread thread;

    void open();
    void encodeFrames();
    void encode(const Image& frame);
    void sendPackets();
    void stopThread(Stop how);
    // Only a plain file: the path may have been a device such as /dev/null.
    void removeFile() noexcept {
        std::error_code ignored;
        if (fs::is_regular_file(file, ignored)) fs::remove(file, ignored);
    }
};

void VideoWriter::Impl::open() {
    const AVCodec* x264 = libav().avcodec_find_encoder_by_name("libx264");
    if (!x264) throw RenderError("no H.264 encoder in this FFmpeg (Debian's libavcodec59 has libx264)");

    const std::string url = fileUrl(file);
    AVFormatContext* output = nullptr;
    if (int code = libav().avformat_alloc_output_context2(&output, nullptr, "mp4", url.c_str()); code < 0)
        throw RenderError(fmt::format("no MP4 writer in this FFmpeg: {}", libavSays(code)));
    muxer.reset(output);

    encoder.reset(allocated(libav().avcodec_alloc_context3(x264)));
    encoder->width = options.width;
    encoder->height = options.height;
    encoder->pix_fmt = AV_PIX_FMT_YUV420P;
    encoder->time_base = AVRational{1, options.fps};
    encoder->framerate = AVRational{options.fps, 1};
    encoder->thread_count = options.threads;
    encoder->color_range = AVCOL_RANGE_MPEG;
    encoder->color_primaries = AVCOL_PRI_BT709;
    encoder->color_trc = AVCOL_TRC_BT709;
    encoder->colorspace = AVCOL_SPC_BT709;
    // MP4 keeps the sequence headers once, in the track's description, not before each key frame.
    if (muxer->oformat->flags & AVFMT_GLOBALHEADER) encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    Options encoderOptions;
    encoderOptions.set("preset", options.preset);
    encoderOptions.set("crf", std::to_string(options.crf));
    lastLibavError.clear();
    if (int code = libav().avcodec_open2(encoder.get(), x264, &encoderOptions.entries); code < 0)
        throw RenderError(fmt::format("libx264 cannot encode a {}x{} video at {} fps with preset {}: {}", options.width, options.height, options.fps,
                                      options.preset, libavSays(code)));

    stream = allocated(libav().avformat_new_stream(muxer.get(), nullptr));
    if (int code = libav().avcodec_parameters_from_context(stream->codecpar, encoder.get()); code < 0)
        throw RenderError(fmt::format("cannot describe the video stream of '{}': {}", file.string(), libavSays(code)));
    stream->time_base = encoder->time_base;  // a hint: the muxer picks its own
    stream->avg_frame_rate = encoder->framerate;

    lastLibavError.clear();
    if (int code = libav().avio_open(&muxer->pb, url.c_str(), AVIO_FLAG_WRITE); code < 0)
        throw RenderError(fmt::format("cannot write '{}': {}", file.string(), errorText(code)));
    try {
        Options muxerOptions;
        // The index (moov) first, so that a player or a browser can start before the whole file is in.
        muxerOptions.set("movflags", "+faststart");
        if (int code = libav().avformat_write_header(muxer.get(), &muxerOptions.entries); code < 0)
            throw RenderError(fmt::format("cannot write '{}': {}", file.string(), libavSays(code)));

        toYuv.reset(libav().sws_getContext(options.width, options.height, AV_PIX_FMT_RGB24, options.width, options.height, AV_PIX_FMT_YUV420P,
                                           SWS_BILINEAR, nullptr, nullptr, nullptr));
        if (!toYuv) throw RenderError("libswscale cannot convert RGB to yuv420p");
        useBt709(toYuv.get(), true);
        picture = newFrame();
        picture->format = AV_PIX_FMT_YUV420P;
        picture->width = options.width;
        picture->height = options.height;
        if (int code = libav().av_frame_get_buffer(picture.get(), 0); code < 0) throw std::bad_alloc();
        packet = newPacket();
    } catch (...) {
        muxer.reset();
        removeFile();
        throw;
    }
}

void VideoWriter::Impl::encode(const Image& frame) {
    if (int code = libav().av_frame_make_writable(picture.get()); code < 0) throw std::bad_alloc();
    const std::uint8_t* const rows[1] = {frame.rgb.data()};
    const int rowBytes[1] = {frame.width * 3};
    libav().sws_scale(toYuv.get(), rows, rowBytes, 0, frame.height, picture->data, picture->linesize);
    picture->pts = encoded;
    if (int code = libav().avcodec_send_frame(encoder.get(), picture.get()); code < 0)
        throw RenderError(fmt::format("cannot encode frame {} of '{}': {}", encoded, file.string(), libavSays(code)));
    ++encoded;
    sendPackets();
}

void VideoWriter::Impl::sendPackets() {
    for (;;) {
        const int received = libav().avcodec_receive_packet(encoder.get(), packet.get());
        if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
        if (received < 0) throw RenderError(fmt::format("cannot encode '{}': {}", file.string(), libavSays(received)));
        // libx264 leaves the duration out; without it the last frame would have none.
        packet->duration = 1;
        libav().av_packet_rescale_ts(packet.get(), encoder->time_base, stream->time_base);
        packet->stream_index = stream->index;
        if (int code = libav().av_interleaved_write_frame(muxer.get(), packet.get()); code < 0)
            throw RenderError(fmt::format("cannot write '{}': {}", file.string(), libavSays(code)));
    }
}

// The encoder thread: frames from the queue until finish() or the destructor says stop.
void VideoWriter::Impl::encodeFrames() {
    try {
        for (;;) {
            Image frame;
            {
                std::unique_lock lock(mutex);
                changed.wait(lock, [this] { return !waiting.empty() || stop != Stop::no; });
                if (stop == Stop::abandon) return;
                if (waiting.empty()) break;
                frame = std::move(waiting.front());
                waiting.pop_front();
            }
            changed.notify_all();
            encode(frame);
            std::lock_guard lock(mutex);
            spare.push_back(std::move(frame));
        }
        if (int code = libav().avcodec_send_frame(encoder.get(), nullptr); code < 0)
            throw RenderError(fmt::format("cannot finish encoding '{}': {}", file.string(), libavSays(code)));
        sendPackets();
    } catch (const std::exception& error) {
        std::lock_guard lock(mutex);
        failure = error.what();
        if (dynamic_cast<const std::bad_alloc*>(&error)) failure = fmt::format("out of memory encoding '{}'", file.string());
        waiting.clear();
        changed.notify_all();
    }
}

void VideoWriter::Impl::stopThread(Stop how) {
    {
        std::lock_guard lock(mutex);
        stop = how;
    }
    changed.notify_all();
    if (thread.joinable()) thread.join();
}

VideoWriter::VideoWriter(const fs::path& file, const VideoOptions& options) : impl_(std::make_unique<Impl>()) {
    quietLibav();
    checkOptions(options);
    impl_->file = file;
    impl_->options = options;
    impl_->open();
    try {
        impl_->thread = std::thread([impl = impl_.get()] { impl->encodeFrames(); });
    } catch (...) {
        impl_->muxer.reset();
        impl_->removeFile();
        throw;
    }
}

VideoWriter::~VideoWriter() {
    if (impl_->finished) return;
    impl_->stopThread(Impl::Stop::abandon);
    impl_->muxer.reset();  // closes the file without its index
    if (impl_->accepted == 0) impl_->removeFile();
}

void VideoWriter::write(const Image& frame) {
    Impl& video = *impl_;
    if (frame.width != video.options.width || frame.height != video.options.height)
        throw RenderError(fmt::format("a frame of {}x{} for a {}x{} video", frame.width, frame.height, video.options.width, video.options.height));
    checkPicture(frame, "a video frame");
    if (video.finished) throw RenderError(fmt::format("'{}' is finished: no more frames can be written to it", video.file.string()));

    Image copy;
    {
        std::unique_lock lock(video.mutex);
        video.changed.wait(lock, [&video] { return video.waiting.size() < Impl::framesWaitingAtMost || !video.failure.empty(); });
        if (!video.failure.empty()) throw RenderError(video.failure);
        if (!video.spare.empty()) {
            copy = std::move(video.spare.back());
            video.spare.pop_back();
        }
    }
    // Copied outside the lock, so that the encoder thread can take the next frame meanwhile.
    copy.width = frame.width;
    copy.height = frame.height;
    copy.rgb.assign(frame.rgb.begin(), frame.rgb.end());
    {
        std::lock_guard lock(video.mutex);
        video.waiting.push_back(std::move(copy));
    }
    video.changed.notify_all();
    ++video.accepted;
}

void VideoWriter::finish() {
    Impl& video = *impl_;
    if (video.finished) return;
    video.finished = true;
    video.stopThread(Impl::Stop::finish);
    if (!video.failure.empty()) throw RenderError(video.failure);
    lastLibavError.clear();
    // With faststart the muxer now moves the index before the frames, rewriting the file once.
    if (int code = libav().av_write_trailer(video.muxer.get()); code < 0)
        throw RenderError(fmt::format("cannot write '{}': {}", video.file.string(), libavSays(code)));
    if (int code = libav().avio_closep(&video.muxer->pb); code < 0)
        throw RenderError(fmt::format("cannot write '{}': {}", video.file.string(), errorText(code)));
    video.muxer.reset();
}

std::int64_t VideoWriter::framesWritten() const { return impl_->accepted; }

// ---------------------------------------------------------------------------------------------
// Reading

namespace {

// A video file's frames, decoded in presentation order.
class VideoDecoder {
public:
    explicit VideoDecoder(const fs::path& file) : file_(file) {
        quietLibav();
        const std::string url = fileUrl(file);
        AVFormatContext* input = nullptr;
        lastLibavError.clear();
        if (int code = libav().avformat_open_input(&input, url.c_str(), nullptr, nullptr); code < 0)
            throw RenderError(fmt::format("cannot read '{}': {}", file.string(), errorText(code)));
        container_.reset(input);
        if (int code = libav().avformat_find_stream_info(input, nullptr); code < 0)
            throw RenderError(fmt::format("cannot read '{}': {}", file.string(), libavSays(code)));
        const AVCodec* codec = nullptr;
        const int index = libav().av_find_best_stream(input, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
        if (index < 0) throw RenderError(fmt::format("'{}' holds no video that this FFmpeg can decode", file.string()));
        stream_ = input->streams[index];
        decoder_.reset(allocated(libav().avcodec_alloc_context3(codec)));
        if (int code = libav().avcodec_parameters_to_context(decoder_.get(), stream_->codecpar); code < 0)
            throw RenderError(fmt::format("cannot decode '{}': {}", file.string(), libavSays(code)));
        if (int code = libav().avcodec_open2(decoder_.get(), codec, nullptr); code < 0)
            throw RenderError(fmt::format("cannot decode '{}': {}", file.string(), libavSays(code)));
        packet_ = newPacket();
    }

    const AVFormatContext& container() const { return *container_; }
    const AVStream& stream() const { return *stream_; }

    // The next frame into `frame`; false after the last.
    bool next(AVFrame* frame) {
        for (;;) {
            const int received = libav().avcodec_receive_frame(decoder_.get(), frame);
            if (received == 0) return true;
            if (received == AVERROR_EOF) return false;
            if (received != AVERROR(EAGAIN)) throw RenderError(fmt::format("cannot decode '{}': {}", file_.string(), libavSays(received)));
            const int read = libav().av_read_frame(container_.get(), packet_.get());
            if (read == AVERROR_EOF) {
                libav().avcodec_send_packet(decoder_.get(), nullptr);  // drain the frames the decoder holds back
                continue;
            }
            if (read < 0) throw RenderError(fmt::format("cannot read '{}': {}", file_.string(), libavSays(read)));
            const int sent = packet_->stream_index == stream_->index ? libav().avcodec_send_packet(decoder_.get(), packet_.get()) : 0;
            libav().av_packet_unref(packet_.get());
            if (sent < 0) throw RenderError(fmt::format("cannot decode '{}': {}", file_.string(), libavSays(sent)));
        }
    }

private:
    fs::path file_;
    InputPtr container_;
    AVStream* stream_ = nullptr;
    CodecPtr decoder_;
    PacketPtr packet_;
};

// A decoded picture as RGB, in the colours its tags say.
Image toRgb(const AVFrame& frame) {
    Image image(frame.width, frame.height);
    const auto format = static_cast<AVPixelFormat>(frame.format);
    if (format == AV_PIX_FMT_RGB24) {
        // Copied, not converted, so that a PNG comes back exactly.
        const auto rowBytes = rgbBytes(frame.width, 1);
        for (int y = 0; y < frame.height; ++y)
            std::memcpy(image.pixel(0, y), frame.data[0] + static_cast<std::ptrdiff_t>(y) * frame.linesize[0], rowBytes);
        return image;
    }
    ScalerPtr scaler(libav().sws_getContext(frame.width, frame.height, format, frame.width, frame.height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr,
                                            nullptr, nullptr));
    if (!scaler) throw RenderError(fmt::format("libswscale cannot convert {} to RGB", libav().av_get_pix_fmt_name(format)));
    if (frame.colorspace == AVCOL_SPC_BT709) useBt709(scaler.get(), false);
    std::uint8_t* const rows[1] = {image.rgb.data()};
    const int rowBytes[1] = {frame.width * 3};
    libav().sws_scale(scaler.get(), frame.data, frame.linesize, 0, frame.height, rows, rowBytes);
    return image;
}

}  // namespace

VideoInfo readVideoInfo(const fs::path& file) {
    VideoDecoder video(file);
    const AVCodecParameters& parameters = *video.stream().codecpar;
    VideoInfo info;
    info.codec = libav().avcodec_get_name(parameters.codec_id);
    const char* pixelFormat = libav().av_get_pix_fmt_name(static_cast<AVPixelFormat>(parameters.format));
    info.pixelFormat = pixelFormat ? pixelFormat : "unknown";
    info.width = parameters.width;
    info.height = parameters.height;
    if (video.container().duration != AV_NOPTS_VALUE) info.duration = static_cast<double>(video.container().duration) / AV_TIME_BASE;
    else if (video.stream().duration != AV_NOPTS_VALUE)
        info.duration = static_cast<double>(video.stream().duration) * av_q2d(video.stream().time_base);
    const AVRational rate = video.stream().avg_frame_rate.num > 0 ? video.stream().avg_frame_rate : video.stream().r_frame_rate;
    if (rate.num > 0 && rate.den > 0) info.fps = av_q2d(rate);
    FramePtr frame = newFrame();
    while (video.next(frame.get())) {
        ++info.frames;
        libav().av_frame_unref(frame.get());
    }
    return info;
}

Image readVideoFrame(const fs::path& file, std::int64_t index) {
    if (index < 0) throw RenderError(fmt::format("there is no frame {} in a video: the first is 0", index));
    VideoDecoder video(file);
    FramePtr frame = newFrame();
    for (std::int64_t k = 0; video.next(frame.get()); ++k) {
        if (k == index) return toRgb(*frame);
        libav().av_frame_unref(frame.get());
    }
    throw RenderError(fmt::format("'{}' has no frame {}: it is shorter", file.string(), index));
}

// ---------------------------------------------------------------------------------------------
// PNG

std::string encodePng(const Image& image) {
    quietLibav();
    checkPicture(image, "a PNG");
    const AVCodec* png = libav().avcodec_find_encoder(AV_CODEC_ID_PNG);
    if (!png) throw RenderError("no PNG encoder in this FFmpeg");
    CodecPtr encoder(allocated(libav().avcodec_alloc_context3(png)));
    encoder->width = image.width;
    encoder->height = image.height;
    encoder->pix_fmt = AV_PIX_FMT_RGB24;
    encoder->time_base = AVRational{1, 1};  // one picture, but an encoder must have one
    encoder->thread_count = 1;
    Options pngOptions;
    // Rendered pictures are flat areas and straight edges, which Paeth prediction packs best
    // for its cost (docs/rendering.md).
    pngOptions.set("pred", "paeth");
    if (int code = libav().avcodec_open2(encoder.get(), png, &pngOptions.entries); code < 0)
        throw RenderError(fmt::format("cannot encode a {}x{} PNG: {}", image.width, image.height, libavSays(code)));

    FramePtr frame = newFrame();
    frame->format = AV_PIX_FMT_RGB24;
    frame->width = image.width;
    frame->height = image.height;
    if (int code = libav().av_frame_get_buffer(frame.get(), 0); code < 0) throw std::bad_alloc();
    const auto rowBytes = rgbBytes(image.width, 1);
    for (int y = 0; y < image.height; ++y)
        std::memcpy(frame->data[0] + static_cast<std::ptrdiff_t>(y) * frame->linesize[0], image.pixel(0, y), rowBytes);

    PacketPtr packet = newPacket();
    int code = libav().avcodec_send_frame(encoder.get(), frame.get());
    if (code >= 0) code = libav().avcodec_receive_packet(encoder.get(), packet.get());
    if (code < 0) throw RenderError(fmt::format("cannot encode a {}x{} PNG: {}", image.width, image.height, libavSays(code)));
    return {reinterpret_cast<const char*>(packet->data), static_cast<std::size_t>(packet->size)};
}

Image decodePng(const std::string& bytes) {
    quietLibav();
    static constexpr std::string_view signature = "\x89PNG\r\n\x1a\n";
    if (bytes.size() < signature.size() || std::string_view(bytes).substr(0, signature.size()) != signature)
        throw RenderError("not a PNG picture: it does not start with PNG's signature");
    if (bytes.size() > static_cast<std::size_t>(INT32_MAX) - AV_INPUT_BUFFER_PADDING_SIZE)
        throw RenderError(fmt::format("a PNG picture of {} bytes is too big", bytes.size()));
    const AVCodec* png = libav().avcodec_find_decoder(AV_CODEC_ID_PNG);
    if (!png) throw RenderError("no PNG decoder in this FFmpeg");
    CodecPtr decoder(allocated(libav().avcodec_alloc_context3(png)));
    decoder->thread_count = 1;
    // A damaged picture is an error, not a picture with a grey bottom.
    decoder->err_recognition = AV_EF_CRCCHECK | AV_EF_BITSTREAM | AV_EF_EXPLODE;
    if (int code = libav().avcodec_open2(decoder.get(), png, nullptr); code < 0)
        throw RenderError(fmt::format("cannot decode a PNG: {}", libavSays(code)));

    PacketPtr packet = newPacket();
    if (int code = libav().av_new_packet(packet.get(), static_cast<int>(bytes.size())); code < 0) throw std::bad_alloc();
    std::memcpy(packet->data, bytes.data(), bytes.size());
    FramePtr frame = newFrame();
    lastLibavError.clear();
    int code = libav().avcodec_send_packet(decoder.get(), packet.get());
    if (code >= 0) code = libav().avcodec_receive_frame(decoder.get(), frame.get());
    if (code == AVERROR(EAGAIN)) {
        libav().avcodec_send_packet(decoder.get(), nullptr);
        code = libav().avcodec_receive_frame(decoder.get(), frame.get());
    }
    if (code < 0) throw RenderError(fmt::format("not a PNG picture that can be read: {}", libavSays(code)));
    if (frame->decode_error_flags != 0 || (frame->flags & AV_FRAME_FLAG_CORRUPT))
        throw RenderError("not a PNG picture that can be read: it is damaged");
    return toRgb(*frame);
}

}  // namespace rubicon::render
