"""Compare the mpsFoam and interFoam breaking-wave flumes (the seed case).

    python3 -m mpsvalidation breakingWaveStep report MPS_CASE VOF_CASE [--out DIR] [--no-snapshots]

MPS_CASE and VOF_CASE are run folders of tutorials/mpsFoam/breakingWaveStep
and tutorials/interFoam/breakingWaveStep: the 3.00 m flume, still water
d = 0.13 m, a 0.10 m step 0.45 m long against the shore wall, Goring's
solitary wave H = 0.09 m from a piston at x = 0.  The geometry comes from
VOF_CASE/system/flumeParameters (or the MPS case's caseParameters).

Writes DIR/report.md with

1. the wall-pressure history at the 16 wall probes, both solvers, and the
   arrival (impact) time of each solver at the wall;
2. the vertical distribution of the peak wall pressure p_max/(rho g H)
   against y/d (height above the flume floor over the still-water depth;
   wall base = step top at y/d = 0.77, still water at 1), raw and after a
   1 ms moving average, with the Goda-Takahashi design pressure;
3. the impulse at each height and the force per metre of wall F(t);
4. the surface elevation at the six gauges against the solitary wave, crest
   heights, arrival times, celerity, and the issue's pass/fail targets;
5. snapshots of the seed's breaking phases (validation/paraview/sideBySide.py
   under xvfb-run pvpython) at times picked from the gauges and the arrival;
6. a summary table;

and the numbers behind every figure as CSV files.  Prints the summary.
"""

import os
import sys

from types import SimpleNamespace

import numpy as np

from mpsvalidation import foamio, gauges, snapshots
from mpsvalidation.flumeCase import (CELERITY_TOL, CREST_TOL, IMPACT_WINDOW, analyse_case,
                                     crest_time_at, flat_gauges, goda,
                                     goda_at, mps_particles, read_parameters,
                                     vof_cell_size, vof_force_fo,
                                     vof_water_loss)
from mpsvalidation.foamio import log_info, n_cells
from mpsvalidation.gauges import ARRIVAL_FRACTION
from mpsvalidation.studies import command_line
from mpsvalidation.studies.breakingWaveStepFigures import (
    impact_window, plot_crests, plot_distribution, plot_history,
    plot_impulse_force, plot_surface)
from mpsvalidation.studies.breakingWaveStepReport import (
    PHASES, report_head, report_surface, report_wall)
from mpsvalidation.tables import fmt, write_csv


# -------------------------------------------------------------- snapshots ---


def phase_times(rows, t_arrival, par, c_theory):
    edge = par["stepEdge"]
    t_lean = crest_time_at(rows, edge - 0.5, c_theory)
    t_edge = crest_time_at(rows, edge, c_theory)
    t_wall = t_arrival if np.isfinite(t_arrival) else \
        crest_time_at(rows, par["length"], c_theory)
    return [t_lean, t_edge, 0.5 * (t_edge + t_wall), t_wall, t_wall + 0.1]


# ---------------------------------------------------------------- output ---

# ------------------------------------------------------------------- main ---


