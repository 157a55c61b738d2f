// Opening FFmpeg's libraries at run time (libav.hpp says why).
#include "libav.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <array>
#include <string>

extern "C" {
#include <libavcodec/version_major.h>
#include <libavformat/version_major.h>
#include <libavutil/version.h>
#include <libswscale/version_major.h>
}

#include "rubicon/render/render_error.hpp"

namespace rubicon::render {

namespace {

// The versions rubicon was compiled against: another major version has another ABI.
const std::array<std::string, 4> kSonames{
    fmt::format("libavutil.so.{}", LIBAVUTIL_VERSION_MAJOR), fmt::format("libswscale.so.{}", LIBSWSCALE_VERSION_MAJOR),
    fmt::format("libavcodec.so.{}", LIBAVCODEC_VERSION_MAJOR), fmt::format("libavformat.so.{}", LIBAVFORMAT_VERSION_MAJOR)};

Libav open() {
    std::array<void*, kSonames.size()> libraries{};
    for (std::size_t i = 0; i < kSonames.size(); ++i) {
        libraries[i] = dlopen(kSonames[i].c_str(), RTLD_NOW | RTLD_LOCAL);
        if (libraries[i] == nullptr) {
            const char* why = dlerror();
            throw RenderError(
                fmt::format("FFmpeg's {} could not be opened ({}): rubicon writes video and PNG through "
                            "it (Debian 12's packages libavcodec59, libavformat59, libavutil57, libswscale6)",
                            kSonames[i], why != nullptr ? why : "not found"));
        }
    }
    auto find = [&](const char* name) {
        for (void* library : libraries)
            if (void* address = dlsym(library, name)) return address;
        throw RenderError(fmt::format("FFmpeg's libraries have no function {}: they are not the FFmpeg 5 rubicon was built for", name));
    };
    Libav lib;
#define RUBICON_LIBAV_BIND(name) lib.name = reinterpret_cast<decltype(lib.name)>(find(#name));
    RUBICON_LIBAV_FUNCTIONS(RUBICON_LIBAV_BIND)
#undef RUBICON_LIBAV_BIND
    return lib;
}

}  // namespace

const Libav& libav() {
    static const Libav lib = open();  // a failed opening is tried again by the next call
    return lib;
}

}  // namespace rubicon::render
