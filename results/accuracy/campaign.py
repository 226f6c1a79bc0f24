#!/usr/bin/python3
"""The accuracy campaign of docs/accuracy.md: every setting of every knob against the paper-fidelity reference,
paired on the same settled beds, at the six reference points.

    /usr/bin/python3 results/accuracy/campaign.py run --settings reference,sleep --seeds 1-10 --jobs 1
    /usr/bin/python3 results/accuracy/campaign.py timing --settings sleep-a100   # quiet machine: speed-ups
    /usr/bin/python3 results/accuracy/campaign.py table          # results/accuracy-vs-speed.{csv,png}

`run` is resumable: each finished replica appends one row to results/accuracy/replicas.csv (rewritten
atomically), and rows already there are skipped. Beds and replica files live in --work (runs/accuracy by
default, not committed: a bed is regenerated bit for bit from its seed). Commit replicas.csv as it grows.
"""
import argparse
import csv
import fcntl
import os
import subprocess
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HERE = os.path.join(ROOT, "results", "accuracy")
REPLICAS = os.path.join(HERE, "replicas.csv")
TIMING = os.path.join(HERE, "timing.csv")
# The presets the points start from (GRAINDRAG_CONFIG: those of the build GRAINDRAG was made from).
CONFIG = os.environ.get("GRAINDRAG_CONFIG", os.path.join(ROOT, "config"))

# The reference points of issue 9, section 3: (name, base config, shape, depth m, speed m/s).
POINTS = [
    ("circle-D7.5-V0.206", "default.toml", "circle", 0.075, 0.206),
    ("circle-D7.5-V1.03", "default.toml", "circle", 0.075, 1.03),
    ("circle-D7.5-V3.09", "default.toml", "circle", 0.075, 3.09),
    ("half-D7.5-V0.618", "default.toml", "half-circle", 0.075, 0.618),
    ("circle-D30-V0.206", "deep.toml", "circle", 0.30, 0.206),
    ("circle-D30-V2.47", "deep.toml", "circle", 0.30, 2.47),
]

# Settings: name -> (knob, value shown in the chart, --set overrides of the drag on top of the point's).
# The reference is the paper's model at full fidelity: every grain awake.
SETTINGS = {
    "reference": ("reference", "fidelity", ["sleep.enabled=false"]),
}
# Sleeping grains: window 0.02 s, still distance 10 um and margin 0.05 m throughout; the wake threshold and the
# time constant of the mean force it compares vary. "instant" compares the force of the step itself (the
# first design; its rows were made by 012c0c0, before the mean existed, whose test was exactly that).
# "-i1000": a sleeper also wakes when the force of one step has changed by m 1000 m/s^2 (from af4ed06+1 on;
# without the suffix, the rows were made before that key existed, when no such test was made: impact 1e12).
# "-m10": a 10 cm margin around the intruder instead of 5.
for label, wake, tau, impact, margin in [("sleep-a200-instant", 200, 1.749e-5, 1e12, 0.05),
                                         ("sleep-a100", 100, 2e-3, 1e12, 0.05), ("sleep-a50", 50, 2e-3, 1e12, 0.05),
                                         ("sleep-a100-i1000", 100, 2e-3, 1e3, 0.05),
                                         ("sleep-a100-i200", 100, 2e-3, 200, 0.05),
                                         ("sleep-a100-i200-m10", 100, 2e-3, 200, 0.10)]:
    SETTINGS[label] = ("sleep", f"wake {wake:g} m/s^2, mean over {tau:g} s, impact {impact:g} m/s^2"
                       + (f", margin {margin * 100:g} cm" if margin != 0.05 else ""),
                       ["sleep.enabled=true", "sleep.window=0.02", f"sleep.intruder_margin={margin:g}",
                        "sleep.distance=1e-05", f"sleep.wake_acceleration={wake:g}", f"sleep.force_time={tau:g}",
                        f"sleep.impact_acceleration={impact:g}"])

# The time step of the drag phase as a multiple of the paper's (the bed is settled at the paper's dt either way);
# 0.5 measures how far the reference itself is from the small-step limit.
for factor in (0.5, 1.5, 2, 3, 4):
    SETTINGS[f"dt-x{factor:g}"] = ("time step", f"{factor:g} dt", [f"drag.dt_factor={factor:g}"])

