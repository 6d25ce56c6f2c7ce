#include "tsr_gl.h"

#include <string.h>

const char *tsr_gl_load(tsr_gl *gl, tsr_gl_loader load)
{
  memset(gl, 0, sizeof *gl);
#define TSR_GL_GET(type, name) \
  gl->name = (type)load("gl" #name); \
  if (!gl->name) \
    return "gl" #name;
  TSR_GL_FUNCS(TSR_GL_GET)
#undef TSR_GL_GET
  return NULL;
}
