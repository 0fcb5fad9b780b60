#!/usr/bin/python3
"""Runs the speed-accuracy sweep on a shortened flagship (tutorials/liquidFluidizedBedHeating).

Every variant is a scratch copy of the flagship's 0.orig/, constant/ and system/ (copied once
per sweep into <work>/template, so all variants see the same case even if the flagship is being
edited meanwhile), changed with foamDictionary/sed on the copy, run with one copy of the solver
binary (<work>/bin/thermalDEMFoam, also taken once per sweep), and reduced to
<work>/results/<name>/: bed.dat, monitorT.dat, outletT.dat, meta.json (settings, the advisor's
limits, CPU and wall time).

    sweep.py [--work DIR] [--end T] [--jobs N] [--only name,name] [--set reduced|full] [--list]

The demDeltaT of a variant is the largest deltaT/n (whole n, the solver's rule) not above the
stability advisor's mechanical limit (or that limit times --dem-fraction), found by a probe run
with demDeltaT 1 s, which the advisor refuses while printing its limits (kept in meta.json).
"""
import argparse, json, math, os, re, shutil, subprocess, sys, time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
FLAGSHIP = os.path.normpath(os.path.join(HERE, "..", "liquidFluidizedBedHeating"))
EREAL = 6.9e10

# ---------------------------------------------------------------------------------------------
# The variants. Keys: E [Pa], corr (conductionCorrection), cvf (cellVoidFraction),
# dt (CFD deltaT [s]), demFraction (demDeltaT <= demFraction x the advisor's limit),
# mesh (nx, ny) of blockMesh (flagship 17 x 250). group: the family on the chart.
# demDeltaT: fixed [s] (the flagship's 5e-6), or None: the advisor's limit x demFraction
BASE = dict(E=3e7, corr="ZhouYuZulli", cvf="divided", dt=1e-3, demDeltaT=5e-6, demFraction=1.0,
            mesh=(17, 250))


def V(name, group, **kw):
    d = dict(BASE)
    d.update(kw)
    d["name"], d["group"] = name, group
    return d


def outletVariants():
    """--set outlet: the sweep long enough for the outlet curve (--end 5), one at a time, in
    the order they run (most telling first). The reference is 100x softer than aluminium (10x
    stiffer than the 10x-softened one of the short sweeps would cost ~10x the flagship here)."""
    v = [V("flagship", "flagship"),                                  # also the timing run
         V("reference", "reference", E=6.9e8, dt=5e-4, demDeltaT=None),
         V("flagship_N201", "noise", demDeltaT=1e-3 / 201),
         V("E1000x_ZhouYuZulli", "E/ZhouYuZulli", E=6.9e7, demDeltaT=None),
         V("E10000x_ZhouYuZulli_halfDemDt", "E/ZhouYuZulli", E=6.9e6, demDeltaT=None,
           demFraction=0.5),
         V("E2300x_none", "E/none", corr="none"),
         V("E2300x_Morris", "E/Morris", corr="Morris"),
         V("dt2e-3", "coupling N", dt=2e-3),
         V("dt5e-4", "coupling N", dt=5e-4),
         V("mesh9x125", "mesh", mesh=(9, 125)),
         # centre stopped at t = 0 on 3 mm cells and at 0.058 s on 6 mm cells with alphaMin 0.2
         # in the short sweeps: one more attempt, with the 2D fluid
         V("centre_mesh9x125_alphaMin0.2", "void fraction", cvf="centre", mesh=(9, 125),
           alphaMin=0.2),
         V("E100x_ZhouYuZulli", "E/ZhouYuZulli", E=6.9e8, demDeltaT=None),
         V("mesh12x175", "mesh", mesh=(12, 175))]
    for E, tag in [(6.9e7, "E1000x"), (6.9e6, "E10000x"), (6.9e8, "E100x")]:
        for corr in ["none", "Morris"]:
            kw = dict(demFraction=0.5) if E == 6.9e6 else {}
            v.append(V("%s_%s%s" % (tag, corr, "_halfDemDt" if kw else ""), "E/" + corr, E=E,
                       corr=corr, demDeltaT=None, **kw))
    return v


