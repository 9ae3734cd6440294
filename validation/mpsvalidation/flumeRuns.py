"""The seed flume at several sizes: the flume part of the speed-accuracy
study, and the runs the stability map, flumeSchemes and flumeTerms build on.

    python3 -m mpsvalidation speedAccuracy flume RUN [--jobs N] [--mps MM ...] [--vof MM ...]

run: tutorials/mpsFoam/breakingWaveStep at each particle spacing of --mps
and tutorials/interFoam/breakingWaveStep at each cell size of --vof
(default SIZES: 12.5, 10, 6.25, 5, 4 mm for both; the sizes that put every
wall of the flume on the lattice or the mesh), each in RUN/<solver>_<mm>/,
N at a time (default 2: one per core of this machine), the costliest
first.  A run already in RUN (its solver log) is kept, so a study can be
continued or given runs made elsewhere (validation/breakingWaveStep's
Allrun, copied as RUN/<solver>_<mm>/tutorials); delete a run's folder to
run it again.

section(RUN, out): every case in RUN measured (measure_case): its wall
pressure at the 16 probes y = 0.1025-0.2525 m, arrival (metrics.arrival_time,
as the breakingWaveStep report), the peak force on the probes; against the
reference, the finest interFoam run that reached END_TIME: the RMS over
the probes of its peak minus the reference's in rho g H (H = 0.09 m: 883
Pa), the error of the largest peak, of the peak force and of the arrival.
Cost: the solver's ExecutionTime (CPU) and ClockTime from its log: the
runs share the machine N at a time, so CPU is what compares.
"""

import os

import numpy as np

from mpsvalidation import cases, figures, flumeCase, foamio
from mpsvalidation import tutorialSizes as ts
from mpsvalidation.cases import ROOT
from mpsvalidation.metrics import pareto
from mpsvalidation.tables import fmt, write_csv

RHO_G_H = 1000*9.81*0.09
# This study's runs (Allrun -flume); its finest interFoam run is the flume
# reference of the other studies too (reference())
STUDY_RUN = os.path.join(cases.study_dir("speedAccuracy"), "run", "flume")
END_TIME = 3.0          # s, the flume tutorials' endTime (the impact is over
                        # by 2.8 s)
SOLVERS = ts.SOLVERS
TUTORIAL = "breakingWaveStep"
LABEL = {"mpsFoam": "MPS standard", "interFoam": "interFoam (VOF)"}
# Every wall of the flume (the 0.10 m step, its edge at 2.70 m, the 3.00 m
# wall) lies on a 100 mm grid: these divide it.  12.5 mm leaves 2 particles
# over the step's 3 cm of water, which mpsFoam refuses (the stability map's
# "too few particles" case); 4 mm is the finest that fits this machine's
# budget (interFoam ~40 min of CPU).
SIZES = (0.0125, 0.01, 0.00625, 0.005, 0.004)
# Error bounds for the cheapest-run table (profile RMS in rho g H).  The
# stated one, 0.5, is what a designer could use; no run reaches it against
# the 4 mm reference (the impact peak still grows with resolution: 2.69 at
# 5 mm, 4.22 at 4 mm for VOF), so the coarser bounds give the ratio
# between the methods where both reach them.
BOUNDS = (2.0, 1.5, 1.0, 0.5)
PRIMARY_BOUND = 0.5


mm = ts.mm


def case_dir(run, solver, h=None, folder=None):
    """RUN/<folder>/tutorials/<solver>/breakingWaveStep; folder defaults to
    <solver>_<mm>."""
    return ts.case_dir(run, solver, TUTORIAL, h, folder)


def setup(run, solver, h, folder=None):
    """A clean copy of the project's tutorials in RUN/<folder>/; (case, env)
    with the size h set through the tutorial's SPACING or CELLSIZE."""
    return ts.setup(run, solver, TUTORIAL, h, folder)


run_pool = ts.run_pool


def run(run_dir, sizes, jobs=2):
    """sizes: {solver: [h, ...]}; runs the ones not finished in run_dir."""
    ts.run(run_dir, TUTORIAL, sizes, jobs)


# ------------------------------------------------------------- measuring ---

