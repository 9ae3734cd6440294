"""Solitary-wave run-up on Synolakis's 1:19.85 beach, MPS against VOF.

    python3 -m mpsvalidation solitaryRunup report MPS_CASE VOF_CASE --out DIR

reads the two twins of tutorials/*/solitaryRunup after their runs and
writes DIR/report.md (the conclusion, a table per solver: the offshore
wave height at the toe, the maximum run-up and its time, Synolakis's law or
fit at the measured and the nominal H/d, the mass kept, the CPU time),
DIR/runup.csv (R(t) of both) and DIR/runup.png (the shoreline's motion in
time, with the law).  The run-up figure of issue 17: within 15 % of the law
(non-breaking) or the fit (breaking), mass to 0.1 %, in both solvers.
"""

import os

import numpy as np

from mpsvalidation import figures, reference, runner, runup, tables
from mpsvalidation.studies import command_line

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))))
BOUND, MASS_BOUND = runup.BOUND, runup.MASS_BOUND


def figure(rows, par, path):
    plt = figures.pyplot()
    fig, ax = plt.subplots(figsize=(8, 4))
    for r, colour in zip(rows, ("tab:blue", "tab:orange")):
        ax.plot(r["t"], 1e3 * r["R"], color=colour, lw=1,
                label="%s (max %.1f mm at %.2f s)" % (r["solver"], 1e3 * r["R_max"], r["t_max"]))
        ax.axhline(1e3 * r["law"], color=colour, ls="--", lw=0.8,
                   label="Synolakis at its H/d = %.3f: %.1f mm" % (r["H"] / par["depth"], 1e3 * r["law"]))
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("shoreline height above still water R [mm]")
    ax.set_title("Solitary wave H/d = %.3f on a 1:%g beach, d = %.2f m"
                 % (par["waveHeight"] / par["depth"], par["beachSlope"], par["depth"]))
    ax.legend(fontsize=8, loc="upper left")
    ax.grid(alpha=0.3)
    figures.save(fig, path, tight=True)


def report(mps, vof, out):
    os.makedirs(out, exist_ok=True)
    par = runup.read_parameters(vof)
    rows = [runup.analyse(mps, "mpsFoam", par), runup.analyse(vof, "interFoam", par)]
    breaking = par["waveHeight"] / par["depth"] > \
        reference.synolakis_laws()["nonbreaking"]["H_over_d_max"]
    which = "breaking-wave fit" if breaking else "non-breaking law"
    figure(rows, par, os.path.join(out, "runup.png"))
    n = max(len(r["t"]) for r in rows)
    pad = lambda a: np.concatenate([a, np.full(n - len(a), np.nan)])
    tables.write_columns(os.path.join(out, "runup.csv"),
                         ["t_mps", "R_mps", "t_vof", "R_vof"],
                         [pad(rows[0]["t"]), pad(rows[0]["R"]), pad(rows[1]["t"]), pad(rows[1]["R"])])
    met = lambda r: abs(r["error"]) <= BOUND and abs(r["mass"]) <= MASS_BOUND
    lines = ["# Solitary-wave run-up on a 1:%g beach (Synolakis 1987)" % par["beachSlope"], ""]
    lines.append(
        "**Conclusion.** A solitary wave of nominal H/d = %.3f (%s) on still water %.2f m deep: "
        "MPS runs up %.1f mm (%+.0f %% against Synolakis's %s at its own offshore H/d = %.3f), "
        "VOF %.1f mm (%+.0f %% at H/d = %.3f); the figure of issue 17 (within 15 %%, mass to "
        "0.1 %%) is %s for MPS and %s for VOF." % (
            par["waveHeight"] / par["depth"], "breaking" if breaking else "non-breaking",
            par["depth"], 1e3 * rows[0]["R_max"], 100 * rows[0]["error"], which,
            rows[0]["H"] / par["depth"], 1e3 * rows[1]["R_max"], 100 * rows[1]["error"],
            rows[1]["H"] / par["depth"], "met" if met(rows[0]) else "not met",
            "met" if met(rows[1]) else "not met"))
    lines += ["", "Cases: `%s` (MPS), `%s` (VOF). The run-up R is the height above the still "
              "water of the furthest-up point of the beach the water covers (MPS: a column "
              "of `surfaceHeight` probes every 0.02 m up the beach holds a fluid particle; "
              "VOF: the cell on the beach's face holds a film of 1 mm or more), its largest value over "
              "the run; H is the highest surface at the toe gauge (x = %.2f m)."
              % (os.path.relpath(mps, ROOT), os.path.relpath(vof, ROOT), par["gauge3"]), ""]
    header = ["solver", "size", "H at the toe [mm]", "R max [mm]", "at t [s]",
              "Synolakis at that H [mm]", "error", "Synolakis at nominal H [mm]",
              "mass change", "CPU [s]"]
    body = [[r["solver"], r["size"], tables.fmt(1e3 * r["H"], "%.1f"),
             tables.fmt(1e3 * r["R_max"], "%.1f"), tables.fmt(r["t_max"], "%.2f"),
             tables.fmt(1e3 * r["law"], "%.1f"), tables.fmt(100 * r["error"], "%+.1f %%"),
             tables.fmt(1e3 * r["nominal"], "%.1f"), tables.fmt(100 * r["mass"], "%+.3f %%"),
             tables.fmt(r["cpu"], "%.0f")] for r in rows]
    lines += tables.md_table(header, body)
    lines += ["", "CPU: each solver's process, one core each, the two at the same time on a "
              "shared machine (%s when the report was written)." % runner.machine_note()]
    xs = sorted(rows[1]["gauges"])
    lines += ["", "The wave's height on its way (the highest surface at each gauge, mm; "
              "the toe at x = %.2f m, the still-water shoreline at %.3f m):" % (
                  par["gauge3"], par["beachToe"] + par["beachSlope"] * par["depth"]), ""]
    lines += tables.md_table(["solver"] + ["x = %g m" % x for x in xs],
                             [[r["solver"]] + [tables.fmt(1e3 * r["gauges"].get(x, float("nan")), "%.1f")
                                               for x in xs] for r in rows])
    lines += ["", "![run-up](runup.png)", ""]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))
    return 0


def main(argv):
    ap, sub = command_line("solitaryRunup", __doc__)
    p = sub.add_parser("report", help="compare a finished MPS and VOF run")
    p.add_argument("mps")
    p.add_argument("vof")
    p.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    return report(args.mps, args.vof, args.out)
