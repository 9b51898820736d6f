# SPDX-License-Identifier: GPL-3.0-or-later
"""No leaks across 1000 model loads: the Python side by tracemalloc, the C side by the
process's resident set (the C library keeps no allocation counters; valgrind covers
its own tests). A leak of 1 KB per load would grow either by 1 MB."""
import gc
import os
import tracemalloc
import unittest

from common import SOURCE, corosub

TUBE = os.path.join(SOURCE, "models", "tube.yaml")


def rss_kb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024


def load(i):
    m = corosub.Model(TUBE, n_circ=8, n_axial=10 + i % 3, tip_mass=55.0 + i)
    assert m.parameter("tip_mass") == 55.0 + i
    m.close()
    try:  # a refused load frees everything too
        corosub.Model(TUBE, n_circ="bad")
    except corosub.InputError:
        pass


class TestLeaks(unittest.TestCase):

    def test_1000_loads(self):
        for i in range(100):  # warm-up: allocator pools, ctypes caches
            load(i)
        gc.collect()
        tracemalloc.start()
        r0 = rss_kb()
        t0 = tracemalloc.get_traced_memory()[0]
        for i in range(1000):
            load(i)
        gc.collect()
        dt = tracemalloc.get_traced_memory()[0] - t0
        dr = rss_kb() - r0
        tracemalloc.stop()
        print(f"\nleaks: 1000 loads (+1000 refused): python heap {dt / 1024:+.1f} KB, "
              f"rss {dr:+d} KB")
        self.assertLess(dt, 64 * 1024)
        self.assertLess(dr, 1024)

    def test_fe_and_reduced_objects_freed(self):
        m = corosub.Model(TUBE, n_circ=8, n_axial=10)
        for _ in range(20):
            with m.fe() as fe:
                fe.mass()
        gc.collect()
        r0 = rss_kb()
        for _ in range(200):
            with m.fe() as fe:
                fe.linear_stiffness()
        gc.collect()
        dr = rss_kb() - r0
        print(f"leaks: 200 fe builds + matrices: rss {dr:+d} KB")
        self.assertLess(dr, 2048)


if __name__ == "__main__":
    unittest.main()
