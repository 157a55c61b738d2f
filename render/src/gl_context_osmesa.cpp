// OSMesa: Mesa drawing into memory the context owns, with no display, window or GPU.
// <GL/glcorearb.h> (in gl_functions.hpp) first: osmesa.h brings <GL/gl.h>, which would hide
// glcorearb.h's OpenGL 1.1 pointer types behind its own version macros.
#include "gl_functions.hpp"

#include <GL/osmesa.h>
#include <fmt/format.h>

#include <cstdint>
#include <vector>

#include "gl_backends.hpp"

namespace rubicon::render {

namespace {

void* osmesaProcAddress(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OsmesaContext final : public GlContext {
public:
    OsmesaContext(int width, int height)
        : GlContext(width, height), pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) {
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
        context_ = OSMesaCreateContextAttribs(attributes, nullptr);
        if (context_ == nullptr)
            throw RenderError("OSMesa could not create an OpenGL 3.3 core context (libosmesa6 from Mesa 22 or later "
                              "gives one on llvmpipe)");
        try {
            makeCurrent();
            gl_ = std::make_unique<GlFunctions>(&osmesaProcAddress, "OSMesa");
        } catch (...) {
            stopBeingCurrent();
            OSMesaDestroyContext(context_);
            throw;
        }
    }

    ~OsmesaContext() override {
        stopBeingCurrent();
        OSMesaDestroyContext(context_);
    }

    std::string_view backend() const override { return "osmesa"; }

private:
    void bind() const override {
        // OSMesa takes the buffer as non-const memory it draws into; it is this object's own.
        void* buffer = const_cast<std::uint8_t*>(pixels_.data());
        if (!OSMesaMakeCurrent(context_, buffer, GL_UNSIGNED_BYTE, width_, height_))
            throw RenderError(fmt::format("OSMesa could not make its context current on a {} x {} buffer", width_, height_));
    }

    void release() const override { OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0); }

    std::vector<std::uint8_t> pixels_;  // RGBA, bottom row first
    OSMesaContext context_ = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> createOsmesaContext(int width, int height) { return std::make_unique<OsmesaContext>(width, height); }

}  // namespace rubicon::render
