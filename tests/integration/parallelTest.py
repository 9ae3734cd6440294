"""mpsFoam -parallel against the serial run (issue 15's equivalence figures).

Each test runs a coarse tutorial three times with the pressure tolerance at
1e-10 and a cloud written every 50 steps: serial, a serial replicate with
maxCo and maxDeltaT 5 % smaller (the spread a perturbation gives), and
decomposed in two (decomposePar with the tutorial's decomposeParDict,
mpirun -np 2 mpsFoam -parallel, reconstructPar). After the first 50 steps
every particle, matched by id, must lie within 1e-8 m of the serial run's;
at the last write the two runs hold the same particles (ids and kinds), and
the case's figures, from the probes' per-step records, differ from the
serial run's by no more than the replicate's do (plus a floor for figures
the replicate happens to leave unchanged).

Usage: parallelTest.py TEST_NAME | --list   (ctest runs each name)
"""
import os
import re
import shutil
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
from mpsvalidation import foamio  # noqa: E402
from harness import Failure, check, main, restart_runs  # noqa: E402
import numpy as np  # noqa: E402

RUNS = os.path.join(ROOT, "build", "tests", "runs", "parallel")
MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
POSITION_TOL = 1e-8     # m, after 50 steps (issue 15)


def sh(command, cwd, log):
    result = subprocess.run(command, cwd=cwd, shell=True, env=MPI_ENV,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    with open(os.path.join(cwd, log), "w") as f:
        f.write(result.stdout)
    if result.returncode != 0:
        raise Failure("%s failed in %s:\n%s" % (command, cwd, result.stdout[-3000:]))


def prepared(name, tutorial, coarse):
    """Three copies of a tutorial set for the comparison; the serial one
    is run (its Allrun also builds the mesh and the water field, which
    the other two copy)."""
    base = os.path.join(RUNS, name)
    shutil.rmtree(base, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "tutorials"), os.path.join(base, "tutorials"),
                    ignore=shutil.ignore_patterns("log.*", "postProcessing", "[0-9]*[0-9]"))
    serial = os.path.join(base, "tutorials", "mpsFoam", tutorial)
    with open(os.path.join(serial, "constant", "mpsProperties"), "a") as f:
        f.write("\npressureSolver { tolerance 1e-10; }\n")
    control = os.path.join(serial, "system", "controlDict")
    with open(control) as f:
        text = f.read()
    with open(control, "w") as f:
        f.write(text.replace("writeControl    adjustableRunTime;", "writeControl    timeStep;")
                .replace("writeInterval   0.5;", "writeInterval   50;")
                .replace("writeInterval   0.01;", "writeInterval   50;")
                # 12 digits: the default 8 resolve positions to 1e-8 m only
                .replace("writePrecision  8;", "writePrecision  12;"))
    runs = {}
    for kind in ("replicate", "parallel"):
        runs[kind] = os.path.join(base, kind, "tutorials", "mpsFoam", tutorial)
        shutil.copytree(os.path.join(base, "tutorials"), os.path.join(base, kind, "tutorials"))
    sh("./Allrun %s" % ("-coarse" if coarse else ""), serial, "log.test")
    for kind, case in runs.items():
        for item in ("constant", "0"):
            shutil.rmtree(os.path.join(case, item), ignore_errors=True)
            shutil.copytree(os.path.join(serial, item), os.path.join(case, item))
    rep = os.path.join(runs["replicate"], "system", "controlDict")
    sh("foamDictionary -entry maxCo -set 0.19 %s && foamDictionary -entry maxDeltaT -set "
       "$(awk '$1 == \"maxDeltaT\" {sub(\";\", \"\", $2); print $2 * 0.95}' %s) %s"
       % (rep, rep, rep), runs["replicate"], "log.set")
    sh("mpsFoam", runs["replicate"], "log.mpsFoam")
    par = runs["parallel"]
    sh("decomposePar -force && mpirun -np 2 mpsFoam -parallel > log.mpsFoam 2>&1 && "
       "reconstructPar", par, "log.test")
    return serial, runs["replicate"], par


