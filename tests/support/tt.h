/* tt.h: helpers shared by the tests: the A319 model from the source tree's aircraft file, and
 * scratch files in a per-test temporary directory. Include after cmocka's prerequisites. */
#ifndef TT_H
#define TT_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "ts_model.h"

#define TT_DEG (TS_PI / 180.0)

/* |a - b| <= rel * |b|, printing both on failure */
#define assert_rel(a, b, rel) tt_assert_rel((a), (b), (rel), #a, __FILE__, __LINE__)
#define assert_near(a, b, tol) tt_assert_near((a), (b), (tol), #a, __FILE__, __LINE__)
void tt_assert_rel(double a, double b, double rel, const char *expr, const char *file, int line);
void tt_assert_near(double a, double b, double tol, const char *expr, const char *file, int line);

/* Path of a file in the source tree, e.g. tt_source("scenarios/x.ini"). Static buffer per call slot. */
const char *tt_source(const char *rel);

/* A319 model at mass [kg], CG [% MAC], clean, sea-level ISA, derived and ready to simulate. */
void tt_a319(ts_model *m, double mass, double cg_pct);

/* The model of a shipped scenario (e.g. "scenarios/rto_wet.ini"), read by the scenario layer for
 * tests of the layers below it. */
void tt_scenario_model(const char *rel, ts_model *m);

/* The A319 silhouette from the source tree's outline file. */
#include "ts_outline.h"
void tt_outline(ts_outline *o);

/* Constant throttle (0..1) on both engines. */
void tt_throttle(ts_model *m, double throttle);

/* A fresh temporary directory (removed at exit), and a file in it with the given content. */
const char *tt_tmpdir(void);
const char *tt_write(const char *name, const char *content);

#endif
