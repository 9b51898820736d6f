# SPDX-License-Identifier: GPL-3.0-or-later
"""corosub.Model: a model file loaded with parameter overrides, and its studies."""
import ctypes
import json
import os
import signal
import tempfile
import threading

import numpy as np

from . import _lib
from ._lib import lib
from . import errors
from . import results as R

SUPPORT_JOINTS_FIXED, SUPPORT_FREE = 0, 1  # csub_study_support
STRESS = {None: -1, "model": -1, "condensed": 0, "tied": 1, "split": 2}
STIFFNESS_KIND = {"rotating": 0, "path": 1, "maneuver": 2}
STIFFNESS_METHOD = {"auto": 0, "gyroscopic": 1, "symmetric": 2}


def _override(name, value):
    """`--set name=value` text of one override: numbers round-trip exact."""
    if isinstance(value, bool):
        value = int(value)
    if isinstance(value, float):
        value = repr(value)
    return f"{name}={value}"


class Model(_lib.Owner):
    """A model file loaded with parameter overrides (the CLI's `--set`):

        m = corosub.Model('models/tube.yaml', n_circ=8, n_axial=10)

    Keyword arguments override entries of the model's `parameters:` block; names that
    are not Python identifiers go in `sets` as "name=value" strings. Load errors raise
    corosub.InputError whose message (and .file/.line/.col) names file:line:col.
    Every study takes `out` (the result folder; default results/<model>-<verb> as the
    CLI's) and `progress` (a callable receiving each progress line the library logs;
    without one the lines go to stderr as the CLI's). `verbosity` (0 quiet, 1 progress,
    2 debug) is the CLI's -q/-v.
    """

    def __init__(self, path, sets=(), verbosity=1, **params):
        self.file = os.fspath(path)
        self.sets = [str(s) for s in sets] + [_override(k, v) for k, v in params.items()]
        self._ctx = ctypes.c_void_p()
        self._model = ctypes.c_void_p()
        if lib.csub_context_create(ctypes.byref(self._ctx)):
            raise MemoryError("corosub: csub_context_create")
        lib.csub_context_set_verbosity(self._ctx, int(verbosity))
        self.verbosity = int(verbosity)
        argv = (ctypes.c_char_p * max(1, len(self.sets)))(*[s.encode() for s in self.sets])
        rc = lib.csub_model_load(self._ctx, self.file.encode(), len(self.sets), argv,
                                 ctypes.byref(self._model))
        if rc:
            err = self._error(rc, "load")
            self.close()
            raise err

    # ------------------------------------------------------------ lifetime
    def close(self):
        """Free the C model and context (also done when the object is collected)."""
        if getattr(self, "_model", None):
            lib.csub_model_free(ctypes.byref(self._model))
        if getattr(self, "_ctx", None):
            lib.csub_context_free(ctypes.byref(self._ctx))

    # ------------------------------------------------------------ model data
    @property
    def name(self):
        """The model's `name` (default the file's stem): csub_model's first field."""
        return ctypes.string_at(self._model).decode()

    def parameter(self, name):
        """Final value of a parameter (after overrides and evaluation): float or str."""
        p = ctypes.POINTER(_lib.Param)()
        rc = lib.csub_model_parameter(self._model, name.encode(), ctypes.byref(p))
        if rc == errors.ENOTFOUND:
            raise KeyError(name)
        p = p.contents
        return p.string.decode() if p.is_string else p.number

    # ------------------------------------------------------------ plumbing
    def _error(self, rc, where):
        msg = (lib.csub_context_last_error(self._ctx) or b"").decode(errors="replace")
        status_name = lib.csub_strerror(rc).decode()
        lib.csub_context_clear_error(self._ctx)
        return errors.error_class(rc)(rc, status_name, msg, where)

    def _check(self, rc, where, dir=None):
        if rc:
            err = self._error(rc, where)
            err.dir = dir
            raise err

    def _dir(self, out, verb):
        d = os.fspath(out) if out is not None else os.path.join("results",
                                                               f"{self.name}-{verb}")
        os.makedirs(d, exist_ok=True)
        return d

    def _validate(self, support=SUPPORT_JOINTS_FIXED):
        self._check(lib.csub_study_validate_model(self._ctx, self._model, support), "check")

    def _call(self, verb, fn, progress, interrupt=None):
        """fn() -> status, called in a worker thread (ctypes releases the GIL) so that the
        main thread sees Ctrl-C: it then sets `interrupt` (a c_int the study polls, or the
        flag the point callbacks return) and waits for the study to stop at its next
        checkpoint. Returns (status, interrupted)."""
        box = {}
        handler = None
        if progress is not None:
            def log(level, line, user):
                try:
                    progress(line.decode(errors="replace"))
                except Exception as e:  # never into C: raised after the study
                    box.setdefault("callback_error", e)
            handler = self._log_keep = _lib.LOG_HANDLER(log)  # alive while C may call it
            lib.csub_context_set_log_handler(self._ctx, handler, None)

        done = threading.Event()

        def target():
            try:
                box["rc"] = fn()
            finally:
                done.set()

        # wait on an Event, not Thread.join: a KeyboardInterrupt inside join() leaves the
        # thread marked as finished on Python 3.11 while it still runs
        t = threading.Thread(target=target, name=f"corosub-{verb}", daemon=True)
        hit = False
        t.start()
        try:
            while not done.is_set():
                try:
                    done.wait(0.05)
                except KeyboardInterrupt:
                    if hit:
                        raise
                    hit = True
                    if interrupt is not None:
                        interrupt.value = 1
            t.join()
        finally:
            if handler is not None and done.is_set():
                lib.csub_context_set_log_handler(self._ctx, _lib.LOG_HANDLER(), None)
        if "callback_error" in box:
            raise box["callback_error"]
        return box["rc"], hit

    # ------------------------------------------------------------ studies
    def check(self):
        """`corosub check`: validate the model (every substructure builds) and return its
        size as a dict (the `check: key = value` lines; numbers converted)."""
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "check.txt")
            fp = _lib.libc.fopen(path.encode(), b"w")
            if not fp:
                raise OSError(f"corosub: cannot write {path}")
            try:
                rc = lib.csub_study_check(self._ctx, self._model, fp)
            finally:
                _lib.libc.fclose(fp)
            self._check(rc, "check")
            out = R.CheckResult()
            with open(path, encoding="utf-8") as f:
                for line in f:
                    key, _, value = line.partition(" = ")
                    key = key.split(": ", 1)[-1].strip()
                    value = value.strip()
                    for conv in (int, float):
                        try:
                            value = conv(value)
                            break
                        except ValueError:
                            pass
                    out[key] = value
            out["valid"] = True  # the CLI's last line
            return out

    def _simple(self, verb, study, out, progress, cls):
        self._validate()
        d = self._dir(out, verb)
        rc, hit = self._call(verb, lambda: study(self._ctx, self._model, d.encode()), progress)
        self._check(rc, verb, d)
        if hit:
            raise KeyboardInterrupt
        return cls(d)

    def modes(self, out=None, progress=None, shapes=True):
        """`corosub modes`: natural frequencies (joints fixed). Returns a ModesResult with
        frequencies_hz and, with shapes=True, the mode shapes of the first full
        substructure (computed again in memory with the same csub_fe_modes call the
        study makes; the study itself writes only the first 6 as VTU)."""
        r = self._simple("modes", lib.csub_study_modes, out, progress, R.ModesResult)
        if shapes:
            self._mode_shapes(r)
        return r

    def _mode_shapes(self, r):
        t = r.table
        subs = list(dict.fromkeys(t["substructure"].tolist()))
        full = [s for s in subs if not np.all(t["class"][t["substructure"] == s] == "reduced")]
        if not full:
            return
        isub = subs.index(full[0])
        f_study = t["frequency_hz"][t["substructure"] == full[0]]
        with self.fe(isub) as fe:
            n, nu = len(f_study), fe.n_unknowns
            freq = np.zeros(n)
            shapes = np.zeros((n, nu))  # row k = mode k (column k of the C matrix)
            rc = lib.csub_fe_modes(fe.fe, n, 0.0, _ptr(freq), _ptr(shapes))
            self._check(rc, "modes")
            # the study may use a shift (solver.eigen.shift): keep shapes only if they are
            # the study's modes (modes.csv has 10 significant digits)
            if not np.allclose(freq, f_study, rtol=1e-8, atol=1e-9):
                return
            r.shapes = shapes.T.copy()
            r.nodal_shapes = np.stack([fe.expand(s) for s in shapes])
            r.nodes, r.elements = fe.nodes(), fe.elements()

    def buckle(self, out=None, progress=None):
        """`corosub buckle`: linear buckling load factors (BuckleResult.load_factors)."""
        return self._simple("buckle", lib.csub_study_buckle, out, progress, R.BuckleResult)

    def reduce(self, out=None, progress=None):
        """`corosub reduce`: the reduced substructures (.csubred files, reduce.csv). For
        the operators themselves use Model.reduced()."""
        self._validate(SUPPORT_FREE)
        d = self._dir(out, "reduce")
        rc, hit = self._call("reduce", lambda: lib.csub_study_reduce_run(
            self._ctx, self._model, d.encode()), progress)
        self._check(rc, "reduce", d)
        if hit:
            raise KeyboardInterrupt
        return R.ReduceResult(d)

    def path(self, out=None, progress=None, resume=False, vtu_every=0, load_drop=0.0,
             eigenvalue=False, max_points=0):
        """`corosub path`: the static equilibrium path (arc-length continuation). Options
        as csub_study_path_options (0 = the default). Ctrl-C stops it after the current
        point (the checkpoint path.ckpt is kept; resume=True continues) and raises
        corosub.Interrupted. Returns a PathResult (table, limit and bifurcation points,
        points: one dict per converged point)."""
        d = self._dir(out, "path")
        points, flag = [], ctypes.c_int(0)

        def on_point(user, s):
            s = s.contents
            points.append({"step": s.step, "type": s.type.decode(), "lambda": s.lambda_,
                           "load_N": s.load, "arc": s.arc, "newton_iters": s.newton_iters,
                           "det_sign": s.det_sign, "n_unstable": s.n_unstable,
                           "tip": list(s.tip), "deflection_m": s.deflection,
                           "ovalization": s.ovalization})
            return 1 if flag.value else 0

        cb = _lib.PATH_POINT_FN(on_point)
        o = _lib.PathOptions(resume=int(resume), vtu_every=int(vtu_every),
                             load_drop=float(load_drop), eigenvalue=int(eigenvalue),
                             max_points=int(max_points), point_cb=cb)
        rc, hit = self._call("path", lambda: lib.csub_study_path(
            self._ctx, self._model, d.encode(), ctypes.byref(o), None), progress, flag)
        self._check(rc, "path", d)
        if hit:
            raise errors.Interrupted("path", d)
        return R.PathResult(d, points)

    def run(self, out=None, progress=None, resume=False, stop_time=0.0, checkpoint_wall=60.0,
            checkpoint_rows=0, stop_on_instability=False, instability_dwell=None, threads=0):
        """`corosub run`: the maneuver with IDA (full or reduced: reduction=model1/model2
        uses the cached basis). Options as csub_run_options (the CLI's --set run.NAME).
        Ctrl-C writes a checkpoint at the next output row and raises corosub.Interrupted
        (resume=True continues). The default folder is results/<model>-run (the CLI's is
        the model's outputs.directory). Returns a RunResult (history, time, tip,
        participation factors)."""
        d = self._dir(out, "run")
        flag = ctypes.c_int(0)
        o = _lib.RunOptions()
        lib.csub_run_options_default(ctypes.byref(o))
        o.resume, o.stop_time = int(resume), float(stop_time)
        o.checkpoint_wall, o.checkpoint_rows = float(checkpoint_wall), int(checkpoint_rows)
        o.stop_on_instability = int(stop_on_instability)
        if instability_dwell is not None:  # else the library's default (1 ms)
            o.instability_dwell = float(instability_dwell)
        if threads:
            o.threads = int(threads)
        o.interrupt = ctypes.pointer(flag)
        # as the CLI: OpenBLAS threads cost more than they give on the run's small blocks
        old = _lib.blas_threads(1)
        try:
            rc, hit = self._call("run", lambda: lib.csub_study_run_ex(
                self._ctx, self._model, d.encode(), ctypes.byref(o)), progress, flag)
        finally:
            if old is not None:
                _lib.blas_threads(old)
        self._check(rc, "run", d)
        if hit:
            raise errors.Interrupted("run", d)
        return R.RunResult(d)

    def stiffness(self, out=None, progress=None, study=None, method=None, n_modes=0,
                  n_points=0, rate_max=0.0, path_every=0):
        """`corosub stiffness`: linearized frequencies about rotating, path or maneuver
        states. Options default to the model's stiffness_* parameters (as the CLI);
        arguments given here replace them. Ctrl-C stops after the current sample."""
        d = self._dir(out, "stiffness")
        o = _lib.StiffnessOptions()
        self._check(lib.csub_study_stiffness_options_from_model(
            self._ctx, self._model, ctypes.byref(o)), "stiffness")
        if study is not None:
            o.kind = STIFFNESS_KIND[study]
        if method is not None:
            o.method = STIFFNESS_METHOD[method]
        for k, v in (("n_modes", n_modes), ("n_points", n_points), ("rate_max", rate_max),
                     ("path_every", path_every)):
            if v:
                setattr(o, k, v)
        samples, flag = [], ctypes.c_int(0)

        def on_sample(user, s):
            s = s.contents
            samples.append({"index": s.index, "parameter": s.parameter, "rate": s.rate,
                            "freq_hz": np.ctypeslib.as_array(s.freq_hz, (s.n,)).copy(),
                            "labels": [s.label[i].decode() for i in range(s.n)],
                            "point_type": s.point_type.decode() if s.point_type else None,
                            "deflection_m": s.deflection})
            return 1 if flag.value else 0

        cb = _lib.STIFFNESS_POINT_FN(on_sample)
        o.point_cb = cb
        rc, hit = self._call("stiffness", lambda: lib.csub_study_stiffness(
            self._ctx, self._model, d.encode(), ctypes.byref(o)), progress, flag)
        self._check(rc, "stiffness", d)
        if hit:
            raise errors.Interrupted("stiffness", d)
        return R.StiffnessResult(d, samples)

    def accuracy(self, out=None, progress=None):
        """`corosub accuracy`: the work-precision benchmark with its default options (the
        start checkpoint from the model parameter accuracy_start_checkpoint, if any)."""
        d = self._dir(out, "accuracy")
        rc, hit = self._call("accuracy", lambda: lib.csub_study_accuracy(
            self._ctx, self._model, None, d.encode(), None), progress)
        self._check(rc, "accuracy", d)
        if hit:
            raise KeyboardInterrupt
        return R.AccuracyResult(d)

    def sweep(self, out=None, progress=None, param="accel_scale", lo=1.0, hi=1.5, tol=0.0,
              criterion="tip", bound=0.0, dwell=None, workers=0, per_round=0, resume=False):
        """`corosub sweep`: the instability-threshold search over `param` (each point a
        `run` of this model file with this model's overrides plus param=value). Options as
        the CLI's --set sweep.NAME (0 = the default; dwell is the tangent criterion's
        bound). The sweep runs in a child process (its own process group, with its worker
        processes): Ctrl-C ends it there, the journal keeps every finished point, and
        corosub.Interrupted is raised (resume=True continues). Returns a SweepResult."""
        o = _lib.SweepOptions(param=param.encode(), lo=lo, hi=hi, tol=tol, bound=bound,
                              workers=workers, per_round=per_round, resume=int(resume))
        c = ctypes.c_int(0)
        if lib.csub_sweep_criterion_parse(criterion.encode(), ctypes.byref(c)):
            raise errors.InputError(errors.EINPUT, "invalid input",
                                    f"sweep criterion '{criterion}': expected tip, "
                                    "energy or tangent", "sweep")
        o.criterion = c.value
        if dwell is not None:
            if criterion != "tangent":
                raise errors.InputError(errors.EINPUT, "invalid input",
                                        "dwell applies to criterion='tangent' only", "sweep")
            o.bound = float(dwell)
        elif criterion == "tangent" and bound == 0.0:
            o.bound = 0.001  # the CLI's and the run's default dwell (CSUB_RUN_DWELL_DEFAULT)
        self._validate()
        d = self._dir(out, "sweep")
        sets = (ctypes.c_char_p * max(1, len(self.sets)))(*[s.encode() for s in self.sets])
        rc, msg = _in_child(lambda: lib.csub_study_sweep(
            self._ctx, self.file.encode(), len(self.sets), sets, ctypes.byref(o),
            d.encode(), None), self._ctx, progress, d)
        if rc:
            raise errors.error_class(rc)(rc, lib.csub_strerror(rc).decode(), msg, "sweep")
        return R.SweepResult(d)

    # ------------------------------------------------------------ low level
    def fe(self, substructure=0, load_case=None, support="joints_fixed"):
        """The full finite-element model of a substructure (csub_study_fe_build) as a
        corosub.FeModel: sparse matrices, load vector, internal force, mesh."""
        from .lowlevel import FeModel
        return FeModel(self, substructure, load_case, support)

    def reduced(self, substructure=0, stress=None, rebuild=False):
        """The reduced substructure (csub_study_reduce_as: the cached basis, built if
        missing) as a corosub.ReducedModel holding copies of its operators."""
        from .lowlevel import ReducedModel
        return ReducedModel(self, substructure, stress, rebuild)