def compare_clouds(serial, parallel):
    times = foamio.list_times(serial, cloud="mpsCloud")
    check(times == foamio.list_times(parallel, cloud="mpsCloud"),
          "the same write times (%d) in both runs" % len(times))
    first = times[1]   # times[0] is the start; times[1] the 50th step
    a, b = foamio.cloud_by_id(serial, first), foamio.cloud_by_id(parallel, first)
    check(set(a) == set(b), "the same %d particle ids after 50 steps" % len(a))
    gap = foamio.largest_gap(a, b)
    check(gap <= POSITION_TOL, "every particle within %g m of the serial run after 50 "
          "steps (t = %s s; largest gap %.2e m)" % (POSITION_TOL, first, gap))
    a, b = foamio.cloud_by_id(serial, times[-1]), foamio.cloud_by_id(parallel, times[-1])
    check(set(a) == set(b) and all(a[i][1] == b[i][1] for i in a),
          "the same %d particles (ids and kinds) at the end, t = %s s" % (len(a), times[-1]))
    return times[-1]


def within_spread(name, serial, replicate, parallel, floor):
    spread = max(abs(replicate - serial), floor)
    check(abs(parallel - serial) <= spread,
          "%s: parallel %.4g, serial %.4g, replicate %.4g (|parallel - serial| <= %.3g)"
          % (name, parallel, serial, replicate, spread))


def probe_column(case, name, column):
    _, t, v = foamio.read_probes(os.path.join(case, "postProcessing", name, "0", "p"))
    return t, v[:, column]


def hierarchy_kept(case):
    """(steps whose solve kept BoomerAMG's hierarchy, steps) from the log"""
    with open(os.path.join(case, "log.mpsFoam")) as f:
        m = re.findall(r"BoomerAMG hierarchy kept in (\d+) of (\d+) steps", f.read())
    check(bool(m), "the log of %s reports the BoomerAMG hierarchy kept" % case)
    return tuple(int(v) for v in m[-1])


def test_damBreak():
    serial, replicate, parallel = prepared("damBreak", "damBreak", coarse=True)
    compare_clouds(serial, parallel)
    # Particles migrate every sortInterval steps, when the serial run
    # rebuilds its hierarchy too, so the decomposed run keeps it as often
    # (measured: 484 of 514 steps against the serial run's 487; migrating
    # at every step 378 of 514, and at 80,000 particles 23 of 801, a water
    # front crossing the cut rebuilding it at almost every step)
    (kept, steps), (serialKept, _) = hierarchy_kept(parallel), hierarchy_kept(serial)
    check(kept >= 0.9 * serialKept, "the decomposed run keeps BoomerAMG's hierarchy in %d of "
          "%d steps, the serial run in %d (at least 90 %% as many)" % (kept, steps, serialKept))

    def figures(case):
        # When the surge front reaches the far wall (the lowest probe's
        # first pressure above rho g a / 10) and the largest pressure there
        t, p = probe_column(case, "wallPressure", 0)
        return t[np.argmax(p > 0.1 * 1000 * 9.81 * 0.146)], p.max()
    s, r, p = figures(serial), figures(replicate), figures(parallel)
    within_spread("impact time at the far wall (s)", s[0], r[0], p[0], 0.002)
    within_spread("largest far-wall pressure (Pa)", s[1], r[1], p[1], 0.05 * s[1])


def compare_tank_at_rest(tutorial):
    """The clouds, and the floor probe's mean over the last 0.5 s within
    the replicate's spread (a tank at rest)."""
    serial, replicate, parallel = prepared(tutorial, tutorial, coarse=False)
    compare_clouds(serial, parallel)

    def floor(case):
        t, p = probe_column(case, "bottomPressure", 0)
        late = t >= t[-1] - 0.5
        return p[late].mean()
    within_spread("floor pressure over the last 0.5 s (Pa)", floor(serial), floor(replicate),
                  floor(parallel), 0.005 * floor(serial))


