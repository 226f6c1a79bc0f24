#!/usr/bin/python3
"""Every figure panel of the paper (Potiguar & Ding) from the committed campaign data alone:
results/paper-figures.{csv,h5} (the seed-averaged table, profiles and fields), results/paper/figures/digests (the time
series of fig. 2) and results/paper/snapshots (the frames of figs. 1, 16 and 19). One PNG per panel in
results/figures/, named after the paper's figure number; the fits are Eigen's (`graindrag fit`), their
coefficients written on the panel and into results/figures/fits.csv for REPRODUCTION.md.
    /usr/bin/python3 results/paper/figures.py [--out results/figures]
Speed studies (figs. 2-5, 8-10, 13-20) are read from the 31276-grain bed's rows, depth studies (6, 7, 11, 12,
21-25) from the 46900-grain bed's, as in the paper. A point with no finished replica is left out; the number of
seeds behind the points is written on every panel (error bars: standard error over the seeds).
"""
import csv
import glob
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "python"))
import h5py  # noqa: E402
import numpy as np  # noqa: E402

from graindrag.files import load_results  # noqa: E402
from graindrag.plot import _plt, _save, draw_grains, intruder_outline  # noqa: E402
import table_cli  # noqa: E402

SPEED_BED, DEPTH_BED = 31276, 46900
SHAPES = ("circle", "half-circle", "inverted-half-circle")
LABEL = {"circle": "circle", "half-circle": "half-circle", "inverted-half-circle": "inverted half-circle"}
MARKERS = "os^v<>DpP*x"  # the paper's circles, squares, triangles first
GRAINDRAG = os.environ.get("GRAINDRAG", os.path.join(ROOT, "build", "graindrag"))
# The paper's eight profile speeds (fig. 13, 14) and depths (21, 22), in the grid's exact values.
PROFILE_SPEEDS = (0.103, 0.412, 0.824, 1.236, 1.648, 2.266, 2.678, 3.09)
PROFILE_DEPTHS = (0.0375, 0.075, 0.1125, 0.1875, 0.225, 0.2625, 0.3, 0.3375)
PROFILE_STYLES = ("-", ":", "--", "-.", "o", "s", "*", "x")


def low_speed_regime(v, m):
    """How many of the speeds v (ascending) make the circle's bottom lift's low-speed regime (fig. 17): up to its
    minimum beyond 82.4 cm/s, where the fast regime's rise begins. The paper fits its quadratic there ("only one
    evident quadratic regime at low speeds ... seen from the quadratic fit to the D = 15.0 cm curve")."""
    beyond = np.where(v >= 0.824 - 1e-9, m, np.inf)
    return int(np.argmin(beyond)) + 1 if np.isfinite(beyond).any() else len(v)


class Table:
    """The campaign's table: rows with at least one finished replica, selected by shape, bed and values."""

    def __init__(self, csv_path):
        self.res = load_results(csv_path)
        self.c = self.res.columns

    def rows(self, shape, bed, **equal):
        c = self.c
        keep = (c["shape"] == shape) & np.isclose(c["bed.grains"], bed) & (c["runs"] > 0)
        for k, v in equal.items():
            keep &= np.isclose(c[k], v)
        return np.flatnonzero(keep)

    def series(self, shape, bed, against, quantity, **equal):
        r = self.rows(shape, bed, **equal)
        r = r[np.argsort(self.c[against][r])]
        return (self.c[against][r], self.c[f"{quantity}_mean"][r], self.c[f"{quantity}_sem"][r],
                self.c["runs"][r].astype(int))

    def cell(self, shape, speed, depth, bed):
        """The seed-averaged profiles (and fields) of one row, with the number of seeds behind them."""
        r = self.rows(shape, bed, speed=speed, depth=depth)
        data = self.res.cell(r[0]) if len(r) else {}
        return (data, int(self.c["runs"][r[0]])) if data.get("profiles") else (None, 0)


