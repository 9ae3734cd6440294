"""The three cases every MPS scheme combination is measured on, and how.

Case A, hydrostatic tank (0.2 m of water, l0 = 10 mm, 10 s), over t = 5-10 s:
RMS and peak |p - rho g (h - y)| of the fluid particles of every written
cloud, in % of rho g h; the floor probe's time-averaged mean; the drift of
the fluid particles from t = 0.5 s to t = 10 s (matched by id).

Case B, dam break (Koshizuka & Oka, damBreakTank): surge front against
Martin & Moyce, first far-wall pressure peak (y = 0.01 m) and the RMS error
of p/(rho g H) against Buchner (2002) over t sqrt(g/H) = onset ... onset +
1.5 after aligning the impact onsets (first p/(rho g H) > 0.2 in each
record).

Case C, the dam break in Zhou's tank (zhouTank): the far-wall pressure at
y = 0.12 m against Buchner's record at the same times.

Used by the schemes study and by every study built on the dam break
(damBreakRuns: speedAccuracy, stabilityMap, modelTerms).
"""

import os

import numpy as np

from mpsvalidation import damBreakTank, foamio, metrics, zhouTank
from mpsvalidation.cases import run_status

G = damBreakTank.G
H = damBreakTank.H       # 0.292 m dam-break column height: pressure scale

# Run lengths (system/controlDict)
HYDRO_END, HYDRO_WRITE = 10, 0.5
# 0.55 s instead of the tutorial's 0.5 s: the impact onset is at
# t sqrt(g/H) ~ 1.5 (t ~ 0.26 s), so the 1.5-long comparison window ends near
# 0.52 s.
DAM_END = 0.55

# Case A
H_WATER = 0.2            # m, still-water depth
HYDRO_WINDOW = (5.0, 10.0)
DRIFT_TIMES = (0.5, 10.0)

# Case B
RMS_WINDOW = metrics.RMS_WINDOW   # 1.5 t sqrt(g/H) after the impact onset
BUCHNER_PEAK = 0.69      # Buchner's first peak, p/(rho g H) (at ~2.74)

VOF = "interFoam"        # the folder of the interFoam reference runs
CASE_A = ("mpsFoam", "hydrostaticTank")
CASE_B = ("mpsFoam", "damBreak")
CASE_VOF = ("interFoam", "damBreak")
CASE_C = ("mpsFoam", "damBreakZhou")
CASE_C_VOF = ("interFoam", "damBreakZhou")
# Case C's spacing: H/30, the tutorial's -coarse (1800 fluid particles, about
# 1 min of CPU a run; its 10 mm default costs ~8x, 26 runs of it more than a
# study run gets on this machine); the interFoam reference at the same size
ZHOU_SPACING = 0.02
# Case D: Zhou's tank at the tutorial's own 10 mm (H/60, 7200 fluid
# particles, ~6 min of CPU a run), for standard and the candidates for the
# tutorials' default only: at 20 mm the wall-pressure error of every combination is mostly the
# same late, low impact (a bias of -0.3 rho g H), which hides what the schemes
# change; at 10 mm it is smaller and the level under the noise converges.
ZHOU_FINE_SPACING = 0.01
FINE_COMBOS = ("standard", "corrected", "HL-corrected",
               "corrected-hydrostaticSurface",
               "HL-corrected-hydrostaticSurface")
FINE_SUFFIX = ".zhou10mm"


# ---------------------------------------------------------------- case A ---

def case_a(case, window=None, drift_times=None):
    """Case A metrics over `window` (default HYDRO_WINDOW), drift between
    `drift_times` (default DRIFT_TIMES)."""
    window = window or HYDRO_WINDOW
    drift_times = drift_times or DRIFT_TIMES
    r = run_status(case, "mpsFoam")
    r["p_ref"] = 1000.0*G*H_WATER
    if not r["ok"]:
        return r
    props = os.path.join(case, "constant", "mpsProperties")
    rho = float(foamio.read_entry(props, "density", 1000.0))
    l0 = float(foamio.read_entry(props, "particleSpacing"))
    p_ref = rho*G*H_WATER
    r.update(l0=l0, p_ref=p_ref)
    times = foamio.list_times(case, "mpsCloud")
    devs, snap = [], None
    for name in times:
        t = float(name)
        if not window[0] - 1e-9 <= t <= window[1] + 1e-9:
            continue
        c = foamio.read_cloud(case, name, fields=("kind", "p", "id"))
        fl = c["kind"] == 0
        y = c["positions"][fl, 1]
        devs.append(c["p"][fl] - rho*G*(H_WATER - y))
        snap = (y, c["p"][fl])
    dev = np.concatenate(devs)
    r["n_clouds"] = len(devs)
    r["rms"] = 100*np.sqrt(np.mean(dev**2))/p_ref
    r["peak"] = 100*np.abs(dev).max()/p_ref
    r["bias"] = 100*dev.mean()/p_ref
    r["fluctuation"] = 100*dev.std()/p_ref    # rms^2 = bias^2 + fluctuation^2
    r["snapshot"] = snap          # last cloud: (y, p) of the fluid

    # Floor (and mid-depth) probe, time-weighted mean and std over the window
    pts, tp, v = foamio.read_probes(
        os.path.join(case, "postProcessing", "bottomPressure", "0", "p"))
    sel = (tp >= window[0]) & (tp <= window[1])
    ts = tp[sel]
    for k, key in enumerate(("floor", "mid")):
        pv = v[sel, k]
        mean = np.trapz(pv, ts)/(ts[-1] - ts[0])
        std = np.sqrt(np.trapz((pv - mean)**2, ts)/(ts[-1] - ts[0]))
        r[key] = mean
        r[key + "_std"] = std
    r["floor_dev"] = 100*(r["floor"]/p_ref - 1)
    r["mid_dev"] = 100*(r["mid"]/(rho*G*(H_WATER - pts[1, 1])) - 1)
    r["probe"] = (tp, v[:, 0])

    # Drift of the fluid particles, matched by id
    def fluid_by_id(t):
        name = min(times, key=lambda n: abs(float(n) - t))
        c = foamio.read_cloud(case, name, fields=("kind", "id"))
        fl = c["kind"] == 0
        return dict(zip(c["id"][fl].tolist(), c["positions"][fl, :2]))
    a, b = (fluid_by_id(t) for t in drift_times)
    ids = sorted(set(a) & set(b))
    d = np.array([np.hypot(*(b[i] - a[i])) for i in ids])
    r["n_fluid"] = (len(a), len(b), len(ids))
    r["drift_max"] = d.max()/l0
    r["drift_rms"] = np.sqrt(np.mean(d**2))/l0
    r["measured"] = True
    return r


