#!/usr/bin/python3
"""What a coarser step, sleeping grains or a looser rest criterion do to the settling (issue 9, section 2): its cost
and the packing it produces.

Each seed's 31276-grain bed (config/default.toml, the circle at D = 7.5 cm held in it) is settled at the paper's
step and with the settings below, to the same rest criterion, and compared: the settling's simulated time, steps and
wall time, the surface height, the packing fraction of the bulk (the disks' area in the band 5 cm above the floor
to 5 cm below the surface, clear of the side walls and the intruder), and the contacts per grain there. The rows
go to results/accuracy/settling.csv (atomic, resumable: rows already there are skipped); the beds stay in
runs/accuracy/settling/.

    GRAINDRAG=build/graindrag /usr/bin/python3 results/accuracy/settling.py run --settings x1,x2,x2-cap,x4-cap,sleep,sleep-d1,ke-only --seeds 1-5
    /usr/bin/python3 results/accuracy/settling.py table      # the comparison, paired by seed, as markdown
"""
import argparse
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "python"))
import graindrag  # noqa: E402
from campaign import CONFIG, read_csv, seeds_of, write_csv  # noqa: E402
from campaign import graindrag as binary  # noqa: E402

TABLE = os.path.join(HERE, "settling.csv")
FIELDS = ["setting", "seed", "dt", "settle_time", "steps", "wall_seconds", "surface_height", "packing_fraction",
          "contacts_per_grain", "commit"]
PAPER_DT = 1.749e-05
# Setting -> its --set overrides. x2-cap: twice the step with the slip cap removing twice the fraction of a
# contact's slip per step, i.e. the same per unit time as the paper's (the settling's twin of the drag's ct-x2).
SETTINGS = {"x1": [], "x2": [f"time.dt={2 * PAPER_DT:.6g}"],
            "x2-cap": [f"time.dt={2 * PAPER_DT:.6g}", "friction.cap_fraction=0.4"],
            "x4-cap": [f"time.dt={4 * PAPER_DT:.6g}", "friction.cap_fraction=0.8"],
            # Sleeping grains while the bed settles, at the paper's step, with the [sleep] defaults.
            "sleep": ["settle.sleep=true"],
            # The same with a grain allowed to move only 1 um (not 10) in its window to fall asleep.
            "sleep-d1": ["settle.sleep=true", "sleep.distance=1e-6"],
            # The paper's rest criterion alone: kinetic energy per grain below 1e-10 J, no speed tests.
            "ke-only": ["settle.median_speed=1", "settle.max_speed=100"]}
MARGIN = 0.05  # m: the band's distance from the floor, the surface, the side walls and the intruder's centre


