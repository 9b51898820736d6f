/* SPDX-License-Identifier: GPL-3.0-or-later */
/* `corosub plot DIR[,DIR...]`: PNG and SVG figures of result folders, each drawn by a
 * gnuplot script saved beside it (NAME.gp holds its data: `gnuplot NAME.gp` in the
 * folder redraws NAME.png and NAME.svg). */
#define _POSIX_C_SOURCE 200809L /* popen, pclose, strtok_r */
#include <ctype.h>
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "cli/cli.h"
#include "cli/plot_shape.h"
#include "corosub/model.h"
#include "corosub/output.h"

enum { MAX_DIRS = 8, MAX_SERIES = 64, PATH_LEN = 4200 };

/* ------------------------------------------------------------ CSV tables */

/* A CSV table of the result files (csub_table format: header row, quoted text
 * with "" escapes, numbers or nan). Cells are kept as text and as numbers (NaN
 * for text). */
typedef struct csv {
  csub_csv *table; /* the file (csub_csv_read); NULL: absent */
  int ncols;
  long nrows;
  const char **names; /* [ncols], into table */
  const char **text;  /* [nrows * ncols], into table */
  double *num;        /* [nrows * ncols] */
} csv;

static void csv_free(csv *t)
{
  csub_csv_free(&t->table);
  free(t->names);
  free(t->text);
  free(t->num);
  memset(t, 0, sizeof *t);
}

/* The table in the plot's row-major form, read by the one CSV reader (csub_csv_read).
 * 0 ok, 1 absent, -1 unreadable (message on stderr). */
static int csv_read(const char *path, csv *t)
{
  memset(t, 0, sizeof *t);
  csub_context *ctx = NULL;
  if (csub_context_create(&ctx) != CSUB_OK) return -1;
  int rc = csub_csv_read(ctx, path, &t->table);
  if (rc == CSUB_ENOTFOUND) {
    csub_context_free(&ctx);
    return 1;
  }
  if (rc) {
    fprintf(stderr, "corosub: error: %s\n", csub_context_last_error(ctx));
    csub_context_free(&ctx);
    return -1;
  }
  csub_context_free(&ctx);
  t->ncols = csub_csv_n_cols(t->table);
  t->nrows = csub_csv_n_rows(t->table);
  size_t cells = (size_t)(t->nrows > 0 ? t->nrows : 1) * (size_t)t->ncols;
  t->names = malloc((size_t)t->ncols * sizeof *t->names);
  t->text = malloc(cells * sizeof *t->text);
  t->num = malloc(cells * sizeof *t->num);
  if (!t->names || !t->text || !t->num) {
    csv_free(t);
    return -1;
  }
  for (int c = 0; c < t->ncols; c++) t->names[c] = csub_csv_name(t->table, c);
  for (long r = 0; r < t->nrows; r++)
    for (int c = 0; c < t->ncols; c++) {
      t->text[r * t->ncols + c] = csub_csv_text(t->table, r, c);
      csub_csv_number(t->table, r, c, &t->num[r * t->ncols + c]);
    }
  return 0;
}

static int csv_col(const csv *t, const char *name)
{
  for (int c = 0; c < t->ncols; c++)
    if (strcmp(t->names[c], name) == 0) return c;
  return -1;
}

/* ------------------------------------------------------------ gnuplot */

typedef struct series {
  const csv *t;
  int x, y;                    /* columns */
  double xs, ys;               /* scale factors */
  const char *filter_col_name; /* NULL, or keep rows whose text in this column ... */
  const char *filter;          /* ... contains this substring */
  int filter_exact;            /* 1: ... equals it ("stable" must not match "unstable") */
  char title[160];
  const char *style; /* "lines", "points", "linespoints", "impulses" */
  int folder;        /* which result folder (its colour and dash type when overlaid) */
  int notitle;       /* 1: no key entry (the folder's other curves of one family) */
  int panel;         /* 0 the main panel, 1 the lower one */
} series;

enum { MAX_MARKS = MAX_DIRS };
typedef struct figure {
  char name[64]; /* file stem */
  char title[160];
  char xlabel[96], ylabel[96], ylabel2[96]; /* ylabel2: the lower panel's */
  int logx, logy;
  int folder; /* folder of the series added next */
  int n;
  series s[MAX_SERIES];
  /* vertical marks (the sweep's critical value) and shaded x ranges (its bracket) */
  int n_marks, n_bands;
  double mark[MAX_MARKS], band[MAX_MARKS][2];
  char mark_label[MAX_MARKS][96];
  const cli_shape *shape; /* non-NULL: the buckled-shape map (put_shape_script) */
} figure;

typedef struct plotter {
  const char *out_dir;
  const char *terminal; /* pngcairo or png */
  int svg;              /* 1: gnuplot has the svg terminal: NAME.svg too */
  int n_written;
  int failed;
} plotter;

/* Overlaid folders: one colour and one dash type each (dash type 1 = solid). */
static const char *const folder_colour[MAX_DIRS] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                                    "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

/* gnuplot single-quoted string: '' escapes a quote. */
static void put_quoted(FILE *g, const char *s)
{
  fputc('\'', g);
  for (; *s; s++) {
    if (*s == '\'') fputc('\'', g);
    if (*s != '\n') fputc(*s, g);
  }
  fputc('\'', g);
}

static int row_kept(const series *s, long r)
{
  if (s->filter_col_name == NULL) return 1;
  int c = csv_col(s->t, s->filter_col_name);
  if (c < 0) return 0;
  const char *text = s->t->text[r * s->t->ncols + c];
  return s->filter_exact ? strcmp(text, s->filter) == 0 : strstr(text, s->filter) != NULL;
}

