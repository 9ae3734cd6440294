"""The report of the speedAccuracy study: its charts (error against CPU
time, the Pareto front) and its Markdown sections.  A part of that study,
imported by it only; the rows are those of speedAccuracy.collect.
"""

import numpy as np

from mpsvalidation import damBreakRuns as db
from mpsvalidation import figures
from mpsvalidation.metrics import pareto
from mpsvalidation.tables import fmt, write_csv

METRICS = [
    # key, label, unit, bounds (cheapest run under each), primary bound
    ("front_mean_abs", "surge front: mean |error| vs Martin & Moyce", "%",
     (15.0, 12.0, 10.0), 12.0),
    ("rms", "far-wall pressure: RMS error vs Buchner", "p/(rho g H)",
     (0.8, 0.6, 0.5), 0.6),
    ("front_vof", "surge front: mean |difference| vs the finest VOF run",
     "%", (5.0, 3.0, 2.0), 3.0),
    ("rms_vof", "far-wall pressure: RMS difference vs the finest VOF run",
     "p/(rho g H)", (1.0, 0.5, 0.3), 0.5),
]
# The last two compare with the finest interFoam run of the study in this
# same tank (as the flume does): the experiments above differ from the
# simulations in ways no resolution removes (Martin & Moyce's gate, 10 %;
# Buchner's larger tank), so only these two can show convergence.  Bounds:
# 3 % is the VOF front's own probe spacing (5 mm) at the mid-run Z ~ 1,
# 0.5 rho g H a quarter of the finest VOF first peak (~2 rho g H).
# Why these bounds: every numerical front runs ~10 % ahead of Martin &
# Moyce because their gate took time to open (validation/referenceData/
# README.md), so 10 % is about the floor and 12 % "within the experiment's
# own bias plus 2 %"; Buchner's first peak is 0.69 rho g H, so an RMS
# error of 0.6 rho g H over the impact is an error the size of the signal
# and 0.5 is interFoam's at the default 80 x 80 (validation/schemes).

STYLE = {"mpsStandard": dict(color="C0", marker="o"),
         "mpsImproved": dict(color="C2", marker="s"),
         "vof": dict(color="C1", marker="^")}


def usable(r, key):
    return r.get("ok") and r.get("measured") and np.isfinite(r.get(key,
                                                                  np.nan))


