/* tsv_camera.h: a top-down orthographic camera. Maps earth coordinates (north X, east Y, metres)
 * to pixels (origin bottom-left, y up) of a w x h frame: the view centre (cx north, cy east) is at
 * the frame centre, `up` is the bearing that points up the frame, mpp the metres per pixel. */
#ifndef TSV_CAMERA_H
#define TSV_CAMERA_H

typedef struct tsv_camera {
  double cx, cy;     /* [m] view centre, north and east */
  double up;         /* [rad] bearing shown pointing up (0 = north-up, psi = heading-up) */
  double mpp;        /* [m/px] */
  int w, h;          /* [px] */
} tsv_camera;

/* Pixel position of an earth point. */
void tsv_camera_to_px(const tsv_camera *c, double north, double east, double *px, double *py);

/* Column-major 3x3 matrix taking world layer vertices (x = east, y = north, 1) to GL clip space. */
void tsv_camera_matrix(const tsv_camera *c, float m[9]);

/* The smallest 1-2-5 step not below v (v > 0): 1, 2, 5, 10, 20, ... */
double tsv_nice_step(double v);

/* The largest 1-2-5 step not above v (v > 0). */
double tsv_nice_floor(double v);

#endif
