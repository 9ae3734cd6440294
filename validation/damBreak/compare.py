#!/usr/bin/python3
"""Compare the mpsFoam and interFoam dam breaks with experiments.

    /usr/bin/python3 compare.py CASE_MPS CASE_VOF [--out DIR]

CASE_MPS and CASE_VOF are run folders of tutorials/mpsFoam/damBreak and
tutorials/interFoam/damBreak (Koshizuka & Oka's column a = 0.146 m wide, 2a
high, tank 4a).  Measures

* the surge front Z = x/a against T = t sqrt(2g/a), compared with Martin &
  Moyce (1952) over T in [0.4, 3.1] (signed mean and worst relative error):
  MPS: the rightmost fluid particle with y < 2 l0, plus l0/2, at every
  written time; VOF: interFoamFront.py (floor probes, alpha > 0.5);
* the far-wall pressure at the lowest probe (y = 0.01 m): impact onset, the
  first peak raw and after a 1 ms moving average, scaled p/(rho g H) against
  t sqrt(g/H) with H = 0.292 m (the column height) next to Buchner's (2002)
  measurement in a larger tank (column 0.6 m high, 1.2 m wide).  That
  experiment in its own geometry: tutorials/*/damBreakZhou, measured by
  zhou.py.

Writes DIR/report.md, DIR/front.png, DIR/wallPressure.png and the plotted
numbers as DIR/*.csv; prints the summary.
"""

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.dirname(HERE))

import foamio            # noqa: E402  (validation/foamio.py)
import interFoamFront    # noqa: E402

A = interFoamFront.A     # 0.146 m column width
G = interFoamFront.G     # 9.81 m/s^2
H = 2*A                  # 0.292 m column height: pressure scale
T_RANGE = interFoamFront.T_RANGE
DATA_DIR = os.path.join(os.path.dirname(HERE), "referenceData")
MM_FILE = "mm1952_n2_a2.25in_front.csv"
KO_FILE = "koshizuka_oka1996_mps_front_pysph.csv"
BUCHNER_FILE = "buchner2002_P1_pysph.csv"

ONSET = 0.2        # impact onset: first p/(rho g H) above this (Buchner's
                   # dry-wall noise reaches 0.16)
PEAK_WINDOW = 0.3  # first peak: max over onset ... onset + this, in
                   # t sqrt(g/H) (Buchner rises to his first peak in ~0.25)
MA_WIDTH = 1e-3    # s, moving-average width for the filtered peak


# ------------------------------------------------------------------ input ---

def read_csv(path):
    """Two columns of a reference CSV: '#' lines, a header, then x,y."""
    with open(path) as f:
        lines = [l for l in f if l.strip() and not l.startswith("#")]
    d = np.array([[float(v) for v in l.split(",")[:2]] for l in lines[1:]])
    return d[:, 0], d[:, 1]


def mps_front(case):
    """(t, T, Z, l0) of the MPS surge front at every written time."""
    props = os.path.join(case, "constant", "mpsProperties")
    l0 = float(foamio.read_entry(props, "particleSpacing"))
    cloud = foamio.read_entry(props, "cloudName", "mpsCloud")
    ts, xs = [], []
    for name in foamio.list_times(case, cloud):
        c = foamio.read_cloud(case, name, cloud, fields=("kind",))
        x, y = c["positions"][:, 0], c["positions"][:, 1]
        sel = (c["kind"] == 0) & (y < 2*l0)
        ts.append(float(name))
        xs.append(x[sel].max() + 0.5*l0 if sel.any() else np.nan)
    t = np.array(ts)
    return t, t*np.sqrt(2*G/A), np.array(xs)/A, l0


def vof_front(case):
    """(t, T, Z) of the VOF surge front (interFoamFront.py)."""
    T, Z = interFoamFront.case_front(case)
    return T/np.sqrt(2*G/A), T, Z


def wall_pressure(case):
    """(probe point, t, p) of the lowest far-wall probe."""
    path = os.path.join(case, "postProcessing", "wallPressure", "0", "p")
    pts, t, v = foamio.read_probes(path)
    i = int(np.argmin(pts[:, 1]))
    return pts[i], t, v[:, i]


