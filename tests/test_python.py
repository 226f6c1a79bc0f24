#!/usr/bin/python3
"""The Python package (python/graindrag) against the files the binary writes: the reference sweep of the suite
(tests/sweep/small.toml). Its replica files, read by graindrag.load_replica, must give back the results table
that the C++ aggregate wrote (seed means, and the standard error across seeds), and every picture must be made.
Files of the layout before the H5MD units (tests/data/results-v0, by graindrag f4a4b8d) are read the same way.
A result with snapshots and a checkpoint come from the binary (default build/graindrag), dragging from the sweep's bed.
    /usr/bin/python3 tests/test_python.py SWEEP_DIR [GRAINDRAG]
"""
import contextlib
import csv
import glob
import io
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
import unittest
from unittest import mock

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
GRAINDRAG = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(HERE, "..", "build", "graindrag")
SMALL = os.path.join(HERE, "data", "replica", "small.toml")  # the sweep's base: its beds fit runs of it


def bed_file():
    return sorted(glob.glob(os.path.join(SWEEP, "beds", "*.h5")))[0]


def drag(out, *settings, checkpoint=None):
    """The command of a drag of the small scene from the sweep's first bed, with --set for each of `settings`."""
    return [GRAINDRAG, "run", SMALL, "--bed", bed_file(), "--out", out, *(a for v in settings for a in ("--set", v)),
            *(["--checkpoint", checkpoint] if checkpoint else [])]


class Made:
    """Files the sweep has none of, made once in a scratch directory: `result`, a drag with two snapshot frames
    (a third of a second), and `checkpoint`, of a slow drag with sleeping grains and frames, killed once its first
    checkpoint is there (a run that ends removes it)."""
    tmp = result = checkpoint = None

    @classmethod
    def files(cls):
        if cls.tmp is None:
            cls.tmp = tempfile.TemporaryDirectory()
            cls.result = os.path.join(cls.tmp.name, "r.h5")
            subprocess.run(drag(cls.result, "snapshots.times=[0.0, 0.04]"), check=True, capture_output=True)
            cls.checkpoint = os.path.join(cls.tmp.name, "c.h5")
            # 0.05 m/s: the first checkpoint (checkpoint.interval = 0.03 s, past 1 mm of travel: drag.skip_start) in
            # a fiftieth of the run.
            slow = drag(os.path.join(cls.tmp.name, "unfinished.h5"), "drag.speed=0.05", "drag.skip_start=0.001",
                        "sleep.enabled=true", "snapshots.times=[0.0]", "snapshots.interval=0.01",
                        checkpoint=cls.checkpoint)
            with subprocess.Popen(slow, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) as run:
                while not os.path.exists(cls.checkpoint) and run.poll() is None:
                    time.sleep(0.002)
                run.kill()
            assert os.path.exists(cls.checkpoint), "the slow drag ended or failed before its first checkpoint"
        return cls


VARIED = """base = "{base}"

[axes]
"drag.speed" = [0.5, 1.0]
"drag.precision" = ["double", "float"]
"sleep.enabled" = [false, true]
"snapshots.times" = [[], [0.0, 0.04]]
"""


def varied_sweep():
    """A sweep whose table has a text, a boolean and an array column (16 replicas from the reference sweep's seed-3
    bed, ~4 s), made once."""
    if getattr(varied_sweep, "dir", None) is None:
        varied_sweep.tmp = tempfile.TemporaryDirectory()
        varied_sweep.dir = os.path.join(varied_sweep.tmp.name, "sweep")
        os.makedirs(varied_sweep.dir)
        shutil.copytree(os.path.join(SWEEP, "beds"), os.path.join(varied_sweep.dir, "beds"))
        plan = os.path.join(varied_sweep.tmp.name, "varied.toml")
        with open(plan, "w") as f:
            f.write(VARIED.format(base=SMALL))
        subprocess.run([GRAINDRAG, "sweep", plan, "--dir", varied_sweep.dir], check=True, capture_output=True)
    return varied_sweep.dir


