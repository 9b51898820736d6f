# SPDX-License-Identifier: GPL-3.0-or-later
"""The one reader of the files a study writes (CSV tables, summary.json), and the
result objects the studies return."""
import json
import os

import numpy as np


def read_table(path):
    """A CSV table of corosub (header row, units in the column names) as a dict
    column -> numpy array: float64 where every entry is a number (nan, inf included),
    else an array of str. Column order is kept."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().rstrip("\n").split(",")
        rows = [line.rstrip("\n").split(",") for line in f if line.strip()]
    cols = {}
    for j, name in enumerate(header):
        raw = [r[j] if j < len(r) else "" for r in rows]
        try:
            cols[name] = np.array([float(v) for v in raw], dtype=np.float64)
        except ValueError:
            cols[name] = np.array(raw, dtype=str)
    return cols


def read_summary(dir):
    path = os.path.join(dir, "summary.json")
    if not os.path.exists(path):
        return {}
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def read_result_files(dir):
    """Every CSV table of a result folder (name without .csv -> columns; a table still
    marked .csv.partial is read under its name with '.partial') and summary.json."""
    tables = {}
    for name in sorted(os.listdir(dir)):
        if name.endswith(".csv") or name.endswith(".csv.partial"):
            key = name[:-4] if name.endswith(".csv") else name[:-12] + ".partial"
            tables[key] = read_table(os.path.join(dir, name))
    return tables, read_summary(dir)


class Result:
    """Result of a study: `dir` (the folder with the files the CLI writes), `summary`
    (summary.json as a dict), `tables` (each CSV table as a dict of numpy columns).
    `result[key]` is `summary[key]`."""

    verb = "study"

    def __init__(self, dir, tables=None, summary=None):
        self.dir = dir
        if tables is None or summary is None:
            t, s = read_result_files(dir)
            tables = t if tables is None else tables
            summary = s if summary is None else summary
        self.tables, self.summary = tables, summary

    def __getitem__(self, key):
        return self.summary[key]

    def __repr__(self):
        return f"<corosub {self.verb} result in {self.dir}/: tables {sorted(self.tables)}>"


class CheckResult(dict):
    """`corosub check`: the `check: key = value` lines as a dict (numbers as int/float)."""


class ModesResult(Result):
    """frequencies_hz (ascending, all substructures, summary.json), table (modes.csv);
    for the first full substructure also shapes (n_unknowns x n_modes fe vectors,
    M-normalised), nodal_shapes (n_modes x n_nodes x 6: ux uy uz rx ry rz of the mesh
    nodes), nodes (n_nodes x 3) and elements (connectivity)."""
    verb = "modes"
    shapes = nodal_shapes = nodes = elements = None

    @property
    def frequencies_hz(self):
        return np.asarray(self.summary["frequencies_hz"], dtype=np.float64)

    @property
    def table(self):
        return self.tables["modes"]


class BuckleResult(Result):
    verb = "buckle"

    @property
    def load_factors(self):
        return np.asarray(self.summary["load_factors"], dtype=np.float64)

    @property
    def table(self):
        return self.tables["buckling"]


class PathResult(Result):
    """table (path.csv), limit_points and bifurcation_points (summary.json: list of
    dicts), max_load; points: one dict per converged point as the study reported it."""
    verb = "path"

    def __init__(self, dir, points=None):
        super().__init__(dir)
        self.points = points or []

    @property
    def table(self):
        return self.tables.get("path", self.tables.get("path.partial"))

    @property
    def limit_points(self):
        return self.summary.get("limit_points", [])

    @property
    def bifurcation_points(self):
        return self.summary.get("bifurcation_points", [])

    @property
    def critical_points(self):
        return self.limit_points + self.bifurcation_points


class RunResult(Result):
    """history (history.csv), time, tip (n x 3), participation (n x k: the eta_i
    columns of a reduced run, seed Fig. 9; None for a full model)."""
    verb = "run"

    @property
    def history(self):
        return self.tables.get("history", self.tables.get("history.partial"))

    @property
    def time(self):
        return self.history["time_s"]

    @property
    def tip(self):
        h = self.history
        return np.column_stack([h["tip_ux_m"], h["tip_uy_m"], h["tip_uz_m"]])

    @property
    def participation(self):
        h = self.history
        names = sorted((c for c in h if c.startswith("eta_")), key=lambda c: int(c[4:]))
        return np.column_stack([h[c] for c in names]) if names else None


class SweepResult(Result):
    """points (sweep.csv), verdicts (list of (value, verdict) in point order),
    critical_value, bracket (lo, hi), stop."""
    verb = "sweep"

    @property
    def points(self):
        return self.tables.get("sweep", self.tables.get("sweep.partial"))

    @property
    def verdicts(self):
        p = self.points
        return list(zip(p["value"].tolist(), p["verdict"].tolist()))

    @property
    def critical_value(self):
        v = self.summary.get("critical_value")
        return float("nan") if v is None else float(v)

    @property
    def bracket(self):
        s = self.summary
        return (s.get("bracket_lo"), s.get("bracket_hi"))


class StiffnessResult(Result):
    """table (stiffness_<kind>.csv) and samples (one dict per linearization: parameter,
    rate, freq_hz array, labels)."""
    verb = "stiffness"

    def __init__(self, dir, samples=None):
        super().__init__(dir)
        self.samples = samples or []

    @property
    def table(self):
        keys = [k for k in self.tables if k.startswith("stiffness_")]
        return self.tables[keys[0]] if keys else None


class ReduceResult(Result):
    """table (reduce.csv: the basis columns and their kinds) and files (the .csubred
    files written)."""
    verb = "reduce"

    @property
    def files(self):
        return sorted(os.path.join(self.dir, f) for f in os.listdir(self.dir)
                      if f.endswith(".csubred"))


class AccuracyResult(Result):
    """table (accuracy.csv: the work-precision rows), reference (reference.csv)."""
    verb = "accuracy"

    @property
    def table(self):
        return self.tables["accuracy"]

    @property
    def reference(self):
        return self.tables["reference"]
