// EGL on Mesa's surfaceless platform: a context with no window or pbuffer, drawing into a
// framebuffer object of its own. What stays when Mesa drops OSMesa (25.1).
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <fmt/format.h>

#include <cstring>
#include <mutex>

#include "gl_backends.hpp"
#include "gl_functions.hpp"

namespace rubicon::render {

namespace {

void* eglProcAddress(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

std::string eglFailure(const char* what) { return fmt::format("EGL could not {} (error 0x{:04x})", what, eglGetError()); }

bool hasExtension(const char* list, const char* name) {
    if (list == nullptr) return false;
    const std::size_t length = std::strlen(name);
    for (const char* at = std::strstr(list, name); at != nullptr; at = std::strstr(at + length, name))
        if ((at == list || at[-1] == ' ') && (at[length] == ' ' || at[length] == '\0')) return true;
    return false;
}

// The surfaceless display is one per process: every context shares it, and the last one to go
// terminates it (eglTerminate would pull it from under the others).
class SurfacelessDisplay {
public:
    static EGLDisplay acquire() {
        std::lock_guard lock(mutex_);
        if (users_ == 0) {
            const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
            if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
                throw RenderError(
                    "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless): Mesa's EGL "
                    "(libegl-mesa0) provides it");
            auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
            if (getPlatformDisplay == nullptr) throw RenderError("EGL has no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)");
            EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
            if (display == EGL_NO_DISPLAY) throw RenderError(eglFailure("open Mesa's surfaceless display"));
            EGLint major = 0, minor = 0;
            if (!eglInitialize(display, &major, &minor)) throw RenderError(eglFailure("initialise Mesa's surfaceless display"));
            display_ = display;
        }
        ++users_;
        return display_;
    }

    static void release() {
        std::lock_guard lock(mutex_);
        if (--users_ == 0) {
            eglTerminate(display_);
            display_ = EGL_NO_DISPLAY;
        }
    }

private:
    static inline std::mutex mutex_;
    static inline int users_ = 0;
    static inline EGLDisplay display_ = EGL_NO_DISPLAY;
};

class EglContext final : public GlContext {
public:
    EglContext(int width, int height) : GlContext(width, height), display_(SurfacelessDisplay::acquire()) {
        try {
            create();
        } catch (...) {
            destroy();
            throw;
        }
    }

    ~EglContext() override { destroy(); }

    std::string_view backend() const override { return "egl"; }

private:
    void create() {
        if (!eglBindAPI(EGL_OPENGL_API)) throw RenderError(eglFailure("select desktop OpenGL (eglBindAPI)"));
        // No surface is ever made, so any surface type will do.
        const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint configs = 0;
        if (!eglChooseConfig(display_, configAttributes, &config, 1, &configs) || configs == 0)
            throw RenderError(eglFailure("find a configuration for desktop OpenGL"));
        const EGLint contextAttributes[] = {
            EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
            EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttributes);
        if (context_ == EGL_NO_CONTEXT) throw RenderError(eglFailure("create an OpenGL 3.3 core context"));
        makeCurrent();
        gl_ = std::make_unique<GlFunctions>(&eglProcAddress, "EGL");

        const GlFunctions& gl = *gl_;
        gl.GenRenderbuffers(1, &colour_);
        gl.BindRenderbuffer(GL_RENDERBUFFER, colour_);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
        gl.GenRenderbuffers(1, &depth_);
        gl.BindRenderbuffer(GL_RENDERBUFFER, depth_);
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_, height_);
        gl.GenFramebuffers(1, &framebuffer_);
        gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
        gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
        if (const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER); status != GL_FRAMEBUFFER_COMPLETE)
            throw RenderError(fmt::format("EGL's context cannot draw into a {} x {} framebuffer object (status 0x{:04x})", width_, height_, status));
    }

    void destroy() {
        if (context_ != EGL_NO_CONTEXT) {
            if (gl_ && framebuffer_ != 0) {
                makeCurrent();
                gl_->DeleteFramebuffers(1, &framebuffer_);
                gl_->DeleteRenderbuffers(1, &colour_);
                gl_->DeleteRenderbuffers(1, &depth_);
            }
            stopBeingCurrent();
            eglDestroyContext(display_, context_);
            context_ = EGL_NO_CONTEXT;
        }
        SurfacelessDisplay::release();
    }

    void bind() const override {
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw RenderError(eglFailure("make its context current without a surface (EGL_KHR_surfaceless_context)"));
    }

    void release() const override { eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }

    EGLDisplay display_;
    EGLContext context_ = EGL_NO_CONTEXT;
    GLuint colour_ = 0, depth_ = 0;
};

}  // namespace

std::unique_ptr<GlContext> createEglContext(int width, int height) { return std::make_unique<EglContext>(width, height); }

}  // namespace rubicon::render