def plot_metric(path, rows, key, label, unit):
    plt = figures.pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    labels = {}
    for ax, cost, cost_label in ((axes[0], "cpu", "CPU time of the run "
                                  "(s, user + system)"),
                                 (axes[1], "wall", "wall-clock time of the "
                                  "run (s, machine shared)")):
        good = [r for r in rows if usable(r, key) and r.get(cost)]
        for m in db.METHODS:
            rs = sorted([r for r in good if r["method"] == m["key"]],
                        key=lambda r: -r["dx"])
            if not rs:
                continue
            x = [r[cost] for r in rs]
            y = [r[key] for r in rs]
            ax.plot(x, y, "-", label=m["label"], lw=1.3, ms=7,
                    **STYLE[m["key"]])
            labels.setdefault(ax, []).extend(
                (r[cost], r[key], "%.3g" % (1e3*r["dx"]),
                 STYLE[m["key"]]["color"]) for r in rs)
        pts = [(r[cost], r[key]) for r in good]
        front = pareto(pts)
        if front:
            fx = [pts[i][0] for i in front]
            fy = [pts[i][1] for i in front]
            ax.step(fx + [ax.get_xlim()[1]], fy + [fy[-1]], where="post",
                    color="k", lw=0.8, ls="--", label="Pareto front")
            ax.plot(fx, fy, "o", ms=13, mfc="none", mec="k", mew=1.2)
        ax.set_xscale("log")
        ax.set_yscale("log")
        figures.plain_log_ticks(ax.xaxis)
        figures.plain_log_ticks(ax.yaxis)
        ax.set_xlabel(cost_label)
        # the metric on one line, its unit on the next: the label fits
        ax.set_ylabel("%s\n[%s]" % (label.split(": ", 1)[-1], unit))
        ax.set_title(label.split(": ", 1)[0], fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    fig.suptitle("Dam break: %s against cost (labels: l0 = dx in mm; "
                 "one core each, one run at a time)" % label, fontsize=9)
    # labels placed on the final layout: two methods at the same spacing
    # and cost do not write over each other
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    for ax, ls in labels.items():
        figures.label_points(ax, ls)
    fig.tight_layout(rect=(0, 0, 1, 0.95))
    figures.save(fig, path, dpi=110, tight=True)


def cheapest(rows, key, bound, cost="cpu"):
    """Per method the run with the least cost whose error <= bound."""
    out = {}
    for m in db.METHODS:
        rs = [r for r in rows if r["method"] == m["key"] and usable(r, key)
              and r[key] <= bound]
        if rs:
            out[m["key"]] = min(rs, key=lambda r: r[cost])
    return out


def trend(rows, method, key):
    """'decreases' / 'does not decrease' over the finished spacings."""
    rs = sorted([r for r in rows if r["method"] == method
                 and usable(r, key)], key=lambda r: -r["dx"])
    if len(rs) < 2:
        return "n/a", rs
    v = [r[key] for r in rs]
    if all(b < a for a, b in zip(v, v[1:])):
        word = "decreases at every refinement"
    elif v[-1] < v[0]:
        word = "lower at the finest than at the coarsest, not monotone"
    else:
        word = "does not decrease"
    return word, rs


def write_runs_csv(path, rows):
    """runs.csv: every run's method, spacing, size, status, errors and
    costs."""
    cols = ["method", "dx_mm", "size", "status", "front_mean_abs_pct",
            "front_mean_signed_pct", "front_worst_pct", "rms_err",
            "rms_err_ma1ms", "peak_p_over_rhogH", "front_vs_finest_vof_pct",
            "rms_vs_finest_vof", "cpu_s", "wall_s", "solver_exec_s",
            "solver_clock_s", "mass_ok", "message"]
    keys = ["front_mean_abs", "front_mean", "front_worst", "rms", "rms_ma",
            "peak", "front_vof", "rms_vof", "cpu", "wall", "exec", "clock"]
    table = []
    for r in rows:
        vals = [r["method"], "%g" % round(1e3*r["dx"], 4),
                str(r.get("size", "")), r["status"]]
        vals += ["%.6g" % r[k] if r.get(k) is not None
                 and r.get("measured") else "" for k in keys[:8]]
        vals += ["%.6g" % r[k] if r.get(k) is not None else ""
                 for k in keys[8:]]
        vals += [str(r.get("mass_ok", "")),
                 '"%s"' % r.get("message", "").replace('"', "'")]
        table.append(vals)
    write_csv(path, cols, table)


def intro(rows, ref, info, end_time, finest):
    """The title and what is measured, and how; the runs not made."""
    label = {m["key"]: m["label"] for m in db.METHODS}
    skipped = [r for r in rows if r["status"] == "skipped"]
    L = [
        "# Speed against accuracy: MPS standard, MPS improved, VOF",
        "",
        "Generated by `validation/speedAccuracy/Allrun` (studies/speedAccuracy.py). "
        "Koshizuka & Oka's dam break (column 0.146 x 0.292 m, tank 0.584 m, "
        "to t = %.2f s) with three methods: **MPS standard** "
        "(tutorials/mpsFoam/damBreak as it is), **MPS improved** (laplacian "
        "HL + gradient corrected, validation/schemes' HL+corrected) and "
        "**interFoam (VOF)** (tutorials/interFoam/damBreak), each at the "
        "same spacing l0 = dx; every other setting is the tutorial's "
        "(MPS maxCo 0.2, maxDeltaT 1 ms; VOF maxCo 0.5)." % end_time,
        "",
        "Machine and build: %s." % info,
        "",
        "Cost: **CPU** = CPU time (user + system) of the run's whole "
        "Allrun (blockMesh, setFields, the solver and its output), "
        "measured by the study from the resource usage of the child "
        "processes, one run at a time, each on one core (libmps: one "
        "OpenMP thread; interFoam serial). **CPU is the cost the charts, "
        "the Pareto front and the ratios use**: the machine (2 cores) was "
        "shared with other long jobs while the study ran, at niceness 19, "
        "so the **wall**-clock time (also measured, right-hand charts) "
        "includes waiting for a core and is not comparable between runs. "
        "The table also gives the solver's own ExecutionTime.",
        "",
        "Errors: **front** = mean |relative error| of the surge front Z(T) "
        "against Martin & Moyce at their measured T in 0.4-3.1 (MPS: "
        "rightmost fluid particle with y < 2 l0, plus l0/2, every 0.01 s; "
        "VOF: the last floor probe with alpha > 0.5, probes 5 mm apart, so "
        "the VOF front is only resolved to 5 mm = 0.034 a at any mesh); "
        "**pressure** = RMS error of p/(rho g H) at the far-wall probe "
        "(y = 0.01 m) against Buchner (2002) over onset ... onset + 1.5 in "
        "t sqrt(g/H) with the onsets aligned (schemeCases.case_b: "
        "a different tank, so it ranks shape and level, it does not "
        "validate).",
        "",
        "Against the experiments the errors do not fall with resolution "
        "(below): what is left is the experiments' difference from this "
        "simulation (Martin & Moyce's gate, Buchner's tank), not "
        "discretisation error, and the Pareto front there picks the "
        "coarsest runs. So two more errors use the study's own reference, "
        "the finest interFoam run (%s), as the flume part does: **front vs "
        "finest VOF** = mean |Z/Z_ref - 1| at the reference's samples in "
        "T = 0.4-3.1, **pressure vs finest VOF** = RMS of p/(rho g H) - "
        "the reference's over its onset ... onset + 1.5 (onsets aligned). "
        "These measure convergence to a common answer; they cannot rank "
        "VOF's own finest run (0 by definition, left out of the charts)."
        % ("%s mm" % fmt(1e3*ref["dx"], "%.3g") if ref else "none"),
        "",
    ]
    if not any(abs(r["dx"] - finest) < 1e-9 for r in rows):
        cpu = {m["key"]: max([r["cpu"] for r in rows if r["method"] ==
                              m["key"] and np.isfinite(r.get("cpu", np.nan))]
                             or [np.nan]) for m in db.METHODS}
        L += ["**Not run**: %s mm (n = %d), about 10x the CPU of the finest "
              "run here per method (4x the particles or cells, 2-3x the "
              "steps; the finest here took %s s of CPU), more than the "
              "shared machine gave this study; `python3 -m mpsvalidation speedAccuracy run RUN "
              "--only %s` adds it." % (
                  fmt(1e3*finest, "%.4g"), db.cells_for(finest),
                  ", ".join("%s %s" % (m["label"], fmt(cpu[m["key"]],
                                                         "%.0f"))
                            for m in db.METHODS), fmt(1e3*finest, "%.4g")),
              ""]
    if skipped:
        L += ["**Capped**: %s." % "; ".join(
            "%s at %s mm not run (%s)" % (label[r["method"]],
                                          fmt(1e3*r["dx"], "%.3g"),
                                          r["message"]) for r in skipped),
              ""]
    return L


def runs_table(rows):
    """Every run: size, status, errors, cost."""
    label = {m["key"]: m["label"] for m in db.METHODS}
    L = []
    L += ["## All runs", "",
          "| method | l0 = dx (mm) | particles / cells | status | front "
          "mean abs error | front signed | pressure RMS error | first peak "
          "p/(rho g H) | CPU (s) | solver ExecutionTime (s) | wall (s) | "
          "mass |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        if r["status"] == "skipped":
            L.append("| %s | %s | | skipped | | | | | | | | |"
                     % (label[r["method"]], fmt(1e3*r["dx"], "%.3g")))
            continue
        meas = r.get("measured")
        L.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s "
                 "| %s |"
                 % (label[r["method"]], fmt(1e3*r["dx"], "%.3g"),
                    r.get("size", ""), r["status"] if r["ok"] else
                    "**%s**: %s" % (r["status"], r.get("message", "")),
                    fmt(r["front_mean_abs"], "%.1f %%") if meas else "",
                    fmt(r["front_mean"], "%+.1f %%") if meas else "",
                    fmt(r["rms"], "%.3f") if meas else "",
                    fmt(r["peak"], "%.2f") if meas else "",
                    fmt(r["cpu"], "%.1f"), fmt(r["exec"] or np.nan, "%.1f"),
                    fmt(r["wall"], "%.1f"),
                    "ok" if r.get("mass_ok") else "**lost**"))
    L.append("")
    return L


def metric_sections(rows):
    """One section per metric: chart, Pareto fronts, convergence, the cheapest
    run under each bound; and (metric, bound, unit, cheapest runs) at the
    stated bounds."""
    label = {m["key"]: m["label"] for m in db.METHODS}
    L = []
    summary = []
    for key, lab, unit, bounds, primary in METRICS:
        L += ["## %s" % lab[0].upper() + lab[1:], "",
              "![%s](pareto_%s.png)" % (key, key), ""]
        for cost, cname in (("cpu", "CPU"), ("wall", "wall-clock")):
            good = [r for r in rows if usable(r, key) and r.get(cost)]
            front = pareto([(r[cost], r[key]) for r in good])
            L.append("Pareto front (%s time): %s." % (cname, ", ".join(
                "%s %s mm (%s s, %s)" % (label[good[i]["method"]],
                                          fmt(1e3*good[i]["dx"], "%.3g"),
                                          fmt(good[i][cost], "%.1f"),
                                          fmt(good[i][key], "%.3g"))
                for i in front) or "none"))
            L.append("")
        L += ["Convergence with resolution:", ""]
        for m in db.METHODS:
            word, rs = trend(rows, m["key"], key)
            L.append("- %s: %s (%s)." % (m["label"], word, ", ".join(
                "%s mm: %s" % (fmt(1e3*r["dx"], "%.3g"), fmt(r[key], "%.3g"))
                for r in rs)))
        L += ["", "Cheapest run per method (by CPU time) with the error at "
              "or under the bound (ratio = this method's CPU time over "
              "interFoam's under the same bound):", "",
              "| bound | " + " | ".join(m["label"] for m in db.METHODS) + " |",
              "|---|" + "---|"*len(db.METHODS)]
        for b in bounds:
            best = cheapest(rows, key, b)
            ref = best.get("vof")
            cells = []
            for m in db.METHODS:
                r = best.get(m["key"])
                if r is None:
                    cells.append("none reaches it")
                    continue
                ratio = ("; %.2fx VOF" % (r["cpu"]/ref["cpu"])
                         if ref and m["key"] != "vof" else "")
                cells.append("%s mm: %s, %s s CPU (%s s wall)%s"
                             % (fmt(1e3*r["dx"], "%.3g"), fmt(r[key], "%.3g"),
                                fmt(r["cpu"], "%.1f"),
                                fmt(r["wall"], "%.0f"), ratio))
            L.append("| %s %s%s | %s |" % (
                "**<= %g**" % b if b == primary else "<= %g" % b, unit,
                " (stated bound)" if b == primary else "",
                " | ".join(cells)))
            if b == primary:
                summary.append((lab, b, unit, best))
        L.append("")
    return L, summary


def summary_lines(summary):
    """The cheapest run per method under each stated bound, and the ratios."""
    label = {m["key"]: m["label"] for m in db.METHODS}
    L = []
    L += ["## Summary: the cheapest run under the stated bound", ""]
    for lab, b, unit, best in summary:
        parts = []
        for m in db.METHODS:
            r = best.get(m["key"])
            parts.append("%s: %s" % (m["label"], "none reaches it" if r is None
                                     else "%s mm, %s s CPU"
                                     % (fmt(1e3*r["dx"], "%.3g"),
                                        fmt(r["cpu"], "%.1f"))))
        ratios = []
        keys = [m["key"] for m in db.METHODS]
        for i, a in enumerate(keys):
            for bkey in keys[i + 1:]:
                if a in best and bkey in best:
                    ratios.append("%s / %s = %.2f"
                                  % (label[a], label[bkey],
                                     best[a]["cpu"]/best[bkey]["cpu"]))
        L.append("- %s <= %g %s: %s. Ratios: %s." % (
            lab, b, unit, "; ".join(parts), "; ".join(ratios) or "n/a"))
    L.append("")
    return L

def conclusion(summary):
    """What the study shows, in numbers, for the top of the report: under
    the stated bounds of the two convergence errors (against the finest
    VOF run), the cheapest run of each method."""
    L = ["**In short.** The cheapest run of each method that comes within the "
         "stated bound of the finest interFoam run:"]
    for lab, b, unit, best in summary:
        if "finest VOF" not in lab:
            continue
        parts = ["%s %s" % (m["label"].split(" (")[0], "none" if m["key"] not in best
                            else "%s mm (%s s CPU)" % (fmt(1e3*best[m["key"]]["dx"], "%.3g"),
                                                       fmt(best[m["key"]]["cpu"], "%.1f")))
                 for m in db.METHODS]
        L.append("%s <= %g %s: %s." % (lab[0].upper() + lab[1:], b, unit, ", ".join(parts)))
    L.append("Against the experiments the errors do not fall with resolution (below).")
    return [" ".join(L), ""]


def files_lines():
    """The closing file list."""
    L = []
    L += ["## Files", "",
          "runs.csv: every run (method, spacing, size, status, errors, "
          "wall/CPU/clock time, conservation). pareto_*.png: the charts. "
          "The runs are in validation/speedAccuracy/run/ (scratch, ignored "
          "by git).", ""]
    return L
