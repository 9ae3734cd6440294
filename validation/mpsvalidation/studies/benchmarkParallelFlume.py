"""The seed's flume (coarse, 10 mm) decomposed through the 3 cm of water over
the step, against the serial run: issue 15's fault case.

    python3 -m mpsvalidation benchmark parallelFlume [--out DIR] [--cut X]

Six runs of tutorials/mpsFoam/breakingWaveStep -coarse with the pressure
tolerance at 1e-10 and a cloud every 50 steps: serial, four serial replicates
(maxCo and maxDeltaT x 0.90, 0.95, 1.05 and 1.10) and two processes with
`method manual`, the cells with x > X (default 2.85 m, the middle of the step) on the second
(decomposition.write_cut).  Writes DIR/parallelFlume.md (default
validation/benchmark/results/): after 50 steps the largest distance between
a particle and its serial twin (matched by id), the particles at the last
common write, and the figures of the wall record (first pressure above
rho g H, largest wall pressure, peak force) of each run, the parallel run's
difference from the serial one beside the replicates' spread.  About 11
minutes of CPU, 10 of wall time (2026-12-21).  A part of the benchmark study, imported by it only.

Why four replicates: a breaking impact's largest wall pressure moves with
the last bits of a run, and the parallel run is one more such perturbation.
If it is a sample of the same spread, the chance that it lies beyond the
largest of N replicates' differences is 1/(N + 1): 33 % with the two
replicates of 2026-12-21 (x 0.95, x 1.05), 20 % with four.  The four were
fixed before the rerun that compared against them.
"""

import os
import re
import shutil

import numpy as np

from mpsvalidation import foamio
from mpsvalidation.cases import ROOT, study_dir
from mpsvalidation.decomposition import write_cut
from mpsvalidation.runner import sh

RHO, G, H = 1000.0, 9.81, 0.09
# The serial replicates: maxCo and maxDeltaT times these
REPLICATES = {"replicate_x0.90": 0.90, "replicate": 0.95, "replicate_x1.05": 1.05,
              "replicate_x1.10": 1.10}
FIGURES = ("arrival", "peak", "force")
RESULTS = os.path.join(study_dir("benchmark"), "results")


def edit(path, pairs):
    with open(path) as f:
        text = f.read()
    for old, new in pairs:
        text = re.sub(old, new, text, flags=re.M)
    with open(path, "w") as f:
        f.write(text)


def prepare(base, cut):
    shutil.rmtree(base, ignore_errors=True)
    cases = {}
    for kind in ("serial", *REPLICATES, "parallel"):
        shutil.copytree(os.path.join(ROOT, "tutorials"), os.path.join(base, kind, "tutorials"),
                        ignore=shutil.ignore_patterns("log.*", "postProcessing", "[0-9]*[0-9]"))
        case = cases[kind] = os.path.join(base, kind, "tutorials", "mpsFoam", "breakingWaveStep")
        with open(os.path.join(case, "constant", "mpsProperties"), "a") as f:
            f.write("\npressureSolver { tolerance 1e-10; }\n")
        edit(os.path.join(case, "system", "controlDict"),
             [(r"^writeControl .*;", "writeControl    timeStep;"),
              (r"^writeInterval .*;", "writeInterval   50;"),
              (r"^writePrecision .*;", "writePrecision  12;")])
        sh("NOSOLVE=1 ./Allrun -coarse", case)
    for kind, factor in REPLICATES.items():
        path = os.path.join(cases[kind], "system", "controlDict")
        control = open(path).read()
        co = float(re.search(r"^maxCo\s+([^;]+);", control, re.M).group(1))
        dt = float(re.search(r"^maxDeltaT\s+([^;]+);", control, re.M).group(1))
        edit(path, [(r"^maxCo .*;", "maxCo           %g;" % (factor * co)),
                    (r"^maxDeltaT .*;", "maxDeltaT       %g;" % (factor * dt))])
    # The manual decomposition: the cells beyond x = cut on processor 1
    write_cut(cases["parallel"], cut)
    return cases


