"""The run-up beach at several sizes: the run-up part of the speed-accuracy
study, classified by the stability map too (issue 17 item 5).

    python3 -m mpsvalidation speedAccuracy runup RUN [--jobs N] [--mps MM ...] [--vof MM ...]

run: tutorials/mpsFoam/solitaryRunup at each particle spacing of --mps and
tutorials/interFoam/solitaryRunup at each cell size of --vof (default
SIZES), the breaking wave (H/d = 0.30), each in RUN/<solver>_<mm>/, N at a
time (tutorialSizes.run: a run already in RUN is kept, so the runs of
validation/solitaryRunup's Allrun can be given to it, copied as
RUN/<solver>_<mm>/tutorials).

section(RUN, out): every case measured (measure_case: runup.analyse): the
maximum run-up against Synolakis's breaking-wave fit at the wave height
the run itself has at the beach's toe (its error, the figure of issue 17:
within BOUND), the mass kept, the solver's ExecutionTime (CPU); the error
against CPU time (runup.png), the cheapest run per solver within the bound.
"""

import os

import numpy as np

from mpsvalidation import cases, figures, runup
from mpsvalidation import tutorialSizes as ts
from mpsvalidation.metrics import pareto
from mpsvalidation.tables import fmt, md_table, write_csv

STUDY_RUN = os.path.join(cases.study_dir("speedAccuracy"), "run", "runup")
TUTORIAL = "solitaryRunup"
SOLVERS = ts.SOLVERS
LABEL = {"mpsFoam": "MPS (tutorial schemes)", "interFoam": "interFoam (VOF)"}
# Every wall of the beach (the toe at 2.00 m, the beach's top at 5.97 m,
# the end wall at 6.07 m, the depth 0.10 m, the crest 0.20 m) lies on the
# lattice or the mesh only for 10/k mm (607 and 397 are prime): 10 and
# 5 mm run in both; 3.33 mm would cost about 3x and 2.5 mm about 8x the
# 5 mm runs (800-1100 s of CPU), beyond this study's budget for VOF;
# MPS runs 2.5 mm too (refused at its start until mpsWater rebuilt the
# surface in the waterline's cut cells; a refusal is reported as one).
SIZES = {"mpsFoam": (0.01, 0.005, 0.0025), "interFoam": (0.01, 0.005)}
BOUND = runup.BOUND
MASS_BOUND = runup.MASS_BOUND


def case_dir(run, solver, h):
    return ts.case_dir(run, solver, TUTORIAL, h)


def run(run_dir, sizes, jobs=2):
    """sizes: {solver: [h, ...]}; runs the ones not already in run_dir."""
    ts.run(run_dir, TUTORIAL, sizes, jobs)


def measure_case(case, solver, h):
    """dict(solver, dx, case, status ('ok', a run_status status, 'refused':
    stopped before its first step), message, cpu, clock, date, and when it
    ran to the end runup.analyse's R_max, t_max, H, law, error, mass,
    size)."""
    st = cases.run_status(case, solver)
    r = dict(solver=solver, dx=h, case=case, status=st["status"],
             message=st["message"], cpu=np.nan, clock=np.nan, date="",
             error=np.nan, mass=np.nan, size="")
    if st["status"] == "not run":
        return r
    r["cpu"], r["clock"] = [np.nan if v is None else v
                            for v in (st["exec"], st["clock"])]
    r["date"] = ts.run_date(case, solver)
    if not st["ok"]:
        if not np.isfinite(st["t_end"]) and st["message"]:
            r["status"] = "refused"
        return r
    par = runup.read_parameters(case)
    a = runup.analyse(case, solver, par)
    r.update((k, a[k]) for k in ("R_max", "t_max", "H", "law", "error",
                                 "mass", "size"))
    r["H_over_d"] = a["H"]/par["depth"]
    r["within"] = bool(abs(r["error"]) <= BOUND
                       and abs(r["mass"]) <= MASS_BOUND)
    return r


def collect(run_dir=STUDY_RUN, solvers=SOLVERS):
    """measure_case for every RUN/<solver>_<mm>/ case, by solver, coarse to
    fine."""
    return [measure_case(case, solver, h)
            for solver, h, case in ts.cases_in(run_dir, TUTORIAL, solvers)]