class Readers(unittest.TestCase):
    def test_a_table_of_text_boolean_and_array_keys_is_read_row_by_row(self):
        sweep = varied_sweep()
        t = graindrag.load_results(sweep)
        self.assertEqual(len(t.columns["shape"]), 16)
        self.assertEqual(t.columns["sleep.enabled"].dtype, np.bool_)
        self.assertEqual(sorted(set(t.columns["drag.precision"])), ["double", "float"])
        self.assertEqual(sorted(set(t.columns["snapshots.times"])), ["[0.0, 0.04]", "[]"])
        self.assertEqual(t.units["snapshots.times"], "s")
        # Each row against its one replica (one seed), found by the replica's own configuration.
        reps = [graindrag.load_replica(p) for p in glob.glob(os.path.join(sweep, "results", "*.h5"))]
        self.assertEqual(len(reps), 16)
        for i in range(16):
            mine = [r for r in reps if math.isclose(r.summary["speed"], t.columns["speed"][i])
                    and r.config["drag.precision"] == t.columns["drag.precision"][i]
                    and bool(r.config["sleep.enabled"]) == t.columns["sleep.enabled"][i]
                    and (len(r.config["snapshots.times"]) == 0) == (t.columns["snapshots.times"][i] == "[]")]
            self.assertEqual(len(mine), 1, i)
            self.assertEqual(mine[0].summary["drag_mean"], t.columns["drag_mean"][i])
        self.assertEqual(len(t.rows(**{"drag.precision": "float", "sleep.enabled": True})), 4)
        # The table named by its .h5 is the same table.
        by_h5 = graindrag.load_results(os.path.join(sweep, "results.h5"))
        self.assertEqual(list(by_h5.columns), list(t.columns))
        self.assertEqual(len(by_h5.row_cells), 16)
        # The fit reads the quoted array cells as one column each.
        fit = subprocess.run([GRAINDRAG, "fit", os.path.join(sweep, "results.csv"), "--x", "speed", "--y",
                              "drag_mean", "--degree", "1", "--where", "snapshots.times=[0.0, 0.04]"],
                             capture_output=True, text=True)
        self.assertEqual(fit.returncode, 0, fit.stderr)
        self.assertIn('"points": 8', fit.stdout)
        # A series per value of the swept keys: 8 of 2 points each.
        with tempfile.TemporaryDirectory() as out, figures_drawn() as figs, contextlib.redirect_stderr(io.StringIO()):
            self.assertEqual(len(plot.plot_sweep(sweep, out)), 2)
        self.assertEqual([len(c.lines[0].get_xdata()) for c in figs["drag_vs_speed"].axes[0].containers], [2] * 8)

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

    def test_snapshots_hold_every_per_grain_array_of_the_frames(self):
        r = graindrag.load_replica(Made.files().result)
        self.assertEqual(len(r.snapshots), 2)
        with h5py.File(r.path, "r") as f:
            p = f["particles/all"]
            names = {c: name for name, c in h5py.check_enum_dtype(p["species"].dtype).items()}
            for k, s in enumerate(r.snapshots):
                mine = {"position": np.column_stack([s.x, s.y]), "velocity": np.column_stack([s.vx, s.vy])}
                for name, node in p.items():  # what the file holds per grain, time-dependent (value) or not
                    if name == "box":
                        continue
                    d = node["value"] if isinstance(node, h5py.Group) else node
                    stored = d[k] if isinstance(node, h5py.Group) else d[()]
                    if name == "species":
                        stored = np.array([names[c] for c in stored])
                    self.assertTrue(np.array_equal(mine[name] if name in mine else getattr(s, name), stored), name)
                    self.assertEqual(r.units[f"particles/{name}"], d.attrs.get("unit", b"").decode(), name)
        s = r.snapshots[1]
        self.assertTrue(np.array_equal(s.id, np.arange(len(s.x))))
        large = s.species == "large"
        self.assertTrue(np.allclose(s.radius, np.where(large, r.config["bed.d_large"], r.config["bed.d_small"]) / 2))
        self.assertTrue(np.allclose(s.mass, np.where(large, r.config["bed.m_large"], r.config["bed.m_small"])))
        self.assertEqual((r.units["particles/mass"], r.units["particles/omega"]), ("kg", "rad s-1"))

    def test_a_checkpoint_says_where_it_stands_with_units(self):
        path = Made.files().checkpoint
        c = graindrag.checkpoint_summary(path)
        with h5py.File(path, "r") as f:
            a = f["checkpoint"].attrs
            self.assertEqual((c.time, c.steps, c.wall_seconds), (a["time"], a["steps"], a["wall_seconds"]))
            self.assertEqual(c.grains, len(f["checkpoint/grains/x"]))
            self.assertEqual(c.awake, np.count_nonzero(f["checkpoint/sleep/mobile"][()]))
        self.assertEqual(c.phase, "drag")
        self.assertIsInstance(c.steps, int)
        self.assertAlmostEqual(c.time, 0.03, delta=1e-4)  # small.toml's checkpoint.interval, to a step
        self.assertTrue(0 < c.awake <= c.grains)
        self.assertEqual(c.units, {"time": "s", "steps": "1", "wall_seconds": "s", "grains": "1", "awake": "1"})
        with tempfile.TemporaryDirectory() as tmp:
            awake = os.path.join(tmp, "awake.h5")  # a checkpoint of a drag without sleeping grains, or of settling
            shutil.copy(path, awake)
            with h5py.File(awake, "r+") as f:
                del f["checkpoint/sleep"]
            self.assertIsNone(graindrag.checkpoint_summary(awake).awake)

    def test_every_numeric_attribute_of_every_file_kind_has_its_unit(self):
        """A unit per value: each group's `unit` compound names every numeric attribute it holds (H5MD's own
        /h5md metadata and the dimension scales' bookkeeping aside)."""
        for path in (Made.files().checkpoint, bed_file(), replica_files()[0], os.path.join(SWEEP, "results.h5")):
            with h5py.File(path, "r") as f:
                def check(name, node):
                    if not isinstance(node, h5py.Group) or name.startswith("h5md"):
                        return
                    numeric = [k for k, v in node.attrs.items() if k != "unit" and
                               np.asarray(v).dtype.kind in "iuf" and np.asarray(v).ndim == 0]
                    if numeric:
                        self.assertIn("unit", node.attrs, f"{path}:/{name}")
                        self.assertEqual(sorted(set(numeric) - set(node.attrs["unit"].dtype.names)), [],
                                         f"{path}:/{name}")
                f.visititems(check)

    def test_a_bed_has_its_grains_and_intruder_with_units(self):
        b = graindrag.load_bed(bed_file())
        self.assertEqual(len(b.grains["x"]), b.config["bed.grains"])
        self.assertEqual(b.grains["id"].dtype.kind, "u")
        self.assertEqual(sorted(b.grains["id"]), list(range(b.config["bed.grains"])))
        self.assertEqual((b.units["grains/x"], b.units["grains/inertia"], b.units["intruder/vx"]),
                         ("m", "kg m+2", "m s-1"))
        self.assertAlmostEqual(b.intruder["radius"], b.config["intruder.diameter"] / 2)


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


