/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Replays every input found by fuzzing (tests/reliability/regress/) through its reader. */
#include <dirent.h>
#include <stdio.h>
#include <string.h>

#include "corosub/mesh.h"
#include "corosub/model.h"
#include "testlib.h"

#define REGRESS_DIR "tests/reliability/regress"

/* Is msg "<path>:<digits>:" (a located error)? */
static int located(const char *msg, const char *path)
{
  size_t n = strlen(path);
  if (strncmp(msg, path, n) != 0 || msg[n] != ':') return 0;
  const char *p = msg + n + 1;
  int digits = 0;
  while (*p >= '0' && *p <= '9') p++, digits++;
  return digits > 0 && *p == ':';
}

int main(void)
{
  csub_context *ctx = NULL;
  CHECK_OK(csub_context_create(&ctx));
  DIR *dir = opendir(REGRESS_DIR);
  CHECK(dir != NULL);
  int n_model = 0, n_mesh = 0;
  struct dirent *de;
  while (dir && (de = readdir(dir)) != NULL) {
    const char *name = de->d_name, *dot = strrchr(name, '.');
    if (name[0] == '.' || dot == NULL) continue;
    char path[512];
    snprintf(path, sizeof path, "%s/%s", REGRESS_DIR, name);
    csub_context_clear_error(ctx);
    if (strcmp(dot, ".yaml") == 0) {
      /* Each was a hang, crash or leak of the parser: it must now be refused
       * quickly (ctest's timeout catches a hang), located in the file. */
      csub_model *m = NULL;
      int rc = csub_model_load(ctx, path, 0, NULL, &m);
      int ok = rc == CSUB_EINPUT && m == NULL && located(csub_context_last_error(ctx), path);
      if (!ok)
        fprintf(stderr, "%s: status %d, message '%s'\n", name, rc, csub_context_last_error(ctx));
      CHECK(ok);
      csub_model_free(&m);
      n_model++;
    } else if (strcmp(dot, ".msh") == 0) {
      csub_mesh *mesh = NULL;
      int rc = csub_mesh_read_gmsh(ctx, path, &mesh);
      int ok = rc == CSUB_EINPUT && mesh == NULL && located(csub_context_last_error(ctx), path);
      if (!ok)
        fprintf(stderr, "%s: status %d, message '%s'\n", name, rc, csub_context_last_error(ctx));
      CHECK(ok);
      csub_mesh_free(&mesh);
      n_mesh++;
    }
  }
  if (dir) closedir(dir);
  printf("regress: model_inputs = %d\nregress: mesh_inputs = %d\n", n_model, n_mesh);
  CHECK(n_model + n_mesh >= 2);
  csub_context_free(&ctx);
  return csub_test_summary("test_regress");
}