def plot(path, rows):
    plt = figures.pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    style = {"mpsFoam": dict(color="C0", marker="o"),
             "interFoam": dict(color="C1", marker="^")}
    good = [r for r in rows if r["status"] == "ok"]
    labels = []
    for s in SOLVERS:
        rs = sorted([r for r in good if r["solver"] == s],
                    key=lambda r: r["cpu"])
        if not rs:
            continue
        ax.plot([r["cpu"] for r in rs], [100*abs(r["error"]) for r in rs],
                "-", ms=7, label=LABEL[s], **style[s])
        labels += [(r["cpu"], 100*abs(r["error"]),
                    "%g mm (%+.0f %%)" % (round(1e3*r["dx"], 3),
                                          100*r["error"]), "k") for r in rs]
    ax.axhline(100*BOUND, color="k", ls="--", lw=0.8,
               label="issue 17's bound, %g %%" % (100*BOUND))
    ax.set_xscale("log")
    ax.set_yscale("log")
    figures.plain_log_ticks(ax.xaxis)
    figures.plain_log_ticks(ax.yaxis)
    ax.set_xlabel("CPU time of the solver, ExecutionTime (s, one core)")
    ax.set_ylabel("|maximum run-up / Synolakis's fit - 1| (%)")
    ax.set_title("Solitary wave H/d = 0.30 on a 1:19.85 beach: run-up "
                 "error against cost", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    figures.label_points(ax, labels, fontsize=8)
    figures.save(fig, path, dpi=110, tight=True)


def status_text(r):
    """The status and the solver's message (cases.fatal_message)."""
    message = r["message"].rstrip(". ")
    return r["status"] + (": " + message if message else "")


def section(run_dir, out):
    """The report's run-up section (Markdown lines); writes runup.csv and
    runup.png."""
    L = ["## The run-up beach", ""]
    rows = collect(run_dir) if os.path.isdir(run_dir) else []
    if not any(r["status"] == "ok" for r in rows):
        return L + ["Not available: no finished run-up run in %s (`Allrun "
                    "-runup` makes them)." % os.path.relpath(run_dir,
                                                             cases.ROOT), ""]
    write_csv(os.path.join(out, "runup.csv"),
              ["solver", "dx_mm", "size", "status", "cpu_s", "clock_s",
               "H_toe_m", "R_max_m", "t_max_s", "synolakis_m", "error",
               "mass_change", "date", "message"],
              [[r["solver"], "%g" % round(1e3*r["dx"], 3), r["size"],
                r["status"], "%.1f" % r["cpu"], "%.1f" % r["clock"],
                "%.5f" % r.get("H", np.nan), "%.5f" % r.get("R_max", np.nan),
                "%.3f" % r.get("t_max", np.nan),
                "%.5f" % r.get("law", np.nan), "%.4f" % r["error"],
                "%.6f" % r["mass"], r["date"],
                '"%s"' % r["message"].replace('"', "'")] for r in rows])
    plot(os.path.join(out, "runup.png"), rows)
    L += ["tutorials/mpsFoam/solitaryRunup (its schemes: gradient corrected, "
          "surfacePressure hydrostatic) and tutorials/interFoam/solitaryRunup "
          "at each particle spacing / cell size, the breaking wave H/d = 0.30 "
          "(`Allrun -runup`, `python3 -m mpsvalidation speedAccuracy runup`; "
          "runs in %s). Error: the maximum run-up against Synolakis's "
          "breaking-wave fit at the H/d each run has at the beach's toe "
          "(validation/solitaryRunup's report says how both are read); the "
          "figure of issue 17 is %g %%, with the mass kept to %g %%. Cost: "
          "the solver's ExecutionTime (CPU) on one core; the runs shared "
          "the 2-core machine, so only CPU compares."
          % (os.path.relpath(run_dir, cases.ROOT), 100*BOUND,
             100*MASS_BOUND), ""]
    L += md_table(
        ["solver", "dx (mm)", "size", "status", "CPU (s)", "H/d at the toe",
         "R max (mm)", "Synolakis (mm)", "error", "mass change", "run"],
        [[LABEL[r["solver"]], "%g" % round(1e3*r["dx"], 3), r["size"],
          r["status"], fmt(r["cpu"], "%.0f"),
          fmt(r.get("H_over_d", np.nan), "%.3f"),
          fmt(1e3*r.get("R_max", np.nan), "%.1f"),
          fmt(1e3*r.get("law", np.nan), "%.1f"),
          fmt(100*r["error"], "%+.0f %%"), fmt(100*r["mass"], "%+.3f %%"),
          r["date"]] for r in rows])
    L += ["", "![run-up](runup.png)", ""]
    good = [r for r in rows if r["status"] == "ok"]
    front = pareto([(r["cpu"], abs(r["error"])) for r in good])
    L.append("Pareto front (CPU, |error|): %s." % ", ".join(
        "%s %g mm (%.0f s, %.0f %%)" % (LABEL[good[i]["solver"]],
                                        round(1e3*good[i]["dx"], 3),
                                        good[i]["cpu"],
                                        100*abs(good[i]["error"]))
        for i in sorted(front, key=lambda i: good[i]["cpu"])))
    L.append("")
    best = {}
    for s in SOLVERS:
        under = [r for r in good if r["solver"] == s and r["within"]]
        cheapest = min(under, key=lambda r: r["cpu"]) if under else None
        best[s] = ("%g mm, %.0f s" % (round(1e3*cheapest["dx"], 3), cheapest["cpu"])
                   if cheapest else "none of its runs")
    L += ["Cheapest run within %g %% of the fit: %s." % (
        100*BOUND, "; ".join("%s %s" % (LABEL[s], best[s]) for s in SOLVERS)), ""]
    left = [r for r in rows if r["status"] != "ok"]
    if left:
        L += ["Not in the chart: %s." % "; ".join(
            "%s %g mm %s" % (LABEL[r["solver"]], round(1e3*r["dx"], 3),
                             status_text(r)) for r in left), ""]
    return L
