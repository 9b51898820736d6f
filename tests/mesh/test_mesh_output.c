/* SPDX-License-Identifier: GPL-3.0-or-later */
/* VTU and PVD output re-read for well-formedness and counts; atomic writes leave no temp files. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "corosub/mesh.h"
#include "testlib.h"

static csub_context *ctx;
static char dir[512];

static char *slurp(const char *path)
{
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  long n = ftell(f);
  fseek(f, 0, SEEK_SET);
  char *buf = malloc((size_t)n + 1);
  if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) n = 0;
  if (buf) buf[n] = '\0';
  fclose(f);
  return buf;
}

/* Tags balanced and properly nested, no '<' inside a tag: a minimal well-formedness test. */
static int xml_well_formed(const char *s)
{
  char stack[32][64];
  int depth = 0, seen_root = 0;
  for (const char *p = strchr(s, '<'); p; p = strchr(p + 1, '<')) {
    const char *end = strchr(p, '>');
    if (!end) return 0;
    for (const char *q = p + 1; q < end; q++)
      if (*q == '<') return 0;
    if (p[1] == '?') continue;
    if (p[1] == '/') {
      size_t n = (size_t)(end - p - 2);
      if (depth == 0 || strlen(stack[depth - 1]) != n || strncmp(stack[depth - 1], p + 2, n))
        return 0;
      depth--;
    } else if (end[-1] != '/') {
      size_t n = strcspn(p + 1, " >");
      if (depth == 32 || n >= 64) return 0;
      memcpy(stack[depth], p + 1, n);
      stack[depth++][n] = '\0';
      seen_root = 1;
    }
  }
  return depth == 0 && seen_root;
}

/* Values of the DataArray whose opening tag contains `key` (e.g. Name="offsets"). */
static int array_values(const char *s, const char *key, double *out, int max)
{
  const char *p = strstr(s, key);
  if (!p) return -1;
  p = strchr(p, '>') + 1;
  const char *end = strstr(p, "</DataArray>");
  int n = 0;
  char *next;
  for (;;) {
    double v = strtod(p, &next);
    if (next == p || next > end) break;
    if (n < max) out[n] = v;
    n++;
    p = next;
  }
  return n;
}

static int count_files(void)
{
  DIR *d = opendir(dir);
  int n = 0;
  struct dirent *e;
  while (d && (e = readdir(d)) != NULL) {
    if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0) continue;
    n++;
    if (strstr(e->d_name, ".tmp")) printf("  temporary file left: %s\n", e->d_name);
    CHECK(strstr(e->d_name, ".tmp") == NULL);
  }
  if (d) closedir(d);
  return n;
}