/* The plot commands of one terminal: one panel, or two (multiplot) when some series go
 * to the lower one. */
static void put_plots(FILE *g, const figure *fig, int overlaid, const int *has)
{
  int panels = 1;
  for (int k = 0; k < fig->n; k++)
    if (fig->s[k].panel && has[k]) panels = 2;
  if (panels == 2) {
    fprintf(g, "set multiplot layout 2,1 title ");
    put_quoted(g, fig->title);
    fprintf(g, "\nunset title\n");
  }
  for (int p = 0; p < panels; p++) {
    fprintf(g, "set ylabel ");
    put_quoted(g, p ? fig->ylabel2 : fig->ylabel);
    fprintf(g, "\nplot ");
    int first = 1;
    for (int k = 0; k < fig->n; k++) {
      const series *s = &fig->s[k];
      if (s->panel != p || !has[k]) continue; /* no rows: gnuplot would warn */
      fprintf(g, "%s$d%d using 1:2 with %s lw 2", first ? "" : ", \\\n     ", k, s->style);
      if (overlaid && strstr(s->style, "lc ") == NULL)
        fprintf(g, " lc rgb '%s' dt %d", folder_colour[s->folder % MAX_DIRS], 1 + s->folder % 5);
      if (s->notitle) {
        fprintf(g, " notitle");
      } else {
        fprintf(g, " title ");
        put_quoted(g, s->title);
      }
      first = 0;
    }
    fprintf(g, "\n");
  }
  if (panels == 2) fprintf(g, "unset multiplot\n");
}

/* The figure's gnuplot script: data as datablocks, settings, the PNG and the SVG. File
 * names are relative: the script is run in (and kept in) the output folder. */
static void put_script(FILE *g, const plotter *pl, const figure *fig, long *rows_drawn)
{
  fprintf(g, "# corosub plot: ");
  put_quoted(g, fig->title);
  fprintf(g, "\n# `gnuplot %s.gp` in this folder redraws %s.png%s%s%s from the data below.\n",
          fig->name, fig->name, pl->svg ? " and " : "", pl->svg ? fig->name : "",
          pl->svg ? ".svg" : "");
  int overlaid = 0;
  for (int k = 1; k < fig->n; k++) overlaid |= fig->s[k].folder != fig->s[0].folder;
  *rows_drawn = 0;
  int has[MAX_SERIES] = {0};
  for (int k = 0; k < fig->n; k++) {
    const series *s = &fig->s[k];
    fprintf(g, "$d%d << EOD\n", k);
    long rows = 0;
    for (long r = 0; r < s->t->nrows; r++) {
      if (!row_kept(s, r)) continue;
      double x = s->t->num[r * s->t->ncols + s->x] * s->xs;
      double y = s->t->num[r * s->t->ncols + s->y] * s->ys;
      if ((fig->logx && !(x > 0)) || (fig->logy && !(y > 0))) continue;
      if (isfinite(x) && isfinite(y))
        fprintf(g, "%.10g %.10g\n", x, y);
      else
        fprintf(g, "NaN NaN\n");
      rows++;
    }
    if (rows == 0) fprintf(g, "NaN NaN\n");
    fprintf(g, "EOD\n");
    has[k] = rows > 0;
    *rows_drawn += rows > 0;
  }
  fprintf(g, "set datafile missing 'NaN'\nset grid\nset key outside right top\nset title ");
  put_quoted(g, fig->title);
  fprintf(g, "\nset xlabel ");
  put_quoted(g, fig->xlabel);
  fprintf(g, "\n");
  /* log axes: a tick per decade written 1e-06, minor ticks between */
  if (fig->logx) fprintf(g, "set logscale x\nset format x '%%.0e'\nset mxtics 10\n");
  if (fig->logy) fprintf(g, "set logscale y\nset format y '%%.0e'\nset mytics 10\n");
  for (int b = 0; b < fig->n_bands; b++)
    fprintf(g,
            "set object %d rect from %.10g, graph 0 to %.10g, graph 1 behind fc rgb '#e0e0e0' "
            "fs solid 0.6 noborder\n",
            b + 1, fig->band[b][0], fig->band[b][1]);
  for (int m = 0; m < fig->n_marks; m++) {
    fprintf(
        g, "set arrow %d from %.10g, graph 0 to %.10g, graph 1 nohead dt 2 lw 2 lc rgb '#000000'\n",
        m + 1, fig->mark[m], fig->mark[m]);
    fprintf(g, "set label %d ", m + 1);
    put_quoted(g, fig->mark_label[m]);
    /* staggered: the crossings of several folders are often close */
    fprintf(g, " at %.10g, graph %.2f left offset 0.5,0\n", fig->mark[m], 0.95 - 0.06 * m);
  }
  fprintf(g, "set terminal %s size 960,%d noenhanced font ',12'\nset output '%s.png'\n",
          pl->terminal, 640, fig->name);
  put_plots(g, fig, overlaid, has);
  if (pl->svg) {
    fprintf(g, "set terminal svg size 960,640 noenhanced font ',12'\nset output '%s.svg'\n",
            fig->name);
    put_plots(g, fig, overlaid, has);
  }
  fprintf(g, "unset output\n");
}

/* The buckled-shape figure (seed Fig. 11): the radial deflection w [mm] over the axial
 * position and the angle about the axis, a colour map (pm3d), one datablock row per node,
 * the sections separated by blank lines (gnuplot's grid form). */
