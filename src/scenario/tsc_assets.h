/* tsc_assets.h: where aircraft files are found. Search order: the directory given on the command
 * line (--assets), $TAXISIM_ASSETS, the install prefix (share/taxisim), the source tree. */
#ifndef TSC_ASSETS_H
#define TSC_ASSETS_H

#include <stddef.h>

#include "tsc_error.h"

/* Writes the path of <assets>/aircraft/<type>.ini into out. explicit_dir may be NULL.
 * Returns 0, or -1 with a message listing the places searched. type must be [a-z0-9_-]+. */
int tsc_assets_aircraft(const char *explicit_dir, const char *type, char *out, size_t cap, tsc_error *err);

#endif
