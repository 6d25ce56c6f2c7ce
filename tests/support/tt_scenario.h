/* tt_scenario.h: the scenario tests' shared fixture: a 20-line base scenario, variants of it with
 * one line replaced, and a check that loading fails with a message holding given words. For the
 * tests of the scenario layer only (it links that layer). */
#ifndef TT_SCENARIO_H
#define TT_SCENARIO_H

#include "tsc_scenario.h"

/* The base scenario; its line numbers are in tt_scenario.c. */
extern const char tt_base_scenario[];

/* The base with the line starting with `key =` replaced by `line` (removed when line is ""),
 * written to a file; its path. */
const char *tt_variant(const char *key, const char *line);

/* Loading path fails (-1) with a message holding every needle (a NULL-terminated list). */
void tt_expect_error(const char *path, const char *const *needles);

#define EXPECT(path, ...) tt_expect_error((path), (const char *const[]){ __VA_ARGS__, NULL })

#endif
