# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad model files raise corosub.InputError carrying the C library's message, the very
text the CLI prints (`corosub: error: file:line:col: field: ...`, exit code 2), with the
location parsed into .file/.line/.col. tests/io/bad/ holds the refused inputs."""
import glob
import os
import re
import unittest

from common import SOURCE, cli, corosub

BAD = sorted(glob.glob(os.path.join(SOURCE, "tests", "io", "bad", "*.yaml")))


class TestBadModels(unittest.TestCase):

    def test_every_bad_model(self):
        self.assertGreater(len(BAD), 40)
        for path in BAD:
            rel = os.path.relpath(path, SOURCE)
            with self.subTest(model=rel):
                p = cli("check", rel, cwd=SOURCE, check=False)
                self.assertEqual(p.returncode, 2, p.stderr)
                line = [s for s in p.stderr.splitlines() if s.startswith("corosub: error: ")]
                self.assertEqual(len(line), 1, p.stderr)
                cwd = os.getcwd()
                os.chdir(SOURCE)  # the same relative path as the CLI's
                try:
                    with self.assertRaises(corosub.InputError) as cm:
                        corosub.Model(rel).check()
                finally:
                    os.chdir(cwd)
                e = cm.exception
                self.assertEqual(e.status, corosub.errors.EINPUT)
                self.assertEqual("corosub: error: " + e.message, line[0])
                m = re.match(r"corosub: error: ([^:]+):(\d+):(\d+): ", line[0])
                self.assertIsNotNone(m, line[0])
                self.assertEqual((e.file, e.line, e.col), (m[1], int(m[2]), int(m[3])))
                self.assertTrue(e.file.endswith(".yaml") or e.file.endswith(".csv"), e.file)

    def test_bad_override(self):
        tube = os.path.join(SOURCE, "models", "tube.yaml")
        with self.assertRaises(corosub.InputError) as cm:
            corosub.Model(tube, n_circ="eight")  # refused where the number is needed
        self.assertIn("parameter 'n_circ' is a string (expected a number)", str(cm.exception))
        self.assertTrue(cm.exception.file.endswith("tube.yaml"))
        with self.assertRaises(corosub.InputError) as cm:
            corosub.Model(tube, no_such_parameter=1)
        self.assertIn("no_such_parameter", str(cm.exception))

    def test_missing_file(self):
        with self.assertRaises(corosub.CorosubError) as cm:
            corosub.Model("no/such/model.yaml")
        self.assertIn("no/such/model.yaml", str(cm.exception))

    def test_bad_sweep_option(self):
        m = corosub.Model(os.path.join(SOURCE, "models", "tube.yaml"), n_circ=8, n_axial=10)
        with self.assertRaises(corosub.InputError):
            m.sweep(out="never-written", criterion="no_such_criterion")
        self.assertFalse(os.path.exists("never-written"))  # refused before any file


if __name__ == "__main__":
    unittest.main()
