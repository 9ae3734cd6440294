"""A tutorial pair run at several particle spacings and cell sizes: the
machinery the size studies share (flumeRuns: the seed flume, runupRuns:
the run-up beach).

    from mpsvalidation import tutorialSizes as ts
    case = ts.case_dir(RUN, "mpsFoam", "solitaryRunup", 0.005)
         # RUN/mpsFoam_5mm/tutorials/mpsFoam/solitaryRunup
    ts.run(RUN, "solitaryRunup", {"mpsFoam": [0.01, 0.005], "interFoam": [0.01]})

Each run is a clean copy of the project's tutorials in RUN/<solver>_<mm>/
with the size set through the tutorial's SPACING (mpsFoam) or CELLSIZE
(interFoam), run by its own Allrun (runner.run_case: CPU and wall of the
Allrun and its children), N at a time, the costliest first.  A run already
in RUN (its solver log) is kept, so a study can be continued or given runs
made elsewhere (copied as RUN/<solver>_<mm>/tutorials); delete a run's
folder to run it again.
"""

import multiprocessing
import os
import re
import shutil
import subprocess
import time

from mpsvalidation import runner
from mpsvalidation.cases import ROOT

SOLVERS = ("mpsFoam", "interFoam")
RUN_LIMIT = 4*3600      # s of wall time per run: only a safety net
# Relative cost per solver at size h, for the run order: cells x steps
COST_EXPONENT = 3.0


def mm(h):
    return "%gmm" % round(1e3*h, 3)


def case_dir(run, solver, tutorial, h=None, folder=None):
    """RUN/<folder>/tutorials/<solver>/<tutorial>; folder defaults to
    <solver>_<mm>."""
    return os.path.join(run, folder or "%s_%s" % (solver, mm(h)),
                        "tutorials", solver, tutorial)


def setup(run, solver, tutorial, h, folder=None):
    """A clean copy of the project's tutorials in RUN/<folder>/; (case, env)
    with the size h set through the tutorial's SPACING or CELLSIZE."""
    case = case_dir(run, solver, tutorial, h, folder)
    top = os.path.dirname(os.path.dirname(case))
    if os.path.exists(top):
        shutil.rmtree(top)
    os.makedirs(os.path.dirname(top), exist_ok=True)
    shutil.copytree(os.path.join(ROOT, "tutorials"), top, symlinks=True)
    subprocess.run(["./Allclean"], cwd=case, check=True,
                   stdout=subprocess.DEVNULL)
    env = {"SPACING" if solver == "mpsFoam" else "CELLSIZE": "%g" % h}
    return case, env


def _run_one(job):
    case, env = job
    return case, runner.run_case(case, env=env, limit=RUN_LIMIT)


def run_pool(prepared, jobs):
    """Run [(case, env), ...] `jobs` at a time, in the given order; in
    processes, not threads: run_case's CPU time is its process's children."""
    with multiprocessing.Pool(jobs, maxtasksperchild=1) as pool:
        for _ in pool.imap_unordered(_run_one, prepared):
            pass


def run(run_dir, tutorial, sizes, jobs=2):
    """sizes: {solver: [h, ...]}; runs the ones not already in run_dir and
    notes them, the machine and the build in run_dir/study.txt."""
    os.makedirs(run_dir, exist_ok=True)
    todo = []
    for solver in SOLVERS:
        for h in sizes.get(solver, ()):
            if os.path.isfile(os.path.join(
                    case_dir(run_dir, solver, tutorial, h), "log." + solver)):
                print("  kept %s %s" % (solver, mm(h)), flush=True)
                continue
            todo.append((solver, h))
    # costliest first so the long runs do not end alone
    todo.sort(key=lambda s: -(1.5 if s[0] == "interFoam" else 1.0)
              / s[1]**COST_EXPONENT)
    with open(os.path.join(run_dir, "study.txt"), "a") as f:
        f.write("%s started %s, %d at a time; %s\n%s\n"
                % (", ".join("%s %s" % (s, mm(h)) for s, h in todo),
                   time.strftime("%Y-%m-%d %H:%M:%S"), jobs,
                   runner.machine_note(), runner.solver_note(ROOT)))
    run_pool([setup(run_dir, s, tutorial, h) for s, h in todo], jobs)


def run_date(case, solver):
    """'Date' and 'Time' of the solver's banner in its log."""
    log = os.path.join(case, "log." + solver)
    date = clock = ""
    with open(log, errors="replace") as f:
        for line in f:
            m = re.match(r"(Date|Time)\s+:\s+(.*)", line)
            if m:
                if m.group(1) == "Date":
                    date = m.group(2).strip()
                else:
                    clock = m.group(2).strip()
            if line.startswith("Time = "):
                break
    return ("%s %s" % (date, clock)).strip()


def sizes_in(run_dir, solver):
    """The sizes h of the RUN/<solver>_<mm>/ folders, coarse to fine."""
    hs = []
    if os.path.isdir(run_dir):
        for name in os.listdir(run_dir):
            m = re.fullmatch(re.escape(solver) + r"_([0-9.]+)mm", name)
            if m:
                hs.append(float(m.group(1))/1e3)
    return sorted(hs, reverse=True)


def cases_in(run_dir, tutorial, solvers=SOLVERS):
    """[(solver, h, case), ...] of the RUN/<solver>_<mm>/ cases there, by
    solver, coarse to fine."""
    return [(solver, h, case_dir(run_dir, solver, tutorial, h))
            for solver in solvers for h in sizes_in(run_dir, solver)
            if os.path.isdir(case_dir(run_dir, solver, tutorial, h))]
