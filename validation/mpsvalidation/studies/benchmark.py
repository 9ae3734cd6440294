"""Speed benchmark: mpsFoam's method alone, threaded, in parallel, against interFoam.

    python3 -m mpsvalidation benchmark speed --driver EXE [--quick]
        [--preconditioners A,B] [--skip diagonal:320000,...] [--levers]
    python3 -m mpsvalidation benchmark parallel [--out DIR] [--end T] [--spacing L0] [--cut X]
    python3 -m mpsvalidation benchmark parallelFlume [--out DIR] [--cut X]
    python3 -m mpsvalidation benchmark startup [--out DIR] [--steps N]

speed (validation/benchmark/Allrun builds the driver, damBreakBenchmark, and
runs this): Koshizuka & Oka's dam break with mpsFoam's method at 5k, 20k,
80k and 320k fluid particles, one thread, for each pressure preconditioner
(BoomerAMG, incompleteCholesky, diagonal), then 2 threads at 20k, and
interFoam on the same dam break at a matched cell size; prints a table with
the machine's load and writes validation/benchmark/results/benchmark.raw.md
(results/benchmark.md is the analysed report).  --quick: 5k and 20k only;
--skip leaves out single runs; --levers: only issue 18's speed levers one by
one at 20k and 80k (results/levers.md).

parallel: mpsFoam on 1 and 2 processes, the dam break at 80k cut through
the water column (studies/benchmarkParallel, results/parallel.md).
parallelFlume: the coarse flume cut through the water over the step against
the serial run and a replicate (studies/benchmarkParallelFlume,
results/parallelFlume.md).
startup: mpsFoam's start-up and first write against its step at 5k-320k
(studies/benchmarkStartup, results/startup.md).

Timings on a shared machine are noisy: this is a measurement, never a test;
every figure is printed with the machine's load.  Issues 6 (speed), 15 (parallel)
and 18 (the levers).
"""

import math
import os
import re
import shutil
import subprocess
import tempfile

from mpsvalidation.cases import ROOT, study_dir
from mpsvalidation.runner import load
from mpsvalidation.studies import (benchmarkParallel, benchmarkParallelFlume, benchmarkStartup,
                                   command_line)

RESULTS = os.path.join(study_dir("benchmark"), "results")
SIZES = [(5000, 60), (20000, 40), (80000, 20), (320000, 10)]
# mpsSettings' names; the first is the default (chosen by this benchmark)
PRECONDITIONERS = ["BoomerAMG", "incompleteCholesky", "diagonal"]


def mps_run(driver, fluid, steps, threads, preconditioner, **levers):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), **levers)
    before = load()
    out = subprocess.run([driver, str(fluid), str(steps), preconditioner], env=env, check=True,
                         stdout=subprocess.PIPE, text=True).stdout
    r = {k: float(v) for k, v in re.findall(r"(\w+)=([-+0-9.eE]+)", out)}
    r["load"] = max(before, load())
    return r


def fit_exponent(points):
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)