def measure_case(case, solver, h=None):
    """dict(solver, dx, size, status ('ok', 'stopped', 'refused', 'not
    run'), message, cpu, clock, end, date, arrival, y, peak, peak_ma,
    F_peak) of one flume case."""
    r = dict(solver=solver, dx=h, case=case, size=None, status="not run",
             message="", cpu=np.nan, clock=np.nan, end=np.nan, date="",
             arrival=np.nan, F_peak=np.nan)
    log = os.path.join(case, "log." + solver)
    if not os.path.isfile(log):
        return r
    st = cases.run_status(case, solver)
    r["cpu"], r["clock"] = [np.nan if v is None else v
                            for v in (st["exec"], st["clock"])]
    r["date"] = ts.run_date(case, solver)
    r["message"] = st["message"]
    if solver == "mpsFoam":
        fluid, _, _, l0 = flumeCase.mps_particles(case)
        r["size"] = fluid
        r["dx"] = l0 if np.isfinite(l0) else h
    else:
        r["size"] = foamio.n_cells(case)
    vof = os.path.join(os.path.dirname(os.path.dirname(case)), "interFoam",
                       "breakingWaveStep")
    par = flumeCase.read_parameters(case, vof)
    if r["dx"] is None and solver == "interFoam":
        r["dx"] = flumeCase.vof_cell_size(case, par)
    probes = os.path.join(case, "postProcessing", "wallPressure", "0", "p")
    if not os.path.isfile(probes):
        r["status"] = "refused" if r["message"] else "not run"
        return r
    _, _, w = flumeCase.analyse_case(case, solver, par)
    r["end"] = float(w["t"][-1]) if w["t"].size else np.nan
    r["status"] = "ok" if st["ok"] and r["end"] >= END_TIME - 0.01 \
        else "stopped"
    r.update(arrival=w["arrival"], y=w["y"], peak=np.asarray(w["peak"]),
             peak_ma=np.asarray(w["peak_ma"]), F_peak=w["F_peak"])
    return r


def collect(run_dir, solvers=SOLVERS):
    """measure_case for every RUN/<solver>_<mm>/ case of the given solvers,
    by solver and size."""
    rows = [measure_case(case, solver, h)
            for solver, h, case in ts.cases_in(run_dir, TUTORIAL, solvers)]
    rows.sort(key=lambda r: (SOLVERS.index(r["solver"]), -r["dx"]))
    return rows


def against_reference(rows):
    """The reference (finest complete interFoam run) and, for every other
    complete run, its errors against it; the reference row or None."""
    refs = [r for r in rows if r["solver"] == "interFoam"
            and r["status"] == "ok"]
    if not refs:
        return None
    ref = min(refs, key=lambda r: r["dx"])
    ref["reference"] = True
    for r in rows:
        r.setdefault("reference", False)
        if r["status"] != "ok" or r["reference"]:
            continue
        if not np.allclose(r["y"], ref["y"]):
            raise ValueError("%s: wall probes differ from the reference's"
                             % r["case"])
        r["profile_rms"] = profile_error(r["peak"], ref["peak"])
        r["profile_rms_ma"] = profile_error(r["peak_ma"], ref["peak_ma"])
        r["max_peak_err"] = float(np.max(r["peak"])/np.max(ref["peak"]) - 1)
        r["force_err"] = float(r["F_peak"]/ref["F_peak"] - 1)
        r["arrival_err"] = float(r["arrival"] - ref["arrival"])
    return ref


def profile_error(peak, ref_peak):
    """RMS over the wall probes of a run's peak pressure minus the
    reference's, in rho g H."""
    d = (np.asarray(peak) - np.asarray(ref_peak))/RHO_G_H
    return float(np.sqrt(np.mean(d**2)))


def reference(run_dir=STUDY_RUN):
    """The flume reference: the finest complete interFoam run of run_dir
    (against_reference), or None when there is none."""
    if not os.path.isdir(run_dir):
        return None
    return against_reference(collect(run_dir, ("interFoam",)))


METRICS = (("profile_rms", "RMS over the 16 wall probes of peak p - "
            "reference's (rho g H)"),
           ("abs_force_err", "|peak force on the probes / reference's - 1|"))


def _value(r, key):
    if key == "abs_force_err":
        return abs(r.get("force_err", np.nan))
    return r.get(key, np.nan)


