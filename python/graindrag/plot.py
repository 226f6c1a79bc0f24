"""Pictures of a replica result, a settled bed or a sweep directory (graindrag plot FILE-OR-DIR --out DIR).

    /usr/bin/python3 -m graindrag.plot r.h5 --out pictures            # a replica
    /usr/bin/python3 -m graindrag.plot bed.h5 --out pictures          # a bed (graindrag settle)
    /usr/bin/python3 -m graindrag.plot runs/demo --out pictures       # a sweep: its results table
"""
import argparse
import os
import sys
import tempfile

import numpy as np

import h5py

from .files import load_bed, load_replica, load_results, matches

SHAPE_LABEL = {"circle": "circle", "half-circle": "half-circle", "inverted-half-circle": "inverted half-circle"}
SMALL, LARGE = [0.25, 0.45, 0.75, 1], [0.80, 0.45, 0.20, 1]
SWEPT = {"speed": "V = {:.1f} cm/s", "depth": "D = {:.2f} cm"}  # a sweep's axes, and how a value (cm) reads


class BadInput(Exception):
    """A path or option the pictures cannot be made from; main prints it on one line and exits with status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's usage block would bury the one line that says what is wrong
        raise BadInput(message)


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def intruder_outline(shape, radius, x=0.0, y=0.0, n=181):
    """The intruder's true outline as a closed polygon (m): the arc and, for the half-circles, the flat side."""
    if shape == "circle":
        t = np.linspace(-np.pi, np.pi, 2 * n)
    elif shape == "half-circle":  # arc up, flat side down
        t = np.linspace(0.0, np.pi, n)
    else:  # inverted: arc down, flat side up
        t = np.linspace(np.pi, 2 * np.pi, n)
    px, py = x + radius * np.cos(t), y + radius * np.sin(t)
    return np.append(px, px[0]), np.append(py, py[0])


def _save(fig, out, name, fmt):
    path = os.path.join(out, f"{name}.{fmt}")
    tmp = path + ".tmp." + fmt
    fig.savefig(tmp, dpi=130, bbox_inches="tight")
    os.replace(tmp, path)
    _plt().close(fig)
    return path


def plot_timeseries(rep, out, fmt):
    plt = _plt()
    ts = rep.timeseries
    disp = (ts["x"] - rep.config["intruder.start_x"]) * 100
    awake = "awake_fraction" in ts and np.any(ts["awake_fraction"] < 1.0)
    fig, axes = plt.subplots(3 if awake else 2, 1, figsize=(8, 7 if awake else 5.5), sharex=True)
    w0, w1 = (v * 100 for v in rep.window())
    for ax, key, label in ((axes[0], "drag", "drag R (N)"), (axes[1], "lift", "lift L (N)")):
        ax.plot(disp, ts[key], lw=0.6, color="C0" if key == "drag" else "C3")
        mean, sem = rep.summary[f"{key}_mean"], rep.summary[f"{key}_sem"]
        ax.axvspan(w0, w1, color="0.9", zorder=0, label="averaging window")
        ax.axhline(mean, color="k", lw=1, label=f"mean {mean:.4f} ± {sem:.4f} N")
        ax.set_ylabel(label)
        ax.legend(fontsize=8, loc="upper right")
        ax.grid(alpha=0.3)
    if awake:
        axes[2].plot(disp, ts["awake_fraction"], color="C2")
        axes[2].set_ylabel("grains awake")
        axes[2].set_ylim(0, 1.05)
        axes[2].grid(alpha=0.3)
    axes[-1].set_xlabel("intruder displacement (cm)")
    s = rep.summary
    fig.suptitle(f"{SHAPE_LABEL.get(rep.shape, rep.shape)}, V = {s['speed'] * 100:.1f} cm/s, "
                 f"D = {s['depth'] * 100:.2f} cm (seed {s.get('seed', '?')}): 1 ms means", fontsize=10)
    return _save(fig, out, "timeseries", fmt)


