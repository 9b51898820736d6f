/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The buckled shape of a tube from a run's VTU series (seed Fig. 11): the local radial
 * deflection relative to each cross-section's best-fit rigid motion, which removes the
 * hub rotation and the global bending of the tube and leaves the buckle of its wall. */
#define _POSIX_C_SOURCE 200809L
#include "plot_shape.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "corosub/so3.h"

enum { SHAPE_PATH = 4200, GN_ITERS = 60 };

/* The whole file, NUL-terminated; NULL if unreadable. */
static char *slurp(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (f == NULL) return NULL;
  size_t cap = 1 << 20, n = 0;
  char *buf = malloc(cap);
  while (buf) {
    n += fread(buf + n, 1, cap - 1 - n, f);
    if (n < cap - 1) break;
    char *b = realloc(buf, cap *= 2);
    if (b == NULL) {
      free(buf);
      buf = NULL;
    } else {
      buf = b;
    }
  }
  if (ferror(f)) {
    free(buf);
    buf = NULL;
  }
  fclose(f);
  if (buf) buf[n] = '\0';
  return buf;
}

/* The count numbers of the ascii DataArray whose opening tag contains `key` (after the
 * first `after` when not NULL), as the VTU writer of src/mesh writes them. 0 ok. */
static int vtu_array(const char *xml, const char *after, const char *key, long count, double *out)
{
  const char *p = xml;
  if (after && (p = strstr(p, after)) == NULL) return -1;
  for (;;) {
    p = strstr(p, "<DataArray");
    if (p == NULL) return -1;
    const char *end = strchr(p, '>');
    if (end == NULL) return -1;
    const char *k = strstr(p, key);
    if (k && k < end) {
      p = end + 1;
      break;
    }
    p = end + 1;
  }
  for (long i = 0; i < count; i++) {
    char *e;
    out[i] = strtod(p, &e);
    if (e == p) return -1;
    p = e;
  }
  return 0;
}

/* Circle through a section's reference nodes in the y-z plane (algebraic fit
 * y^2 + z^2 = 2 yc y + 2 zc z + c, exact for points on a circle): centre and radius.
 * 0 ok, -1 degenerate. */
static int fit_circle(const double *X, long n, double *yc, double *zc, double *r)
{
  double A[3][4] = {{0}};
  for (long i = 0; i < n; i++) {
    double y = X[3 * i + 1], z = X[3 * i + 2], row[4] = {2 * y, 2 * z, 1, y * y + z * z};
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 4; b++) A[a][b] += row[a] * row[b];
  }
  for (int c = 0; c < 3; c++) { /* Gauss-Jordan with partial pivoting */
    int piv = c;
    for (int a = c + 1; a < 3; a++)
      if (fabs(A[a][c]) > fabs(A[piv][c])) piv = a;
    if (!(fabs(A[piv][c]) > 1e-300)) return -1;
    for (int b = 0; b < 4; b++) {
      double t = A[c][b];
      A[c][b] = A[piv][b];
      A[piv][b] = t;
    }
    for (int a = 0; a < 3; a++) {
      if (a == c) continue;
      double f = A[a][c] / A[c][c];
      for (int b = c; b < 4; b++) A[a][b] -= f * A[c][b];
    }
  }
  *yc = A[0][3] / A[0][0];
  *zc = A[1][3] / A[1][1];
  double r2 = A[2][3] / A[2][2] + *yc * *yc + *zc * *zc;
  if (!(r2 > 0)) return -1;
  *r = sqrt(r2);
  return 0;
}

/* 3x3 symmetric solve by Cramer's rule; 0 ok. */
static int solve3(const double A[9], const double b[3], double x[3])
{
  double det = A[0] * (A[4] * A[8] - A[5] * A[7]) - A[1] * (A[3] * A[8] - A[5] * A[6]) +
               A[2] * (A[3] * A[7] - A[4] * A[6]);
  if (!(fabs(det) > 1e-300)) return -1;
  for (int c = 0; c < 3; c++) {
    double M[9];
    memcpy(M, A, sizeof M);
    for (int r = 0; r < 3; r++) M[3 * r + c] = b[r];
    x[c] = (M[0] * (M[4] * M[8] - M[5] * M[7]) - M[1] * (M[3] * M[8] - M[5] * M[6]) +
            M[2] * (M[3] * M[7] - M[4] * M[6])) /
           det;
  }
  return 0;
}

/* The rotation R minimizing sum |R a_i - b_i|^2 (a, b centred on their centroids):
 * Gauss-Newton on SO(3), R <- exp(omega) R with (sum |c|^2 I - c c^T) omega =
 * sum c x (b - c), c = R a. Converges from the identity for the section rotations of a
 * bent tube (well below pi). */