static void put_shape_map(FILE *g)
{
  fprintf(g, "splot $d0 using 1:2:3 with pm3d notitle, \\\n"
             "      $m0 using 1:2:3 with points pt 6 ps 2 lw 2 lc rgb '#000000' notitle\n");
}

static void put_shape_script(FILE *g, const plotter *pl, const figure *fig, long *rows_drawn)
{
  const cli_shape *sh = fig->shape;
  fprintf(g, "# corosub plot: ");
  put_quoted(g, fig->title);
  fprintf(g, "\n# `gnuplot %s.gp` in this folder redraws %s.png%s%s%s from the data below.\n",
          fig->name, fig->name, pl->svg ? " and " : "", pl->svg ? fig->name : "",
          pl->svg ? ".svg" : "");
  fprintf(g, "# state: %s, t = %.10g s; columns: x [m], angle [deg], w [mm]\n$d0 << EOD\n",
          sh->file, sh->time);
  for (long j = 0; j < sh->n_rings; j++) {
    for (long i = 0; i < sh->n_ring; i++)
      fprintf(g, "%.10g %.10g %.10g\n", sh->x[j], sh->theta[j * sh->n_ring + i],
              1e3 * sh->w[j * sh->n_ring + i]);
    fprintf(g, "\n");
  }
  fprintf(g, "EOD\n$m0 << EOD\n%.10g %.10g %.10g\nEOD\n", sh->w_max_x, sh->w_max_theta,
          1e3 * sh->w_max);
  *rows_drawn = 1;
  double range = 1e3 * sh->w_max > 0 ? 1e3 * sh->w_max : 1;
  fprintf(g, "set title ");
  put_quoted(g, fig->title);
  fprintf(g, "\nset xlabel ");
  put_quoted(g, fig->xlabel);
  fprintf(g, "\nset ylabel ");
  put_quoted(g, fig->ylabel);
  fprintf(g,
          "\nset cblabel 'radial deflection w relative to the section''s rigid motion [mm]'\n"
          "set autoscale fix\n"
          "set view map\nset pm3d map corners2color c1\n"
          "set palette defined (-1 '#2166ac', 0 '#f7f7f7', 1 '#b2182b')\n"
          "set cbrange [%.10g:%.10g]\nset ytics 45\n",
          -range, range);
  fprintf(g, "set terminal %s size 960,640 noenhanced font ',12'\nset output '%s.png'\n",
          pl->terminal, fig->name);
  put_shape_map(g);
  if (pl->svg) {
    fprintf(g, "set terminal svg size 960,640 noenhanced font ',12'\nset output '%s.svg'\n",
            fig->name);
    put_shape_map(g);
  }
  fprintf(g, "unset output\n");
}

/* Draw one figure: out_dir/<name>.gp (the script with its data), then gnuplot runs it in
 * out_dir, writing <name>.png (and <name>.svg). */
static void draw(plotter *pl, const figure *fig)
{
  if (fig->n == 0) return;
  char gp[PATH_LEN], tmp[PATH_LEN + 16], png[PATH_LEN];
  snprintf(gp, sizeof gp, "%s/%s.gp", pl->out_dir, fig->name);
  snprintf(tmp, sizeof tmp, "%s.tmp", gp);
  snprintf(png, sizeof png, "%s/%s.png", pl->out_dir, fig->name);
  FILE *f = fopen(tmp, "w");
  if (f == NULL) {
    fprintf(stderr, "corosub: error: %s: cannot write\n", tmp);
    pl->failed = 1;
    return;
  }
  long drawn = 0;
  if (fig->shape)
    put_shape_script(f, pl, fig, &drawn);
  else
    put_script(f, pl, fig, &drawn);
  if (drawn == 0) { /* tables without a drawable row: no script, no figure */
    fclose(f);
    remove(tmp);
    fprintf(stderr, "corosub: error: %s: no series with data to draw\n", png);
    pl->failed = 1;
    return;
  }
  if (fclose(f) != 0 || rename(tmp, gp) != 0) {
    remove(tmp);
    fprintf(stderr, "corosub: error: %s: cannot write\n", gp);
    pl->failed = 1;
    return;
  }
  FILE *g = popen("gnuplot", "w");
  if (g == NULL) {
    fprintf(stderr, "corosub: error: cannot start gnuplot\n");
    pl->failed = 1;
    return;
  }
  /* gnuplot's own cd and load: no shell quoting of the folder's name */
  fprintf(g, "cd ");
  put_quoted(g, pl->out_dir);
  fprintf(g, "\nload '%s.gp'\nquit\n", fig->name);
  int st = pclose(g);
  struct stat sb;
  if (st != 0 || drawn == 0 || stat(png, &sb) != 0 || sb.st_size == 0) {
    fprintf(stderr, "corosub: error: %s: gnuplot failed (status %d, %ld series with data)\n", png,
            st, drawn);
    pl->failed = 1;
    return;
  }
  fprintf(stderr, "plot: figure = %s%s\n", png, pl->svg ? " (and .svg, .gp)" : " (and .gp)");
  pl->n_written++;
}

static series *add_series(figure *f, const csv *t, int x, int y, const char *title,
                          const char *style)
{
  if (f->n >= MAX_SERIES || x < 0 || y < 0) return NULL;
  series *s = &f->s[f->n++];
  memset(s, 0, sizeof *s);
  s->t = t;
  s->x = x;
  s->y = y;
  s->xs = s->ys = 1;
  s->folder = f->folder;
  snprintf(s->title, sizeof s->title, "%s", title);
  s->style = style;
  return s;
}