@contextlib.contextmanager
def figures_drawn():
    """The figures the picture functions save, by picture name, kept to look at what they show."""
    kept, save = {}, plot._save

    def keep(fig, out, name, fmt):
        kept[name] = fig
        return save(fig, out, name, fmt)
    with mock.patch.object(plot, "_save", keep):
        yield kept


def points(fig):
    """Every point of a sweep's picture: (panel title, x, y, half-length of its error bar), sorted."""
    out = []
    for ax in fig.axes:
        for bars in ax.containers:
            line, _, (bar,) = bars.lines
            for (x, y), (low, high) in zip(line.get_xydata(), bar.get_segments()):
                out.append((ax.get_title(), x, y, (high[1] - low[1]) / 2))
    return sorted(out)


def table_points(directory, q, against):
    """What points() must find in the picture of q against `against` from the table in `directory`."""
    c = graindrag.load_results(directory).columns
    return sorted((plot.SHAPE_LABEL[c["shape"][i]], c[against][i] * 100, c[f"{q}_mean"][i], c[f"{q}_sem"][i])
                  for i in np.flatnonzero(c["runs"] > 0))


def edited_table(directory, edit):
    """The sweep's results.csv written into `directory` with its rows (dicts of text) passed through edit."""
    with open(os.path.join(SWEEP, "results.csv"), newline="") as fh:
        units, *lines = fh.read().splitlines()
    rows = edit(list(csv.DictReader(lines)))
    with open(os.path.join(directory, "results.csv"), "w", newline="") as fh:
        fh.write(units + "\n")
        table = csv.DictWriter(fh, fieldnames=list(rows[0]), lineterminator="\n")
        table.writeheader()
        table.writerows(rows)
    return directory