def moving_average(t, p, width):
    """Time-weighted centred moving average over `width` (non-uniform t).

    The mean of the piecewise-linear signal over [t - w/2, t + w/2] clipped
    to the record, at each sample time.
    """
    integral = np.r_[0.0, np.cumsum(0.5*(p[1:] + p[:-1])*np.diff(t))]
    lo = np.clip(t - 0.5*width, t[0], t[-1])
    hi = np.clip(t + 0.5*width, t[0], t[-1])
    span = hi - lo
    out = p.astype(float).copy()
    ok = span > 0
    out[ok] = (np.interp(hi[ok], t, integral)
               - np.interp(lo[ok], t, integral))/span[ok]
    return out


def first_peak(tau, ps, onset=ONSET, window=PEAK_WINDOW):
    """Impact onset and first peak of a scaled record (tau, p*).

    onset: first tau with p* > `onset`; peak: the maximum over
    [onset, onset + window].  Returns dict(onset, tau, p) (NaNs if no
    impact) and the mean p* over that window.
    """
    up = np.nonzero(ps > onset)[0]
    if up.size == 0:
        return dict(onset=np.nan, tau=np.nan, p=np.nan, mean=np.nan)
    t0 = tau[up[0]]
    sel = (tau >= t0) & (tau <= t0 + window)
    i = np.nonzero(sel)[0][np.argmax(ps[sel])]
    ts, pw = tau[sel], ps[sel]
    mean = (np.trapz(pw, ts)/(ts[-1] - ts[0]) if ts.size > 1 else pw[0])
    return dict(onset=t0, tau=tau[i], p=ps[i], mean=mean)


def log_info(case, solver):
    """(ExecutionTime, ClockTime) of the solver log."""
    path = os.path.join(case, "log." + solver)
    if not os.path.isfile(path):
        return None, None
    return foamio.execution_time(path)


def n_cells(case):
    """Cell count from log.blockMesh (or the polyMesh owner header)."""
    path = os.path.join(case, "log.blockMesh")
    if os.path.isfile(path):
        with open(path) as f:
            for line in f:
                if "nCells:" in line:
                    return int(line.split("nCells:")[1].split()[0])
    owner = os.path.join(case, "constant", "polyMesh", "owner")
    if os.path.isfile(owner):
        with open(owner) as f:
            for line in f:
                if "nCells:" in line:
                    return int(line.split("nCells:")[1].split()[0])
    return None


def particle_counts(case):
    """{fluid, wall, dummy, total} from the first written cloud."""
    props = os.path.join(case, "constant", "mpsProperties")
    cloud = foamio.read_entry(props, "cloudName", "mpsCloud")
    times = foamio.list_times(case, cloud)
    if not times:
        return {}
    kind = foamio.read_cloud(case, times[0], cloud, fields=("kind",))["kind"]
    k = np.bincount(kind, minlength=3)
    return dict(fluid=int(k[0]), wall=int(k[1]), dummy=int(k[2]),
                total=int(kind.size))


def write_csv(path, header, columns):
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for row in zip(*columns):
            f.write(",".join("%.6g" % v for v in row) + "\n")


# ---------------------------------------------------------------- figures ---

