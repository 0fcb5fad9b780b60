#!/usr/bin/python3
"""The speed-accuracy chart from the results of sweep.py.

    chart.py [--work DIR] [--out DIR] [--import DIR ...]

--import DIR takes the variants of a committed chart (DIR/speedAccuracy.csv, DIR/curves.csv:
outlet and mean particle theta on the 0.01 s grid, 4 digits) as if run again, their names
prefixed "DIR:" (the reference keeps its name, and the earlier flagship is in the group
"earlier flagship"); the reference is DIR's when the work folder has none. Their bedExit and
monitor errors are not in the files.

Errors of a variant against the reference, on a common time grid (every 0.01 s from 0.01 s
to the sweep's end; the curves are interpolated linearly), as RMS differences of the normalised
temperature theta = (T - T0)/(Tin - T0) (seed eq. 16; T0 = 25 C, Tin = 100 C, so 0.01 is
0.75 K):
    err_outlet   fluid T at the outlet (surfaceFieldValue outletT, areaAverage of T on patch
                 outlet), RMS over the whole span (the heat reaches the outlet after ~3 s)
    err_t50      |t50 - t50_ref|, t50 the first time the outlet theta reaches 0.5 (linear
                 interpolation of the written curve) [s]: a second, less noisy measure
    err_Tp       mean particle temperature (bed.dat, Tp_mean)
    err_t50_cooling  for a sweep past the flagship's switch to cold water at 15 s: |t50c -
                 t50c_ref|, t50c the first time after 15 s that the outlet theta falls to 0.5,
                 from 15 s [s] (in the CSV only)
    err_bedExit, err_monitor  fluid T on the planes y = 0.1215 m / the flagship's monitor plane
                 y = 0.2015 m (in the CSV only, where the run wrote them)
Cost: cpu, the solver's ExecutionTime [s] (CPU time of the process; clock = ClockTime, the
wall time, is in the CSV too).
Noise floor: the same measures between a run and its twin of group noise (a DEM step 0.2-0.6 %
shorter, named <run>_N<steps>), for every pair of the flagship's family and of the reference's;
a row per pair, and the floor (row noiseFloor) their mean. Those of the work folder, else of an
import.
Writes <out>/speedAccuracy.csv (the errors), curves.csv (the curves on the grid), then
plots.py draws speedAccuracy.png and curves.png from those two files alone.
"""
import argparse, csv, functools, glob, json, os
import numpy as np

import plots

HERE = os.path.dirname(os.path.abspath(__file__))
T0, TIN = 298.15, 373.15


def load(path, col=1):
    if not os.path.exists(path):
        return None
    rows = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        try:
            rows.append((float(f[0]), float(f[col])))
        except (ValueError, IndexError):
            pass
    return np.array(rows) if rows else None


@functools.lru_cache(maxsize=None)     # read once per results folder (asked several times)
def curves(res):
    return dict(Tp=load(os.path.join(res, "bed.dat"), 1),
                bedExit=load(os.path.join(res, "bedExitT.dat")),
                monitor=load(os.path.join(res, "monitorT.dat")) if os.path.exists(
                    os.path.join(res, "monitorT.dat")) else load(os.path.join(res, "monitorHighT.dat")),
                outlet=load(os.path.join(res, "outletT.dat")),
                porosity=load(os.path.join(res, "bed.dat"), 4))


# A curve may end this much before the grid (a CFD step of 0.032 s stops at 29.984 s of a
# 30 s run); its last value is held over the rest [s].
END_SLACK = 0.05


def theta(c, grid):
    if c is None or len(c) < 2 or c[-1, 0] < grid[-1] - END_SLACK:
        return None
    return (np.interp(grid, c[:, 0], c[:, 1]) - T0) / (TIN - T0)


def crossing(c, level, rising, after=-np.inf):
    """First time after `after` that the outlet theta of curve c reaches level from below
    (rising) or falls to it (linear interpolation from the sample before), None if never."""
    if c is None or len(c) < 2 or c[-1, 0] <= after:
        return None
    th = (c[:, 1] - T0) / (TIN - T0)
    hit = th >= level if rising else th <= level
    k = np.nonzero((c[:, 0] > after) & hit)[0]
    if len(k) == 0 or k[0] == 0:
        return None
    i = k[0]
    return float(c[i - 1, 0] + (level - th[i - 1]) * (c[i, 0] - c[i - 1, 0]) / (th[i] - th[i - 1]))


