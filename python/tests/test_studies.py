# SPDX-License-Identifier: GPL-3.0-or-later
"""Every study from Python gives the CLI's results to round-off: the CLI binary and
the package run the same model in the same folder, their tables and summary.json are
compared column by column (wall times excepted)."""
import os
import unittest

import numpy as np

from common import InTempDir, cli, corosub, vtu_points_data, SOURCE


class TestStudies(InTempDir):

    def test_check(self):
        p = cli("check", self.model)
        got = corosub.Model(self.model).check()
        want = {}
        for line in p.stdout.splitlines():
            k, _, v = line.partition(" = ")
            want[k.split(": ", 1)[1]] = v
        self.assertEqual(sorted(want), sorted(got))
        for k, v in want.items():
            self.assertEqual(str(got[k]).lower(), v, k)
        self.assertEqual(got["unknowns_total"], 835)

    def test_overrides_equal_sets(self):
        # keyword overrides are the CLI's --set: the same resolved model (hash)
        tube = os.path.join(SOURCE, "models", "tube.yaml")
        a = corosub.Model(tube, n_circ=8, n_axial=10)
        p = cli("check", tube, sets=["n_circ=8", "n_axial=10"])
        self.assertIn(f"check: hash = {a.check()['hash']}\n", p.stdout)
        b = corosub.Model(tube, sets=["n_circ=8"], n_axial=10.0)
        self.assertEqual(a.check()["hash"], b.check()["hash"])
        self.assertEqual(a.parameter("n_circ"), 8.0)
        self.assertEqual(a.parameter("symmetry"), "half")
        self.assertEqual(a.name, "tube")
        with self.assertRaises(KeyError):
            a.parameter("no_such_parameter")

    def test_modes(self):
        cli("modes", self.model, self.out("cli-modes"))
        r = corosub.Model(self.model).modes(out=self.out("py-modes"))
        self.assertSameResults(self.out("cli-modes"), r)
        for k in range(1, 7):  # the VTU shapes too, up to the sign of the eigenvector
            a = vtu_points_data(os.path.join(self.out("cli-modes"), f"mode_{k:02d}.vtu"))
            b = vtu_points_data(os.path.join(r.dir, f"mode_{k:02d}.vtu"))
            np.testing.assert_allclose(a, np.sign(a @ b) * b, rtol=0,
                                       atol=1e-8 * np.abs(a).max())
        f = r.frequencies_hz
        self.assertEqual(len(f), 20)
        self.assertAlmostEqual(f[0], 1.51748080476, places=9)
        # the shapes: M-orthonormal eigenvectors of (A_lin, M) at those frequencies
        with corosub.Model(self.model).fe() as fe:
            K, M = fe.linear_stiffness(), fe.mass()
        X = r.shapes
        np.testing.assert_allclose(X.T @ (M @ X), np.eye(20), atol=1e-8)
        w2 = (2 * np.pi * f) ** 2
        res = K @ X - (M @ X) * w2
        self.assertLess(np.abs(res).max() / np.abs(K @ X).max(), 1e-8)
        self.assertEqual(r.nodal_shapes.shape, (20, r.nodes.shape[0], 6))

    def test_buckle(self):
        cli("buckle", self.model, self.out("cli-buckle"))
        r = corosub.Model(self.model).buckle(out=self.out("py-buckle"))
        self.assertSameResults(self.out("cli-buckle"), r)
        self.assertGreater(len(r.load_factors), 0)

    def test_path(self):
        cli("path", self.model, self.out("cli-path"))
        lines = []
        r = corosub.Model(self.model).path(out=self.out("py-path"), progress=lines.append)
        self.assertSameResults(self.out("cli-path"), r)
        # the limit point on this mesh (README: 799 N at 0.156 m)
        lim = r.limit_points[0]
        self.assertEqual(lim["type"], "max")
        self.assertAlmostEqual(lim["load_N"], 798.947948418, places=6)
        # progress: the library's log lines came to the callback, the points to points
        self.assertTrue(any(s.startswith("path: point") for s in lines), lines[:5])
        self.assertEqual(len(r.points), len(r.table["step"]))
        np.testing.assert_allclose([p["load_N"] for p in r.points], r.table["load_N"],
                                   rtol=1e-9)

    def test_run_full(self):
        cli("run", self.short, self.out("cli-run"))
        r = corosub.Model(self.short).run(out=self.out("py-run"))
        self.assertSameResults(self.out("cli-run"), r)
        self.assertEqual(r.time[-1], 0.6)
        self.assertIsNone(r.participation)

    def test_reduce_run_sweep_model2(self):
        sets = ["reduction=model2"]
        # each builds its basis (the cache results/tube-reduce/ is per working folder)
        os.makedirs(self.out("cli-cwd"))
        cli("reduce", self.model, self.out("cli-reduce"), sets, cwd=self.out("cli-cwd"))
        m = corosub.Model(self.model, sets=sets)
        red = m.reduce(out=self.out("py-reduce"))
        self.assertSameResults(self.out("cli-reduce"), red, skip=("file",))  # its folder
        self.assertEqual(len(red.files), 1)
        self.assertFalse(red["substructures"][0]["cached"])
        cli("run", self.model, self.out("cli-run2"), sets)
        r = m.run(out=self.out("py-run2"))
        self.assertSameResults(self.out("cli-run2"), r)
        eta = r.participation
        self.assertEqual(eta.shape[0], len(r.time))
        self.assertGreater(eta.shape[1], 0)
        # the threshold search with the tangent criterion (README), coarse tolerance
        sw = sets + ["sweep.criterion=tangent", "sweep.tol=0.05"]
        cli("sweep", self.model, self.out("cli-sweep"), sw)
        s = m.sweep(out=self.out("py-sweep"), criterion="tangent", tol=0.05)
        self.assertSameResults(self.out("cli-sweep"), s)
        lo, hi = s.bracket
        self.assertTrue(lo < s.critical_value <= hi)
        self.assertEqual([v for v, _ in s.verdicts], s.points["value"].tolist())

    def test_stiffness(self):
        model = os.path.join(SOURCE, "models", "rotating-cantilever.yaml")
        cli("stiffness", model, self.out("cli-stiffness"))
        r = corosub.Model(model).stiffness(out=self.out("py-stiffness"))
        self.assertSameResults(self.out("cli-stiffness"), r)
        self.assertEqual(len(r.samples), len(r.table[list(r.table)[0]]))
        np.testing.assert_allclose(r.samples[0]["freq_hz"][0], r.table["f01_hz"][0],
                                   rtol=1e-9)

    def test_accuracy(self):
        # the work-precision benchmark on the short spin-up beam (1.5 s of CPU)
        model = os.path.join(SOURCE, "tests", "sweep", "spinup-short.yaml")
        cli("accuracy", model, self.out("cli-accuracy"))
        r = corosub.Model(model).accuracy(out=self.out("py-accuracy"))
        self.assertSameResults(self.out("cli-accuracy"), r)
        self.assertEqual(sorted(set(r.table["method"].tolist())), ["genalpha", "ida"])
        self.assertGreater(len(r.reference["time_s"]), 10)


def tearDownModule():
    from common import report_round_off
    report_round_off()


if __name__ == "__main__":
    unittest.main()
