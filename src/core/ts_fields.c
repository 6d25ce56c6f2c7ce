#include "ts_fields.h"

#include <stdio.h>
#include <string.h>

#include "ts_model.h"

#define ROW(off, csv, cu, scale, unit, chart, speed, color, peak, gear, text) \
  { off, csv, cu, scale, unit, chart, speed, color, peak, gear, 0, text },
#define TS_ROW_STATE(m, csv, cu, scale, unit, chart, speed, color, peak, text) \
  ROW(offsetof(ts_sample, s.m), csv, cu, scale, unit, chart, speed, color, peak, -1, text)
#define TS_ROW_VALUE(m, csv, cu, scale, unit, chart, speed, color, peak, text) \
  ROW(offsetof(ts_sample, m), csv, cu, scale, unit, chart, speed, color, peak, -1, text)
#define PICK0(a, b, c) a
#define PICK1(a, b, c) b
#define PICK2(a, b, c) c
#define TS_ROW_GEAR(m, csv, cu, scale, unit, chart, speed, colors, peak, text)                    \
  ROW(offsetof(ts_sample, m[0]), csv, cu, scale, unit, chart, speed, PICK0 colors, peak, 0, text) \
  ROW(offsetof(ts_sample, m[1]), csv, cu, scale, unit, chart, speed, PICK1 colors, peak, 1, text) \
  ROW(offsetof(ts_sample, m[2]), csv, cu, scale, unit, chart, speed, PICK2 colors, peak, 2, text)
#define TS_ROW_MAIN(m, csv, cu, scale, unit, chart, speed, colors, peak, text)                    \
  ROW(offsetof(ts_sample, m[1]), csv, cu, scale, unit, chart, speed, PICK1 colors, peak, 1, text) \
  ROW(offsetof(ts_sample, m[2]), csv, cu, scale, unit, chart, speed, PICK2 colors, peak, 2, text)
#define TS_ROW_FLAG(m, csv, cu, scale, unit, chart, speed, color, peak, text) \
  { offsetof(ts_sample, m), csv, cu, scale, unit, chart, speed, color, peak, -1, 1, text },
#define TS_ROW(kind, m, ...) TS_ROW_##kind(m, __VA_ARGS__)

const ts_field ts_fields[TS_FIELD_COUNT] = { TS_SAMPLE_FIELDS(TS_ROW) };

static const char *compose(const char *stem, int gear, const char *unit, char *buf, size_t cap)
{
  if (!stem) {
    if (cap)
      buf[0] = '\0';
    return buf;
  }
  char g[4] = "";
  if (gear >= 0)
    snprintf(g, sizeof g, "_%c", TS_GEAR_LETTERS[gear]);
  snprintf(buf, cap, "%s%s%s%s", stem, g, unit ? "_" : "", unit ? unit : "");
  return buf;
}

const char *ts_field_csv_name(int f, char *buf, size_t cap)
{
  return compose(ts_fields[f].csv, ts_fields[f].gear, ts_fields[f].csv_unit, buf, cap);
}

const char *ts_field_chart_name(int f, char *buf, size_t cap)
{
  return compose(ts_fields[f].chart, ts_fields[f].gear, NULL, buf, cap);
}

int ts_field_by_chart(const char *name)
{
  char buf[64];
  for (int f = 0; f < TS_FIELD_COUNT; f++)
    if (ts_fields[f].chart && strcmp(ts_field_chart_name(f, buf, sizeof buf), name) == 0)
      return f;
  return -1;
}

const char *ts_field_chart_list(char *buf, size_t cap)
{
  char name[64];
  size_t n = 0;
  if (cap)
    buf[0] = '\0';
  for (int f = 0; f < TS_FIELD_COUNT; f++)
    if (ts_fields[f].chart && n + 1 < cap) {
      const int w = snprintf(buf + n, cap - n, "%s%s", n ? ", " : "", ts_field_chart_name(f, name, sizeof name));
      n += w > 0 ? (size_t)w : 0;
      if (n >= cap)
        n = cap - 1;
    }
  return buf;
}