def couplingVariants():
    """--set coupling: the freedom the coupling gained (the fluid's collective response, the
    DEM step chosen by the advisor): CFD steps from 5e-4 s up, DEM steps `auto` at the
    flagship's E and softer, over the heating (--end 10: the outlet is at theta 0.99 by ~8 s).
    The reference is the smallest CFD step at the flagship's E with the advisor's DEM step;
    the noise floor is the pair flagship / flagship_N201 (DEM step 5e-6 s and 0.25 % shorter)
    at CFD step 2e-3 s. In the order they run, two at a time."""
    A = "auto"
    return [V("reference", "reference", dt=5e-4, demDeltaT=A),
            V("flagship", "flagship", dt=2e-3),
            V("flagship_N201", "noise", dt=2e-3, demDeltaT=2e-3 / 401),
            V("dt2e-3_auto", "CFD step", dt=2e-3, demDeltaT=A),
            V("dt4e-3_auto", "CFD step", dt=4e-3, demDeltaT=A),
            V("E23000x_dt2e-3_auto", "E (softer)", E=3e6, dt=2e-3, demDeltaT=A),
            V("E230000x_dt2e-3_auto", "E (softer)", E=3e5, dt=2e-3, demDeltaT=A),
            V("dt1e-3_auto", "CFD step", dt=1e-3, demDeltaT=A),
            V("E23000x_dt4e-3_auto", "E (softer)", E=3e6, dt=4e-3, demDeltaT=A),
            V("E230000x_dt4e-3_auto", "E (softer)", E=3e5, dt=4e-3, demDeltaT=A),
            V("dt8e-3_auto", "CFD step", dt=8e-3, demDeltaT=A)]


def stepsVariants():
    """--set steps: the flagship's settings since the 30 s fit in 5 minutes on 2 ranks (E 1e7,
    CFD step 4e-3 s, 465 DEM steps of 8.60e-6 s: the largest the advisor accepts) and their
    neighbours, over 10 s of heating as --set coupling, whose reference (E 3e7, CFD step
    5e-4 s, demDeltaT auto) chart.py --import coupling takes. The noise floor is the pair
    flagship / flagship_N466 (DEM step 0.2 % shorter). In the order they run."""
    E, dt = 1e7, 4e-3
    return [V("flagship", "flagship", E=E, dt=dt, demDeltaT=dt / 465),
            V("flagship_N466", "noise", E=E, dt=dt, demDeltaT=dt / 466),
            V("E6900x_dt2e-3_N233", "CFD step (E 1e7)", E=E, dt=2e-3, demDeltaT=2e-3 / 233),
            V("E6900x_dt4e-3_auto", "E 1e7 demDeltaT auto", E=E, dt=dt, demDeltaT="auto"),
            V("E2300x_dt4e-3_N722", "E 3e7 at the advisor's limit", dt=dt,
              demDeltaT=dt / 722),
            V("E6900x_dt8e-3_N930", "CFD step (E 1e7)", E=E, dt=8e-3, demDeltaT=8e-3 / 930),
            V("centre_mesh9x125_alphaMin0.2", "void fraction", E=E, dt=dt, cvf="centre",
              mesh=(9, 125), alphaMin=0.2, demDeltaT=dt / 465)]


