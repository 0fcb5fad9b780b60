#!/usr/bin/python3
"""The speed-accuracy charts, from the CSV files chart.py writes and nothing else.

    plots.py [DIR]      (default: this folder; DIR/speedAccuracy.csv, DIR/curves.csv)

speedAccuracy.png: error against CPU time, one panel per measure, log-log, Pareto front and
noise floor; every point labelled (points at the same place share one label), no label over
another or over a point; the legend below the panels.
curves.png: the outlet theta, its difference from the reference's and the mean particle
theta against time, coloured by group as in speedAccuracy.png, the legend beside the panels.
Without DIR/curves.csv (a sweep run before chart.py wrote it) curves.png is not drawn.
"""
import csv
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "scripts"))
from plotLabels import place_labels     # noqa: E402

# group (sweep.py) -> legend entry, marker, colour
GROUPS = {
    "flagship": ("the flagship's settings", "*", "k"),
    "earlier flagship": ("the flagship's earlier settings", "*", "0.55"),
    "CFD step (E 1e7)": ("CFD step (E 1e7, DEM step at the advisor's limit)", "D", "tab:red"),
    "E 1e7 demDeltaT auto": ("E 1e7 demDeltaT auto", "s", "tab:cyan"),
    "E 3e7 at the advisor's limit": ("E 3e7 at the advisor's limit", "^",
                                               "tab:green"),
    "E/none": ("softer E, conductionCorrection none", "o", "tab:red"),
    "E/ZhouYuZulli": ("softer E, conductionCorrection ZhouYuZulli", "s", "tab:blue"),
    "E/Morris": ("softer E, conductionCorrection Morris", "^", "tab:green"),
    "coupling N": ("CFD step (DEM step kept)", "D", "tab:purple"),
    "CFD step": ("CFD step, demDeltaT auto", "D", "tab:purple"),
    "E (softer)": ("softer E, demDeltaT auto", "s", "tab:blue"),
    "void fraction": ("cellVoidFraction centre", "P", "tab:orange"),
    "mesh": ("coarser mesh (cells across x along)", "X", "tab:brown"),
    "combined": ("combined", "h", "tab:olive"),
}
MEASURES = [
    ("err_outlet", "pareto_outlet", "outlet T: RMS error of theta",
     "RMS of theta - theta_ref over the run [-]"),
    ("err_t50", "pareto_t50", "outlet T: error of t50 (theta = 0.5)",
     "|t50 - t50_ref| [s]"),
    ("err_Tp", "pareto_Tp", "mean particle T: RMS error of theta",
     "RMS of theta - theta_ref over the run [-]"),
]
FLOOR = 1e-5        # a zero error (the reference) drawn at this value of the log axis


def number(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return None


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def short(name):
    return name.replace("_ZhouYuZulli", " ZYZ").replace("_", " ")


def clusters(points):
    """Points (cpu, err, name) at one place (errors within 1 %, CPU within 6 %) as one label."""
    out = []
    for c, e, n in sorted(points, key=lambda p: (p[2] != "flagship", p[0])):
        for cl in out:
            if abs(np.log(e / cl[1])) < 0.01 and abs(np.log(c / cl[0])) < 0.06:
                cl[2].append(n)
                break
        else:
            out.append([c, e, [n]])
    return out


def label_text(names):
    lines, line = [], ""
    for n in map(short, names):
        part = n if not line else line + " = " + n
        if line and len(part) > 26:
            lines.append(line + " =")
            line = n
        else:
            line = part
    return "\n".join(lines + [line])


def decade(ax):
    """At least a factor of 10 on the error axis, so that a spread of 20 % does not fill the
    panel; plain numbers on both axes."""
    lo, hi = ax.get_ylim()
    if hi / lo < 10:
        mid = np.sqrt(lo * hi)
        ax.set_ylim(mid / np.sqrt(10), mid * np.sqrt(10))
    fmt = matplotlib.ticker.FuncFormatter(lambda v, _: "%g" % v)
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_formatter(fmt)
        axis.set_minor_locator(matplotlib.ticker.LogLocator(subs=(2, 5)))
        axis.set_minor_formatter(fmt)


def chart(rows, out):
    ref = next(r for r in rows if r["name"] == "reference")
    noise = next((r for r in rows if r["name"] == "noiseFloor"), None)
    var = [r for r in rows if r["group"] not in ("reference", "noise", "noise pair")
           and number(r["err_outlet"]) is not None]
    end = number(ref["end"])
    fig, axs = plt.subplots(1, 3, figsize=(17, 6.8))
    fig.subplots_adjust(left=0.055, right=0.99, top=0.86, bottom=0.24, wspace=0.22)
    handles = {}
    for ax, (key, pkey, title, ylabel) in zip(axs, MEASURES):
        pts = [(number(r["cpu"]), max(number(r[key]), FLOOR), r["name"], r["group"])
               for r in var if number(r.get(key)) is not None]
        for c, e, n, g in pts:
            lab, mk, col = GROUPS.get(g, (g, "v", "grey"))
            h = ax.scatter(c, e, marker=mk, color=col, s=150 if g == "flagship" else 55,
                           zorder=3, edgecolor="white", linewidth=0.5)
            handles.setdefault(lab, h)
        front = sorted((number(r["cpu"]), max(number(r[key]), FLOOR)) for r in var
                       if r.get(pkey) == "yes")
        if front:
            h, = ax.step([f[0] for f in front], [f[1] for f in front], where="post", color="k",
                         lw=1, ls="--", zorder=2)
            handles.setdefault("Pareto front (no variant is both cheaper and closer)", h)
        if noise and number(noise.get(key)) is not None:
            h = ax.axhline(number(noise[key]), color="0.45", lw=1, ls="-.")
            note = noise.get("note", "")
            pairs = sum(1 for r in rows if r["group"] == "noise pair")
            if pairs:                             # the floor is the mean over twin pairs
                pair = "mean distance of %d pairs of twin runs" % pairs
            else:                                 # an earlier chart: one pair, in the note
                pair = note.replace("RMS difference ", "").split(" (")[0]
                pair = (pair.replace(" - ", " against ") if pair
                        else "flagship_N201 against flagship")
            handles.setdefault("noise floor: %s (differences below it mean nothing)" % pair, h)
        h = ax.axvline(number(ref["cpu"]), color="0.6", lw=0.8, ls=":")
        handles.setdefault("CPU time of the reference (%.0f s)" % number(ref["cpu"]), h)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.margins(x=0.12, y=0.15)
        decade(ax)
        ax.set_xlabel("CPU time of the run [s]")
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=11)
        ax.grid(True, which="both", alpha=0.25)
        place_labels(ax, [(c, e, label_text(ns)) for c, e, ns in
                          clusters([(c, e, n) for c, e, n, _ in pts])])
    fig.legend(list(handles.values()), list(handles.keys()), loc="lower center", ncol=3,
               fontsize=9, frameon=False, bbox_to_anchor=(0.5, 0.03))
    span = ("the flagship's %g s (heating, cold water from 15 s)" % end if end > 15
            else "the shortened flagship, %g s of heating" % end)
    fig.suptitle("Speed against accuracy: %s; reference "
                 "E %g Pa, %s, CFD step %g s, %s DEM steps per CFD step\n"
                 "theta = (T - T0)/(Tin - T0): an error of 0.01 is 0.75 K"
                 % (span, number(ref["E"]), ref["conductionCorrection"], number(ref["deltaT"]),
                    ref["N"]), fontsize=11)
    failed = ["%s: %s" % (r["name"], r["note"]) for r in rows if r["ok"] == "False"]
    if failed:
        fig.text(0.01, 0.005, "did not finish (not on the chart): " + "; ".join(failed),
                 fontsize=7, va="bottom", wrap=True)
    fig.savefig(os.path.join(out, "speedAccuracy.png"), dpi=80)
    plt.close(fig)


