#pragma once
// The two offscreen context backends behind GlContext::create (each in its own file).

#include <memory>

#include "rubicon/render/gl_context.hpp"

namespace rubicon::render {

// OSMesa's core profile drawing into memory of its own. Throws RenderError if OSMesa cannot give
// OpenGL 3.3 core.
std::unique_ptr<GlContext> createOsmesaContext(int width, int height);
// EGL on Mesa's surfaceless platform: a context without a surface, drawing into a framebuffer
// object. Throws RenderError if there is no such platform or context.
std::unique_ptr<GlContext> createEglContext(int width, int height);

}  // namespace rubicon::render
