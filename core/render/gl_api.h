#pragma once
// Internal to core/render: the OpenGL 3.3 core functions the renderer uses, loaded at run
// time through the context's GetProcAddress (no GLEW/GLAD). Include only from .cpp files.
#include <GL/glcorearb.h>

#define GAITAPP_GL_FUNCTIONS(X)                                                             \
  X(PFNGLGETSTRINGPROC, GetString) X(PFNGLGETINTEGERVPROC, GetIntegerv)                     \
  X(PFNGLGETERRORPROC, GetError) X(PFNGLENABLEPROC, Enable) X(PFNGLDISABLEPROC, Disable)    \
  X(PFNGLVIEWPORTPROC, Viewport) X(PFNGLSCISSORPROC, Scissor)                               \
  X(PFNGLCLEARCOLORPROC, ClearColor) X(PFNGLCLEARPROC, Clear)                               \
  X(PFNGLBLENDFUNCPROC, BlendFunc) X(PFNGLDEPTHMASKPROC, DepthMask)                         \
  X(PFNGLREADPIXELSPROC, ReadPixels) X(PFNGLPIXELSTOREIPROC, PixelStorei)                   \
  X(PFNGLFINISHPROC, Finish) X(PFNGLREADBUFFERPROC, ReadBuffer)                             \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers) X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer) \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                        \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                                            \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                                            \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                                      \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                                      \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)                \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                              \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                                \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                                              \
  X(PFNGLCREATESHADERPROC, CreateShader) X(PFNGLSHADERSOURCEPROC, ShaderSource)             \
  X(PFNGLCOMPILESHADERPROC, CompileShader) X(PFNGLGETSHADERIVPROC, GetShaderiv)             \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog) X(PFNGLDELETESHADERPROC, DeleteShader)     \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram) X(PFNGLATTACHSHADERPROC, AttachShader)           \
  X(PFNGLLINKPROGRAMPROC, LinkProgram) X(PFNGLGETPROGRAMIVPROC, GetProgramiv)               \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog) X(PFNGLDELETEPROGRAMPROC, DeleteProgram) \
  X(PFNGLUSEPROGRAMPROC, UseProgram) X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)     \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv) X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv) \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv) X(PFNGLUNIFORM3FVPROC, Uniform3fv)                     \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                                          \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays) X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray) \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                                        \
  X(PFNGLGENBUFFERSPROC, GenBuffers) X(PFNGLBINDBUFFERPROC, BindBuffer)                     \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers) X(PFNGLBUFFERDATAPROC, BufferData)               \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                                      \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                              \
  X(PFNGLDRAWELEMENTSPROC, DrawElements) X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)  \
  X(PFNGLDRAWELEMENTSINSTANCEDPROC, DrawElementsInstanced)                                  \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData) X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)

namespace gaitapp {

using GlProc = void (*)();

/// Function table; call as gl.Clear(...).
struct GlApi {
#define GAITAPP_GL_MEMBER(type, name) type name = nullptr;
  GAITAPP_GL_FUNCTIONS(GAITAPP_GL_MEMBER)
#undef GAITAPP_GL_MEMBER
  /// Loads every entry with getProc("gl" + name); throws std::runtime_error naming a missing one.
  void load(GlProc (*getProc)(const char*));
};

}  // namespace gaitapp