# The same at a fixed regularisation: drag.cap_time = the paper's dt / 0.2, so the slip cap removes 0.2 of a slip
# per paper step whatever the step; the difference to the reference is then the integration's alone. Above the
# paper's step the cap's fraction eta = dt / cap_time grows with it (0.3 at 1.5, 0.4 at 2): the cost-saving side.
for factor in (0.5, 0.25, 1.5, 2):
    SETTINGS[f"ct-x{factor:g}"] = ("time step, fixed slip cap", f"{factor:g} dt at cap_time = dt/0.2",
                                   [f"drag.dt_factor={factor:g}", "drag.cap_time=8.745e-05"])

# Twice the paper's step with the small slip decaying per unit time as in the reference: one step of the cap
# multiplies a lone contact's slip by (1 - dt / cap_time), the paper's step by 0.8, so two paper steps by 0.64, and
# 2 dt / cap_time = 0.36 (eta) instead of ct-x2's 0.4, whose decay per unit time is 14 % faster than the reference's.
SETTINGS["ct-x2-decay"] = ("time step, fixed slip cap", "2 dt at the reference's slip decay (eta = 0.36)",
                           ["drag.dt_factor=2", f"drag.cap_time={2 * 1.749e-5 / (1 - 0.8 ** 2):.6g}"])

# The regularisation at the paper's step (the other open question of the reference): the drag's slip cap as
# eta = dt / cap_time of 0.1 (the regularisation's slip speed doubled) and 0.4 (halved, towards the sign law).
for eta in (0.1, 0.4):
    SETTINGS[f"eta-{eta:g}"] = ("slip cap at the paper's step", f"eta = {eta:g}",
                                [f"drag.cap_time={1.749e-5 / eta:.6g}"])

# The drag's grain-grain pairs in float from cell-relative positions (drag.precision; docs/accuracy.md, "The eighth
# session"): a drag key, so paired on the reference's beds.
SETTINGS["float"] = ("float arithmetic", "the drag's pairs in float", ["drag.precision=float"])

# Shared beds (docs/model.md, "Shared beds"): the seed's bed settled once without an intruder, the point's intruder
# placed into it and the bed settled again around it. Not paired with the reference's bed (another bed of the same
# seed): the bias is the mean over seeds of independent differences, its standard error their scatter.
SETTINGS["shared-bed"] = ("shared bed", "one bed per seed, intruder placed", ["bed.shared=true"])

# A smaller scene (issue 9): the 7.5 cm points on half the bed (15638 grains, its surface ~14.6 cm up, 7 cm of bed
# under the intruder's centre instead of 22). Its own beds, so not paired either.
SETTINGS["half-bed"] = ("scene size", "half the bed's grains", ["bed.grains=15638"])

# The settling at twice the paper's step with the slip cap's fraction doubled, so that its regularisation per unit
# time is the paper's (results/accuracy/settling.py: the packing it gives is the paper step's within 5 seeds'
# errors); the drag from those beds at the paper's step and regularisation. Its own beds, so not paired.
SETTINGS["settle-x2-cap"] = ("settling step", "2 dt settling, slip cap 0.4",
                             ["time.dt=3.498e-05", "friction.cap_fraction=0.4", "drag.dt_factor=0.5",
                              "drag.cap_time=8.745e-05"])

# The setting the shipped defaults are (config/default.toml and the sweep presets built on it): the fastest one
# the criterion of docs/accuracy.md accepts (the float pairs, ninth session), or the reference while none is. tables.py reports it as the knob
# "default"; tests/check_default_setting.py checks that default.toml is fidelity.toml with its overrides.
DEFAULT = "float"

FIELDS = ["setting", "point", "seed", "drag_mean", "drag_sem", "lift_mean", "lift_sem", "lift_top_mean",
          "lift_bottom_mean", "contacts_mean", "awake_fraction_mean", "steps", "grains", "drag_wall_seconds",
          "settle_wall_seconds", "relax_wall_seconds", "commit"]
SUMMARY = ["drag_mean", "drag_sem", "lift_mean", "lift_sem", "lift_top_mean", "lift_bottom_mean", "contacts_mean",
           "steps", "grains"]

lock = threading.Lock()


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_csv(path, fields, rows):
    """Atomically: a temporary file beside it, flushed to disk, renamed over it."""
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(path), prefix="." + os.path.basename(path) + ".", suffix=".tmp")
    with os.fdopen(fd, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields, lineterminator="\n")
        w.writeheader()
        w.writerows(rows)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def read_rows():
    return read_csv(REPLICAS)


