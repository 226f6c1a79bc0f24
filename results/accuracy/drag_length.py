#!/usr/bin/python3
"""The drag length (issue 9, "the other knobs"): how the standard error of a replica's mean drag and lift falls
with the averaging distance, from the figures campaign's digests (their /timeseries_blocks), and the distance a
given standard error needs against the paper's 270 d1: one row per cell (shape, speed, depth, bed) and quantity.

For every replica: the block means inside its averaging window (drag.skip_start to distance - skip_end); for a
window of the first L metres of it, the batch-means standard error (8 batches, each much longer than the force's
correlation time d1 / V). Fitting SE(L) = a L^-1/2 per cell, pooled over its seeds, gives the distance needed
for a target error. Where 3 or more seeds share a cell, the seed-to-seed standard deviation of
the full-window means is written beside it, the independent check of the batch-means error.

Per speed (drag-length-by-speed.csv, pooled over shapes, depths and seeds): the median length a 1 % error needs,
and what a window cut to its first half would do: its bias against the full window (the forces' drift along the
drag, the only bias a shorter drag can have once the start-up transient is skipped), as a mean over replicas
with its standard error, in % of the mean drag and in N of lift. Along the travel (drag-along-travel.csv, .png):
the drag in 10 bins of the whole travel over each replica's window mean, averaged over the replicas of a speed
range, which shows where that drift is.
    /usr/bin/python3 results/accuracy/drag_length.py
        -> results/accuracy/drag-length{,-by-speed}.csv, drag-length.png, drag-along-travel.{csv,png}
"""
import glob
import os
import sys
import tomllib
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "python"))
import h5py  # noqa: E402
import numpy as np  # noqa: E402

BATCHES = 8
FRACTIONS = (0.25, 0.375, 0.5, 0.75, 1.0)  # of the window
TARGET = 0.01  # a 1 % standard error of the mean drag


def replica(path):
    with h5py.File(path, "r") as f:
        if "timeseries_blocks" not in f:
            return None
        cfg = tomllib.loads(f["config"][()].decode())
        s = f["summary"].attrs
        d = f["timeseries_blocks"]
        cols = {c: d[:, i].astype(float) for i, c in enumerate(d.attrs["columns"])}
        shape = s["shape"].decode() if isinstance(s["shape"], bytes) else str(s["shape"])
        return {"shape": shape, "speed": float(s["speed"]), "depth": float(s["depth_nominal"]),
                "grains": int(s["grains"]), "seed": int(s["seed"]), "cols": cols,
                "start": cfg["intruder"]["start_x"] + cfg["drag"]["skip_start"],
                "start_x": cfg["intruder"]["start_x"], "cfg_skip_end": cfg["drag"]["skip_end"],
                "end": cfg["intruder"]["start_x"] + cfg["drag"]["distance"] - cfg["drag"]["skip_end"],
                "drag_mean": float(s["drag_mean"]), "lift_mean": float(s["lift_mean"])}


def batch_se(values):
    n = len(values) // BATCHES * BATCHES
    if n < BATCHES:
        return np.nan
    b = values[:n].reshape(BATCHES, -1).mean(axis=1)
    return b.std(ddof=1) / np.sqrt(BATCHES)


