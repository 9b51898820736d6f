# SPDX-License-Identifier: GPL-3.0-or-later
"""The ctypes mirrors of the public structs (corosub/_lib.py) have the C layout: sizes
and field offsets printed by tests/python/layout.c from the installed headers."""
import ctypes
import json
import os
import subprocess
import unittest

from common import corosub  # noqa: F401  (sets sys.path)
from corosub import _lib


class TestLayout(unittest.TestCase):

    def test_mirrors(self):
        exe = os.environ.get("CSUB_LAYOUT")
        self.assertTrue(exe and os.path.exists(exe), "CSUB_LAYOUT: the csub_py_layout program")
        c = json.loads(subprocess.run([exe], capture_output=True, text=True, check=True).stdout)
        self.assertEqual(sorted(c), sorted(_lib.MIRRORS))
        for name, cls in _lib.MIRRORS.items():
            with self.subTest(struct=name):
                want = c[name]
                self.assertEqual(ctypes.sizeof(cls), want.pop("size"), "size")
                fields = {f[0].rstrip("_"): getattr(cls, f[0]).offset for f in cls._fields_}
                self.assertEqual(fields, want)


if __name__ == "__main__":
    unittest.main()