def plot_front(path, mps, vof, mm, ko, l0, ncells):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    ax.axvspan(*T_RANGE, color="0.93", zorder=0,
               label="compared: T = %.1f-%.1f" % T_RANGE)
    ax.plot(mps[1], mps[2], "o-", ms=3, lw=1, color="C0",
            label="mpsFoam, l0 = %.1f mm" % (1e3*l0))
    ax.plot(vof[1], vof[2], "-", lw=1.5, color="C1",
            label="interFoam, %d cells" % ncells if ncells else "interFoam")
    ax.plot(ko[0], ko[1], "--", color="0.4", lw=1,
            label="Koshizuka & Oka 1996 (MPS, computed)")
    ax.plot(mm[0], mm[1], "ks", ms=5, mfc="none",
            label="Martin & Moyce 1952 (experiment)")
    ax.axhline(4.0, color="0.5", lw=0.8, ls=":")
    ax.text(0.1, 4.03, "far wall", fontsize=8, color="0.4")
    ax.set_xlim(0, 3.6)
    ax.set_ylim(0.9, 4.3)
    ax.set_xlabel(r"$T = t\,\sqrt{2g/a}$")
    ax.set_ylabel(r"$Z = x/a$")
    ax.set_title("Dam break surge front (a = %.3f m)" % A)
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_pressure(path, mps, vof, buchner, peaks):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(7.5, 8.0))
    tb, pb = buchner
    for k, ax in enumerate(axes):
        shift = k == 1
        # Panel 2 shifts each record so that its impact onset is at 0.
        off = {n: (peaks[n]["raw"]["onset"] if shift else 0.0)
               for n in ("mps", "vof", "buchner")}
        tm, pm, pm_ma = mps
        tv, pv, pv_ma = vof
        ax.plot(tm - off["mps"], pm, "-", lw=0.5, color="C0", alpha=0.45,
                label="mpsFoam, raw")
        ax.plot(tm - off["mps"], pm_ma, "-", lw=1.4, color="C0",
                label="mpsFoam, 1 ms moving average (filtered)")
        ax.plot(tv - off["vof"], pv, "-", lw=1.4, color="C1",
                label="interFoam")
        ax.plot(tb - off["buchner"], pb, "k.", ms=5,
                label="Buchner 2002 (experiment, H = 0.6 m tank)")
        for n, c in (("mps", "C0"), ("vof", "C1"), ("buchner", "k")):
            pk = peaks[n]["raw"]
            ax.plot(pk["tau"] - off[n], pk["p"], "v", color=c, ms=8,
                    mfc="none")
        if shift:
            ax.set_xlim(-0.5, 1.5)
            ax.set_xlabel(r"$t\,\sqrt{g/H}$ after impact onset "
                          r"(first $p/\rho g H > %.1f$)" % ONSET)
            ax.set_title("Same, each record shifted to its impact onset")
        else:
            ax.set_xlim(0, 4.5)
            ax.set_xlabel(r"$t\,\sqrt{g/H}$")
            ax.set_title("Far-wall pressure, lowest probe "
                         "(y = 0.01 m); H = %.3f m column height" % H)
        ax.set_ylabel(r"$p/(\rho g H)$")
        top = max(np.nanmax(pm), np.nanmax(pv), np.nanmax(pb))
        ax.set_ylim(-0.3, 1.05*top)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7.5, loc="upper right")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


# ----------------------------------------------------------------- report ---

