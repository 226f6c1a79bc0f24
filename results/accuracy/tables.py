#!/usr/bin/python3
"""results/accuracy-vs-speed.{csv,png} from results/accuracy/replicas.csv (docs/accuracy.md).

Each setting is compared with the reference seed by seed (the same settled bed): its bias at a point is the mean
over the paired seeds of (setting - reference), with the standard error of that mean; the noise at a point is the
5-seed standard error of the reference (its seed-to-seed standard deviation / sqrt(5)), which is what the paper's
numbers carry. Pooled rows put each point's bias in units of its own noise and average over the points.

    /usr/bin/python3 results/accuracy/tables.py
"""
import csv
import math
import os
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import campaign  # noqa: E402

OUT_CSV = os.path.join(campaign.ROOT, "results", "accuracy-vs-speed.csv")
OUT_PNG = os.path.join(campaign.ROOT, "results", "accuracy-vs-speed.png")
COLUMNS = ["knob", "setting", "point", "seeds", "speedup", "speedup_source", "speedup_end_to_end", "awake_fraction", "drag_error",
           "drag_error_se", "lift_error", "lift_error_se", "lift_top_error", "lift_bottom_error", "drag_noise",
           "lift_noise", "accepted"]


def mean_se(values):
    if len(values) < 2:
        return (values[0] if values else math.nan), math.nan
    return statistics.fmean(values), statistics.stdev(values) / math.sqrt(len(values))


def rows_by(rows):
    out = {}
    for r in rows:
        # Columns added after a row was written are empty in it (relax_wall_seconds: 0, nothing relaxed).
        out.setdefault((r["setting"], r["point"]), {})[int(r["seed"])] = {k: (float(v or 0) if k not in (
            "setting", "point", "commit") else v) for k, v in r.items()}
    return out


def timing_speedups():
    """(setting, point) -> median over rounds of reference / setting drag wall time, from timing.csv."""
    if not os.path.exists(campaign.TIMING):
        return {}
    out = {}
    with open(campaign.TIMING, newline="") as f:
        for r in csv.DictReader(f):
            out.setdefault((r["setting"], r["point"]), []).append(
                float(r["reference_seconds"]) / float(r["setting_seconds"]))
    return {k: statistics.median(v) for k, v in out.items()}


def compare(by, setting, point, timed):
    ref = by.get(("reference", point), {})
    mine = by.get((setting, point), {})
    seeds = sorted(set(ref) & set(mine))
    if len(seeds) < 2 or len(ref) < 2:
        return None
    noise = {q: statistics.stdev([ref[s][q] for s in ref]) / math.sqrt(5) for q in ("drag_mean", "lift_mean")}
    diff = {q: [mine[s][q] - ref[s][q] for s in seeds]
            for q in ("drag_mean", "lift_mean", "lift_top_mean", "lift_bottom_mean")}
    ref_wall = sum(ref[s]["drag_wall_seconds"] for s in seeds)
    my_wall = sum(mine[s]["drag_wall_seconds"] for s in seeds)
    settle = sum(ref[s]["settle_wall_seconds"] for s in seeds)
    d, dse = mean_se(diff["drag_mean"])
    l, lse = mean_se(diff["lift_mean"])
    speedup = timed.get((setting, point), ref_wall / my_wall)
    return {
        "knob": campaign.SETTINGS[setting][0], "setting": setting, "point": point, "seeds": len(seeds),
        "speedup": speedup, "speedup_source": "timing" if (setting, point) in timed else "campaign",
        "speedup_end_to_end": (settle + ref_wall) / (settle + ref_wall / speedup),
        "awake_fraction": statistics.fmean(mine[s]["awake_fraction_mean"] for s in seeds),
        "drag_error": d, "drag_error_se": dse, "lift_error": l, "lift_error_se": lse,
        "lift_top_error": mean_se(diff["lift_top_mean"])[0], "lift_bottom_error": mean_se(diff["lift_bottom_mean"])[0],
        "drag_noise": noise["drag_mean"], "lift_noise": noise["lift_mean"],
        # (a) of docs/accuracy.md: the bias within 3 of its own standard errors of zero, drag and lift
        "accepted": int(abs(d) <= 3 * dse and abs(l) <= 3 * lse),
    }


# The points of the slow and the fast drags (V below and above 1 m/s): issue 9 asks whether a larger step is safe at
# low V only, so each setting is also pooled over each half, by the same criterion.
SPEED_GROUPS = {"pooled": [p[0] for p in campaign.POINTS],
                "pooled-slow": [p[0] for p in campaign.POINTS if p[4] < 1.0],
                "pooled-fast": [p[0] for p in campaign.POINTS if p[4] >= 1.0]}


def pooled(rows, setting, group="pooled"):
    """Each point's bias in units of its noise, averaged over the group's points; (b): |bias| + 2 SE < 1."""
    mine = [r for r in rows if r["setting"] == setting and r["point"] in SPEED_GROUPS[group]]
    if not mine:
        return None
    k = len(mine)
    out = {"knob": mine[0]["knob"], "setting": setting, "point": group, "seeds": sum(r["seeds"] for r in mine),
           "speedup": math.exp(statistics.fmean(math.log(r["speedup"]) for r in mine)),
           "speedup_end_to_end": math.exp(statistics.fmean(math.log(r["speedup_end_to_end"]) for r in mine)),
           "speedup_source": ",".join(sorted({r["speedup_source"] for r in mine})),
           "awake_fraction": statistics.fmean(r["awake_fraction"] for r in mine), "drag_noise": 1.0, "lift_noise": 1.0}
    ok = all(r["accepted"] for r in mine)
    for q in ("drag", "lift"):
        z = [r[f"{q}_error"] / r[f"{q}_noise"] for r in mine]
        zse = [r[f"{q}_error_se"] / r[f"{q}_noise"] for r in mine]
        out[f"{q}_error"] = statistics.fmean(z)
        out[f"{q}_error_se"] = math.sqrt(sum(s * s for s in zse)) / k
        ok = ok and abs(out[f"{q}_error"]) + 2 * out[f"{q}_error_se"] < 1.0
    for q in ("lift_top", "lift_bottom"):
        out[f"{q}_error"] = statistics.fmean(r[f"{q}_error"] / r["lift_noise"] for r in mine)
    out["accepted"] = int(ok and k == len(SPEED_GROUPS[group]))
    return out


