"""The report of the stabilityMap study: the coloured map of the dam-break
grid and the Markdown report over one or more run folders.  A part of that
study, imported by it only.
"""

import json
import os

import numpy as np

from mpsvalidation import damBreakRuns as db
from mpsvalidation import figures, runupRuns
from mpsvalidation.cases import ROOT
from mpsvalidation.studies.stabilityMapMeasure import (
    COURANT, FLUME_CLOSED, FLUME_PROFILE_BOUND, FLUME_STUDY, FRONT_BOUND, REST_END,
    REST_FLOOR_BOUND, REST_U_BOUND, REST_WINDOW, RMS_BOUND, RUNUP_STUDY, U_REF,
    flume_study_rows, measure, runup_study_rows)
from mpsvalidation.tables import fmt, md_table, write_csv

COLOURS = {"stable": "#4caf50", "inaccurate": "#ffb300", "failed": "#e53935",
           "refused": "#9e9e9e", "not run": "#ffffff"}


def plot_map(path, grid):
    plt = figures.pyplot()
    from matplotlib.patches import Patch
    levels = sorted({r["info"]["dx"] for r in grid}, reverse=True)
    fig, axes = plt.subplots(1, len(db.METHODS), figsize=(4.3*len(db.METHODS),
                                                          1.2 + 1.0*len(levels)),
                             squeeze=False)
    for ax, m in zip(axes[0], db.METHODS):
        for j, dx in enumerate(levels):
            for i, co in enumerate(COURANT):
                r = next((g for g in grid if g["info"]["method"] == m["key"]
                          and g["info"]["dx"] == dx
                          and g["info"]["co"] == co), None)
                v = r["verdict"] if r else "not run"
                ax.add_patch(plt.Rectangle((i, j), 1, 1, fc=COLOURS[v],
                                           ec="k", lw=0.6))
                if r:
                    txt = v if v != "stable" else ""
                    if v == "failed":
                        txt = "failed\nt=%.2g s" % r.get("t_end", np.nan)
                    elif r.get("measured"):
                        txt = "%.0f%%\n%.2f" % (r["front_mean_abs"], r["rms"])
                    ax.text(i + 0.5, j + 0.5, txt, ha="center", va="center",
                            fontsize=7)
        ax.set_xlim(0, len(COURANT))
        ax.set_ylim(0, len(levels))
        ax.set_xticks(np.arange(len(COURANT)) + 0.5)
        ax.set_xticklabels(["%g" % c for c in COURANT])
        ax.set_yticks(np.arange(len(levels)) + 0.5)
        ax.set_yticklabels(["%.3g mm" % (1e3*d) for d in levels])
        ax.set_xlabel("maxCo")
        ax.set_title(m["label"], fontsize=10)
    axes[0][0].set_ylabel("l0 = dx")
    fig.legend(handles=[Patch(fc=COLOURS[k], ec="k", label=k)
                        for k in ("stable", "inaccurate", "failed")],
               loc="lower center", ncol=3, fontsize=8)
    fig.suptitle("Dam break stability map (cell text: front mean |error| "
                 "%%, pressure RMS error; bounds %g %%, %g)"
                 % (FRONT_BOUND, RMS_BOUND), fontsize=9)
    fig.tight_layout(rect=(0, 0.08, 1, 0.95))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def collect(run_dir):
    path = os.path.join(run_dir, "cases.txt")
    with open(path) as f:
        dirs = [l.strip() for l in f if l.strip()]
    return [measure(db.load(d)) for d in dirs]


