// The offscreen context's backend-independent half: choosing a backend, what it reports, and
// reading the picture back.
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <string>

#include "gl_backends.hpp"
#include "gl_functions.hpp"

namespace rubicon::render {

namespace {

// GL's current context is per thread, and so is this record of which of ours it is.
thread_local const GlContext* currentContext = nullptr;

std::unique_ptr<GlContext> createChosen(int width, int height) {
    if (const char* chosen = std::getenv("RUBICON_GL"); chosen != nullptr && *chosen != '\0') {
        const std::string name = chosen;
        if (name == "osmesa") return createOsmesaContext(width, height);
        if (name == "egl") return createEglContext(width, height);
        throw RenderError(
            fmt::format("RUBICON_GL is '{}': it names the offscreen OpenGL backend, 'osmesa' or 'egl' "
                        "(or leave it unset to try OSMesa, then EGL)",
                        name));
    }
    // OSMesa first: it needs nothing but a library. Mesa 25.1 removed it, and EGL takes over.
    try {
        return createOsmesaContext(width, height);
    } catch (const RenderError& osmesa) {
        try {
            return createEglContext(width, height);
        } catch (const RenderError& egl) {
            throw RenderError(fmt::format("no offscreen OpenGL context could be made. {} And: {}", osmesa.what(), egl.what()));
        }
    }
}

}  // namespace

GlContext::GlContext(int width, int height) : width_(width), height_(height) {
    const auto fits = [](int size) { return size >= 16 && size <= 4096 && size % 2 == 0; };
    if (!fits(width) || !fits(height))
        throw RenderError(
            fmt::format("a picture of {} x {} pixels cannot be drawn: width and height must be even and "
                        "from 16 to 4096 (the video encoder needs even sizes)",
                        width, height));
}

GlContext::~GlContext() = default;

std::unique_ptr<GlContext> GlContext::create(GlBackend backend, int width, int height) {
    switch (backend) {
        case GlBackend::osmesa: return createOsmesaContext(width, height);
        case GlBackend::egl: return createEglContext(width, height);
        case GlBackend::automatic: break;
    }
    return createChosen(width, height);
}

void GlContext::makeCurrent() const {
    if (currentContext == this) return;
    // Release first: OSMesa and EGL share Mesa's dispatch, and a context made current over
    // another backend's may find stale state.
    if (currentContext != nullptr) currentContext->release();
    currentContext = nullptr;
    bind();
    currentContext = this;
}

void GlContext::stopBeingCurrent() const {
    if (currentContext != this) return;
    release();
    currentContext = nullptr;
}

std::string GlContext::renderer() const {
    makeCurrent();
    const GLubyte* text = gl_->GetString(GL_RENDERER);
    return text == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(text));
}

std::string GlContext::version() const {
    makeCurrent();
    const GLubyte* text = gl_->GetString(GL_VERSION);
    return text == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(text));
}

void GlContext::readPixels(Image& into) const {
    makeCurrent();
    if (into.width != width_ || into.height != height_) into = Image(width_, height_);
    gl_->BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    gl_->PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_->ReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, into.rgb.data());
    // GL's row 0 is the bottom one; swapping rows in place keeps this free of allocation.
    const std::size_t row = static_cast<std::size_t>(width_) * 3;
    for (int top = 0, bottom = height_ - 1; top < bottom; ++top, --bottom)
        std::swap_ranges(into.rgb.begin() + static_cast<std::ptrdiff_t>(row * top), into.rgb.begin() + static_cast<std::ptrdiff_t>(row * (top + 1)),
                         into.rgb.begin() + static_cast<std::ptrdiff_t>(row * bottom));
}

}  // namespace rubicon::render
