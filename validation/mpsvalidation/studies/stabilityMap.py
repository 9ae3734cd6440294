"""Where each method fails: a stability map (issue 7).

    python3 -m mpsvalidation stabilityMap run RUN [--coarse]
    python3 -m mpsvalidation stabilityMap report RUN [RUN ...] --out DIR

run: one run at a time, under whatever niceness the caller has:

1. the dam break (damBreakRuns) for each method (MPS
   standard, MPS improved, VOF) on a grid of maxCo (COURANT) and spacing
   (LEVELS; --coarse: the first); maxDeltaT = maxCo dx / U_REF so that the
   time step is set by the Courant number also while the water is still
   slow (U_REF = sqrt(2 g H), the dam-break front speed scale), and VOF's
   maxAlphaCo = maxCo;
2. (not --coarse) long runs at rest: tutorials/mpsFoam/hydrostaticTank for
   REST_END s with both MPS methods, and an interFoam still tank (the same
   0.2 x 0.3 m tank and 0.2 m of water, 10 mm cells, the damBreak
   tutorial's numerics) with maxDeltaT 2 ms (the MPS tank's) and with the
   damBreak tutorial's maxDeltaT 1 s;
3. (not --coarse) the known method-breaking cases on the seed flume: a
   higher wave from a faster paddle (HIGH_WAVES: H = 0.12 m on d = 0.13 m,
   past the solitary wave's limit, and 0.107 m = 0.82 d, under it), at 10 mm,
   both solvers, to the tutorials' endTime.  The other two, too few particles over the
   step's 3 cm of water (12.5 mm: 2 particles or 2.4 cells) and the jet
   impact on the wall (at 4-10 mm), are the speed-accuracy study's flume
   runs (flumeRuns, FLUME_STUDY), classified here
   rather than run twice.

report: every run classified (classify()): failed (did not finish: the
solver's own message; or mass lost), inaccurate (finished, error above
the stated bound) or stable, and why; map.png (a coloured grid per
method), runs.csv, report.md.
"""

import json
import os
import re
import shutil

from mpsvalidation import damBreakRuns as db
from mpsvalidation import cases, runner
from mpsvalidation.cases import ROOT
from mpsvalidation.mpsSchemes import write_schemes
from mpsvalidation.schemeCases import CASE_A, CASE_VOF
from mpsvalidation.studies import command_line
from mpsvalidation.studies.stabilityMapMeasure import (
    COURANT, FLUME_MPS, FLUME_VOF, REST_END, RUN_LIMIT, U_REF)
from mpsvalidation.studies.stabilityMapReport import report

# 14.6 and 10.4 mm (n = 40, 56): 7.3 mm costs 3x the 10.4 mm row, more
# than the shared machine gave this study (its report says so)
LEVELS = (db.SPACINGS[0], db.SPACINGS[1])

# Higher waves: 0.12 m (H/d = 0.92) is past the solitary wave's limit, which
# wavePaddleTable refuses (a "refused" cell: the input check); 0.107 m
# (0.82 d, just under the limit) is about the fastest paddle it makes:
# at most 0.69 m/s against the default's 0.60 m/s
HIGH_WAVES = (0.12, 0.107)


def grid_folder(method, dx, co):
    return "grid_%s_%s_co%g" % (method["key"], db.mm(dx), co)


def write_info(case, info):
    with open(os.path.join(case, "study.json"), "w") as f:
        json.dump(info, f, indent=1)
    return info


# ------------------------------------------------------------------ setup ---

def setup_cell(run, method, dx, co):
    """One dam-break cell of the grid: maxCo = co, maxDeltaT = co dx / U_REF
    (VOF: maxAlphaCo = co too)."""
    controls = {"maxCo": co, "maxDeltaT": "%.4g" % (co*dx/U_REF)}
    if method["solver"] == "interFoam":
        controls["maxAlphaCo"] = co
    info = db.setup(run, grid_folder(method, dx, co), method, dx,
                    controls=controls)
    info.update(kind="grid", co=co)
    return write_info(info["dir"], info)


def setup_grid(run, levels, methods=None):
    return [setup_cell(run, method, dx, co) for dx in levels
            for method in db.METHODS for co in COURANT
            if not methods or method["key"] in methods]


def setup_rest(run):
    made = []
    for method in db.METHODS[:2]:
        folder = "rest_%s" % method["key"]
        d = cases.copy_case(run, folder, CASE_A)
        if method["combo"]:
            write_schemes(os.path.join(d, "constant", "mpsProperties"),
                                method["combo"])
        cd = os.path.join(d, "system", "controlDict")
        cases.foam_set(cd, "endTime", REST_END)
        made.append(write_info(d, dict(
            kind="rest", dir=d, solver="mpsFoam", env={}, method=method["key"],
            dx=0.01, folder=folder, settings={"endTime": REST_END})))
    for suffix, max_dt in (("", "0.002"), ("_maxDeltaT1", "1")):
        folder = "rest_vof" + suffix
        d = still_tank(run, folder)
        cd = os.path.join(d, "system", "controlDict")
        cases.foam_set(cd, "endTime", REST_END)
        cases.foam_set(cd, "maxDeltaT", max_dt)
        cases.foam_set(cd, "writeInterval", 1)
        made.append(write_info(d, dict(
            kind="rest", dir=d, solver="interFoam", env={}, method="vof",
            dx=0.01, folder=folder, settings={"endTime": REST_END,
                                              "maxDeltaT": max_dt})))
    return made