def plot_profiles(rep, out, fmt):
    plt = _plt()
    p = rep.profiles
    phi = p["phi"]
    fig, axes = plt.subplots(3, 1, figsize=(7, 7.5), sharex=True)
    for ax, key, label in ((axes[0], "lift", "L(φ) (N per bin)"), (axes[1], "drag", "R(φ) (N per bin)"),
                           (axes[2], "contacts", "C(φ) (contacts per bin)")):
        ax.step(phi, p[key], where="mid")
        ax.axhline(0, color="k", lw=0.5)
        for edge in (-np.pi / 2, np.pi / 2):
            ax.axvline(edge, color="0.6", ls=":", lw=0.8)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("φ (rad): 0 at the leading point, π/2 on top")
    axes[-1].set_xticks([-np.pi, -np.pi / 2, 0, np.pi / 2, np.pi], ["-π", "-π/2", "0", "π/2", "π"])
    axes[0].set_title("profiles along the outline, means per step over the averaging window", fontsize=10)
    return _save(fig, out, "profiles", fmt)


def plot_fields(rep, out, fmt):
    plt = _plt()
    f = rep.fields
    x, y = f["x"] * 100, f["y"] * 100
    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    im = axes[0].pcolormesh(x, y, f["packing_fraction"], shading="nearest", cmap="viridis", vmin=0, vmax=0.9)
    fig.colorbar(im, ax=axes[0], label="packing fraction")
    seen = f["count"] > 0
    speed = np.where(seen, np.hypot(f["vx"], f["vy"]), np.nan)
    im2 = axes[1].pcolormesh(x, y, speed, shading="nearest", cmap="magma")
    fig.colorbar(im2, ax=axes[1], label="|v - V| (m/s), intruder's frame")
    X, Y = np.meshgrid(x, y)
    axes[1].quiver(X[seen], Y[seen], f["vx"][seen], f["vy"][seen], color="w", scale_units="xy", angles="xy",
                   width=0.002)
    ox, oy = intruder_outline(rep.shape, rep.intruder_radius)
    for ax, title in zip(axes, ("packing fraction", "velocity field")):
        ax.fill(ox * 100, oy * 100, color="0.5", zorder=3)
        ax.set_aspect("equal")
        ax.set_xlabel("x - x_I (cm)")
        ax.set_ylabel("y - y_I (cm)")
        ax.set_title(f"{title} around the intruder ({f['frames']} frames)", fontsize=10)
    return _save(fig, out, "fields", fmt)


def species_colors(radius, species=None):
    """Small grains blue, large orange: by the species the file names, else (beds, older results) by radius."""
    large = species == "large" if species is not None else radius > radius.mean()
    return np.where(large[:, None], [LARGE], [SMALL])


def draw_grains(ax, x, y, radius, colors):
    from matplotlib.collections import EllipseCollection
    ax.add_collection(EllipseCollection(2 * radius, 2 * radius, np.zeros_like(radius), units="xy",
                                        offsets=np.column_stack([x, y]), offset_transform=ax.transData,
                                        facecolors=colors, edgecolors="none"))


def plot_snapshots(rep, out, fmt, color_by="species", window=None):
    plt = _plt()
    paths = []
    for k, s in enumerate(rep.snapshots):
        # Where the frame saw the intruder; older files kept no position: where V t puts it.
        ix, iy = (s.intruder_x, s.intruder_y) if s.intruder_x is not None else rep.intruder_at(s.time)
        fig, ax = plt.subplots(figsize=(12, 4.5) if window is None else (7, 7))
        if color_by == "speed":
            speed = np.hypot(s.vx, s.vy)
            from matplotlib import cm, colors
            norm = colors.LogNorm(vmin=1e-4, vmax=max(rep.summary["speed"] * 2, 1e-3))
            cols = cm.viridis(norm(np.clip(speed, 1e-4, None)))
            draw_grains(ax, s.x, s.y, s.radius, cols)
            fig.colorbar(cm.ScalarMappable(norm=norm, cmap="viridis"), ax=ax, label="grain speed (m/s)")
        else:
            draw_grains(ax, s.x, s.y, s.radius, species_colors(s.radius, s.species))
        ox, oy = intruder_outline(rep.shape, rep.intruder_radius, ix, iy)
        ax.fill(ox, oy, color="k", zorder=3)
        if window:
            ax.set_xlim(ix - window / 2, ix + window / 2)
            ax.set_ylim(iy - window / 2, iy + window / 2)
        else:
            ax.set_xlim(0, rep.config["bed.width"])
            ax.set_ylim(0, max(s.y.max() + s.radius.max(), iy + rep.intruder_radius) * 1.02)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(f"t = {s.time:.3f} s into the drag (step {s.step}); grains by "
                     f"{'speed' if color_by == 'speed' else 'species (small blue, large orange)'}", fontsize=10)
        paths.append(_save(fig, out, f"snapshot-{k}", fmt))
    return paths