static void fit_rotation(const double *a, const double *b, long n, double R[9])
{
  static const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  memcpy(R, I, sizeof I);
  for (int it = 0; it < GN_ITERS; it++) {
    double A[9] = {0}, g[3] = {0}, om[3];
    for (long i = 0; i < n; i++) {
      double c[3], e[3];
      csub_so3_rotate(R, &a[3 * i], c);
      for (int k = 0; k < 3; k++) e[k] = b[3 * i + k] - c[k];
      double cc = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
      for (int r = 0; r < 3; r++)
        for (int q = 0; q < 3; q++) A[3 * r + q] += (r == q ? cc : 0) - c[r] * c[q];
      g[0] += c[1] * e[2] - c[2] * e[1];
      g[1] += c[2] * e[0] - c[0] * e[2];
      g[2] += c[0] * e[1] - c[1] * e[0];
    }
    if (solve3(A, g, om) != 0) return;
    double Q[9], Rn[9];
    csub_so3_exp(om, Q);
    csub_so3_compose(Q, R, Rn);
    memcpy(R, Rn, sizeof Rn);
    if (sqrt(om[0] * om[0] + om[1] * om[1] + om[2] * om[2]) < 1e-14) break;
  }
}

/* The sections of the reference nodes: consecutive nodes of one x. 0 ok (n_ring equal
 * for all, >= 3), 1 not a tube along x. */
static int group_rings(const double *X, long np, long *n_rings, long *n_ring)
{
  double scale = 0;
  for (long i = 0; i < 3 * np; i++) scale = fmax(scale, fabs(X[i]));
  double tol = 1e-9 * (scale > 0 ? scale : 1);
  long per = 0;
  while (per < np && fabs(X[3 * per] - X[0]) <= tol) per++;
  if (per < 3 || np % per != 0) return 1;
  for (long i = 0; i < np; i++)
    if (fabs(X[3 * i] - X[3 * (i - i % per)]) > tol) return 1;
  for (long j = 1; j < np / per; j++)
    if (!(X[3 * j * per] > X[3 * (j - 1) * per] + tol)) return 1;
  *n_rings = np / per;
  *n_ring = per;
  return 0;
}

/* w of every node for one state; *wmax its largest |w| at node *imax. 0 ok, 1 not a
 * tube, -1 out of memory. */
static int radial_deflection(const double *X, const double *u, long nr, long per, double *w,
                             double *theta, double *wmax, long *imax)
{
  double *a = malloc((size_t)per * 3 * sizeof *a), *b = malloc((size_t)per * 3 * sizeof *b);
  if (a == NULL || b == NULL) {
    free(a);
    free(b);
    return -1;
  }
  *wmax = -1;
  *imax = 0;
  int rc = 0;
  for (long j = 0; j < nr && rc == 0; j++) {
    const double *Xj = X + 3 * j * per, *uj = u + 3 * j * per;
    double yc, zc, rad, ca[3] = {0}, cb[3] = {0}, R[9];
    if (fit_circle(Xj, per, &yc, &zc, &rad) != 0) {
      rc = 1;
      break;
    }
    for (long i = 0; i < per; i++)
      for (int k = 0; k < 3; k++) {
        ca[k] += Xj[3 * i + k] / (double)per;
        cb[k] += (Xj[3 * i + k] + uj[3 * i + k]) / (double)per;
      }
    for (long i = 0; i < per; i++)
      for (int k = 0; k < 3; k++) {
        a[3 * i + k] = Xj[3 * i + k] - ca[k];
        b[3 * i + k] = Xj[3 * i + k] + uj[3 * i + k] - cb[k];
      }
    fit_rotation(a, b, per, R);
    for (long i = 0; i < per; i++) {
      double back[3], er[3] = {0, Xj[3 * i + 1] - yc, Xj[3 * i + 2] - zc};
      double len = sqrt(er[1] * er[1] + er[2] * er[2]);
      if (fabs(len - rad) > 1e-6 * rad) { /* not on the circle: not a tube section */
        rc = 1;
        break;
      }
      csub_so3_rotate_t(R, &b[3 * i], back); /* the deformed node in the section's frame */
      double wi = 0;
      for (int k = 0; k < 3; k++) wi += (back[k] - a[3 * i + k]) * er[k] / len;
      w[j * per + i] = wi;
      /* continuous along the section (a half tube's last node must not wrap to -180) */
      double deg = atan2(er[2], er[1]) * 180 / 3.14159265358979323846;
      if (i > 0) {
        double prev = theta[j * per + i - 1];
        while (deg - prev > 180) deg -= 360;
        while (deg - prev < -180) deg += 360;
      }
      theta[j * per + i] = deg;
      if (fabs(wi) > *wmax) {
        *wmax = fabs(wi);
        *imax = j * per + i;
      }
    }
  }
  free(a);
  free(b);
  return rc;
}

