"""Tutorial copies for the studies: copy, edit, and read how a run ended.

    d = cases.copy_case(run, folder, ("mpsFoam", "damBreak"))  # a clean copy
    cases.foam_set(d + "/system/controlDict", "endTime", 0.55)
    cases.run_status(d, "mpsFoam")   # dict(ok, status, message, t_end, ...)

A copy keeps the tutorials' tree (run/<folder>/tutorials/<solver>/<case>)
so that the relative #includes between the tutorials resolve.  Needs
foamDictionary on PATH (Make/foamEnvironment) to edit dictionaries.
"""

import os
import re
import shutil
import subprocess

import numpy as np

from mpsvalidation import foamio

VALIDATION = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ROOT = os.path.dirname(VALIDATION)


def study_dir(name):
    """validation/<name>: a study's Allrun, results/ and run/ scratch."""
    return os.path.join(VALIDATION, name)


def project_path(path):
    """A path as the reports print it: relative to the project when it lies
    inside it (validation/damBreak/run/default/tutorials/...), else
    absolute."""
    path = os.path.abspath(path)
    inside = os.path.commonpath([path, ROOT]) == ROOT
    return os.path.relpath(path, ROOT) if inside else path


def case_dir(run, folder, case):
    return os.path.join(run, folder, "tutorials", *case)



def foam_set(path, entry, value):
    subprocess.run(["foamDictionary", "-entry", entry, "-set", str(value),
                    path], check=True, stdout=subprocess.DEVNULL)


def set_top_entry(path, entry, value, add=True):
    """A top-level `entry value;` of a dictionary set by text, or added at
    its end: foamDictionary -set writes the whole file back expanded, which
    drops its #include and #includeIfPresent lines (an mpsProperties then
    loses the constant/particleSpacing a size study writes, and runs at the
    tutorial's own spacing) and evaluates its #eval entries."""
    with open(path) as f:
        text = f.read()
    text, n = re.subn(r"(?m)^(%s\s+)[^;]*;" % re.escape(entry),
                      lambda m: "%s%s;" % (m.group(1), value), text)
    if n > 1 or (n == 0 and not add):
        raise SystemExit("%s: %d top-level %s entries, not one" % (path, n, entry))
    if n == 0:
        text = text.rstrip("\n") + "\n\n%s %s;\n" % (entry, value)
    with open(path, "w") as f:
        f.write(text)


def scale_time_step(control_dict, factor):
    """A replicate's time-step limits: maxCo and maxDeltaT x factor (None:
    the run itself, unchanged)."""
    if factor is None:
        return
    for key in ("maxCo", "maxDeltaT"):
        foam_set(control_dict, key, "%.6g" % (factor*float(
            foamio.read_entry(control_dict, key))))


def set_allrun_cell_size(case, size):
    """The default cell size of a copied Allrun that reads CELLSIZE (Allrun
    runs each case without arguments or environment of its own)."""
    path = os.path.join(case, "Allrun")
    with open(path) as f:
        text = f.read()
    text, n = re.subn(r'cellSize="\$\{CELLSIZE:-[^}]*\}"',
                      'cellSize="${CELLSIZE:-%g}"' % size, text)
    if n != 1:
        raise SystemExit("%s: no CELLSIZE default to set" % path)
    with open(path, "w") as f:
        f.write(text)


def copy_case(run, folder, case, clean=True):
    src = os.path.join(ROOT, "tutorials", *case)
    dst = case_dir(run, folder, case)
    if os.path.exists(dst):
        shutil.rmtree(dst)
    shutil.copytree(src, dst, symlinks=True)
    if clean:
        subprocess.run(["./Allclean"], cwd=dst, check=True,
                       stdout=subprocess.DEVNULL)
    return dst



def fatal_message(lines):
    """The text of the first FOAM FATAL error in a log's lines (up to its
    'From ...' or 'FOAM exiting' line), or None when there is none.  A
    FatalIOError's 'file: PATH from line N to line M.' is left out: in a
    study's report it would name a run folder, not the project's file."""
    start = next((i for i, l in enumerate(lines) if "FOAM FATAL" in l), None)
    if start is None:
        return None
    msg = []
    for l in lines[start + 1:]:
        if l.strip().startswith("From ") or l.startswith("FOAM exiting"):
            break
        if l.strip() and not l.strip().startswith("file: "):
            msg.append(l.strip())
    return " ".join(msg)


def run_status(case, solver):
    """dict(ok, status, message, t_end, exec, clock) from the case's log."""
    log = os.path.join(case, "log." + solver)
    out = dict(ok=False, status="not run", message="", t_end=np.nan,
               exec=None, clock=None)
    if not os.path.isfile(log):
        return out
    with open(log, errors="replace") as f:
        lines = f.read().splitlines()
    out["exec"], out["clock"] = foamio.execution_time(log)
    times = [float(l.split("=")[1]) for l in lines
             if l.startswith("Time = ")]
    if times:
        out["t_end"] = times[-1]
    rc = None
    rc_path = os.path.join(case, "study.rc")
    if os.path.isfile(rc_path):
        with open(rc_path) as f:
            rc = f.read().strip()
    fatal = fatal_message(lines)
    if fatal is not None:
        out.update(status="failed", message=fatal)
    elif any("sigFpe::sigHandler" in l or "Floating point exception" in l
             and "trapping" not in l for l in lines):
        frames = []
        for l in lines:
            m = re.match(r"#\d+\s+(.*?)(?: at \S+)?$", l.strip())
            if not m or m.group(1).startswith(("?", "Foam::error",
                                                "Foam::sigFpe")):
                continue
            name = m.group(1)
            while re.search(r"<[^<>]*>", name):
                name = re.sub(r"<[^<>]*>", "", name)
            name = re.sub(r"\(.*", "", name).split()[-1]
            if name.startswith("__libc"):
                break
            frames.append(name)
        out.update(status="crashed", message="floating point exception "
                   "(SIGFPE, rc %s) in %s" % (rc, " < ".join(frames[:4])))
    elif rc == "124":
        out.update(status="timed out",
                   message="killed by the time limit at t = %g s"
                   % out["t_end"])
    # End after the last time step: with hypre (BoomerAMG) Open MPI's
    # "Finalizing MPI, but was initialized elsewhere" warning follows it
    elif any(l.strip() == "End" for l in lines[last_step(lines):]):
        out.update(ok=True, status="ok")
    else:
        out.update(status="incomplete",
                   message="log ends at t = %g s without End (rc %s)"
                   % (out["t_end"], rc))
    return out


def last_step(lines):
    """Index of the last "Time = " line of a solver log (0 if none)."""
    for k in range(len(lines) - 1, -1, -1):
        if lines[k].startswith("Time = "):
            return k
    return 0



def read_solver_info(run):
    """The run folder's solver.txt (which build ran), one line."""
    path = os.path.join(run, "solver.txt")
    if not os.path.isfile(path):
        return "not recorded."
    with open(path) as f:
        return "; ".join(l.strip() for l in f if l.strip()) + "."