static void fig_init(figure *f, const char *name, const char *title, const char *xl, const char *yl)
{
  memset(f, 0, sizeof *f);
  snprintf(f->name, sizeof f->name, "%s", name);
  snprintf(f->title, sizeof f->title, "%s", title);
  snprintf(f->xlabel, sizeof f->xlabel, "%s", xl);
  snprintf(f->ylabel, sizeof f->ylabel, "%s", yl);
}

/* ------------------------------------------------------------ the figures */

typedef struct folder {
  const char *dir;
  const char *label; /* last path component */
  csv path, history, sweep, modes, buckling;
  csv stiff[3];
  csv extra[16]; /* accuracy*.csv and any other table with eta_* columns */
  char extra_name[16][256];
  int n_extra;
  char *summary; /* summary.json's text, NULL if absent */
} folder;

/* The value of "key" in summary.json's text (the first occurrence: the studies write
 * each key once): a string into out, or a number; 0 if absent or of the other kind. */
static int json_string(const char *js, const char *key, char *out, size_t size)
{
  char pat[128];
  snprintf(pat, sizeof pat, "\"%s\":", key);
  const char *p = js ? strstr(js, pat) : NULL;
  if (p == NULL) return 0;
  p += strlen(pat);
  while (*p == ' ') p++;
  if (*p != '"') return 0;
  size_t n = 0;
  for (p++; *p && *p != '"' && n + 1 < size; p++) {
    if (*p == '\\' && p[1]) p++;
    out[n++] = *p;
  }
  out[n] = '\0';
  return 1;
}

static int json_number(const char *js, const char *key, double *v)
{
  char pat[128];
  snprintf(pat, sizeof pat, "\"%s\":", key);
  const char *p = js ? strstr(js, pat) : NULL;
  if (p == NULL) return 0;
  char *end;
  *v = strtod(p + strlen(pat), &end);
  return end != p + strlen(pat) && isfinite(*v);
}

/* "natural 3 f=41.2Hz" -> "natural 3", "static +C lambda=..." -> "static +C": the kind
 * and number of a reduced-basis column, without its value. */
static void mode_kind(const char *label, char *out, size_t size)
{
  snprintf(out, size, "%s", label);
  static const char *const cut[] = {" f=", " lambda=", " mu="};
  for (int k = 0; k < 3; k++) {
    char *c = strstr(out, cut[k]);
    if (c) *c = '\0';
  }
}

static const char *const stiff_kinds[3] = {"rotating", "path", "maneuver"};

static void fig_paths(plotter *pl, folder *fd, int nd)
{
  figure f;
  fig_init(&f, "path", "Static equilibrium path (load vs tip deflection)",
           "tip deflection along the load [m]", "load [N]");
  for (int i = 0; i < nd; i++) {
    const csv *t = &fd[i].path;
    f.folder = i;
    if (t->table == NULL) continue;
    int x = csv_col(t, "deflection_m"), y = csv_col(t, "load_N");
    if (x < 0) x = csv_col(t, "tip_uy_m");
    char title[160];
    snprintf(title, sizeof title, "%s", fd[i].label);
    add_series(&f, t, x, y, title, "lines");
    series *s = add_series(&f, t, x, y, "", "points pt 7 ps 1.5");
    if (s) {
      snprintf(s->title, sizeof s->title, "%s: limit points", fd[i].label);
      s->filter_col_name = "point_type";
      s->filter = "limit";
    }
    s = add_series(&f, t, x, y, "", "points pt 5 ps 1.5");
    if (s) {
      snprintf(s->title, sizeof s->title, "%s: bifurcations", fd[i].label);
      s->filter_col_name = "point_type";
      s->filter = "bifurcation";
    }
  }
  draw(pl, &f);
}

/* The crossing time of each folder whose run lost stability (summary.json instability_s)
 * as a dashed vertical line (seed Figs. 9-10). */
static void mark_instability(figure *f, const folder *fd, int nd)
{
  for (int i = 0; i < nd && f->n_marks < MAX_MARKS; i++) {
    double t;
    if (!json_number(fd[i].summary, "instability_s", &t)) continue;
    f->mark[f->n_marks] = t;
    snprintf(f->mark_label[f->n_marks++], sizeof f->mark_label[0], "%s%sinstability %.4g s",
             nd > 1 ? fd[i].label : "", nd > 1 ? ": " : "", t);
  }
}

/* The buckled shape (seed Fig. 11) of each run folder with a tube's VTU series: the state
 * of the largest local radial deflection after the loss of stability (summary.json
 * instability_s; the whole series for a run without one). Drawn into the output folder
 * as buckled_shape.png (several folders: buckled_shape_<label>.png). */
static void fig_buckled_shape(plotter *pl, folder *fd, int nd)
{
  for (int i = 0; i < nd; i++) {
    if (fd[i].history.table == NULL) continue; /* only runs */
    double from = NAN;
    json_number(fd[i].summary, "instability_s", &from);
    cli_shape sh;
    char why[160];
    int rc = cli_shape_buckled(fd[i].dir, from, &sh, why, sizeof why);
    if (rc < 0) {
      pl->failed = 1;
      continue;
    }
    if (rc > 0) {
      if (strcmp(why, "no run.pvd") != 0)
        fprintf(stderr, "plot: %s: no buckled shape (%s)\n", fd[i].dir, why);
      continue;
    }
    figure f;
    char name[64], title[160];
    snprintf(name, sizeof name, nd > 1 ? "buckled_shape_%.40s" : "buckled_shape", fd[i].label);
    snprintf(title, sizeof title,
             "%s%sbuckled shape at t = %.4g s (%.48s), largest |w| = %.3g mm (circled)",
             nd > 1 ? fd[i].label : "", nd > 1 ? ": " : "", sh.time, sh.file, 1e3 * sh.w_max);
    fig_init(&f, name, title, "axial position x [m]", "angle about the axis [deg]");
    f.shape = &sh;
    f.n = 1; /* drawn (draw skips empty figures) */
    draw(pl, &f);
    fprintf(stderr,
            "plot: buckled shape = %s at t = %.6g s (largest |w| = %.4g mm at x = %.4g m, "
            "angle %.4g deg; %ld states searched)\n",
            sh.file, sh.time, 1e3 * sh.w_max, sh.w_max_x, sh.w_max_theta, sh.n_states);
    cli_shape_free(&sh);
  }
}