static void test_vtu(void)
{
  csub_mesh *m = NULL;
  CHECK_OK(csub_mesh_generate(ctx,
                              &(csub_mesh_spec){.kind = CSUB_MESH_TUBE,
                                                .radius = 0.05,
                                                .length = 2,
                                                .n_circ = 4,
                                                .n_axial = 2,
                                                .half = 1},
                              &m));
  if (!m) return;
  const csub_index nn = csub_mesh_n_nodes(m), ne = csub_mesh_n_elements(m);
  CHECK(nn == 15 && ne == 8);
  const csub_real *x = csub_mesh_coordinates(m);
  csub_real u[45], temp[15], area[8], strain[8 * 3];
  for (csub_index v = 0; v < nn; v++) {
    u[3 * v] = 0;
    u[3 * v + 1] = -0.01 * x[3 * v];
    u[3 * v + 2] = 1e-3 * x[3 * v] * x[3 * v];
    temp[v] = 20 + v;
  }
  for (csub_index e = 0; e < ne; e++) {
    area[e] = csub_mesh_element_area(m, e);
    strain[3 * e] = 1e-4 * e, strain[3 * e + 1] = -2e-4, strain[3 * e + 2] = 0;
  }
  const csub_vtu_field pf[1] = {{"temperature_K", 1, temp}};
  const csub_vtu_field cf[2] = {{"area_m2", 1, area}, {"strain a<b&\"c\"", 3, strain}};
  char path[600];
  snprintf(path, sizeof path, "%s/tube.vtu", dir);
  CHECK_OK(csub_vtu_write(ctx, path, m, u, 1, pf, 2, cf));
  char *s = slurp(path);
  CHECK(s != NULL);
  if (!s) return;
  CHECK(xml_well_formed(s));
  CHECK(strstr(s, "NumberOfPoints=\"15\" NumberOfCells=\"8\"") != NULL);
  CHECK(strstr(s, "Name=\"strain a&lt;b&amp;&quot;c&quot;\" NumberOfComponents=\"3\"") != NULL);
  double buf[64];
  CHECK(array_values(s, "Name=\"displacement\"", buf, 64) == 45);
  CHECK(array_values(s, "Name=\"temperature_K\"", buf, 64) == 15);
  CHECK_CLOSE(buf[14], 34, 0, 0);
  CHECK(array_values(s, "Name=\"area_m2\"", buf, 64) == 8);
  CHECK_CLOSE(buf[3], area[3], 1e-8, 0);
  CHECK(array_values(s, "Name=\"connectivity\"", buf, 64) == 32);
  CHECK(buf[4] == 1 && buf[5] == 2 && buf[6] == 7 && buf[7] == 6); /* element 1, ring by ring */
  CHECK(array_values(s, "Name=\"offsets\"", buf, 64) == 8 && buf[7] == 32);
  int nt = array_values(s, "Name=\"types\"", buf, 64), all_quads = nt == 8;
  for (int i = 0; i < nt && i < 64; i++) all_quads = all_quads && buf[i] == 9;
  CHECK(all_quads);
  /* Points are the undeformed x (ParaView's Warp By Vector adds "displacement"). */
  const char *pts = strstr(s, "<Points>");
  CHECK(pts && array_values(pts, "<DataArray", buf, 64) == 45);
  csub_real worst = 0;
  for (int i = 0; i < 45; i++) worst = fmax(worst, fabs(buf[i] - x[i]));
  CHECK_CLOSE(worst, 0, 0, 1e-9);
  free(s);

  /* FieldData: one value per name, for the whole dataset */
  const csub_vtu_value fd[2] = {{"TimeValue", 0.25}, {"load_factor", -3.5}};
  CHECK_OK(csub_vtu_write_ex(ctx, path, m, u, 0, NULL, 0, NULL, 2, fd));
  s = slurp(path);
  CHECK(s && xml_well_formed(s));
  CHECK(s && strstr(s, "<FieldData>") != NULL);
  CHECK(s && array_values(s, "Name=\"TimeValue\"", buf, 64) == 1 && buf[0] == 0.25);
  CHECK(s && array_values(s, "Name=\"load_factor\"", buf, 64) == 1 && buf[0] == -3.5);
  free(s);
  const csub_vtu_value nanfd = {"TimeValue", NAN};
  CHECK(csub_vtu_write_ex(ctx, path, m, u, 0, NULL, 0, NULL, 1, &nanfd) == CSUB_EINPUT);

  /* Refusals leave the existing file untouched and no temporary behind. */
  char *before = slurp(path);
  temp[3] = NAN;
  CHECK(csub_vtu_write(ctx, path, m, u, 1, pf, 0, NULL) == CSUB_EINPUT);
  CHECK(strstr(csub_context_last_error(ctx), "'temperature_K' is not finite at node 3") != NULL);
  char *after = slurp(path);
  CHECK(before && after && strcmp(before, after) == 0);
  free(before);
  free(after);
  const csub_vtu_field bad = {"bad", 0, temp};
  CHECK(csub_vtu_write(ctx, path, m, NULL, 1, &bad, 0, NULL) == CSUB_EINVAL);
  snprintf(path, sizeof path, "%s/no/such/folder/x.vtu", dir);
  CHECK(csub_vtu_write(ctx, path, m, NULL, 0, NULL, 0, NULL) == CSUB_EIO);
  csub_mesh_free(&m);

  /* A beam mesh: VTK lines (type 3), no fields. */
  CHECK_OK(csub_mesh_generate(
      ctx, &(csub_mesh_spec){.kind = CSUB_MESH_LINE, .length = 1, .n_axial = 3}, &m));
  snprintf(path, sizeof path, "%s/beam.vtu", dir);
  CHECK_OK(csub_vtu_write(ctx, path, m, NULL, 0, NULL, 0, NULL));
  s = slurp(path);
  CHECK(s && xml_well_formed(s));
  CHECK(s && array_values(s, "Name=\"types\"", buf, 64) == 3 && buf[0] == 3);
  CHECK(s && array_values(s, "Name=\"offsets\"", buf, 64) == 3 && buf[2] == 6);
  CHECK(s && strstr(s, "<PointData>") == NULL && strstr(s, "<CellData>") == NULL);
  free(s);
  csub_mesh_free(&m);
  CHECK(count_files() == 2);
}