def fmt(v, spec="%.3g"):
    """A number for the studies' tables and CSVs; "n/a" when it is missing
    (None, NaN, not a number).  The one such helper of the dam-break and
    scheme studies (study.py, damBreakRuns.py and the studies built on them
    import it)."""
    try:
        return spec % v if np.isfinite(v) else "n/a"
    except TypeError:
        return "n/a"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case_mps")
    ap.add_argument("case_vof")
    ap.add_argument("--out", default="damBreakCompare",
                    help="output folder (created)")
    ap.add_argument("--data-dir", default=DATA_DIR,
                    help="reference data folder (default: %(default)s)")
    ap.add_argument("--title", default="", help="label for the report")
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    sqgH = np.sqrt(G/H)

    # Surge front
    mm = read_csv(os.path.join(args.data_dir, MM_FILE))
    ko = read_csv(os.path.join(args.data_dir, KO_FILE))
    tm, Tm, Zm, l0 = mps_front(args.case_mps)
    tv, Tv, Zv = vof_front(args.case_vof)
    mm_path = os.path.join(args.data_dir, MM_FILE)
    err = {"mps": interFoamFront.compare(Tm, Zm, mm_path),
           "vof": interFoamFront.compare(Tv, Zv, mm_path)}
    ok = np.isfinite(Zm)
    sel = (ko[0] >= T_RANGE[0]) & (ko[0] <= T_RANGE[1])
    rel_ko = (np.interp(ko[0][sel], Tm[ok], Zm[ok]) - ko[1][sel])/ko[1][sel]
    err_ko = (100*rel_ko.mean(), 100*rel_ko[np.argmax(np.abs(rel_ko))])
    write_csv(os.path.join(args.out, "front_mps.csv"), ["t", "T", "Z"],
              [tm, Tm, Zm])
    write_csv(os.path.join(args.out, "front_vof.csv"), ["t", "T", "Z"],
              [tv, Tv, Zv])

    # Wall pressure
    rho_m = float(foamio.read_entry(
        os.path.join(args.case_mps, "constant", "mpsProperties"),
        "density", 1000.0))
    rho_v = float(foamio.read_entry(
        os.path.join(args.case_vof, "constant", "transportProperties"),
        "rho", 1000.0))   # the first rho: water, as phases (water air)
    pt_m, tpm, pm = wall_pressure(args.case_mps)
    pt_v, tpv, pv = wall_pressure(args.case_vof)
    pm_ma = moving_average(tpm, pm, MA_WIDTH)
    pv_ma = moving_average(tpv, pv, MA_WIDTH)
    sc_m, sc_v = rho_m*G*H, rho_v*G*H
    tb, pb = read_csv(os.path.join(args.data_dir, BUCHNER_FILE))
    order = np.argsort(tb, kind="stable")
    tb, pb = tb[order], pb[order]
    peaks = {
        "mps": {"raw": first_peak(tpm*sqgH, pm/sc_m)},
        "vof": {"raw": first_peak(tpv*sqgH, pv/sc_v)},
        "buchner": {"raw": first_peak(tb, pb)},
    }
    # The filtered peak is sought in the raw record's window.
    for n, (t, p, sc) in (("mps", (tpm, pm_ma, sc_m)),
                          ("vof", (tpv, pv_ma, sc_v))):
        t0 = peaks[n]["raw"]["onset"]
        tau = t*sqgH
        sel = (tau >= t0) & (tau <= t0 + PEAK_WINDOW)
        peaks[n]["ma"] = dict(onset=t0, tau=np.nan, p=np.nan, mean=np.nan)
        if sel.any():
            i = np.nonzero(sel)[0][np.argmax(p[sel])]
            peaks[n]["ma"] = dict(onset=t0, tau=tau[i], p=p[i]/sc,
                                  mean=peaks[n]["raw"]["mean"])
    glob = {"mps": (tpm[np.argmax(pm)], pm.max()),
            "vof": (tpv[np.argmax(pv)], pv.max())}
    write_csv(os.path.join(args.out, "wallPressure_mps.csv"),
              ["t", "p", "p_ma1ms", "t_sqrt_g_over_H", "p_over_rhogH",
               "p_ma1ms_over_rhogH"],
              [tpm, pm, pm_ma, tpm*sqgH, pm/sc_m, pm_ma/sc_m])
    write_csv(os.path.join(args.out, "wallPressure_vof.csv"),
              ["t", "p", "p_ma1ms", "t_sqrt_g_over_H", "p_over_rhogH",
               "p_ma1ms_over_rhogH"],
              [tpv, pv, pv_ma, tpv*sqgH, pv/sc_v, pv_ma/sc_v])

    # Counts and wall times
    parts = particle_counts(args.case_mps)
    ncells = n_cells(args.case_vof)
    exe = {"mps": log_info(args.case_mps, "mpsFoam"),
           "vof": log_info(args.case_vof, "interFoam")}

    plot_front(os.path.join(args.out, "front.png"), (tm, Tm, Zm),
               (tv, Tv, Zv), mm, ko, l0, ncells)
    plot_pressure(os.path.join(args.out, "wallPressure.png"),
                  (tpm*sqgH, pm/sc_m, pm_ma/sc_m),
                  (tpv*sqgH, pv/sc_v, pv_ma/sc_v), (tb, pb), peaks)

    # Report
    def peak_row(name, key, pk, sc):
        return ("| %s | %s | %s | %s | %s | %s |"
                % (name, key, fmt(pk["p"]*sc, "%.0f"),
                   fmt(pk["tau"]/sqgH*1e3, "%.1f"), fmt(pk["p"], "%.2f"),
                   fmt(pk["tau"], "%.2f")))
    b = peaks["buchner"]["raw"]
    dx = 0.584/np.sqrt(ncells) if ncells else np.nan
    lines = [
        "# Dam break: mpsFoam and interFoam against experiments%s"
        % (" (%s)" % args.title if args.title else ""),
        "",
        "Koshizuka & Oka's dam break: water column a = %.3f m wide, 2a = "
        "%.3f m high, tank 0.584 m, t = 0-0.5 s. Generated by "
        "`validation/damBreak/compare.py`." % (A, H),
        "",
        "| | resolution | size | ExecutionTime | ClockTime |",
        "|---|---|---|---|---|",
        "| mpsFoam | l0 = %.1f mm | %s fluid + %s wall + %s dummy = %s "
        "particles | %s s | %s s |"
        % (1e3*l0, parts.get("fluid"), parts.get("wall"),
           parts.get("dummy"), parts.get("total"),
           fmt(exe["mps"][0], "%.1f"), fmt(exe["mps"][1], "%.0f")),
        "| interFoam | dx = %.2f mm | %s cells | %s s | %s s |"
        % (1e3*dx, ncells, fmt(exe["vof"][0], "%.1f"),
           fmt(exe["vof"][1], "%.0f")),
        "",
        "Wall times: the last `ExecutionTime = ... s  ClockTime = ... s` line "
        "of log.mpsFoam / log.interFoam (ExecutionTime is the solver's CPU "
        "time, ClockTime the elapsed time in whole seconds); one core, the "
        "two solvers run one after the other.",
        "",
        "## Surge front",
        "",
        "Z = x/a against T = t sqrt(2g/a), Martin & Moyce (1952, n^2 = 2, "
        "a = 2.25 in), signed relative error of Z at the measured T for "
        "T = %.1f-%.1f (positive: ahead of the experiment). MPS front: the "
        "rightmost fluid particle with y < 2 l0, plus l0/2, every 0.01 s; "
        "VOF front: the last floor probe (y = 3 mm) with alpha > 0.5 "
        "(interFoamFront.py)." % T_RANGE,
        "",
        "| | mean | worst |",
        "|---|---|---|",
        "| mpsFoam | %+.1f %% | %+.1f %% |" % err["mps"],
        "| interFoam | %+.1f %% | %+.1f %% |" % err["vof"],
        "",
        "For reference, the mpsFoam front against Koshizuka & Oka's own "
        "computed MPS front (1996): mean %+.1f %%, worst %+.1f %%. "
        "Numerical fronts run ahead of Martin & Moyce's (their gate did not "
        "open instantly; see validation/referenceData/README.md)." % err_ko,
        "",
        "![front](front.png)",
        "",
        "## Far-wall pressure",
        "",
        "Lowest probe: mpsFoam (%.3f %.3f) m (kernel average at the wall "
        "surface), interFoam (%.3f %.3f) m (the wall cell's p). Scaled "
        "p/(rho g H), rho g H = %.0f Pa, against t sqrt(g/H) with H = %.3f m "
        "the column height (t = %.1f ms per unit)."
        % (pt_m[0], pt_m[1], pt_v[0], pt_v[1], sc_m, H, 1e3/sqgH),
        "",
        "Buchner (2002, data from Zhou et al. 1999 as in PySPH) used a "
        "column 0.6 m high and 1.2 m wide (wider than tall) in a 3.22 m "
        "tank, probe 0.12-0.16 m above the floor (0.2-0.27 H; the sources "
        "differ); here the "
        "column is 0.146 m wide, twice as tall, 0.44 m from the wall, probe "
        "0.034 H above the floor. The surge travels 1.5 H here and 3.4 H "
        "there, so it arrives earlier in t sqrt(g/H): compare the peak "
        "values and shapes, not the arrival times (the lower panel aligns "
        "the impact onsets).",
        "",
        "Impact onset: first p/(rho g H) > %.1f. First peak: the maximum "
        "over onset ... onset + %.1f in t sqrt(g/H) (%.0f ms here); "
        "'filtered' is the same for a centred %.0f ms moving average of the "
        "probe record (time-weighted)."
        % (ONSET, PEAK_WINDOW, 1e3*PEAK_WINDOW/sqgH, 1e3*MA_WIDTH),
        "",
        "| | signal | peak p (Pa) | at t (ms) | p/(rho g H) | t sqrt(g/H) |",
        "|---|---|---|---|---|---|",
        peak_row("mpsFoam", "raw", peaks["mps"]["raw"], sc_m),
        peak_row("mpsFoam", "filtered (1 ms avg)", peaks["mps"]["ma"], sc_m),
        peak_row("interFoam", "raw", peaks["vof"]["raw"], sc_v),
        peak_row("interFoam", "filtered (1 ms avg)", peaks["vof"]["ma"],
                 sc_v),
        "| Buchner 2002 | measured (H = 0.6 m) | (%.0f at H = 0.6 m) | - "
        "| %.2f | %.2f |" % (b["p"]*1000*G*0.6, b["p"], b["tau"]),
        "",
        "| | onset t sqrt(g/H) | peak - onset | mean p/(rho g H) over the "
        "window |",
        "|---|---|---|---|",
    ]
    for name, n in (("mpsFoam", "mps"), ("interFoam", "vof"),
                    ("Buchner 2002", "buchner")):
        pk = peaks[n]["raw"]
        lines.append("| %s | %s | %s | %s |"
                     % (name, fmt(pk["onset"], "%.2f"),
                        fmt(pk["tau"] - pk["onset"], "%.2f"),
                        fmt(pk["mean"], "%.2f")))
    lines += [
        "",
        "Largest raw value over the whole run: mpsFoam %.0f Pa at %.1f ms, "
        "interFoam %.0f Pa at %.1f ms. The interFoam record is smooth on "
        "this scale (one sample per time step, %.1f ms apart at the impact), "
        "so the 1 ms average hardly changes it; mpsFoam steps are %.2f ms "
        "there: its pressure bursts last about a millisecond (several "
        "steps), so the average removes only part of them."
        % (glob["mps"][1], 1e3*glob["mps"][0], glob["vof"][1],
           1e3*glob["vof"][0],
           1e3*np.median(np.diff(tpv[(tpv*sqgH >= peaks["vof"]["raw"]["onset"])
                                     & (tpv*sqgH <= peaks["vof"]["raw"]["onset"]
                                        + PEAK_WINDOW)])),
           1e3*np.median(np.diff(tpm[(tpm*sqgH >= peaks["mps"]["raw"]["onset"])
                                     & (tpm*sqgH <= peaks["mps"]["raw"]["onset"]
                                        + PEAK_WINDOW)]))),
        "",
        "![wall pressure](wallPressure.png)",
        "",
        "Numbers behind the charts: front_mps.csv, front_vof.csv "
        "(t, T, Z), wallPressure_mps.csv, wallPressure_vof.csv (t, p, "
        "1 ms average, scaled).",
        "",
    ]
    report = os.path.join(args.out, "report.md")
    with open(report, "w") as f:
        f.write("\n".join(lines))

    # Summary
    print("front vs Martin & Moyce, T = %.1f-%.1f:" % T_RANGE)
    for name, n in (("mpsFoam", "mps"), ("interFoam", "vof")):
        print("  %-9s mean %+.1f %%  worst %+.1f %%" % ((name,) + err[n]))
    print("first wall-pressure peak (y = 0.01 m), p/(rho g H) at "
          "t sqrt(g/H), H = %.3f m:" % H)
    for name, n, sc in (("mpsFoam", "mps", sc_m), ("interFoam", "vof", sc_v)):
        r, m = peaks[n]["raw"], peaks[n]["ma"]
        print("  %-9s raw %6.0f Pa = %.2f at %.2f (t = %.1f ms); "
              "1 ms avg %6.0f Pa = %.2f at %.2f"
              % (name, r["p"]*sc, r["p"], r["tau"], 1e3*r["tau"]/sqgH,
                 m["p"]*sc, m["p"], m["tau"]))
    print("  Buchner   %.2f at %.2f (H = 0.6 m tank)" % (b["p"], b["tau"]))
    print("wall time: mpsFoam %s s (%s particles), interFoam %s s (%s cells)"
          % (fmt(exe["mps"][0], "%.1f"), parts.get("total"),
             fmt(exe["vof"][0], "%.1f"), ncells))
    print("wrote", report, file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