void cli_shape_free(cli_shape *s)
{
  free(s->x);
  free(s->theta);
  free(s->w);
  memset(s, 0, sizeof *s);
}

int cli_shape_buckled(const char *dir, double from, cli_shape *s, char *why, unsigned long why_size)
{
  memset(s, 0, sizeof *s);
  char path[SHAPE_PATH];
  snprintf(path, sizeof path, "%s/run.pvd", dir);
  char *pvd = slurp(path);
  if (pvd == NULL) {
    snprintf(why, why_size, "no run.pvd");
    return 1;
  }
  int rc = 1;
  long np = 0, nr = 0, per = 0;
  double *X = NULL, *u = NULL, *w = NULL, *th = NULL;
  snprintf(why, why_size, "no VTU state at t >= %g s in run.pvd", from);
  for (const char *p = strstr(pvd, "<DataSet"); p; p = strstr(p + 1, "<DataSet")) {
    const char *ts = strstr(p, "timestep=\""), *fs = strstr(p, "file=\""), *end = strchr(p, '>');
    if (!ts || !fs || !end || ts > end || fs > end) continue;
    double t = strtod(ts + 10, NULL);
    if (!isnan(from) && t < from) continue;
    char file[256];
    size_t n = strcspn(fs + 6, "\"");
    if (n >= sizeof file) continue;
    memcpy(file, fs + 6, n);
    file[n] = '\0';
    snprintf(path, sizeof path, "%s/%s", dir, file);
    char *xml = slurp(path);
    const char *npp = xml ? strstr(xml, "NumberOfPoints=\"") : NULL;
    long n_this = npp ? strtol(npp + 16, NULL, 10) : 0;
    if (xml == NULL || n_this <= 0 || (np && n_this != np)) {
      fprintf(stderr, "corosub: error: %s: not a VTU state of this run\n", path);
      free(xml);
      rc = -1;
      break;
    }
    if (np == 0) {
      np = n_this;
      X = malloc((size_t)np * 3 * sizeof *X);
      u = malloc((size_t)np * 3 * sizeof *u);
      w = malloc((size_t)np * sizeof *w);
      th = malloc((size_t)np * sizeof *th);
      s->w = malloc((size_t)np * sizeof *s->w);
      s->theta = malloc((size_t)np * sizeof *s->theta);
      if (!X || !u || !w || !th || !s->w || !s->theta) {
        free(xml);
        rc = -1;
        break;
      }
    }
    /* deformation_in_frame_m (the hub's rotation removed) where written, else the
     * displacement: each section's rigid fit removes the rigid part either way */
    if (vtu_array(xml, "<Points>", "", 3 * np, X) != 0 ||
        (vtu_array(xml, NULL, "Name=\"deformation_in_frame_m\"", 3 * np, u) != 0 &&
         vtu_array(xml, NULL, "Name=\"displacement\"", 3 * np, u) != 0)) {
      fprintf(stderr, "corosub: error: %s: no Points or displacement DataArray (ascii)\n", path);
      free(xml);
      rc = -1;
      break;
    }
    free(xml);
    if (nr == 0 && group_rings(X, np, &nr, &per) != 0) {
      snprintf(why, why_size, "the mesh is not a tube along x (cross-sections of equal x)");
      rc = 1;
      break;
    }
    double wmax;
    long imax;
    int r = radial_deflection(X, u, nr, per, w, th, &wmax, &imax);
    if (r != 0) {
      if (r > 0) snprintf(why, why_size, "the cross-sections are not circles");
      rc = r;
      break;
    }
    s->n_states++;
    if (rc == 1 || wmax > s->w_max) {
      rc = 0;
      s->w_max = wmax;
      s->time = t;
      s->w_max_x = X[3 * (imax - imax % per)];
      s->w_max_theta = th[imax];
      snprintf(s->file, sizeof s->file, "%s", file);
      double *tmp = s->w;
      s->w = w;
      w = tmp;
      tmp = s->theta;
      s->theta = th;
      th = tmp;
    }
  }
  if (rc == 0) {
    s->n_rings = nr;
    s->n_ring = per;
    s->x = malloc((size_t)nr * sizeof *s->x);
    if (s->x == NULL) {
      rc = -1;
    } else {
      for (long j = 0; j < nr; j++) s->x[j] = X[3 * j * per];
    }
  }
  free(pvd);
  free(X);
  free(u);
  free(w);
  free(th);
  if (rc != 0) {
    long n_states = s->n_states;
    cli_shape_free(s);
    s->n_states = n_states;
  }
  return rc;
}
