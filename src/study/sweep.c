/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Instability-threshold search: bracketing and k-section rounds run by worker processes. */
#define _POSIX_C_SOURCE 200809L /* fork, pipe, waitpid, sysconf */
#include <errno.h>
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <signal.h>
#include <sys/prctl.h>
#endif

#include "corosub/output.h"
#include "corosub/study.h"
#include "study/study_impl.h"
#include "study/sweep_tangent.h"
#ifdef CSUB_HAVE_MPI
#include <mpi.h>
#endif

static const char *const criterion_names[] = {"tip", "energy", "tangent"};
static const char *const verdict_names[] = {"stable", "unstable", "failed"};

const char *csub_sweep_criterion_name(int c)
{
  return c >= 0 && c <= CSUB_SWEEP_TANGENT ? criterion_names[c] : NULL;
}

int csub_sweep_criterion_parse(const char *name, int *out)
{
  for (int c = 0; name && c <= CSUB_SWEEP_TANGENT; c++)
    if (strcmp(name, criterion_names[c]) == 0) {
      *out = c;
      return CSUB_OK;
    }
  return CSUB_EINPUT;
}

const char *csub_sweep_verdict_name(int v)
{
  return v >= 0 && v <= CSUB_SWEEP_FAILED ? verdict_names[v] : "unknown";
}

/* Everything evaluated so far, in point order. */
typedef struct sweep_state {
  csub_sweep_point *pts;
  int *round;
  int n, cap;
} sweep_state;

static int grow(sweep_state *s, int extra)
{
  if (s->n + extra <= s->cap) return CSUB_OK;
  int cap = 2 * (s->n + extra);
  csub_sweep_point *p = realloc(s->pts, (size_t)cap * sizeof *p);
  if (!p) return CSUB_ENOMEM;
  s->pts = p;
  int *r = realloc(s->round, (size_t)cap * sizeof *r);
  if (!r) return CSUB_ENOMEM;
  s->round = r;
  s->cap = cap;
  return CSUB_OK;
}

/* ---- journal: every finished point, durably, so that a killed sweep can resume ----
 *
 * sweep.journal is a text file: a magic line, the options the point sequence depends on
 * (all but workers), the evaluator's inputs (csub_study_sweep: the model hash), then one
 * line per finished point, appended in the order the points finish and fsync'ed before
 * the sweep goes on:
 *   p K ROUND VALUE VERDICT INDICATOR TIP_MAX T_INST FAIL_AFTER WALL STEPS MESSAGE
 * (version 1, of corosub 0.1, had no FAIL_AFTER: --resume refuses it by name)
 * reals in %.17g (they read back to the same double, so the replayed search takes the
 * same decisions and writes the same sweep.csv), the message with \\, \n, \t, \r escaped.
 * A kill -9 can only cut the last line; resume drops such a line (and truncates it off). */
static const char journal_magic[] = "# corosub sweep journal 2";
static const char journal_magic_v1[] = "# corosub sweep journal 1";

typedef struct journal {
  FILE *f; /* append stream (rank 0), NULL: not written */
  char path[4200];
  csub_sweep_point *pts; /* records read on resume, by point index */
  int *round;
  char *have;
  int cap, n_read, n_used;
} journal;

static void journal_options(const csub_sweep_options *o, char *buf, size_t size)
{
  snprintf(buf, size,
           "param=%s lo=%.17g hi=%.17g tol=%.17g criterion=%s bound=%.17g "
           "per_round=%d max_expand=%d max_rounds=%d",
           o->param, o->lo, o->hi, o->tol, csub_sweep_criterion_name(o->criterion), o->bound,
           o->per_round, o->max_expand, o->max_rounds);
}

static void journal_free(journal *J)
{
  if (J->f) fclose(J->f);
  J->f = NULL;
  free(J->pts);
  free(J->round);
  free(J->have);
  J->pts = NULL;
  J->round = NULL;
  J->have = NULL;
}

static int journal_sync(csub_context *ctx, journal *J)
{
  if (fflush(J->f) != 0 || fsync(fileno(J->f)) != 0)
    return CSUB_ERROR(ctx, CSUB_EIO, "sweep: %s: write failed: %s", J->path, strerror(errno));
  return CSUB_OK;
}

/* Append the finished point k (no-op without a stream). */
static int journal_append(csub_context *ctx, journal *J, int k, int round,
                          const csub_sweep_point *p)
{
  if (!J || !J->f) return CSUB_OK;
  fprintf(J->f, "p %d %d %.17g %d %.17g %.17g %.17g %.17g %.17g %ld ", k, round, p->value,
          p->verdict, p->indicator, p->tip_max_m, p->t_instability_s, p->failure_after_s,
          p->wall_time_s, p->steps);
  for (const char *c = p->message; *c && c < p->message + sizeof p->message; c++) {
    switch (*c) {
    case '\\':
      fputs("\\\\", J->f);
      break;
    case '\n':
      fputs("\\n", J->f);
      break;
    case '\t':
      fputs("\\t", J->f);
      break;
    case '\r':
      fputs("\\r", J->f);
      break;
    default:
      fputc(*c, J->f);
    }
  }
  fputc('\n', J->f);
  return journal_sync(ctx, J);
}

