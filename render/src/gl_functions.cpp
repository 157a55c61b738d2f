// Fills the GL function table from a context's getProcAddress.
#include "gl_functions.hpp"

#include <fmt/format.h>

#include "rubicon/render/render_error.hpp"

namespace rubicon::render {

GlFunctions::GlFunctions(void* (*getProcAddress)(const char* name), const char* backend) {
    // The loader hands out untyped addresses; these casts are the one place they get their types.
#define RUBICON_GL_LOAD(type, name)                                                            \
    name = reinterpret_cast<type>(getProcAddress("gl" #name));                                 \
    if (name == nullptr)                                                                       \
        throw RenderError(                                                                     \
            fmt::format("{} has no OpenGL function gl{}: the renderer needs OpenGL 3.3 core; " \
                        "a Mesa with llvmpipe (libgl1-mesa-dri) provides it",                  \
                        backend, #name));
    RUBICON_GL_FUNCTIONS(RUBICON_GL_LOAD)
#undef RUBICON_GL_LOAD
}

}  // namespace rubicon::render