static int count_datasets(const char *path)
{
  char *s = slurp(path);
  if (!s) return -1;
  int n = xml_well_formed(s) ? 0 : -2;
  for (const char *p = strstr(s, "<DataSet"); p && n >= 0; p = strstr(p + 1, "<DataSet")) n++;
  free(s);
  return n;
}

static void test_pvd(void)
{
  char path[600];
  snprintf(path, sizeof path, "%s/series.pvd", dir);
  csub_pvd *pvd = NULL;
  CHECK_OK(csub_pvd_open(ctx, path, &pvd));
  CHECK(count_datasets(path) == 0); /* valid from the start */
  const char *files[3] = {"step_0000.vtu", "step_0001.vtu", "a&b.vtu"};
  for (int k = 0; k < 3; k++) {
    CHECK_OK(csub_pvd_add(ctx, pvd, 0.1 * k, files[k]));
    CHECK(csub_pvd_count(pvd) == k + 1);
    /* What an interrupted run leaves: a complete file listing the steps so far. */
    CHECK(count_datasets(path) == k + 1);
  }
  char *s = slurp(path);
  CHECK(s && strstr(s, "timestep=\"0.20000000000000001\"") != NULL);
  CHECK(s && strstr(s, "file=\"a&amp;b.vtu\"") != NULL);
  free(s);
  CHECK(csub_pvd_add(ctx, pvd, NAN, "x.vtu") == CSUB_EINVAL && csub_pvd_count(pvd) == 3);
  CHECK_OK(csub_pvd_close(ctx, &pvd));
  CHECK(pvd == NULL);
  CHECK_OK(csub_pvd_close(ctx, &pvd));
  CHECK(count_datasets(path) == 3);
  snprintf(path, sizeof path, "%s/no/such/folder/s.pvd", dir);
  pvd = (csub_pvd *)ctx;
  CHECK(csub_pvd_open(ctx, path, &pvd) == CSUB_EIO && pvd == NULL);
  CHECK(count_files() == 3);
}

static void cleanup(void)
{
  const char *names[] = {"tube.vtu", "beam.vtu", "series.pvd"};
  char path[600];
  for (int i = 0; i < 3; i++) {
    snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    remove(path);
  }
  CHECK(rmdir(dir) == 0);
}

int main(void)
{
  const char *base = getenv("TMPDIR");
  snprintf(dir, sizeof dir, "%s/csub_mesh_output_XXXXXX", base && *base ? base : "/tmp");
  if (mkdtemp(dir) == NULL) {
    printf("cannot create a temporary folder\n");
    return 1;
  }
  CHECK_OK(csub_context_create(&ctx));
  test_vtu();
  test_pvd();
  cleanup();
  csub_context_free(&ctx);
  return csub_test_summary("test_mesh_output");
}