def interfoam_run(spacing, steps=20):
    """interFoam on the dam break with cells of the MPS spacing, a fixed step
    at Courant 0.5 for the 2.4 m/s of the surge (sqrt(2 g 2a))."""
    work = tempfile.mkdtemp(prefix="benchVOF")
    shutil.copytree(os.path.join(ROOT, "tutorials"), os.path.join(work, "tutorials"))
    case = os.path.join(work, "tutorials", "interFoam", "damBreak")
    cells = int(round(0.584 / spacing / 4)) * 4
    dt = 0.5 * (0.584 / cells) / 2.4
    for entry, value in (("adjustTimeStep", "no"), ("deltaT", "%.6g" % dt),
                         ("endTime", "%.6g" % (steps * dt)), ("writeInterval", "1")):
        subprocess.run(["foamDictionary", "-entry", entry, "-set", value, "system/controlDict"],
                       cwd=case, check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["./Allrun"], cwd=case, env=dict(os.environ, CELLS=str(cells)), check=True,
                   stdout=subprocess.DEVNULL)
    log = os.path.join(case, "log.interFoam")
    times = [float(t) for t in re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", open(log).read())]
    # the first step includes start-up; time the rest
    per_step = (times[-1] - times[0]) / (len(times) - 1)
    shutil.rmtree(work, ignore_errors=True)
    return {"cells": cells * cells, "stepSeconds": per_step, "dt": dt,
            "cellStepsPerSecond": cells * cells / per_step, "secondsPerSimulatedSecond": per_step / dt}


def row(r, preconditioner):
    return ("| %s | %d | %.0f | %.0f | %.0f | %.1f | %.0f %% | %.0f %% | %.0f %% | %.0f %% (%.0f %%) | %.0f %% | %.0f | %.1f |"
            % (preconditioner, r["fluid"], r["particleStepsPerSecond"], r["fluid"] / r["cpuStepSeconds"],
               r["secondsPerSimulatedSecond"], r["iterations"], 100 * r["neighbours"], 100 * r["operators"],
               100 * r["assembly"], 100 * r["solve"], 100 * r["setup"], 100 * r["other"],
               r["bytesPerParticle"], r["load"]))


# Issue 18's levers, switched on one after the other (the driver reads them
# from the environment): each row adds one to the row above
LEVERS = [("none (no sort, a new hierarchy every step)", dict(MPS_SORT_INTERVAL="0", MPS_REUSE="no")),
          ("+ particles sorted into cell order every 20 steps", dict(MPS_SORT_INTERVAL="20", MPS_REUSE="no")),
          ("+ BoomerAMG hierarchy kept between steps", dict(MPS_SORT_INTERVAL="20", MPS_REUSE="yes"))]


def levers(driver, sizes):
    """One line per lever and size: CPU per step and its gain over the row
    above, written to results/levers.md"""
    lines = ["| levers | fluid particles | steps | CPU ms/step | gain | particle-steps per CPU s | "
             "iterations/step | solve (of it set-up) | hierarchy kept | load |", "|" + "---|" * 10]
    for fluid, steps in sizes:
        previous = None
        for name, env in LEVERS:
            r = mps_run(driver, fluid, steps, 1, PRECONDITIONERS[0], **env)
            cpu = 1e3 * r["cpuStepSeconds"]
            lines.append("| %s | %d | %d | %.1f | %s | %.0f | %.2f | %.0f %% (%.0f %%) | %d of %d | %.1f |"
                         % (name, r["fluid"], steps, cpu,
                            "-" if previous is None else "%+.0f %%" % (100 * (cpu / previous - 1)),
                            r["fluid"] / r["cpuStepSeconds"], r["iterations"], 100 * r["solve"], 100 * r["setup"],
                            r["reused"], steps, r["load"]))
            previous = cpu
            print(lines[-1], flush=True)
    os.makedirs(RESULTS, exist_ok=True)
    with open(os.path.join(RESULTS, "levers.md"), "w") as f:
        f.write("# Issue 18's levers, one by one (validation/benchmark/Allrun --levers)\n\n"
                "Koshizuka & Oka's dam break from t = 0, one thread, BoomerAMG-PCG to a relative residual "
                "of 1e-8, the default schemes; each row adds one lever to the row above, its gain the "
                "change in CPU time per step (this process's CPU: the 2-core machine is shared, its "
                "1-minute load beside each row).\n\n" + "\n".join(lines) + "\n")




def speed(args):
    """The speed action: the sizes and preconditioners, 2 threads, interFoam;
    results/benchmark.raw.md (--levers: only the levers, results/levers.md)."""
    if args.levers:
        levers(args.driver, [(20000, 200), (80000, 60)])
        return 0
    skip = {tuple(item.split(":")) for item in args.skip.split(",") if item}
    sizes = SIZES[:2] if args.quick else SIZES
    preconditioners = args.preconditioners.split(",")
    header = ("| preconditioner | fluid particles | particle-steps/s | per CPU s | s per simulated s | "
              "iterations/step | neighbours | operators | assembly | solve (of it set-up) | other | "
              "bytes/particle | load |")
    lines = [header, "|" + "---|" * 13]
    print(header, flush=True)
    results = {}
    for preconditioner in preconditioners:
        results[preconditioner] = []
        for fluid, steps in sizes:
            if (preconditioner, str(fluid)) in skip:
                lines.append("| %s | %d | not run (--skip) |" % (preconditioner, fluid) + " |" * 10)
                print(lines[-1], flush=True)
                continue
            r = mps_run(args.driver, fluid, steps, 1, preconditioner)
            results[preconditioner].append(r)
            lines.append(row(r, preconditioner))
            print(lines[-1], flush=True)
    summary = []
    for preconditioner in preconditioners:
        rows = results[preconditioner]
        summary.append("%s: cost per step grows as N^%.2f (least squares over %d sizes; N^%.2f in CPU time)"
                       % (preconditioner, fit_exponent([(r["fluid"], r["stepSeconds"]) for r in rows]), len(rows),
                          fit_exponent([(r["fluid"], r["cpuStepSeconds"]) for r in rows])))
    for s in summary:
        print(s, flush=True)
    for preconditioner in preconditioners:
        two = mps_run(args.driver, 20000, 40, 2, preconditioner)
        one = next(r for r in results[preconditioner] if abs(r["fluid"] - 20000) < 2000)
        lines.append(row(two, preconditioner + ", 2 threads"))
        summary.append("%s, 2 threads at %d particles: %.2fx the one-thread speed (load %.1f during the run)"
                       % (preconditioner, one["fluid"], one["stepSeconds"] / two["stepSeconds"], two["load"]))
        print(summary[-1], flush=True)
    one = next(r for r in results[preconditioners[0]] if abs(r["fluid"] - 20000) < 2000)
    before = load()
    vof = interfoam_run(one["l0"])
    summary += [
        "interFoam at dx = l0 = %.2f mm (%d cells): %.0f cell-steps/s, %.0f s per simulated s "
        "(fixed step at Co 0.5 for 2.4 m/s; load %.1f)" % (1000 * one["l0"], vof["cells"], vof["cellStepsPerSecond"],
                                                           vof["secondsPerSimulatedSecond"], max(before, load())),
        "MPS (%s) at %d particles: %.0f s per simulated s, %.1fx faster than interFoam at the same spacing"
        % (preconditioners[0], one["fluid"], one["secondsPerSimulatedSecond"],
           vof["secondsPerSimulatedSecond"] / one["secondsPerSimulatedSecond"]),
    ]
    for s in summary[-2:]:
        print(s)
    os.makedirs(RESULTS, exist_ok=True)
    with open(os.path.join(RESULTS, "benchmark.raw.md"), "w") as f:
        f.write("# Speed benchmark (validation/benchmark/Allrun), raw output\n\n")
        f.write("Koshizuka & Oka's dam break, one thread unless stated, pressure solved to a relative "
                "residual of 1e-8, the tutorials' default schemes. Stage shares are of the wall time; "
                "'per CPU s' is particle-steps per second of this process's CPU time; load is the "
                "machine's 1-minute load average around the run (2 cores, shared).\n\n")
        f.write("\n".join(lines) + "\n\n" + "\n".join("- " + s for s in summary) + "\n")
    return 0


def main(argv=None):
    ap, sub = command_line("benchmark", __doc__)
    s = sub.add_parser("speed", help="sizes, preconditioners, threads, interFoam (benchmark.raw.md)")
    s.add_argument("--driver", required=True, help="the damBreakBenchmark executable")
    s.add_argument("--quick", action="store_true")
    s.add_argument("--preconditioners", default=",".join(PRECONDITIONERS),
                   help="comma-separated; the first is the one interFoam is compared with")
    s.add_argument("--skip", default="",
                   help="comma-separated preconditioner:particles runs to leave out, e.g. "
                        "diagonal:320000 (one-level preconditioners take ~30 min there on a loaded machine)")
    s.add_argument("--levers", action="store_true",
                   help="only issue 18's levers one by one at 20k and 80k (results/levers.md)")
    benchmarkParallel.add_arguments(sub.add_parser(
        "parallel", help="mpsFoam on 1 and 2 processes, the dam break at 80k (parallel.md)"))
    benchmarkParallelFlume.add_arguments(sub.add_parser(
        "parallelFlume", help="the coarse flume on 2 processes against the serial run "
                              "(parallelFlume.md)"))
    benchmarkStartup.add_arguments(sub.add_parser(
        "startup", help="mpsFoam's start-up and first write at 5k-320k (startup.md)"))
    args = ap.parse_args(argv)
    if args.cmd == "startup":
        return benchmarkStartup.run_action(args)
    if args.cmd == "parallel":
        return benchmarkParallel.run_action(args)
    if args.cmd == "parallelFlume":
        return benchmarkParallelFlume.run_action(args)
    return speed(args)
