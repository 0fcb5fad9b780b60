#!/usr/bin/env python3
"""Draw the stability map from stabilityMap's CSV files.

    plotMap.py [map.csv [failures.csv [prefix]]]

Writes <prefix>Errors.png (error measure against dt / predicted limit, one panel per
experiment, unstable runs crossed) and <prefix>Strips.png (stable / overshooting / unstable
against dt / predicted limit, one strip per method). The advisor's predicted limit is the
vertical line at 1, the issue's factor-2 band around it is shaded, and each method's measured
failure (failures.csv) is a dotted line in its colour.
"""
import csv
import math
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

mapName = sys.argv[1] if len(sys.argv) > 1 else "map.csv"
failName = sys.argv[2] if len(sys.argv) > 2 else "failures.csv"
prefix = sys.argv[3] if len(sys.argv) > 3 else "stabilityMap"

rows = list(csv.DictReader(open(mapName)))
fails = list(csv.DictReader(open(failName)))

experiments = ["contact", "thermal", "drag", "coupling"]
titles = {
    "contact": "contact (velocity Verlet, elastic Hertz impact)\nlimit: dtMechanical = min(0.3 t_R, t_c/20)",
    "thermal": "particle temperature (convection to a fixed T_f)\nlimit: thermalExplicit = m c/(sum H + hS)",
    "drag": "drag, 100 um glass in air\nlimit: dragRelaxation = m/beta",
    "coupling": "coupling, dense layer of 1 mm glass in water (alpha 0.476)\n"
                "limit: -(m/beta) ln(1 - 2 alpha^2) (CFD step; DEM step for response)",
}
errLabel = {
    "contact": "|KE after / KE before - 1| (worst of 8 phases)",
    "thermal": "max |T - T_exact| / |T0 - T_f|",
    "drag": "max |v - v_ref| / v_terminal (fall from rest)",
    "coupling": "growth of the layer's mean velocity over the run's second half",
}
# the growth criterion is the one the test asserts; overshoot onsets are drawn too
failCriterion = {"contact": None, "thermal": "grows", "drag": "grows",
                 "coupling": "collective motion grows"}

ERR_MIN, ERR_MAX = 1e-17, 1e3


def methods(exp):
    seen = []
    for r in rows:
        if r["experiment"] == exp and r["method"] not in seen:
            seen.append(r["method"])
    return seen


def clip(e):
    e = float(e)
    if math.isnan(e) or e > ERR_MAX:
        return ERR_MAX
    return max(e, ERR_MIN)


def failureOf(exp, method, criterion=None):
    for f in fails:
        if f["experiment"] == exp and f["method"] == method and (
                criterion is None or f["criterion"] == criterion):
            v = float(f["failure_ratio"])
            return v if math.isfinite(v) else None
    return None


colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]

# ---- error panels
fig, axes = plt.subplots(1, 4, figsize=(22, 5.8))
for ax, exp in zip(axes, experiments):
    ax.axvspan(0.5, 2.0, color="0.92", zorder=0, label="factor 2 of the limit")
    ax.axvline(1.0, color="k", lw=1.5, label="advisor's limit")
    if exp == "contact":
        ax.axhline(1e-3, color="0.4", ls="--", lw=1, label="failure: 1e-3")
    if exp == "coupling":
        ax.axhline(1.0, color="0.4", ls="--", lw=1, label="growth 1 (a failure when also above the kick)")
    for k, m in enumerate(methods(exp)):
        c = colours[k % len(colours)]
        pts = [r for r in rows if r["experiment"] == exp and r["method"] == m]
        x = [float(r["ratio"]) for r in pts]
        y = [clip(r["error"]) for r in pts]
        ax.plot(x, y, "-", color=c, lw=1, label=m)
        xs = [a for a, r in zip(x, pts) if r["stable"] == "1"]
        ys = [b for b, r in zip(y, pts) if r["stable"] == "1"]
        xu = [a for a, r in zip(x, pts) if r["stable"] != "1"]
        yu = [b for b, r in zip(y, pts) if r["stable"] != "1"]
        ax.plot(xs, ys, "o", ms=3, color=c)
        ax.plot(xu, yu, "x", ms=5, color=c)
        f = failureOf(exp, m, failCriterion[exp])
        if f:
            ax.axvline(f, color=c, ls=":", lw=1.5)
        p = failureOf(exp, m, "predicted: linear model with slip exponent")
        if p and exp == "coupling":
            ax.plot([p], [ERR_MAX], "v", ms=8, color=c)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylim({"contact": 1e-7, "thermal": ERR_MIN, "drag": 1e-4, "coupling": 1e-6}[exp],
                ERR_MAX * 3)
    ax.set_xlabel("dt / predicted limit")
    ax.set_ylabel(errLabel[exp])
    ax.set_title(titles[exp], fontsize=9)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
fig.suptitle("Stability map: o stable, x unstable; dotted: measured failure; "
             "triangle: the coupling's linear model with the drag's slip exponent "
             "(contact: |dE/E| > 1e-3; relaxations: a perturbation grows); "
             f"errors above {ERR_MAX:g} or infinite drawn at {ERR_MAX:g}", fontsize=9)
fig.tight_layout()
fig.savefig(prefix + "Errors.png", dpi=120)

# ---- strips: stable (green), stable but overshooting (orange), unstable (red)
labels = []
for exp in experiments:
    for m in methods(exp):
        labels.append((exp, m))
fig, ax = plt.subplots(figsize=(12, 0.45 * len(labels) + 1.6))
state = {"stable": "tab:green", "overshoots": "tab:orange", "unstable": "tab:red"}
for i, (exp, m) in enumerate(labels):
    pts = [r for r in rows if r["experiment"] == exp and r["method"] == m]
    x = [float(r["ratio"]) for r in pts]
    for j, r in enumerate(pts):
        lo = x[j] / math.sqrt(x[1] / x[0]) if j == 0 else math.sqrt(x[j - 1] * x[j])
        hi = x[j] * math.sqrt(x[1] / x[0]) if j == len(pts) - 1 else math.sqrt(x[j] * x[j + 1])
        s = "unstable" if r["stable"] != "1" else ("overshoots" if r["oscillates"] == "1" else "stable")
        ax.barh(i, hi - lo, left=lo, height=0.7, color=state[s], edgecolor="none")
    f = failureOf(exp, m, failCriterion[exp])
    if f:
        ax.plot([f, f], [i - 0.4, i + 0.4], "k-", lw=2)
        ax.text(f * 1.08, i, f"{f:.3g}", va="center", fontsize=7)
ax.axvline(1.0, color="k", lw=1)
ax.axvline(0.5, color="k", lw=0.6, ls="--")
ax.axvline(2.0, color="k", lw=0.6, ls="--")
ax.set_yticks(range(len(labels)))
ax.set_yticklabels([f"{e}: {m}" for e, m in labels], fontsize=8)
ax.set_xscale("log")
ax.set_xlabel("dt / predicted limit (solid: the advisor's limit; dashed: factor 2; "
              "black tick: measured failure)")
for s, c in state.items():
    ax.barh(0, 0, color=c, label=s)
ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, 1.12), ncol=3)
ax.invert_yaxis()
fig.tight_layout()
fig.savefig(prefix + "Strips.png", dpi=120)
print("wrote", prefix + "Errors.png", "and", prefix + "Strips.png")
