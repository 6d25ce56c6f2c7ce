#!/usr/bin/env python3
"""Writes scenarios/airports/example.geojson: a SYNTHETIC airport layout (no real data) drawn in
taxisim's sim axes and exported as GeoJSON (WGS-84 lon/lat) tagged the way OpenStreetMap tags
aerodromes. Origin 45.0 N, 10.0 E, sim X axis true heading 090 (so runway 09/27 lies along X).

Sim axes: X along runway 09 (east), Y to its right (south), metres.
  runway 09/27   centreline (0,0)-(2500,0), 45 m wide (LineString + width), turn pads at both ends
  taxiway A      parallel, Y = 168 m (ICAO code C instrument separation), 15 m wide
  taxiway B1, B2 90 deg connectors at X = 100 and 2400, with 20 m fillets at the four corners of each junction
  taxiway C      rapid exit: 550 m turn-off curve through 30 deg from X = 1400, then straight to A
  holding positions on B1 and B2, 90 m from the runway centreline
  apron          X 600..900, Y 190..350 (south of A), with a building and a mast beyond it
Usage: scripts/make_example_airport.py > scenarios/airports/example.geojson
"""
import json, math

LAT0, LON0, HEAD = 45.0, 10.0, math.radians(90.0)
A, F = 6378137.0, 1 / 298.257223563
E2 = F * (2 - F)

def ecef(lon, lat):
    ph, la = math.radians(lat), math.radians(lon)
    n = A / math.sqrt(1 - E2 * math.sin(ph) ** 2)
    return (n * math.cos(ph) * math.cos(la), n * math.cos(ph) * math.sin(la), n * (1 - E2) * math.sin(ph))

def forward(lon, lat):  # the same as tsc_airport_project
    p0, p = ecef(LON0, LAT0), ecef(lon, lat)
    dx, dy, dz = p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]
    ph, la = math.radians(LAT0), math.radians(LON0)
    e = -math.sin(la) * dx + math.cos(la) * dy
    n = -math.sin(ph) * math.cos(la) * dx - math.sin(ph) * math.sin(la) * dy + math.cos(ph) * dz
    return (n * math.cos(HEAD) + e * math.sin(HEAD), -n * math.sin(HEAD) + e * math.cos(HEAD))

def inverse(x, y):
    lon, lat = LON0, LAT0
    for _ in range(6):  # Newton on the forward projection (metres per degree from finite differences)
        fx, fy = forward(lon, lat)
        h = 1e-6
        ax, ay = forward(lon + h, lat)
        bx, by = forward(lon, lat + h)
        j = ((ax - fx) / h, (bx - fx) / h, (ay - fy) / h, (by - fy) / h)
        det = j[0] * j[3] - j[1] * j[2]
        rx, ry = x - fx, y - fy
        lon += (j[3] * rx - j[1] * ry) / det
        lat += (-j[2] * rx + j[0] * ry) / det
    return [round(lon, 10), round(lat, 10)]

feats = []
def line(pts, **tags):
    feats.append({"type": "Feature", "properties": tags,
                  "geometry": {"type": "LineString", "coordinates": [inverse(x, y) for x, y in pts]}})
def poly(pts, **tags):
    ring = [inverse(x, y) for x, y in pts]
    ring.append(ring[0])
    feats.append({"type": "Feature", "properties": tags, "geometry": {"type": "Polygon", "coordinates": [ring]}})

line([(0, 0), (2500, 0)], aeroway="runway", ref="09/27", width="45", surface="asphalt")
# turn pads on the taxiway side (Y > 0) at both ends: 17.5 m extra width over 45 m, tapered over 60 m
poly([(0, 22.5), (0, 40), (45, 40), (105, 22.5)], aeroway="runway", description="turn pad 09")
poly([(2500, 22.5), (2500, 40), (2455, 40), (2395, 22.5)], aeroway="runway", description="turn pad 27")
line([(0, 168), (2500, 168)], aeroway="taxiway", ref="A", width="15")
for ref, xc in (("B1", 100.0), ("B2", 2400.0)):
    line([(xc, 168), (xc, 0)], aeroway="taxiway", ref=ref, width="15")
    line([(xc - 7.5, 90), (xc + 7.5, 90)], aeroway="holding_position", ref=ref)
    rf = 20.0
    # fillets: at the junction with A (corners on the runway side, y = 160.5) and with the runway (y = 22.5)
    for sx in (-1, 1):
        for (yc, sy) in ((160.5, -1), (22.5, 1)):
            cx, cy = xc + sx * 7.5, yc
            ox, oy = cx + sx * rf, cy + sy * rf           # arc centre
            pts = [(cx, cy), (cx + sx * rf, cy)]
            for k in range(1, 12):
                t = math.pi / 2 * k / 12
                pts.append((ox - sx * rf * math.sin(t), oy - sy * rf * math.cos(t)))
            pts.append((cx, cy + sy * rf))
            poly(pts, aeroway="taxiway", description="fillet %s" % ref)
# rapid exit C: 550 m curve through 30 deg from the runway centreline at X = 1400, then straight to A
r, x0 = 550.0, 1400.0
pts = [(x0 + r * math.sin(math.radians(a)), r * (1 - math.cos(math.radians(a)))) for a in range(0, 31, 3)]
xe = pts[-1][0] + (168 - pts[-1][1]) / math.tan(math.radians(30))
pts.append((xe, 168))
line(pts, aeroway="taxiway", ref="C", width="15", description="rapid exit")
poly([(600, 175.5), (900, 175.5), (900, 350), (600, 350)], aeroway="apron", ref="North")
poly([(600, 380), (720, 380), (720, 420), (600, 420)], building="hangar")
poly([(850, 370), (854, 370), (854, 374), (850, 374)], man_made="mast")

print(json.dumps({"type": "FeatureCollection",
                  "description": "SYNTHETIC example layout for taxisim (scripts/make_example_airport.py); "
                                 "not a real airport, no OpenStreetMap data",
                  "features": feats}, indent=1))