static void fig_history(plotter *pl, folder *fd, int nd)
{
  static const char *const comp[3] = {"tip_ux_m", "tip_uy_m", "tip_uz_m"};
  figure f, e;
  fig_init(&f, "history", "Tip displacement relative to the rotating undeformed axis", "time [s]",
           "tip displacement [m]");
  fig_init(&e, "energy", "Energies", "time [s]", "energy [J]");
  for (int i = 0; i < nd; i++) {
    const csv *t = &fd[i].history;
    f.folder = e.folder = i;
    if (t->table == NULL) continue;
    int x = csv_col(t, "time_s");
    for (int c = 0; c < 3; c++) {
      int y = csv_col(t, comp[c]);
      if (y < 0) continue;
      double amax = 0;
      for (long r = 0; r < t->nrows; r++) amax = fmax(amax, fabs(t->num[r * t->ncols + y]));
      if (nd > 1 && amax == 0) continue; /* several folders: skip zero components */
      char title[160];
      snprintf(title, sizeof title, "%s%s%s", nd > 1 ? fd[i].label : "", nd > 1 ? ": " : "",
               comp[c]);
      add_series(&f, t, x, y, title, "lines");
    }
    static const char *const en[3] = {"kinetic_J", "strain_J", "work_external_J"};
    for (int c = 0; c < 3; c++) {
      char title[160];
      snprintf(title, sizeof title, "%s%s%s", nd > 1 ? fd[i].label : "", nd > 1 ? ": " : "", en[c]);
      add_series(&e, t, x, csv_col(t, en[c]), title, "lines");
    }
  }
  mark_instability(&f, fd, nd);
  draw(pl, &f);
  draw(pl, &e);
}

/* Participation factors: columns eta_* of any table, against its first column. */
static void fig_participation(plotter *pl, folder *fd, int nd)
{
  figure f;
  fig_init(&f, "participation", "Participation factors of the reduced basis", "", "eta [-]");
  for (int i = 0; i < nd; i++) {
    csv *tabs[20] = {&fd[i].history};
    const char *tnames[20] = {"history"};
    int nt = 1;
    for (int k = 0; k < fd[i].n_extra && nt < 20; k++) {
      tabs[nt] = &fd[i].extra[k];
      tnames[nt++] = fd[i].extra_name[k];
    }
    for (int k = 0; k < nt; k++) {
      const csv *t = tabs[k];
      if (t->table == NULL) continue;
      for (int c = 0; c < t->ncols; c++) {
        if (strncmp(t->names[c], "eta_", 4) != 0) continue;
        if (f.xlabel[0] == '\0') {
          snprintf(f.xlabel, sizeof f.xlabel, "%s", t->names[0]);
          if (strcmp(t->names[0], "time_s") == 0) snprintf(f.xlabel, sizeof f.xlabel, "time [s]");
        }
        /* the column's mode kind from summary.json (natural, static +-C/D, critical) */
        char label[96] = "", kind[96] = "", title[160];
        if (json_string(fd[i].summary, t->names[c], label, sizeof label))
          mode_kind(label, kind, sizeof kind);
        snprintf(title, sizeof title, "%s%s%s%s%s%s", nd > 1 ? fd[i].label : "", nd > 1 ? ": " : "",
                 t->names[c], kind[0] ? " (" : "", kind, kind[0] ? ")" : "");
        f.folder = i;
        add_series(&f, t, 0, c, title, "lines");
      }
      (void)tnames;
    }
  }
  mark_instability(&f, fd, nd);
  draw(pl, &f);
}

static void fig_sweep(plotter *pl, folder *fd, int nd)
{
  static const char *const verdicts[3] = {"stable", "unstable", "failed"};
  static const char *const styles[3] = {"points pt 7 ps 2 lc rgb '#1a9850'",
                                        "points pt 9 ps 2 lc rgb '#d73027'",
                                        "points pt 2 ps 2 lc rgb '#555555'"};
  figure f;
  fig_init(&f, "sweep", "Instability-threshold search", "parameter value [-]",
           "peak tip displacement [m]");
  for (int i = 0; i < nd; i++) {
    const csv *t = &fd[i].sweep;
    f.folder = i;
    if (t->table == NULL) continue;
    /* the parameter's name on the axis; its critical value and final bracket marked */
    char param[64];
    double crit, lo, hi;
    if (json_string(fd[i].summary, "parameter", param, sizeof param)) {
      snprintf(f.xlabel, sizeof f.xlabel, "%s", param);
      snprintf(f.title, sizeof f.title, "Instability-threshold search over %s", param);
    } else {
      snprintf(param, sizeof param, "parameter");
    }
    if (f.n_bands < MAX_MARKS && json_number(fd[i].summary, "bracket_lo", &lo) &&
        json_number(fd[i].summary, "bracket_hi", &hi)) {
      f.band[f.n_bands][0] = lo;
      f.band[f.n_bands++][1] = hi;
    }
    if (f.n_marks < MAX_MARKS && json_number(fd[i].summary, "critical_value", &crit)) {
      f.mark[f.n_marks] = crit;
      snprintf(f.mark_label[f.n_marks++], sizeof f.mark_label[0], "%s%scritical %s = %.6g",
               nd > 1 ? fd[i].label : "", nd > 1 ? ": " : "", param, crit);
    }
    int x = csv_col(t, "value"), y = csv_col(t, "tip_max_m");
    for (int v = 0; v < 3; v++) {
      char title[160];
      snprintf(title, sizeof title, "%s%s%s", nd > 1 ? fd[i].label : "", nd > 1 ? ": " : "",
               verdicts[v]);
      series *s = add_series(&f, t, x, y, title, styles[v]);
      if (s) {
        s->filter_col_name = "verdict";
        s->filter = verdicts[v];
        s->filter_exact = 1;
      }
    }
  }
  draw(pl, &f);
}