def still_tank(run, folder):
    """interFoam at rest: the damBreak twin's numerics in the hydrostatic
    tank's mesh and water (its blockMeshDict and setFieldsDict), with
    fieldMinMax of |U| and a floor pressure probe instead of the dam
    break's probes."""
    d = cases.copy_case(run, folder, CASE_VOF)
    tank = os.path.join(ROOT, "tutorials", *CASE_A, "system")
    for name in ("blockMeshDict", "setFieldsDict"):
        shutil.copy(os.path.join(tank, name), os.path.join(d, "system", name))
    cd = os.path.join(d, "system", "controlDict")
    with open(cd) as f:
        text = f.read()
    functions = """functions
{
    // validation/stabilityMap: spurious currents and the floor pressure
    speed
    {
        type            fieldMinMax;
        libs            (fieldFunctionObjects);
        mode            magnitude;
        fields          (U);
        writeControl    timeStep;
        writeInterval   1;
    }
    bottomPressure
    {
        type            probes;
        libs            (sampling);
        writeControl    timeStep;
        writeInterval   1;
        fields          (p);
        probeLocations  ((0.1 0.005 0.005));
    }
}
"""
    text = re.sub(r"(?ms)^functions\s*\{.*?^\}\s*$", functions, text)
    with open(cd, "w") as f:
        f.write(text)
    return d


def setup_flume(run):
    made = []
    for height in HIGH_WAVES:
        for solver in ("mpsFoam", "interFoam"):
            folder = "flume_%s_H%g" % (solver, height)
            vof = cases.copy_case(run, folder, FLUME_VOF)
            d = (cases.copy_case(run, folder, FLUME_MPS)
                 if solver == "mpsFoam" else vof)
            # The MPS twin holds its own copy of flumeParameters
            for case in {vof, d}:
                cases.set_top_entry(os.path.join(case, "system", "flumeParameters"),
                                    "waveHeight", "%g" % height, add=False)
            made.append(write_info(d, dict(
                kind="flume", case="H = %g m on d = 0.13 m (H/d = %.2f, "
                "faster paddle), 10 mm" % (height, height/0.13), dir=d,
                solver=solver, env={}, args=["-coarse"], method=solver,
                dx=0.01, folder=folder, settings={"waveHeight": height})))
    return made


PARTS = ("grid", "rest", "flume")


def run(run_dir, coarse=False, parts=PARTS, levels=None, methods=None):
    """parts: which of PARTS to run; levels: the grid's spacings (default
    LEVELS; --coarse: its first); methods: the grid's method keys (default
    all)."""
    if os.path.isdir(run_dir):
        shutil.rmtree(run_dir)
    os.makedirs(run_dir)
    with open(os.path.join(run_dir, "study.txt"), "w") as f:
        f.write("%s\n%s\n" % (runner.machine_note(),
                              runner.solver_note(ROOT)))
    if coarse:
        parts, levels = ("grid",), LEVELS[:1]
    made = []
    if "grid" in parts:
        made += setup_grid(run_dir, levels or LEVELS, methods)
    if "rest" in parts:
        made += setup_rest(run_dir)
    if "flume" in parts:
        made += setup_flume(run_dir)
    with open(os.path.join(run_dir, "cases.txt"), "w") as f:
        f.write("\n".join(c["dir"] for c in made) + "\n")
    for c in made:
        runner.run_case(c["dir"], args=c.get("args", []), env=c["env"],
                             limit=RUN_LIMIT)


def main(argv=None):
    ap, sub = command_line("stabilityMap", __doc__)
    s = sub.add_parser("run")
    s.add_argument("run")
    s.add_argument("--coarse", action="store_true")
    s.add_argument("--parts", nargs="+", choices=PARTS, default=PARTS)
    s.add_argument("--levels", type=float, nargs="+", metavar="MM",
                   help="grid spacings in mm (default: LEVELS)")
    s.add_argument("--methods", nargs="+", choices=[m["key"]
                                                    for m in db.METHODS])
    r = sub.add_parser("report")
    r.add_argument("run", nargs="+", help="run folders, read together")
    r.add_argument("--out", required=True)
    args = ap.parse_args(argv)
    if args.cmd == "run":
        levels = ([dx for dx in db.SPACINGS if any(abs(1e3*dx - v) < 1e-3
                                                   for v in args.levels)]
                  if args.levels else None)
        run(os.path.abspath(args.run), args.coarse, args.parts, levels,
            args.methods)
        return 0
    return report([os.path.abspath(d) for d in args.run],
                  os.path.abspath(args.out))
