#!/usr/bin/python3
"""results/REPRODUCTION.md from the committed table alone: one row per claim of the paper, each with the numbers
we measure (mean ± standard error over the seeds, the number of seeds), the figure that shows it, the test the
verdict applies, and the verdict: reproduced, partly, not reproduced, or not measured yet (what is missing).
Every verdict comes from the criterion written in its row, applied to the numbers in the row; with fewer than 3
seeds behind a number its verdict is marked provisional. The fits are Eigen's (`graindrag fit`).
    /usr/bin/python3 results/paper/claims.py
"""
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import numpy as np  # noqa: E402

import table_cli  # noqa: E402
from figures import DEPTH_BED, SPEED_BED, Table, eigen_fit, load_results, low_speed_regime  # noqa: E402

SPEEDS = (0.103, 0.206, 0.412, 0.618, 0.824, 1.03, 1.236, 1.442, 1.648, 1.854, 2.06, 2.266, 2.472, 2.678, 2.884, 3.09)
DEPTHS = tuple(0.0375 * k for k in range(1, 11))
HALVES = ("half-circle", "inverted-half-circle")
PROVISIONAL = 3  # fewer seeds than this behind a verdict's numbers: provisional


def verdict_of(passed):
    """One claim tested on several series: reproduced when every one passes, partly when some do."""
    if not passed:
        return None
    return "reproduced" if all(passed) else "partly" if any(passed) else "not reproduced"


def seeds(runs):
    """'3 seeds' or '3-5 seeds' per point."""
    lo, hi = int(min(runs)), int(max(runs))
    return f"{lo}{'' if lo == hi else f'-{hi}'} seed{'s' if hi > 1 else ''}"


def slope(x, y, s, keep=slice(None)):
    """The slope of a weighted line through the points `keep` of (x, y ± s), and its standard error."""
    f = eigen_fit(x[keep], y[keep], s[keep], 1)
    return f["coefficients"][1], f["errors"][1]


def pm(m, s, digits=3):
    return f"{m:.{digits}g} ± {s:.2g}" if np.isfinite(s) else f"{m:.{digits}g}"