def wholeVariants():
    """--set whole: the flagship's whole 30 s (heating and cooling), serial, two at a time:
    the coupling sweep's reference (E 3e7, CFD step 5e-4 s, demDeltaT auto), the flagship's
    settings and their noise twin, and the CFD steps above them (the largest stable one is
    searched). In the order they run: the reference first, as it takes longest."""
    E, dt = 1e7, 4e-3
    return [V("reference", "reference", dt=5e-4, demDeltaT="auto"),
            V("flagship", "flagship", E=E, dt=dt, demDeltaT=dt / 465),
            V("flagship_N466", "noise", E=E, dt=dt, demDeltaT=dt / 466),
            V("E6900x_dt8e-3_N930", "CFD step (E 1e7)", E=E, dt=8e-3, demDeltaT=8e-3 / 930),
            V("E6900x_dt16e-3_N1860", "CFD step (E 1e7)", E=E, dt=16e-3,
              demDeltaT=16e-3 / 1860),
            V("E2300x_dt4e-3_N722", "E 3e7 at the advisor's limit", dt=dt, demDeltaT=dt / 722),
            # second round: a noise twin of the reference (the solver's auto step is 5e-4/172),
            # a third flagship run (N464 is above the advisor's limit: refused), the
            # cell-centre void fraction, longer and shorter CFD steps
            V("reference_N173", "noise", dt=5e-4, demDeltaT=5e-4 / 173),
            V("flagship_N467", "noise", E=E, dt=dt, demDeltaT=dt / 467),
            V("centre_mesh9x125_alphaMin0.2", "void fraction", E=E, dt=dt, cvf="centre",
              mesh=(9, 125), alphaMin=0.2, demDeltaT=dt / 465),
            V("E6900x_dt32e-3_N3720", "CFD step (E 1e7)", E=E, dt=32e-3,
              demDeltaT=32e-3 / 3720),
            V("E6900x_dt2e-3_N233", "CFD step (E 1e7)", E=E, dt=2e-3, demDeltaT=2e-3 / 233),
            V("E6900x_dt64e-3_N7440", "CFD step (E 1e7)", E=E, dt=64e-3,
              demDeltaT=64e-3 / 7440),
            V("E6900x_dt1e-3_N117", "CFD step (E 1e7)", E=E, dt=1e-3, demDeltaT=1e-3 / 117)]


