#pragma once
// An offscreen OpenGL context behind a small seam: OSMesa, or EGL without a surface (rendering
// into a framebuffer object) where Mesa has no OSMesa. No X server and no GPU are needed
// (Mesa's llvmpipe). GL is reached only through the function table the context loads, never
// linked, because libOSMesa and libOpenGL export the same symbols (docs/rendering.md).

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rubicon/render/image.hpp"
#include "rubicon/render/render_error.hpp"

namespace rubicon::render {

struct GlFunctions;  // gl_functions.hpp (render-internal): the GL entry points the renderer uses

enum class GlBackend : unsigned char {
    automatic,  // the environment's RUBICON_GL (osmesa or egl) if set, else OSMesa, else EGL
    osmesa,
    egl,
};

class GlContext {
public:
    // A current OpenGL 3.3 core (or later) context drawing into a width x height colour and depth
    // buffer (both even and from 16 to 4096). Throws RenderError saying what failed.
    static std::unique_ptr<GlContext> create(GlBackend backend, int width, int height);
    virtual ~GlContext();
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    virtual std::string_view backend() const = 0;  // "osmesa" or "egl"
    std::string renderer() const;                  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version() const;                   // GL_VERSION
    int width() const { return width_; }
    int height() const { return height_; }
    const GlFunctions& gl() const { return *gl_; }

    // What was drawn, the top row first (GL's bottom-up rows flipped).
    void readPixels(Image& into) const;

    // Makes this the calling thread's current context, releasing the one that was (nothing to do
    // when this one already is). A process may hold contexts of both backends and GL calls go to
    // whichever is current, so the renderer calls this before it draws.
    void makeCurrent() const;
    // The framebuffer object to draw into and read from: 0 (the context's own buffer) for OSMesa,
    // the FBO of colour and depth renderbuffers for EGL.
    unsigned framebuffer() const { return framebuffer_; }

protected:
    GlContext(int width, int height);
    virtual void bind() const = 0;     // makes the backend's context current on this thread
    virtual void release() const = 0;  // leaves this thread with no current context
    // For a backend's destructor: releases this context if it is the current one.
    void stopBeingCurrent() const;

    int width_, height_;
    std::unique_ptr<GlFunctions> gl_;
    unsigned framebuffer_ = 0;
};

}  // namespace rubicon::render