static void fig_stiffness(plotter *pl, folder *fd, int nd)
{
  static const char *const xcol[3] = {"hub_rate_rad_per_s", "tip_deflection_m", "time_s"};
  static const char *const xlab[3] = {"hub rate [rad/s]", "tip deflection along the load [m]",
                                      "time [s]"};
  static const char *const ttl[3] = {
      "Natural frequencies of the steadily rotating structure",
      "Natural frequencies along the static path (zero at limit and bifurcation points)",
      "Natural frequencies of the instantaneous state along the maneuver"};
  for (int k = 0; k < 3; k++) {
    figure f;
    char name[64];
    snprintf(name, sizeof name, "stiffness_%s", stiff_kinds[k]);
    fig_init(&f, name, ttl[k], xlab[k], "frequency [Hz] (negative: divergence rate / 2 pi)");
    snprintf(f.ylabel2, sizeof f.ylabel2, "lowest frequency [Hz]");
    for (int i = 0; i < nd; i++) {
      const csv *t = &fd[i].stiff[k];
      f.folder = i;
      if (t->table == NULL) continue;
      int x = csv_col(t, xcol[k]), lowest = -1, last = -1, n_f = 0;
      for (int c = 0; c < t->ncols; c++) {
        const char *nm = t->names[c];
        if (!(nm[0] == 'f' && isdigit((unsigned char)nm[1]) && strstr(nm, "_hz"))) continue;
        if (lowest < 0) lowest = c;
        last = c;
        n_f++;
      }
      for (int c = lowest; c >= 0 && c <= last; c++) {
        const char *nm = t->names[c];
        if (!(nm[0] == 'f' && isdigit((unsigned char)nm[1]) && strstr(nm, "_hz"))) continue;
        char title[160];
        snprintf(title, sizeof title, "%s%s%.*s", nd > 1 ? fd[i].label : "", nd > 1 ? ": " : "",
                 (int)(strstr(nm, "_hz") - nm), nm);
        if (nd > 1 && n_f > 1) /* overlaid: one key entry per folder for its branches */
          snprintf(title, sizeof title, "%s: %.*s-%.*s", fd[i].label,
                   (int)(strstr(t->names[lowest], "_hz") - t->names[lowest]), t->names[lowest],
                   (int)(strstr(t->names[last], "_hz") - t->names[last]), t->names[last]);
        series *s = add_series(&f, t, x, c, title, "linespoints pt 7 ps 0.6");
        if (s && nd > 1 && c != lowest) s->notitle = 1;
      }
      /* the lowest frequency alone in a lower panel, on its own scale: beside the higher
       * branches it is a flat line at the bottom */
      if (lowest >= 0) {
        char title[160];
        snprintf(title, sizeof title, "%s%slowest (%.*s)", nd > 1 ? fd[i].label : "",
                 nd > 1 ? ": " : "", (int)(strstr(t->names[lowest], "_hz") - t->names[lowest]),
                 t->names[lowest]);
        series *s = add_series(&f, t, x, lowest, title, "linespoints pt 7 ps 0.6");
        if (s) s->panel = 1;
      }
      /* the lowest of each beam class, open symbols over the sorted curves */
      static const char *const cls[2][2] = {{"flapwise1_hz", "1st flapwise"},
                                            {"chordwise1_hz", "1st chordwise"}};
      for (int c = 0; c < 2; c++) {
        int y = csv_col(t, cls[c][0]);
        int any = 0;
        for (long r = 0; y >= 0 && r < t->nrows; r++) any |= !isnan(t->num[r * t->ncols + y]);
        if (!any) continue;
        char title[160];
        snprintf(title, sizeof title, "%s%s%s", nd > 1 ? fd[i].label : "", nd > 1 ? ": " : "",
                 cls[c][1]);
        add_series(&f, t, x, y, title, c ? "points pt 8 ps 2" : "points pt 6 ps 2");
      }
    }
    draw(pl, &f);
  }
}

static void fig_modes(plotter *pl, folder *fd, int nd)
{
  figure f, b;
  fig_init(&f, "modes", "Natural frequencies (joints fixed)", "mode number [-]", "frequency [Hz]");
  fig_init(&b, "buckling", "Linear buckling load factors", "mode number [-]", "load factor [-]");
  for (int i = 0; i < nd; i++) {
    f.folder = b.folder = i;
    if (fd[i].modes.table)
      add_series(&f, &fd[i].modes, csv_col(&fd[i].modes, "mode"),
                 csv_col(&fd[i].modes, "frequency_hz"), fd[i].label, "linespoints pt 7 ps 1.2");
    const csv *t = &fd[i].buckling;
    if (t->table) {
      int y = csv_col(t, "load_factor");
      if (y < 0) y = t->ncols > 1 ? 1 : -1;
      add_series(&b, t, csv_col(t, "mode"), y, fd[i].label, "linespoints pt 7 ps 1.2");
    }
  }
  draw(pl, &f);
  draw(pl, &b);
}

