// The one table of OpenGL entry points. Every GL call of the core goes through it, so that
// each back end (WGL, EGL, OSMesa) fills it from its own loader: calling libGL's symbols
// directly from an OSMesa process sends them to a dispatch table with no current context.
// On Windows, names resolve through wglGetProcAddress, falling back to opengl32's exports
// for the GL 1.1 functions that wglGetProcAddress refuses.
#pragma once
#ifdef _WIN32
#ifndef APIENTRY
#define APIENTRY __stdcall
#endif
#endif
#include <GL/glcorearb.h>

// X(name without the gl prefix, PFN type). The core calls gl.Clear(...): one list, no macros,
// and the loader adds the prefix, so the name table stores 2 bytes less per entry.
// Keep only what the core calls: each entry costs its name's bytes in the exe.
#define GL_FUNCTIONS(X)                                                                            \
    X(GetIntegerv, PFNGLGETINTEGERVPROC)                                                           \
    X(Enable, PFNGLENABLEPROC)                                                                     \
    X(BlendFunc, PFNGLBLENDFUNCPROC)                                                               \
    X(Disable, PFNGLDISABLEPROC)                                                                   \
    X(Viewport, PFNGLVIEWPORTPROC)                                                                 \
    X(Scissor, PFNGLSCISSORPROC)                                                                   \
    X(Clear, PFNGLCLEARPROC)                                                                       \
    X(ClearColor, PFNGLCLEARCOLORPROC)                                                             \
    X(ReadPixels, PFNGLREADPIXELSPROC)                                                             \
    X(Finish, PFNGLFINISHPROC)                                                                     \
    X(PixelStorei, PFNGLPIXELSTOREIPROC)                                                           \
    X(DrawArrays, PFNGLDRAWARRAYSPROC)                                                             \
    X(DrawElements, PFNGLDRAWELEMENTSPROC)                                                         \
    X(CreateShader, PFNGLCREATESHADERPROC)                                                         \
    X(ShaderSource, PFNGLSHADERSOURCEPROC)                                                         \
    X(CompileShader, PFNGLCOMPILESHADERPROC)                                                       \
    X(GetShaderiv, PFNGLGETSHADERIVPROC)                                                           \
    X(GetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)                                                 \
    X(CreateProgram, PFNGLCREATEPROGRAMPROC)                                                       \
    X(AttachShader, PFNGLATTACHSHADERPROC)                                                         \
    X(LinkProgram, PFNGLLINKPROGRAMPROC)                                                           \
    X(GetProgramiv, PFNGLGETPROGRAMIVPROC)                                                         \
    X(GetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)                                               \
    X(UseProgram, PFNGLUSEPROGRAMPROC)                                                             \
    X(Uniform1i, PFNGLUNIFORM1IPROC)                                                               \
    X(Uniform1f, PFNGLUNIFORM1FPROC)                                                               \
    X(Uniform2f, PFNGLUNIFORM2FPROC)                                                               \
    X(Uniform3fv, PFNGLUNIFORM3FVPROC)                                                             \
    X(Uniform4fv, PFNGLUNIFORM4FVPROC)                                                             \
    X(UniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC)                                                 \
    X(CreateVertexArrays, PFNGLCREATEVERTEXARRAYSPROC)                                             \
    X(BindVertexArray, PFNGLBINDVERTEXARRAYPROC)                                                   \
    X(CreateBuffers, PFNGLCREATEBUFFERSPROC)                                                       \
    X(NamedBufferStorage, PFNGLNAMEDBUFFERSTORAGEPROC)                                             \
    X(VertexArrayVertexBuffer, PFNGLVERTEXARRAYVERTEXBUFFERPROC)                                   \
    X(VertexArrayElementBuffer, PFNGLVERTEXARRAYELEMENTBUFFERPROC)                                 \
    X(EnableVertexArrayAttrib, PFNGLENABLEVERTEXARRAYATTRIBPROC)                                   \
    X(VertexArrayAttribFormat, PFNGLVERTEXARRAYATTRIBFORMATPROC)                                   \
    X(VertexArrayAttribIFormat, PFNGLVERTEXARRAYATTRIBIFORMATPROC)                                 \
    X(VertexArrayAttribBinding, PFNGLVERTEXARRAYATTRIBBINDINGPROC)                                 \
    X(CreateTextures, PFNGLCREATETEXTURESPROC)                                                     \
    X(TextureStorage2D, PFNGLTEXTURESTORAGE2DPROC)                                                 \
    X(TextureStorage3D, PFNGLTEXTURESTORAGE3DPROC)                                                 \
    X(TextureSubImage3D, PFNGLTEXTURESUBIMAGE3DPROC)                                               \
    X(TextureParameteri, PFNGLTEXTUREPARAMETERIPROC)                                               \
    X(GenerateTextureMipmap, PFNGLGENERATETEXTUREMIPMAPPROC)                                       \
    X(BindTextureUnit, PFNGLBINDTEXTUREUNITPROC)                                                   \
    X(BindImageTexture, PFNGLBINDIMAGETEXTUREPROC)                                                 \
    X(DeleteTextures, PFNGLDELETETEXTURESPROC)                                                     \
    X(CreateFramebuffers, PFNGLCREATEFRAMEBUFFERSPROC)                                             \
    X(DeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)                                             \
    X(BindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                                                   \
    X(NamedFramebufferTexture, PFNGLNAMEDFRAMEBUFFERTEXTUREPROC)                                   \
    X(NamedFramebufferTextureLayer, PFNGLNAMEDFRAMEBUFFERTEXTURELAYERPROC)                         \
    X(DispatchCompute, PFNGLDISPATCHCOMPUTEPROC)                                                   \
    X(MemoryBarrier, PFNGLMEMORYBARRIERPROC)                                                       \
    X(Uniform1fv, PFNGLUNIFORM1FVPROC)                                                             \
    X(CopyImageSubData, PFNGLCOPYIMAGESUBDATAPROC)

// Entry points only the runner and the tests call (read-backs, timing, renderer names, debug
// output): kept out of the exes' name tables (INTRO_HOST_GL).
#include "config.h"
#if !INTRO_HOST_GL
#define GL_FUNCTIONS_HOST(X)
#else
#define GL_FUNCTIONS_HOST(X)                                                                       \
    X(GetString, PFNGLGETSTRINGPROC)                                                               \
    X(GetError, PFNGLGETERRORPROC)                                                                 \
    X(GetNamedBufferSubData, PFNGLGETNAMEDBUFFERSUBDATAPROC)                                       \
    X(BindBufferBase, PFNGLBINDBUFFERBASEPROC)                                                     \
    X(GetTextureImage, PFNGLGETTEXTUREIMAGEPROC)                                                   \
    X(DebugMessageCallback, PFNGLDEBUGMESSAGECALLBACKPROC)                                         \
    X(NamedBufferSubData, PFNGLNAMEDBUFFERSUBDATAPROC)
#endif

struct GlApi {
#define GL_API_MEMBER(name, type) type name;
    GL_FUNCTIONS(GL_API_MEMBER)
    GL_FUNCTIONS_HOST(GL_API_MEMBER)
#undef GL_API_MEMBER
};
extern GlApi gl;

// Fills `gl` through the back end's loader. Returns the number of names it could not resolve
// (0 = complete); `missing`, if given, receives the first missing name (without the prefix).
typedef void* (*GlProcLoader)(const char* name);
int gl_load(GlProcLoader loader, const char** missing);
