#include "tso_acmi.h"

#include <math.h>

#define DEG (180.0 / TS_PI)
#define WGS84_A 6378137.0
#define WGS84_E2 6.69437999014e-3

void tso_acmi_offsets(const tso_acmi_place *p, double x, double y, double *dlat, double *dlon)
{
  const double c = cos(p->heading), s = sin(p->heading);
  const double north = x * c - y * s, east = x * s + y * c;
  const double phi = p->latitude / DEG, w = sqrt(1.0 - WGS84_E2 * sin(phi) * sin(phi));
  const double r_meridian = WGS84_A * (1.0 - WGS84_E2) / (w * w * w), r_normal = WGS84_A / w;
  *dlat = north / r_meridian * DEG;
  *dlon = east / (r_normal * cos(phi)) * DEG;
}

int tso_acmi_write(FILE *f, const tso_acmi_place *p, const char *title, const char *aircraft, const ts_trajectory *tr,
                   double t0, double dt, double stamp_dt, long n, long hold)
{
  int rc = fprintf(f, "FileType=text/acmi/tacview\nFileVersion=2.2\n"
                      "0,ReferenceTime=2017-05-31T00:00:00Z\n0,DataSource=taxisim\n0,Title=%s\n"
                      "0,ReferenceLongitude=%.7f\n0,ReferenceLatitude=%.7f\n",
                   title, p->longitude, p->latitude);
  for (long k = 0; k < n && rc >= 0; k++) {
    const double t = t0 + (double)(k < hold ? hold : k) * dt;
    ts_sample s;
    ts_trajectory_at(tr, t, &s);
    double dlat, dlon;
    tso_acmi_offsets(p, s.s.x, s.s.y, &dlat, &dlon);
    double yaw = fmod((s.s.psi + p->heading) * DEG, 360.0);
    if (yaw < 0)
      yaw += 360.0;
    rc = fprintf(f, "#%.4f\n", (double)k * stamp_dt);
    if (rc >= 0 && k == 0)
      rc = fprintf(f, "101,T=%.9f|%.9f|%.2f|0|%.3f|%.3f,Name=%s,Type=Air+FixedWing,Color=Blue,CallSign=%s\n", dlon, dlat,
                   p->altitude + s.height, s.pitch * DEG, yaw, aircraft, title);
    else if (rc >= 0) /* T = lon|lat|alt|roll|pitch|yaw: after lift-off the climb's height and pitch */
      rc = fprintf(f, "101,T=%.9f|%.9f|%.2f|0|%.3f|%.3f\n", dlon, dlat, p->altitude + s.height, s.pitch * DEG, yaw);
  }
  return rc;
}