def append_row(row):
    # Several campaign processes may append at once: the lock file serialises them across processes too.
    with lock, open(REPLICAS + ".lock", "w") as lk:
        fcntl.flock(lk, fcntl.LOCK_EX)
        rows = read_rows() + [row]
        rows.sort(key=lambda r: (r["setting"], r["point"], int(r["seed"])))
        write_csv(REPLICAS, FIELDS, rows)


def graindrag():
    return os.environ.get("GRAINDRAG", os.path.join(ROOT, "build", "graindrag"))


def fidelity_sets():
    """config/fidelity.toml's keys as --set overrides: every point starts from the paper's model, whatever the
    defaults of its base (default.toml, deep.toml) have become."""
    import tomllib
    with open(os.path.join(CONFIG, "fidelity.toml"), "rb") as f:
        doc = tomllib.load(f)

    def flat(prefix, d):
        for k, v in d.items():
            if isinstance(v, dict):
                yield from flat(f"{prefix}{k}.", v)
            else:
                yield f"{prefix}{k}=" + (("true" if v else "false") if isinstance(v, bool) else
                                         (v if isinstance(v, str) else repr(v)))
    return list(flat("", doc))


def point_sets(point, seed):
    _, base, shape, depth, speed = point
    return base, fidelity_sets() + [f"seed={seed}", f"intruder.shape={shape}", f"intruder.depth={depth}",
                                    f"drag.speed={speed}"]


def run_cmd(cmd, log):
    with open(log, "w") as out:
        r = subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited {r.returncode}; see {log}")


bed_locks = {}


def ensure_bed(work, point, seed, setting):
    """The bed a setting's replica starts from: the reference's, unless the setting changes the bed (its keys
    outside drag and sleep), which then has beds of its own; a shared bed serves every intruder of its seed."""
    base, sets = point_sets(point, seed)
    own = [s for s in SETTINGS[setting][2] if not s.startswith(("drag.", "sleep."))]
    key = f"{base[:-5]}-{point[2]}-D{point[3]}-s{seed}"
    if "bed.shared=true" in own:
        key, sets = f"{base[:-5]}-shared-s{seed}", [f"seed={seed}"]
    key += "".join("-" + s.replace("=", "") for s in own)
    sets = sets + own
    path = os.path.join(work, "beds", key + ".h5")
    with lock:
        bl = bed_locks.setdefault(key, threading.Lock())
    os.makedirs(os.path.join(work, "beds"), exist_ok=True)
    with bl, open(path + ".lock", "w") as lk:
        fcntl.flock(lk, fcntl.LOCK_EX)  # one settle per bed, across processes too
        if not os.path.exists(path):
            os.makedirs(os.path.dirname(path), exist_ok=True)
            cmd = [graindrag(), "settle", os.path.join(CONFIG, base), "--threads", "1", "--out", path]
            for s in sets:
                if not s.startswith("drag."):
                    cmd += ["--set", s]
            run_cmd(cmd, path + ".log")
    return path


def summary_of(path):
    import h5py
    with h5py.File(path, "r") as f:
        s = f["summary"].attrs
        out = {k: float(s[k]) for k in SUMMARY}
        out["drag_wall_seconds"] = float(s["wall_seconds"])
        out["settle_wall_seconds"] = float(f["settle"].attrs["wall_seconds"])
        out["relax_wall_seconds"] = float(f["settle"].attrs.get("relax_wall_seconds", 0.0))
        out["awake_fraction_mean"] = float(s["awake_fraction_mean"]) if "awake_fraction_mean" in s else 1.0
        out["commit"] = f["provenance"].attrs["commit"]
        if isinstance(out["commit"], bytes):
            out["commit"] = out["commit"].decode()
    return out


def one(work, setting, point, seed):
    bed = ensure_bed(work, point, seed, setting)
    base, sets = point_sets(point, seed)
    out = os.path.join(work, "replicas", f"{setting}-{point[0]}-s{seed}.h5")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    cmd = [graindrag(), "run", os.path.join(CONFIG, base), "--bed", bed, "--threads", "1", "--out", out]
    for s in sets + SETTINGS[setting][2]:
        cmd += ["--set", s]
    t0 = time.time()
    run_cmd(cmd, out + ".log")
    row = {"setting": setting, "point": point[0], "seed": seed}
    row.update(summary_of(out))
    append_row(row)
    print(f"{setting} {point[0]} seed {seed}: drag {row['drag_mean']:.4f} lift {row['lift_mean']:.4f} "
          f"({time.time() - t0:.0f} s)", flush=True)
    os.remove(out)  # the row holds what the tables need


