// OSMesa: Mesa drawing into memory the context owns, with no display, window or GPU.
// libOSMesa is opened when the first context is made, not linked: it brings Mesa's llvmpipe and
// LLVM, 52 MB and a tenth of a second at every start of every command, which most commands
// (simulate, check, validate, compare) never draw with; and a system without it (Mesa 25.1
// removed it) still runs rubicon, and draws through EGL.
// <GL/glcorearb.h> (in gl_functions.hpp) first: osmesa.h brings <GL/gl.h>, which would hide
// glcorearb.h's OpenGL 1.1 pointer types behind its own version macros.
#include "gl_functions.hpp"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdint>
#include <vector>

#include "gl_backends.hpp"

namespace rubicon::render {

namespace {

// The four functions of libOSMesa that rubicon calls. The library stays loaded until exit.
struct OsmesaLibrary {
    decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
};

constexpr const char* kOsmesaSoname = "libOSMesa.so.8";

template <typename Function>
void bindSymbol(void* library, const char* name, Function& function) {
    void* address = dlsym(library, name);
    if (address == nullptr)
        throw RenderError(fmt::format("{} has no function {}: it is not the OSMesa rubicon was built for (Mesa 22 or later)", kOsmesaSoname, name));
    function = reinterpret_cast<Function>(address);
}

OsmesaLibrary openOsmesa() {
    void* library = dlopen(kOsmesaSoname, RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
        const char* why = dlerror();
        throw RenderError(fmt::format("OSMesa is not installed ({}; Debian's package libosmesa6)", why != nullptr ? why : kOsmesaSoname));
    }
    OsmesaLibrary lib;
    bindSymbol(library, "OSMesaCreateContextAttribs", lib.createContextAttribs);
    bindSymbol(library, "OSMesaMakeCurrent", lib.makeCurrent);
    bindSymbol(library, "OSMesaDestroyContext", lib.destroyContext);
    bindSymbol(library, "OSMesaGetProcAddress", lib.getProcAddress);
    return lib;
}

// Opened once, by the first thread to make a context (a failed opening is tried again next time).
const OsmesaLibrary& osmesa() {
    static const OsmesaLibrary library = openOsmesa();
    return library;
}

void* osmesaProcAddress(const char* name) { return reinterpret_cast<void*>(osmesa().getProcAddress(name)); }

class OsmesaContext final : public GlContext {
public:
    OsmesaContext(int width, int height) : GlContext(width, height), pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
        const int attributes[] = {OSMESA_FORMAT,
                                  OSMESA_RGBA,
                                  OSMESA_DEPTH_BITS,
                                  24,
                                  OSMESA_STENCIL_BITS,
                                  0,
                                  OSMESA_ACCUM_BITS,
                                  0,
                                  OSMESA_PROFILE,
                                  OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION,
                                  3,
                                  OSMESA_CONTEXT_MINOR_VERSION,
                                  3,
                                  0};
        context_ = osmesa().createContextAttribs(attributes, nullptr);
        if (context_ == nullptr)
            throw RenderError(
                "OSMesa could not create an OpenGL 3.3 core context (libosmesa6 from Mesa 22 or later "
                "gives one on llvmpipe)");
        try {
            makeCurrent();
            gl_ = std::make_unique<GlFunctions>(&osmesaProcAddress, "OSMesa");
        } catch (...) {
            stopBeingCurrent();
            osmesa().destroyContext(context_);
            throw;
        }
    }

    ~OsmesaContext() override {
        stopBeingCurrent();
        osmesa().destroyContext(context_);
    }

    std::string_view backend() const override { return "osmesa"; }

private:
    void bind() const override {
        // OSMesa takes the buffer as non-const memory it draws into; it is this object's own.
        void* buffer = const_cast<std::uint8_t*>(pixels_.data());
        if (!osmesa().makeCurrent(context_, buffer, GL_UNSIGNED_BYTE, width_, height_))
            throw RenderError(fmt::format("OSMesa could not make its context current on a {} x {} buffer", width_, height_));
    }

    void release() const override { osmesa().makeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }

    std::vector<std::uint8_t> pixels_;  // RGBA, bottom row first
    OSMesaContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> createOsmesaContext(int width, int height) { return std::make_unique<OsmesaContext>(width, height); }

}  // namespace rubicon::render
