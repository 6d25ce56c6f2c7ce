/* tsr_gl.h: the OpenGL 3.3 core functions the renderer uses, as a table filled from the active
 * context backend (OSMesaGetProcAddress or eglGetProcAddress). No GL library is linked, so one
 * binary can run either backend, and a missing library is a clear error, not a load failure. */
#ifndef TSR_GL_H
#define TSR_GL_H

#include <GL/glcorearb.h>

/* glcorearb.h declares no pointer types for these OpenGL 1.1 entry points */
typedef void (APIENTRYP TSR_PFNGLGENTEXTURESPROC)(GLsizei n, GLuint *textures);
typedef void (APIENTRYP TSR_PFNGLBINDTEXTUREPROC)(GLenum target, GLuint texture);
typedef void (APIENTRYP TSR_PFNGLDELETETEXTURESPROC)(GLsizei n, const GLuint *textures);
typedef void (APIENTRYP TSR_PFNGLDRAWARRAYSPROC)(GLenum mode, GLint first, GLsizei count);

#define TSR_GL_FUNCS(X) \
  X(PFNGLGETSTRINGPROC, GetString) \
  X(PFNGLGETINTEGERVPROC, GetIntegerv) \
  X(PFNGLGETERRORPROC, GetError) \
  X(PFNGLVIEWPORTPROC, Viewport) \
  X(PFNGLSCISSORPROC, Scissor) \
  X(PFNGLCLEARCOLORPROC, ClearColor) \
  X(PFNGLCLEARPROC, Clear) \
  X(PFNGLENABLEPROC, Enable) \
  X(PFNGLDISABLEPROC, Disable) \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate) \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays) \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray) \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays) \
  X(PFNGLGENBUFFERSPROC, GenBuffers) \
  X(PFNGLBINDBUFFERPROC, BindBuffer) \
  X(PFNGLBUFFERDATAPROC, BufferData) \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData) \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers) \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer) \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
  X(PFNGLCREATESHADERPROC, CreateShader) \
  X(PFNGLSHADERSOURCEPROC, ShaderSource) \
  X(PFNGLCOMPILESHADERPROC, CompileShader) \
  X(PFNGLGETSHADERIVPROC, GetShaderiv) \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog) \
  X(PFNGLDELETESHADERPROC, DeleteShader) \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram) \
  X(PFNGLATTACHSHADERPROC, AttachShader) \
  X(PFNGLLINKPROGRAMPROC, LinkProgram) \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv) \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog) \
  X(PFNGLUSEPROGRAMPROC, UseProgram) \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram) \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation) \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv) \
  X(PFNGLUNIFORM1IPROC, Uniform1i) \
  X(TSR_PFNGLGENTEXTURESPROC, GenTextures) \
  X(TSR_PFNGLBINDTEXTUREPROC, BindTexture) \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D) \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri) \
  X(PFNGLPIXELSTOREIPROC, PixelStorei) \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture) \
  X(TSR_PFNGLDELETETEXTURESPROC, DeleteTextures) \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers) \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer) \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer) \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus) \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers) \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers) \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer) \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage) \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLGETRENDERBUFFERPARAMETERIVPROC, GetRenderbufferParameteriv) \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers) \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer) \
  X(PFNGLREADPIXELSPROC, ReadPixels) \
  X(TSR_PFNGLDRAWARRAYSPROC, DrawArrays) \
  X(PFNGLFINISHPROC, Finish)

typedef struct tsr_gl {
#define TSR_GL_FIELD(type, name) type name;
  TSR_GL_FUNCS(TSR_GL_FIELD)
#undef TSR_GL_FIELD
} tsr_gl;

typedef void (*tsr_gl_proc)(void);
typedef tsr_gl_proc (*tsr_gl_loader)(const char *name);

/* Fills the table through load("glName"); returns the name of the first missing function or NULL. */
const char *tsr_gl_load(tsr_gl *gl, tsr_gl_loader load);

#endif