class Claims:
    def __init__(self, table):
        self.t = table
        self.rows = []
        self.discussions = []

    def add(self, claim, figure, test, numbers, verdict, runs, series=None, discussion=None):
        """series: (measured, expected) for a claim made over several series (depths, shapes, speeds).
        discussion: what the difference from the paper means, printed under the table when the verdict is partly
        or not reproduced (written from the row's own numbers, so it follows them as seeds come in)."""
        runs = [int(r) for r in runs]
        planned = len(runs)
        if verdict is None or not runs:
            verdict, numbers = "not measured yet", "waiting for the campaign's replicas of these cells"
        else:
            notes = []
            if min(runs) < PROVISIONAL:
                notes.append(f"{min(runs)}-{max(runs)} seeds" if min(runs) != max(runs) else
                             f"{min(runs)} seed{'s' if min(runs) > 1 else ''}")
            if series and series[0] < series[1]:
                notes.append(f"{series[0]} of {series[1]} series measured")
            if notes:
                verdict += f" (provisional: {'; '.join(notes)})"
        self.rows.append((claim, figure, test, numbers or f"{planned} points measured", verdict))
        self.discussions.append(discussion)

    # ---- drag ----
    def drag_quadratic(self):
        for shape in ("circle",) + HALVES:
            numbers, ok, runs, short = [], [], [], []
            for depth in (0.0375, 0.075, 0.15):
                v, m, s, n = self.t.series(shape, SPEED_BED, "speed", "drag", depth=depth)
                if len(v) < 5:
                    continue
                runs += list(n)
                q, lin = eigen_fit(v, m, s, 2), eigen_fit(v, m, s, 1)
                a2, e2 = q["coefficients"][2], q["errors"][2]
                if not (a2 > 3 * e2 and q["r2"] > 0.99):
                    short.append(f"D = {depth * 100:.2f} cm (R² {q['r2']:.4f}, V² term {a2 / e2:.1f} s.e.)")
                numbers.append(f"D = {depth * 100:.2f} cm: R = {q['coefficients'][0]:.3g} + {q['coefficients'][1]:.3g} V"
                               f" + ({a2:.3g} ± {e2:.2g}) V², R² = {q['r2']:.4f} (linear: {lin['r2']:.4f})")
                ok.append(a2 > 3 * e2 and q["r2"] > 0.99)
            verdict = verdict_of(ok)
            self.add(f"Drag on the {shape} is approximately quadratic in V at every depth", "3-5",
                     "degree-2 fit over the 16 speeds: V² coefficient > 3 s.e. and R² > 0.99", "; ".join(numbers),
                     verdict, runs, series=(len(ok), 3), discussion=(
                         "Short of the test at " + "; ".join(short) + ": a quadratic still explains the drag better "
                         "than a line there, and the paper itself notes that the deep curves depart from the "
                         "quadratic at low V (the next claim); its fits are to the 3.75 cm curves.") if short else None)

    def drag_low_speed_deviation(self):
        numbers, runs, dev, r2, whole = [], [], {}, {}, {}
        for depth in (0.0375, 0.15):
            v, m, s, n = self.t.series("circle", SPEED_BED, "speed", "drag", depth=depth)
            if len(v) < 8:
                continue
            runs += list(n)
            fast = v >= 0.6
            slow = ~fast
            if slow.sum() < 2 or fast.sum() < 5:
                continue
            q, every = eigen_fit(v[fast], m[fast], s[fast], 2), eigen_fit(v, m, s, 2)
            r2[depth] = every["r2"]
            # The other reading: the slow drag's departure from the quadratic of all 16 speeds.
            whole[depth] = np.max(np.abs(m[slow] / np.polyval(every["coefficients"][::-1], v[slow]) - 1))
            pred = np.polyval(q["coefficients"][::-1], v[slow])
            rel = (m[slow] - pred) / pred
            dev[depth] = np.max(np.abs(rel))
            numbers.append(f"D = {depth * 100:.2f} cm: drag at V < 60 cm/s departs from the quadratic fit of V ≥ 60 "
                           f"cm/s by up to {100 * dev[depth]:.0f} %")
        verdict = None
        if len(dev) == 2:
            verdict = "reproduced" if dev[0.15] > 2 * dev[0.0375] else "not reproduced"
        discussion = None
        if len(dev) == 2:
            discussion = (f"The quadratic over all 16 speeds fits the deep drag worse than the shallow one (R² "
                          f"{r2[0.15]:.4f} at D = 15 cm against {r2[0.0375]:.4f} at 3.75 cm), so the deep curve is the "
                          "least quadratic, as the paper says; but measured against the quadratic of the fast speeds "
                          f"the slow drag departs by {100 * dev[0.0375]:.0f} % when shallow and "
                          f"{100 * dev[0.15]:.0f} % when deep, so the departure is not the deep bed's own. Read "
                          "against the quadratic of all 16 speeds instead, the slow drag departs by up to "
                          f"{100 * whole[0.0375]:.1f} % when shallow and {100 * whole[0.15]:.1f} % when deep: the "
                          "same verdict. The deep "
                          "slow drag is also the model's least certain number: 30 cm deep at 0.206 m/s it moves by "
                          "-0.2 % per 1 % change of the slip cap's time scale, five times as much as 7.5 cm deep "
                          "(docs/accuracy.md, the sixth session), a regularisation of friction the paper does not "
                          "state.")
        self.add("Drag at D = 15 cm deviates from quadratic at low V (more than shallow)", "3-5",
                 "largest relative departure at V < 60 cm/s from the quadratic fit of the faster speeds: D = 15 cm "
                 "more than twice D = 3.75 cm's", "; ".join(numbers), verdict, runs, discussion=discussion)

    def drag_linear_in_depth(self):
        numbers, ok, runs = [], [], []
        for shape in ("circle",) + HALVES:
            for speed in (0.618, 1.648, 2.472):
                if shape != "circle" and speed == 1.648:
                    continue
                d, m, s, n = self.t.series(shape, DEPTH_BED, "depth", "drag", speed=speed)
                if len(d) < 5:
                    continue
                runs += list(n)
                lin, q = eigen_fit(d, m, s, 1), eigen_fit(d, m, s, 2)
                curv = abs(q["coefficients"][2]) / q["errors"][2] if q["errors"][2] > 0 else np.inf
                numbers.append(f"{shape} V = {speed * 100:.1f}: slope {lin['coefficients'][1]:.3g} N/m, R² = "
                               f"{lin['r2']:.4f}, curvature {curv:.1f} s.e.")
                ok.append(lin["r2"] > 0.98)
        verdict = verdict_of(ok)
        self.add("Drag is linear in D (all shapes, the paper's speeds)", "6, 7",
                 "linear fit over the 10 depths with R² > 0.98 (the curvature of a degree-2 fit in its s.e. is given)",
                 "; ".join(numbers), verdict, runs, series=(len(ok), 7))

    def shapes_compared(self):
        larger, inv_larger, ratio_sum, runs, cells = 0, 0, [], [], 0
        for bed, grid in ((SPEED_BED, [("speed", v, "depth", d) for v in SPEEDS for d in (0.0375, 0.075, 0.15)]),
                          (DEPTH_BED, [("speed", v, "depth", d) for v in (0.618, 2.472) for d in DEPTHS])):
            for _, v, _, d in grid:
                vals = {}
                for shape in ("circle",) + HALVES:
                    r = self.t.rows(shape, bed, speed=v, depth=d)
                    if len(r):
                        vals[shape] = (self.t.c["drag_mean"][r[0]], self.t.c["drag_sem"][r[0]], self.t.c["runs"][r[0]])
                if len(vals) < 3:
                    continue
                cells += 1
                runs += [vals[s][2] for s in vals]
                c, h, i = vals["circle"][0], vals["half-circle"][0], vals["inverted-half-circle"][0]
                larger += c > max(h, i)
                inv_larger += i > h
                ratio_sum.append(c / (h + i))
        if cells:
            self.add("Circle drag is the largest of the three shapes", "3-7",
                     "circle > both halves in every (V, D) cell with all three measured",
                     f"{larger} of {cells} cells", "reproduced" if larger == cells else
                     "partly" if larger > 0.8 * cells else "not reproduced", runs)
            self.add("The two halves' drags are close, the inverted one slightly larger", "3-7",
                     "inverted > half in most cells (> 2/3 of them)", f"inverted larger in {inv_larger} of {cells} "
                     "cells", "reproduced" if inv_larger > 2 * cells / 3 else "partly" if inv_larger > cells / 2
                     else "not reproduced", runs)
            rs = np.array(ratio_sum)
            self.add("Circle drag is not the sum of the halves' drags", "3-7",
                     "circle / (half + inverted) differs from 1",
                     f"ratio {rs.mean():.3f} (range {rs.min():.3f}-{rs.max():.3f}) over {cells} cells",
                     "reproduced" if abs(rs.mean() - 1) > 0.05 else "not reproduced", runs)
        else:
            self.add("Circle drag is the largest; the halves close, the inverted slightly larger; circle not their sum",
                     "3-7", "cells with all three shapes measured", "", None, [])

    # ---- lift ----
    def lift_signs(self, shape, claim, test, decide, figure="8-10", discuss=None):
        """decide(v, m, s) -> (text, passed or None) per depth; discuss(depths passed) -> the discussion."""
        numbers, runs, verdicts, depths = [], [], [], []
        for depth in (0.0375, 0.075, 0.15):
            v, m, s, n = self.t.series(shape, SPEED_BED, "speed", "lift", depth=depth)
            if len(v) < 8:
                continue
            runs += list(n)
            text, ok = decide(v, m, s)
            numbers.append(f"D = {depth * 100:.2f} cm: {text}")
            if ok is not None:
                verdicts.append(ok)
                depths.append(depth)
        verdict = verdict_of(verdicts)
        self.add(claim, figure, test, "; ".join(numbers), verdict, runs, series=(len(verdicts), 3),
                 discussion=discuss(depths) if discuss and depths else None)

    @staticmethod
    def sign_runs(v, m):
        signs = np.sign(m)
        out, start = [], 0
        for k in range(1, len(v) + 1):
            if k == len(v) or signs[k] != signs[start]:
                out.append(f"{'+' if signs[start] > 0 else '-'} {v[start] * 100:.0f}-{v[k - 1] * 100:.0f}")
                start = k
        return ", ".join(out) + " cm/s"

    def lift(self):
        self.lift_signs("circle", "Lift on the circle is always positive", "lift > 0 at every speed",
                        lambda v, m, s: (f"min {m.min():.3g} N ({self.sign_runs(v, m)})", bool(np.all(m > 0))))

        first, rising = [], []

        def regimes(v, m, s):
            if (v <= 1.03).sum() < 3:
                return "too few speeds below 103 cm/s yet", None
            k = int(np.argmax(m[v <= 1.03]))
            fast = v >= 2.266
            slope = eigen_fit(v[fast], m[fast], s[fast], 1) if fast.sum() >= 3 else None
            first.append(v[k])
            rising.append(bool(slope and slope["coefficients"][1] > 2 * slope["errors"][1]))
            text = f"first maximum at {v[k] * 100:.1f} cm/s"
            if slope:
                text += f", slope at V ≥ 227 cm/s {slope['coefficients'][1]:.3g} ± {slope['errors'][1]:.2g} N/(m/s)"
            return text, bool(0.4 < v[k] < 1.0 and slope and slope["coefficients"][1] > 2 * slope["errors"][1])
        def regimes_discussed(depths):
            text = (f"The first regime ends at {', '.join(f'{100 * v:.1f}' for v in first)} cm/s (D = "
                    f"{', '.join(f'{100 * d:.2f}' for d in depths)} cm), against the paper's 61.8 cm/s when shallow "
                    "and 82.4 cm/s at 15 cm: ")
            text += ("later when deeper, as in the paper" if first == sorted(first) and first[-1] > first[0] else
                     "not later when deeper")
            text += (", and a grid speed or more later than the paper's. " if min(first) > 0.7 else ". ")
            text += ("The fast regime's rise is resolved at every depth." if all(rising) else
                     f"The fast regime's rise is not resolved at D = "
                     f"{', '.join(f'{100 * d:.2f}' for d, r in zip(depths, rising) if not r)} cm.")
            return text
        self.lift_signs("circle", "Circle lift has three regimes: growth to ~62-82 cm/s, then flat or falling, then "
                        "growth for V ≥ 227 cm/s", "first maximum of lift(V) below 103 cm/s lies in 41-100 cm/s and "
                        "lift rises over V ≥ 227 cm/s (slope > 2 s.e.)", regimes, discuss=regimes_discussed)
        self.lift_signs("half-circle", "Half-circle lift is negative, then positive in a window of V, then negative "
                        "again", "the signs along V read -, +, -", lambda v, m, s: (
                            self.sign_runs(v, m), self.sign_runs(v, m).count("+") >= 1 and
                            self.sign_runs(v, m).startswith("-") and self.sign_runs(v, m).split(",")[-1].strip()
                            .startswith("-")))
        self.lift_signs("inverted-half-circle", "Inverted half-circle lift is always positive and grows with V",
                        "lift > 0 everywhere and lift(309) > lift(10.3)", lambda v, m, s: (
                            f"min {m.min():.3g} N, from {m[0]:.3g} to {m[-1]:.3g} N",
                            bool(np.all(m > 0) and m[-1] > m[0])))

    def lift_depth(self):
        # The paper: "in all three speeds, the lift linearly decreases for high D ... For the slowest intruder,
        # this depth is D = 15.0 cm while for the other two, D = 26.3 cm" (its fit drawn at 247 cm/s only).
        numbers, runs, ok, short = [], [], [], []
        for speed, onset in ((0.618, 0.15), (1.648, 0.2625), (2.472, 0.2625)):
            d, m, s, n = self.t.series("circle", DEPTH_BED, "depth", "lift", speed=speed)
            deep = d >= onset - 1e-9
            if deep.sum() < 3:
                continue
            runs += list(n[deep])
            f = eigen_fit(d[deep], m[deep], s[deep], 1)
            slope, err = f["coefficients"][1], f["errors"][1]
            numbers.append(f"V = {speed * 100:.1f}, D ≥ {onset * 100:.2f} cm: slope {pm(slope, err)} N/m")
            ok.append(slope < -2 * err)
            if not ok[-1]:
                scatter = np.std(m[deep] - np.polyval(f["coefficients"][::-1], d[deep]), ddof=2)
                short.append(f"at {speed * 100:.1f} cm/s: over the {int(deep.sum())} depths from {onset * 100:.2f} cm "
                             f"the lift scatters by {scatter:.2g} N about its line, while the fitted slope moves it "
                             f"by {abs(slope) * (d[deep].max() - d[deep].min()):.2g} N across them: the slope is "
                             f"{slope / err:+.1f} of its standard errors on {seeds(n[deep])} per depth")
        self.add("Circle lift falls linearly with D at high D: from D = 15 cm at 61.8 cm/s, from 26.3 cm at 165 and "
                 "247 cm/s", "11", "slope of the linear fit over the deep depths < 0 by > 2 s.e., at each speed",
                 "; ".join(numbers), verdict_of(ok), runs, series=(len(ok), 3), discussion=(
                     "Not falling " + "; ".join(short) + ". The paper fits a falling line through its 5-seed means "
                     "at 247 cm/s.") if short else None)
        d, m, s, n = self.t.series("half-circle", DEPTH_BED, "depth", "lift", speed=0.618)
        if len(d) >= 6:
            shallow, deep = m[d < 0.15 - 1e-9], m[d > 0.15 + 1e-9]
            self.add("Half-circle lift at V = 61.8 cm/s is positive for D < 15 cm and negative beyond", "12",
                     "lift > 0 at every D < 15 cm and < 0 at every D > 15 cm", self.sign_runs(d, m).replace("cm/s", "cm"),
                     "reproduced" if np.all(shallow > 0) and np.all(deep < 0) else
                     "partly" if np.any(shallow > 0) and np.any(deep < 0) else "not reproduced", n)
        else:
            self.add("Half-circle lift at V = 61.8 cm/s changes sign with depth near 15 cm", "12", "", "", None, [])
        d, m, s, n = self.t.series("half-circle", DEPTH_BED, "depth", "lift", speed=2.472)
        if len(d) >= 6:
            k = int(np.argmin(m))
            self.add("Fast half-circle (247 cm/s): lift falls with D to a minimum at D = 18.8 cm, then rises", "12",
                     "the minimum of lift(D) within one depth step of 18.75 cm", f"minimum {pm(m[k], s[k])} N at "
                     f"D = {d[k] * 100:.2f} cm", "reproduced" if abs(d[k] - 0.1875) < 0.04 else "not reproduced", n)
        else:
            self.add("Fast half-circle (247 cm/s): lift minimum at D = 18.8 cm", "12", "", "", None, [])

    def lift_depth_onset(self):
        """The circle's lift over the first depths: rising at 61.8, flat at 165, falling at 247 cm/s."""
        numbers, runs, ok, found = [], [], [], []
        want = {0.618: 1, 1.648: 0, 2.472: -1}
        for speed, sign in want.items():
            d, m, s, n = self.t.series("circle", DEPTH_BED, "depth", "lift", speed=speed)
            first = d <= 0.1125 + 1e-9
            if first.sum() < 3:
                continue
            runs += list(n[first])
            f = eigen_fit(d[first], m[first], s[first], 1)
            slope, err = f["coefficients"][1], f["errors"][1]
            numbers.append(f"V = {speed * 100:.1f}: slope over D = 3.75-11.25 cm {slope:.3g} ± {err:.2g} N/m")
            ok.append(slope > 2 * err if sign > 0 else slope < -2 * err if sign < 0 else abs(slope) < 2 * err)
            got = "rises" if slope > 2 * err else "falls" if slope < -2 * err else "is flat"
            found.append((speed, got, slope * 0.075))
        self.add("Circle lift over the first depths: rising at 61.8 cm/s, a plateau at 165, falling at 247", "11",
                 "sign of the slope of a linear fit over D = 3.75-11.25 cm: > 2 s.e., within 2 s.e. of 0, < -2 s.e.",
                 "; ".join(numbers), verdict_of(ok), runs, series=(len(ok), 3), discussion=(
                     "Over D = 3.75-11.25 cm our lift " + ", ".join(
                         f"{got} at {speed * 100:.1f} cm/s ({change:+.2g} N over the three depths)"
                         for speed, got, change in found) +
                     ". The paper reads rising, flat, falling as V grows, from three points per speed, and adds that "
                     "the flat 165 cm/s curve \"will eventually grow\"; where our 164.8 cm/s lift is resolved as "
                     "rising, its rise is the size shown, to be set against the 61.8 cm/s one.") if found else None)
        d, m, s, n = self.t.series("inverted-half-circle", DEPTH_BED, "depth", "lift", speed=0.618)
        if len(d) >= 6:
            rest = m[d >= 0.075 - 1e-9]
            spread = (rest.max() - rest.min()) / abs(rest.mean())
            d2, m2, _, _ = self.t.series("inverted-half-circle", DEPTH_BED, "depth", "lift", speed=2.472)
            fast_range = (m2.max() - m2.min()) if len(m2) else np.nan
            self.add("Inverted half-circle lift at 61.8 cm/s is not much affected by depth, except at low D", "12",
                     "lift over D ≥ 7.5 cm within ±25 % of its mean", f"spread {100 * spread:.0f} % of "
                     f"{rest.mean():.3g} N over D ≥ 7.5 cm", "reproduced" if spread < 0.5 else "not reproduced", n,
                     discussion=(f"Over D ≥ 7.5 cm the lift ranges over {rest.max() - rest.min():.2g} N "
                                 f"({rest.min():.2g}-{rest.max():.2g} N), small next to the {fast_range:.2g} N that the "
                                 "same shape's lift spans at 247 cm/s (fig. 12), but not flat against its own mean: "
                                 "\"not much affected\" is read here against the series' own size, the stricter "
                                 "reading; against the fast series it would pass."))
        else:
            self.add("Inverted half-circle lift at 61.8 cm/s is not much affected by depth", "12", "", "", None, [])

    # ---- contacts, profiles, the trail ----
    def contacts(self):
        numbers, runs, ok = [], [], []
        for depth in (0.0375, 0.075, 0.15):
            v, m, s, n = self.t.series("circle", SPEED_BED, "speed", "contacts", depth=depth)
            if len(v) < 8:
                continue
            runs += list(n)
            fast = m[v >= 2.266]
            spread = (fast.max() - fast.min()) / fast.mean()
            numbers.append(f"D = {depth * 100:.2f} cm: {m[0]:.3g} contacts at {v[0] * 100:.1f} cm/s, {m[-1]:.3g} at "
                           f"{v[-1] * 100:.0f} cm/s, spread {100 * spread:.0f} % over V ≥ 227 cm/s")
            ok.append(m[-1] < 0.7 * m[0] and spread < 0.15)
        self.add("The contact number falls with V to a plateau", "14, 18",
                 "contacts at 309 cm/s < 0.7 x those at 10.3 cm/s, and within 15 % of each other over V ≥ 227 cm/s",
                 "; ".join(numbers), verdict_of(ok), runs, series=(len(ok), 3))

    def rear_fraction(self, shape, speed, depth, bed):
        data, n = self.t.cell(shape, speed, depth, bed)
        if data is None:
            return None, 0
        p = data["profiles"]
        rear = np.abs(p["phi"]) > np.pi / 2
        total = p["contacts"].sum()
        return (p["contacts"][rear].sum() / total if total > 0 else np.nan), n

    def trail(self):
        numbers, runs, onset, early = [], [], {}, {}
        for depth in (0.0375, 0.075, 0.15):
            fr = []
            for v in SPEEDS:
                f, n = self.rear_fraction("circle", v, depth, SPEED_BED)
                if f is not None:
                    fr.append((v, f))
                    runs.append(n)
            if len(fr) < 8:
                continue
            below = [v for v, f in fr if f < 0.05]
            onset[depth] = below[0] if below else None
            early[depth] = [(v, f) for v, f in fr if 0.4 < v < 0.9]
            numbers.append(f"D = {depth * 100:.2f} cm: rear contacts {100 * fr[0][1]:.0f} % at {fr[0][0] * 100:.1f} "
                           f"cm/s, {100 * fr[-1][1]:.1f} % at {fr[-1][0] * 100:.0f} cm/s; below 5 % from "
                           + (f"{onset[depth] * 100:.1f} cm/s" if onset[depth] else "no speed"))
        verdict = None
        if onset:
            found = [v for v in onset.values() if v]
            verdict = ("reproduced" if found and len(found) == len(onset) and all(0.2 <= v <= 1.03 for v in found)
                       else "partly" if found else "not reproduced")
        self.add("A trail of low density forms behind the intruder at high V; onset near the estimate "
                 "sqrt((d + d_I) g / 2) = 37.5 cm/s, later when deep", "13-16",
                 "the share of the circle's contacts on its rear half (|φ| > π/2) falls below 5 % from a speed "
                 "between 20.6 and 103 cm/s at every depth", "; ".join(numbers), verdict, runs, series=(len(onset), 3),
                 discussion=(
                     "The rear contacts fall below 5 % from " + ", ".join(
                         f"{100 * v:.1f} cm/s at D = {100 * d:.2f} cm" for d, v in onset.items() if v) +
                     ": above the paper's estimate of 37.5 cm/s at every depth, and later when deeper, as the paper "
                     "argues (more material above the intruder lowers the thrown grains' flight). The paper does not "
                     "measure an onset; it compares its estimate with the end of the first lift regime (61.7-81.3 "
                     "cm/s). Between its estimate and that range our trail is forming but not empty: rear share " +
                     "; ".join(f"D = {100 * d:.2f} cm: " + ", ".join(f"{100 * f:.0f} % at {100 * v:.1f} cm/s"
                                                                    for v, f in e) for d, e in early.items() if e) +
                     " (fig. 14's profiles), so a 5 % threshold dates the onset later than a criterion of "
                     "\"a trail appears\" would.") if onset else None)
        numbers, runs, ok = [], [], []
        for depth in (0.0375, 0.075, 0.15):
            slow, n1 = self.rear_fraction("circle", 0.103, depth, SPEED_BED)
            fast, n2 = self.rear_fraction("circle", 3.09, depth, SPEED_BED)
            if slow is None or fast is None:
                continue
            runs += [n1, n2]
            numbers.append(f"D = {depth * 100:.2f} cm: leading-side share {100 * (1 - slow):.0f} % at 10.3 cm/s, "
                           f"{100 * (1 - fast):.1f} % at 309 cm/s")
            ok.append(1 - fast > 0.95 and 1 - fast > 1 - slow)
        self.add("Forces and contacts concentrate on the leading side (|φ| < π/2) at high V", "13, 14",
                 "leading-side share of contacts > 95 % at 309 cm/s and larger than at 10.3 cm/s", "; ".join(numbers),
                 verdict_of(ok), runs, series=(len(ok), 3))

    def detachment_suppressed(self):
        """Fig. 22's inset: at 165 cm/s the deep circle keeps contacts on its rear, the shallow one does not."""
        shares, runs = [], []
        for depth in DEPTHS:
            f, n = self.rear_fraction("circle", 1.648, depth, DEPTH_BED)
            if f is not None:
                shares.append((depth, f))
                runs.append(n)
        if len(shares) >= 6:
            shallow, deep = shares[0][1], shares[-1][1]
            self.add("Flow detachment is suppressed by depth at an intermediate speed (165 cm/s): contacts all round "
                     "the deep circle, on its leading side only when shallow", "22 (inset)",
                     "rear share of contacts < 5 % at the shallowest depth and > 10 % at the deepest",
                     ", ".join(f"{d * 100:.2f} cm: {100 * f:.0f} %" for d, f in shares),
                     "reproduced" if shallow < 0.05 and deep > 0.10 else "partly" if deep > shallow else
                     "not reproduced", runs)
        else:
            self.add("Flow detachment is suppressed by depth at 165 cm/s", "22 (inset)", "", "", None, [])

    def surface_and_trail(self, snapshots):
        """Fig. 19's mechanism, from its frames: the free surface's bump ahead of the intruder at low V, above it
        at higher V, then grains thrown up and a trail left empty behind it."""
        import h5py
        found = []
        for letter in "abcd":
            path = os.path.join(snapshots, f"fig19{letter}.h5")
            if not os.path.exists(path):
                continue
            with h5py.File(path, "r") as f:
                a, x, y, r = dict(f.attrs), f["x"][:], f["y"][:], f["radius"][:]
            ix, iy = a["intruder_x"], a["intruder_y"]
            edges = np.arange(ix - 0.2, ix + 0.2 + 1e-9, 0.01)
            tops = [y[(x >= lo) & (x < lo + 0.01)].max() if np.any((x >= lo) & (x < lo + 0.01)) else -np.inf
                    for lo in edges[:-1]]
            k = int(np.argmax(tops))
            behind = (x > ix - 0.10) & (x < ix - 0.02) & (np.abs(y - iy) < 0.01)
            filled = np.sum(np.pi * r[behind] ** 2) / (0.08 * 0.02)  # packing fraction of the strip behind
            found.append((a["speed"], edges[k] + 0.005 - ix, tops[k] - a["surface"], filled))
        if len(found) < 4:
            self.add("The free surface bulges ahead of the intruder at low V, above it at higher V, then grains are "
                     "thrown up and leave a trail behind", "19", "", "", None, [])
            return
        (v1, x1, _, f1), (v2, x2, _, f2), (v3, _, _, f3), (v4, _, _, f4) = found
        ok = x1 > 0.02 and abs(x2) < 0.0254 and f1 > 0.6 and f2 > 0.6 and f4 < 0.2 and f3 < f2
        self.add("The free surface bulges ahead of the intruder at low V, above it at higher V, then grains are "
                 "thrown up and leave a trail behind (the paper's mechanism for the bottom lift)", "19",
                 "highest surface point > 2 cm ahead at 10.3 cm/s and within d_I of the intruder at 61.8 cm/s; the "
                 "strip 2-10 cm behind the intruder at its height packed (> 0.6) at 10.3 and 61.8 cm/s, emptier at "
                 "103, empty (< 0.2) at 165 cm/s",
                 "; ".join(f"V = {v * 100:.1f}: bump {100 * xb:+.1f} cm from the intruder, {100 * h:.1f} cm above "
                           f"the surface, strip behind packed {fb:.2f}" for v, xb, h, fb in found),
                 "reproduced" if ok else "not reproduced", [1] * 4)

    def flat_plateau(self):
        """Fig. 20: the lift on the flat side's half (below the flat line of the half-circle, above that of the
        inverted one; the corners, where the paper says the fast flow still touches, included) falls with V, and
        the depths' values, far apart when slow, come together when fast."""
        numbers, runs, ok, measured = [], [], [], 0
        for shape, side in (("half-circle", "lift_bottom"), ("inverted-half-circle", "lift_top")):
            slow, fast, depths = [], [], []
            for depth in (0.0375, 0.075, 0.15):
                v, m, s, n = self.t.series(shape, SPEED_BED, "speed", side, depth=depth)
                low, high = v <= 0.412 + 1e-9, v >= 2.266
                if low.sum() >= 2 and high.sum() >= 3:
                    slow.append(m[low].mean())
                    fast.append(m[high].mean())
                    depths.append(f"{depth * 100:g}")
                    runs += list(n[low]) + list(n[high])
                    measured += 1
            if len(fast) >= 2:
                spread_slow, spread_fast = np.ptp(slow), np.ptp(fast)
                numbers.append(f"{shape} ({side.split('_')[1]}): {', '.join(f'{a:.3g} → {b:.3g}' for a, b in zip(slow, fast))} N"
                               f" from V ≤ 41 to V ≥ 227 cm/s at D = {', '.join(depths)} cm; spread between depths "
                               f"{spread_slow:.2g} → {spread_fast:.2g} N")
                ok.append(all(abs(b) < abs(a) for a, b in zip(slow, fast)) and spread_fast < 0.25 * spread_slow)
        self.add("The flat side's lift falls with V to a common plateau at high V, independent of depth (its slow "
                 "values growing with D)", "20",
                 "on the flat side's half (fig. 20: the half-circle's bottom, the inverted one's top), |lift| at V ≥ "
                 "227 cm/s below that at V ≤ 41 cm/s at each depth, and its spread between depths below a quarter "
                 "of the slow spread", "; ".join(numbers), verdict_of(ok), runs, series=(measured, 6))

    def sides(self):
        v, m, s, n = self.t.series("circle", SPEED_BED, "speed", "lift_top", depth=0.0375)
        if len(v) >= 8:
            q = eigen_fit(v, m, s, 2)
            self.add("Top lift on the circle is roughly quadratic in V (D = 3.75 cm)", "17",
                     "degree-2 fit R² > 0.95", f"L_top = {q['coefficients'][0]:.3g} + {q['coefficients'][1]:.3g} V + {q['coefficients'][2]:.3g} V², "
                     f"R² = {q['r2']:.4f}",
                     "reproduced" if q["r2"] > 0.95 else "not reproduced", n)
        else:
            self.add("Top lift on the circle is roughly quadratic in V", "17", "", "", None, [])
        numbers, runs, ok, slopes = [], [], [], []
        for speed in (0.618, 1.648, 2.472):
            d, m, s, n = self.t.series("circle", DEPTH_BED, "depth", "lift_bottom", speed=speed)
            if len(d) >= 5:
                f = eigen_fit(d, m, s, 1)
                runs += list(n)
                numbers.append(f"V = {speed * 100:.1f}: R² = {f['r2']:.4f}, slope {f['coefficients'][1]:.3g} N/m")
                ok.append(f["r2"] > 0.98)
                slopes.append((speed, f["r2"], f["coefficients"][1]))
        falling = all(a[2] > b[2] for a, b in zip(slopes, slopes[1:]))
        self.add("Bottom lift on the circle is linear in D at every speed, with a smaller slope when fast", "23",
                 "linear fit R² > 0.98 at each speed", "; ".join(numbers),
                 verdict_of(ok), runs, series=(len(ok), 3), discussion=(
                     "Below R² = 0.98 at " + ", ".join(f"{100 * v:.1f} cm/s ({r2:.3f})" for v, r2, _ in slopes
                                                       if r2 <= 0.98) +
                     f"; the slope {'falls' if falling else 'does not fall'} with the speed at every step ("
                     + ", ".join(f"{b:.3g}" for _, _, b in slopes) + " N/m), the paper's second point; "
                     f"{seeds(runs)} per depth so far.") if slopes else None)

    def sides_at_low_speed(self):
        """Figs. 17, 18: over the slow speeds (V <= 82.4 cm/s) the contacts fall fast on both sides, the top lift's
        magnitude falls with them, and the bottom lift rises (the paper's free-surface bump ahead of the intruder)."""
        numbers, runs, ok = [], [], []
        want = {"contacts_top": -1, "contacts_bottom": -1, "lift_top": +1, "lift_bottom": +1}
        for depth in (0.0375, 0.075, 0.15):
            parts, good = [], True
            for quantity, sign in want.items():
                v, m, s, n = self.t.series("circle", SPEED_BED, "speed", quantity, depth=depth)
                slow = v <= 0.824 + 1e-9
                if slow.sum() < 4:
                    break
                b, e = slope(v, m, s, slow)
                runs += list(n[slow])
                parts.append(f"{quantity.replace('_', ' ')} {pm(b, e)}")
                good = good and sign * b > 2 * e
            else:
                numbers.append(f"D = {depth * 100:.2f} cm: slopes over V ≤ 82.4 cm/s (per m/s) " + ", ".join(parts))
                ok.append(good)
        self.add("At low speeds the contacts on both sides of the circle fall fast, the top lift's magnitude falls "
                 "and the bottom lift rises", "17, 18",
                 "slopes of linear fits over V ≤ 82.4 cm/s: contacts on top and bottom < 0, top lift (negative) "
                 "and bottom lift > 0, each by > 2 s.e., at each depth", "; ".join(numbers), verdict_of(ok), runs,
                 series=(len(ok), 3))

    def bottom_low_speed_quadratic(self):
        """Fig. 17: the bottom lift shows 'only one evident quadratic regime at low speeds' (the fit to D = 15 cm)."""
        v, m, s, n = self.t.series("circle", SPEED_BED, "speed", "lift_bottom", depth=0.15)
        if len(v) < 8:
            self.add("Bottom lift on the circle has one quadratic regime at low speeds (D = 15 cm)", "17", "", "",
                     None, [])
            return
        k = low_speed_regime(v, m)
        low, every = eigen_fit(v[:k], m[:k], s[:k], 2), eigen_fit(v, m, s, 2)
        c, e = low["coefficients"], low["errors"]
        self.add("Bottom lift on the circle has one quadratic regime at low speeds, not a quadratic over all V "
                 "(D = 15 cm)", "17",
                 "degree-2 fit up to the bottom lift's minimum beyond 82.4 cm/s: R² > 0.9 and V² term > 3 s.e.; "
                 "over all 16 speeds R² < 0.9",
                 f"V ≤ {v[k - 1] * 100:.1f} cm/s: L_bottom = {c[0]:.3g} + {c[1]:.3g} V + ({pm(c[2], e[2])}) V², "
                 f"R² = {low['r2']:.4f}; all speeds: R² = {every['r2']:.4f}",
                 "reproduced" if low["r2"] > 0.9 and abs(c[2]) > 3 * e[2] and every["r2"] < 0.9 else "not reproduced",
                 n, discussion=(
                     f"A quadratic explains {low['r2']:.2f} of the low-speed regime's variation against "
                     f"{every['r2']:.2f} over all speeds, so the low speeds are the more quadratic part, as the paper "
                     "says; short of the test's 0.9 because the regime is flat-topped (the bottom lift stays near "
                     "its maximum from 41 to 82 cm/s, then falls faster than a parabola to its minimum; fig. 17).")
                 if low["r2"] <= 0.9 else None)

    def top_lift_depth(self):
        """Fig. 23: the top lift is linear in D only at 247 cm/s; at 61.8 and 165 cm/s it has two linear regimes."""
        numbers, runs, ok = [], [], []
        for speed in (0.618, 1.648, 2.472):
            d, m, s, n = self.t.series("circle", DEPTH_BED, "depth", "lift_top", speed=speed)
            if len(d) < 10:
                continue
            runs += list(n)
            (sa, ea), (sb, eb) = slope(d, m, s, slice(None, 5)), slope(d, m, s, slice(5, None))
            change = abs(sb - sa) / abs(sa)
            two = change > 0.2 and abs(sb - sa) > 3 * np.hypot(ea, eb)
            numbers.append(f"V = {speed * 100:.1f}: slope {pm(sa, ea)} N/m over D ≤ 18.75 cm, "
                           f"{pm(sb, eb)} beyond ({100 * change:.0f} % apart)")
            ok.append(two if speed < 2.4 else not two)
        self.add("Top lift on the circle against D: one line at 247 cm/s, two linear regimes at 61.8 and 165 cm/s",
                 "23", "slopes of lines over D = 3.75-18.75 and 22.5-37.5 cm: more than 20 % and 3 s.e. apart at "
                 "61.8 and 164.8 cm/s, not at 247.2 cm/s", "; ".join(numbers), verdict_of(ok), runs,
                 series=(len(ok), 3))

    def contacts_depth(self):
        """Fig. 24: the contact numbers grow fast with D when shallow and slowly when deep."""
        numbers, runs, ok, flat = [], [], [], []
        for speed in (0.618, 1.648, 2.472):
            for side in ("top", "bottom"):
                d, m, s, n = self.t.series("circle", DEPTH_BED, "depth", f"contacts_{side}", speed=speed)
                if len(d) < 10:
                    continue
                runs += list(n)
                shallow, deep = slope(d, m, s, slice(None, 3))[0], slope(d, m, s, slice(6, None))[0]
                numbers.append(f"V = {speed * 100:.1f} {side}: {shallow:.3g} → {deep:.3g} per m")
                ok.append(shallow > 1.5 * deep)
                if not ok[-1]:
                    flat.append(f"{side} at {speed * 100:.1f} cm/s ({shallow:.3g} and {deep:.3g} per m)")
        self.add("The contact numbers on top and bottom of the circle have two regimes with D: fast growth when "
                 "shallow, slower when deep", "24",
                 "slope over D = 3.75-11.25 cm > 1.5 x slope over D = 26.25-37.5 cm, each side and speed",
                 "; ".join(numbers), verdict_of(ok), runs, series=(len(ok), 6), discussion=(
                     "No slower deep regime for the " + "; ".join(flat) + ", while the other series show the "
                     "paper's two regimes. 164.8 cm/s is the speed at which depth suppresses the flow's detachment "
                     "(fig. 22's inset, the claim on it above): deeper, contacts come back on the rear of the "
                     "circle, so its contact numbers keep growing with D where the others level off.")
                 if flat else None)

    def flat_side_depth(self):
        """Fig. 25: the flat side's lift does not depend on D at high speed and low depth (the flow detaches there),
        and grows from the depth where detachment is suppressed; in the other cases the lift grows ~linearly in D."""
        numbers, runs, ok, failed = [], [], [], []
        for shape, flat, curved in (("half-circle", "bottom", "top"), ("inverted-half-circle", "top", "bottom")):
            for speed in (0.618, 2.472):
                for side in (flat, curved):
                    d, m, s, n = self.t.series(shape, DEPTH_BED, "depth", f"lift_{side}", speed=speed)
                    if len(d) < 10:
                        continue
                    runs += list(n)
                    name = f"{shape} {side}{' (flat)' if side == flat else ''} V = {speed * 100:.1f}"
                    if side == flat and speed > 2:
                        shallow, deep = slope(d, m, s, slice(None, 4))[0], slope(d, m, s, slice(6, None))[0]
                        numbers.append(f"{name}: slope {shallow:.3g} N/m over D ≤ 15 cm, {deep:.3g} over D ≥ 26.25 cm")
                        ok.append(abs(shallow) < 0.25 * abs(deep))
                    else:
                        f = eigen_fit(d, m, s, 1)
                        numbers.append(f"{name}: linear R² = {f['r2']:.4f}")
                        ok.append(f["r2"] > 0.98)
                    if not ok[-1]:
                        failed.append(name)
        self.add("The flat side's lift is independent of D at high speed and low depth, then grows; in the other "
                 "cases the half-circles' top and bottom lifts grow about linearly with D", "25",
                 "at 247.2 cm/s the flat side's slope over D ≤ 15 cm below a quarter of its slope over D ≥ 26.25 cm; "
                 "every other side and speed a line over the 10 depths with R² > 0.98", "; ".join(numbers),
                 verdict_of(ok), runs, series=(len(ok), 8), discussion=(
                     "Not linear to R² > 0.98: " + "; ".join(failed) + ".") if failed else None)

    def drag_size(self, table):
        """Beyond the paper: drag against d_I (config/sweep-paper-drag-size.toml)."""
        numbers, runs, ok, bent, fits = [], [], [], [], []
        if os.path.exists(table):
            c = load_results(table).columns
            for speed in (0.618, 2.472):
                for depth in (0.075, 0.15):
                    r = np.flatnonzero(np.isclose(c["speed"], speed) & np.isclose(c["depth"], depth) & (c["runs"] > 0))
                    r = r[np.argsort(c["intruder.diameter"][r])]
                    if len(r) < 3:
                        continue
                    d_i, m, s = c["intruder.diameter"][r], c["drag_mean"][r], c["drag_sem"][r]
                    runs += list(c["runs"][r])
                    lin = eigen_fit(d_i, m, s, 1)
                    line = (f"V = {speed * 100:.1f}, D = {depth * 100:.1f}: R = {lin['coefficients'][0]:.3g} + "
                            f"{lin['coefficients'][1]:.3g} d_I, R² = {lin['r2']:.4f}")
                    good = lin["r2"] > 0.98
                    if len(r) >= 4:
                        q = eigen_fit(d_i, m, s, 2)
                        curv = abs(q["coefficients"][2]) / q["errors"][2] if q["errors"][2] > 0 else np.inf
                        line += f", curvature {curv:.1f} s.e."
                        good = good and curv < 3
                    numbers.append(line)
                    ok.append(good)
                    fits.append((lin["r2"], lin["coefficients"][0], lin["errors"][0]))
                    if not good:
                        bent.append(f"V = {speed * 100:.1f} cm/s, D = {depth * 100:.1f} cm")
        self.add("Beyond the paper: drag is linear in d_I (the paper's preliminary result), at 2 speeds and 2 depths",
                 "beyond-drag-vs-diameter", "linear fit over d_I = 1.27-5.08 cm with R² > 0.98 and a degree-2 "
                 "curvature below 3 s.e.", "; ".join(numbers),
                 verdict_of(ok), runs, series=(len(ok), 4), discussion=(
                     f"A straight line explains the drag's growth with d_I to R² ≥ {min(f[0] for f in fits):.3f} in "
                     "every cell, which is what the paper's preliminary claim can rest on; with "
                     f"{seeds(runs)} per point the degree-2 term is resolved at " + "; ".join(bent) +
                     ", where the drag grows faster than d_I. " +
                     ("The lines' intercepts are positive beyond 3 s.e. in every cell, so the drag is affine in d_I, "
                      "not proportional to it. " if all(c > 3 * e for _, c, e in fits) else "")) if bent else None)

    def steady_drag(self, table):
        """Beyond the paper: is the drag steady over its window? (results/accuracy/drag_length.py, from the digests)"""
        numbers, runs, ok = [], [], []
        if os.path.exists(table):
            with open(table) as fh:
                rows = list(csv.DictReader(line for line in fh if not line.startswith("#")))
            for r in rows:
                bias, se = float(r["half_window_drag_bias_pct"]), float(r["half_window_drag_bias_se_pct"])
                numbers.append(f"V = {float(r['speed']) * 100:.1f}: {pm(bias, se, 2)} %")
                runs.append(int(r["replicas"]))
                ok.append(abs(bias) < 2 * se)
        self.add("Beyond the paper: the drag is steady over the window it is averaged over (the paper's mean "
                 "assumes it)", "accuracy/drag-along-travel", "the window's first half against the whole window, "
                 "within 2 s.e. of zero at every speed (pooled over shapes, depths and seeds)",
                 "; ".join(numbers) + " (the drag rises along the whole travel: docs/accuracy.md, \"The drag length\")",
                 # A claim about every speed at once: partly only if most speeds pass.
                 None if not ok else "reproduced" if all(ok) else "partly" if 2 * sum(ok) > len(ok) else
                 "not reproduced", runs, series=(len(ok), len(SPEEDS)), discussion=(
                     "The paper averages over its whole drag and does not say whether the drag was steady. Ours "
                     "rises along the travel at every speed, by a few per cent over the window, so a drag shorter "
                     "or longer than the paper's 270 d1 measures another mean; every number here is averaged over "
                     "the paper's window (docs/model.md, \"The drag and its measurements\"), which makes the "
                     "comparison like for like and the paper's means, like ours, means over a drift."))

    def tally(self):
        count = {}
        for row in self.rows:
            key = row[4].split(" (")[0]
            count[key] = count.get(key, 0) + 1
        order = ("reproduced", "partly", "not reproduced", "not measured yet")
        provisional = sum("provisional" in row[4] for row in self.rows)
        return (f"Verdicts: {len(self.rows)} claims — " + ", ".join(f"{count.get(k, 0)} {k}" for k in order) +
                f"; {provisional} of the measured ones provisional (fewer than {PROVISIONAL} seeds or not every "
                "series yet).")

    def write(self, path):
        lines = ["# Reproduction of Potiguar & Ding, claim by claim", "",
                 "Generated by `/usr/bin/python3 results/paper/claims.py` from `results/paper-figures.{csv,h5}` "
                 "(the figures campaign, `results/paper/run.sh`; the figures: `results/paper/figures.py` → "
                 "`results/figures/`). Numbers are means over seeds ± their standard error; each verdict applies "
                 "the test in its row to those numbers and is marked provisional below 3 seeds. Readings of the "
                 "paper: docs/model.md; the top/bottom split of a half-circle is about its flat side's line (the "
                 "flat side is the bottom of the half-circle and the top of the inverted one).", "",
                 f"Campaign state: {int((self.t.c['runs'] > 0).sum())} of {len(self.t.c['runs'])} table rows "
                 f"measured, {int(self.t.c['runs'].sum())} of {int(self.t.c['planned'].sum())} replicas.", "",
                 "Where the paper is ambiguous, the reading used: fig. 2 does not name its shape (the circle); "
                 "the speeds quoted as 10.2, 61.7, 81.3, 168 cm/s are the grid's 10.3, 61.8, 82.4, 164.8; the "
                 "depths 22.00-33.25 cm of figs. 21-22 are the grid's 22.5-33.75 cm; the speed studies run on the "
                 "31276-grain bed and the depth studies on the 46900-grain bed, as the paper's "
                 "\"Simulation design\" says; fig. 15's field (268 cm/s) and fig. 16's packing (247 cm/s) are "
                 "each at the speed of its caption; \"rear\" contacts are those with |φ| > π/2, φ measured from "
                 "the leading point; the flat side's lift of fig. 20 is the lift on the half on the flat side of the "
                 "centre line, corners included (the paper says the fast flow touches the flat side only at its "
                 "leading point; `lift_flat` in the table is the flat segment alone); fig. 17's quadratic fit of the "
                 "bottom lift at D = 15 cm is over its low-speed regime (up to its minimum beyond 82.4 cm/s), where "
                 "the paper says the fit shows the regime; a \"two-regime\" curve against D (figs. 23, 24) is "
                 "tested by the slopes of its shallow and deep halves. Fig. 1 is a schematic in the "
                 "paper, a frame of our bed here.", "",
                 "Magnitudes carry the regularisation of friction at zero slip, which the paper does not state (its "
                 "law is the literal sign law): per factor of two of the slip cap's fraction eta our drag moves "
                 "by 1-3 % 7.5 cm deep and by 4 % (2.47 m/s) to 10 % (0.206 m/s) 30 cm deep, the deep lift by "
                 "~0.01 N (docs/accuracy.md, \"The seventh session\": 3-5 paired seeds per point). Every number "
                 "here is at eta = 0.2; the claims test shapes, orders and signs, and the shapes share the law.", "",
                 self.tally(), "",
                 "| claim | figure | test | our numbers | verdict |", "|---|---|---|---|---|"]
        for row in self.rows:
            # A "|" inside a cell (|φ|) would end it: GitHub's tables take it escaped.
            lines.append("| " + " | ".join(str(cell).replace("|", "\\|") for cell in row) + " |")
        differs = [(row, text) for row, text in zip(self.rows, self.discussions)
                   if text and row[4].startswith(("partly", "not reproduced"))]
        if differs:
            lines += ["", "## Where our numbers differ from the paper", ""]
            lines += [f"- **{row[0]}** (fig. {row[1]}; {row[4]}). {text}" for row, text in differs]
        lines += [""]
        with open(path + ".tmp", "w") as fh:
            fh.write("\n".join(lines))
        os.replace(path + ".tmp", path)


def main():
    args = table_cli.parse_args(__doc__, os.path.join(ROOT, "results", "REPRODUCTION.md"))
    c = Claims(Table(args.table))
    for step in (c.drag_quadratic, c.drag_low_speed_deviation, c.drag_linear_in_depth, c.shapes_compared, c.lift,
                 c.lift_depth, c.lift_depth_onset, c.contacts, c.trail, c.detachment_suppressed, c.flat_plateau,
                 c.sides, c.sides_at_low_speed, c.bottom_low_speed_quadratic, c.top_lift_depth, c.contacts_depth,
                 c.flat_side_depth):
        step()
    c.surface_and_trail(os.path.join(HERE, "snapshots"))
    c.drag_size(os.path.join(ROOT, "results", "paper-drag-size.csv"))
    c.steady_drag(os.path.join(ROOT, "results", "accuracy", "drag-length-by-speed.csv"))
    c.write(args.out)
    print(f"claims: {len(c.rows)} rows in {args.out}")


if __name__ == "__main__":
    main()