def wall_figures(case):
    pts, t, p = foamio.read_probes(os.path.join(case, "postProcessing", "wallPressure", "0", "p"))
    dy = np.gradient(pts[:, 1])
    force = (p * dy).sum(axis=1)
    above = np.nonzero((p > RHO * G * H).any(axis=1))[0]
    return dict(arrival=t[above[0]] if above.size else np.nan,
                peak=p.max() / (RHO * G * H), force=force.max())


def add_arguments(ap):
    """The parallelFlume action's options."""
    ap.add_argument("--out", default=RESULTS)
    ap.add_argument("--cut", type=float, default=2.85)


def run_action(args):
    """The parallelFlume action: the runs, compared, the report."""
    base = os.path.join(ROOT, "build", "benchmark", "parallelFlume")
    cases = prepare(base, args.cut)
    for kind in ("serial", *REPLICATES):
        sh("mpsFoam > log.mpsFoam 2>&1", cases[kind])
    sh("decomposePar -force -time 0 -decomposeParDict system/decomposeParDict.cut > log.decomposePar 2>&1 && "
       "mpirun -np 2 mpsFoam -parallel > log.mpsFoam 2>&1 && reconstructPar > log.reconstructPar 2>&1",
       cases["parallel"])

    s, p = cases["serial"], cases["parallel"]
    times = foamio.list_times(s, cloud="mpsCloud")
    common = [t for t in times if t in set(foamio.list_times(p, cloud="mpsCloud"))]
    a, b = foamio.cloud_by_id(s, common[1]), foamio.cloud_by_id(p, common[1])
    gap = foamio.largest_gap(a, b) if set(a) == set(b) else np.nan
    a, b = foamio.cloud_by_id(s, common[-1]), foamio.cloud_by_id(p, common[-1])
    same = set(a) == set(b) and all(a[i][1] == b[i][1] for i in a)
    f = {k: wall_figures(c) for k, c in cases.items()}
    L = ["# The flume decomposed through the water over the step", "",
         "Generated by `python3 -m mpsvalidation benchmark parallelFlume`: "
         "tutorials/mpsFoam/breakingWaveStep "
         "-coarse (l0 = 10 mm), pressure tolerance 1e-10, serial, %d serial replicates (maxCo "
         "and maxDeltaT x %s) and 2 processes with the cells beyond x = %g m (the step is "
         "2.70-3.00 m, 3 cm of water over it) on the second (`method manual`)." % (
             len(REPLICATES), ", ".join("%.2f" % v for v in REPLICATES.values()), args.cut), "",
         "- after 50 steps (t = %s s): every particle within **%.2e m** of its serial twin "
         "(matched by id)" % (common[1], gap),
         "- at the last common write (t = %s s): %s particles, %s" % (
             common[-1], len(a), "the same ids and kinds" if same else "**different particles**"),
         "", "| run | first p > rho g H (s) | largest wall pressure (rho g H) | peak force (N/m) |",
         "|---|---|---|---|"]
    for k in ("serial", *REPLICATES, "parallel"):
        L.append("| %s | %.4f | %.3f | %.1f |" % (k, f[k]["arrival"], f[k]["peak"], f[k]["force"]))
    gap = {k: {m: abs(f[k][m] - f["serial"][m]) for m in FIGURES} for k in (*REPLICATES, "parallel")}
    spread = {m: max(gap[k][m] for k in REPLICATES) for m in FIGURES}
    L += ["", "Differences from the serial run:"]
    for k in (*REPLICATES, "parallel"):
        L.append("- %s: %.4f s, %.3f rho g H, %.1f N/m" % (k, *(gap[k][m] for m in FIGURES)))
    within = [m for m in FIGURES if gap["parallel"][m] <= spread[m]]
    L += ["", "The parallel run within the replicates' spread (the larger of their differences) "
          "for %d of 3 figures%s." % (len(within), "" if len(within) == 3 else
                                      " (outside: %s)" % ", ".join(m for m in FIGURES if m not in within)), ""]
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "parallelFlume.md"), "w") as out:
        out.write("\n".join(L))
    print("\n".join(L))
    return 0