def plot(path, rows, ref):
    plt = figures.pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
    style = {"mpsFoam": dict(color="C0", marker="o"),
             "interFoam": dict(color="C1", marker="^")}
    labels = {}
    for ax, (key, label) in zip(axes, METRICS):
        good = [r for r in rows if r["status"] == "ok" and not r["reference"]
                and np.isfinite(_value(r, key)) and _value(r, key) > 0]
        for s in SOLVERS:
            rs = sorted([r for r in good if r["solver"] == s],
                        key=lambda r: r["cpu"])
            if not rs:
                continue
            ax.plot([r["cpu"] for r in rs], [_value(r, key) for r in rs],
                    "-", ms=7, label=LABEL[s], **style[s])
            labels.setdefault(ax, []).extend(
                (r["cpu"], _value(r, key), "%g mm" % round(1e3*r["dx"], 3),
                 "k") for r in rs)
        front = pareto([(r["cpu"], _value(r, key)) for r in good])
        if front:
            pts = sorted((good[i]["cpu"], _value(good[i], key))
                         for i in front)
            ax.step([p[0] for p in pts], [p[1] for p in pts], where="post",
                    color="k", lw=1, ls="--", alpha=0.6)
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "s", ms=11,
                    mfc="none", mec="k", label="Pareto front")
        ax.axvline(ref["cpu"], color="C1", ls=":", lw=1,
                   label="reference: interFoam %g mm (%.0f s)"
                   % (round(1e3*ref["dx"], 3), ref["cpu"]))
        ax.set_xscale("log")
        ax.set_yscale("log")
        figures.plain_log_ticks(ax.xaxis)
        figures.plain_log_ticks(ax.yaxis)
        ax.set_xlabel("CPU time of the solver, ExecutionTime (s, one core)")
        ax.set_ylabel(label.replace(" of peak", "\nof peak").replace(
            " / reference", "\n/ reference"), fontsize=8)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.suptitle("Seed flume (step 0.30 m): wall pressure against the "
                 "finest interFoam run", fontsize=10)
    fig.tight_layout()
    for ax, ls in labels.items():
        figures.label_points(ax, ls, fontsize=8)
    fig.tight_layout()
    figures.save(fig, path, dpi=110, tight=True)