def t50(c, level=0.5):
    """First time the outlet theta reaches level, None if never."""
    return crossing(c, level, rising=True)


def t50cooling(c, switch=15.0, level=0.5):
    """First time after the switch to cold water (the flagship's 15 s) that the outlet theta
    falls to level, measured from the switch, None if never."""
    t = crossing(c, level, rising=False, after=switch)
    return None if t is None else t - switch


def pareto(points, ctol=1.05, etol=1.05):
    """Indices of the points (cost, err) no other point beats: at least as good in both (within
    the factors ctol, etol) and better than that in one. CPU times within 5 % are not told
    apart: in the outlet sweep runs doing the same work (flagship, E2300x_none, E2300x_Morris:
    same mechanics, conduction negligible) took 154-158 s; errors within 5 %."""
    idx = []
    for i, (c, e) in enumerate(points):
        if not any((c2 <= c * ctol and e2 <= e * etol) and (c2 * ctol < c or e2 * etol < e)
                   for j, (c2, e2) in enumerate(points) if j != i):
            idx.append(i)
    return sorted(idx, key=lambda i: points[i][0])


def thetas(m, grid):
    """theta of each curve of a variant on the grid (None where it has none): from its
    results folder, or (imported) from the committed curves."""
    if "imported" in m:
        return {k: m["imported"].get(k) for k in ["Tp", "bedExit", "monitor", "outlet"]}
    c = curves(m["dir"])
    return {k: theta(c[k], grid) for k in ["Tp", "bedExit", "monitor", "outlet"]}


def t50of(m):
    return m["t50"] if "imported" in m else t50(curves(m["dir"])["outlet"])


