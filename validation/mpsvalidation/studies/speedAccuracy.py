"""Speed against accuracy: MPS standard, MPS improved and VOF (issue 7).

    python3 -m mpsvalidation speedAccuracy run RUN [--coarse] [--budget MIN]
    python3 -m mpsvalidation speedAccuracy flume FLUME_RUN [--jobs N] [--mps MM ...] [--vof MM ...]
    python3 -m mpsvalidation speedAccuracy runup RUNUP_RUN [--jobs N] [--mps MM ...] [--vof MM ...]
    python3 -m mpsvalidation speedAccuracy report RUN --out DIR [--flume FLUME_RUN] [--runup RUNUP_RUN]

run: the dam break (damBreakRuns) with each method at each
spacing of LEVELS (--coarse: COARSE, 14.6 and 7.3 mm), one run at a time,
coarse to fine, cheapest method first within a spacing.  --budget: minutes
of wall time for the whole run step; a run whose predicted wall time (the
previous spacing's, times the growth measured between the two spacings
before, or x GROWTH_GUESS when only one is known) would end past the
budget is skipped and reported as skipped.

report: per run the front mean |error| against Martin & Moyce (T = 0.4-3.1)
and the far-wall pressure RMS error against Buchner (onsets aligned, over
onset ... onset + 1.5 in t sqrt(g/H), as validation/schemes), the CPU time
of the whole run (runner: user + system of Allrun and its children)
and its wall-clock time; one log-log chart per metric, error against CPU
time (and against wall-clock time beside it), one line per method, the
Pareto front marked; the cheapest run per method (by CPU time) under each
error bound of BOUNDS and the ratios between methods; runs.csv
with every number.  --flume FLUME_RUN: the flume runs of the flume action
(flumeRuns: each solver at 4-5 resolutions), compared with the finest
interFoam one.  --runup RUNUP_RUN: the run-up beach's runs of the runup
action (runupRuns: each solver at 10 and 5 mm, MPS also 2.5 mm), the
maximum run-up against Synolakis's breaking-wave fit.
"""

import os
import re
import sys
import time

import numpy as np

from mpsvalidation import damBreakRuns as db
from mpsvalidation import flumeRuns, metrics, runner, runupRuns
from mpsvalidation.cases import ROOT
from mpsvalidation.damBreakTank import T_RANGE
from mpsvalidation.studies import command_line
from mpsvalidation.studies.speedAccuracyReport import (
    METRICS, conclusion, files_lines, intro, metric_sections, plot_metric,
    runs_table, summary_lines, write_runs_csv)
from mpsvalidation.tables import fmt

# Every spacing of damBreakRuns.SPACINGS up to 3.65 mm (n = 160 a side);
# 1.825 mm (n = 320) only with --finest: ~10x the 3.65 mm cost per method
LEVELS = db.SPACINGS[:5]
FINEST = db.SPACINGS[5]
COARSE = (db.SPACINGS[0], db.SPACINGS[2])   # 14.6, 7.3 mm: the CI study
RUN_LIMIT = 4*3600          # s per run: only a safety net
GROWTH_GUESS = 8.0          # cost factor of the next spacing, first guess

def folder_name(method, dx):
    return "%s_%s" % (method["key"], db.mm(dx))


# -------------------------------------------------------------------- run ---

def predicted_wall(walls):
    """Next spacing's wall time from this method's walls so far (s)."""
    if not walls:
        return 0.0
    if len(walls) >= 2 and walls[-2] > 0:
        return walls[-1]*max(walls[-1]/walls[-2], 2.0)
    return walls[-1]*GROWTH_GUESS


