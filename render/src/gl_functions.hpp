#pragma once
// The OpenGL entry points the renderer uses, loaded from the context's getProcAddress rather than
// linked: libOSMesa and libOpenGL export the same GL symbols, so a binary that links GL would send
// OSMesa's calls to the wrong library (docs/rendering.md). Only what the renderer calls is here.

#include <GL/glcorearb.h>

namespace rubicon::render {

// X(type, name): each entry point as its <GL/glcorearb.h> pointer type and its name without "gl".
#define RUBICON_GL_FUNCTIONS(X)                                                \
    X(PFNGLGETSTRINGPROC, GetString)                                           \
    X(PFNGLGETERRORPROC, GetError)                                             \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                       \
    X(PFNGLVIEWPORTPROC, Viewport)                                             \
    X(PFNGLSCISSORPROC, Scissor)                                               \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                         \
    X(PFNGLCLEARPROC, Clear)                                                   \
    X(PFNGLENABLEPROC, Enable)                                                 \
    X(PFNGLDISABLEPROC, Disable)                                               \
    X(PFNGLCULLFACEPROC, CullFace)                                             \
    X(PFNGLFRONTFACEPROC, FrontFace)                                           \
    X(PFNGLDEPTHFUNCPROC, DepthFunc)                                           \
    X(PFNGLDEPTHMASKPROC, DepthMask)                                           \
    X(PFNGLDEPTHRANGEPROC, DepthRange)                                         \
    X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                                   \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                       \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                         \
    X(PFNGLFINISHPROC, Finish)                                                 \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                         \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                   \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                         \
    X(PFNGLBUFFERDATAPROC, BufferData)                                         \
    X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                   \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                               \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                         \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                               \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)               \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                       \
    X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)                       \
    X(PFNGLCREATESHADERPROC, CreateShader)                                     \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                     \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                   \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                       \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                             \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                     \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                   \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                     \
    X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                         \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                       \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                     \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                           \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                   \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                         \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                         \
    X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                             \
    X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                         \
    X(PFNGLUNIFORM1FPROC, Uniform1f)                                           \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)                                         \
    X(PFNGLDRAWARRAYSINSTANCEDPROC, DrawArraysInstanced)                       \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                               \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                         \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                               \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)               \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                 \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                             \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                       \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                             \
    X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                       \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
    X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)

struct GlFunctions {
#define RUBICON_GL_MEMBER(type, name) type name = nullptr;
    RUBICON_GL_FUNCTIONS(RUBICON_GL_MEMBER)
#undef RUBICON_GL_MEMBER

    // Looks up every entry point above through `getProcAddress` (OSMesaGetProcAddress,
    // eglGetProcAddress) with a context current. Throws RenderError naming the first one missing;
    // `backend` ("OSMesa", "EGL") says whose.
    GlFunctions(void* (*getProcAddress)(const char* name), const char* backend);
};

}  // namespace rubicon::render
