"""MPS scheme combinations measured on the mpsFoam cases (issue 5).

    python3 -m mpsvalidation schemes setup RUN [--only NAME,...] [--single]
    python3 -m mpsvalidation schemes report RUN [--out DIR]

setup: under RUN/<combination>/ copies the tutorial cases it needs
(tutorials/mpsFoam/{hydrostaticTank,damBreak} and tutorials/interFoam/damBreak,
keeping the tree so that the dam break's relative #includes resolve), cleans
them, writes the combination's `schemes` sub-dictionary (and laplacianRadius)
into constant/mpsProperties and the run lengths into system/controlDict, and
prints one case folder per line for Allrun to run.  RUN/interFoam/ holds the
interFoam dam break, run once as the reference.  Needs foamDictionary on PATH
(Make/foamEnvironment).

    python3 -m mpsvalidation schemes perturb CASE --amplitude A [--below Y] [--end T]

perturb: CASE, a study's copy of an mpsFoam tutorial with the schemes to
test (it is edited and run), started from its lattice with every fluid
particle moved by a random A l0 (only those below y = Y), run to T; prints
and writes CASE/perturbedStart.md: the RMS and fastest fluid speed and the
largest drift at each write (mpsvalidation.perturbedStart says why).

report: reads the finished runs and writes DIR/report.md (default
results/ next to this script), hydrostatic.csv, damBreak.csv,
wallPressure_aligned.csv, summary.png, wallPressure.png, hydrostatic.png.

Case A, hydrostatic tank (0.2 m of water, l0 = 10 mm, 10 s), over t = 5-10 s:
RMS and peak |p - rho g (h - y)| of the fluid particles of every written
cloud, in % of rho g h; the floor probe's time-averaged mean; the drift of
the fluid particles from t = 0.5 s to t = 10 s (matched by id).

Case B, dam break (Koshizuka & Oka, l0 = 7.3 mm), with the functions of
damBreakTank and metrics: surge front against Martin & Moyce, first
far-wall pressure peak (y = 0.01 m) and the RMS error of p/(rho g H) against
Buchner (2002) over t sqrt(g/H) = onset ... onset + 1.5 after aligning the
impact onsets (first p/(rho g H) > 0.2 in each record).

Case C, the dam break in Zhou's tank (tutorials/mpsFoam/damBreakZhou at
ZHOU_SPACING, the experiment's own geometry: column 1.2 x 0.6 m, tank
3.22 m), with zhouTank: the far-wall pressure at
y = 0.12 m against Buchner's (2002) record over its onset ... onset + 1.5
in t sqrt(g/H), at the same times (no alignment needed: same tank).  Issue
5's dam-break wall-pressure criterion is measured here; case B's pressure,
in a tank of another shape, is kept as a second opinion.

Case D, case C at the tutorial's 10 mm (ZHOU_FINE_SPACING) for FINE_COMBOS
only (standard and the candidates for the tutorials' default;
RUN/<combination>.zhou10mm/),
with interFoam at 10 mm cells: at 20 mm the late, low impact that every
combination shares dominates the error; the default is chosen on D.
"""
import math
import os

from mpsvalidation import perturbedStart
from mpsvalidation.cases import (copy_case, foam_set, project_path, scale_time_step,
                                 set_allrun_cell_size, study_dir)
from mpsvalidation.foamio import cloud_name, read_entry
from mpsvalidation.mpsSchemes import (COMBOS, REPLICATE_FACTOR,
                                      REPLICATE_SUFFIX, REPLICATE_TEXT,
                                      write_schemes)
from mpsvalidation.schemeCases import (
    CASE_A, CASE_B, CASE_C, CASE_C_VOF, CASE_VOF, DAM_END, FINE_COMBOS,
    FINE_SUFFIX, HYDRO_END, HYDRO_WRITE, VOF, ZHOU_FINE_SPACING, ZHOU_SPACING)
from mpsvalidation.studies import command_line
from mpsvalidation.studies.schemesReport import report


