/* SPDX-License-Identifier: GPL-3.0-or-later */
/* libFuzzer target: the YAML model-file parser (csub_model_load) on arbitrary bytes. */
#include "corosub/model.h"
#include "fuzz_file.h"

/* The input is the model file. Relative includes and mesh files are resolved
 * against the temporary folder, so they normally fail to open: that path is
 * fuzzed too. A successful load must give a model that frees cleanly. */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  const char *path = fuzz_write_input(data, size, ".yaml");
  if (path == NULL) return 0;
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx) != CSUB_OK) return 0;
  csub_model *model = NULL;
  int rc = csub_model_load(ctx, path, 0, NULL, &model);
  if (rc != CSUB_OK && model != NULL) abort(); /* contract: *out is NULL on failure */
  if (rc != CSUB_OK && csub_context_last_error(ctx)[0] == '\0') abort(); /* a reason */
  if (rc == CSUB_OK) {
    char hash[65];
    csub_model_hash(model, hash);
    if (strlen(hash) != 64) abort();
  }
  csub_model_free(&model);
  csub_context_free(&ctx);
  return 0;
}
