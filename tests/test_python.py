#!/usr/bin/python3
"""The Python package (python/graindrag) against the files the binary writes: the reference sweep of the suite
(tests/sweep/small.toml). Its replica files, read by graindrag.load_replica, must give back the results table
that the C++ aggregate wrote (seed means, and the standard error across seeds), and every picture must be made.
Files of the layout before the H5MD units (tests/data/results-v0, by graindrag f4a4b8d) are read the same way.
    /usr/bin/python3 tests/test_python.py SWEEP_DIR
"""
import glob
import math
import os
import shutil
import statistics
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "python"))
sys.path.insert(0, HERE)
import h5py  # noqa: E402
import numpy as np  # noqa: E402

import graindrag  # noqa: E402
import h5md_conformance  # noqa: E402
from graindrag import digest, plot  # noqa: E402

OLD = os.path.join(HERE, "data", "results-v0")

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


def replica_files():
    return sorted(glob.glob(os.path.join(SWEEP, "results", "*.h5")))


class Units(unittest.TestCase):
    def test_every_value_has_its_unit_and_counts_are_integers(self):
        r = graindrag.load_replica(replica_files()[0])
        for name, unit in {"drag_mean": "N", "speed": "m s-1", "torque_mean": "N m", "froude": "1", "grains": "1",
                           "settle/ke_per_grain": "J", "settle/median_speed": "m s-1", "timeseries/time": "s",
                           "profiles/phi": "rad", "fields/number_density": "m-2", "fields/vx": "m s-1"}.items():
            self.assertEqual(r.units[name], unit, name)
        for name in ("grains", "steps", "particle_steps", "window_samples", "seed"):
            self.assertIsInstance(r.summary[name], int, name)
        self.assertEqual(r.summary["particle_steps"], r.summary["grains"] * r.summary["steps"])
        self.assertEqual(r.fields["count"].dtype.kind, "u")

    def test_fields_and_profiles_carry_dimension_scales(self):
        with h5py.File(replica_files()[0], "r") as f:
            for name in ("number_density", "packing_fraction", "vx", "vy", "count"):
                d = f["fields"][name]
                self.assertEqual(d.dims[0][0].name, "/fields/y", name)  # [y][x]
                self.assertEqual(d.dims[1][0].name, "/fields/x", name)
            for name in ("lift", "drag", "contacts"):
                self.assertEqual(f["profiles"][name].dims[0][0].name, "/profiles/phi", name)
            self.assertEqual(f["timeseries/drag"].dims[0][0].name, "/timeseries/time")
        with h5py.File(os.path.join(SWEEP, "results.h5"), "r") as f:
            cell = f["cells/c0000"]
            self.assertEqual(cell["fields/vx"].dims[1][0].name, "/cells/c0000/fields/x")
            self.assertEqual(cell["profiles/lift"].dims[0][0].name, "/cells/c0000/profiles/phi")

    def test_the_h5_table_holds_every_column_of_the_csv(self):
        t = graindrag.load_results(SWEEP)
        self.assertEqual(t.units["speed"], "m s-1")
        self.assertEqual(t.units["drag_sem"], "N")
        self.assertEqual(t.units["shape"], "")
        self.assertEqual(t.columns["runs"].dtype.kind, "i")
        with h5py.File(os.path.join(SWEEP, "results.h5"), "r") as f:
            table = f["table"]
            self.assertEqual([c.decode() for c in table.attrs["columns"]], list(t.columns))
            for name, column in t.columns.items():
                stored = table[name][()]
                if name == "shape":
                    self.assertEqual([v.decode() for v in stored], list(column))
                elif name == "complete":
                    self.assertEqual(stored.dtype, np.bool_)  # h5py's enumeration FALSE, TRUE
                    self.assertTrue(np.array_equal(stored, column))
                else:
                    self.assertTrue(np.array_equal(stored, column, equal_nan=True), name)
                    self.assertEqual(table[name].attrs.get("unit", b"").decode(), t.units[name], name)
            for name in ("runs", "planned", "failed"):
                self.assertEqual(table[name].dtype.kind, "u", name)


def shorter_time(f):
    del f["observables/lift/time"]
    f["observables/lift/time"] = f["observables/drag/time"][:-1]


class H5md(unittest.TestCase):
    def test_results_conform_and_the_checker_tells_what_does_not(self):
        path = replica_files()[0]
        self.assertEqual(h5md_conformance.violations(path), [])
        with h5py.File(path, "r") as f:
            self.assertNotEqual(f["h5md/author"].attrs["name"], f["h5md/creator"].attrs["name"])
            self.assertEqual(f["h5md/modules/units"].attrs["system"], b"SI")
            self.assertEqual(f["observables/drag/value"].attrs["unit"], b"N")
            self.assertTrue(np.array_equal(f["observables/drag/value"][()], f["timeseries/drag"][()]))
            steps = f["observables/drag/step"][()]
            dt = graindrag.load_replica(path).config["time.dt"]
            self.assertTrue(np.allclose(steps * dt, f["observables/drag/time"][()], rtol=1e-9))
        breakages = {
            "unit in another notation": lambda f: f["observables/drag/value"].attrs.__setitem__("unit", np.bytes_("m/s")),
            "author is the program": lambda f: f["h5md/author"].attrs.__setitem__("name", np.bytes_("graindrag")),
            "no units module": lambda f: f.__delitem__("h5md/modules/units"),
            "step decreasing": lambda f: f["observables/drag/step"].__setitem__(0, 10 ** 9),
            "time of another length": shorter_time,
        }
        with tempfile.TemporaryDirectory() as tmp:
            for what, damage in breakages.items():
                broken = os.path.join(tmp, "broken.h5")
                shutil.copy(path, broken)
                with h5py.File(broken, "r+") as f:
                    damage(f)
                self.assertNotEqual(h5md_conformance.violations(broken), [], what)

    def test_unit_strings_follow_the_grammar(self):
        for good in ("m", "m s-1", "kg m+2", "1", "60 s", "10+3 m", "um+2 s-1", "N m"):
            self.assertEqual(h5md_conformance.unit_string_problems(good), [], good)
        for bad in ("m/s", "m^2", "s m s", "m  s", "s 60", "furlong"):
            self.assertNotEqual(h5md_conformance.unit_string_problems(bad), [], bad)