def eigen_fit(x, y, s, degree):
    """`graindrag fit` (Eigen) on the points: weighted by their standard errors when every one has one."""
    weighted = len(s) and np.all(np.isfinite(s) & (s > 0))
    with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as fh:
        fh.write("x,y,s\n" + "".join(f"{a!r},{b!r},{c!r}\n" for a, b, c in zip(x, y, s)))
    try:
        cmd = [GRAINDRAG, "fit", fh.name, "--x", "x", "--y", "y", "--degree", str(degree)]
        out = subprocess.run(cmd + (["--sigma", "s"] if weighted else []), check=True, capture_output=True,
                             text=True).stdout
    finally:
        os.unlink(fh.name)
    return json.loads(out)


class Figures:
    def __init__(self, table, out):
        self.t, self.out, self.plt = table, out, _plt()
        self.fits = []  # rows of fits.csv
        self.made = []

    def save(self, fig, name, has_data=True):
        """A panel with data is written; one without (nothing of it has run yet) is not."""
        if has_data:
            self.made.append(_save(fig, self.out, name, "png"))
        else:
            self.plt.close(fig)

    def fit(self, ax, figure, series, x, y, s, degree, style, xscale, color="k"):
        """Fits y(x) (x in SI), draws it over the data's range and records its coefficients."""
        if len(x) < degree + 2:
            return None
        f = eigen_fit(x, y, s, degree)
        xs = np.linspace(x.min(), x.max(), 100)
        ax.plot(xs * xscale, np.polyval(f["coefficients"][::-1], xs), style, color=color, lw=1)
        self.fits.append({"figure": figure, "series": series, "degree": degree, "points": f["points"],
                          "coefficients": " ".join(f"{v:.6g}" for v in f["coefficients"]),
                          "errors": " ".join(f"{v:.3g}" for v in f["errors"]),
                          "chi2_per_dof": f["chi2"] / f["dof"] if f["dof"] > 0 else float("nan"),
                          "r2": f["r2"]})
        return f

    @staticmethod
    def seeds(runs):
        runs = [int(r) for r in runs]
        if not runs:
            return "no data yet"
        lo, hi = min(runs), max(runs)
        return f"{lo} seed{'s' if hi > 1 else ''} per point" if lo == hi else f"{lo}-{hi} seeds per point"

    def finish(self, ax, xlabel, ylabel, title, runs, zero=True):
        if zero:
            ax.axhline(0, color="k", lw=0.5)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(f"{title}\n({self.seeds(runs)}; error bars: s.e. over seeds)", fontsize=9)
        ax.grid(alpha=0.3)
        handles = ax.get_legend_handles_labels()[0]
        if len(handles) > 3:  # four series or more leave no corner free: the legend goes below the axes
            ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, frameon=False)
        elif handles:
            ax.legend(fontsize=7)
        return bool(runs)

    # Figs. 3-5 and 8-10: drag or lift against V at the three depths, one figure per shape.
    def against_speed(self, number, shape, quantity):
        fig, ax = self.plt.subplots(figsize=(6, 4.6))
        runs = []
        for i, depth in enumerate((0.0375, 0.075, 0.15)):
            v, m, s, n = self.t.series(shape, SPEED_BED, "speed", quantity, depth=depth)
            runs += list(n)
            if not len(v):
                continue
            ax.errorbar(v * 100, m, yerr=s, marker=MARKERS[i], ms=4, capsize=2, ls="-", lw=0.6,
                        label=f"D = {depth * 100:.2f} cm")
            if quantity == "drag":
                f = self.fit(ax, number, f"{shape} D={depth}", v, m, s, 2, "--" if i == 0 else ":", 100,
                             color=f"C{i}")
                if f and i == 0:
                    a0, a1, a2 = f["coefficients"]
                    ax.text(0.03, 0.72, f"quadratic fit, D = 3.75 cm:\nR = {a0:.3g} + {a1:.3g} V + {a2:.3g} V²\n"
                            f"(V in m/s), R² = {f['r2']:.4f}", transform=ax.transAxes, fontsize=7)
        what = "drag <R>" if quantity == "drag" else "lift <L>"
        has = self.finish(ax, "V (cm/s)", f"{what} (N)", f"fig. {number}: {what.split()[0]} on the {LABEL[shape]} "
                    "against V", runs, zero=quantity == "lift")
        self.save(fig, f"fig{number:02d}-{quantity}-vs-V-{shape}", has)

    # Figs. 6, 7, 11, 12: drag or lift against D on the deep bed.
    def against_depth(self, number, shapes, speeds, quantity, fit):
        fig, ax = self.plt.subplots(figsize=(6, 4.6))
        runs, fits = [], []
        for si, shape in enumerate(shapes):
            for i, speed in enumerate(speeds):
                d, m, s, n = self.t.series(shape, DEPTH_BED, "depth", quantity, speed=speed)
                runs += list(n)
                if not len(d):
                    continue
                color = f"C{i}"
                open_marker = len(shapes) > 1 and shape == "inverted-half-circle"
                ax.errorbar(d * 100, m, yerr=s, marker=MARKERS[2 + i] if len(shapes) > 1 else MARKERS[i], ms=5,
                            capsize=2, ls="-", lw=0.6, color=color, mfc="white" if open_marker else color,
                            label=f"{LABEL[shape] if len(shapes) > 1 else ''} V = {speed * 100:.1f} cm/s".strip())
                f = None
                if fit == "all":
                    f = self.fit(ax, number, f"{shape} V={speed}", d, m, s, 1, "--", 100, color=color)
                elif fit == "deep" and np.isclose(speed, 2.472):
                    deep = d >= 0.2625 - 1e-9  # the paper: lift falls linearly beyond D = 26.3 cm at 247 cm/s
                    f = self.fit(ax, number, f"{shape} V={speed} D>=0.2625", d[deep], m[deep], s[deep], 1, "--", 100,
                                 color=color)
                if f:
                    a0, a1 = f["coefficients"]
                    who = f"{LABEL[shape]}, " if len(shapes) > 1 else ""
                    fits.append(f"{who}{speed * 100:.1f} cm/s{', D ≥ 26.25 cm' if fit == 'deep' else ''}: "
                                f"{a0:.3g} {'+' if a1 >= 0 else '-'} {abs(a1):.3g} D, R² = {f['r2']:.4f}")
        if fits:  # the fits' coefficients, as the paper prints them
            ax.text(0.98, 0.03, f"linear fits, {'R' if quantity == 'drag' else 'L'} in N, D in m:\n" + "\n".join(fits),
                    transform=ax.transAxes, ha="right", va="bottom", fontsize=6.5,
                    bbox={"facecolor": "white", "alpha": 0.85, "edgecolor": "0.8"})
        what = "drag <R>" if quantity == "drag" else "lift <L>"
        names = " and ".join(LABEL[s] for s in shapes)
        note = " (open: inverted)" if len(shapes) > 1 else ""
        has = self.finish(ax, "D (cm)", f"{what} (N)", f"fig. {number}: {what.split()[0]} on the {names}{note} "
                    "against D", runs, zero=quantity == "lift")
        self.save(fig, f"fig{number:02d}-{quantity}-vs-D-{'-'.join(shapes) if len(shapes) == 1 else 'halves'}", has)

    # Figs. 13, 14, 21, 22: angular profiles on the circle.
    def profiles(self, number, key, over, values, fixed, bed, inset=None):
        fig, ax = self.plt.subplots(figsize=(6.5, 4.6))
        runs = []

        def draw(axis, vals, fixed_value, small=False):
            for v, style in zip(vals, PROFILE_STYLES):
                speed, depth = (v, fixed_value) if over == "speed" else (fixed_value, v)
                data, n = self.t.cell("circle", speed, depth, bed)
                if data is None:
                    continue
                if not small:
                    runs.append(n)
                p = data["profiles"]
                label = f"V = {speed * 100:.1f} cm/s" if over == "speed" else f"D = {depth * 100:.2f} cm"
                marker = style if style in "os*x" else None
                axis.plot(p["phi"], p[key], ls="-" if marker else style, marker=marker, ms=3 if not small else 2,
                          lw=0.8, label=None if small else label)
        draw(ax, values, fixed)
        ax.set_xlim(-np.pi, np.pi)
        ax.set_xticks(np.linspace(-np.pi, np.pi, 5), ["-π", "-π/2", "0", "π/2", "π"])
        what = {"lift": "lift L(φ) (N per 5° bin)", "contacts": "contact number C(φ) (per 5° bin)"}[key]
        at = f"D = {fixed * 100:.1f} cm" if over == "speed" else f"V = {fixed * 100:.1f} cm/s"
        if inset is not None:  # above the main curves, which the axis is stretched to leave room for
            lo, hi = ax.get_ylim()
            ax.set_ylim(lo, lo + 1.9 * (hi - lo))
            sub = ax.inset_axes([0.57, 0.6, 0.41, 0.33])
            draw(sub, values, inset, small=True)
            sub.set_xlim(-np.pi, np.pi)
            sub.set_xticks([-np.pi, 0, np.pi], ["-π", "0", "π"])
            sub.tick_params(labelsize=6)
            sub.set_title(f"V = {inset * 100:.1f} cm/s", fontsize=7)
        has = self.finish(ax, "φ (0: leading point, π/2: top)", what, f"fig. {number}: {key} profile on the circle, "
                    f"{at}", runs, zero=key == "lift")
        self.save(fig, f"fig{number:02d}-{key}-profiles-{'speeds' if over == 'speed' else 'depths'}", has)

    # Figs. 17, 18, 20, 23-25: top and bottom sides.
    def sides(self, number, shape, over, quantity, series_values, bed, fits=()):
        """fits: (side, series value, degree, line style, over the low-speed regime only) per fit drawn."""
        fig, ax = self.plt.subplots(figsize=(6, 4.6))
        runs = []
        for i, value in enumerate(series_values):
            fixed = {"depth" if over == "speed" else "speed": value}
            label = f"D = {value * 100:.2f} cm" if over == "speed" else f"V = {value * 100:.1f} cm/s"
            for side, filled in (("top", False), ("bottom", True)):
                x, m, s, n = self.t.series(shape, bed, over, f"{quantity}_{side}", **fixed)
                runs += list(n)
                if not len(x):
                    continue
                color = f"C{i}"
                ax.errorbar(x * 100, m, yerr=s, marker=MARKERS[i], ms=4, capsize=2, ls="-", lw=0.6, color=color,
                            mfc=color if filled else "white", label=f"{side}, {label}")
                for fs, fv, fdeg, fstyle, low in fits:
                    if fs == side and np.isclose(fv, value):
                        k = low_speed_regime(x, m) if low else len(x)
                        name = f"{shape} {quantity}_{side} {over} at {value}" + (
                            f", V <= {x[k - 1]:.4g} m/s" if low else "")
                        self.fit(ax, number, name, x[:k], m[:k], s[:k], fdeg, fstyle, 100, color=color)
        xlabel = "V (cm/s)" if over == "speed" else "D (cm)"
        what = "lift" if quantity == "lift" else "contact number"
        has = self.finish(ax, xlabel, f"{what} (N)" if quantity == "lift" else what,
                    f"fig. {number}: {what} on top (open) and bottom (filled) of the {LABEL[shape]}", runs)
        self.save(fig, f"fig{number:02d}-{quantity}-sides-vs-{'V' if over == 'speed' else 'D'}-{shape}", has)

    # Fig. 15: the velocity field in the intruder's frame (the paper's), and beside it the same field in the bed's
    # frame (v - V + V), where the grains the intruder sets moving stand out of the uniform stream.
    def velocity_field(self, number, speed, depth):
        data, n = self.t.cell("circle", speed, depth, SPEED_BED)
        if data is None or not data.get("fields"):
            return
        f = data["fields"]
        fig, axes = self.plt.subplots(1, 2, figsize=(12.5, 5.6))
        x, y = f["x"] * 100, f["y"] * 100
        seen = f["count"] > 0
        X, Y = np.meshgrid(x, y)
        k = slice(None, None, 2)
        for ax, (vx, label) in zip(axes, ((f["vx"], "|v - V| (m/s), intruder's frame"),
                                          (f["vx"] + speed, "|v| (m/s), the bed's frame"))):
            vy = f["vy"]
            im = ax.pcolormesh(x, y, np.where(seen, np.hypot(vx, vy), np.nan), shading="nearest", cmap="magma")
            fig.colorbar(im, ax=ax, label=label, shrink=0.8)
            ax.quiver(X[k, k], Y[k, k], np.where(seen, vx, np.nan)[k, k], np.where(seen, vy, np.nan)[k, k],
                      color="w", angles="xy", width=0.003)
            ox, oy = intruder_outline("circle", 0.0127)
            ax.fill(ox * 100, oy * 100, color="0.6", zorder=3)
            ax.set_aspect("equal")
            ax.set_xlabel("x - x_I (cm)")
            ax.set_ylabel("y - y_I (cm)")
        axes[0].set_title("intruder's frame (the paper's)", fontsize=9)
        axes[1].set_title("bed's frame", fontsize=9)
        fig.suptitle(f"fig. {number}: velocity field, V = {speed * 100:.1f} cm/s, D = {depth * 100:.1f} cm "
                     f"({self.seeds([n])}; white: no grain)", fontsize=10)
        self.save(fig, f"fig{number:02d}-velocity-field")

    # Fig. 2: drag and lift against the intruder's displacement.
    def force_displacement(self, number, digests):
        found = {}
        for path in sorted(glob.glob(os.path.join(digests, "r*.h5"))):
            with h5py.File(path, "r") as h:
                if "timeseries" not in h:
                    continue
                s = h["summary"].attrs
                shape = s["shape"].decode() if isinstance(s["shape"], bytes) else str(s["shape"])
                if shape == "circle" and np.isclose(s["depth_nominal"], 0.0375) and int(s["seed"]) == 1:
                    ts = h["timeseries"]
                    found[float(s["speed"])] = (ts["x"][:], ts["drag"][:], ts["lift"][:])
        if not found:
            return
        fig, axes = self.plt.subplots(2, 1, figsize=(7, 6.5), sharex=True)
        for v, style in zip(sorted(found), ("-", ":", "--", "-.")):
            x, drag, lift = found[v]
            disp = (x - 1.5 * 0.0254) * 100
            for ax, series in zip(axes, (drag, lift)):
                ax.plot(disp, series, ls=style, lw=0.6, label=f"V = {v * 100:.1f} cm/s")
        for ax, label in zip(axes, ("(a) drag R (N)", "(b) lift L (N)")):
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        axes[1].axhline(0, color="k", lw=0.5)
        axes[1].set_xlabel("intruder displacement (cm)")
        axes[0].set_title(f"fig. {number}: circle, D = 3.75 cm, seed 1 (1 ms means)", fontsize=9)
        self.save(fig, f"fig{number:02d}-force-vs-displacement")

    # Figs. 1, 16, 19: frames of the snapshot runs (results/paper/snapshots, made by snapshots.sh).
    def snapshots(self, directory):
        frames = {}
        for path in sorted(glob.glob(os.path.join(directory, "*.h5"))):
            with h5py.File(path, "r") as h:
                a = dict(h.attrs)
                frames[os.path.splitext(os.path.basename(path))[0]] = (
                    a, h["x"][:].astype(float), h["y"][:].astype(float), h["radius"][:].astype(float))
        if not frames:
            return

        def panel(ax, name, window):
            a, x, y, r = frames[name]
            large = r > 0.5 * (0.0015 + 0.0017)
            draw_grains(ax, x, y, r, np.where(large[:, None], [[0.80, 0.45, 0.20, 1]], [[0.25, 0.45, 0.75, 1]]))
            ox, oy = intruder_outline(a["shape"], a["intruder_radius"], a["intruder_x"], a["intruder_y"])
            ax.fill(ox, oy, color="k", zorder=3)
            if window:
                ax.set_xlim(a["intruder_x"] - window / 2, a["intruder_x"] + window / 2)
                ax.set_ylim(a["intruder_y"] - window / 2, a["intruder_y"] + window / 2)
            else:
                ax.set_xlim(0, a["width"])
                ax.set_ylim(0, y.max() * 1.05)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            return a

        if "fig01-bed" in frames:
            fig, ax = self.plt.subplots(figsize=(12, 4.6))
            a = panel(ax, "fig01-bed", None)
            ix, iy = a["intruder_x"], a["intruder_y"]
            ax.annotate("", xy=(ix + 0.08, iy), xytext=(ix + 0.02, iy), arrowprops={"arrowstyle": "->", "lw": 2})
            ax.text(ix + 0.05, iy + 0.015, "V", fontsize=12)
            ax.annotate("", xy=(ix - 0.03, a["surface"]), xytext=(ix - 0.03, iy), arrowprops={"arrowstyle": "<->"})
            ax.text(ix - 0.028, 0.5 * (iy + a["surface"]), " D", fontsize=12)
            ax.annotate("", xy=(0.9, 0.05), xytext=(0.9, 0.12), arrowprops={"arrowstyle": "->", "lw": 2})
            ax.text(0.91, 0.08, "g", fontsize=12)
            ax.set_title(f"fig. 1: the scene — {a['grains']} grains in a {a['width'] * 100:.0f} cm container, "
                         f"d_I = {2 * a['intruder_radius'] * 100:.2f} cm, t = {a['time']:.2f} s at V = "
                         f"{a['speed'] * 100:.1f} cm/s", fontsize=9)
            self.save(fig, "fig01-scene")
        if "fig16" in frames:
            fig, ax = self.plt.subplots(figsize=(6, 6))
            a = panel(ax, "fig16", 0.12)
            ax.set_title(f"fig. 16: packing around the circle, V = {a['speed'] * 100:.1f} cm/s, D = "
                         f"{a['depth'] * 100:.1f} cm (seed 1, t = {a['time']:.2f} s)", fontsize=9)
            self.save(fig, "fig16-packing-snapshot")
        names = [n for n in ("fig19a", "fig19b", "fig19c", "fig19d") if n in frames]
        if names:
            fig, axes = self.plt.subplots(2, 2, figsize=(10, 6.2))
            for ax, letter in zip(axes.flat, "abcd"):
                name = "fig19" + letter
                if name not in frames:
                    ax.set_axis_off()
                    continue
                a = panel(ax, name, None)
                ax.set_xlim(a["intruder_x"] - 0.15, a["intruder_x"] + 0.1)
                ax.set_ylim(a["intruder_y"] - 0.06, a["surface"] + 0.09)
                ax.set_title(f"({name[-1]}) V = {a['speed'] * 100:.1f} cm/s", fontsize=9)
            fig.suptitle("fig. 19: the bed around the circle at D = 3.75 cm (seed 1, intruder 40 cm from its start)",
                         fontsize=10)
            self.save(fig, "fig19-snapshots")

    # Beyond the paper: drag against the intruder's diameter (config/sweep-paper-drag-size.toml).
    def drag_size(self, table):
        if not os.path.exists(table):
            return
        c = load_results(table).columns
        fig, ax = self.plt.subplots(figsize=(6, 4.6))
        runs = []
        for i, (speed, depth) in enumerate((v, d) for v in (0.618, 2.472) for d in (0.075, 0.15)):
            r = np.flatnonzero(np.isclose(c["speed"], speed) & np.isclose(c["depth"], depth) & (c["runs"] > 0))
            r = r[np.argsort(c["intruder.diameter"][r])]
            if not len(r):
                continue
            d_i, m, s = c["intruder.diameter"][r], c["drag_mean"][r], c["drag_sem"][r]
            runs += list(c["runs"][r])
            ax.errorbar(d_i * 100, m, yerr=s, marker=MARKERS[i], ms=5, capsize=2, ls="none", color=f"C{i}",
                        label=f"V = {speed * 100:.1f} cm/s, D = {depth * 100:.1f} cm")
            self.fit(ax, "drag-size", f"V={speed} D={depth}", d_i, m, s, 1, "--", 100, color=f"C{i}")
        has = self.finish(ax, "d_I (cm)", "drag <R> (N)", "beyond the paper: drag on the circle against its "
                          "diameter (lines: linear fits)", runs, zero=False)
        self.save(fig, "beyond-drag-vs-diameter", has)

    def write_fits(self):
        path = os.path.join(self.out, "fits.csv")
        with open(path + ".tmp", "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=["figure", "series", "degree", "points", "coefficients", "errors",
                                               "chi2_per_dof", "r2"])
            w.writeheader()
            w.writerows(self.fits)
        os.replace(path + ".tmp", path)


