# SPDX-License-Identifier: GPL-3.0-or-later
"""Ctrl-C (SIGINT to this process) during a study raises corosub.Interrupted and keeps
the checkpoint: the run stops at its next output row with checkpoint.bin, resume=True
finishes it, and the finished history equals the uninterrupted CLI run's (rows before
the checkpoint to round-off; after it, IDA restarted from the checkpoint state, to the
integration tolerance). The path stops after its current point and resumes from
path.ckpt to the CLI's path; the sweep (a child process group) ends, its journal keeps
the finished points, and the resumed sweep gives the CLI's points and verdicts."""
import os
import signal
import unittest

import numpy as np

from common import InTempDir, cli, corosub


def interrupt_at(prefix):
    """A progress callback that sends SIGINT to this process at the first line with
    `prefix` (as a Ctrl-C in the terminal would)."""
    state = {"sent": False, "lines": []}

    def progress(line):
        state["lines"].append(line)
        if not state["sent"] and line.startswith(prefix):
            state["sent"] = True
            os.kill(os.getpid(), signal.SIGINT)
    return progress, state


class TestInterrupt(InTempDir):

    def test_run_interrupt_and_resume(self):
        cli("run", self.short, self.out("cli-run"))
        want = corosub.read_table(os.path.join(self.out("cli-run"), "history.csv"))
        m = corosub.Model(self.short)
        progress, state = interrupt_at("run: t = ")
        with self.assertRaises(corosub.Interrupted) as cm:
            m.run(out=self.out("py-run"), progress=progress)
        self.assertTrue(state["sent"])
        self.assertEqual(cm.exception.dir, self.out("py-run"))
        self.assertTrue(os.path.exists(os.path.join(self.out("py-run"), "checkpoint.bin")))
        part = corosub.read_table(os.path.join(self.out("py-run"), "history.csv.partial"))
        t_stop = part["time_s"][-1]
        self.assertLess(t_stop, 0.6)
        r = m.run(out=self.out("py-run"), resume=True)
        self.assertTrue(r["resumed"])
        got = r.history
        np.testing.assert_array_equal(got["time_s"], want["time_s"])
        before = want["time_s"] <= t_stop
        peak = np.abs(want["tip_uy_m"]).max()
        np.testing.assert_allclose(got["tip_uy_m"][before], want["tip_uy_m"][before],
                                   rtol=0, atol=1e-10 * peak)
        err = np.abs(got["tip_uy_m"] - want["tip_uy_m"]).max() / peak
        print(f"\ninterrupt: run stopped at t = {t_stop:.4g} s, resumed; tip history "
              f"differs by {err:.2e} of its peak from the uninterrupted run")
        self.assertLess(err, 1e-4)  # rtol 1e-6 of the maneuver; a lost state differs O(1)

    def test_path_interrupt_and_resume(self):
        cli("path", self.model, self.out("cli-path"))
        want = corosub.read_table(os.path.join(self.out("cli-path"), "path.csv"))
        m = corosub.Model(self.model)
        progress, state = interrupt_at("path: point = 5")
        with self.assertRaises(corosub.Interrupted):
            m.path(out=self.out("py-path"), progress=progress)
        self.assertTrue(state["sent"])
        self.assertTrue(os.path.exists(os.path.join(self.out("py-path"), "path.ckpt")))
        r = m.path(out=self.out("py-path"), resume=True)
        np.testing.assert_allclose(r.table["load_N"], want["load_N"], rtol=1e-9)
        np.testing.assert_allclose(r.table["deflection_m"], want["deflection_m"], rtol=1e-9,
                                   atol=1e-12)

    def test_sweep_interrupt_and_resume(self):
        m = corosub.Model(self.model, reduction="model2")
        opts = dict(criterion="tangent", tol=0.05)
        progress, state = interrupt_at("sweep: point = 2,")
        with self.assertRaises(corosub.Interrupted):
            m.sweep(out=self.out("py-sweep"), progress=progress, **opts)
        self.assertTrue(state["sent"])
        with open(os.path.join(self.out("py-sweep"), "sweep.journal")) as f:
            journal = f.read()
        self.assertIn("\n", journal)
        s = m.sweep(out=self.out("py-sweep"), resume=True, **opts)
        cli("sweep", self.model, self.out("cli-sweep"),
            ["reduction=model2", "sweep.criterion=tangent", "sweep.tol=0.05"])
        want = corosub.read_table(os.path.join(self.out("cli-sweep"), "sweep.csv"))
        self.assertEqual(s.points["value"].tolist(), want["value"].tolist())
        self.assertEqual(s.points["verdict"].tolist(), want["verdict"].tolist())
        np.testing.assert_allclose(s.critical_value, corosub.read_summary(
            self.out("cli-sweep"))["critical_value"], rtol=1e-10)


if __name__ == "__main__":
    unittest.main()
