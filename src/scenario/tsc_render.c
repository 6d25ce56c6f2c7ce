#include "tsc_render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ts_model.h"
#include "tsc_value.h"

#define DEG (TS_PI / 180.0)

const char *const tsc_render_keys[TSC_R_COUNT + 1] = { "width", "height", "fps", "camera", "view_width",
                                                        "surroundings", "runway_length", "runway_heading",
                                                        "threshold_behind", "charts", NULL };

static const char *const surroundings[] = { "grass", "apron", NULL };

void tsc_render_defaults(tsc_render *r, double initial_heading)
{
  *r = (tsc_render){
    .width = 1280,
    .height = 720,
    .fps = 30,
    .camera = TS_CAMERA_FOLLOW,
    .view_width = 120,
    .surroundings = TSC_SURROUND_GRASS,
    .runway_length = 3000,
    .runway_heading = initial_heading,
    .threshold_behind = 100,
  };
}

int tsc_render_key_from_name(const char *name)
{
  for (int i = 0; i < TSC_R_COUNT; i++)
    if (strcmp(name, tsc_render_keys[i]) == 0)
      return i;
  return -1;
}

static int choice(const char *text, const char *const *names, const char *what, int *out, char *why, size_t cap)
{
  char allowed[160] = "";
  for (int i = 0; names[i]; i++) {
    if (strcmp(text, names[i]) == 0) {
      *out = i;
      return 0;
    }
    const size_t n = strlen(allowed);
    snprintf(allowed + n, sizeof allowed - n, "%s%s", i ? " | " : "", names[i]);
  }
  snprintf(why, cap, "unknown %s; allowed: %s", what, allowed);
  return -1;
}

/* "vx, r,alpha_l": known channels, none empty, none twice, at most TSC_MAX_CHARTS */
static int charts(const char *text, tsc_render *r, char *why, size_t cap)
{
  char list[256];
  ts_field_chart_list(list, sizeof list);
  ts_field_id got[TSC_MAX_CHARTS];
  int n = 0, item = 0;
  for (const char *p = text;; item++) {
    const char *comma = strchr(p, ',');
    size_t len = comma ? (size_t)(comma - p) : strlen(p);
    while (len > 0 && (*p == ' ' || *p == '\t')) { p++; len--; }
    while (len > 0 && (p[len - 1] == ' ' || p[len - 1] == '\t')) len--;
    char name[32];
    if (len == 0) {
      snprintf(why, cap, "chart %d is empty; give channel names separated by commas: %s", item + 1, list);
      return -1;
    }
    snprintf(name, sizeof name, "%.*s", (int)(len < sizeof name ? len : sizeof name - 1), p);
    const int f = len < sizeof name ? ts_field_by_chart(name) : -1;
    if (f < 0) {
      snprintf(why, cap, "unknown channel '%s'; channels: %s", name, list);
      return -1;
    }
    for (int k = 0; k < n; k++)
      if (got[k] == (ts_field_id)f) {
        snprintf(why, cap, "channel '%s' is given twice", name);
        return -1;
      }
    if (n == TSC_MAX_CHARTS) {
      snprintf(why, cap, "more than %d charts", TSC_MAX_CHARTS);
      return -1;
    }
    got[n++] = (ts_field_id)f;
    if (!comma)
      break;
    p = comma + 1;
  }
  r->ncharts = n;
  memcpy(r->charts, got, sizeof got);
  return 0;
}

int tsc_render_set(tsc_render *r, tsc_render_key key, const char *text, char *why, size_t cap)
{
  const tsc_range size = { TSC_RENDER_MIN_SIZE, TSC_RENDER_MAX_SIZE, 0, "px", "frame size" };
  double v = 0;
  int k = 0;
  switch (key) {
  case TSC_R_WIDTH:
  case TSC_R_HEIGHT:
    if (tsc_parse_ranged(text, size, &v, why, cap) != 0)
      return -1;
    if (v != floor(v)) {
      snprintf(why, cap, "frame %s must be a whole number of pixels", key == TSC_R_WIDTH ? "width" : "height");
      return -1;
    }
    *(key == TSC_R_WIDTH ? &r->width : &r->height) = (int)v;
    return 0;
  case TSC_R_FPS:
    return tsc_parse_ranged(text, (tsc_range){ 1, 240, 0, "frames/s", "frame rate" }, &r->fps, why, cap);
  case TSC_R_CAMERA:
    if (choice(text, ts_camera_names, "camera", &k, why, cap) != 0)
      return -1;
    r->camera = (ts_camera_mode)k;
    return 0;
  case TSC_R_VIEW_WIDTH:
    return tsc_parse_ranged(text, (tsc_range){ 10, 5000, 0, "m", "view width" }, &r->view_width, why, cap);
  case TSC_R_SURROUNDINGS:
    if (choice(text, surroundings, "surroundings", &k, why, cap) != 0)
      return -1;
    r->surroundings = (tsc_surroundings)k;
    return 0;
  case TSC_R_RUNWAY_LENGTH:
    return tsc_parse_ranged(text, (tsc_range){ 500, 6000, 0, "m", "runway length" }, &r->runway_length, why, cap);
  case TSC_R_RUNWAY_HEADING:
    if (tsc_parse_ranged(text, (tsc_range){ -360, 360, 0, "deg", "runway heading" }, &v, why, cap) != 0)
      return -1;
    r->runway_heading = v * DEG;
    return 0;
  case TSC_R_THRESHOLD_BEHIND:
    return tsc_parse_ranged(text, (tsc_range){ 0, 5000, 0, "m", "threshold distance" }, &r->threshold_behind, why,
                            cap);
  case TSC_R_CHARTS:
    return charts(text, r, why, cap);
  default:
    snprintf(why, cap, "unknown [render] setting");
    return -1;
  }
}

int tsc_render_check(const tsc_render *r, double frames, char *why, size_t cap, tsc_render_key *key)
{
  if ((long)r->width * (long)r->height > TSC_RENDER_MAX_PIXELS) {
    snprintf(why, cap, "a %dx%d frame has more than %ld pixels (7680x4320)", r->width, r->height,
             TSC_RENDER_MAX_PIXELS);
    *key = r->line[TSC_R_WIDTH] ? TSC_R_WIDTH : TSC_R_HEIGHT;
    return -1;
  }
  if (frames > TSC_RENDER_MAX_FRAMES) {
    snprintf(why, cap, "%.0f frames at %g frames/s; at most %ld (lower the frame rate or render a part of the run)",
             frames, r->fps, TSC_RENDER_MAX_FRAMES);
    *key = TSC_R_FPS;
    return -1;
  }
  return 0;
}
