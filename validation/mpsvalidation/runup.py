"""Run-up of a solitary wave on a plane beach (tutorials/*/solitaryRunup).

Reads the water's edge from both twins and turns it into the run-up
R(t) = (x_edge - beachToe)/beachSlope - depth, the height above the still
water of the highest point of the beach the water covers:
  MPS  postProcessing/shoreline/0/surfaceHeight  surfaceHeight probes, a
       column every 0.02 m up the beach (system/shorelinePoints); a column
       with no fluid particle within l0 of its x is nan (dry): the edge is
       the furthest-up column with water
  VOF  postProcessing/beachAlpha/<t>/alpha.water_beach.raw  alpha.water on
       the beach patch's faces every 0.01 s: the edge is the furthest-up
       face whose cell holds a film of at least FILM (1 mm) of water,
       alpha x the cell's height (the staircase's cells are square, their
       size the spacing of the faces along x).  The run-up tongue is a film
       of a few mm: at 10 mm cells the edge of cells more than half water
       lay 0.3-0.5 m down the beach from the end of the film (coarse
       breaking run, t = 5.48 s: alpha 0.6 at x = 4.3 m falling to 0.02 at
       5.2 m), so a film thickness, as a run-up wire 1-2 mm above the bed
       reads it, and not a fraction of a cell
In both the edge is that of the water joined to the sea: the furthest-up
wet sample reached from the lowest through dry stretches no longer than
GAP (0.05 m along the beach, 2.5 probe spacings): a lone particle or drop
thrown up the beach is not the shoreline (MPS with the corrected gradient
at 5 mm: one particle hopping to the beach's top gave R = 99.5 mm while
its film's edge was at 38 mm).
Mass: the MPS fluid particles the run lost (log.mpsFoam's "removed so far"
and "outside the mesh") and the VOF water volume
(postProcessing/waterVolume/0/volFieldValue.dat, alpha.water integrated
over the mesh).

    from mpsvalidation import runup
    t, R = runup.mps_runup(CASE, par)     par = runup.read_parameters(CASE)
    t, R = runup.vof_runup(CASE, par)
    runup.maximum(t, R)                   -> (R_max, t at R_max)
    runup.offshore_height(CASE, "mpsFoam" or "interFoam", par)  -> H [m]
    runup.analyse(CASE, "mpsFoam" or "interFoam", par)  -> R_max, law, error, ...
"""

import glob
import os
import re

import numpy as np

from mpsvalidation import flumeCase, foamio, gauges, metrics, reference

BOUND = 0.15       # run-up within 15 % of Synolakis (issue 17's figure)
MASS_BOUND = 1e-3  # with the mass kept to 0.1 %
FILM = 1e-3        # the thinnest film that counts as wet [m]
GAP = 0.05         # the longest dry stretch the water's edge bridges [m]
KEYS = ("depth", "beachSlope", "beachToe", "beachHeight", "waveHeight",
        "gauge3")


def read_parameters(case):
    """The run-up flume's numbers from the case's system/flumeParameters
    (and system/waveHeight, which Allrun -nonbreaking writes)."""
    par = {}
    path = os.path.join(case, "system", "flumeParameters")
    for key in KEYS:
        par[key] = float(foamio.read_entry(path, key))
    override = os.path.join(case, "system", "waveHeight")
    if os.path.isfile(override):
        par["waveHeight"] = float(foamio.read_entry(override, "waveHeight"))
    return par


def height_above_still_water(x, par):
    """The beach's height above the still water at x (the run-up of an edge
    at x)."""
    return (np.asarray(x, dtype=float) - par["beachToe"]) / par["beachSlope"] \
        - par["depth"]


def mps_runup(case, par):
    """(t, R) from the MPS shoreline probes; R nan when every column is dry
    (the edge below the probes' lowest)."""
    pts, t, h = foamio.read_probes(
        os.path.join(case, "postProcessing", "shoreline", "0", "surfaceHeight"))
    x = pts[:, 0]
    order = np.argsort(x)
    x, h = x[order], h[:, order]
    edge = np.array([joined_edge(x[np.isfinite(row)]) for row in h])
    return t, height_above_still_water(edge, par)


def joined_edge(wet_x, gap=GAP):
    """The furthest-up of the wet positions wet_x reached from the lowest
    through dry stretches no longer than gap; nan when none is wet."""
    wet_x = np.sort(np.asarray(wet_x, dtype=float))
    if wet_x.size == 0:
        return np.nan
    breaks = np.nonzero(np.diff(wet_x) > gap)[0]
    return float(wet_x[breaks[0]] if breaks.size else wet_x[-1])


def read_patch_raw(path):
    """(x, value) of a raw surface file: '#' lines, then x y z value."""
    data = np.loadtxt(path, comments="#", ndmin=2)
    return data[:, 0], data[:, 3]