static int journal_store(journal *J, int k, int round, const csub_sweep_point *p)
{
  if (k >= J->cap) {
    int cap = 2 * k + 16;
    csub_sweep_point *np = realloc(J->pts, (size_t)cap * sizeof *np);
    if (!np) return CSUB_ENOMEM;
    J->pts = np;
    int *nr = realloc(J->round, (size_t)cap * sizeof *nr);
    if (!nr) return CSUB_ENOMEM;
    J->round = nr;
    char *nh = realloc(J->have, (size_t)cap);
    if (!nh) return CSUB_ENOMEM;
    memset(nh + J->cap, 0, (size_t)(cap - J->cap));
    J->have = nh;
    J->cap = cap;
  }
  J->pts[k] = *p;
  J->round[k] = round;
  J->have[k] = 1;
  J->n_read++;
  return CSUB_OK;
}

/* One record line (without its '\n') into *p; 0 on success. */
static int journal_parse(char *line, int *k, int *round, csub_sweep_point *p)
{
  memset(p, 0, sizeof *p);
  if (line[0] != 'p' || line[1] != ' ') return -1;
  char *c = line + 2, *end;
  long v[2];
  for (int i = 0; i < 2; i++) {
    v[i] = strtol(c, &end, 10);
    if (end == c || *end != ' ' || v[i] < 0 || v[i] > 1000000) return -1;
    c = end + 1;
  }
  *k = (int)v[0];
  *round = (int)v[1];
  csub_real *reals[5] = {&p->value, NULL, &p->indicator, &p->tip_max_m, &p->t_instability_s};
  for (int i = 0; i < 5; i++) {
    if (i == 1) {
      long vd = strtol(c, &end, 10);
      if (end == c || *end != ' ' || vd < CSUB_SWEEP_STABLE || vd > CSUB_SWEEP_FAILED) return -1;
      p->verdict = (int)vd;
    } else {
      *reals[i] = strtod(c, &end);
      if (end == c || *end != ' ') return -1;
    }
    c = end + 1;
  }
  p->failure_after_s = strtod(c, &end);
  if (end == c || *end != ' ') return -1;
  c = end + 1;
  p->wall_time_s = strtod(c, &end);
  if (end == c || *end != ' ') return -1;
  c = end + 1;
  p->steps = strtol(c, &end, 10);
  if (end == c || *end != ' ') return -1;
  c = end + 1;
  size_t n = 0;
  for (; *c && n + 1 < sizeof p->message; c++) {
    char ch = *c;
    if (ch == '\\') {
      ch = *++c;
      ch = ch == 'n' ? '\n' : ch == 't' ? '\t' : ch == 'r' ? '\r' : ch == '\\' ? '\\' : 0;
      if (!ch) return -1;
    }
    p->message[n++] = ch;
  }
  p->message[n] = '\0';
  return 0;
}

/* Open the journal: afresh (header written), or on resume read its records, check that
 * they were written for the same options and inputs, cut a torn last line and append. */