def bulk(bed):
    """Packing fraction and contacts per grain of the band clear of the boundaries."""
    g, top = bed.grains, bed.settle["surface_height"]
    x, y, r = g["x"], g["y"], g["radius"]
    width = float(bed.config["bed.width"])
    lo, hi = MARGIN, top - MARGIN
    ix, iy = bed.intruder["x"], bed.intruder["y"]
    # The band's area, less the disc kept clear around the intruder (area fractions by a fine grid).
    gx, gy = np.meshgrid(np.linspace(MARGIN, width - MARGIN, 800), np.linspace(lo, hi, 800))
    clear = np.hypot(gx - ix, gy - iy) > 2 * MARGIN
    area = (width - 2 * MARGIN) * (hi - lo) * clear.mean()
    inside = (y > lo) & (y < hi) & (x > MARGIN) & (x < width - MARGIN) & (np.hypot(x - ix, y - iy) > 2 * MARGIN)
    phi = np.sum(np.pi * r[inside] ** 2) / area
    # Contacts: overlapping pairs, by cells as wide as the largest grain (every pair once, brute force within).
    h = 2 * r.max()
    cx, cy = (x // h).astype(np.int64), (y // h).astype(np.int64)
    cells = {}
    for i, key in enumerate(zip(cx.tolist(), cy.tolist())):
        cells.setdefault(key, []).append(i)
    cells = {k: np.array(v) for k, v in cells.items()}
    contacts = np.zeros(len(x), dtype=np.int64)
    for (i, j), a in cells.items():
        for di, dj in ((0, 0), (1, -1), (1, 0), (1, 1), (0, 1)):
            b = cells.get((i + di, j + dj))
            if b is None:
                continue
            touch = np.hypot(x[a][:, None] - x[b][None, :], y[a][:, None] - y[b][None, :]) < \
                r[a][:, None] + r[b][None, :]
            if di == 0 and dj == 0:
                touch = np.triu(touch, 1)
            ia, ib = np.nonzero(touch)
            np.add.at(contacts, a[ia], 1)
            np.add.at(contacts, b[ib], 1)
    return phi, contacts[inside].mean()


def commit_of(path):
    import h5py
    with h5py.File(path, "r") as f:
        c = f["provenance"].attrs["commit"]
        return c.decode() if isinstance(c, bytes) else c


def read_rows():
    return read_csv(TABLE)


def write_rows(rows):
    rows.sort(key=lambda r: (list(SETTINGS).index(r["setting"]), int(r["seed"])))
    write_csv(TABLE, FIELDS, rows)


def cmd_run(args):
    work = os.path.join(args.work, "settling")
    os.makedirs(work, exist_ok=True)
    for seed in seeds_of(args.seeds):
        for setting in args.settings.split(","):
            rows = read_rows()
            if any(r["setting"] == setting and int(r["seed"]) == seed for r in rows):
                continue
            out = os.path.join(work, f"bed-{setting}-s{seed}.h5")
            cmd = [binary(), "settle", os.path.join(CONFIG, "default.toml"), "--threads", "1", "--out", out,
                   "--set", f"seed={seed}"]
            for o in SETTINGS[setting]:
                cmd += ["--set", o]
            with open(out + ".log", "w") as log:
                subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, check=True)
            bed = graindrag.load_bed(out)
            phi, z = bulk(bed)
            s = bed.settle
            rows.append({"setting": setting, "seed": seed, "dt": bed.config["time.dt"], "settle_time": s["time"],
                         "steps": s["steps"], "wall_seconds": s["wall_seconds"],
                         "surface_height": s["surface_height"], "packing_fraction": phi, "contacts_per_grain": z,
                         "commit": commit_of(out)})
            write_rows(rows)
            print(f"settle {setting} seed {seed}: {s['time']:.3f} s simulated, {s['wall_seconds']:.0f} s wall, "
                  f"surface {s['surface_height']:.5f} m, phi {phi:.4f}, z {z:.3f}", flush=True)


def cmd_table(_args):
    rows = read_rows()
    by = {}
    for r in rows:
        by.setdefault(r["setting"], {})[int(r["seed"])] = r
    ref = by.get("x1", {})
    print("| setting | seeds | settling time (s) | steps | steps vs paper's step | wall (s) | wall vs paper's step | "
          "surface shift (mm) | packing fraction shift | contacts per grain shift |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for setting, seeds in sorted(by.items(), key=lambda kv: list(SETTINGS).index(kv[0])):
        paired = sorted(set(seeds) & set(ref))
        if not paired:
            continue

        def stat(key, scale=1.0):
            d = np.array([(float(seeds[s][key]) - float(ref[s][key])) * scale for s in paired])
            se = d.std(ddof=1) / np.sqrt(len(d)) if len(d) > 1 else float("nan")
            return f"{d.mean():+.4g} ± {se:.2g}"

        mean = lambda key: np.mean([float(seeds[s][key]) for s in paired])  # noqa: E731
        fewer = sum(float(ref[s]["steps"]) for s in paired) / sum(float(seeds[s]["steps"]) for s in paired)
        ratio = sum(float(ref[s]["wall_seconds"]) for s in paired) / sum(float(seeds[s]["wall_seconds"])
                                                                         for s in paired)
        print(f"| {setting} | {len(paired)} | {mean('settle_time'):.3f} | {mean('steps'):.0f} | {fewer:.2f}x | "
              f"{mean('wall_seconds'):.0f} | "
              f"{ratio:.2f}x | {stat('surface_height', 1e3)} | {stat('packing_fraction')} | "
              f"{stat('contacts_per_grain')} |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("--settings", default=",".join(SETTINGS))
    r.add_argument("--seeds", default="1-5")
    r.add_argument("--work", default=os.path.join(ROOT, "runs", "accuracy"))
    sub.add_parser("table")
    args = ap.parse_args()
    {"run": cmd_run, "table": cmd_table}[args.cmd](args)


if __name__ == "__main__":
    main()
