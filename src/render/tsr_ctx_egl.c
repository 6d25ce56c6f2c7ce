/* EGL surfaceless backend (EGL_MESA_platform_surfaceless): libEGL loaded with dlopen, a 3.3 core
 * context made current with no surface at all. */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "ts_alloc.h"

#include "tsr_context.h"

/* POSIX: a function pointer from dlsym is assigned through its object representation */
#define LOAD_SYM(var, lib, name) (*(void **)(&(var)) = dlsym((lib), (name)))

typedef struct egl_api {
  PFNEGLGETPROCADDRESSPROC GetProcAddress;
  PFNEGLINITIALIZEPROC Initialize;
  PFNEGLTERMINATEPROC Terminate;
  PFNEGLBINDAPIPROC BindAPI;
  PFNEGLCHOOSECONFIGPROC ChooseConfig;
  PFNEGLCREATECONTEXTPROC CreateContext;
  PFNEGLDESTROYCONTEXTPROC DestroyContext;
  PFNEGLMAKECURRENTPROC MakeCurrent;
  PFNEGLQUERYSTRINGPROC QueryString;
  PFNEGLGETERRORPROC GetError;
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplayEXT;
} egl_api;

typedef struct egl_ctx {
  tsr_context base;
  void *lib;
  egl_api api;
  EGLDisplay dpy;
  EGLContext ctx;
} egl_ctx;

static PFNEGLGETPROCADDRESSPROC g_get_proc;

static tsr_gl_proc load(const char *name) { return (tsr_gl_proc)g_get_proc(name); }

static int fail(egl_ctx *c, char *err, size_t cap, const char *what)
{
  snprintf(err, cap, "backend egl: %s (EGL error 0x%x)", what, c->api.GetError ? (unsigned)c->api.GetError() : 0u);
  tsr_egl_destroy(&c->base);
  return -1;
}

tsr_context *tsr_egl_create(tsr_gl *gl, char *err, size_t cap)
{
  egl_ctx *c = ts_calloc(1, sizeof *c);
  if (!c) {
    snprintf(err, cap, "backend egl: out of memory");
    return NULL;
  }
  c->base.backend = TSR_BACKEND_EGL;
  c->dpy = EGL_NO_DISPLAY;
  c->ctx = EGL_NO_CONTEXT;
  c->lib = dlopen("libEGL.so.1", RTLD_NOW | RTLD_LOCAL);
  if (!c->lib) {
    snprintf(err, cap, "backend egl: cannot load libEGL.so.1 (%s); install libegl1 and libegl-mesa0", dlerror());
    ts_free(c);
    return NULL;
  }
  egl_api *a = &c->api;
  LOAD_SYM(a->GetProcAddress, c->lib, "eglGetProcAddress");
  LOAD_SYM(a->Initialize, c->lib, "eglInitialize");
  LOAD_SYM(a->Terminate, c->lib, "eglTerminate");
  LOAD_SYM(a->BindAPI, c->lib, "eglBindAPI");
  LOAD_SYM(a->ChooseConfig, c->lib, "eglChooseConfig");
  LOAD_SYM(a->CreateContext, c->lib, "eglCreateContext");
  LOAD_SYM(a->DestroyContext, c->lib, "eglDestroyContext");
  LOAD_SYM(a->MakeCurrent, c->lib, "eglMakeCurrent");
  LOAD_SYM(a->QueryString, c->lib, "eglQueryString");
  LOAD_SYM(a->GetError, c->lib, "eglGetError");
  if (!a->GetProcAddress || !a->Initialize || !a->BindAPI || !a->CreateContext || !a->MakeCurrent
      || !a->QueryString || !a->DestroyContext || !a->Terminate || !a->ChooseConfig) {
    fail(c, err, cap, "libEGL.so.1 lacks core EGL 1.4 functions");
    return NULL;
  }
  const char *client = a->QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client || !strstr(client, "EGL_MESA_platform_surfaceless")) {
    fail(c, err, cap, "EGL_MESA_platform_surfaceless is not available (is libegl-mesa0 installed?)");
    return NULL;
  }
  a->GetPlatformDisplayEXT = (PFNEGLGETPLATFORMDISPLAYEXTPROC)a->GetProcAddress("eglGetPlatformDisplayEXT");
  if (!a->GetPlatformDisplayEXT) {
    fail(c, err, cap, "eglGetPlatformDisplayEXT is missing");
    return NULL;
  }
  c->dpy = a->GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  EGLint major = 0, minor = 0;
  if (c->dpy == EGL_NO_DISPLAY || !a->Initialize(c->dpy, &major, &minor)) {
    c->dpy = EGL_NO_DISPLAY;
    fail(c, err, cap, "cannot initialise the surfaceless display (is libgl1-mesa-dri installed?)");
    return NULL;
  }
  if (!a->BindAPI(EGL_OPENGL_API)) {
    fail(c, err, cap, "eglBindAPI(EGL_OPENGL_API) failed");
    return NULL;
  }
  EGLConfig config = (EGLConfig)0; /* EGL_NO_CONFIG_KHR */
  const char *ext = a->QueryString(c->dpy, EGL_EXTENSIONS);
  if (!ext || !strstr(ext, "EGL_KHR_no_config_context")) {
    const EGLint want[] = { EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                            EGL_BLUE_SIZE, 8, EGL_NONE };
    EGLint n = 0;
    if (!a->ChooseConfig(c->dpy, want, &config, 1, &n) || n < 1) {
      fail(c, err, cap, "no EGL config for desktop OpenGL");
      return NULL;
    }
  }
  const EGLint attribs[] = { EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                             EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE };
  c->ctx = a->CreateContext(c->dpy, config, EGL_NO_CONTEXT, attribs);
  if (c->ctx == EGL_NO_CONTEXT) {
    fail(c, err, cap, "eglCreateContext refused an OpenGL 3.3 core context");
    return NULL;
  }
  if (!a->MakeCurrent(c->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, c->ctx)) {
    fail(c, err, cap, "eglMakeCurrent without a surface failed");
    return NULL;
  }
  g_get_proc = a->GetProcAddress;
  const char *missing = tsr_gl_load(gl, load);
  if (missing) {
    char what[96];
    snprintf(what, sizeof what, "the context has no %s", missing);
    fail(c, err, cap, what);
    return NULL;
  }
  return &c->base;
}

void tsr_egl_destroy(tsr_context *base)
{
  egl_ctx *c = (egl_ctx *)base;
  if (c->dpy != EGL_NO_DISPLAY) {
    c->api.MakeCurrent(c->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (c->ctx != EGL_NO_CONTEXT)
      c->api.DestroyContext(c->dpy, c->ctx);
    /* no eglTerminate: it unloads Mesa's driver, whose per-process state then shows as leaks of
     * an unknown module; the display is cheap to keep, like the OSMesa library */
  }
  ts_free(c);
}