def run(run_dir, coarse=False, budget=None, finest=False, only=None):
    """only: spacings in mm (as db.mm names them, e.g. 3.65) to run, adding
    to the runs already in run_dir."""
    levels = COARSE if coarse else LEVELS + ((FINEST,) if finest else ())
    if only:
        levels = [dx for dx in db.SPACINGS
                  if any(abs(1e3*dx - v) < 1e-3 for v in only)]
    os.makedirs(run_dir, exist_ok=True)
    start = time.monotonic()
    deadline = start + 60*budget if budget else None
    walls = {m["key"]: [] for m in db.METHODS}
    with open(os.path.join(run_dir, "study.txt"), "a") as f:
        f.write("%s mm started %s; budget %s min; %s\n%s\n"
                % ("/".join("%.3g" % (1e3*dx) for dx in levels),
                   time.strftime("%Y-%m-%d %H:%M:%S"), budget,
                   runner.machine_note(), runner.solver_note(ROOT)))
    for dx in levels:
        order = sorted(db.METHODS, key=lambda m: predicted_wall(
            walls[m["key"]]))
        for method in order:
            folder = folder_name(method, dx)
            guess = predicted_wall(walls[method["key"]])
            skip = os.path.join(run_dir, folder, "skipped.txt")
            if deadline and time.monotonic() + guess > deadline:
                os.makedirs(os.path.dirname(skip), exist_ok=True)
                with open(skip, "w") as f:
                    f.write("predicted wall time %.0f s would end %.0f min "
                            "past the %g min budget\n"
                            % (guess, (time.monotonic() + guess - deadline)
                               / 60, budget))
                print("  skipped %s: predicted %.0f s" % (folder, guess),
                      flush=True)
                continue
            case = db.setup(run_dir, folder, method, dx)
            r = runner.run_case(case["dir"], env=case["env"],
                                     limit=RUN_LIMIT)
            walls[method["key"]].append(r["wall"])
    print("runs done in %.0f s" % (time.monotonic() - start))


# ----------------------------------------------------------------- report ---

def collect(run_dir):
    """Every run (measured) and every skipped one, in SPACINGS order."""
    rows = []
    for method in db.METHODS:
        for dx in db.SPACINGS:
            folder = os.path.join(run_dir, folder_name(method, dx))
            skip = os.path.join(folder, "skipped.txt")
            if os.path.isfile(skip):
                with open(skip) as f:
                    rows.append(dict(method=method["key"], dx=dx,
                                     status="skipped",
                                     message=f.read().strip(),
                                     measured=False, ok=False))
                continue
            sub = ("interFoam", "damBreak") if method["solver"] == \
                "interFoam" else ("mpsFoam", "damBreak")
            case = os.path.join(folder, "tutorials", *sub)
            if not os.path.isfile(os.path.join(case, "study.json")):
                continue
            rows.append(db.measure(case))
    return rows


REFERENCE_FILES = ("reference_front.csv", "reference_pressure.csv")


def finest_vof(rows):
    """The reference: dict(dx, front=(T, Z), trace=(tau, p/(rho g H)),
    onset) of the finest measured interFoam run among rows, or None."""
    vofs = [r for r in rows if r["method"] == "vof" and r.get("ok")
            and r.get("measured")]
    if not vofs:
        return None
    r = min(vofs, key=lambda r: r["dx"])
    return dict(dx=r["dx"], front=r["front"], trace=r["trace"][:2],
                onset=r["onset"], row=r)


def write_reference(out, ref):
    """The reference's front and pressure trace as CSV (for the CI test)."""
    T, Z = ref["front"]
    tau, ps = ref["trace"]
    for name, head, cols in ((REFERENCE_FILES[0], "T,Z", (T, Z)),
                             (REFERENCE_FILES[1], "tau,p_over_rhogH",
                              (tau, ps))):
        with open(os.path.join(out, name), "w") as f:
            f.write("# interFoam dam break at dx = %.6g m (the finest VOF run "
                    "of validation/speedAccuracy); impact onset tau = %.6g\n"
                    "%s\n" % (ref["dx"], ref["onset"], head))
            for a, b in zip(*cols):
                f.write("%.6g,%.6g\n" % (a, b))


def read_reference(folder):
    """The reference write_reference wrote to folder."""
    out = {}
    for name, key in zip(REFERENCE_FILES, ("front", "trace")):
        path = os.path.join(folder, name)
        with open(path) as f:
            first = f.readline()
        m = re.search(r"dx = (\S+) m.*onset tau = (\S+)", first)
        out["dx"], out["onset"] = float(m.group(1)), float(m.group(2))
        data = np.loadtxt(path, delimiter=",", skiprows=2, ndmin=2)
        out[key] = (data[:, 0], data[:, 1])
    return out


def against_reference(rows, ref):
    """Add front_vof and rms_vof to every measured row: the differences from
    the reference run (NaN for the reference itself)."""
    Tr, Zr = ref["front"]
    okr = np.isfinite(Zr) & (Tr >= T_RANGE[0]) & (Tr <= T_RANGE[1])
    tau_r, ps_r = ref["trace"]
    for r in rows:
        r["front_vof"] = r["rms_vof"] = np.nan
        if r is ref.get("row") or not r.get("measured"):
            continue
        T, Z = r["front"]
        ok = np.isfinite(Z)
        rel = np.interp(Tr[okr], T[ok], Z[ok])/Zr[okr] - 1
        r["front_vof"] = 100*float(np.abs(rel).mean())
        tau, ps = r["trace"][:2]
        r["rms_vof"], _ = metrics.rms_against(tau, ps, r["onset"], tau_r,
                                               ps_r, ref["onset"])