def num(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return None


def imported(folder, keepReference=True):
    """The finished variants of a committed chart folder, as metas with their curves (its
    reference only if keepReference: a chart has one reference)."""
    tag = os.path.basename(os.path.normpath(folder))
    rows = list(csv.DictReader(open(os.path.join(folder, "speedAccuracy.csv"))))
    cr = list(csv.DictReader(open(os.path.join(folder, "curves.csv"))))
    grid = np.array([float(r["t"]) for r in cr])
    out = []
    for r in rows:
        if r["name"] == "noiseFloor" or r["ok"] != "True":
            continue
        if r["name"] == "reference" and not keepReference:
            continue
        th = {}
        for k in ("outlet", "Tp"):
            col = "%s:%s" % (r["name"], k)
            if cr and col in cr[0]:
                th[k] = np.array([float(x[col]) for x in cr])
        mesh = tuple(int(v) for v in r["mesh"].split("x"))
        ref = r["name"] == "reference"     # the chart's reference keeps its name
        group = "earlier flagship" if r["group"] == "flagship" else r["group"]
        out.append(dict(name=r["name"] if ref else "%s:%s" % (tag, r["name"]), group=group,
                        E=num(r["E"]),
                        corr=r["conductionCorrection"], cvf=r["cellVoidFraction"],
                        dt=num(r["deltaT"]), demDeltaT=num(r["demDeltaT"]), N=num(r["N"]),
                        advisor=dict(mechLimit=num(r["advisorLimit"])), mesh=mesh,
                        end=num(r["end"]), ok=True, cpu=num(r["cpu"]), clock=num(r["clock"]),
                        phaseTotal=num(r["phaseTotal"]), phases=dict(
                            DEM=(num(r["DEMshare"]) or 0) * (num(r["phaseTotal"]) or 0)),
                        t50=num(r["t50"]), imported=th, grid=grid, dir=folder))
    return out


def write_curves(path, grid, ref, metas):
    """theta of the outlet T and of the mean particle T of every finished run on the grid,
    a column each (<name>:outlet, <name>:Tp), the reference first."""
    cols = {}
    for m in [ref] + [m for m in metas if m["ok"] and m is not ref]:
        c = thetas(m, grid)
        for k in ("outlet", "Tp"):
            th = c[k]
            if th is not None:
                cols["%s:%s" % (m["name"], k)] = th
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t"] + list(cols))
        for i, t in enumerate(grid):
            w.writerow(["%.2f" % t] + ["%.4g" % v[i] for v in cols.values()])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", default=os.path.join(HERE, "run"))
    ap.add_argument("--out", default=HERE)
    ap.add_argument("--import", dest="imports", action="append", default=[])
    a = ap.parse_args()
    resd = os.path.join(a.work, "results")
    metas = []
    for m in sorted(glob.glob(os.path.join(resd, "*", "meta.json"))):
        meta = json.load(open(m))
        if meta.get("placeholder"):         # a variant skipped (see sweep.py / README)
            continue
        meta["dir"] = os.path.dirname(m)
        metas.append(meta)
    ref = next((m for m in metas if m["name"] == "reference" and m["ok"]), None)
    for folder in a.imports:
        got = imported(folder, keepReference=ref is None)
        metas += got
        if ref is None:
            ref = next((m for m in got if m["name"] == "reference"), None)
    if ref is None:
        raise SystemExit("chart.py: no finished reference in " + resd)
    end = ref["end"]
    grid = np.arange(0.01, end + 1e-9, 0.01)
    offGrid = [m for m in metas if "imported" in m and (len(m["grid"]) != len(grid)
                                                        or np.abs(m["grid"] - grid).max() > 1e-9)]
    for m in offGrid:
        print("chart.py: %s left out: its curves end at %g s, the reference's at %g s"
              % (m["name"], m["grid"][-1], end))
    metas = [m for m in metas if not any(m is o for o in offGrid)]
    coolOf = lambda m: None if "imported" in m else t50cooling(curves(m["dir"])["outlet"])

    # the errors of run ma against run mb: RMS of each theta curve's difference on the grid,
    # the differences of the t50s (a variant against the reference, and the twins' pairs)
    def distances(ma, mb):
        ca, cb = thetas(ma, grid), thetas(mb, grid)
        d = {}
        for k in ["Tp", "bedExit", "monitor", "outlet"]:
            d["err_" + k] = (float(np.sqrt(np.mean((ca[k] - cb[k]) ** 2)))
                             if ca[k] is not None and cb[k] is not None else None)
        for key, of in (("err_t50", t50of), ("err_t50_cooling", coolOf)):
            ta, tb = of(ma), of(mb)
            d[key] = abs(ta - tb) if ta is not None and tb is not None else None
        return d

    rows = []
    for m in metas:
        row = dict(name=m["name"], group=m["group"], E=m["E"], softening=6.9e10 / m["E"],
                   conductionCorrection=m["corr"], cellVoidFraction=m["cvf"], deltaT=m["dt"],
                   demDeltaT=m["demDeltaT"], N=m["N"],
                   advisorLimit=m["advisor"]["mechLimit"], mesh="%dx%d" % tuple(m["mesh"]),
                   end=m["end"], ok=m["ok"], cpu=m["cpu"], clock=m["clock"],
                   phaseTotal=m["phaseTotal"], DEMshare=(m["phases"].get("DEM", 0) /
                                                         m["phaseTotal"]) if m["phaseTotal"] else None)
        if m is ref:
            row["group"] = "reference"
        if not m["ok"]:
            bed = load(os.path.join(m["dir"], "bed.dat"))
            msg = [l.strip() for l in m.get("error", "").splitlines() if l.strip()
                   and not l.startswith("-->") and "FOAM" not in l and "Time =" not in l
                   and "stopping" not in l]
            row["note"] = "stopped at t = %s s: %s" % (bed[-1, 0] if bed is not None else 0,
                                                      msg[0] if msg else "?")
        if m["ok"] and m["end"] == end:
            c = thetas(m, grid)
            row.update(distances(m, ref))
            row["t50"] = t50of(m)
            row["t50_cooling"] = coolOf(m)
            row["theta_Tp_end"] = float(c["Tp"][-1])
            row["theta_outlet_end"] = float(c["outlet"][-1])
        rows.append(row)
    order = {"reference": 0, "flagship": 1}
    rows.sort(key=lambda r: (order.get(r["group"], 2), ":" in r["name"], r["group"],
                             r["cpu"] or 0))
    keys = ["name", "group", "softening", "E", "conductionCorrection", "cellVoidFraction",
            "deltaT", "demDeltaT", "N", "advisorLimit", "mesh", "end", "ok", "cpu", "clock",
            "phaseTotal", "DEMshare", "err_outlet", "t50", "err_t50", "err_Tp", "err_bedExit",
            "err_monitor", "t50_cooling", "err_t50_cooling", "theta_outlet_end",
            "theta_Tp_end", "pareto_outlet", "pareto_t50",
            "pareto_Tp", "note"]
    var = [r for r in rows if r["group"] not in ("reference", "noise", "noise pair")
           and r.get("err_outlet") is not None]
    # the noise floor: the distance between two equally good runs that part because the bed
    # is chaotic: a run and its twin with a slightly shorter DEM step (group noise, named
    # <run>_N<steps>), every pair within such a family (the flagship and its twins, the
    # reference and its twin); the floor is the mean over the pairs. Those of the work
    # folder, else those of the first import with a pair.
    def noisePairs(ms):
        pairs = []
        for base in ("flagship", "reference"):
            fam = [m for m in ms if m["ok"] and (m["name"].split(":")[-1] == base or (
                m["group"] == "noise" and m["name"].split(":")[-1].startswith(base + "_N")))]
            pairs += [(fam[i], fam[j]) for i in range(len(fam)) for j in range(i + 1, len(fam))]
        return pairs

    sweeps = [[m for m in metas if "imported" not in m]]
    sweeps += [[m for m in metas if "imported" in m and m["dir"] == f] for f in a.imports]
    pairs = next((p for p in (noisePairs(ms) for ms in sweeps) if p), [])
    floor = {}
    for ma, mb in pairs:
        d = distances(ma, mb)
        label = "%s vs %s" % (mb["name"], ma["name"])
        rows.append(dict(name="noise: " + label, group="noise pair", ok=True, cpu=None,
                         clock=None, note="distance between the two runs (not vs the reference)",
                         **d))
        for k, v in d.items():
            if v is not None:
                floor.setdefault(k, []).append(v)
    if pairs:
        rows.append(dict(name="noiseFloor", group="noise", ok=True, cpu=None, clock=None,
                         note="mean over %d pair(s): %s" % (len(pairs), "; ".join(
                             "%s vs %s" % (b["name"], a_["name"]) for a_, b in pairs)),
                         **{k: float(np.mean(v)) for k, v in floor.items()}))
    for key in ["err_outlet", "err_t50", "err_Tp"]:
        vk = [r for r in var if r.get(key) is not None]
        front = [vk[i]["name"] for i in pareto([(r["cpu"], max(r[key], 1e-5)) for r in vk])]
        for r in rows:
            r["pareto_" + key[4:]] = "yes" if r["name"] in front else ""
    os.makedirs(a.out, exist_ok=True)
    csvPath = os.path.join(a.out, "speedAccuracy.csv")
    with open(csvPath, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            # times to the ms: 6 digits
            w.writerow({k: (("%.6g" if k.startswith(("t50", "err_t50")) else "%.4g") % r[k]
                            if isinstance(r.get(k), float) else r.get(k, "")) for k in keys})

    write_curves(os.path.join(a.out, "curves.csv"), grid, ref, metas)
    plots.plot(a.out)
    print("%-30s %-14s %7s %7s %9s %7s %9s %9s %s" % ("variant", "group", "cpu[s]", "clock",
          "err_out", "t50", "err_t50", "err_Tp", "pareto out/t50/Tp"))
    for r in rows:
        f = lambda x: "%9.2e" % x if isinstance(x, float) else "%9s" % "-"
        print("%-30s %-14s %7.0f %7.0f %s %7s %s %s %s" % (r["name"], r["group"], r["cpu"] or 0,
              r["clock"] or 0, f(r.get("err_outlet")),
              "%.3f" % r["t50"] if r.get("t50") else "-", f(r.get("err_t50")),
              f(r.get("err_Tp")), "%s/%s/%s" % (r.get("pareto_outlet", ""),
                                               r.get("pareto_t50", ""), r.get("pareto_Tp", ""))))
        if r.get("note"):
            print("    " + r["note"])
    print("chart.py: wrote %s, speedAccuracy.png, curves.png" % csvPath)


if __name__ == "__main__":
    main()