def analyse(mps_case, vof_case):
    """Everything the report shows, measured on the two cases (a namespace)."""
    par = read_parameters(mps_case, vof_case)
    H, d, g, rho = par["waveHeight"], par["depth"], par["g"], par["rho"]
    scale = rho * g * H
    threshold = ARRIVAL_FRACTION * scale
    c, lam = gauges.solitary_theory(H, d, g)

    # ---- surface gauges and wall pressure
    gm, rows_m, mps = analyse_case(mps_case, "mpsFoam", par)
    gv, rows_v, vof = analyse_case(vof_case, "interFoam", par)

    def flat(rows):
        return flat_gauges(rows, par)

    def celerity_14(rows):
        if len(rows) < 4 or rows[3][4] <= rows[0][4]:
            return float("nan")
        return (rows[3][1] - rows[0][1]) / (rows[3][4] - rows[0][4])

    cel = {"mps": celerity_14(rows_m), "vof": celerity_14(rows_v)}
    t_align = np.nanmean([rows[0][4] for rows in (rows_m, rows_v) if rows])

    y = vof["y"]
    if not np.allclose(mps["y"], y):
        print("warning: MPS and VOF wall probes differ in height", file=sys.stderr)
    fo = vof_force_fo(vof_case, par["thickness"])
    gd = goda(par)
    goda_check = [(bm, goda(par, bm)) for bm in (0.0, 0.1, 0.2, 0.4, 0.8)]
    p_goda = goda_at(gd, y)

    # ---- run info
    fluid, wallp, dummy, l0 = mps_particles(mps_case)
    cells = n_cells(vof_case)
    exe_m = log_info(mps_case, "mpsFoam")
    exe_v = log_info(vof_case, "interFoam")
    t_end_m = mps["t"][-1] if mps["t"].size else float("nan")
    t_end_v = vof["t"][-1] if vof["t"].size else float("nan")
    dx_v = vof_cell_size(vof_case, par)
    water_loss = vof_water_loss(vof_case, par)


    fo_peak = float("nan")
    if fo is not None and np.isfinite(vof["arrival"]):
        sel = (fo[0] >= vof["arrival"]) & (fo[0] <= vof["arrival"] + IMPACT_WINDOW)
        if sel.any():
            fo_peak = float(np.max(fo[1][sel]))
    return SimpleNamespace(**locals())


def write_figures(a):
    """The report's charts."""
    c, fo, gd, gm = a.c, a.fo, a.gd, a.gm
    gv, lam, mps, out = a.gv, a.lam, a.mps, a.out
    par, rows_m, rows_v, scale = a.par, a.rows_m, a.rows_v, a.scale
    t_align, threshold, vof, y = a.t_align, a.threshold, a.vof, a.y
    plot_history(out("wallPressure.png"), y, par, mps, vof, scale, threshold)
    plot_history(out("wallPressureImpact.png"), y, par, mps, vof, scale, threshold,
                 impact_window(mps, vof))
    plot_distribution(out("peakDistribution.png"), y, par, mps, vof, gd, scale)
    plot_impulse_force(out("impulseForce.png"), y, par, mps, vof, fo)
    plot_surface(out("surface.png"), par, gm, gv, t_align, c)
    plot_crests(out("crests.png"), par, rows_m, rows_v, c, lam)


def take_snapshots(a):
    """The phase times and, unless --no-snapshots, the ParaView snapshots:
    each at a written time of its own (snapshots.distinct_written), with
    the wall enlarged below."""
    args, c, flat, mps, par, vof = a.args, a.c, a.flat, a.mps, a.par, a.vof
    pt_m = phase_times(flat(a.rows_m), mps["arrival"], par, c)
    pt_v = phase_times(flat(a.rows_v), vof["arrival"], par, c)
    snaps, snap_err = (None, "skipped (--no-snapshots)")
    if not args.no_snapshots:
        cloud = foamio.cloud_name(args.mps_case)
        show_m = snapshots.distinct_written(
            pt_m, [float(t) for t in foamio.list_times(args.mps_case, cloud)])
        show_v = snapshots.distinct_written(
            pt_v, [float(t) for t in foamio.list_times(args.vof_case)])
        titles = ["Phase %d: %s (seed %s; %s); phase t: MPS %.3f s, VOF %.3f s"
                  % ((i + 1,) + p + (pt_m[i], pt_v[i])) for i, p in enumerate(PHASES)]
        wall = par["length"]
        zoom = (wall - 0.30, wall + 0.02, par["stepHeight"] - 0.03,
                par["depth"] + 3.0 * par["waveHeight"])
        snaps, snap_err = snapshots.phases(args.mps_case, args.vof_case, show_m, show_v,
                                           args.out, titles, zoom)
    return pt_m, pt_v, snaps, snap_err