class OlderFiles(unittest.TestCase):
    """tests/data/results-v0: r0000.h5 a whole result and r0001.h5 a digest, as graindrag f4a4b8d wrote them."""

    def test_replicas_and_digests_of_the_older_layout_are_read(self):
        whole, dig = (graindrag.load_replica(os.path.join(OLD, "results", f"r000{k}.h5")) for k in (0, 1))
        for r in (whole, dig):
            self.assertEqual(r.units["drag_mean"], "N")  # from the list of "name: unit" strings
            self.assertEqual(r.units["speed"], "m/s")
            self.assertTrue(math.isfinite(r.summary["drag_mean"]))
            self.assertEqual(r.units["settle/time"], "s")
        self.assertEqual(whole.units["timeseries/drag"], "N")
        self.assertEqual(whole.fields["packing_fraction"].shape, (6, 6))
        self.assertEqual(len(whole.snapshots), 1)
        self.assertIsNone(whole.snapshots[0].omega)  # frames held no spin nor intruder then
        self.assertIsNone(whole.snapshots[0].intruder_x)
        self.assertEqual(dig.fields, {})

    def test_the_older_table_is_read_without_units(self):
        t = graindrag.load_results(os.path.join(OLD, "results.csv"))
        self.assertEqual(t.units, {})
        self.assertEqual(list(t.columns["speed"]), [0.8, 1.0])
        self.assertTrue(all(t.columns["complete"]))

    def test_older_files_are_drawn_and_digested(self):
        with tempfile.TemporaryDirectory() as out:
            made = plot.plot_replica(os.path.join(OLD, "results", "r0000.h5"), out)
            self.assertEqual(len(made), 4)  # time series, profiles, fields, one snapshot
            made = plot.plot_replica(os.path.join(OLD, "results", "r0001.h5"), out)
            self.assertEqual(len(made), 1)  # a digest keeps no time series: its profiles
            d = os.path.join(out, "d.h5")
            digest.make_digest(os.path.join(OLD, "results", "r0000.h5"), d, fields=True)
            self.assertEqual(graindrag.load_replica(d).summary["drag_mean"],
                             graindrag.load_replica(os.path.join(OLD, "results", "r0000.h5")).summary["drag_mean"])

    def test_digests_of_new_results_keep_their_dimension_scales(self):
        with tempfile.TemporaryDirectory() as out:
            d = os.path.join(out, "d.h5")
            digest.make_digest(replica_files()[0], d, fields=True)
            with h5py.File(d, "r") as f:
                self.assertEqual(f["fields/vx"].dims[1][0].name, "/fields/x")
                self.assertEqual(f["profiles/lift"].dims[0][0].name, "/profiles/phi")
                blocks = f["timeseries_blocks"].attrs
                text = graindrag.files._text
                units = dict(zip(map(text, blocks["columns"]), map(text, blocks["column_units"])))
                self.assertEqual((units["time"], units["drag"], units["contacts"]), ("s", "N", "1"))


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

    def test_a_bed_is_drawn_and_other_files_are_refused(self):
        bed = sorted(glob.glob(os.path.join(SWEEP, "beds", "*.h5")))[0]
        with tempfile.TemporaryDirectory() as out:
            self.assertEqual(plot.main([bed, "--out", out]), 0)
            with open(os.path.join(out, "bed.png"), "rb") as fh:
                self.assertTrue(fh.read(8).startswith(b"\x89PNG"))
            other = os.path.join(out, "other.h5")
            with h5py.File(other, "w") as f:
                f["x"] = [1.0]
            self.assertEqual(plot.main([other, "--out", out]), 2)
            with open(other, "w") as fh:
                fh.write("not HDF5")
            self.assertEqual(plot.main([other, "--out", out]), 2)

    def test_outline_of_each_shape(self):
        for shape, (lo, hi) in {"circle": (-1, 1), "half-circle": (0, 1), "inverted-half-circle": (-1, 0)}.items():
            x, y = plot.intruder_outline(shape, 1.0)
            self.assertAlmostEqual(min(y), lo, places=3)
            self.assertAlmostEqual(max(y), hi, places=3)
            self.assertTrue(all(math.hypot(a, b) <= 1 + 1e-12 for a, b in zip(x, y)))


if __name__ == "__main__":
    unittest.main()