def seeds_of(text):
    out = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        out += list(range(int(a), int(b or a) + 1))
    return out


def cmd_run(args):
    done = {(r["setting"], r["point"], int(r["seed"])) for r in read_rows()}
    points = [p for p in POINTS if not args.points or p[0] in args.points.split(",")]
    todo = [(s, p, seed) for seed in seeds_of(args.seeds) for p in points for s in args.settings.split(",")
            if (s, p[0], seed) not in done]
    for s in args.settings.split(","):
        if s not in SETTINGS:
            sys.exit(f"campaign: unknown setting {s!r}; known: {', '.join(SETTINGS)}")
    print(f"campaign: {len(todo)} replicas to run", flush=True)
    with ThreadPoolExecutor(args.jobs) as pool:
        for f in [pool.submit(one, args.work, *t) for t in todo]:
            f.result()


TIMING_FIELDS = ["setting", "point", "seed", "round", "reference_seconds", "setting_seconds", "commit"]


def cmd_timing(args):
    """Wall times of the drag phase, the reference and a setting alternately on the same bed, one replica at a time
    (run it on a quiet machine: nothing else on the cores). The campaign's own wall times come from replicas
    that ran side by side with other work; these are the speed-ups tables.py reports when present."""
    rows = []
    if os.path.exists(TIMING):
        with open(TIMING, newline="") as f:
            rows = list(csv.DictReader(f))
    points = [p for p in POINTS if not args.points or p[0] in args.points.split(",")]
    for setting in args.settings.split(","):
        for point in points:
            for rnd in range(args.rounds):
                if any(r["setting"] == setting and r["point"] == point[0] and int(r["round"]) == rnd for r in rows):
                    continue
                base, sets = point_sets(point, args.seed)
                secs = {}
                for which in ("reference", setting) if rnd % 2 == 0 else (setting, "reference"):
                    bed = ensure_bed(args.work, point, args.seed, which)
                    out = os.path.join(args.work, "timing.h5")
                    cmd = [graindrag(), "run", os.path.join(CONFIG, base), "--bed", bed, "--threads", "1", "--out", out]
                    for x in sets + SETTINGS[which][2]:
                        cmd += ["--set", x]
                    run_cmd(cmd, out + ".log")
                    secs[which] = summary_of(out)
                    os.remove(out)
                rows.append({"setting": setting, "point": point[0], "seed": args.seed, "round": rnd,
                             "reference_seconds": secs["reference"]["drag_wall_seconds"],
                             "setting_seconds": secs[setting]["drag_wall_seconds"], "commit": secs[setting]["commit"]})
                tmp = TIMING + ".tmp"
                with open(tmp, "w", newline="") as f:
                    w = csv.DictWriter(f, fieldnames=TIMING_FIELDS, lineterminator="\n")
                    w.writeheader()
                    w.writerows(rows)
                os.replace(tmp, TIMING)
                print(f"timing {setting} {point[0]} round {rnd}: reference {rows[-1]['reference_seconds']:.1f} s, "
                      f"setting {rows[-1]['setting_seconds']:.1f} s", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("--settings", default="reference")
    r.add_argument("--seeds", default="1-10")
    r.add_argument("--points", default="")
    r.add_argument("--jobs", type=int, default=1)
    r.add_argument("--work", default=os.path.join(ROOT, "runs", "accuracy"))
    t = sub.add_parser("timing")
    t.add_argument("--settings", required=True)
    t.add_argument("--points", default="")
    t.add_argument("--seed", type=int, default=1)
    t.add_argument("--rounds", type=int, default=2)
    t.add_argument("--work", default=os.path.join(ROOT, "runs", "accuracy"))
    sub.add_parser("table")
    args = ap.parse_args()
    if args.cmd == "run":
        cmd_run(args)
    elif args.cmd == "timing":
        cmd_timing(args)
    else:
        import tables
        tables.main()


if __name__ == "__main__":
    main()
