#include "tsd_set.h"

#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>

/* tsd_set's report as text lines and as JSON */

void tsd_report_print(const tsd_report *rep, const tsd_set_options *o, int quiet, FILE *f, FILE *err_f)
{
  const int status = rep->failure[0] || rep->errors ? 2 : rep->different || rep->missing || rep->extra ? 1 : 0;
  for (int i = 0; !quiet && i < rep->n; i++) {
    const tsd_pair *p = &rep->pairs[i];
    if (p->status == TSD_MISSING) {
      fprintf(f, "%s: missing in %s\n", p->name, rep->b);
    } else if (p->status == TSD_EXTRA) {
      fprintf(f, "%s: extra in %s (not in %s)\n", p->name, rep->b, rep->a);
    } else if (p->status == TSD_ERROR) {
      fprintf(f, "%s: error: %s\n", p->name, p->err);
    } else {
      const tsd_result *r = &p->r;
      fprintf(f, "%s: %ld of %ld pixels differ (%.3f %%)", p->name, r->diff_pixels, (long)p->w * p->h,
              100 * r->diff_ratio);
      if (o->cmp.ignore_aa)
        fprintf(f, ", %ld anti-aliasing", r->aa_pixels);
      fprintf(f, "; max distance %.3f; PSNR %.1f dB", r->max_distance, r->psnr_db);
      if (r->x0 >= 0)
        fprintf(f, "; box x %d-%d, y %d-%d", r->x0, r->x1, r->y0, r->y1);
      fprintf(f, ": %s\n", p->pass ? "same within tolerance" : "DIFFERENT");
    }
  }
  if (!rep->failure[0] && (strcmp(rep->kind, "images") != 0 || quiet))
    fprintf(f, "%d pairs compared: %d differ, %d missing in B, %d extra in B, %d errors: %s\n",
            rep->n - rep->missing - rep->extra, rep->different, rep->missing, rep->extra, rep->errors,
            status == 0 ? "same within tolerance" : status == 1 ? "DIFFERENT" : "ERROR");
  if (rep->failure[0])
    fprintf(err_f, "taxisim diff: %s\n", rep->failure);
  for (int i = 0; i < rep->n; i++)
    if (rep->pairs[i].status == TSD_ERROR)
      fprintf(err_f, "taxisim diff: %s\n", rep->pairs[i].err);
}

static cJSON *pair_json(const tsd_pair *p)
{
  cJSON *o = cJSON_CreateObject();
  cJSON_AddStringToObject(o, "name", p->name);
  cJSON_AddStringToObject(o, "status", p->status == TSD_MISSING ? "missing" : p->status == TSD_EXTRA ? "extra"
                                       : p->status == TSD_ERROR ? "error" : p->pass ? "pass" : "different");
  if (p->status == TSD_ERROR)
    cJSON_AddStringToObject(o, "error", p->err);
  if (p->status == TSD_COMPARED) {
    cJSON_AddNumberToObject(o, "width", p->w);
    cJSON_AddNumberToObject(o, "height", p->h);
    cJSON_AddNumberToObject(o, "diff_pixels", (double)p->r.diff_pixels);
    cJSON_AddNumberToObject(o, "diff_ratio", p->r.diff_ratio);
    cJSON_AddNumberToObject(o, "aa_pixels", (double)p->r.aa_pixels);
    cJSON_AddNumberToObject(o, "max_distance", p->r.max_distance);
    cJSON_AddNumberToObject(o, "psnr_db", p->r.psnr_db);
    if (p->r.x0 >= 0) {
      const int box[4] = { p->r.x0, p->r.y0, p->r.x1, p->r.y1 };
      cJSON_AddItemToObject(o, "bbox", cJSON_CreateIntArray(box, 4));
    } else {
      cJSON_AddNullToObject(o, "bbox");
    }
  }
  return o;
}

char *tsd_report_json(const tsd_report *rep, int status)
{
  cJSON *root = cJSON_CreateObject();
  if (!root)
    return NULL;
  cJSON_AddStringToObject(root, "a", rep->a);
  cJSON_AddStringToObject(root, "b", rep->b);
  cJSON_AddStringToObject(root, "kind", rep->kind);
  cJSON_AddNumberToObject(root, "threshold", rep->threshold);
  cJSON *arr = cJSON_AddArrayToObject(root, "pairs");
  for (int i = 0; i < rep->n; i++)
    cJSON_AddItemToArray(arr, pair_json(&rep->pairs[i]));
  cJSON *s = cJSON_AddObjectToObject(root, "summary");
  cJSON_AddNumberToObject(s, "pairs", rep->n - rep->missing - rep->extra);
  cJSON_AddNumberToObject(s, "different", rep->different);
  cJSON_AddNumberToObject(s, "missing", rep->missing);
  cJSON_AddNumberToObject(s, "extra", rep->extra);
  cJSON_AddNumberToObject(s, "errors", rep->errors);
  if (rep->failure[0])
    cJSON_AddStringToObject(s, "failure", rep->failure);
  cJSON_AddStringToObject(s, "result", status == 0 ? "pass" : status == 1 ? "different" : "error");
  char *txt = cJSON_Print(root);
  cJSON_Delete(root);
  return txt;
}