def main():
    args = table_cli.parse_args(__doc__, os.path.join(ROOT, "results", "figures"))
    os.makedirs(args.out, exist_ok=True)
    F = Figures(Table(args.table), args.out)
    F.snapshots(os.path.join(HERE, "snapshots"))
    F.force_displacement(2, os.path.join(HERE, "figures", "digests"))
    for n, shape in zip((3, 4, 5), SHAPES):
        F.against_speed(n, shape, "drag")
    F.against_depth(6, ("circle",), (0.618, 1.648, 2.472), "drag", fit="all")
    F.against_depth(7, ("half-circle", "inverted-half-circle"), (0.618, 2.472), "drag", fit="all")
    for n, shape in zip((8, 9, 10), SHAPES):
        F.against_speed(n, shape, "lift")
    F.against_depth(11, ("circle",), (0.618, 1.648, 2.472), "lift", fit="deep")
    F.against_depth(12, ("half-circle", "inverted-half-circle"), (0.618, 2.472), "lift", fit=None)
    F.profiles(13, "lift", "speed", PROFILE_SPEEDS, 0.15, SPEED_BED)
    F.profiles(14, "contacts", "speed", PROFILE_SPEEDS, 0.15, SPEED_BED)
    F.velocity_field(15, 2.678, 0.15)
    depths = (0.0375, 0.075, 0.15)
    F.sides(17, "circle", "speed", "lift", depths, SPEED_BED, fits=(("top", 0.0375, 2, "--", False), ("bottom", 0.15, 2, "-", True)))
    F.sides(18, "circle", "speed", "contacts", depths, SPEED_BED)
    F.sides(20, "half-circle", "speed", "lift", depths, SPEED_BED)
    F.sides(20, "inverted-half-circle", "speed", "lift", depths, SPEED_BED)
    F.profiles(21, "lift", "depth", PROFILE_DEPTHS, 2.472, DEPTH_BED)
    F.profiles(22, "contacts", "depth", PROFILE_DEPTHS, 2.472, DEPTH_BED, inset=1.648)
    F.sides(23, "circle", "depth", "lift", (0.618, 1.648, 2.472), DEPTH_BED)
    F.sides(24, "circle", "depth", "contacts", (0.618, 1.648, 2.472), DEPTH_BED)
    F.sides(25, "half-circle", "depth", "lift", (0.618, 2.472), DEPTH_BED)
    F.sides(25, "inverted-half-circle", "depth", "lift", (0.618, 2.472), DEPTH_BED)
    F.drag_size(os.path.join(ROOT, "results", "paper-drag-size.csv"))
    F.write_fits()
    print(f"figures: {len(F.made)} panels and fits.csv ({len(F.fits)} fits) in {args.out}")


if __name__ == "__main__":
    main()
