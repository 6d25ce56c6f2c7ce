#include "tsc_assets.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef TAXISIM_INSTALL_ASSETS
#define TAXISIM_INSTALL_ASSETS "/usr/local/share/taxisim"
#endif
#ifndef TAXISIM_SOURCE_ASSETS
#define TAXISIM_SOURCE_ASSETS "assets"
#endif

/* The asset directories in search order. */
static int tsc_assets_dirs(const char *explicit_dir, const char *dirs[4])
{
  int n = 0;
  if (explicit_dir && explicit_dir[0])
    dirs[n++] = explicit_dir;
  const char *env = getenv("TAXISIM_ASSETS");
  if (env && env[0])
    dirs[n++] = env;
  dirs[n++] = TAXISIM_INSTALL_ASSETS;
  dirs[n++] = TAXISIM_SOURCE_ASSETS;
  return n;
}

int tsc_assets_aircraft(const char *explicit_dir, const char *type, char *out, size_t cap, tsc_error *err)
{
  size_t len = strlen(type);
  if (len == 0 || len > 32 || strspn(type, "abcdefghijklmnopqrstuvwxyz0123456789_-") != len)
    return tsc_fail(err, "aircraft type '%s' is not a valid name (lower-case letters, digits, '_' or '-')", type);
  const char *dirs[4];
  int n = tsc_assets_dirs(explicit_dir, dirs);
  char searched[768] = "";
  for (int i = 0; i < n; i++) {
    int w = snprintf(out, cap, "%s/aircraft/%s.ini", dirs[i], type);
    if (w < 0 || (size_t)w >= cap)
      continue;
    if (access(out, R_OK) == 0)
      return 0;
    size_t s = strlen(searched);
    snprintf(searched + s, sizeof searched - s, "%s%s", s ? ", " : "", out);
  }
  return tsc_fail(err, "unknown aircraft type '%s': no readable file among %s", type, searched);
}
