/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The result folder of a verb: one naming rule, never mixing two studies' files, and
 * a manifest of what corosub wrote there (what --force clears). */
#define _XOPEN_SOURCE 700
#include <dirent.h>
#include <errno.h>
#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli/cli.h"
#include "corosub/output.h"

/* DIR/.corosub-manifest: "keep NAME" for the entries that were there before corosub
 * first wrote into DIR (never touched), "wrote NAME" for corosub's own, and the line
 * "complete" once the verb has ended. A folder whose verb was killed (no "complete")
 * has every entry not kept counted as corosub's. */
static const char MANIFEST[] = ".corosub-manifest";
enum { MAX_ENTRIES = 4096 };

typedef struct listing {
  int n;
  char *name[MAX_ENTRIES];
  unsigned char keep[MAX_ENTRIES];
} listing;

static void listing_free(listing *l)
{
  for (int i = 0; i < l->n; i++) free(l->name[i]);
  l->n = 0;
}

static int by_name(const void *a, const void *b)
{
  return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Entries of dir (not ".", "..", the manifest); -1 if dir cannot be read. */
static int list_dir(const char *dir, listing *l)
{
  memset(l, 0, sizeof *l);
  DIR *d = opendir(dir);
  if (d == NULL) return -1;
  for (struct dirent *e; (e = readdir(d)) != NULL && l->n < MAX_ENTRIES;) {
    if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..") || !strcmp(e->d_name, MANIFEST))
      continue;
    if ((l->name[l->n] = strdup(e->d_name)) == NULL) break;
    l->n++;
  }
  closedir(d);
  qsort(l->name, (size_t)l->n, sizeof l->name[0], by_name);
  return 0;
}

/* Mark the entries that are not corosub's: those the manifest keeps and, when its verb
 * ended ("complete"), those it does not list as written (put there since). Returns 1 if
 * there is a manifest. */
static int read_manifest(const char *dir, listing *l)
{
  char path[4200], line[1200];
  snprintf(path, sizeof path, "%s/%s", dir, MANIFEST);
  FILE *f = fopen(path, "r");
  if (f == NULL) return 0;
  unsigned char *wrote = calloc((size_t)l->n + 1, 1);
  int complete = 0;
  while (fgets(line, sizeof line, f)) {
    line[strcspn(line, "\n")] = '\0';
    if (strcmp(line, "complete") == 0) complete = 1;
    int keep = strncmp(line, "keep ", 5) == 0, w = strncmp(line, "wrote ", 6) == 0;
    for (int i = 0; i < l->n && (keep || w); i++)
      if (strcmp(l->name[i], line + (keep ? 5 : 6)) == 0) {
        if (keep)
          l->keep[i] = 1;
        else if (wrote)
          wrote[i] = 1;
      }
  }
  fclose(f);
  for (int i = 0; i < l->n && complete && wrote; i++)
    if (!wrote[i]) l->keep[i] = 1;
  free(wrote);
  return 1;
}

/* Does a folder without a manifest hold results (of a corosub from before manifests)?
 * The files every verb writes. */
static int looks_like_results(const char *name)
{
  static const char *const ends[] = {".csv",  ".csv.partial", ".vtu",           ".pvd",
                                     ".json", ".journal",     "checkpoint.bin", ".png"};
  size_t n = strlen(name);
  for (size_t k = 0; k < sizeof ends / sizeof ends[0]; k++) {
    size_t m = strlen(ends[k]);
    if (n >= m && strcmp(name + n - m, ends[k]) == 0) return 1;
  }
  return strcmp(name, "points") == 0;
}

static int write_manifest(csub_context *ctx, const char *dir, const listing *l, int complete)
{
  char path[4200];
  snprintf(path, sizeof path, "%s/%s", dir, MANIFEST);
  size_t cap = 256;
  for (int i = 0; i < l->n; i++) cap += strlen(l->name[i]) + 8;
  char *text = malloc(cap);
  if (text == NULL) return CSUB_ENOMEM;
  size_t len = (size_t)snprintf(text, cap,
                                "# corosub result folder: what corosub wrote here "
                                "(--force clears those entries, never the kept)\n");
  for (int i = 0; i < l->n; i++)
    len += (size_t)snprintf(text + len, cap - len, "%s %s\n", l->keep[i] ? "keep" : "wrote",
                            l->name[i]);
  if (complete) len += (size_t)snprintf(text + len, cap - len, "complete\n");
  int rc = csub_write_file_atomic(ctx, path, text, len);
  free(text);
  return rc;
}

static int remove_one(const char *path, const struct stat *sb, int flag, struct FTW *ftw)
{
  (void)sb;
  (void)flag;
  (void)ftw;
  return remove(path);
}

void cli_result_dir_name(const cli_args *args, const csub_model *model, char *dir, size_t size)
{
  if (args->output_dir) {
    snprintf(dir, size, "%s", args->output_dir);
  } else {
    const char *base = model->outputs.directory;
    if (base[0])
      snprintf(dir, size, "%s-%s", base, args->verb);
    else
      snprintf(dir, size, "results/%s-%s", model->name, args->verb);
  }
  size_t n = strlen(dir);
  while (n > 1 && dir[n - 1] == '/') dir[--n] = '\0';
}

int cli_result_dir_open(csub_context *ctx, const cli_args *args, const char *dir)
{
  listing l;
  struct stat sb;
  if (stat(dir, &sb) == 0 && !S_ISDIR(sb.st_mode))
    return CSUB_ERROR(ctx, CSUB_EIO,
                      "%s: exists and is not a folder (expected a result "
                      "folder for -o)",
                      dir);
  if (list_dir(dir, &l) != 0) {
    if (errno != ENOENT)
      return CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot read the folder: %s", dir, strerror(errno));
    int rc = csub_mkdir_p(ctx, dir);
    if (rc) return rc;
    memset(&l, 0, sizeof l);
    return write_manifest(ctx, dir, &l, 0);
  }
  int has_manifest = read_manifest(dir, &l), n_results = 0;
  for (int i = 0; i < l.n; i++) {
    if (!has_manifest) l.keep[i] = !looks_like_results(l.name[i]);
    n_results += !l.keep[i];
  }
  int rc = CSUB_OK;
  if (n_results > 0 && !args->resume && !args->force) {
    /* the tables and summaries by name, the VTU frames by their number */
    char names[600] = "";
    int n_vtu = 0, shown = 0;
    for (int i = 0; i < l.n; i++) {
      size_t nl = strlen(l.name[i]), len = strlen(names);
      if (l.keep[i]) continue;
      if (nl > 4 && strcmp(l.name[i] + nl - 4, ".vtu") == 0) {
        n_vtu++;
        continue;
      }
      if (shown == 5 || len + nl + 8 > sizeof names) continue;
      snprintf(names + len, sizeof names - len, "%s%s", shown++ ? ", " : "", l.name[i]);
    }
    if (shown < n_results - n_vtu) strncat(names, ", ...", sizeof names - strlen(names) - 1);
    if (n_vtu) {
      size_t len = strlen(names);
      snprintf(names + len, sizeof names - len, "%s%d .vtu", len ? ", " : "", n_vtu);
    }
    rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                    "%s/ holds earlier results (%d entr%s: %s); nothing was "
                    "run: choose another -o DIR, or add --force to replace them%s",
                    dir, n_results, n_results == 1 ? "y" : "ies", names,
                    args->verb_resumes ? " or --resume to continue the interrupted study" : "");
  } else if (n_results > 0 && args->force && !has_manifest) {
    rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                    "%s/ holds results without a %s (an older corosub's or "
                    "another program's): --force clears only what corosub recorded there; "
                    "remove them yourself or choose another -o DIR",
                    dir, MANIFEST);
  } else if (n_results > 0 && args->force) {
    for (int i = 0; i < l.n && rc == CSUB_OK; i++) {
      if (l.keep[i]) continue;
      char path[4200];
      snprintf(path, sizeof path, "%s/%s", dir, l.name[i]);
      if (nftw(path, remove_one, 16, FTW_DEPTH | FTW_PHYS) != 0)
        rc = CSUB_ERROR(ctx, CSUB_EIO, "%s: cannot remove (--force): %s", path, strerror(errno));
    }
    if (rc == CSUB_OK)
      csub_log(ctx, 1, "%s: --force: removed the %d entr%s of the earlier results in %s/",
               args->verb, n_results, n_results == 1 ? "y" : "ies", dir);
    /* what is left is kept */
    int k = 0;
    for (int i = 0; i < l.n; i++) {
      if (l.keep[i]) {
        l.name[k] = l.name[i];
        l.keep[k++] = 1;
      } else {
        free(l.name[i]);
      }
    }
    l.n = k;
  }
  if (rc == CSUB_OK) rc = write_manifest(ctx, dir, &l, 0);
  listing_free(&l);
  return rc;
}

int cli_resume_point(const cli_args *args, const char *dir, const char *file)
{
  if (!args->resume) return 0;
  char path[4200];
  snprintf(path, sizeof path, "%s/%s", dir, file);
  struct stat sb;
  if (stat(path, &sb) == 0) return 1;
  fprintf(stderr,
          "%s: notice = --resume: no %s in %s/ yet (stopped before the first "
          "one): starting from the beginning\n",
          args->verb, file, dir);
  return 0;
}

void cli_result_dir_close(csub_context *ctx, const char *dir)
{
  listing l;
  if (list_dir(dir, &l) != 0) return;
  if (!read_manifest(dir, &l)) {
    listing_free(&l);
    return;
  }
  write_manifest(ctx, dir, &l, 1);
  listing_free(&l);
}
