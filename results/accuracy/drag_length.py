#!/usr/bin/python3
"""The drag length (issue 9, "the other knobs"): how the standard error of a replica's mean drag and lift falls
with the averaging distance, from the figures campaign's digests (their /timeseries_blocks), and the distance a
given standard error needs against the paper's 270 d1: one row per cell (shape, speed, depth, bed) and quantity.

For every replica: the block means inside its averaging window (drag.skip_start to distance - skip_end); for a
window of the first L metres of it, the batch-means standard error (8 batches, each much longer than the force's
correlation time d1 / V). Fitting SE(L) = a L^-1/2 per cell, pooled over its seeds, gives the distance needed
for a target error. Where 3 or more seeds share a cell, the seed-to-seed standard deviation of
the full-window means is written beside it, the independent check of the batch-means error.
    /usr/bin/python3 results/accuracy/drag_length.py     -> results/accuracy/drag-length.{csv,png}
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
    out = os.path.join(HERE, "drag-length.csv")
    with open(out + ".tmp", "w") as fh:
        names = list(rows[0]) if rows else []
        fh.write("# the drag length from results/paper/figures/digests (drag_length.py); lengths in m of travel, "
                 "errors in N; seed_sd_full_window: the seeds' standard deviation of the full-window mean, over "
                 "cells with >= 3 seeds (nan: fewer)\n")
        fh.write(",".join(names) + "\n")
        for r in rows:
            fh.write(",".join(f"{r[n]:.6g}" if isinstance(r[n], float) else str(r[n]) for n in names) + "\n")
    os.replace(out + ".tmp", out)
    plot(rows, by_cell)
    print(f"drag_length: {len(reps)} replicas, {len(rows)} rows -> {out}")


def seed_sd(reps, q):
    return float(np.std([r[f"{q}_mean"] for r in reps], ddof=1)) if len(reps) >= 3 else float("nan")


def plot(rows, by_cell):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.ticker  # noqa: F401
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.6), gridspec_kw={"wspace": 0.3})
    for ax, q in zip(axes, ("drag", "lift")):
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
    fig.colorbar(sm, ax=axes, label="V (cm/s)")
    path = os.path.join(HERE, "drag-length.png")
    fig.savefig(path + ".tmp.png", dpi=120, bbox_inches="tight")
    os.replace(path + ".tmp.png", path)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "results", "paper", "figures", "digests"))