def variants(which):
    """In the order they run (most telling first, so a sweep cut short still has a chart)."""
    if which == "outlet":
        return outletVariants()
    if which == "coupling":
        return couplingVariants()
    if which == "steps":
        return stepsVariants()
    if which == "whole":
        return wholeVariants()
    v = []
    # reference: the stiffest modulus affordable (10x softer than aluminium's 69 GPa, 230x
    # stiffer than the flagship's), half the flagship's CFD step, the DEM step at the advisor's
    # limit (N about 800)
    v.append(V("reference", "reference", E=6.9e9, dt=5e-4, demDeltaT=None))
    v.append(V("flagship", "flagship"))                   # E 3e7 (2300x), ZhouYuZulli, divided
    for corr in ["none", "Morris"]:                       # the flagship's E, other corrections
        v.append(V("E2300x_%s" % corr, "E/" + corr, corr=corr))
    Es = [6.9e6, 6.9e7, 6.9e8] if which == "reduced" else [6.9e6, 6.9e7, 6.9e8, 6.9e9]
    for E in Es:                                          # softened 10,000x .. 10x
        for corr in ["none", "ZhouYuZulli", "Morris"]:
            if E == 6.9e9 and corr == "ZhouYuZulli":
                v.append(V("E10x_ZhouYuZulli_dt1e-3", "E/ZhouYuZulli", E=E, demDeltaT=None))
                continue
            v.append(V("E%.0fx_%s" % (EREAL / E, corr), "E/" + corr, E=E, corr=corr,
                       demDeltaT=None))
        if E == 6.9e6:
            # centre on the flagship mesh stops at t = 0 (a cell of 3 mm x 3 mm x d holds up
            # to 7 particle volumes: alpha 0.08 < alphaMin), so it is compared on the coarse
            # mesh, against divided on that mesh (mesh9x125)
            v.append(V("centre", "void fraction", cvf="centre"))
            v.append(V("dt2e-3", "coupling N", dt=2e-3))
            v.append(V("mesh9x125", "mesh", mesh=(9, 125)))
            v.append(V("centre_mesh9x125", "void fraction", cvf="centre", mesh=(9, 125)))
            # ... which stops at t = 0.004 s (alpha 0.27 < alphaMin 0.3): with alphaMin 0.2
            v.append(V("centre_mesh9x125_alphaMin0.2", "void fraction", cvf="centre",
                       mesh=(9, 125), alphaMin=0.2))
            # 10,000x soft loses a particle at t = 0.204 s with the DEM step at the advisor's
            # limit: the same at half that step?
            for corr in ["none", "ZhouYuZulli", "Morris"]:
                v.append(V("E10000x_%s_halfDemDt" % corr, "E/" + corr, E=E, corr=corr,
                           demDeltaT=None, demFraction=0.5))
    # coupling interval N = deltaT/demDeltaT at the flagship's E (demDeltaT ~5e-6 s)
    v.append(V("dt5e-4", "coupling N", dt=5e-4))
    v.append(V("mesh25x375", "mesh", mesh=(25, 375)))
    # ... which stops at t = 0 (alpha 0.27 < alphaMin 0.3 in 2 mm cells): with alphaMin 0.2
    v.append(V("mesh25x375_alphaMin0.2", "mesh", mesh=(25, 375), alphaMin=0.2))
    # the two cheap knobs together: the coarse mesh (cheaper) with the half CFD step (closer)
    v.append(V("mesh9x125_dt5e-4", "combined", mesh=(9, 125), dt=5e-4))
    # the noise floor: the flagship with a DEM step 0.5 % shorter (N 201), which changes nothing
    # physical; the particle trajectories are chaotic, so it measures how far apart two
    # equally good runs end up
    v.append(V("flagship_N201", "noise", demDeltaT=1e-3 / 201))
    if which == "full":
        v.append(V("dt2.5e-4", "coupling N", dt=2.5e-4))
        v.append(V("dt4e-3", "coupling N", dt=4e-3))
        v.append(V("centre_E10000x", "void fraction", cvf="centre", E=6.9e6, demDeltaT=None))
        v.append(V("mesh12x175", "mesh", mesh=(12, 175)))
        v.append(V("mesh34x500", "mesh", mesh=(34, 500)))
    return v


BEDEXIT = """    bedExitT
    {
        type            surfaceFieldValue;
        libs            (fieldFunctionObjects);
        writeControl    timeStep;
        writeInterval   1;
        log             false;
        writeFields     false;
        regionType      sampledSurface;
        name            bedExitPlane;
        operation       areaAverage;
        fields          (T);
        sampledSurfaceDict
        {
            type        plane;
            planeType   pointAndNormal;
            pointAndNormalDict { point (0.0255 0.1215 0.00075); normal (0 1 0); }
            interpolate false;
        }
    }
"""


# ---------------------------------------------------------------------------------------------
def sh(cmd, cwd, log=None, env=None):
    with open(log, "w") if log else open(os.devnull, "w") as out:
        return subprocess.call(cmd, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, shell=True,
                               env=env)


def setEntry(case, dictPath, entry, value):
    rc = sh("foamDictionary -entry '%s' -set '%s' %s" % (entry, value, dictPath), case)
    if rc != 0:
        raise RuntimeError("foamDictionary -entry %s -set %s %s failed in %s"
                           % (entry, value, dictPath, case))