class Pictures(unittest.TestCase):
    def assertPoints(self, got, want):
        self.assertEqual(len(got), len(want))
        for g, w in zip(got, want):
            self.assertEqual(g[0], w[0])
            self.assertTrue(np.allclose(g[1:], w[1:], rtol=1e-12, atol=0), (g, w))

    def test_a_sweep_of_one_depth_draws_every_row_against_V_and_says_it_draws_none_against_D(self):
        with tempfile.TemporaryDirectory() as out, figures_drawn() as figs, \
                contextlib.redirect_stderr(io.StringIO()) as said:
            made = plot.plot_sweep(SWEEP, out)
            self.assertEqual(sorted(os.listdir(out)), ["drag_vs_speed.png", "lift_vs_speed.png"])
        self.assertEqual(sorted(made), sorted(os.path.join(out, f) for f in ("drag_vs_speed.png", "lift_vs_speed.png")))
        for q in ("drag", "lift"):
            self.assertPoints(points(figs[f"{q}_vs_speed"]), table_points(SWEEP, q, "speed"))
        self.assertEqual(said.getvalue(), "graindrag plot: drag_vs_depth and lift_vs_depth not drawn: every row has "
                                          "D = 3.50 cm\n")

    def test_a_series_of_one_point_is_drawn(self):
        # The last row again 1 cm deeper: one speed has two depths, the other one; one depth has two speeds, the
        # other one.
        with tempfile.TemporaryDirectory() as sweep, tempfile.TemporaryDirectory() as out, figures_drawn() as figs:
            edited_table(sweep, lambda rows: rows + [{**rows[-1], "depth": "0.045", "drag_mean": "0.5"}])
            self.assertEqual(len(plot.plot_sweep(sweep, out)), 4)
            for against in ("speed", "depth"):
                for q in ("drag", "lift"):
                    self.assertPoints(points(figs[f"{q}_vs_{against}"]), table_points(sweep, q, against))
            self.assertEqual(len(figs["drag_vs_depth"].axes[0].containers), 2)  # a series per speed

    def test_a_replica_is_drawn_with_its_data(self):
        with tempfile.TemporaryDirectory() as out, figures_drawn() as figs:
            made = plot.plot_replica(Made.files().result, out, "svg")
            self.assertEqual(sorted(figs), ["fields", "profiles", "snapshot-0", "snapshot-1", "timeseries"])
            for m in made:
                with open(m, "rb") as fh:
                    self.assertTrue(fh.read(100).startswith(b"<?xml"), m)
        r = graindrag.load_replica(Made.files().result)
        series = figs["timeseries"].axes
        for ax, key in zip(series, ("drag", "lift")):
            self.assertTrue(np.array_equal(ax.lines[0].get_ydata(), r.timeseries[key]), key)
        self.assertTrue(np.allclose(series[0].lines[0].get_xdata(),
                                    (r.timeseries["x"] - r.config["intruder.start_x"]) * 100))
        for ax, key in zip(figs["profiles"].axes, ("lift", "drag", "contacts")):
            self.assertTrue(np.array_equal(ax.lines[0].get_ydata(), r.profiles[key]), key)
            self.assertTrue(np.array_equal(ax.lines[0].get_xdata(), r.profiles["phi"]), key)
        packing = figs["fields"].axes[0].collections[0].get_array()
        self.assertTrue(np.array_equal(np.ravel(packing), np.ravel(r.fields["packing_fraction"])))
        for k, s in enumerate(r.snapshots):
            grains = figs[f"snapshot-{k}"].axes[0].collections[0]
            self.assertTrue(np.array_equal(grains.get_offsets(), np.column_stack([s.x, s.y])))
            self.assertTrue(np.array_equal(grains.get_facecolor(), np.where((s.species == "large")[:, None],
                                                                            [plot.LARGE], [plot.SMALL])))

    def test_a_bed_is_drawn_with_its_grains(self):
        bed = bed_file()
        with tempfile.TemporaryDirectory() as out, figures_drawn() as figs, \
                contextlib.redirect_stdout(io.StringIO()) as printed:
            self.assertEqual(plot.main([bed, "--out", out]), 0)
            self.assertEqual(printed.getvalue(), os.path.join(out, "bed.png") + "\n")
            with open(os.path.join(out, "bed.png"), "rb") as fh:
                self.assertTrue(fh.read(8).startswith(b"\x89PNG"))
        g = graindrag.load_bed(bed).grains
        self.assertTrue(np.array_equal(figs["bed"].axes[0].collections[0].get_offsets(),
                                       np.column_stack([g["x"], g["y"]])))

    def test_bad_input_is_one_line_naming_it_and_status_2_with_nothing_written(self):
        with tempfile.TemporaryDirectory() as tmp:
            def at(name):
                return os.path.join(tmp, name)
            for name in ("unaggregated", "plain", "unfinished", "pictures"):
                os.mkdir(at(name))
            shutil.copy(os.path.join(SWEEP, "manifest.tsv"), at("unaggregated"))
            edited_table(at("unfinished"), lambda rows: [{**r, "runs": "0"} for r in rows])
            with open(at("text.h5"), "w") as fh:
                fh.write("not HDF5")
            with h5py.File(at("other.h5"), "w") as f:
                f["x"] = [1.0]
            shutil.copy(replica_files()[0], at("no-settle.h5"))
            with h5py.File(at("no-settle.h5"), "r+") as f:
                del f["settle"]
            rep = replica_files()[0]
            cases = {  # argv: what the line names, and what else it must say
                (at("missing.h5"),): (at("missing.h5"), "no such file"),
                (at("unaggregated"),): (at("unaggregated"), f"graindrag aggregate {at('unaggregated')}"),
                (at("plain"),): (at("plain"), "not a sweep directory"),
                (at("unfinished"),): (os.path.join(at("unfinished"), "results.csv"), "no row has a finished replica"),
                (at("text.h5"),): (at("text.h5"), "not an HDF5 file"),
                (at("other.h5"),): (at("other.h5"), "graindrag did not write"),
                (Made.files().checkpoint,): (Made.files().checkpoint, "a checkpoint"),
                (at("no-settle.h5"),): (at("no-settle.h5"), "settle"),
                (rep, "--format", "xyz"): ("'xyz'", "--format"),
                (rep, "--color-by", "mood"): ("'mood'", "--color-by"),
            }
            for argv, (named, says) in cases.items():
                self.assertRefused([*argv, "--out", at("pictures/new")], named, says)
                self.assertFalse(os.path.exists(at("pictures/new")), argv)
            shutil.copy(SMALL, at("pictures/a-file"))
            for out in ("a-file", "a-file/below"):
                self.assertRefused([rep, "--out", at(f"pictures/{out}")], at(f"pictures/{out}"), "not a directory")
            self.assertEqual(os.listdir(at("pictures")), ["a-file"])
            with open(at("pictures/a-file")) as fh, open(SMALL) as original:
                self.assertEqual(fh.read(), original.read())
            self.assertRefused([rep], "--out", "required")
            if os.path.isdir("/proc/self"):  # no file can be made there, even by root, whom os.access lets write
                self.assertRefused([rep, "--out", "/proc/self/pictures"], "/proc/self", "not writable")

    def assertRefused(self, argv, named, says):
        with contextlib.redirect_stderr(io.StringIO()) as said, contextlib.redirect_stdout(io.StringIO()) as printed:
            self.assertEqual(plot.main(argv), 2, argv)
        line = said.getvalue()
        self.assertTrue(line.startswith("graindrag plot: ") and line.count("\n") == 1, line)
        self.assertIn(named, line)
        self.assertIn(says, line)
        self.assertEqual(printed.getvalue(), "")

    def test_outline_of_each_shape(self):
        for shape, (lo, hi) in {"circle": (-1, 1), "half-circle": (0, 1), "inverted-half-circle": (-1, 0)}.items():
            x, y = plot.intruder_outline(shape, 1.0)
            self.assertAlmostEqual(min(y), lo, places=3)
            self.assertAlmostEqual(max(y), hi, places=3)
            self.assertTrue(all(math.hypot(a, b) <= 1 + 1e-12 for a, b in zip(x, y)))


