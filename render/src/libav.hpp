// FFmpeg's libraries (libavutil, libavcodec, libavformat, libswscale), opened the first time a
// video or a PNG is written or read, not linked: they bring libx264 and every codec libavcodec is
// built with, 28 MB resident and a tenth of a second at every start of every command, which most
// commands (simulate without --video, check, validate, compare) never use (docs/rendering.md).
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

namespace rubicon::render {

// Every FFmpeg function rubicon calls (the inline ones, av_q2d and the like, need no library).
// (A list clang-format would not keep in rows.)
// clang-format off
#define RUBICON_LIBAV_FUNCTIONS(X)                                                                                     \
    X(av_dict_free) X(av_dict_set) X(av_find_best_stream) X(av_frame_alloc) X(av_frame_free) X(av_frame_get_buffer)   \
    X(av_frame_make_writable) X(av_frame_unref) X(av_get_pix_fmt_name) X(av_interleaved_write_frame)                 \
    X(av_log_format_line2) X(av_log_set_callback) X(av_new_packet) X(av_packet_alloc) X(av_packet_free)               \
    X(av_packet_rescale_ts) X(av_packet_unref) X(av_read_frame) X(av_strerror) X(av_write_trailer)                    \
    X(avcodec_alloc_context3) X(avcodec_find_decoder) X(avcodec_find_encoder) X(avcodec_find_encoder_by_name)         \
    X(avcodec_free_context) X(avcodec_get_name) X(avcodec_open2) X(avcodec_parameters_from_context)                   \
    X(avcodec_parameters_to_context) X(avcodec_receive_frame) X(avcodec_receive_packet) X(avcodec_send_frame)         \
    X(avcodec_send_packet) X(avformat_alloc_output_context2) X(avformat_close_input) X(avformat_find_stream_info)     \
    X(avformat_free_context) X(avformat_new_stream) X(avformat_open_input) X(avformat_write_header) X(avio_closep)    \
    X(avio_open) X(sws_freeContext) X(sws_getCoefficients) X(sws_getContext) X(sws_scale) X(sws_setColorspaceDetails)
// clang-format on

// The functions, each a member of the function's own name: `libav().avcodec_open2(...)`.
struct Libav {
#define RUBICON_LIBAV_MEMBER(name) decltype(&::name) name = nullptr;
    RUBICON_LIBAV_FUNCTIONS(RUBICON_LIBAV_MEMBER)
#undef RUBICON_LIBAV_MEMBER
};

// Opens the libraries the first time it is called (by any thread); throws RenderError, with what
// is missing, where they cannot be opened. They stay loaded until exit.
const Libav& libav();

}  // namespace rubicon::render