def test_hydrostaticTank():
    compare_tank_at_rest("hydrostaticTank")


def test_slopeTank():
    """The sloped wall's particles (laid along its line from every
    processor's wall faces) and the fluid on faces between processors'
    cells (the slope tank's cells lean) the same on 2 ranks as in serial."""
    compare_tank_at_rest("slopeTank")


def test_damBreakRestart():
    """A decomposed run stopped after 100 steps and restarted from its
    decomposed latest time (startFrom latestTime) ends as the uninterrupted
    decomposed run does: the same particles, every one within 1e-8 m after
    100 more steps (the restart reads positions written with 12 digits and
    builds a new BoomerAMG hierarchy, so the two differ by the solver's
    tolerance, not by a lost or doubled particle). The same with
    writeWallParticles no, where the process whose part is dry at the
    write has no cloud files at all and the restart places every wall and
    dummy particle again from the wall patches (measured: 6.5e-11 m with
    the walls written, 6.4e-11 m without)."""
    base = os.path.join(RUNS, "damBreakRestart")
    shutil.rmtree(base, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "tutorials"), os.path.join(base, "tutorials"),
                    ignore=shutil.ignore_patterns("log.*", "postProcessing", "[0-9]*[0-9]"))
    case = os.path.join(base, "tutorials", "mpsFoam", "damBreak")
    sh("./Allrun -coarse", case, "log.test")   # mesh and water field (and a serial run)
    sh("foamListTimes -rm && rm -rf log.mpsFoam postProcessing", case, "log.clean")
    runs = restart_runs(case, base, (("whole", 200, "yes"), ("restarted", 100, "yes"),
                                     ("restartedWithoutWalls", 100, "no")))
    for path in runs.values():
        sh("decomposePar -force && mpirun -np 2 mpsFoam -parallel > log.mpsFoam 2>&1", path, "log.run")
    sh("reconstructPar", runs["whole"], "log.reconstruct")
    end = foamio.list_times(runs["whole"], cloud="mpsCloud")[-1]
    a = foamio.cloud_by_id(runs["whole"], end)
    for kind, expected in (("restarted", "Reading cloud mpsCloud at time"),
                           ("restartedWithoutWalls", "placed from the wall patches")):
        r = runs[kind]
        sh("foamDictionary -entry startFrom -set latestTime system/controlDict && mpirun -np 2 "
           "mpsFoam -parallel > log.mpsFoam.restart 2>&1 && reconstructPar", r, "log.restart")
        with open(os.path.join(r, "log.mpsFoam.restart")) as f:
            check(expected in f.read(), "%s: the restart's log says '%s'" % (kind, expected))
        last = foamio.list_times(r, cloud="mpsCloud")[-1]
        check(abs(float(end) - float(last)) < 1e-9,
              "%s: ends after 200 steps as the uninterrupted run (%s and %s s)" % (kind, last, end))
        b = foamio.cloud_by_id(r, last)
        if kind == "restartedWithoutWalls":
            a_fluid = {i: v for i, v in a.items() if v[1] == 0}
            check(set(b) == set(a_fluid) and all(v[1] == 0 for v in b.values()),
                  "%s: the cloud holds the same %d fluid particles only" % (kind, len(a_fluid)))
        else:
            check(set(a) == set(b) and all(a[i][1] == b[i][1] for i in a),
                  "%s: the same %d particles (ids and kinds)" % (kind, len(a)))
        gap = foamio.largest_gap(a, b)
        check(gap <= POSITION_TOL, "%s: every particle within %g m of the uninterrupted run after "
              "200 steps (largest gap %.2e m)" % (kind, POSITION_TOL, gap))


if __name__ == "__main__":
    main(globals())