/* Work-precision: tables accuracy*.csv with a column *error* and wall_time_s (or
 * steps), one series per integrator (a text column named integrator or method). */
static void fig_work_precision(plotter *pl, folder *fd, int nd)
{
  figure f;
  fig_init(&f, "work_precision", "Work-precision diagram", "wall time [s]", "error");
  f.logx = f.logy = 1;
  for (int i = 0; i < nd; i++)
    for (int k = 0; k < fd[i].n_extra; k++) {
      const csv *t = &fd[i].extra[k];
      f.folder = i;
      if (strncmp(fd[i].extra_name[k], "accuracy", 8) != 0) continue;
      int x = csv_col(t, "wall_time_s"), y = -1;
      if (x < 0) {
        x = csv_col(t, "steps");
        snprintf(f.xlabel, sizeof f.xlabel, "steps [-]");
      }
      for (int c = 0; c < t->ncols && y < 0; c++)
        if (strstr(t->names[c], "error") || strncmp(t->names[c], "err_", 4) == 0) y = c;
      if (x < 0 || y < 0) continue;
      snprintf(f.ylabel, sizeof f.ylabel, "%s", t->names[y]);
      int g = csv_col(t, "integrator");
      if (g < 0) g = csv_col(t, "method");
      if (g < 0) {
        add_series(&f, t, x, y, fd[i].label, "linespoints pt 7");
        continue;
      }
      /* one series per distinct group value */
      for (long r = 0; r < t->nrows; r++) {
        const char *v = t->text[r * t->ncols + g];
        int seen = 0;
        for (long q = 0; q < r && !seen; q++) seen = strcmp(t->text[q * t->ncols + g], v) == 0;
        if (seen) continue;
        char title[160];
        snprintf(title, sizeof title, "%s%s%s", nd > 1 ? fd[i].label : "", nd > 1 ? ": " : "", v);
        series *s = add_series(&f, t, x, y, title, "linespoints pt 7");
        if (s) {
          s->filter_col_name = t->names[g];
          s->filter = v;
        }
      }
    }
  draw(pl, &f);
}

/* ------------------------------------------------------------ the verb */

static int gnuplot_terminal(const char **term, int *svg)
{
  FILE *p = popen("gnuplot -e 'set terminal' 2>&1 </dev/null", "r");
  if (p == NULL) return -1;
  char line[512];
  int cairo = 0, png = 0;
  while (fgets(line, sizeof line, p)) {
    char *s = line;
    while (*s == ' ') s++;
    if (strncmp(s, "pngcairo ", 9) == 0)
      cairo = 1;
    else if (strncmp(s, "png ", 4) == 0)
      png = 1;
    else if (strncmp(s, "svg ", 4) == 0)
      *svg = 1;
  }
  int st = pclose(p);
  if (st == -1 || !WIFEXITED(st) || WEXITSTATUS(st) != 0) return -1;
  *term = cairo ? "pngcairo" : "png";
  return cairo || png ? 0 : 1;
}

static void load_folder(folder *f)
{
  static const char *names[5] = {"path.csv", "history.csv", "sweep.csv", "modes.csv",
                                 "buckling.csv"};
  csv *dst[5] = {&f->path, &f->history, &f->sweep, &f->modes, &f->buckling};
  char p[PATH_LEN];
  for (int k = 0; k < 5; k++) {
    snprintf(p, sizeof p, "%s/%s", f->dir, names[k]);
    csv_read(p, dst[k]);
  }
  for (int k = 0; k < 3; k++) {
    snprintf(p, sizeof p, "%s/stiffness_%s.csv", f->dir, stiff_kinds[k]);
    csv_read(p, &f->stiff[k]);
  }
  snprintf(p, sizeof p, "%s/summary.json", f->dir);
  FILE *js = fopen(p, "rb");
  if (js) {
    size_t cap = 1 << 16, n = 0;
    f->summary = malloc(cap);
    if (f->summary) {
      n = fread(f->summary, 1, cap - 1, js);
      f->summary[n] = '\0'; /* the keys plotted come first; a longer tail is not needed */
    }
    fclose(js);
  }
  DIR *d = opendir(f->dir);
  if (d == NULL) return;
  struct dirent *e;
  while ((e = readdir(d)) != NULL && f->n_extra < 16) {
    size_t len = strlen(e->d_name);
    if (len < 5 || strcmp(e->d_name + len - 4, ".csv") != 0) continue;
    int known = 0;
    for (int k = 0; k < 5; k++) known |= strcmp(e->d_name, names[k]) == 0;
    if (known || strncmp(e->d_name, "stiffness_", 10) == 0) continue;
    snprintf(p, sizeof p, "%s/%s", f->dir, e->d_name);
    if (csv_read(p, &f->extra[f->n_extra]) == 0) {
      snprintf(f->extra_name[f->n_extra], sizeof f->extra_name[0], "%s", e->d_name);
      f->n_extra++;
    }
  }
  closedir(d);
}

static void free_folder(folder *f)
{
  csv_free(&f->path);
  csv_free(&f->history);
  csv_free(&f->sweep);
  csv_free(&f->modes);
  csv_free(&f->buckling);
  for (int k = 0; k < 3; k++) csv_free(&f->stiff[k]);
  for (int k = 0; k < f->n_extra; k++) csv_free(&f->extra[k]);
  free(f->summary);
}