# ---------------------------------------------------------------- case B ---

def case_b(case, solver, tb, pb, peak_b):
    """Dam-break metrics; a run that failed is measured up to its failure
    (its last written cloud and probe row) when it got past the impact."""
    r = run_status(case, solver)
    probe = os.path.join(case, "postProcessing", "wallPressure", "0", "p")
    if not r["ok"] and not (r["status"] != "not run"
                            and os.path.isfile(probe)):
        return r
    if solver == "mpsFoam":
        _, T, Z, _ = damBreakTank.mps_front(case)
    else:
        _, T, Z = damBreakTank.vof_front(case)
    rho = damBreakTank.density(case, solver)
    r["front_mean"], r["front_worst"] = damBreakTank.front_errors(T, Z)
    r["front_mean_abs"] = damBreakTank.front_mean_abs(T, Z)
    r["front"] = (T, Z)
    _, t, p = damBreakTank.wall_pressure(case)
    sqgH = np.sqrt(G/H)
    tau, ps = t*sqgH, p/(rho*G*H)
    ps_ma = metrics.moving_average(t, p, damBreakTank.MA_WIDTH)/(rho*G*H)
    pk = metrics.first_peak(tau, ps)
    r.update(onset=pk["onset"], peak=pk["p"], peak_tau=pk["tau"],
             rise=pk["tau"] - pk["onset"])
    r["peak_ma"] = metrics.peak_after(tau, ps_ma, pk["onset"])[1]
    r["rms"], r["rms_end"] = metrics.rms_against(tau, ps, pk["onset"], tb, pb,
                                                 peak_b["onset"])
    r["rms_ma"], _ = metrics.rms_against(tau, ps_ma, pk["onset"], tb, pb,
                                         peak_b["onset"])
    r["trace"] = (tau, ps, ps_ma)
    r["measured"] = np.isfinite(pk["onset"])
    return r


def case_c(case, solver):
    """Zhou-tank metrics (zhouTank.measure at its default probe, y = 0.12 m):
    rms = the RMS error against Buchner at the same times (absolute),
    rms_aligned with the onsets aligned, onset, peak (raw), peak_ma and
    rms_ma (1 ms moving average), plateau (mean over t sqrt(g/H) =
    3.5-5.0)."""
    r = run_status(case, solver)
    r["measured"] = False
    probe = os.path.join(case, "postProcessing", "wallPressure", "0", "p")
    if r["status"] == "not run" or not os.path.isfile(probe):
        return r
    m = zhouTank.measure(case)
    raw, ma = m["raw"], m["filtered"]
    # A run that stopped (failed, timed out) is measured when its record
    # covers the whole RMS window; it does not rank (the verdict takes ok
    # runs only), and the tables say how it ended
    covered = raw.get("rms_absolute_end", 0.0) >= RMS_WINDOW - 0.02
    if not r["ok"] and not covered:
        return r
    r.update(rms=raw["rms_absolute"], rms_end=raw["rms_absolute_end"],
             rms_aligned=raw["rms_aligned"],
             onset=raw["onset"], peak=raw["peak"], peak_tau=raw["peak_tau"],
             peak_ma=ma["peak"], rms_ma=ma["rms_absolute"],
             plateau=raw["plateau"], size=m["size"],
             measured=bool(np.isfinite(raw["rms_absolute"])))
    return r


def zhou_plateau_buchner():
    """Buchner's mean p/(rho g H) over zhouTank.PLATEAU (0.54)."""
    return zhouTank.buchner_summary()["plateau"]

