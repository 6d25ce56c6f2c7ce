#include "tso_csv.h"

#define DEG (180.0 / TS_PI)

/* + 0.0 turns -0.0 into 0.0, so that a symmetric run prints "0", never "-0" */
static double z(double v) { return v + 0.0; }

int tso_csv_header(FILE *f) { return fprintf(f, "%s\n", TSO_CSV_HEADER); }

int tso_csv_row(FILE *f, const ts_sample *p)
{
  const ts_state *s = &p->s;
  const int a = fprintf(f,
                        "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,"
                        "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,",
                        z(s->t), z(s->x), z(s->y), z(s->psi * DEG), z(s->vx), z(s->vy), z(s->r * DEG), z(p->delta * DEG),
                        z(p->alpha[0] * DEG), z(p->alpha[1] * DEG), z(p->alpha[2] * DEG),
                        z(p->fx[0]), z(p->fx[1]), z(p->fx[2]), z(p->fy[0]), z(p->fy[1]), z(p->fy[2]),
                        z(p->fz[0]), z(p->fz[1]), z(p->fz[2]), z(p->drag), z(p->lift),
                        z(p->thrust_left), z(p->thrust_right));
  if (a < 0)
    return a;
  const int b = fprintf(f, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d\n",
                        z(p->brake[1]), z(p->brake[2]), z(p->brake_cmd[1]), z(p->brake_cmd[2]), z(p->slip[1]),
                        z(p->slip[2]), z(p->use[0]), z(p->use[1]), z(p->use[2]), z(p->flim[0]), z(p->flim[1]),
                        z(p->flim[2]), z(p->thrust_reverse), z(p->drag_runway), z(p->decel), p->autobrake);
  return b < 0 ? b : a + b;
}
