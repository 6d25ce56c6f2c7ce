#include "tsv_layout.h"

#include <math.h>

void tsv_layout_reset(tsv_layout *l, int w, int h)
{
  l->w = w;
  l->h = h;
  l->n = 0;
}

int tsv_box_overlap(const tsv_box *a, const tsv_box *b, double slack)
{
  return fmin(a->x1, b->x1) - fmax(a->x0, b->x0) > slack && fmin(a->y1, b->y1) - fmax(a->y0, b->y0) > slack;
}

int tsv_layout_hit(const tsv_layout *l, double x0, double y0, double x1, double y1, int mask)
{
  const tsv_box q = { x0, y0, x1, y1, 0, "" };
  for (int i = 0; i < l->n; i++)
    if ((l->box[i].kind & mask) && tsv_box_overlap(&q, &l->box[i], 0.0))
      return i;
  return -1;
}

static int inside(const tsv_layout *l, double x0, double y0, double x1, double y1)
{
  return x0 >= -0.5 && y0 >= -0.5 && x1 <= l->w + 0.5 && y1 <= l->h + 0.5;
}

static void add(tsv_layout *l, int kind, const char *what, double x0, double y0, double x1, double y1)
{
  if (l->n >= TSV_LAYOUT_MAX)
    return;
  l->box[l->n++] = (tsv_box){ x0, y0, x1, y1, kind, what };
}

int tsv_layout_reserve(tsv_layout *l, int kind, const char *what, double x0, double y0, double x1, double y1)
{
  if (kind & (TSV_BOX_PANEL | TSV_BOX_CARD)) {
    if (!inside(l, x0, y0, x1, y1) || tsv_layout_hit(l, x0, y0, x1, y1, TSV_BOX_PANEL | TSV_BOX_CARD) >= 0)
      return 0;
  }
  add(l, kind, what, x0, y0, x1, y1);
  return 1;
}

int tsv_layout_place(tsv_layout *l, const char *what, const double *xs, const double *ys, int n, double w, double h)
{
  const int hard = TSV_BOX_PANEL | TSV_BOX_CARD | TSV_BOX_LABEL;
  /* clear of everything; then on the aircraft but clear of the arrows and rings (a main gear's
   * label lies inside the aircraft's box whatever its place: without this pass it fell straight
   * to the last one and sat on its own arrows); then clear of panels and labels alone */
  const int avoid[3] = { hard | TSV_BOX_MARK | TSV_BOX_AIRCRAFT, hard | TSV_BOX_MARK, hard };
  for (int pass = 0; pass < 3; pass++)
    for (int i = 0; i < n; i++) {
      const double x0 = xs[i], y0 = ys[i], x1 = x0 + w, y1 = y0 + h;
      if (!inside(l, x0, y0, x1, y1))
        continue;
      if (tsv_layout_hit(l, x0, y0, x1, y1, avoid[pass]) >= 0)
        continue;
      add(l, TSV_BOX_LABEL, what, x0, y0, x1, y1);
      return i;
    }
  return -1;
}

void tsv_layout_free(const tsv_layout *l, double *x0, double *y0, double *x1, double *y1)
{
  double fx0 = 0, fy0 = 0, fx1 = l->w, fy1 = l->h;
  for (int i = 0; i < l->n; i++) {
    const tsv_box *b = &l->box[i];
    if (b->kind != TSV_BOX_PANEL)
      continue;
    /* each panel cuts the free area from the side that costs the least area: a column along the
     * left or right edge, or a band along the top or bottom */
    const double cut[4] = { b->x1 * l->h, (l->w - b->x0) * l->h, (l->h - b->y0) * l->w, b->y1 * l->w };
    int k = 0;
    for (int j = 1; j < 4; j++)
      if (cut[j] < cut[k])
        k = j;
    if (k == 0) fx0 = fmax(fx0, b->x1);
    else if (k == 1) fx1 = fmin(fx1, b->x0);
    else if (k == 2) fy1 = fmin(fy1, b->y0);
    else fy0 = fmax(fy0, b->y1);
  }
  if (fx1 <= fx0) { fx0 = 0; fx1 = l->w; }
  if (fy1 <= fy0) { fy0 = 0; fy1 = l->h; }
  *x0 = fx0; *y0 = fy0; *x1 = fx1; *y1 = fy1;
}

int tsv_layout_grid(double x0, double y0, double x1, double y1, int n, double gap, double tiles[][4], int *rows)
{
  if (n < 1 || n > TSV_TILES_MAX)
    return 0;
  int cols = 1;
  while (cols * cols < n)
    cols++;
  const int nr = (n + cols - 1) / cols;
  const double tw = (x1 - x0 - (cols + 1) * gap) / cols, th = (y1 - y0 - (nr + 1) * gap) / nr;
  if (tw < 1.0 || th < 1.0)
    return 0;
  for (int i = 0; i < n; i++) {
    const int c = i % cols, r = i / cols;
    const double tx0 = x0 + gap + c * (tw + gap), ty1 = y1 - gap - r * (th + gap);
    tiles[i][0] = tx0;
    tiles[i][1] = ty1 - th;
    tiles[i][2] = tx0 + tw;
    tiles[i][3] = ty1;
  }
  *rows = nr;
  return cols;
}

void tsv_layout_free_tiles(const tsv_layout *l, double *x0, double *y0, double *x1, double *y1)
{
  double fx0 = 0, fy0 = 0, fx1 = l->w, fy1 = l->h;
  for (int i = 0; i < l->n; i++) {
    const tsv_box *b = &l->box[i];
    if (b->kind != TSV_BOX_PANEL || b->y1 - b->y0 <= 0.5 * l->h)
      continue;
    if (b->x0 + b->x1 < l->w)
      fx0 = fmax(fx0, b->x1);
    else
      fx1 = fmin(fx1, b->x0);
  }
  for (int i = 0; i < l->n; i++) {
    const tsv_box *b = &l->box[i];
    if (b->kind != TSV_BOX_PANEL || b->y1 - b->y0 > 0.5 * l->h || b->x1 <= fx0 || b->x0 >= fx1)
      continue;
    if (b->y0 + b->y1 > l->h)
      fy1 = fmin(fy1, b->y0);
    else
      fy0 = fmax(fy0, b->y1);
  }
  if (fx1 <= fx0) { fx0 = 0; fx1 = l->w; }
  if (fy1 <= fy0) { fy0 = 0; fy1 = l->h; }
  *x0 = fx0; *y0 = fy0; *x1 = fx1; *y1 = fy1;
}
