#!/usr/bin/python3
"""The Python package (python/graindrag) against the files the binary writes: the reference sweep of the suite
(tests/sweep/small.toml). Its replica files, read by graindrag.load_replica, must give back the results table
that the C++ aggregate wrote (seed means, and the standard error across seeds), and every picture must be made.
    /usr/bin/python3 tests/test_python.py SWEEP_DIR
"""
import glob
import math
import os
import statistics
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
import graindrag  # noqa: E402
from graindrag import plot  # noqa: E402

SWEEP = sys.argv.pop(1) if len(sys.argv) > 1 else "sweep-reference"


class Readers(unittest.TestCase):
    def test_replicas_give_back_the_results_table(self):
        table = graindrag.load_results(SWEEP)
        reps = [graindrag.load_replica(p) for p in sorted(glob.glob(os.path.join(SWEEP, "results", "*.h5")))]
        self.assertGreaterEqual(len(reps), 4)
        for i in range(len(table.columns["shape"])):
            mine = [r for r in reps if r.shape == table.columns["shape"][i]
                    and math.isclose(r.summary["speed"], table.columns["speed"][i])
                    and math.isclose(r.config["intruder.depth"], table.columns["depth"][i])]
            self.assertEqual(len(mine), table.columns["runs"][i])
            drags = [r.summary["drag_mean"] for r in mine]
            self.assertAlmostEqual(statistics.fmean(drags), table.columns["drag_mean"][i], places=12)
            self.assertAlmostEqual(statistics.stdev(drags) / math.sqrt(len(drags)), table.columns["drag_sem"][i],
                                   places=12)
            # The row's seed-averaged profile is the element-wise mean of its replicas' profiles.
            for key in ("lift", "contacts"):
                want = [statistics.fmean(p) for p in zip(*(r.profiles[key] for r in mine))]
                got = table.cell(i)["profiles"][key]
                self.assertEqual(len(got), len(want))
                for a, b in zip(got, want):
                    self.assertAlmostEqual(a, b, places=12)

    def test_replica_arrays_are_consistent(self):
        r = graindrag.load_replica(sorted(glob.glob(os.path.join(SWEEP, "results", "*.h5")))[0])
        n = len(r.timeseries["time"])
        for k, v in r.timeseries.items():
            self.assertEqual(len(v), n, k)
        self.assertEqual(r.units["timeseries/drag"], "N")
        # The profiles' bins sum to the mean contact number of the window (docs/model.md).
        self.assertAlmostEqual(r.profiles["contacts"].sum(), r.summary["contacts_mean"], delta=0.05 * r.summary["contacts_mean"])
        f = r.fields
        self.assertEqual(f["packing_fraction"].shape, (len(f["y"]), len(f["x"])))  # [y][x]
        # By grain centre, a 5 mm cell can hold more than its area in grains; the mean over the bed cannot.
        seen = f["count"] > 0
        self.assertTrue(0.3 < f["packing_fraction"][seen].mean() < 0.9069)
        x0, y0 = r.intruder_at(0.0)
        self.assertAlmostEqual(x0, r.config["intruder.start_x"])
        self.assertAlmostEqual(y0, r.summary["intruder_height"])


class Pictures(unittest.TestCase):
    def test_every_picture_is_made(self):
        with tempfile.TemporaryDirectory() as out:
            made = plot.plot_sweep(SWEEP, out)
            rep = sorted(glob.glob(os.path.join(SWEEP, "results", "*.h5")))[0]
            made += plot.plot_replica(rep, out, "svg")
            self.assertGreaterEqual(len(made), 4 + 3)
            for m in made:
                with open(m, "rb") as fh:
                    head = fh.read(8)
                self.assertTrue(head.startswith(b"\x89PNG") or b"<?xml" in head or head.startswith(b"<svg"), m)

    def test_outline_of_each_shape(self):
        for shape, (lo, hi) in {"circle": (-1, 1), "half-circle": (0, 1), "inverted-half-circle": (-1, 0)}.items():
            x, y = plot.intruder_outline(shape, 1.0)
            self.assertAlmostEqual(min(y), lo, places=3)
            self.assertAlmostEqual(max(y), hi, places=3)
            self.assertTrue(all(math.hypot(a, b) <= 1 + 1e-12 for a, b in zip(x, y)))


if __name__ == "__main__":
    unittest.main()