def section(run_dir, out):
    """The report's flume section (Markdown lines); writes flume.csv and
    flume.png."""
    L = ["## The seed flume", ""]
    rows = collect(run_dir) if os.path.isdir(run_dir) else []
    ref = against_reference(rows) if rows else None
    if ref is None:
        return L + ["Not available: no complete interFoam flume run in %s "
                    "(`Allrun -flume` makes them)." % run_dir, ""]
    write_csv(os.path.join(out, "flume.csv"),
              ["solver", "dx_mm", "size", "status", "cpu_s", "clock_s", "end_s",
               "arrival_s", "largest_peak_rhogH", "peak_force_N_per_m",
               "profile_rms_rhogH", "profile_rms_1ms_rhogH", "largest_peak_err",
               "force_err", "arrival_err_s", "reference", "date", "message"],
              [[r["solver"], "%g" % round(1e3*r["dx"], 3), "%s" % (r["size"],),
                r["status"], "%.1f" % r["cpu"], "%.1f" % r["clock"], "%.3f" % r["end"],
                "%.4f" % r["arrival"],
                "%.3f" % (np.max(r["peak"])/RHO_G_H if "peak" in r else np.nan),
                "%.2f" % r["F_peak"], "%.4f" % r.get("profile_rms", np.nan),
                "%.4f" % r.get("profile_rms_ma", np.nan),
                "%.4f" % r.get("max_peak_err", np.nan),
                "%.4f" % r.get("force_err", np.nan),
                "%.4f" % r.get("arrival_err", np.nan), "%s" % (r["reference"],),
                r["date"], '"%s"' % r["message"].replace('"', "'")] for r in rows])
    plot(os.path.join(out, "flume.png"), rows, ref)
    L += ["tutorials/mpsFoam/breakingWaveStep (standard schemes) and "
          "tutorials/interFoam/breakingWaveStep at each particle spacing / "
          "cell size, everything else the tutorials' (`Allrun -flume`, "
          "`python3 -m mpsvalidation speedAccuracy flume`; runs in validation/speedAccuracy/run/flume). "
          "Reference: the finest interFoam run, %g mm. Errors: **profile** = "
          "RMS over the 16 wall probes (y = 0.1025-0.2525 m) of (peak p - "
          "the reference's peak)/(rho g H), H = 0.09 m, raw samples (1 ms "
          "moving average in flume.csv); **force** = the peak force on the "
          "probes against the reference's; arrival = the first 10 ms mean "
          "above rho g H (metrics.arrival_time). Cost: the solver's "
          "ExecutionTime (CPU) on one core; the runs went two at a time on "
          "the 2-core machine, so ClockTime (wall) includes sharing and "
          "only CPU compares. The run date is each solver log's banner."
          % round(1e3*ref["dx"], 3), "",
          "| solver | dx (mm) | particles / cells | status | CPU (s) | "
          "wall (s) | arrival (s) | largest peak (rho g H) | peak force "
          "(N/m) | profile RMS error | largest peak vs ref | force vs ref "
          "| arrival - ref (s) | run |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        # the solver's message is under the table (Not in the charts)
        status = r["status"]
        big = np.max(r["peak"])/RHO_G_H if "peak" in r else np.nan
        L.append("| %s%s | %g | %s | %s | %s | %s | %s | %s | %s | %s | %s "
                 "| %s | %s | %s |"
                 % (LABEL[r["solver"]], " (reference)" if r["reference"]
                    else "", round(1e3*r["dx"], 3),
                    "n/a" if r["size"] is None else r["size"], status,
                    fmt(r["cpu"], "%.0f"), fmt(r["clock"], "%.0f"),
                    fmt(r["arrival"], "%.3f"), fmt(big, "%.2f"),
                    fmt(r["F_peak"], "%.0f"),
                    fmt(r.get("profile_rms", np.nan), "%.3f"),
                    fmt(100*r.get("max_peak_err", np.nan), "%+.0f %%"),
                    fmt(100*r.get("force_err", np.nan), "%+.0f %%"),
                    fmt(r.get("arrival_err", np.nan), "%+.3f"), r["date"]))
    L += ["", "![flume](flume.png)", ""]
    good = [r for r in rows if r["status"] == "ok" and not r["reference"]]
    for key, label in METRICS:
        front = pareto([(r["cpu"], _value(r, key)) for r in good])
        L.append("Pareto front, %s: %s." % (label, ", ".join(
            "%s %g mm (%.0f s, %.3g)" % (LABEL[good[i]["solver"]],
                                         round(1e3*good[i]["dx"], 3),
                                         good[i]["cpu"], _value(good[i], key))
            for i in sorted(front, key=lambda i: good[i]["cpu"]))))
        L.append("")
    L += ["Cheapest run per method (CPU) with the profile RMS error at or "
          "under the bound, and the ratio of the methods' CPU times:", "",
          "| bound (rho g H) | MPS standard | interFoam (VOF) | MPS / VOF |",
          "|---|---|---|---|"]
    for b in BOUNDS:
        best = {}
        for s in SOLVERS:
            under = [r for r in good if r["solver"] == s
                     and r.get("profile_rms", np.inf) <= b]
            if under:
                best[s] = min(under, key=lambda r: r["cpu"])
        cells = ["%g mm: %.3f, %.0f s" % (round(1e3*best[s]["dx"], 3),
                                           best[s]["profile_rms"],
                                           best[s]["cpu"])
                 if s in best else "none reaches it" for s in SOLVERS]
        ratio = ("%.2f" % (best["mpsFoam"]["cpu"]/best["interFoam"]["cpu"])
                 if len(best) == 2 else "n/a")
        L.append("| %s%g%s | %s | %s | %s |"
                 % ("**" if b == PRIMARY_BOUND else "", b,
                    "** (stated)" if b == PRIMARY_BOUND else "",
                    cells[0], cells[1], ratio))
    L += ["", "Convergence with resolution (profile RMS error, coarse to "
          "fine): " + "; ".join(
              "%s: %s" % (LABEL[s], ", ".join(
                  "%g mm %.3f" % (round(1e3*r["dx"], 3), r["profile_rms"])
                  for r in sorted(good, key=lambda r: -r["dx"])
                  if r["solver"] == s)) for s in SOLVERS) + ".", ""]
    left = [r for r in rows if r["status"] != "ok"]
    if left:
        L += ["Not in the charts: %s." % "; ".join(
            "%s %g mm %s%s" % (LABEL[r["solver"]], round(1e3*r["dx"], 3),
                               r["status"], (" (%s)" % r["message"])
                               if r["message"] else "") for r in left), ""]
    return L
