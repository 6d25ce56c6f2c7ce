#include "tt.h"

#include <stdlib.h>
#include <string.h>

#include "tsr_context.h"

static void names_and_default(void **st)
{
  (void)st;
  assert_int_equal(tsr_backend_from_name("osmesa"), TSR_BACKEND_OSMESA);
  assert_int_equal(tsr_backend_from_name("egl"), TSR_BACKEND_EGL);
  assert_int_equal(tsr_backend_from_name("glx"), -1);
  char err[300];
  tsr_backend b;
  unsetenv("TAXISIM_GL_BACKEND");
  assert_int_equal(tsr_backend_default(&b, err, sizeof err), 0);
  assert_int_equal(b, TSR_BACKEND_OSMESA);
  setenv("TAXISIM_GL_BACKEND", "egl", 1);
  assert_int_equal(tsr_backend_default(&b, err, sizeof err), 0);
  assert_int_equal(b, TSR_BACKEND_EGL);
  setenv("TAXISIM_GL_BACKEND", "vulkan", 1);
  assert_int_equal(tsr_backend_default(&b, err, sizeof err), -1);
  assert_non_null(strstr(err, "TAXISIM_GL_BACKEND=vulkan is not a backend"));
  unsetenv("TAXISIM_GL_BACKEND");
}

static void both_backends_give_a_core_context(void **st)
{
  (void)st;
  for (int b = 0; b < TSR_BACKEND_COUNT; b++) {
    tsr_gl gl;
    char err[300];
    tsr_context *c = tsr_context_create((tsr_backend)b, &gl, err, sizeof err);
    if (!c)
      fail_msg("%s", err);
    const char *version = (const char *)gl.GetString(GL_VERSION);
    assert_non_null(strstr(version, "Core Profile"));
    tsr_context_destroy(c);
  }
}

static void unusable_driver_is_refused_before_mesa_crashes(void **st)
{
  (void)st;
  setenv("GALLIUM_DRIVER", "zink", 1);
  tsr_gl gl;
  char err[300];
  assert_null(tsr_context_create(TSR_BACKEND_OSMESA, &gl, err, sizeof err));
  assert_non_null(strstr(err, "backend osmesa: GALLIUM_DRIVER=zink"));
  unsetenv("GALLIUM_DRIVER");
}

int main(void)
{
  const struct CMUnitTest tests[] = {
    cmocka_unit_test(names_and_default),
    cmocka_unit_test(both_backends_give_a_core_context),
    cmocka_unit_test(unusable_driver_is_refused_before_mesa_crashes),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
