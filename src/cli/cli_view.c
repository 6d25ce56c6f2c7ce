#include "cli_view.h"

tsv_view cli_view_of(const tsc_scenario *sc, int width, int height)
{
  const tsc_render *r = &sc->render;
  tsv_view v = { 0 };
  v.width = width;
  v.height = height;
  v.camera = (tsv_camera_mode)r->camera;
  v.view_width = r->view_width;
  v.apron = r->surroundings == TSC_SURROUND_APRON;
  v.runway_length = r->runway_length;
  v.runway_heading = r->runway_heading;
  v.threshold_behind = r->threshold_behind;
  v.title = sc->name;
  v.ncaptions = sc->ncaptions;
  v.caption_t = sc->caption_t;
  v.caption_text = sc->caption_text;
  v.caption_seconds = TSC_CAPTION_SECONDS;
  return v;
}