/* Figures of the folders in `spec` (comma-separated) into out_dir (NULL: the first). */
static int plot_folders(const char *spec, const char *out_dir, const char *term, int svg)
{
  /* DIR may list several folders separated by commas (reduced vs full paths) */
  char list[PATH_LEN];
  snprintf(list, sizeof list, "%s", spec);
  static folder fd[MAX_DIRS];
  int nd = 0;
  for (char *save = NULL, *tok = strtok_r(list, ",", &save); tok && nd < MAX_DIRS;
       tok = strtok_r(NULL, ",", &save)) {
    size_t len = strlen(tok);
    while (len > 1 && tok[len - 1] == '/') tok[--len] = '\0';
    struct stat sb;
    if (stat(tok, &sb) != 0 || !S_ISDIR(sb.st_mode)) {
      fprintf(stderr, "corosub: error: %s: not a result folder\n", tok);
      for (int i = 0; i < nd; i++) free_folder(&fd[i]);
      return CSUB_EXIT_INPUT;
    }
    memset(&fd[nd], 0, sizeof fd[nd]);
    fd[nd].dir = tok;
    const char *slash = strrchr(tok, '/');
    fd[nd].label = slash ? slash + 1 : tok;
    load_folder(&fd[nd]);
    nd++;
  }
  if (nd == 0) {
    fprintf(stderr, "corosub: error: plot needs a result folder\n");
    return CSUB_EXIT_INPUT;
  }
  plotter pl = {out_dir ? out_dir : fd[0].dir, term, svg, 0, 0};
  if (out_dir) mkdir(out_dir, 0777);
  fig_paths(&pl, fd, nd);
  fig_history(&pl, fd, nd);
  fig_participation(&pl, fd, nd);
  fig_sweep(&pl, fd, nd);
  fig_stiffness(&pl, fd, nd);
  fig_modes(&pl, fd, nd);
  fig_work_precision(&pl, fd, nd);
  fig_buckled_shape(&pl, fd, nd);
  for (int i = 0; i < nd; i++) free_folder(&fd[i]);
  if (pl.n_written == 0 && !pl.failed) {
    fprintf(stderr,
            "corosub: error: %s: no result table to plot (path.csv, history.csv, "
            "sweep.csv, stiffness_*.csv, modes.csv, buckling.csv, accuracy*.csv)\n",
            spec);
    return CSUB_EXIT_INPUT;
  }
  fprintf(stderr, "plot: figures = %d, folder = %s\n", pl.n_written, pl.out_dir);
  return pl.failed ? CSUB_EXIT_SOLVER : CSUB_EXIT_OK;
}

/* `corosub plot MODEL`: the folders the verbs wrote for MODEL (same --set: the folder
 * rule of cli_result_dir_name), each plotted into itself (or all into -o DIR). */
static int plot_model(csub_context *ctx, const cli_args *args, const char *term, int svg)
{
  static const char *const verbs[] = {"modes", "buckle",    "path",    "run",
                                      "sweep", "stiffness", "accuracy"};
  csub_model *model = NULL;
  int rc = csub_model_load(ctx, args->model_path, args->n_sets, args->sets, &model);
  if (rc) return cli_exit_code(rc);
  char list[PATH_LEN] = "", dir[PATH_LEN];
  int found = 0, code = CSUB_EXIT_OK;
  for (size_t k = 0; k < sizeof verbs / sizeof verbs[0]; k++) {
    cli_args a = *args;
    a.verb = verbs[k];
    a.output_dir = NULL;
    cli_result_dir_name(&a, model, dir, sizeof dir);
    struct stat sb;
    if (stat(dir, &sb) != 0 || !S_ISDIR(sb.st_mode)) continue;
    found++;
    if (args->output_dir) {
      size_t len = strlen(list);
      if (len + strlen(dir) + 2 < sizeof list && found <= MAX_DIRS)
        snprintf(list + len, sizeof list - len, "%s%s", len ? "," : "", dir);
    } else {
      int c = plot_folders(dir, NULL, term, svg);
      if (c > code) code = c;
    }
  }
  if (found == 0) {
    cli_args a = *args;
    a.verb = "VERB";
    a.output_dir = NULL;
    cli_result_dir_name(&a, model, dir, sizeof dir);
    fprintf(stderr,
            "corosub: error: %s: no result folder yet (looked for %s with VERB one of "
            "modes, buckle, path, run, sweep, stiffness, accuracy; run a verb first, or "
            "give the folder: corosub plot DIR)\n",
            args->model_path, dir);
    code = CSUB_EXIT_INPUT;
  } else if (args->output_dir) {
    code = plot_folders(list, args->output_dir, term, svg);
  }
  csub_model_free(&model);
  return code;
}

int cli_verb_plot(csub_context *ctx, const cli_args *args)
{
  const char *term = NULL;
  int svg = 0;
  int g = gnuplot_terminal(&term, &svg);
  if (g < 0) {
    fprintf(stderr, "corosub: error: plot needs gnuplot, which was not found on PATH: "
                    "install the Debian package gnuplot-nox (apt-get install gnuplot-nox)\n");
    return CSUB_EXIT_INPUT;
  }
  if (g > 0) {
    fprintf(stderr, "corosub: error: this gnuplot has no png terminal: install the Debian "
                    "package gnuplot-nox\n");
    return CSUB_EXIT_INPUT;
  }
  struct stat sb;
  if (strchr(args->model_path, ',') == NULL && stat(args->model_path, &sb) == 0 &&
      S_ISREG(sb.st_mode))
    return plot_model(ctx, args, term, svg);
  return plot_folders(args->model_path, args->output_dir, term, svg);
}
