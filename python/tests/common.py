# SPDX-License-Identifier: GPL-3.0-or-later
"""Shared by the package's tests: where the sources and the CLI are, a small tube
model, running the CLI, comparing two result folders."""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.environ.get("CSUB_SOURCE") or os.path.abspath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(SOURCE, "python"))
CLI = os.environ.get("CSUB_CLI") or os.path.join(SOURCE, "build", "src", "cli", "corosub")
TUBE = os.path.join(SOURCE, "models", "tube.yaml")

import corosub  # noqa: E402

# The tube on the 8 x 10 half mesh (835 unknowns), the maneuver cut to 0.6 s for the
# full model: every study in seconds.
SMALL_TUBE = """include: [{tube}]
parameters: {{n_circ: 8, n_axial: 10}}
outputs: {{vtu_interval: 0}}
"""
SHORT_RUN = "solver: {{t_end: 0.6}}\n"


def write_model(dir, name, text):
    path = os.path.join(dir, name)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text.format(tube=TUBE))
    return path


def cli(verb, model, out=None, sets=(), cwd=None, check=True):
    """Run the CLI binary; returns the CompletedProcess (text output)."""
    args = [CLI, verb, model] + (["-o", out] if out else []) + ["-q"]
    for s in sets:
        args += ["--set", s]
    p = subprocess.run(args, cwd=cwd, capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"{' '.join(args)}: exit {p.returncode}\n{p.stderr}")
    return p


def is_timing(name):
    """Wall-clock fields: different in any two runs."""
    return "wall" in name or name in ("time_s", "setup_s") or name.endswith("_wall_s")


# Round-off: the two processes run the same code on the same input, but ARPACK's and
# OpenBLAS' sums may be ordered differently (threads); the CSV tables hold 10 significant
# digits, summary.json 12. The largest difference seen is printed at the end.
RTOL = 1e-10
seen = {"max_rel": 0.0, "where": ""}


def _close(x, y, where, atol=1e-300):
    """Equal to RTOL relative to each value, or to the column's scale (a quantity that is
    zero by nature, such as an eigenvalue at a limit point, has absolute round-off)."""
    x, y = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    finite = np.isfinite(x)
    scale = float(np.max(np.abs(x[finite]))) if finite.any() else 0.0
    np.testing.assert_allclose(x, y, rtol=RTOL, atol=max(RTOL * scale, atol),
                               equal_nan=True, err_msg=where)
    ok = np.isfinite(x) & np.isfinite(y) & (x != y)
    if ok.any() and scale > atol:
        rel = float(np.max(np.abs(x[ok] - y[ok]))) / scale  # relative to the column's scale
        if rel > seen["max_rel"]:
            seen.update(max_rel=rel, where=where)


_NUM = re.compile(r"[-+]?\d+\.?\d*(?:[eE][-+]?\d+)?")


def _close_abs(x, y, where):
    """Numbers printed with 4 digits in text: equal to their last digit, or both below
    1e-6 (round-off around zero)."""
    x, y = np.asarray(x), np.asarray(y)
    tiny = (np.abs(x) < 1e-6) & (np.abs(y) < 1e-6)
    np.testing.assert_allclose(x[~tiny], y[~tiny], rtol=1e-3, err_msg=where)


def vtu_points_data(path):
    """The numbers of a VTU file's first PointData array (ascii, as corosub writes)."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    i = text.index("<PointData")
    j = text.index(">", text.index("<DataArray", i)) + 1
    return np.array(text[j:text.index("</DataArray>", j)].split(), dtype=np.float64)


class Compare(unittest.TestCase):
    """Assertions that two result folders hold the same results to round-off."""

    def assertTablesEqual(self, a, b, name, skip=()):
        self.assertEqual(list(a), list(b), f"{name}: columns")
        for col in a:
            if (is_timing(col) and name != "history") or col in skip:
                continue
            x, y = a[col], b[col]
            self.assertEqual(x.shape, y.shape, f"{name}.{col}: rows")
            if x.dtype.kind == "f":
                _close(x, y, f"{name}.{col}")
            else:  # text; numbers inside (a label "mu=1e-9") compared as numbers
                self.assertEqual([_NUM.sub("#", v) for v in x.tolist()],
                                 [_NUM.sub("#", v) for v in y.tolist()], f"{name}.{col}")
                nx = [float(n) for v in x.tolist() for n in _NUM.findall(v)]
                ny = [float(n) for v in y.tolist() for n in _NUM.findall(v)]
                _close_abs(nx, ny, f"{name}.{col}")

    def assertSummaryEqual(self, a, b, where="summary", skip=()):
        if isinstance(a, dict):
            self.assertEqual(sorted(a), sorted(b), f"{where}: keys")
            for k in a:
                if not is_timing(k) and k not in skip:
                    self.assertSummaryEqual(a[k], b[k], f"{where}.{k}", skip)
        elif isinstance(a, list):
            self.assertEqual(len(a), len(b), f"{where}: length")
            for i, (x, y) in enumerate(zip(a, b)):
                self.assertSummaryEqual(x, y, f"{where}[{i}]", skip)
        elif isinstance(a, float) and isinstance(b, (int, float)):
            _close(a, b, where, atol=1e-13)  # a scalar of round-off size (an asymmetry)
        else:
            self.assertEqual(a, b, where)

    def assertSameResults(self, cli_dir, py_result, skip=()):
        tables, summary = corosub.results.read_result_files(cli_dir)
        self.assertEqual(sorted(tables), sorted(py_result.tables), "tables")
        for name in tables:
            self.assertTablesEqual(tables[name], py_result.tables[name], name, skip)
        self.assertSummaryEqual(summary, py_result.summary, skip=skip)


class InTempDir(Compare):
    """Each test class runs in its own temporary folder (the reduced-basis cache
    results/<model>-reduce/ is relative to the working directory)."""

    @classmethod
    def setUpClass(cls):
        cls._old = os.getcwd()
        cls._tmp = tempfile.TemporaryDirectory(prefix="corosub-py-")
        cls.tmp = cls._tmp.name
        os.chdir(cls.tmp)
        cls.model = write_model(cls.tmp, "tube8.yaml", SMALL_TUBE)
        cls.short = write_model(cls.tmp, "tube8-short.yaml", SMALL_TUBE + SHORT_RUN)

    @classmethod
    def tearDownClass(cls):
        os.chdir(cls._old)
        cls._tmp.cleanup()

    def out(self, name):
        return os.path.join(self.tmp, name)


def report_round_off():
    print(f"\nround-off: largest relative difference Python/CLI = {seen['max_rel']:.3g}"
          f" ({seen['where'] or 'all equal'})")


def summary(dir):
    with open(os.path.join(dir, "summary.json"), encoding="utf-8") as f:
        return json.load(f)