def setup(run, only=None, single=False):
    os.makedirs(run, exist_ok=True)
    cases = []
    variants = [("", None)] + ([] if single else
                               [(REPLICATE_SUFFIX, REPLICATE_FACTOR)])
    for suffix, factor in variants:
        for combo in COMBOS:
            if only and combo[0] not in only:
                continue
            folder = combo[0] + suffix
            # The interFoam twins, beside their MPS dam breaks
            copy_case(run, folder, CASE_VOF)
            copy_case(run, folder, CASE_C_VOF)
            for case in (CASE_A, CASE_B, CASE_C):
                d = copy_case(run, folder, case)
                props = os.path.join(d, "constant", "mpsProperties")
                write_schemes(props, combo)
                cd = os.path.join(d, "system", "controlDict")
                if case == CASE_A:
                    foam_set(cd, "endTime", HYDRO_END)
                    foam_set(cd, "writeInterval", HYDRO_WRITE)
                elif case == CASE_B:
                    foam_set(cd, "endTime", DAM_END)
                else:
                    foam_set(props, "particleSpacing", ZHOU_SPACING)
                scale_time_step(cd, factor)
                cases.append(d)
        for name in FINE_COMBOS:
            if only and name not in only:
                continue
            combo = next(c for c in COMBOS if c[0] == name)
            folder = name + FINE_SUFFIX + suffix
            copy_case(run, folder, CASE_C_VOF)
            d = copy_case(run, folder, CASE_C)
            props = os.path.join(d, "constant", "mpsProperties")
            write_schemes(props, combo)
            foam_set(props, "particleSpacing", ZHOU_FINE_SPACING)
            cd = os.path.join(d, "system", "controlDict")
            scale_time_step(cd, factor)
            cases.append(d)
    if not only or VOF in only:
        d = copy_case(run, VOF + FINE_SUFFIX, CASE_C_VOF)
        set_allrun_cell_size(d, ZHOU_FINE_SPACING)
        cases.append(d)
        d = copy_case(run, VOF, CASE_VOF)
        foam_set(os.path.join(d, "system", "controlDict"), "endTime",
                 DAM_END)
        cases.append(d)
        d = copy_case(run, VOF, CASE_C_VOF)
        set_allrun_cell_size(d, ZHOU_SPACING)
        cases.append(d)
    print("\n".join(cases))


def perturb(case, amplitude, below, end):
    spacing = float(read_entry(os.path.join(case, "constant", "mpsProperties"), "particleSpacing"))
    perturbedStart.prepare(case)
    cloud = cloud_name(case)
    moved = 0
    if amplitude > 0:
        moved = perturbedStart.perturb_cloud(os.path.join(case, "0", "lagrangian", cloud),
                                             amplitude, spacing, below=below)
    perturbedStart.run(case, end)
    lines = ["# %s from its lattice, %d fluid particles moved %g l0 (seed %d)"
             % (project_path(case), moved, amplitude, perturbedStart.SEED), "",
             "| t (s) | RMS fluid speed (m/s) | fastest (m/s) | largest drift (l0) |",
             "|---|---|---|---|"]
    lines += ["| %g | %.3g | %.3g | %.2f |" % (t, rms, top, drift / spacing)
              for t, rms, top, drift in perturbedStart.speeds(case, cloud)]
    text = "\n".join(lines) + "\n"
    with open(os.path.join(case, "perturbedStart.md"), "w") as f:
        f.write(text)
    print(text, end="")
    return 0


def main(argv=None):
    ap, sub = command_line("schemes", __doc__)
    s = sub.add_parser("setup", help="copy and configure the cases")
    s.add_argument("run")
    s.add_argument("--single", action="store_true",
                   help="no replicate runs (%s)" % REPLICATE_TEXT)
    s.add_argument("--only", default="",
                   help="comma-separated folders (%s)"
                   % ", ".join([c[0] for c in COMBOS] + [VOF]))
    r = sub.add_parser("report", help="measure the runs, write the report")
    r.add_argument("run")
    r.add_argument("--out", default=os.path.join(study_dir("schemes"), "results"))
    q = sub.add_parser("perturb", help="a tank at rest from a disturbed lattice")
    q.add_argument("case")
    q.add_argument("--amplitude", type=float, required=True, help="each fluid particle moved A l0")
    q.add_argument("--below", type=float, default=math.inf, help="only the particles below this y [m]")
    q.add_argument("--end", type=float, default=20.0, help="end time [s] (20: issue 14's rest figures)")
    args = ap.parse_args(argv)
    if args.cmd == "setup":
        setup(os.path.abspath(args.run),
              [n for n in args.only.split(",") if n] or None, args.single)
        return 0
    if args.cmd == "perturb":
        return perturb(os.path.abspath(args.case), args.amplitude, args.below, args.end)
    return report(os.path.abspath(args.run), os.path.abspath(args.out))
