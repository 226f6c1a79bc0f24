#!/usr/bin/python3
"""The snapshot runs behind figs. 1, 16 and 19: seed 1 of the figures sweep's cells, each dragged only as far as
its frame (the trajectory up to a time does not depend on the drag length) with `snapshots.times` set, from the
sweep's own bed when runs/figures holds it (the same bits), otherwise settled anew by the run. Each frame is kept
compact in results/paper/snapshots/<panel>.h5: the grains' x, y, radius (float32, cropped around the intruder
except fig. 1's whole bed) and, as attributes, the intruder's shape, position and radius, the surface, the
container's width, the frame's time, speed and depth; figures.py draws them.
    /usr/bin/python3 results/paper/snapshots.py [PANEL ...]     (default: every panel not made yet)
"""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "python"))
import h5py  # noqa: E402
import numpy as np  # noqa: E402

from graindrag.files import load_replica  # noqa: E402

GRAINDRAG = os.environ.get("GRAINDRAG", os.path.join(ROOT, "build", "graindrag"))
SWEEP = os.path.join(ROOT, "runs", "figures")
TRAVEL = 0.40  # m: the frame is taken with the intruder 40 cm from its start, mid-way along its 81 cm
# panel: (depth m, speed m/s, half-width of the kept window m or None for the whole bed); all circles, seed 1.
PANELS = {
    "fig19a": (0.0375, 0.103, 0.25), "fig19b": (0.0375, 0.618, 0.25),
    "fig19c": (0.0375, 1.03, 0.25), "fig19d": (0.0375, 1.648, 0.25),
    "fig01-bed": (0.0375, 1.03, None),
    "fig16": (0.15, 2.472, 0.1),
}


def sweep_bed(depth):
    """The figures sweep's settled bed of seed 1, circle, this depth on the 31276-grain bed, if it exists."""
    manifest = os.path.join(SWEEP, "manifest.tsv")
    if not os.path.exists(manifest):
        return None
    with open(manifest) as fh:
        header = next(line for line in fh if line.startswith("#replica")).lstrip("#").rstrip("\n").split("\t")
        fh.seek(0)
        for line in fh:
            if line.startswith("replica\t"):
                r = dict(zip(header, line.rstrip("\n").split("\t")))
                if (r["seed"] == "1" and r["shape"] == "circle" and r["bed.grains"] == "31276"
                        and np.isclose(float(r["depth"]), depth)):
                    path = os.path.join(SWEEP, "beds", r["bed"] + ".h5")
                    return path if os.path.exists(path) else None
    return None


def make(panel, out_dir):
    depth, speed, half = PANELS[panel]
    time = TRAVEL / speed
    with tempfile.TemporaryDirectory() as tmp:
        result = os.path.join(tmp, "r.h5")
        cmd = [GRAINDRAG, "run", os.path.join(ROOT, "config", "default.toml"), "--set", "seed=1",
               "--set", "intruder.shape=circle", "--set", f"intruder.depth={depth}", "--set", f"drag.speed={speed}",
               "--set", f"drag.distance={TRAVEL + 0.01}", "--set", "drag.precision=double",  # the sweep's FP64
               "--set", f"snapshots.times=[{time!r}]", "--out", result]
        bed = sweep_bed(depth)
        subprocess.run(cmd + (["--bed", bed] if bed else []), check=True)
        rep = load_replica(result)
        s = rep.snapshots[0]
        ix, iy = rep.intruder_at(s.time)
        keep = np.ones(len(s.x), bool) if half is None else (np.abs(s.x - ix) < half) & (np.abs(s.y - iy) < half)
        target = os.path.join(out_dir, panel + ".h5")
        with h5py.File(target + ".tmp", "w") as h:
            for name, v in (("x", s.x), ("y", s.y), ("radius", s.radius)):
                h.create_dataset(name, data=v[keep].astype(np.float32), compression="gzip")
                h[name].attrs["unit"] = np.bytes_("m")  # H5MD: a fixed-length string
            attrs = {"shape": rep.shape, "intruder_x": ix, "intruder_y": iy, "intruder_radius": rep.intruder_radius,
                     "surface": rep.summary["surface_height"], "width": rep.config.get("bed.width", 1.0),
                     "grains": int(rep.summary["grains"]), "time": s.time, "speed": speed, "depth": depth,
                     "bed": os.path.basename(bed) if bed else "settled by the run"}
            h.attrs.update(attrs)
        os.replace(target + ".tmp", target)
        print(f"snapshots: {panel} ({keep.sum()} grains kept) -> {target}")


def main(panels):
    out_dir = os.path.join(HERE, "snapshots")
    os.makedirs(out_dir, exist_ok=True)
    for p in panels or [p for p in PANELS if not os.path.exists(os.path.join(out_dir, p + ".h5"))]:
        if p not in PANELS:
            sys.exit(f"snapshots: unknown panel {p!r} (one of {', '.join(PANELS)})")
        make(p, out_dir)


if __name__ == "__main__":
    main(sys.argv[1:])