def curves(rows, path, out):
    with open(path, newline="") as f:
        r = csv.reader(f)
        head = next(r)
        data = np.array([[float(x) for x in line] for line in r])
    t = data[:, 0]
    col = {h: data[:, i] for i, h in enumerate(head)}
    group = {row["name"]: row["group"] for row in rows}
    names = [h[:-len(":outlet")] for h in head if h.endswith(":outlet")]
    end = t[-1]
    fig, axs = plt.subplots(1, 3, figsize=(17, 5.2))
    fig.subplots_adjust(left=0.045, right=0.85, top=0.88, bottom=0.12, wspace=0.25)
    styles = ["-", "--", ":", "-."]
    used = {}
    for n in names:
        g = group.get(n, "")
        if n == "reference":
            kw = dict(color="0.6", lw=3.2, ls="-", zorder=1)
        else:
            k = used.get(g, 0)
            used[g] = k + 1
            kw = dict(color=GROUPS.get(g, ("", "", "grey"))[2], lw=1.1,
                      ls=styles[k % len(styles)], zorder=2)
        axs[0].plot(t, col[n + ":outlet"], label=short(n), **kw)
        if n != "reference":
            axs[1].plot(t, col[n + ":outlet"] - col["reference:outlet"], **kw)
        if n + ":Tp" in col:
            axs[2].plot(t, col[n + ":Tp"], **kw)
    start = max(0.0, end - 2.5) if end <= 5 else 2.5
    for ax in axs[:2]:
        ax.set_xlim(start, end)
    axs[0].set_ylim(-0.02, 1.02)
    axs[2].set_ylim(-0.02, 1.02)
    axs[0].axhline(0.5, color="0.6", lw=0.6, ls=":")
    axs[1].axhline(0, color="0.6", lw=0.6)
    for ax, title, yl in zip(axs, ["outlet T (reference: thick grey)",
                                   "outlet T: difference from the reference",
                                   "mean particle T"],
                             ["theta of the outlet T [-]", "theta - theta_ref [-]",
                              "theta of the mean particle T [-]"]):
        ax.set_xlabel("t [s]")
        ax.set_ylabel(yl)
        ax.set_title(title, fontsize=11)
        ax.grid(alpha=0.3)
    fig.legend(*axs[0].get_legend_handles_labels(), loc="center right", fontsize=8,
               frameon=False, title="variant", title_fontsize=9)
    fig.suptitle("The curves of speedAccuracy.png: theta = (T - T0)/(Tin - T0) against time",
                 fontsize=11)
    fig.savefig(os.path.join(out, "curves.png"), dpi=70)
    plt.close(fig)


def plot(out):
    rows = read_rows(os.path.join(out, "speedAccuracy.csv"))
    chart(rows, out)
    written = ["speedAccuracy.png"]
    path = os.path.join(out, "curves.csv")
    if os.path.exists(path):
        curves(rows, path, out)
        written.append("curves.png")
    print("plots.py: wrote %s in %s" % (", ".join(written), out))


if __name__ == "__main__":
    plot(sys.argv[1] if len(sys.argv) > 1 else HERE)