def conclusion(summary):
    """What the map shows, in numbers, for the top of the report: per
    method the stable, inaccurate and failed cells of the dam-break grid
    and the largest maxCo that is stable at every spacing run."""
    parts = []
    for m in db.METHODS:
        s = summary[m["key"]]
        cells = [c for v in s.values() for c in v]
        if not cells:
            continue
        spacings = sorted({dx for dx, _ in cells})
        safe = [co for co in sorted({co for _, co in cells})
                if all([dx, co] in s["stable"] for dx in spacings)]
        parts.append("%s stable in %d of %d cells (inaccurate %d, failed %d), "
                     "stable at every spacing up to maxCo %s"
                     % (m["label"], len(s["stable"]), len(cells), len(s["inaccurate"]),
                        len(s["failed"]), ("%g" % max(safe)) if safe else "none"))
    if not parts:
        return []
    return ["**In short.** On the dam-break grid (maxCo x l0 = dx): %s." % "; ".join(parts),
            ""]


def report(run_dirs, out):
    """The report over the cases of one or more run folders."""
    os.makedirs(out, exist_ok=True)
    if isinstance(run_dirs, str):
        run_dirs = [run_dirs]
    rows = [r for d in run_dirs for r in collect(d)]
    if not any(os.path.basename(d) == "coarse" for d in run_dirs):
        rows += flume_study_rows() + runup_study_rows()
    run_dir = run_dirs[0]
    grid = [r for r in rows if r["info"].get("kind", "grid") == "grid"]
    rest = [r for r in rows if r["info"].get("kind") == "rest"]
    flume = [r for r in rows if r["info"].get("kind") == "flume"]
    beach = [r for r in rows if r["info"].get("kind") == "runup"]
    label = {m["key"]: m["label"] for m in db.METHODS}
    label.update(mpsFoam="mpsFoam", interFoam="interFoam")
    plot_map(os.path.join(out, "map.png"), grid)
    write_csv(os.path.join(out, "runs.csv"),
              ["kind", "method", "dx_mm", "maxCo", "settings", "verdict", "why", "status",
               "t_end_s", "front_mean_abs_pct", "rms_err", "peak_p_over_rhogH", "umax_m_s",
               "floor_dev_pct", "wall_s", "cpu_s"],
              [[r["info"].get("kind", "grid"), r["info"]["method"],
                "%g" % (1e3*r["info"]["dx"]), "%s" % (r["info"].get("co", ""),),
                '"%s"' % json.dumps(r["info"]["settings"]).replace('"', "'"),
                r["verdict"], '"%s"' % r["why"].replace('"', "'"), r["status"],
                fmt(r.get("t_end", np.nan), "%.5g"),
                fmt(r.get("front_mean_abs", np.nan), "%.2f"),
                fmt(r.get("rms", np.nan), "%.4f"),
                fmt(r.get("peak", np.nan), "%.3f"),
                fmt(r.get("umax", np.nan), "%.4g"),
                fmt(r.get("floor_dev", np.nan), "%.2f"),
                fmt(r.get("wall", np.nan), "%.1f"),
                fmt(r.get("cpu", np.nan), "%.1f")] for r in rows])
    info = ""
    p = os.path.join(run_dir, "study.txt")
    if os.path.isfile(p):
        with open(p) as f:
            info = f.read().strip().replace("\n", "; ")
    summary = {}
    for m in db.METHODS:
        rs = [r for r in grid if r["info"]["method"] == m["key"]]
        # cells as [l0 = dx in m, maxCo]: the CI test reruns the stable ones
        summary[m["key"]] = {v: sorted([r["info"]["dx"], r["info"]["co"]]
                                       for r in rs if r["verdict"] == v)
                             for v in ("stable", "inaccurate", "failed")}
    L = ["# Stability map: MPS standard, MPS improved, VOF", ""]
    L += conclusion(summary)
    L += [
         "Generated by `validation/stabilityMap/Allrun` (studies/stabilityMap.py). "
         "Machine and build: %s." % info, "",
         "Verdicts: **failed** = the run did not finish (the solver's own "
         "message: mpsFoam stops on a non-finite value, a particle through "
         "a wall or a pressure solve that does not converge; interFoam on "
         "a floating-point error) or lost mass (MPS: fluid particle count; "
         "VOF: water volume changed by more than %g %% while the water is "
         "inside the tank, t <= %g s for the dam break); **inaccurate** = "
         "finished, but an error above the stated bound: dam break front "
         "mean |error| vs Martin & Moyce > %g %% (twice the ~10 %% every "
         "numerical front runs ahead) or far-wall pressure RMS error vs "
         "Buchner > %g rho g H (larger than Buchner's first peak, 0.69); at "
         "rest: floor pressure off rho g h by > %g %% or a spurious max "
         "|U| > %.3f m/s (1 %% of sqrt(g h)); **stable** otherwise."
         % (100*db.VOLUME_TOLERANCE, db.CLOSED_UNTIL, FRONT_BOUND, RMS_BOUND,
            REST_FLOOR_BOUND, REST_U_BOUND), "",
         "## Dam break: maxCo x resolution", "",
         "maxDeltaT = maxCo dx / sqrt(2 g H) (%.2f m/s) so that maxCo sets "
         "the step from the first step on; VOF maxAlphaCo = maxCo. The "
         "tutorials' own settings are MPS maxCo 0.2 (maxDeltaT 1 ms), VOF "
         "maxCo 0.5." % U_REF, "",
         "![map](map.png)", "",
         "| method | l0 = dx | maxCo | verdict | why | front | pressure RMS "
         "| first peak | wall (s) | CPU (s) |",
         "|---|---|---|---|---|---|---|---|---|---|"]
    for r in grid:
        i = r["info"]
        L.append("| %s | %.3g mm | %g | **%s** | %s | %s | %s | %s | %s | %s |"
                 % (label[i["method"]], 1e3*i["dx"], i["co"], r["verdict"],
                    r["why"], fmt(r.get("front_mean_abs", np.nan), "%.1f %%")
                    if r.get("measured") else "",
                    fmt(r.get("rms", np.nan), "%.3f") if r.get("measured")
                    else "", fmt(r.get("peak", np.nan), "%.2f")
                    if r.get("measured") else "",
                    fmt(r.get("wall", np.nan), "%.1f"),
                    fmt(r.get("cpu", np.nan), "%.1f")))
    L.append("")
    for m in db.METHODS:
        s = {v: ["%.3g mm/%g" % (1e3*dx, co) for dx, co in cells]
             for v, cells in summary[m["key"]].items()}
        L.append("- %s (l0 = dx/maxCo): stable %d, inaccurate %d (%s), "
                 "failed %d (%s)."
                 % (m["label"], len(s["stable"]), len(s["inaccurate"]),
                    ", ".join(s["inaccurate"]) or "-", len(s["failed"]),
                    ", ".join(s["failed"]) or "-"))
    L.append("")
    if rest:
        L += ["## At rest, %g s" % REST_END, "",
              "MPS: tutorials/mpsFoam/hydrostaticTank (0.2 m of water, l0 = "
              "10 mm, maxCo 0.2, maxDeltaT 2 ms) to %g s; noise = RMS of "
              "p - rho g (h - y) over the fluid particles of the clouds in "
              "t = %g-%g s, in %% of rho g h; floor = the floor probe's mean "
              "over that window; max |U| = the largest fluid particle speed "
              "in those clouds. VOF: interFoam in the same tank (20 x 30 "
              "cells of 10 mm, the damBreak tutorial's schemes and solvers, "
              "maxCo 0.5), max |U| over every step in the window "
              "(fieldMinMax), the floor probe at y = 5 mm against rho g "
              "(h - 5 mm)." % (REST_END, REST_WINDOW[0], REST_WINDOW[1]), "",
              "| method | settings | verdict | why | noise | floor | max |U| "
              "(m/s) | drift max (l0) | wall (s) | CPU (s) |",
              "|---|---|---|---|---|---|---|---|---|---|"]
        for r in rest:
            i = r["info"]
            L.append("| %s | %s | **%s** | %s | %s | %s | %s | %s | %s | %s |"
                     % (label[i["method"]], ", ".join(
                         "%s %s" % kv for kv in i["settings"].items()),
                        r["verdict"], r["why"],
                        fmt(r.get("rms", np.nan), "%.2f %%"),
                        fmt(r.get("floor_dev", np.nan), "%+.1f %%"),
                        fmt(r.get("umax", np.nan), "%.3g"),
                        fmt(r.get("drift_max", np.nan), "%.2f"),
                        fmt(r.get("wall", np.nan), "%.1f"),
                        fmt(r.get("cpu", np.nan), "%.1f")))
        L.append("")
    if flume:
        L += ["## Known method-breaking cases (the seed flume)", "",
              "The higher wave (a faster paddle) is run here; the flume at "
              "each resolution (too few particles over the step at 12.5 mm, "
              "the jet impact at 4-10 mm) is the speed-accuracy study's "
              "(mpsvalidation.flumeRuns, its runs in %s), "
              "classified here: **inaccurate** when the RMS over the 16 "
              "wall probes of its peak pressure minus the finest interFoam "
              "run's exceeds %g rho g H (the incident wave's own hydrostatic "
              "scale); mass: the MPS fluid particle count (particles above "
              "the open top are kept), the VOF water volume up to t = %g s "
              "(later, spray may leave through the open top). CPU: the "
              "solver's ExecutionTime." % (os.path.relpath(FLUME_STUDY, ROOT),
                                           FLUME_PROFILE_BOUND, FLUME_CLOSED),
              "",
              "| case | solver | verdict | why | CPU (s) | wall (s) |",
              "|---|---|---|---|---|---|"]
        for r in flume:
            i = r["info"]
            L.append("| %s | %s | **%s** | %s | %s | %s |"
                     % (i["case"], i["solver"], r["verdict"], r["why"],
                        fmt(r.get("cpu", np.nan), "%.1f"),
                        fmt(r.get("wall", np.nan), "%.1f")))
        L.append("")
    if beach:
        L += ["## Known method-breaking cases (the run-up beach)", "",
              "tutorials/*/solitaryRunup, the breaking wave, at each "
              "particle spacing / cell size: the speed-accuracy study's "
              "run-up runs (mpsvalidation.runupRuns, its runs in %s), "
              "classified here: **refused** = stopped at its start with the "
              "solver's message; **inaccurate** = its maximum run-up off "
              "Synolakis's breaking-wave fit (at the wave height the run has "
              "at the beach's toe) by more than %g %% (issue 17's figure); "
              "**failed** = did not finish or lost more than %g %% of its "
              "water. CPU: the solver's ExecutionTime." % (
                  os.path.relpath(RUNUP_STUDY, ROOT), 100*runupRuns.BOUND,
                  100*runupRuns.MASS_BOUND), ""]
        L += md_table(["case", "solver", "verdict", "why", "CPU (s)", "wall (s)"],
                      [[r["info"]["case"], r["info"]["solver"], "**%s**" % r["verdict"],
                        r["why"], fmt(r["cpu"], "%.1f"), fmt(r["wall"], "%.1f")]
                       for r in beach])
        L.append("")
    missing = [name for name, got in (
        ("the runs at rest (`--parts rest`)", rest),
        ("the flume's known breaking cases (`--parts flume` and the "
         "speed-accuracy study's flume runs)", flume),
        ("the run-up beach (the speed-accuracy study's run-up runs)", beach))
               if not got]
    if missing:
        L += ["**Not run in this study run** (the shared machine's CPU went "
              "to the other parts first): %s. The dam-break jet impact on "
              "the far wall is in every grid cell." % "; ".join(missing), ""]
    L += ["## Files", "", "runs.csv: every run with its verdict and "
          "numbers; map.png: the grid. Runs in validation/stabilityMap/run/ "
          "(scratch).", ""]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(L))
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    for r in rows:
        i = r["info"]
        print("%-6s %-12s %6g mm co %-5s %-10s %s"
              % (i.get("kind", "grid"), i["method"], 1e3*i["dx"],
                 i.get("co", ""), r["verdict"], r["why"]))
    return 0