def main(digests):
    reps = [r for r in (replica(p) for p in sorted(glob.glob(os.path.join(digests, "r*.h5")))) if r]
    by_cell = defaultdict(list)
    cells = defaultdict(list)
    for r in reps:
        x = r["cols"]["x"]
        inside = (x >= r["start"]) & (x <= r["end"])
        length = r["end"] - r["start"]
        for q in ("drag", "lift"):
            v = r["cols"][q][inside]
            for f in FRACTIONS:
                k = max(BATCHES, int(round(f * len(v))))
                by_cell[(r["shape"], r["speed"], r["depth"], r["grains"], q)].append(
                    (f * length, batch_se(v[:k]), r["drag_mean"]))
        cells[(r["shape"], r["speed"], r["depth"], r["grains"])].append(r)
    rows = []
    half = defaultdict(lambda: {"drag": [], "lift": []})  # speed -> the first half's bias, per replica
    for r in reps:
        x = r["cols"]["x"]
        inside = (x >= r["start"]) & (x <= r["end"])
        for q in ("drag", "lift"):
            v = r["cols"][q][inside]
            bias = v[: len(v) // 2].mean() - v.mean()
            half[r["speed"]][q].append(100 * bias / r["drag_mean"] if q == "drag" else bias)
    for (shape, speed, depth, grains, q), pts in sorted(by_cell.items()):
        L = np.array([p[0] for p in pts])
        se = np.array([p[1] for p in pts])
        drag = np.array([p[2] for p in pts])
        ok = np.isfinite(se) & (se > 0)
        # SE = a / sqrt(L): log a is the mean of log(se sqrt(L)), the least-squares fit in log space at slope -1/2.
        a = np.exp(np.mean(np.log(se[ok] * np.sqrt(L[ok])))) if ok.any() else np.nan
        full = L.max()
        target = TARGET * np.mean(drag)  # drag's 1 % for both: lift crosses zero
        rows.append({"shape": shape, "speed": speed, "depth": depth, "grains": grains, "quantity": q,
                     "replicas": int(ok.sum() // len(FRACTIONS)),
                     "window_m": full, "se_full_window": a / np.sqrt(full),
                     "length_for_1pct_of_drag_m": (a / target) ** 2,
                     "seed_sd_full_window": seed_sd(cells[(shape, speed, depth, grains)], q)})
    out = write_csv("drag-length.csv", "the drag length from results/paper/figures/digests (drag_length.py); lengths "
                    "in m of travel, errors in N; seed_sd_full_window: the seeds' standard deviation of the "
                    "full-window mean, over cells with >= 3 seeds (nan: fewer)", rows)
    by_speed = speed_rows(rows, half)
    write_csv("drag-length-by-speed.csv", "per speed, pooled over shapes, depths and seeds of "
              "results/paper/figures/digests (drag_length.py): the median (min, max over cells) travel a 1 % error "
              "of a replica's mean drag needs, the median error over the paper's window (% of the drag), and the "
              "bias of the window's first half against the whole window (mean over replicas +- its standard "
              "error; drag in % of the drag, lift in N)", by_speed)
    plot(rows, by_cell, by_speed)
    along_travel(reps)
    print(f"drag_length: {len(reps)} replicas, {len(rows)} rows -> {out}")


def mean_se(values):
    v = np.asarray(values, dtype=float)
    return float(v.mean()), float(v.std(ddof=1) / np.sqrt(len(v))) if len(v) > 1 else float("nan")


def speed_rows(rows, half):
    out = []
    for speed in sorted(half):
        drag = [r for r in rows if r["speed"] == speed and r["quantity"] == "drag"]
        lengths = [r["length_for_1pct_of_drag_m"] for r in drag]
        windows = [r["window_m"] for r in drag]
        db, dbse = mean_se(half[speed]["drag"])
        lb, lbse = mean_se(half[speed]["lift"])
        out.append({"speed": speed, "replicas": len(half[speed]["drag"]), "cells": len(drag),
                    "window_m": float(np.median(windows)),
                    "length_for_1pct_median_m": float(np.median(lengths)),
                    "length_for_1pct_min_m": float(np.min(lengths)), "length_for_1pct_max_m": float(np.max(lengths)),
                    "replica_error_full_window_pct": float(np.median([np.sqrt(L / w) for L, w in zip(lengths, windows)])),
                    "half_window_drag_bias_pct": db, "half_window_drag_bias_se_pct": dbse,
                    "half_window_lift_bias_N": lb, "half_window_lift_bias_se_N": lbse})
    return out


def write_csv(name, comment, rows):
    """results/accuracy/NAME, atomically: the comment line, a header of rows[0]'s keys, one line per row."""
    out = os.path.join(HERE, name)
    names = list(rows[0]) if rows else []
    with open(out + ".tmp", "w") as fh:
        fh.write(f"# {comment}\n")
        fh.write(",".join(names) + "\n")
        for r in rows:
            fh.write(",".join(f"{r[n]:.6g}" if isinstance(r[n], float) else str(r[n]) for n in names) + "\n")
    os.replace(out + ".tmp", out)
    return out


RANGES = [("V < 0.7 m/s", 0.0, 0.7), ("0.7 <= V < 2 m/s", 0.7, 2.0), ("V >= 2 m/s", 2.0, 10.0)]
TRAVEL_BINS = 10


def along_travel(reps):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rows = []
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for label, lo, hi in RANGES:
        mine = [r for r in reps if lo <= r["speed"] < hi]
        if not mine:
            continue
        travel = mine[0]["end"] + mine[0]["cfg_skip_end"] - mine[0]["start_x"]
        edges = np.linspace(0.0, travel, TRAVEL_BINS + 1)
        prof = np.array([[r["cols"]["drag"][(r["cols"]["x"] - r["start_x"] >= edges[i]) &
                                            (r["cols"]["x"] - r["start_x"] < edges[i + 1])].mean() / r["drag_mean"]
                          for i in range(TRAVEL_BINS)] for r in mine])
        mean, se = prof.mean(axis=0), prof.std(axis=0, ddof=1) / np.sqrt(len(mine))
        centres = 0.5 * (edges[1:] + edges[:-1])
        for c, m, s in zip(centres, mean, se):
            rows.append((label, len(mine), c, m, s))
        ax.errorbar(centres * 100, mean, yerr=se, fmt="o-", ms=4, capsize=2, label=f"{label} ({len(mine)} replicas)")
        ax.axvspan(0, (mine[0]["start"] - mine[0]["start_x"]) * 100, color="0.9", zorder=0)
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xlabel("intruder travel (cm); grey: skipped start")
    ax.set_ylabel("drag / the replica's window mean")
    ax.set_title("the drag along the drag (figures campaign, every shape and depth)", fontsize=9)
    ax.set_ylim(0.85, 1.15)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    path = os.path.join(HERE, "drag-along-travel.png")
    fig.savefig(path + ".tmp.png", dpi=120, bbox_inches="tight")
    os.replace(path + ".tmp.png", path)
    out = os.path.join(HERE, "drag-along-travel.csv")
    with open(out + ".tmp", "w") as fh:
        fh.write("# the drag in 10 bins of the travel over each replica's window mean, mean over the replicas of a "
                 "speed range +- its standard error (drag_length.py); travel in m from the start\n")
        fh.write("speeds,replicas,travel_m,drag_over_window_mean,se\n")
        for label, n, c, m, s in rows:
            fh.write(f"{label},{n},{c:.4g},{m:.5g},{s:.3g}\n")
    os.replace(out + ".tmp", out)


def seed_sd(reps, q):
    return float(np.std([r[f"{q}_mean"] for r in reps], ddof=1)) if len(reps) >= 3 else float("nan")


def plot(rows, by_cell, by_speed):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker  # noqa: F401
    fig, axes = plt.subplots(1, 3, figsize=(19, 4.6), gridspec_kw={"wspace": 0.3})
    for ax, q in zip(axes[:2], ("drag", "lift")):
        for (shape, speed, depth, grains, qq), pts in sorted(by_cell.items()):
            if qq != q:
                continue
            L = np.array([p[0] for p in pts])
            se = np.array([p[1] for p in pts])
            ax.loglog(L * 100, se, ".", ms=3, color=plt.cm.viridis(speed / 3.1))
        for r in rows:
            if r["quantity"] == q and np.isfinite(r["se_full_window"]):
                Ls = np.linspace(0.1, r["window_m"], 20)
                ax.loglog(Ls * 100, r["se_full_window"] * np.sqrt(r["window_m"] / Ls), "-", lw=0.8,
                          color=plt.cm.viridis(r["speed"] / 3.1))
        ax.set_xlabel("averaging length L (cm of travel)")
        ax.set_ylabel(f"standard error of a replica's mean {q} (N)")
        ax.grid(alpha=0.3, which="both")
        ax.set_title(f"{q}: batch-means error against L (lines: a/√L per cell)", fontsize=9)
        ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    sm = plt.cm.ScalarMappable(cmap="viridis", norm=matplotlib.colors.Normalize(0, 310))
    fig.colorbar(sm, ax=axes[1], label="V (cm/s)", pad=0.02)
    ax = axes[2]
    v = np.array([r["speed"] for r in by_speed]) * 100
    med = np.array([r["length_for_1pct_median_m"] for r in by_speed])
    lo = med - np.array([r["length_for_1pct_min_m"] for r in by_speed])
    hi = np.array([r["length_for_1pct_max_m"] for r in by_speed]) - med
    ax.errorbar(v, med, yerr=[lo, hi], fmt="o", ms=4, capsize=2, label="travel for a 1 % drag error (median, range)")
    window = by_speed[0]["window_m"]
    ax.axhline(window, color="k", ls="--", lw=1, label=f"the paper's window ({window * 100:.1f} cm)")
    ax.set_yscale("log")
    ax.set_xlabel("V (cm/s)")
    ax.set_ylabel("averaging length (m of travel)")
    ax.set_title("per speed: a replica's averaging length for 1 %", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="upper left")
    path = os.path.join(HERE, "drag-length.png")
    fig.savefig(path + ".tmp.png", dpi=120, bbox_inches="tight")
    os.replace(path + ".tmp.png", path)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "results", "paper", "figures", "digests"))