def _read(load, path):
    """load(path), or BadInput naming the file when it is not whole (cut short, damaged, missing a group)."""
    try:
        return load(path)
    except (OSError, KeyError, ValueError, IndexError) as e:
        raise BadInput(f"{path}: cannot be read: {e}") from None


def plot_replica(path, out, fmt="png", color_by="species"):
    rep = _read(load_replica, path)
    os.makedirs(out, exist_ok=True)
    made = [plot_timeseries(rep, out, fmt)] if rep.timeseries else []  # a digest keeps none
    if rep.profiles:
        made.append(plot_profiles(rep, out, fmt))
    if rep.fields:
        made.append(plot_fields(rep, out, fmt))
    made += plot_snapshots(rep, out, fmt, color_by)
    return made


def plot_bed(path, out, fmt="png"):
    """The settled bed: grains by species, the held intruder (a shared bed, bed.shared, has none), the surface."""
    plt = _plt()
    bed = _read(load_bed, path)
    g = bed.grains
    os.makedirs(out, exist_ok=True)
    fig, ax = plt.subplots(figsize=(12, 4.5))
    draw_grains(ax, g["x"], g["y"], g["radius"], species_colors(g["radius"]))
    what = "a shared bed (no intruder)"
    if bed.intruder is not None:
        shape = bed.intruder["shape"]
        shape = shape.decode() if isinstance(shape, bytes) else str(shape)
        ox, oy = intruder_outline(shape, bed.intruder["radius"], bed.intruder["x"], bed.intruder["y"])
        ax.fill(ox, oy, color="k", zorder=3)
        what = f"the {shape} held at ({bed.intruder['x'] * 100:.1f}, {bed.intruder['y'] * 100:.1f}) cm"
    h = bed.settle["surface_height"]
    ax.axhline(h, color="k", lw=0.6, ls="--")
    ax.set_xlim(0, bed.config["bed.width"])
    ax.set_ylim(0, (g["y"] + g["radius"]).max() * 1.05)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"settled bed: {len(g['x'])} grains (small blue, large orange), {what}; surface (dashed) at "
                 f"{h * 100:.2f} cm, at rest after {bed.settle['time']:.2f} s", fontsize=10)
    return [_save(fig, out, "bed", fmt)]


def kind_of(path):
    """'sweep', 'replica' or 'bed'; BadInput, naming the path, for anything graindrag plot cannot draw."""
    if os.path.isdir(path):
        if os.path.isfile(os.path.join(path, "results.csv")):
            return "sweep"
        if os.path.isfile(os.path.join(path, "manifest.tsv")):
            raise BadInput(f"{path}: no results.csv yet: run `graindrag aggregate {path}` to write the table so far")
        raise BadInput(f"{path}: not a sweep directory (it has neither results.csv nor manifest.tsv)")
    if not os.path.exists(path):
        raise BadInput(f"{path}: no such file or directory")
    try:
        with h5py.File(path, "r") as f:
            if "bed/grains" in f:
                return "bed"
            if "summary" in f:
                return "replica"
            what = "a checkpoint (its run writes the result to draw)" if "checkpoint" in f else \
                "an HDF5 file graindrag did not write"
    except OSError:
        what = "not an HDF5 file"
    raise BadInput(f"{path}: {what}; graindrag plot draws a replica result, a bed or a sweep directory")


def check_out(out):
    """BadInput unless `out` is a directory, or one can be made there (it is made only when the pictures are)."""
    if not out:
        raise BadInput("--out is empty")
    there = os.path.abspath(out)
    while not os.path.exists(there):
        there = os.path.dirname(there)
    if not os.path.isdir(there):
        raise BadInput(f"--out {out}: {there} is a file, not a directory")
    try:  # a file made and removed, not os.access, which says yes to root on a read-only file system
        fd, probe = tempfile.mkstemp(dir=there, prefix=".graindrag-plot-probe.")
        os.close(fd)
        os.remove(probe)
    except OSError as e:
        raise BadInput(f"--out {out}: {there} is not writable ({e.strerror})") from None