def write_csvs(a):
    """The numbers behind the charts as CSV files; the snapshot rows."""
    d, fo, gd, mps = a.d, a.fo, a.gd, a.mps
    out, p_goda, pt_m, pt_v = a.out, a.p_goda, a.pt_m, a.pt_v
    rows_m, rows_v, scale, snaps = a.rows_m, a.rows_v, a.scale, a.snaps
    vof, y = a.vof, a.y
    write_csv(out("wall_peaks.csv"),
              ["y_m", "y_over_d", "mps_peak_Pa", "mps_t_peak_s", "mps_peak_1ms_Pa",
               "mps_impulse_Pa_s", "vof_peak_Pa", "vof_t_peak_s", "vof_peak_1ms_Pa",
               "vof_impulse_Pa_s", "mps_over_vof", "goda_Pa"],
              [(y[j], y[j] / d, mps["peak"][j], mps["t_peak"][j], mps["peak_ma"][j],
                mps["impulse"][j], vof["peak"][j], vof["t_peak"][j], vof["peak_ma"][j],
                vof["impulse"][j], mps["peak"][j] / vof["peak"][j]
                if vof["peak"][j] > 0 else float("nan"), p_goda[j])
               for j in range(len(y))])
    write_csv(out("force_mps.csv"), ["t_s", "F_probes_N_per_m"],
              zip(mps["t"], mps["F"]))
    fo_on_v = np.interp(vof["t"], fo[0], fo[1]) if fo is not None else \
        np.full(vof["t"].size, np.nan)
    write_csv(out("force_vof.csv"), ["t_s", "F_probes_N_per_m", "F_forcesFO_N_per_m"],
              zip(vof["t"], vof["F"], fo_on_v))
    grows = []
    for solver, rows in (("mps", rows_m), ("vof", rows_v)):
        for name, x, h, ratio, t, tth, cc in (r[:7] for r in rows):
            grows.append((solver, name, x, h, ratio, t, tth,
                          cc if cc is not None else float("nan")))
    write_csv(out("gauges.csv"), ["solver", "gauge", "x_m", "crest_m", "crest_over_H",
                                  "t_crest_s", "t_goring_s", "celerity_from_previous_m_s"],
              grows)
    write_csv(out("goda.csv"), ["y_m", "y_over_d", "p_Pa", "p_over_rhogH"],
              [(yy, yy / d, pp, pp / scale) for yy, pp in gd["profile"]])
    srows = []
    for i, (name, seed, rule) in enumerate(PHASES):
        wm, wv, png = snaps[i] if snaps else (float("nan"), float("nan"), "")
        srows.append(("%d" % (i + 1), name, seed, rule, pt_m[i], wm, pt_v[i], wv, png))
    write_csv(out("snapshots.csv"), ["phase", "name", "seed", "criterion", "mps_phase_t_s",
                                     "mps_written_t_s", "vof_phase_t_s", "vof_written_t_s",
                                     "png"], srows)

    return srows


def wave_checks(a):
    """The issue's pass/fail lines on the generated wave."""
    H, c, cel, lam = a.H, a.c, a.cel, a.lam
    rows_m, rows_v = a.rows_m, a.rows_v
    checks = []
    for solver, rows in (("mpsFoam", rows_m), ("interFoam", rows_v)):
        # The target is the generated wave at the gauge 0.5 m from the
        # paddle: its crest left Goring's virtual origin x = -lambda when the
        # paddle started, so its celerity is (x + lambda) / t (the CI test's
        # definition). Gauge 1 -> 4 includes the decay along the flume and is
        # reported beside it.
        cc = cel["mps" if solver == "mpsFoam" else "vof"]
        near = min(rows, key=lambda r: abs(r[1] - 0.5)) if rows else None
        generated = (near[1] + lam) / near[4] if near is not None and near[4] > 0 else float("nan")
        ok = np.isfinite(generated) and abs(generated / c - 1) <= CELERITY_TOL
        checks.append("- %s %s: generated celerity at x = %s m = %s m/s, %s of sqrt(g (d + H)) = "
                      "%.3f m/s (target within %d %%); along the flume, gauge 1 -> 4: %s m/s (%s)"
                      % ("PASS" if ok else "FAIL", solver, ("%.2f" % near[1]) if near else "n/a",
                         fmt(generated, "%.3f"), fmt(100 * (generated / c - 1), "%+.1f %%"), c,
                         100 * CELERITY_TOL, fmt(cc, "%.3f"), fmt(100 * (cc / c - 1), "%+.1f %%")))
        # The target is the generated wave, at the gauge 0.5 m from the
        # paddle; the decay along the flume to the step is reported beside it.
        sel = [r for r in rows if r[1] <= rows[min(3, len(rows) - 1)][1]]
        first = min(rows, key=lambda r: abs(r[1] - 0.5)) if rows else None
        ok = first is not None and abs(first[3] - 1) <= CREST_TOL
        checks.append("- %s %s: crest height at x = %s m = %s m, %s of H (target within %d %% "
                      "of H = %.3f m); along the flume, gauges 1-4: %s m (%s)"
                      % ("PASS" if ok else "FAIL", solver,
                         ("%.2f" % first[1]) if first else "n/a",
                         ("%.4f" % first[2]) if first else "n/a",
                         ("%+.1f %%" % (100 * (first[3] - 1))) if first else "n/a",
                         100 * CREST_TOL, H,
                         ", ".join("%.4f" % r[2] for r in sel),
                         ", ".join("%+.0f %%" % (100 * (r[3] - 1)) for r in sel)))

    return checks