def makeCase(work, case, v, end, demDeltaT):
    if os.path.exists(case):
        shutil.rmtree(case)
    tpl = os.path.join(work, "template")
    os.makedirs(case)
    for d in ["0.orig", "constant", "system"]:
        shutil.copytree(os.path.join(tpl, d), os.path.join(case, d if d != "0.orig" else "0"))
    tdp = "constant/thermalDEMProperties"
    setEntry(case, tdp, "materials/aluminium/E", "%g" % v["E"])
    setEntry(case, tdp, "conductionCorrection", v["corr"])
    setEntry(case, tdp, "cellVoidFraction", v["cvf"])
    if v.get("alphaMin"):
        setEntry(case, tdp, "alphaMin", "%g" % v["alphaMin"])
    # foamDictionary writes 6 digits, too few for deltaT/demDeltaT to be whole: regex
    p = os.path.join(case, tdp)
    txt = open(p).read()
    value = demDeltaT if demDeltaT == "auto" else "%.15g" % demDeltaT
    # (the flagship gives demSubSteps; a variant sets demDeltaT instead)
    txt, k = re.subn(r"^(demDeltaT|demSubSteps)\s+[^;]*;", "demDeltaT       %s;" % value, txt,
                     flags=re.M)
    if k != 1:
        raise RuntimeError("neither demDeltaT nor demSubSteps in " + p)
    open(p, "w").write(txt)
    cd = "system/controlDict"
    setEntry(case, cd, "deltaT", "%.12g" % v["dt"])
    setEntry(case, cd, "endTime", "%.12g" % end)
    setEntry(case, cd, "writeInterval", "%.12g" % end)    # fields only at the end
    # the curves: every CFD step (interpolated onto a common time grid by chart.py)
    setEntry(case, cd, "functions/outletT/writeInterval", "1")
    # the bed statistics (the mean particle T) every CFD step too
    setEntry(case, cd, "functions/thermalDEM/writeInterval", "1")
    # (the flagship's monitor planes monitorLow/monitorHigh, if any, inherit it: $outletT)
    if "monitorT" in open(os.path.join(case, cd)).read():
        setEntry(case, cd, "functions/monitorT/writeInterval", "1")
    # T on a plane just above the settled bed (top 0.104 m), mid-cell of the flagship mesh:
    # the fluid leaving the bed, which reaches the outlet (0.75 m) only after ~3 s
    p = os.path.join(case, cd)
    txt = open(p).read()
    txt, k = re.subn(r"^functions\s*\{", "functions\n{\n" + BEDEXIT, txt, count=1, flags=re.M)
    if k != 1:
        raise RuntimeError("no functions {} in " + p)
    open(p, "w").write(txt)
    bm = os.path.join(case, "system/blockMeshDict")
    txt = open(bm).read()
    txt2 = re.sub(r"\(17 250 1\)", "(%d %d 1)" % tuple(v["mesh"]), txt)
    if tuple(v["mesh"]) != (17, 250) and txt2 == txt:
        raise RuntimeError("blockMeshDict: (17 250 1) not found")
    open(bm, "w").write(txt2)
    if sh("blockMesh", case, os.path.join(case, "log.blockMesh")) != 0:
        raise RuntimeError("blockMesh failed in " + case)


def parseAdvisor(log):
    txt = open(log).read()
    out = {}
    for key, pat in [("rayleigh", r"Rayleigh time step\s+([0-9.eE+-]+) s"),
                     ("contactTime", r"Hertz contact time at [0-9.]+ m/s\s+([0-9.eE+-]+) s"),
                     ("mechLimit", r"mechanical limit on dt\s+([0-9.eE+-]+) s"),
                     ("thermLimit", r"thermal limit on dt\s+([0-9.eE+-]+|inf) s")]:
        m = re.search(pat, txt)
        if m:
            out[key] = float(m.group(1))
    m = re.search(r"binding limit: (.*)", txt)
    if m:
        out["binding"] = m.group(1).strip()
    return out, txt