class Documented(unittest.TestCase):
    def test_docs_name_every_group_dataset_and_attribute_of_every_file(self):
        """Each name in the files (each component of a path, each attribute) is in docs/results.md's `code`, as a
        whole word or a component of a path, numbered names (frame3, c0000) and <q>_mean, <q>_sem by their pattern.
        H5DS's own attributes are left out."""
        with open(os.path.join(HERE, "..", "docs", "results.md")) as fh:
            doc = re.sub(r"```.*?```", "", fh.read(), flags=re.S)
        spans = re.findall(r"`([^`\n]+)`", doc)
        h5ds = {"CLASS", "NAME", "REFERENCE_LIST", "DIMENSION_LIST"}
        for path in (Made.files().result, Made.files().checkpoint, bed_file(), os.path.join(SWEEP, "results.h5")):
            named = set()
            with h5py.File(path, "r") as f:
                named.update(f.attrs)
                f.visititems(lambda name, node: named.update(name.split("/"), set(node.attrs) - h5ds))
            missing = [n for n in sorted(named) if not re.fullmatch(r"\d+|frame\d+|c\d{4}|.*_(mean|sem)", n)
                       and not any(re.search(rf"(?<![\w.<]){re.escape(n)}(?![\w.>])", s) for s in spans)]
            self.assertEqual(missing, [], path)


class Installed(unittest.TestCase):
    def test_import_graindrag_finds_this_tree_without_a_path_set(self):
        # scripts/setup.sh puts graindrag.pth, naming this tree's python/, in Debian's site directory: no
        # PYTHONPATH, no sys.path edit, and a working directory away from the tree.
        found = subprocess.run(["/usr/bin/python3", "-c", "import graindrag; print(graindrag.__file__)"], env={},
                               cwd="/", capture_output=True, text=True)
        self.assertEqual(found.returncode, 0, found.stderr + "(scripts/setup.sh installs graindrag.pth)")
        self.assertEqual(os.path.realpath(found.stdout.strip()),
                         os.path.realpath(os.path.join(HERE, "..", "python", "graindrag", "__init__.py")))


if __name__ == "__main__":
    unittest.main()
