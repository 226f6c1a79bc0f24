#!/usr/bin/python3
"""After a slice of campaign NAME (figures, drag-size): a digest (python/graindrag/digest.py) of every finished
result of runs/NAME that results/paper/NAME/digests does not hold yet, fields kept for the cells whose fields the paper
draws (the velocity field and packing around the circle at V = 268 cm/s, D = 15 cm) and the time series of the
replicas whose series it draws (fig. 2: seed 1, circle, D = 3.75 cm, V = 10.3, 103, 206, 309 cm/s); then the table
results/paper-figures.{csv,h5}, the figures and REPRODUCTION.md rebuilt from what is committed (rebuild.sh).
    /usr/bin/python3 results/paper/collect.py [NAME]
"""
import glob
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "python"))
import h5py  # noqa: E402
from graindrag.digest import make_digest  # noqa: E402

# (shape, speed m/s, depth m) of the cells whose fields a figure shows, every seed's.
FIELD_CELLS = [("circle", 2.678, 0.15)]
# (shape, speed m/s, depth m) of the replicas of seed 1 whose time series a figure shows.
SERIES_CELLS = [("circle", v, 0.0375) for v in (0.103, 1.03, 2.06, 3.09)]


def matches(path, cells, seed=None):
    with h5py.File(path, "r") as f:
        s = f["summary"].attrs
        shape = s["shape"].decode() if isinstance(s["shape"], bytes) else str(s["shape"])
        if seed is not None and int(s["seed"]) != seed:
            return False
        return any(shape == c and abs(s["speed"] - v) < 1e-9 and abs(s["depth_nominal"] - d) < 1e-9
                   for c, v, d in cells)


def main(name):
    sweep_dir = os.path.join(ROOT, "runs", name)
    out = os.path.join(HERE, name, "digests")
    os.makedirs(out, exist_ok=True)
    made = 0
    for result in sorted(glob.glob(os.path.join(sweep_dir, "results", "r*.h5"))):
        target = os.path.join(out, os.path.basename(result))
        if not os.path.exists(target):
            make_digest(result, target, fields=matches(result, FIELD_CELLS),
                        timeseries=matches(result, SERIES_CELLS, seed=1))
            made += 1
    print(f"collect: {made} new digests, {len(glob.glob(os.path.join(out, 'r*.h5')))} in all")
    subprocess.run(["sh", os.path.join(HERE, "rebuild.sh")], check=True)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "figures")
