"""Start-up and write cost of mpsFoam itself (issue 18): Koshizuka & Oka's
dam break (tutorials/mpsFoam/damBreak) at 5k-320k fluid particles.

    python3 -m mpsvalidation benchmark startup [--out DIR] [--steps N]

Each size runs N steps (default 10) with one cloud write, the one at t = 0,
and is read from its log: the "Start-up:" line (CPU of the process start and
mesh, of the scene and particles, of the cloud, probes and the first write),
the neighbour search of the first step ("MPS stages" line, wall time, over
the run's steps: its mean stands for the first list) and the CPU per step
(ExecutionTime over the steps after the first).  Issue 18's figures: start-up
(mesh, scene, first neighbour list) <= 1 s per 100k particles; a write <= 2
steps' time.  results/startup.md, with the machine's load beside each row.
"""

import os
import re
import shutil

from mpsvalidation.cases import ROOT, study_dir
from mpsvalidation.runner import load, sh

RESULTS = os.path.join(study_dir("benchmark"), "results")
# l0 for 5k, 20k, 80k, 320k fluid particles in the 0.146 x 0.292 m column
SPACINGS = (0.00292, 0.00146, 0.00073, 0.000365)


def prepare(base, spacing):
    shutil.rmtree(base, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "tutorials", "mpsFoam", "damBreak"), base,
                    ignore=shutil.ignore_patterns("log.*", "postProcessing", "[0-9]*[0-9]"))
    sh("foamDictionary -entry particleSpacing -set %g constant/mpsProperties" % spacing, base)
    sh("blockMesh > log.blockMesh && cp -r 0.orig 0 && setFields > log.setFields", base)
    return base


def first_dt(case):
    """controlDict's deltaT: mpsFoam's first step, which then grows by at
    most 20 % a step."""
    return float(sh("foamDictionary -entry deltaT -value system/controlDict", case).strip())


def measure(log):
    text = open(log).read()
    fluid = int(re.search(r"Particles: (\d+) fluid", text).group(1))
    counts = re.search(r"Particles: (\d+) fluid, (\d+) wall, (\d+) dummy", text)
    particles = sum(int(counts.group(k)) for k in (1, 2, 3))
    m = re.search(r"Start-up: ([\d.]+) s of CPU \(time and mesh ([\d.]+) s, scene and "
                  r"particles ([\d.]+) s, cloud and probes and the first write ([\d.]+) s\)", text)
    total, mesh, scene, write = (float(v) for v in m.groups())
    stages = re.search(r"MPS stages over (\d+) steps \(s of wall time\): neighbours ([\d.eE+-]+)", text)
    steps = int(stages.group(1))
    cpu = [float(v) for v in re.findall(r"ExecutionTime = ([\d.]+) s", text)]
    step = (cpu[-1] - cpu[0]) / (len(cpu) - 1) if len(cpu) > 1 else float("nan")
    neighbours = float(stages.group(2)) / steps
    return dict(fluid=fluid, particles=particles, total=total, mesh=mesh, scene=scene,
                write=write, steps=steps, step=step, neighbours=neighbours,
                startup=mesh + scene + neighbours)


def run_size(base, spacing, steps):
    case = prepare(base, spacing)
    # endTime: `steps` first steps long (the step grows, so fewer are
    # taken; the log's count is what is used)
    dt = first_dt(case)
    sh("foamDictionary -entry endTime -set %g system/controlDict && "
       "foamDictionary -entry writeInterval -set 1000 system/controlDict" % (dt * steps), case)
    before = load()
    sh("mpsFoam > log.mpsFoam 2>&1", case)
    r = measure(os.path.join(case, "log.mpsFoam"))
    r["load"] = max(before, load())
    r["spacing"] = spacing
    return r


def report(path, rows):
    L = ["# mpsFoam start-up and write cost (validation/benchmark/Allrun startup)", "",
         "Koshizuka & Oka's dam break (tutorials/mpsFoam/damBreak, its 80 x 80 mesh) at each "
         "particle spacing, one process, a few steps and the cloud write at t = 0. From the log: "
         "the `Start-up:` line (CPU), the neighbour search per step (the `MPS stages` line, wall "
         "time: it stands for the first list) and the CPU per step after the first. Issue 18: "
         "start-up (mesh, scene, first neighbour list) <= 1 s per 100k particles; a write <= 2 "
         "steps' time. The machine is shared: its 1-minute load is beside each row.", "",
         "| l0 (mm) | fluid | all particles | mesh (s) | scene and particles (s) | first neighbour "
         "list (s) | start-up per 100k particles (s) | first write (s) | CPU per step (s) | write "
         "/ step | load |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        L.append("| %g | %d | %d | %.2f | %.2f | %.3f | %.2f | %.2f | %.3f | %.1f | %.1f |" % (
            1e3 * r["spacing"], r["fluid"], r["particles"], r["mesh"], r["scene"], r["neighbours"],
            1e5 * r["startup"] / r["particles"], r["write"], r["step"], r["write"] / r["step"],
            r["load"]))
    worst = max(1e5 * r["startup"] / r["particles"] for r in rows)
    L += ["", "Start-up: at most %.2f s per 100k particles (%s); the write of the cloud at most "
          "%.1f steps' CPU (%s)." % (worst, "met" if worst <= 1.0 else "not met",
                                      max(r["write"] / r["step"] for r in rows),
                                      "met" if all(r["write"] <= 2 * r["step"] for r in rows)
                                      else "not met"), ""]
    with open(path, "w") as f:
        f.write("\n".join(L))
    print("\n".join(L))


def add_arguments(ap):
    ap.add_argument("--out", default=RESULTS)
    ap.add_argument("--steps", type=int, default=10)


def run_action(args):
    work = os.path.join(study_dir("benchmark"), "run", "startup")
    rows = [run_size(os.path.join(work, "l0_%g" % (1e3 * s)), s, args.steps) for s in SPACINGS]
    os.makedirs(args.out, exist_ok=True)
    report(os.path.join(args.out, "startup.md"), rows)
    return 0
