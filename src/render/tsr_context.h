/* tsr_context.h: a headless OpenGL 3.3 core context behind a small backend interface, in the
 * manner of raylib's platform files. OSMesa is the default; EGL surfaceless is the other (Mesa
 * 25.1 dropped OSMesa). Both load their library at run time. The renderer draws into its own
 * framebuffer object, so a context needs no window or drawable of its own. */
#ifndef TSR_CONTEXT_H
#define TSR_CONTEXT_H

#include <stddef.h>

#include "tsr_gl.h"

typedef enum tsr_backend { TSR_BACKEND_OSMESA = 0, TSR_BACKEND_EGL = 1, TSR_BACKEND_COUNT } tsr_backend;

extern const char *const tsr_backend_names[];   /* "osmesa", "egl" */

/* The backend named by `name`, or -1. */
int tsr_backend_from_name(const char *name);

/* Default backend: $TAXISIM_GL_BACKEND when set (its value must be a backend name), else osmesa.
 * Returns -1 with a message for an unknown name. */
int tsr_backend_default(tsr_backend *out, char *err, size_t cap);

/* Every backend's context starts with this header. */
typedef struct tsr_context {
  tsr_backend backend;
} tsr_context;

/* Creates and makes current a context; fills gl. Returns NULL with "backend osmesa: why" in err. */
tsr_context *tsr_context_create(tsr_backend backend, tsr_gl *gl, char *err, size_t cap);
void tsr_context_destroy(tsr_context *ctx);

/* one function pair per backend file */
tsr_context *tsr_osmesa_create(tsr_gl *gl, char *err, size_t cap);
void tsr_osmesa_destroy(tsr_context *ctx);
tsr_context *tsr_egl_create(tsr_gl *gl, char *err, size_t cap);
void tsr_egl_destroy(tsr_context *ctx);

#endif
