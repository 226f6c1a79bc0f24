#!/usr/bin/python3
"""results/stability.png from results/stability.csv, both written whole or not at all: the table by
    build/studies/study_stability > results/stability.csv.tmp && mv results/stability.csv.tmp results/stability.csv

Energy error per collision against the steps a contact lasts, every case on one chart: impacts grain-grain and
grain-intruder of both species at 0.01-6.2 m/s, and a resting contact loaded as at the bottom of the deep bed.
"""
import csv
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
rows = list(csv.DictReader(open(os.path.join(HERE, "stability.csv"))))
fig, ax = plt.subplots(figsize=(8, 5))
groups = {}
for r in rows:
    groups.setdefault((r["case"], r["species"]), []).append(r)
for i, ((case, species), rs) in enumerate(sorted(groups.items())):
    ok = [r for r in rs if r["failed"] == "0" and r["energy_error"] != "nan"]
    bad = [r for r in rs if r["failed"] == "1"]
    label = f"{case}, d{species}" if case != "resting-45cm" else "resting contact 45 cm deep (per period)"
    ax.scatter([float(r["steps_per_contact"]) for r in ok], [max(float(r["energy_error"]), 1e-6) for r in ok],
               s=14, color=f"C{i}", label=label, marker="os^v"[i % 4] if case != "resting-45cm" else "*")
    ax.scatter([float(r["steps_per_contact"]) for r in bad], [3.0] * len(bad), s=30, color=f"C{i}", marker="x")
ax.axhline(0.01, color="k", ls="--", lw=1)
ax.text(30, 0.012, "1 % of the collision's energy", fontsize=8)
ax.axvline(3.0, color="r", ls=":", lw=1)
ax.text(3.1, 2e-6, "validation's limit: 3 steps per contact", fontsize=8, color="r", rotation=90)
ax.text(1.2, 4.0, "x: blew up (energy doubled or more)", fontsize=8)
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_ylim(1e-6, 10)
ax.set_xlabel("steps per contact (Hertz contact time at that speed / dt)")
ax.set_ylabel("|energy error| per collision (of the incoming energy)")
ax.set_title("Leapfrog with the paper's Hertz contacts: dt = 1-24 x 1.749e-5 s, impacts 0.01-6.2 m/s")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=7, loc="lower left")
fig.tight_layout()
tmp = os.path.join(HERE, "stability.tmp.png")
fig.savefig(tmp, dpi=120)
os.replace(tmp, os.path.join(HERE, "stability.png"))