static int journal_open(csub_context *ctx, journal *J, const csub_sweep_options *o, const char *dir,
                        int writer)
{
  memset(J, 0, sizeof *J);
  snprintf(J->path, sizeof J->path, "%s/sweep.journal", dir);
  char opt[1024];
  journal_options(o, opt, sizeof opt);
  if (!o->resume) {
    if (!writer) return CSUB_OK;
    J->f = fopen(J->path, "w");
    if (!J->f)
      return CSUB_ERROR(ctx, CSUB_EIO, "sweep: cannot create %s: %s", J->path, strerror(errno));
    fprintf(J->f, "%s\noptions: %s\ninputs: %s\n", journal_magic, opt, o->inputs);
    return journal_sync(ctx, J);
  }
  FILE *f = fopen(J->path, "rb");
  if (!f)
    return CSUB_ERROR(ctx, CSUB_EIO,
                      "%s: --resume: no sweep journal in this folder (run "
                      "without --resume first)",
                      J->path);
  char *text = NULL;
  size_t n = 0, cap = 0;
  for (;;) {
    if (n + 4097 > cap) {
      cap = 2 * cap + 8192;
      char *nt = realloc(text, cap);
      if (!nt) {
        free(text);
        fclose(f);
        return CSUB_ENOMEM;
      }
      text = nt;
    }
    size_t r = fread(text + n, 1, 4096, f);
    n += r;
    if (r < 4096) break;
  }
  fclose(f);
  text[n] = '\0';
  int rc = CSUB_OK, lineno = 0;
  size_t valid = 0; /* bytes up to the end of the last complete line */
  char *line = text;
  while (rc == CSUB_OK && line < text + n) {
    char *eol = memchr(line, '\n', (size_t)(text + n - line));
    if (!eol) break; /* torn last line of a killed sweep: dropped */
    *eol = '\0';
    lineno++;
    if (lineno == 1) {
      if (strcmp(line, journal_magic_v1) == 0)
        rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                        "%s:1: --resume: a sweep journal of version 1 (corosub 0.1), "
                        "which this version does not continue; start afresh without --resume",
                        J->path);
      else if (strcmp(line, journal_magic) != 0)
        rc = CSUB_ERROR(ctx, CSUB_EINPUT, "%s:1: --resume: not a sweep journal", J->path);
    } else if (lineno == 2) {
      if (strncmp(line, "options: ", 9) != 0 || strcmp(line + 9, opt) != 0)
        rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                        "%s:2: --resume: the sweep was run with other "
                        "options (recorded '%s', now '%s'); resume with the same sweep "
                        "options or start afresh without --resume",
                        J->path, strncmp(line, "options: ", 9) == 0 ? line + 9 : line, opt);
    } else if (lineno == 3) {
      if (strncmp(line, "inputs: ", 8) != 0 || strcmp(line + 8, o->inputs) != 0)
        rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                        "%s:3: --resume: the sweep was run with another "
                        "model or other --set overrides (model hash recorded '%.16s', now "
                        "'%.16s'); resume with the same inputs or start afresh without "
                        "--resume",
                        J->path, strncmp(line, "inputs: ", 8) == 0 ? line + 8 : line, o->inputs);
    } else {
      int k, round;
      csub_sweep_point p;
      if (journal_parse(line, &k, &round, &p) != 0)
        rc = CSUB_ERROR(ctx, CSUB_EINPUT, "%s:%d: --resume: malformed record", J->path, lineno);
      else
        rc = journal_store(J, k, round, &p);
    }
    valid = (size_t)(eol + 1 - text);
    line = eol + 1;
  }
  free(text);
  if (rc == CSUB_OK && lineno < 3)
    rc = CSUB_ERROR(ctx, CSUB_EINPUT,
                    "%s: --resume: the journal has no header (the sweep "
                    "was killed while creating it); start afresh without --resume",
                    J->path);
  if (rc == CSUB_OK && writer) {
    if (truncate(J->path, (off_t)valid) != 0 || !(J->f = fopen(J->path, "ab")))
      rc = CSUB_ERROR(ctx, CSUB_EIO, "sweep: cannot append to %s: %s", J->path, strerror(errno));
  }
  if (rc)
    journal_free(J);
  else
    csub_log(ctx, 1, "sweep: resume = %s, recorded_points = %d", J->path, J->n_read);
  return rc;
}

/* The recorded point k if the journal holds it: 1 (copied into *p), 0 (evaluate it),
 * < 0 a status (the record does not belong to this search). */
static int journal_take(csub_context *ctx, journal *J, int k, int round, csub_real v,
                        csub_sweep_point *p)
{
  if (!J || k >= J->cap || !J->have[k]) return 0;
  if (J->round[k] != round || memcmp(&J->pts[k].value, &v, sizeof v) != 0)
    return -CSUB_ERROR(ctx, CSUB_EINPUT,
                       "%s: --resume: point %d was recorded at value %.17g "
                       "in round %d, the search now asks for %.17g in round %d (the journal "
                       "belongs to another search); start afresh without --resume",
                       J->path, k, J->pts[k].value, J->round[k], v, round);
  *p = J->pts[k];
  J->n_used++;
  return 1;
}

/* Run the evaluator for point k into *out, in this process. */
static int eval_here(csub_sweep_eval_fn eval, void *user, const char *pdir, csub_real v,
                     csub_sweep_point *out)
{
  memset(out, 0, sizeof *out);
  out->value = v;
  out->indicator = NAN;
  out->t_instability_s = NAN;
  out->tip_max_m = NAN;
  out->failure_after_s = NAN;
  int rc = eval(user, v, pdir, out);
  out->value = v;
  return rc;
}

/* What a worker sends back: the evaluator's status and the point. */
typedef struct worker_msg {
  int rc;
  csub_sweep_point point;
} worker_msg;
/* the worker writes its message and exits without waiting for the parent to read:
 * the message must fit into an empty pipe (4096 bytes even on small systems) */
_Static_assert(sizeof(worker_msg) <= 4096, "sweep: worker message larger than a pipe");

typedef struct worker {
  pid_t pid;
  int fd;
  int slot; /* index into the round's points */
} worker;

/* Read the message of a worker that has ended (status from waitpid). A worker that
 * died without a message gives a FAILED point (never an instability).
 * Returns the evaluator's status. */