def _ptr(a):
    return a.ctypes.data_as(_lib.c_real_p)


def _in_child(fn, ctx, progress, dir):
    """Run fn() -> status in a forked child in its own process group: log lines and the
    final status come back over a pipe (JSON lines); Ctrl-C here kills the child's
    group. Returns (status, message)."""
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:  # child
        code = 70
        try:
            os.close(r)
            os.setpgid(0, 0)
            try:  # Linux: end with the parent if it dies without a Ctrl-C (killed)
                ctypes.CDLL(None).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
            except AttributeError:
                pass
            signal.signal(signal.SIGINT, signal.SIG_DFL)
            out = os.fdopen(w, "w")

            def log(level, line, user):
                out.write(json.dumps({"log": line.decode(errors="replace")}) + "\n")
                out.flush()
            h = _lib.LOG_HANDLER(log)
            if progress is not None:
                lib.csub_context_set_log_handler(ctx, h, None)
            rc = fn()
            msg = (lib.csub_context_last_error(ctx) or b"").decode(errors="replace")
            out.write(json.dumps({"rc": rc, "message": msg if rc else ""}) + "\n")
            out.flush()
            code = 0
        finally:
            os._exit(code)
    os.close(w)
    try:
        os.setpgid(pid, pid)  # both sides, so a Ctrl-C right away finds the group
    except OSError:
        pass
    final = None
    try:
        with os.fdopen(r) as f:
            for line in f:
                ev = json.loads(line)
                if "log" in ev:
                    if progress is not None:
                        progress(ev["log"])
                else:
                    final = ev
        os.waitpid(pid, 0)
    except KeyboardInterrupt:
        try:
            os.killpg(pid, signal.SIGINT)
        except ProcessLookupError:
            pass
        os.waitpid(pid, 0)
        raise errors.Interrupted("sweep", dir)
    if final is None:
        raise errors.CorosubError(errors.EINTERNAL, "internal error",
                                  "the sweep's process ended without a status", "sweep")
    return final["rc"], final["message"]