def _shown(value):
    return f"{value:g}" if isinstance(value, (float, np.floating)) else str(value)


def plot_sweep(directory, out, fmt="png"):
    """Drag and lift against V (one series per depth) and against D (one per speed), one panel per shape. A series
    of one point is drawn as its marker; a picture whose abscissa has one value in the whole table (a sweep of one
    depth) is not drawn, and stderr says so."""
    plt = _plt()
    res = _read(load_results, directory)
    c = res.columns
    done = c["runs"] > 0
    if not done.any():
        raise BadInput(f"{res.path}: no row has a finished replica yet: nothing to draw")
    os.makedirs(out, exist_ok=True)
    made = []
    shapes = [s for s in SHAPE_LABEL if s in set(c["shape"][done])]
    extra = [k for k in c if "." in k]  # the swept keys (docs/sweep.md): numbers, booleans or text
    for against, series, unit_x in (("speed", "depth", "V (cm/s)"), ("depth", "speed", "D (cm)")):
        if len(np.unique(c[against][done])) < 2:
            print(f"graindrag plot: drag_vs_{against} and lift_vs_{against} not drawn: every row has "
                  f"{SWEPT[against].format(c[against][done][0] * 100)}", file=sys.stderr)
            continue
        for q in ("drag", "lift"):
            fig, axes = plt.subplots(1, len(shapes), figsize=(5 * len(shapes), 4), squeeze=False)
            for ax, shape in zip(axes[0], shapes):
                rows = res.rows(shape=shape)
                rows = rows[done[rows]]
                # A sweep of several grids (the figures preset: two beds) has extra key columns, such as
                # bed.grains; a series is one value of each, so the grids' points never join in one line.
                groups = sorted({tuple(c[k][r] for k in extra) for r in rows})
                told = [i for i, k in enumerate(extra) if len({g[i] for g in groups}) == len(groups)][:1] or \
                    [i for i, k in enumerate(extra) if len({g[i] for g in groups}) > 1]
                for i, (g, v) in enumerate((g, v) for g in groups for v in sorted(set(c[series][rows]))):
                    r = rows[np.isclose(c[series][rows], v) & np.all([matches(c[k][rows], x)
                                                                       for k, x in zip(extra, g)], axis=0)]
                    if len(r) == 0:
                        continue
                    r = r[np.argsort(c[against][r])]
                    label = SWEPT[series].format(v * 100) + "".join(f", {extra[i]} = {_shown(g[i])}" for i in told)
                    ax.errorbar(c[against][r] * 100, c[f"{q}_mean"][r], yerr=c[f"{q}_sem"][r], marker="os^vD<>"[i % 7],
                                ms=4, capsize=2, label=label)
                ax.axhline(0, color="k", lw=0.5)
                ax.set_title(SHAPE_LABEL[shape])
                ax.set_xlabel(unit_x)
                ax.set_ylabel(f"{'drag <R>' if q == 'drag' else 'lift <L>'} (N)")
                ax.grid(alpha=0.3)
                ax.legend(fontsize=7)
            made.append(_save(fig, out, f"{q}_vs_{against}", fmt))
    return made


def main(argv=None):
    """graindrag plot: the pictures' paths on stdout, 0; or one line on stderr and 2, with nothing written, for a
    path or an option it cannot use."""
    ap = _Parser(prog="graindrag plot", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("path", help="a replica result (.h5), a bed (.h5) or a sweep directory")
    ap.add_argument("--out", required=True, help="directory for the pictures")
    ap.add_argument("--format", default="png", choices=["png", "svg", "pdf"])
    ap.add_argument("--color-by", default="species", choices=["species", "speed"], help="snapshots' colours")
    try:
        a = ap.parse_args(argv)
        kind = kind_of(a.path)
        check_out(a.out)
        made = (plot_sweep(a.path, a.out, a.format) if kind == "sweep" else
                plot_bed(a.path, a.out, a.format) if kind == "bed" else
                plot_replica(a.path, a.out, a.format, a.color_by))
    except BadInput as e:
        print(f"graindrag plot: {e}", file=sys.stderr)
        return 2
    for m in made:
        print(m)
    return 0


if __name__ == "__main__":
    sys.exit(main())
