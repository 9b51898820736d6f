/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Instability-threshold search: bracketing and k-section rounds run by worker processes. */
#define _POSIX_C_SOURCE 200809L /* fork, pipe, waitpid, sysconf */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#ifdef __linux__
#include <signal.h>
#include <sys/prctl.h>
#endif

#include "corosub/output.h"
#include "corosub/study.h"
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

static double wall_now(void)
{
  struct timespec ts;
  timespec_get(&ts, TIME_UTC);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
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

/* Run the evaluator for point k into *out, in this process. */
static int eval_here(csub_sweep_eval_fn eval, void *user, const char *pdir, csub_real v,
                     csub_sweep_point *out)
{
  memset(out, 0, sizeof *out);
  out->value = v;
  out->indicator = NAN;
  out->t_instability_s = NAN;
  out->tip_max_m = NAN;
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
  dst->indicator = dst->tip_max_m = dst->t_instability_s = NAN;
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
    if (MPI_Bcast(&pts[j], (int)sizeof pts[j], MPI_BYTE, j % size, MPI_COMM_WORLD) !=
        MPI_SUCCESS)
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

/* Evaluate the m values of one round into s (points k0 .. k0+m−1), with up to
 * `workers` processes. The points are written in value order whatever finishes first. */
static int eval_round(csub_context *ctx, sweep_state *s, int round, const csub_real *vals,
                      int m, int workers, csub_sweep_eval_fn eval, void *user, const char *dir)
{
  int rc = grow(s, m);
  if (rc) return rc;
  int k0 = s->n, fatal = CSUB_OK, rank, size;
  mpi_layout(&rank, &size);
  char pdir[4200];
  for (int j = 0; j < m; j++) {
    snprintf(pdir, sizeof pdir, "%s/points/%d", dir, k0 + j);
    /* (no early return: under MPI every rank must reach mpi_share) */
    if (j % size == rank && !fatal) fatal = csub_mkdir_p(ctx, pdir);
    csub_sweep_point *p = &s->pts[k0 + j];
    memset(p, 0, sizeof *p); /* as written if the sweep stops before this point runs */
    p->value = vals[j];
    p->verdict = CSUB_SWEEP_FAILED;
    p->indicator = p->tip_max_m = p->t_instability_s = NAN;
    snprintf(p->message, sizeof p->message, "not evaluated (the sweep stopped)");
    s->round[k0 + j] = round;
  }
  /* this rank's points of the round: j = rank, rank + size, ... (all when size = 1) */
  int mine[64], n_mine = 0, *own = mine;
  if (m > 64 && !(own = malloc((size_t)m * sizeof *own))) return CSUB_ENOMEM;
  for (int j = rank; j < m && !fatal; j += size) own[n_mine++] = j;
  if (workers <= 1) {
    for (int i = 0; i < n_mine && !fatal; i++) {
      int j = own[i];
      snprintf(pdir, sizeof pdir, "%s/points/%d", dir, k0 + j);
      fatal = eval_here(eval, user, pdir, vals[j], &s->pts[k0 + j]);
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
      if (wrc && !fatal) fatal = wrc;
      ws[i] = ws[running - 1];
      running--;
    }
    free(ws);
  }
  if (own != mine) free(own);
  fatal = mpi_share(ctx, &s->pts[k0], m, fatal);
  s->n = k0 + m;
  for (int j = 0; j < m && rank == 0; j++) {
    const csub_sweep_point *p = &s->pts[k0 + j];
    if (p->verdict == CSUB_SWEEP_FAILED)
      csub_log(ctx, 1, "sweep: point = %d, value = %.10g, verdict = failed (%s); skipped",
               k0 + j, p->value, p->message);
    else
      csub_log(ctx, 1, "sweep: point = %d, value = %.10g, verdict = %s, indicator = %.6g, "
               "tip_max_m = %.6g, wall_time_s = %.2f", k0 + j, p->value,
               csub_sweep_verdict_name(p->verdict), p->indicator, p->tip_max_m,
               p->wall_time_s);
  }
  return fatal;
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

static int write_outputs(csub_context *ctx, const sweep_state *st, const csub_sweep_options *o,
                         const csub_sweep_result *r, const char *dir)
{
  static const char *const cols[] = {"point", "round", "value", "verdict", "indicator",
                                     "tip_max_m", "t_instability_s", "wall_time_s", "steps"};
  char path[4200];
  snprintf(path, sizeof path, "%s/sweep.csv", dir);
  csub_table *t = NULL;
  int rc = csub_table_open(ctx, path, 9, cols, &t);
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
    rc = csub_table_end_row(t);
  }
  int rc2 = csub_table_close(&t, rc == CSUB_OK);
  if (rc == CSUB_OK) rc = rc2;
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
  snprintf(path, sizeof path, "%s/summary.json", dir);
  rc2 = csub_json_write(ctx, js, path);
  csub_json_free(&js);
  return rc ? rc : rc2;
}

int csub_sweep_search(csub_context *ctx, const csub_sweep_options *opts_in,
                      csub_sweep_eval_fn eval, void *user, const char *dir,
                      csub_sweep_result *result)
{
  if (!opts_in || !eval || !dir) return CSUB_ERROR(ctx, CSUB_EINVAL, "sweep: NULL argument");
  double wall0 = wall_now();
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
    return CSUB_ERROR(ctx, CSUB_EINVAL, "sweep: need lo < hi and tol > 0 (lo = %g, hi = %g, "
                      "tol = %g)", o.lo, o.hi, o.tol);
  if (csub_sweep_criterion_name(o.criterion) == NULL)
    return CSUB_ERROR(ctx, CSUB_EINVAL, "sweep: unknown criterion %d", o.criterion);
  csub_sweep_result r = {.bracket_lo = NAN, .bracket_hi = NAN, .critical_value = NAN,
                         .stop = "not_bracketed"};
  sweep_state st = {0};
  int m = o.per_round, round = 0, rc;
  csub_real *vals = malloc((size_t)(m > 2 ? m : 2) * sizeof *vals);
  if (!vals) return CSUB_ENOMEM;
  csub_log(ctx, 1, "sweep: parameter = %s, bracket = [%g, %g], tol = %g, criterion = %s, "
           "bound = %g, workers = %d, per_round = %d", o.param, o.lo, o.hi, o.tol,
           csub_sweep_criterion_name(o.criterion), o.bound, o.workers, m);
  vals[0] = o.lo;
  vals[1] = o.hi;
  rc = eval_round(ctx, &st, round++, vals, 2, o.workers, eval, user, dir);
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
    csub_log(ctx, 1, "sweep: round = %d, expand = %s", round, iu < 0 ? "up" : "down");
    rc = eval_round(ctx, &st, round++, vals, m, o.workers, eval, user, dir);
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
      if (st.pts[k].verdict == CSUB_SWEEP_FAILED && st.pts[k].value > a &&
          st.pts[k].value < b) {
        f_lo = fmin(f_lo, st.pts[k].value);
        f_hi = fmax(f_hi, st.pts[k].value);
      }
    if (f_lo >= f_hi && f_lo == b) { /* no failed point inside: plain k-section */
      for (int j = 0; j < m; j++) vals[j] = a + (b - a) * (j + 1) / (m + 1);
    } else {
      int use_lo = f_lo - a > 0.5 * o.tol, use_hi = b - f_hi > 0.5 * o.tol;
      if (!use_lo && !use_hi) {
        csub_log(ctx, 1, "sweep: stop = the bracket [%.10g, %.10g] is narrowed to points "
                 "that failed (no convergence) between %.10g and %.10g", a, b, f_lo, f_hi);
        r.stop = "failed_points";
        break;
      }
      int m_lo = use_lo && use_hi ? (m + 1) / 2 : (use_lo ? m : 0), m_hi = m - m_lo;
      for (int j = 0; j < m_lo; j++) vals[j] = a + (f_lo - a) * (j + 1) / (m_lo + 1);
      for (int j = 0; j < m_hi; j++) vals[m_lo + j] = f_hi + (b - f_hi) * (j + 1) / (m_hi + 1);
    }
    csub_log(ctx, 1, "sweep: round = %d, bracket = [%.10g, %.10g]", round, a, b);
    int n_before = st.n;
    rc = eval_round(ctx, &st, round++, vals, m, o.workers, eval, user, dir);
    int all_failed = 1;
    for (int k = n_before; k < st.n; k++)
      if (st.pts[k].verdict != CSUB_SWEEP_FAILED) all_failed = 0;
    if (rc == CSUB_OK && all_failed) {
      csub_log(ctx, 1, "sweep: stop = every point of round %d failed (no convergence); the "
               "bracket cannot be refined", round - 1);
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
  r.wall_time_s = wall_now() - wall0;
  int rw = rank == 0 ? write_outputs(ctx, &st, &o, &r, dir) : CSUB_OK;
  if (rc == CSUB_OK) rc = rw;
  csub_log(ctx, 1, "sweep: stop = %s, critical_value = %.10g, bracket_lo = %.10g, "
           "bracket_hi = %.10g, points = %d, failed = %d, wall_time_s = %.2f", r.stop,
           r.critical_value, r.bracket_lo, r.bracket_hi, r.n_points, r.n_failed,
           r.wall_time_s);
  if (result) *result = r;
  free(vals);
  free(st.pts);
  free(st.round);
  return rc;
}