def default_rows(by, rows):
    """The knob "default": the rows of the setting the presets use (campaign.DEFAULT), or, while that is the
    reference, the reference against itself (no bias, no speed-up), with its seeds and noise."""
    if campaign.DEFAULT != "reference":
        return [dict(r, knob="default") for r in rows if r["setting"] == campaign.DEFAULT]
    out = []
    for point in campaign.POINTS:
        ref = by.get(("reference", point[0]), {})
        if len(ref) < 2:
            continue
        noise = {q: statistics.stdev([ref[s][q] for s in ref]) / math.sqrt(5) for q in ("drag_mean", "lift_mean")}
        out.append({"knob": "default", "setting": "reference", "point": point[0], "seeds": len(ref), "speedup": 1.0,
                    "speedup_source": "identity", "speedup_end_to_end": 1.0, "awake_fraction": 1.0,
                    "drag_error": 0.0, "drag_error_se": 0.0, "lift_error": 0.0, "lift_error_se": 0.0,
                    "lift_top_error": 0.0, "lift_bottom_error": 0.0, "drag_noise": noise["drag_mean"],
                    "lift_noise": noise["lift_mean"], "accepted": 1})
    if out:
        out.append(dict(out[0], point="pooled", seeds=sum(r["seeds"] for r in out), drag_noise=1.0, lift_noise=1.0,
                        accepted=int(len(out) == len(campaign.POINTS))))
    return out


def main():
    by = rows_by(campaign.read_rows())
    timed = timing_speedups()
    rows = []
    for setting in campaign.SETTINGS:
        if setting == "reference":
            continue
        for point in campaign.POINTS:
            r = compare(by, setting, point[0], timed)
            if r:
                rows.append(r)
    rows += [p for p in (pooled(rows, s, g) for s in campaign.SETTINGS if s != "reference" for g in SPEED_GROUPS)
             if p]
    rows += default_rows(by, rows)
    tmp = OUT_CSV + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    os.replace(tmp, OUT_CSV)
    plot([r for r in rows if r["knob"] != "default" and not r["point"].startswith("pooled-")])
    print(f"wrote {OUT_CSV} ({len(rows)} rows) and {OUT_PNG}")


def plot(rows):
    """One colour per setting, one marker per point (hollow, faint); the pooled row of a setting large and filled."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    settings = sorted({r["setting"] for r in rows})
    points = [p[0] for p in campaign.POINTS]
    markers = dict(zip(points, "os^Dv<"))
    colour = {s: plt.cm.tab20(i % 20) for i, s in enumerate(settings)}  # one colour per setting (up to 20)
    for ax, q in zip(axes, ("drag", "lift")):
        for s in settings:
            for r in (r for r in rows if r["setting"] == s):
                pooled_row = r["point"] == "pooled"
                z = abs(r[f"{q}_error"]) / (1.0 if pooled_row else r[f"{q}_noise"])
                zse = r[f"{q}_error_se"] / (1.0 if pooled_row else r[f"{q}_noise"])
                ax.errorbar(r["speedup"], max(z, 1e-2), yerr=zse, fmt="o" if pooled_row else markers[r["point"]],
                            color=colour[s], ms=10 if pooled_row else 4, alpha=1.0 if pooled_row else 0.45,
                            mfc=colour[s] if pooled_row else "none", mec="k" if pooled_row else colour[s],
                            capsize=2, zorder=3 if pooled_row else 2)
        ax.axhline(1.0, color="k", ls="--", lw=1)
        ax.text(1.02, 1.08, "noise floor: the paper's 5-seed error bar", fontsize=8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("drag-phase speed-up (reference / setting wall time, one core)", fontsize=9)
        ax.set_title(f"{q}: |bias| / the reference's 5-seed s.e.", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("|bias| / 5-seed SE (large: pooled over the points)")
    fig.suptitle(f"the presets' default: {campaign.DEFAULT}" + (" (no shortcut accepted yet)"
                 if campaign.DEFAULT == "reference" else ""), fontsize=10)
    # Beside the panels, not on them: the settings' markers fill both panels' corners.
    by_setting = [Line2D([], [], ls="none", marker="o", ms=8, color=colour[s], mec="k", label=s) for s in settings]
    by_point = [Line2D([], [], ls="none", marker=markers[p], ms=5, mfc="none", color="0.3", label=p) for p in points]
    axes[1].legend(handles=by_setting, fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), title="setting",
                   title_fontsize=8)
    fig.legend(handles=by_point, fontsize=7, loc="lower center", ncol=len(points), title="point (small, hollow)",
               title_fontsize=8, bbox_to_anchor=(0.45, -0.02))
    fig.tight_layout(rect=(0, 0.1, 1, 1))
    fig.savefig(OUT_PNG + ".tmp.png", dpi=120, bbox_inches="tight")
    os.replace(OUT_PNG + ".tmp.png", OUT_PNG)


if __name__ == "__main__":
    main()