def report(run_dir, out, flume_run=None, runup_run=None):
    """The report of the runs in run_dir (and the flume runs in flume_run,
    the run-up runs in runup_run):
    out/report.md, runs.csv, the charts and the reference's traces."""
    os.makedirs(out, exist_ok=True)
    rows = collect(run_dir)
    ref = finest_vof(rows)
    if ref:
        against_reference(rows, ref)
        write_reference(out, ref)
    write_runs_csv(os.path.join(out, "runs.csv"), rows)
    for key, lab, unit, _, _ in METRICS:
        plot_metric(os.path.join(out, "pareto_%s.png" % key), rows, key, lab,
                    unit)
    info = ""
    path = os.path.join(run_dir, "study.txt")
    if os.path.isfile(path):
        with open(path) as f:
            info = f.read().strip().replace("\n", "; ")
    sections, summary = metric_sections(rows)
    head = intro(rows, ref, info, db.END_TIME, FINEST)
    L = head[:2] + conclusion(summary) + head[2:] + runs_table(rows) + sections
    L += summary_lines(summary)
    if flume_run:
        L += flumeRuns.section(flume_run, out)
    if runup_run:
        L += runupRuns.section(runup_run, out)
    L += files_lines()
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(L))
    for r in rows:
        print("%-12s %6s mm %-8s front %s  rms %s  peak %s  wall %s  cpu %s"
              % (r["method"], fmt(1e3*r["dx"], "%.3g"), r["status"],
                 fmt(r.get("front_mean_abs", np.nan), "%.1f"),
                 fmt(r.get("rms", np.nan), "%.3f"),
                 fmt(r.get("peak", np.nan), "%.2f"),
                 fmt(r.get("wall", np.nan), "%.1f"),
                 fmt(r.get("cpu", np.nan), "%.1f")))
    print("wrote", os.path.join(out, "report.md"), file=sys.stderr)
    return 0

def main(argv=None):
    ap, sub = command_line("speedAccuracy", __doc__)
    s = sub.add_parser("run")
    s.add_argument("run")
    s.add_argument("--coarse", action="store_true")
    s.add_argument("--budget", type=float, help="minutes of wall time")
    s.add_argument("--finest", action="store_true",
                   help="also 1.825 mm (n = 320)")
    s.add_argument("--only", type=float, nargs="+", metavar="MM",
                   help="run only these spacings (mm), keep the others")
    f = sub.add_parser("flume", help="the seed flume at several sizes")
    f.add_argument("run")
    f.add_argument("--jobs", type=int, default=2)
    f.add_argument("--mps", type=float, nargs="*", metavar="MM",
                   default=[1e3*h for h in flumeRuns.SIZES])
    f.add_argument("--vof", type=float, nargs="*", metavar="MM",
                   default=[1e3*h for h in flumeRuns.SIZES])
    u = sub.add_parser("runup", help="the run-up beach at several sizes")
    u.add_argument("run")
    u.add_argument("--jobs", type=int, default=2)
    u.add_argument("--mps", type=float, nargs="*", metavar="MM",
                   default=[1e3*h for h in runupRuns.SIZES["mpsFoam"]])
    u.add_argument("--vof", type=float, nargs="*", metavar="MM",
                   default=[1e3*h for h in runupRuns.SIZES["interFoam"]])
    r = sub.add_parser("report")
    r.add_argument("run")
    r.add_argument("--out", required=True)
    r.add_argument("--flume", help="the flume action's run folder")
    r.add_argument("--runup", help="the runup action's run folder")
    args = ap.parse_args(argv)
    if args.cmd == "run":
        run(os.path.abspath(args.run), args.coarse, args.budget,
            args.finest, args.only)
        return 0
    if args.cmd in ("flume", "runup"):
        (flumeRuns if args.cmd == "flume" else runupRuns).run(
            os.path.abspath(args.run),
            {"mpsFoam": [v/1e3 for v in args.mps],
             "interFoam": [v/1e3 for v in args.vof]}, args.jobs)
        return 0
    return report(os.path.abspath(args.run), os.path.abspath(args.out),
                  args.flume and os.path.abspath(args.flume),
                  args.runup and os.path.abspath(args.runup))