def print_summary(a):
    """The summary printed on stdout."""
    cells, checks, exe_m, exe_v = a.cells, a.checks, a.exe_m, a.exe_v
    fluid, mps, out, p_goda = a.fluid, a.mps, a.out, a.p_goda
    snap_err, snaps, srows, vof = a.snap_err, a.snaps, a.srows, a.vof
    y = a.y
    print("arrival at the wall: MPS %s s, VOF %s s" % (fmt(mps["arrival"], "%.3f"),
                                                      fmt(vof["arrival"], "%.3f")))
    print("%8s %9s %9s %7s %9s" % ("y [m]", "MPS [Pa]", "VOF [Pa]", "MPS/VOF", "Goda [Pa]"))
    for j in range(len(y)):
        print("%8.4f %9s %9s %7s %9s" % (y[j], fmt(mps["peak"][j], "%.0f"),
                                         fmt(vof["peak"][j], "%.0f"),
                                         fmt(mps["peak"][j] / vof["peak"][j]
                                             if vof["peak"][j] > 0 else None, "%.2f"),
                                         fmt(p_goda[j], "%.0f")))
    print("peak force (probes): MPS %s N/m, VOF %s N/m" % (fmt(mps["F_peak"], "%.1f"),
                                                          fmt(vof["F_peak"], "%.1f")))
    for line in checks:
        print(line[2:])
    for r in srows:
        print("phase %s %-42s MPS %s (shown %s)  VOF %s (shown %s)"
              % (r[0], r[1], fmt(r[4], "%.3f"), fmt(r[5], "%.2f"), fmt(r[6], "%.3f"),
                 fmt(r[7], "%.2f")))
    if not snaps:
        print("snapshots: %s" % snap_err)
    print("runs: MPS %s fluid particles, %s s; VOF %s cells, %s s"
          % (fluid, fmt(exe_m[0], "%.1f"), cells, fmt(exe_v[0], "%.1f")))
    print("wrote", out("report.md"), file=sys.stderr)

def report(args):
    os.makedirs(args.out, exist_ok=True)
    a = analyse(args.mps_case, args.vof_case)
    a.args, a.out = args, (lambda name: os.path.join(args.out, name))
    write_figures(a)
    a.pt_m, a.pt_v, a.snaps, a.snap_err = take_snapshots(a)
    a.srows = write_csvs(a)
    a.checks = wave_checks(a)
    L = report_head(a) + report_wall(a) + report_surface(a)
    with open(a.out("report.md"), "w") as f:
        f.write("\n".join(L))
    print_summary(a)
    return 0


def main(argv=None):
    ap, sub = command_line("breakingWaveStep", __doc__)
    r = sub.add_parser("report", help="compare an MPS and a VOF flume run")
    r.add_argument("mps_case")
    r.add_argument("vof_case")
    r.add_argument("--out", default="breakingWaveStepReport",
                   help="output folder (created)")
    r.add_argument("--no-snapshots", action="store_true",
                   help="skip the ParaView snapshots")
    return report(ap.parse_args(argv))
