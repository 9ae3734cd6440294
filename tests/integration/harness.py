"""What every end-to-end test script here shares: an assertion that prints
what it checked, the command line ctest calls (--list, or one test name;
the last line says PASSED or FAILED, the exit code likewise), setting a
dictionary entry, and the set-up of a restart compared with the
uninterrupted run."""
import os
import shutil
import sys

from mpsvalidation.cases import foam_set


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)
    print("  ok:", message)


def foam_dict(case, path, entry, value):
    """Set `entry` of the case's dictionary `path` (relative to the case)."""
    foam_set(os.path.join(case, path), entry, value)


def restart_runs(case, base, runs):
    """Copies of a prepared case for comparing a restart with the
    uninterrupted run, not yet run: for each (kind, steps, walls) of `runs`
    base/<kind>, writing every `steps` steps and stopping at its first
    write, with writeWallParticles `walls` ("yes" or "no").  Every copy
    solves the pressure to 1e-10 and writes 12 digits, so a restart differs
    from the uninterrupted run by the solver's tolerance (positions read
    back, a new BoomerAMG hierarchy) and not by the write's rounding.
    Returns {kind: path}."""
    with open(os.path.join(case, "constant", "mpsProperties"), "a") as f:
        f.write("\npressureSolver { tolerance 1e-10; }\n")
    for entry, value in (("writeControl", "timeStep"), ("stopAt", "nextWrite"),
                         ("writePrecision", "12")):
        foam_dict(case, "system/controlDict", entry, value)
    paths = {}
    for kind, steps, walls in runs:
        paths[kind] = os.path.join(base, kind)
        shutil.rmtree(paths[kind], ignore_errors=True)
        shutil.copytree(case, paths[kind])
        foam_dict(paths[kind], "system/controlDict", "writeInterval", str(steps))
        with open(os.path.join(paths[kind], "constant", "mpsProperties"), "a") as f:
            f.write("writeWallParticles %s;\n" % walls)
    return paths


def main(namespace):
    """Run the test_* function of `namespace` (a module's globals()) named
    on the command line, or list their names."""
    tests = {name[len("test_"):]: f for name, f in sorted(namespace.items())
             if name.startswith("test_")}
    if sys.argv[1:] == ["--list"]:
        print("\n".join(tests))
        sys.exit(0)
    name = sys.argv[1]
    try:
        tests[name]()
    except Failure as failure:
        print("FAILED:", failure)
        sys.exit(1)
    print("PASSED:", name)