static int collect(const worker *w, csub_sweep_point *dst, int status)
{
  worker_msg msg;
  size_t got = 0;
  while (got < sizeof msg) {
    ssize_t r = read(w->fd, (char *)&msg + got, sizeof msg - got);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    got += (size_t)r;
  }
  if (got == sizeof msg) {
    *dst = msg.point;
    return msg.rc;
  }
  csub_real v = dst->value;
  memset(dst, 0, sizeof *dst);
  dst->value = v;
  dst->verdict = CSUB_SWEEP_FAILED;
  dst->indicator = dst->tip_max_m = dst->t_instability_s = dst->failure_after_s = NAN;
  if (WIFSIGNALED(status))
    snprintf(dst->message, sizeof dst->message, "worker process killed by signal %d",
             WTERMSIG(status));
  else
    snprintf(dst->message, sizeof dst->message, "worker process exited (%d) without a result",
             WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  return CSUB_OK;
}

/* MPI: when the program runs under mpirun (MPI initialized by `corosub sweep`, size > 1),
 * point j of every round belongs to rank j mod size; each rank evaluates its points (with
 * its own forked workers) and every point is then broadcast from its rank, so all ranks
 * hold the same points and take the same search decisions. Only rank 0 writes sweep.csv
 * and summary.json; points/<k>/ is written by the rank that ran the point (a shared
 * folder is assumed). */
static void mpi_layout(int *rank, int *size)
{
  *rank = 0;
  *size = 1;
#ifdef CSUB_HAVE_MPI
  int on = 0, off = 0;
  MPI_Initialized(&on);
  MPI_Finalized(&off);
  if (on && !off) {
    MPI_Comm_rank(MPI_COMM_WORLD, rank);
    MPI_Comm_size(MPI_COMM_WORLD, size);
  }
#endif
}

/* After a round: point k0 + j from rank j mod size to all; the fatal status of any rank
 * to all (the lowest nonzero code wins, so all ranks return the same). */
static int mpi_share(csub_context *ctx, csub_sweep_point *pts, int m, int fatal)
{
  int rank, size;
  mpi_layout(&rank, &size);
  if (size <= 1) return fatal;
#ifdef CSUB_HAVE_MPI
  for (int j = 0; j < m; j++)
    if (MPI_Bcast(&pts[j], (int)sizeof pts[j], MPI_BYTE, j % size, MPI_COMM_WORLD) != MPI_SUCCESS)
      return CSUB_ERROR(ctx, CSUB_EIO, "sweep: MPI_Bcast of point %d failed", j);
  int mine = fatal ? fatal : 0, lo = 0, hi = 0;
  MPI_Allreduce(&mine, &lo, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(&mine, &hi, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return lo ? lo : hi;
#else
  (void)ctx;
  (void)pts;
  (void)m;
  return fatal;
#endif
}

/* One line per point as it ends (value, verdict, wall time), so that a long sweep shows
 * its progress point by point. */
static void log_point(csub_context *ctx, int k, const csub_sweep_point *p, int from_journal)
{
  if (p->verdict == CSUB_SWEEP_FAILED)
    csub_log(ctx, 1,
             "sweep: point = %d, value = %.10g, verdict = failed (%s); skipped, "
             "wall_time_s = %.2f%s",
             k, p->value, p->message, p->wall_time_s, from_journal ? " (from the journal)" : "");
  else
    csub_log(ctx, 1,
             "sweep: point = %d, value = %.10g, verdict = %s, indicator = %.6g, "
             "tip_max_m = %.6g, t_instability_s = %.6g, wall_time_s = %.2f%s%s%s",
             k, p->value, csub_sweep_verdict_name(p->verdict), p->indicator, p->tip_max_m,
             p->t_instability_s, p->wall_time_s, p->message[0] ? "; " : "", p->message,
             from_journal ? " (from the journal)" : "");
}

/* Evaluate the m values of one round into s (points k0 .. k0+m−1), with up to
 * `workers` processes. The points are written in value order whatever finishes first. */
static int eval_round(csub_context *ctx, sweep_state *s, int round, const csub_real *vals, int m,
                      int workers, csub_sweep_eval_fn eval, void *user, const char *dir, journal *J)
{
  int rc = grow(s, m);
  if (rc) return rc;
  int k0 = s->n, fatal = CSUB_OK, rank, size;
  mpi_layout(&rank, &size);
  char pdir[4200];
  /* points recorded by an interrupted sweep (resume) are taken, not evaluated; every
   * rank reads the same journal, so all ranks take the same ones */
  char recorded[64], *rec = recorded;
  if (m > 64 && !(rec = calloc((size_t)m, 1))) return CSUB_ENOMEM;
  for (int j = 0; j < m; j++) {
    csub_sweep_point *p = &s->pts[k0 + j];
    s->round[k0 + j] = round;
    int t = fatal ? 0 : journal_take(ctx, J, k0 + j, round, vals[j], p);
    if (t < 0) fatal = -t;
    rec[j] = t > 0;
    if (rec[j]) continue;
    snprintf(pdir, sizeof pdir, "%s/points/%d", dir, k0 + j);
    /* (no early return: under MPI every rank must reach mpi_share) */
    if (j % size == rank && !fatal) fatal = csub_mkdir_p(ctx, pdir);
    memset(p, 0, sizeof *p); /* as written if the sweep stops before this point runs */
    p->value = vals[j];
    p->verdict = CSUB_SWEEP_FAILED;
    p->indicator = p->tip_max_m = p->t_instability_s = p->failure_after_s = NAN;
    snprintf(p->message, sizeof p->message, "not evaluated (the sweep stopped)");
  }
  /* this rank's points of the round: j = rank, rank + size, ... (all when size = 1);
   * under MPI the journal is written by rank 0 after the round's points are shared */
  journal *Jw = size > 1 ? NULL : J;
  int mine[64], n_mine = 0, *own = mine;
  if (m > 64 && !(own = malloc((size_t)m * sizeof *own))) {
    if (rec != recorded) free(rec);
    return CSUB_ENOMEM;
  }
  for (int j = rank; j < m && !fatal; j += size)
    if (!rec[j]) own[n_mine++] = j;
  if (workers <= 1) {
    for (int i = 0; i < n_mine && !fatal; i++) {
      int j = own[i];
      snprintf(pdir, sizeof pdir, "%s/points/%d", dir, k0 + j);
      csub_log(ctx, 1, "sweep: point = %d, value = %.10g, started", k0 + j, vals[j]);
      fatal = eval_here(eval, user, pdir, vals[j], &s->pts[k0 + j]);
      if (!fatal) log_point(ctx, k0 + j, &s->pts[k0 + j], 0);
      if (!fatal) fatal = journal_append(ctx, Jw, k0 + j, round, &s->pts[k0 + j]);
    }
  } else {
    worker *ws = calloc((size_t)workers, sizeof *ws);
    if (!ws) {
      if (own != mine) free(own);
      return CSUB_ENOMEM;
    }
    int running = 0, nx = 0, next = 0;
    while (nx < n_mine || running > 0) {
      if (nx < n_mine && running < workers && !fatal) {
        next = own[nx];
        csub_log(ctx, 1, "sweep: point = %d, value = %.10g, started", k0 + next, vals[next]);
        int fds[2];
        if (pipe(fds) != 0) {
          fatal = CSUB_ERROR(ctx, CSUB_EIO, "sweep: pipe failed: %s", strerror(errno));
          continue;
        }
        fflush(stdout);
        fflush(stderr);
        pid_t parent = getpid(), pid = fork();
        (void)parent; /* used by the worker on Linux */
        if (pid < 0) {
          close(fds[0]);
          close(fds[1]);
          fatal = CSUB_ERROR(ctx, CSUB_EIO, "sweep: fork failed: %s", strerror(errno));
          continue;
        }
        if (pid == 0) { /* worker: evaluate, send, leave without running exit handlers */
          close(fds[0]);
#ifdef __linux__
          /* a worker must not outlive a sweep that was killed (Ctrl-C, a test timeout):
           * a tube run takes long */
          prctl(PR_SET_PDEATHSIG, SIGTERM);
          if (getppid() != parent) _exit(4);
#endif
          worker_msg msg;
          memset(&msg, 0, sizeof msg);
          snprintf(pdir, sizeof pdir, "%s/points/%d", dir, k0 + next);
          msg.rc = eval_here(eval, user, pdir, vals[next], &msg.point);
          size_t put = 0;
          while (put < sizeof msg) {
            ssize_t w = write(fds[1], (const char *)&msg + put, sizeof msg - put);
            if (w < 0 && errno == EINTR) continue;
            if (w <= 0) break;
            put += (size_t)w;
          }
          close(fds[1]);
          fflush(stderr);
          _exit(put == sizeof msg ? 0 : 3);
        }
        close(fds[1]);
        ws[running].pid = pid;
        ws[running].fd = fds[0];
        ws[running].slot = next;
        running++;
        nx++;
        continue;
      }
      if (running == 0) break; /* fatal before all points started */
      /* wait for any worker to end; its message (it fits into the pipe) is then complete */
      int status = 0;
      pid_t done = waitpid(-1, &status, 0);
      if (done < 0 && errno == EINTR) continue;
      int i = 0;
      while (i < running && ws[i].pid != done) i++;
      if (done < 0 || i == running) {
        if (done < 0) { /* no children left: should not happen; fail the rest */
          for (i = 0; i < running; i++) {
            collect(&ws[i], &s->pts[k0 + ws[i].slot], status);
            close(ws[i].fd);
          }
          running = 0;
        }
        continue; /* another child of this process: not ours */
      }
      int wrc = collect(&ws[i], &s->pts[k0 + ws[i].slot], status);
      close(ws[i].fd);
      if (size == 1) log_point(ctx, k0 + ws[i].slot, &s->pts[k0 + ws[i].slot], 0);
      if (!wrc) wrc = journal_append(ctx, Jw, k0 + ws[i].slot, round, &s->pts[k0 + ws[i].slot]);
      if (wrc && !fatal) fatal = wrc;
      ws[i] = ws[running - 1];
      running--;
    }
    free(ws);
  }
  if (own != mine) free(own);
  fatal = mpi_share(ctx, &s->pts[k0], m, fatal);
  for (int j = 0; j < m && size > 1 && rank == 0 && !fatal; j++)
    if (!rec[j]) fatal = journal_append(ctx, J, k0 + j, round, &s->pts[k0 + j]);
  s->n = k0 + m;
  for (int j = 0; j < m && rank == 0; j++) /* recorded and other ranks' points */
    if (rec[j] || size > 1) log_point(ctx, k0 + j, &s->pts[k0 + j], rec[j]);
  if (rec != recorded) free(rec);
  return fatal;
}

static int write_table(csub_context *ctx, const sweep_state *st, const char *dir, int complete);

/* One round, then sweep.csv.partial with every point so far (rank 0). */
static int run_round(csub_context *ctx, sweep_state *s, int round, const csub_real *vals, int m,
                     int workers, csub_sweep_eval_fn eval, void *user, const char *dir, journal *J)
{
  int rc = eval_round(ctx, s, round, vals, m, workers, eval, user, dir, J), rank, size;
  mpi_layout(&rank, &size);
  if (rc == CSUB_OK && rank == 0) rc = write_table(ctx, s, dir, 0);
  return rc;
}

/* The bracket from all points: lowest unstable u, highest stable below it s.
 * Returns 1 if both exist; *has_u / *has_s say which exist. */
static int bracket(const sweep_state *st, int *iu, int *is)
{
  *iu = *is = -1;
  for (int k = 0; k < st->n; k++)
    if (st->pts[k].verdict == CSUB_SWEEP_UNSTABLE &&
        (*iu < 0 || st->pts[k].value < st->pts[*iu].value))
      *iu = k;
  for (int k = 0; k < st->n; k++) {
    if (st->pts[k].verdict != CSUB_SWEEP_STABLE) continue;
    if (*iu >= 0 && st->pts[k].value >= st->pts[*iu].value) continue;
    if (*is < 0 || st->pts[k].value > st->pts[*is].value) *is = k;
  }
  return *iu >= 0 && *is >= 0;
}

/* sweep.csv from the points so far: complete = 0 leaves sweep.csv.partial (rewritten
 * after every round, so an interrupted sweep shows its points but no complete table). */
static int write_table(csub_context *ctx, const sweep_state *st, const char *dir, int complete)
{
  static const char *const cols[] = {
      "point",     "round",           "value",       "verdict", "indicator",
      "tip_max_m", "t_instability_s", "wall_time_s", "steps",   "failure_after_s"};
  char path[4200];
  snprintf(path, sizeof path, "%s/sweep.csv", dir);
  csub_table *t = NULL;
  int rc = csub_table_open(ctx, path, 10, cols, &t);
  if (rc) return rc;
  for (int k = 0; k < st->n && !rc; k++) {
    const csub_sweep_point *p = &st->pts[k];
    csub_table_put_int(t, k);
    csub_table_put_int(t, st->round[k]);
    csub_table_put_real(t, p->value);
    csub_table_put_text(t, csub_sweep_verdict_name(p->verdict));
    csub_table_put_real(t, p->indicator);
    csub_table_put_real(t, p->tip_max_m);
    csub_table_put_real(t, p->t_instability_s);
    csub_table_put_real(t, p->wall_time_s);
    csub_table_put_int(t, p->steps);
    /* an unstable point whose run failed later: how long after the instability (the
     * failure is reported, the criterion decided); NaN otherwise */
    csub_table_put_real(t, p->failure_after_s);
    rc = csub_table_end_row(t);
  }
  int rc2 = csub_table_close(&t, complete && rc == CSUB_OK);
  return rc ? rc : rc2;
}

static int write_outputs(csub_context *ctx, const sweep_state *st, const csub_sweep_options *o,
                         const csub_sweep_result *r, int resumed, int status, const char *dir)
{
  char path[4200];
  int rc = write_table(ctx, st, dir, status == CSUB_OK), rc2;
  csub_json *js = NULL;
  if (csub_json_create(&js) != CSUB_OK) return CSUB_ENOMEM;
  csub_json_string(js, "parameter", o->param);
  csub_json_string(js, "criterion", csub_sweep_criterion_name(o->criterion));
  csub_json_real(js, "bound", o->bound);
  csub_json_real(js, "tolerance", o->tol);
  csub_json_real(js, "critical_value", r->critical_value);
  csub_json_real(js, "bracket_lo", r->bracket_lo);
  csub_json_real(js, "bracket_hi", r->bracket_hi);
  csub_json_bool(js, "bracketed", r->bracketed);
  csub_json_string(js, "stop", r->stop);
  csub_json_int(js, "points", r->n_points);
  csub_json_int(js, "failed", r->n_failed);
  csub_json_int(js, "rounds", r->n_rounds);
  csub_json_int(js, "per_round", o->per_round);
  csub_json_int(js, "workers", o->workers);
  int rank, size;
  mpi_layout(&rank, &size);
  csub_json_int(js, "mpi_ranks", size); /* 1 without MPI */
  csub_json_real(js, "wall_time_s", r->wall_time_s);
  csub_json_int(js, "resumed_points", resumed); /* taken from sweep.journal */
  csub_json_bool(js, "complete", status == CSUB_OK);
  if (status != CSUB_OK) csub_json_string(js, "error", csub_context_last_error(ctx));
  csub_json_begin_array(js, "failed_points");
  for (int k = 0; k < st->n; k++) {
    if (st->pts[k].verdict != CSUB_SWEEP_FAILED) continue;
    csub_json_begin_object(js, NULL);
    csub_json_int(js, "point", k);
    csub_json_real(js, "value", st->pts[k].value);
    csub_json_string(js, "message", st->pts[k].message);
    csub_json_end_object(js);
  }
  csub_json_end_array(js);
  /* unstable points whose runs failed after the criterion was met (not failed points) */
  csub_json_begin_array(js, "failed_after_instability");
  for (int k = 0; k < st->n; k++) {
    csub_real fa = st->pts[k].failure_after_s;
    if (isnan(fa)) continue;
    csub_json_begin_object(js, NULL);
    csub_json_int(js, "point", k);
    csub_json_real(js, "value", st->pts[k].value);
    csub_json_real(js, "t_instability_s", st->pts[k].t_instability_s);
    csub_json_real(js, "failure_after_s", fa);
    csub_json_string(js, "message", st->pts[k].message);
    csub_json_end_object(js);
  }
  csub_json_end_array(js);
  snprintf(path, sizeof path, "%s/summary.json", dir);
  rc2 = csub_json_write(ctx, js, path);
  csub_json_free(&js);
  return rc ? rc : rc2;
}

int csub_sweep_search(csub_context *ctx, const csub_sweep_options *opts_in, csub_sweep_eval_fn eval,
                      void *user, const char *dir, csub_sweep_result *result)
{
  if (!opts_in || !eval || !dir) return CSUB_ERROR(ctx, CSUB_EINVAL, "sweep: NULL argument");
  double wall0 = csub_wall_seconds();
  csub_sweep_options o = *opts_in;
  if (!o.param[0]) snprintf(o.param, sizeof o.param, "accel_scale");
  if (o.lo == 0 && o.hi == 0) {
    o.lo = 1;
    o.hi = 1.5;
  }
  if (o.tol == 0) o.tol = 0.01;
  if (o.criterion == CSUB_SWEEP_TIP && o.bound == 0) o.bound = 0.25;
  int rank, size;
  mpi_layout(&rank, &size);
  if (o.workers <= 0 && size > 1) o.workers = 1; /* under MPI: one point at a time per rank */
  if (o.workers <= 0) {
    long nc = sysconf(_SC_NPROCESSORS_ONLN);
    o.workers = nc > 0 ? (int)nc : 1;
  }
  if (o.per_round <= 0) o.per_round = 3;
  if (o.max_expand <= 0) o.max_expand = 4;
  if (o.max_rounds <= 0) o.max_rounds = 40;
  if (!(o.lo < o.hi) || !(o.tol > 0) || !isfinite(o.lo) || !isfinite(o.hi))
    return CSUB_ERROR(ctx, CSUB_EINVAL,
                      "sweep: need lo < hi and tol > 0 (lo = %g, hi = %g, "
                      "tol = %g)",
                      o.lo, o.hi, o.tol);
  if (csub_sweep_criterion_name(o.criterion) == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "sweep: unknown criterion %d", o.criterion);
  csub_sweep_result r = {
      .bracket_lo = NAN, .bracket_hi = NAN, .critical_value = NAN, .stop = "not_bracketed"};
  sweep_state st = {0};
  int m = o.per_round, round = 0, rc;
  csub_log(ctx, 1,
           "sweep: parameter = %s, bracket = [%g, %g], tol = %g, criterion = %s, "
           "bound = %g, workers = %d, per_round = %d",
           o.param, o.lo, o.hi, o.tol, csub_sweep_criterion_name(o.criterion), o.bound, o.workers,
           m);
  journal J;
  rc = journal_open(ctx, &J, &o, dir, rank == 0); /* a refused resume changes nothing */
  if (rc) return rc;
  /* the tables of an earlier sweep in this folder must not look like this one's */
  char old[4200];
  if (rank == 0) {
    snprintf(old, sizeof old, "%s/sweep.csv", dir);
    remove(old);
    snprintf(old, sizeof old, "%s/summary.json", dir);
    remove(old);
  }
  csub_real *vals = malloc((size_t)(m > 2 ? m : 2) * sizeof *vals);
  if (!vals) {
    journal_free(&J);
    return CSUB_ENOMEM;
  }
  vals[0] = o.lo;
  vals[1] = o.hi;
  rc = run_round(ctx, &st, round++, vals, 2, o.workers, eval, user, dir, &J);
  const csub_real w0 = o.hi - o.lo;
  int iu, is;
  /* expansion: beyond the end that does not bracket */
  for (int e = 0; rc == CSUB_OK && e < o.max_expand && !bracket(&st, &iu, &is); e++) {
    if (iu < 0) { /* nothing unstable yet: go up from the highest evaluated value */
      csub_real top = o.hi;
      for (int k = 0; k < st.n; k++) top = fmax(top, st.pts[k].value);
      for (int j = 0; j < m; j++) vals[j] = top + w0 * ldexp(1.0, j);
    } else { /* unstable at the bottom: go down from the lowest evaluated value */
      csub_real bot = o.lo;
      for (int k = 0; k < st.n; k++) bot = fmin(bot, st.pts[k].value);
      for (int j = 0; j < m; j++)
        vals[m - 1 - j] = bot > 0 ? bot * ldexp(1.0, -(j + 1)) : bot - w0 * ldexp(1.0, j);
    }
    csub_log(ctx, 1,
             "sweep: round = %d, expand = %s (%s), values = %.6g ... %.6g (%d points, "
             "expansion %d of at most %d)",
             round, iu < 0 ? "up" : "down",
             iu < 0 ? "no unstable point yet" : "no stable point below the lowest unstable one",
             vals[0], vals[m - 1], m, e + 1, o.max_expand);
    rc = run_round(ctx, &st, round++, vals, m, o.workers, eval, user, dir, &J);
  }
  int refine = 0;
  while (rc == CSUB_OK && bracket(&st, &iu, &is)) {
    r.bracketed = 1;
    csub_real a = st.pts[is].value, b = st.pts[iu].value;
    if (b - a <= o.tol) {
      r.stop = "converged";
      break;
    }
    if (refine++ >= o.max_rounds) {
      r.stop = "max_rounds";
      break;
    }
    /* failed points inside the bracket say nothing about stability: refine the gaps
     * between them and the bracket ends instead (the threshold may also lie among
     * them; then the search ends with "failed_points") */
    csub_real f_lo = b, f_hi = a;
    for (int k = 0; k < st.n; k++)
      if (st.pts[k].verdict == CSUB_SWEEP_FAILED && st.pts[k].value > a && st.pts[k].value < b) {
        f_lo = fmin(f_lo, st.pts[k].value);
        f_hi = fmax(f_hi, st.pts[k].value);
      }
    if (f_lo >= f_hi && f_lo == b) { /* no failed point inside: plain k-section */
      for (int j = 0; j < m; j++) vals[j] = a + (b - a) * (j + 1) / (m + 1);
    } else {
      int use_lo = f_lo - a > 0.5 * o.tol, use_hi = b - f_hi > 0.5 * o.tol;
      if (!use_lo && !use_hi) {
        csub_log(ctx, 1,
                 "sweep: stop = the bracket [%.10g, %.10g] is narrowed to points "
                 "that failed (no convergence) between %.10g and %.10g",
                 a, b, f_lo, f_hi);
        r.stop = "failed_points";
        break;
      }
      int m_lo = use_lo && use_hi ? (m + 1) / 2 : (use_lo ? m : 0), m_hi = m - m_lo;
      for (int j = 0; j < m_lo; j++) vals[j] = a + (f_lo - a) * (j + 1) / (m_lo + 1);
      for (int j = 0; j < m_hi; j++) vals[m_lo + j] = f_hi + (b - f_hi) * (j + 1) / (m_hi + 1);
    }
    /* progress by the bracket's width, in decades from the first to tol */
    char eta[96];
    double frac = w0 > o.tol && b - a > 0 ? log(w0 / (b - a)) / log(w0 / o.tol) : 0;
    csub_log(ctx, 1, "sweep: round = %d, bracket = [%.10g, %.10g], points = %d%s", round, a, b,
             st.n, csub_study_progress(eta, sizeof eta, wall0, frac));
    int n_before = st.n;
    rc = run_round(ctx, &st, round++, vals, m, o.workers, eval, user, dir, &J);
    int all_failed = 1;
    for (int k = n_before; k < st.n; k++)
      if (st.pts[k].verdict != CSUB_SWEEP_FAILED) all_failed = 0;
    if (rc == CSUB_OK && all_failed) {
      csub_log(ctx, 1,
               "sweep: stop = every point of round %d failed (no convergence); the "
               "bracket cannot be refined",
               round - 1);
      r.stop = "failed_points";
      break;
    }
  }
  if (bracket(&st, &iu, &is)) {
    r.bracketed = 1;
    const csub_sweep_point *ps = &st.pts[is], *pu = &st.pts[iu];
    r.bracket_lo = ps->value;
    r.bracket_hi = pu->value;
    csub_real gs = ps->indicator, gu = pu->indicator;
    /* g crosses 1 between the ends: linear interpolation of the continuous indicator */
    if (isfinite(gs) && isfinite(gu) && gu > gs && gs <= 1 && gu >= 1)
      r.critical_value = ps->value + (1 - gs) / (gu - gs) * (pu->value - ps->value);
    else
      r.critical_value = 0.5 * (ps->value + pu->value);
  } else {
    if (iu >= 0) r.bracket_hi = st.pts[iu].value;
    if (is >= 0) r.bracket_lo = st.pts[is].value;
  }
  r.n_points = st.n;
  r.n_rounds = round;
  for (int k = 0; k < st.n; k++) r.n_failed += st.pts[k].verdict == CSUB_SWEEP_FAILED;
  r.wall_time_s = csub_wall_seconds() - wall0;
  if (rc == CSUB_OK && J.n_used < J.n_read)
    csub_log(ctx, 1,
             "sweep: journal = %d of its %d points used (the others were not "
             "reached by the search)",
             J.n_used, J.n_read);
  int rw = rank == 0 ? write_outputs(ctx, &st, &o, &r, J.n_used, rc, dir) : CSUB_OK;
  journal_free(&J);
  if (rc == CSUB_OK) rc = rw;
  csub_log(ctx, 1,
           "sweep: stop = %s, critical_value = %.10g, bracket_lo = %.10g, "
           "bracket_hi = %.10g, points = %d, failed = %d, wall_time_s = %.2f",
           r.stop, r.critical_value, r.bracket_lo, r.bracket_hi, r.n_points, r.n_failed,
           r.wall_time_s);
  if (result) *result = r;
  free(vals);
  free(st.pts);
  free(st.round);
  return rc;
}