def probe(work, v, solver):
    """The advisor's limits for this E: a run with demDeltaT 1 s, which it refuses."""
    key = "probe_E%g" % v["E"]
    cache = os.path.join(work, "results", key + ".json")
    if os.path.exists(cache):
        return json.load(open(cache))
    case = os.path.join(work, "cases", key)
    pv = dict(v, dt=1.0, mesh=BASE["mesh"])
    makeCase(work, case, pv, 1.0, 1.0)
    log = os.path.join(case, "log.probe")
    rc = sh(solver, case, log)
    lim, txt = parseAdvisor(log)
    refused = re.findall(r"(dt <= [^;]*);", txt)
    lim["refusal"] = refused[0] if refused else ""
    m = re.search(r"= ([0-9.eE+-]+) s$", lim["refusal"])
    if m:                               # the full-precision limit of the refusal message
        lim["mechLimit"] = float(m.group(1))
    lim["probeExit"] = rc
    if "mechLimit" not in lim:
        raise RuntimeError("probe: no advisor limit in " + log)
    os.makedirs(os.path.dirname(cache), exist_ok=True)
    json.dump(lim, open(cache, "w"), indent=1)
    shutil.rmtree(case)
    return lim


def runVariant(work, v, end, solver):
    res = os.path.join(work, "results", v["name"])
    if os.path.exists(os.path.join(res, "meta.json")):
        print("  %-22s done before, kept" % v["name"], flush=True)
        return json.load(open(os.path.join(res, "meta.json")))
    lim = probe(work, v, solver)
    if v["demDeltaT"] == "auto":
        n, demDeltaT = None, "auto"         # the solver's choice, read from its log below
    elif v["demDeltaT"]:
        n = int(round(v["dt"] / v["demDeltaT"]))
    else:
        n = math.ceil(v["dt"] / (v["demFraction"] * lim["mechLimit"]) - 1e-9)
    if n:
        demDeltaT = v["dt"] / n
    case = os.path.join(work, "cases", v["name"])
    makeCase(work, case, v, end, demDeltaT)
    log = os.path.join(case, "log.thermalDEMFoam")
    t0 = time.time()
    print("  %-22s E %-8g %-11s %-7s dt %-7g N %-5s demDeltaT %s (limit %.4g) mesh %dx%d ..."
          % (v["name"], v["E"], v["corr"], v["cvf"], v["dt"], n, demDeltaT, lim["mechLimit"],
             v["mesh"][0], v["mesh"][1]), flush=True)
    # the solver's known exit crash after End (see the flagship's scripts/functions) is ignored
    rc = sh("/usr/bin/time -f 'TIME %e %U %S' " + solver, case, log)
    wall = time.time() - t0
    txt = open(log).read()
    ok = bool(re.search(r"^End", txt, re.M)) and "time per phase" in txt
    ex = re.findall(r"ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s", txt)
    m = re.search(r"time per phase.*?\n\s+total\s+([0-9.]+)", txt, re.S)
    phases = dict((a, float(b)) for a, b in
                  re.findall(r"^\s{4}(locate|voidFraction|interpolate|exchange|DEM|deposit|"
                             r"fluid solve|output)\s+([0-9.]+)", txt, re.M))
    tm = re.search(r"TIME ([0-9.]+) ([0-9.]+) ([0-9.]+)", txt)
    st = re.search(r"thermalDEM: steps: CFD \S+ s \(bound: \w+\), (\d+) x DEM (\S+) s", txt)
    if demDeltaT == "auto" and st:
        n, demDeltaT = int(st.group(1)), float(st.group(2))
    meta = dict(v, demDeltaT=demDeltaT, N=n, advisor=lim, end=end, exit=rc, ok=ok,
                cpu=float(ex[-1][0]) if ex else None, clock=float(ex[-1][1]) if ex else None,
                phaseTotal=float(m.group(1)) if m else None, phases=phases,
                userSys=(float(tm.group(2)) + float(tm.group(3))) if tm else None,
                wall=wall, loadavg=os.getloadavg()[0], finished=time.strftime("%H:%M:%S"))
    os.makedirs(res, exist_ok=True)
    for src, dst in [("postProcessing/thermalDEM/0/bed.dat", "bed.dat"),
                     ("postProcessing/outletT/0/surfaceFieldValue.dat", "outletT.dat"),
                     ("postProcessing/monitorT/0/surfaceFieldValue.dat", "monitorT.dat"),
                     ("postProcessing/monitorLow/0/surfaceFieldValue.dat", "monitorLowT.dat"),
                     ("postProcessing/monitorHigh/0/surfaceFieldValue.dat", "monitorHighT.dat"),
                     ("postProcessing/bedExitT/0/surfaceFieldValue.dat", "bedExitT.dat")]:
        if os.path.exists(os.path.join(case, src)):
            shutil.copy(os.path.join(case, src), os.path.join(res, dst))
    shutil.copy(log, os.path.join(res, "log.thermalDEMFoam"))
    if not ok:
        print("  %-22s FAILED (exit %d), see %s" % (v["name"], rc, log), flush=True)
        print("".join(txt.splitlines(True)[-15:]), flush=True)
        meta["error"] = "".join(txt.splitlines(True)[-15:])
    else:
        print("  %-22s %.0f s CPU, %.0f s wall" % (v["name"], meta["cpu"], wall), flush=True)
        shutil.rmtree(case)     # the curves and the log are kept in results/
    json.dump(meta, open(os.path.join(res, "meta.json"), "w"), indent=1)
    return meta


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", default=os.path.join(HERE, "run"))
    ap.add_argument("--end", type=float, default=1.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--set", default="full", choices=["reduced", "full", "outlet", "coupling", "steps", "whole"])
    ap.add_argument("--only", default="")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--binary", "--solver", dest="solver",
                    default=os.path.normpath(os.path.join(HERE, "..", "..", "build", "bin",
                                                          "thermalDEMFoam")),
                    help="the solver binary to copy (once per sweep) into <work>/bin; default: "
                         "build/bin/thermalDEMFoam of this repository")
    a = ap.parse_args()
    vs = variants(a.set)
    if a.only:
        names = a.only.split(",")
        vs = [v for v in vs if v["name"] in names]
    if a.list:
        for v in vs:
            print(v["name"], v["group"], v["E"], v["corr"], v["cvf"], v["dt"], v["mesh"])
        return
    work = os.path.abspath(a.work)
    os.makedirs(os.path.join(work, "results"), exist_ok=True)
    tpl = os.path.join(work, "template")
    if not os.path.exists(tpl):
        os.makedirs(tpl)
        for d in ["0.orig", "constant", "system"]:
            shutil.copytree(os.path.join(FLAGSHIP, d), os.path.join(tpl, d))
        os.makedirs(os.path.join(work, "bin"), exist_ok=True)
        src = a.solver
        if not src or not os.path.exists(src):
            sys.exit("sweep.py: no solver binary %r (--binary)" % src)
        shutil.copy2(src, os.path.join(work, "bin", "thermalDEMFoam"))
        with open(os.path.join(work, "template", "ORIGIN"), "w") as f:
            f.write("copied %s from %s and %s\n" % (time.ctime(), FLAGSHIP, src))
    solver = os.path.join(work, "bin", "thermalDEMFoam")
    json.dump(dict(end=a.end, set=a.set), open(os.path.join(work, "results", "sweep.json"), "w"))
    print("sweep.py: %d variants, 0 -> %g s, %d at a time, in %s" % (len(vs), a.end, a.jobs, work),
          flush=True)
    # probes first (serially: they share a cache per E)
    for E in sorted(set(v["E"] for v in vs)):
        lim = probe(work, next(v for v in vs if v["E"] == E), solver)
        print("  advisor at E = %-8g: mechanical limit %.4g s (%s); Rayleigh %.4g s, contact "
              "time %.4g s" % (E, lim["mechLimit"], lim.get("binding", "?"), lim["rayleigh"],
                               lim["contactTime"]), flush=True)
    with ThreadPoolExecutor(max_workers=a.jobs) as ex:
        list(ex.map(lambda v: runVariant(work, v, a.end, solver), vs))


if __name__ == "__main__":
    main()