def vof_runup(case, par, film=FILM):
    """(t, R) from the VOF beach patch samples."""
    times, edges = [], []
    for d in glob.glob(os.path.join(case, "postProcessing", "beachAlpha", "*")):
        name = os.path.basename(d)
        path = os.path.join(d, "alpha.water_beach.raw")
        if not os.path.isfile(path):
            continue
        try:
            now = float(name)
        except ValueError:
            continue
        x, alpha = read_patch_raw(path)
        cell = np.median(np.diff(np.unique(np.round(x, 9))))
        times.append(now)
        edges.append(joined_edge(x[alpha * cell >= film]))
    order = np.argsort(times)
    t = np.array(times)[order]
    return t, height_above_still_water(np.array(edges)[order], par)


def maximum(t, R, after=0.0):
    """(largest R, its time) over t >= after; (nan, nan) if none."""
    keep = (np.asarray(t) >= after) & np.isfinite(R)
    if not keep.any():
        return float("nan"), float("nan")
    i = np.argmax(np.where(keep, R, -np.inf))
    return float(R[i]), float(t[i])


def mps_particles_lost(case):
    """(fluid particles at the start, fluid particles lost by the end: removed
    plus outside the mesh at the last write) from log.mpsFoam."""
    lost = 0
    with open(os.path.join(case, "log.mpsFoam"), errors="replace") as f:
        for line in f:
            m = re.search(r"(\d+) fluid particles outside the mesh, (\d+) fluid "
                          r"particles removed so far", line)
            if m:
                lost = int(m.group(1)) + int(m.group(2))
    return flumeCase.mps_particles(case)[0], lost


def vof_water_volume(case):
    """(t, water volume) from the waterVolume function object."""
    path = os.path.join(case, "postProcessing", "waterVolume", "0",
                        "volFieldValue.dat")
    data = np.loadtxt(path, comments="#", ndmin=2)
    return data[:, 0], data[:, 1]


MPS_SMOOTHING = 0.03   # s: the MPS surface's step-to-step jitter


def gauge_heights(case, solver, par):
    """{x: the highest surface eta [m]} at every surface gauge (see
    offshore_height for why the highest).  A dry MPS gauge counts as the
    bed there (as flumeCase.mps_gauges has it)."""
    out = {}
    if solver == "mpsFoam":
        pts, t, h = foamio.read_probes(os.path.join(
            case, "postProcessing", "surfaceGauges", "0", "surfaceHeight"))
        for j in range(len(pts)):
            x = float(pts[j, 0])
            bed = max(0.0, (x - par["beachToe"]) / par["beachSlope"])
            eta = metrics.moving_average(
                t, np.where(np.isfinite(h[:, j]), h[:, j], bed) - par["depth"], MPS_SMOOTHING)
            out[round(x, 6)] = float(np.max(eta))
    else:
        for path in glob.glob(os.path.join(case, "postProcessing", "gauge*", "0", "alpha.water")):
            g = gauges.read_gauge(path, par["depth"])
            out[round(g.x, 6)] = float(np.max(g.eta))
    return out


def offshore_height(case, solver, par, heights=None):
    """The incident wave's height [m] at the toe gauge (gauge3): the highest
    surface it records (heights: gauge_heights of the case, when the caller
    has them).  Not the first crest above 0.3 H (gauges.crest), as in the
    flume: the MPS surface at 10 mm wanders by 5-9 mm before the wave comes
    (slow swings, 0.1-0.3 s), so its first such crest was one of those; the
    beach reflects less than the incident crest, so the highest surface is
    the incident crest for both twins.  The MPS record is the top particle
    of a column, averaged over MPS_SMOOTHING against its step-to-step
    jitter, as flumeCase.mps_gauges does."""
    if heights is None:
        heights = gauge_heights(case, solver, par)
    return heights[min(heights, key=lambda x: abs(x - par["gauge3"]))]


def analyse(case, solver, par):
    """One twin's run-up: dict(solver, t, R (the shoreline's height above
    the still water in time), H (at the toe), gauges (gauge_heights),
    R_max, t_max, law (Synolakis at that H/d: his non-breaking law or
    breaking fit, reference.synolakis_runup), nominal (the same at the
    nominal H/d), error (R_max/law - 1), mass (MPS: -particles lost /
    particles; VOF: the water volume's change by the end), size, cpu)."""
    t, R = (mps_runup if solver == "mpsFoam" else vof_runup)(case, par)
    r_max, t_max = maximum(t, R)
    heights = gauge_heights(case, solver, par)
    H = offshore_height(case, solver, par, heights)
    cot = par["beachSlope"]
    law = reference.synolakis_runup(H / par["depth"], cot) * par["depth"]
    nominal = reference.synolakis_runup(par["waveHeight"] / par["depth"], cot) * par["depth"]
    if solver == "mpsFoam":
        start, lost = mps_particles_lost(case)
        mass = -lost / start if start else float("nan")
        size = "%d fluid particles" % start if start else "n/a"
    else:
        tv, v = vof_water_volume(case)
        mass = v[-1] / v[0] - 1.0
        size = "%s cells" % (foamio.n_cells(case) or "n/a")
    cpu, _ = foamio.log_info(case, solver)
    return dict(solver=solver, t=t, R=R, H=H, gauges=heights, R_max=r_max, t_max=t_max,
                law=law, nominal=nominal, error=r_max / law - 1.0, mass=mass, size=size,
                cpu=cpu)
