#include "tsr_context.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const char *const tsr_backend_names[] = { "osmesa", "egl", NULL };

int tsr_backend_from_name(const char *name)
{
  for (int i = 0; tsr_backend_names[i]; i++)
    if (strcmp(name, tsr_backend_names[i]) == 0)
      return i;
  return -1;
}

int tsr_backend_default(tsr_backend *out, char *err, size_t cap)
{
  const char *env = getenv("TAXISIM_GL_BACKEND");
  *out = TSR_BACKEND_OSMESA;
  if (!env || !env[0])
    return 0;
  int b = tsr_backend_from_name(env);
  if (b < 0) {
    snprintf(err, cap, "TAXISIM_GL_BACKEND=%s is not a backend; use osmesa or egl", env);
    return -1;
  }
  *out = (tsr_backend)b;
  return 0;
}

tsr_context *tsr_context_create(tsr_backend backend, tsr_gl *gl, char *err, size_t cap)
{
  /* Mesa crashes inside context creation for an unknown GALLIUM_DRIVER (shared/reference) */
  const char *drv = getenv("GALLIUM_DRIVER");
  if (drv && drv[0] && strcmp(drv, "llvmpipe") != 0 && strcmp(drv, "softpipe") != 0) {
    snprintf(err, cap, "backend %s: GALLIUM_DRIVER=%s is not a software driver Mesa can run here; unset it or use llvmpipe",
             tsr_backend_names[backend], drv);
    return NULL;
  }
  return backend == TSR_BACKEND_EGL ? tsr_egl_create(gl, err, cap) : tsr_osmesa_create(gl, err, cap);
}

void tsr_context_destroy(tsr_context *ctx)
{
  if (!ctx)
    return;
  if (ctx->backend == TSR_BACKEND_EGL)
    tsr_egl_destroy(ctx);
  else
    tsr_osmesa_destroy(ctx);
}
