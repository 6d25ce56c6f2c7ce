/* OSMesa backend: libOSMesa loaded with dlopen, a 3.3 core context made current on a tiny
 * buffer (all drawing goes to the renderer's own framebuffer object). */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>

#include "ts_alloc.h"

#include "tsr_context.h"

/* POSIX: a function pointer from dlsym is assigned through its object representation */
#define LOAD_SYM(var, lib, name) (*(void **)(&(var)) = dlsym((lib), (name)))

typedef OSMesaContext (*create_attribs_fn)(const int *attribs, OSMesaContext share);
typedef GLboolean (*make_current_fn)(OSMesaContext, void *, GLenum, GLsizei, GLsizei);
typedef void (*destroy_fn)(OSMesaContext);
typedef OSMESAproc (*get_proc_fn)(const char *);

typedef struct osmesa_ctx {
  tsr_context base;
  void *lib;
  OSMesaContext ctx;
  destroy_fn destroy;
  unsigned char buffer[16 * 16 * 4];
} osmesa_ctx;

static get_proc_fn g_get_proc; /* valid while a context exists; read by the loader callback */

static tsr_gl_proc load(const char *name) { return (tsr_gl_proc)g_get_proc(name); }

tsr_context *tsr_osmesa_create(tsr_gl *gl, char *err, size_t cap)
{
  osmesa_ctx *c = ts_calloc(1, sizeof *c);
  if (!c) {
    snprintf(err, cap, "backend osmesa: out of memory");
    return NULL;
  }
  c->base.backend = TSR_BACKEND_OSMESA;
  const char *libs[] = { "libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so" };
  for (int i = 0; i < 3 && !c->lib; i++)
    c->lib = dlopen(libs[i], RTLD_NOW | RTLD_LOCAL);
  if (!c->lib) {
    snprintf(err, cap, "backend osmesa: cannot load libOSMesa.so.8 (%s); install libosmesa6, or try --backend egl",
             dlerror());
    ts_free(c);
    return NULL;
  }
  create_attribs_fn create;
  LOAD_SYM(create, c->lib, "OSMesaCreateContextAttribs");
  make_current_fn make_current;
  LOAD_SYM(make_current, c->lib, "OSMesaMakeCurrent");
  LOAD_SYM(c->destroy, c->lib, "OSMesaDestroyContext");
  get_proc_fn get_proc;
  LOAD_SYM(get_proc, c->lib, "OSMesaGetProcAddress");
  if (!create || !make_current || !c->destroy || !get_proc) {
    snprintf(err, cap, "backend osmesa: libOSMesa lacks OSMesaCreateContextAttribs (Mesa older than 11.2?)");
    dlclose(c->lib);
    ts_free(c);
    return NULL;
  }
  const int attribs[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                          OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                          OSMESA_CONTEXT_MINOR_VERSION, 3, 0 };
  c->ctx = create(attribs, NULL);
  if (!c->ctx) {
    snprintf(err, cap, "backend osmesa: OSMesaCreateContextAttribs refused an OpenGL 3.3 core context");
    dlclose(c->lib);
    ts_free(c);
    return NULL;
  }
  if (!make_current(c->ctx, c->buffer, GL_UNSIGNED_BYTE, 16, 16)) {
    snprintf(err, cap, "backend osmesa: OSMesaMakeCurrent failed");
    c->destroy(c->ctx);
    dlclose(c->lib);
    ts_free(c);
    return NULL;
  }
  g_get_proc = get_proc;
  const char *missing = tsr_gl_load(gl, load);
  if (missing) {
    snprintf(err, cap, "backend osmesa: the context has no %s", missing);
    tsr_osmesa_destroy(&c->base);
    return NULL;
  }
  return &c->base;
}

void tsr_osmesa_destroy(tsr_context *base)
{
  osmesa_ctx *c = (osmesa_ctx *)base;
  if (c->ctx)
    c->destroy(c->ctx);
  /* libOSMesa stays loaded: Mesa keeps per-process state that does not survive an unload */
  ts_free(c);
}
