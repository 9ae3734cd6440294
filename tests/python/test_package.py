"""The layout the package promises: every study runs from the command line,
no study imports another, nothing edits sys.path, no Python file of
validation/ is over 400 lines, the only Python outside the package is
validation/paraview's pvpython scripts, and no Allrun runs a .py script."""

import ast
import os
import re
import subprocess
import sys

import pytest

import mpsvalidation
from mpsvalidation.studies import STUDIES

PACKAGE = os.path.dirname(os.path.abspath(mpsvalidation.__file__))
ROOT = os.path.dirname(os.path.dirname(PACKAGE))
STUDY_FILES = sorted(f[:-3] for f in os.listdir(os.path.join(PACKAGE, "studies"))
                     if f.endswith(".py") and f != "__init__.py")


def imported_studies(name):
    """The modules of mpsvalidation.studies that studies/<name>.py imports."""
    with open(os.path.join(PACKAGE, "studies", name + ".py")) as f:
        tree = ast.parse(f.read())
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            if node.module == "mpsvalidation.studies":
                found |= {a.name for a in node.names}
            elif node.module.startswith("mpsvalidation.studies."):
                found.add(node.module.rsplit(".", 1)[1])
        elif isinstance(node, ast.Import):
            found |= {a.name.rsplit(".", 1)[1] for a in node.names
                      if a.name.startswith("mpsvalidation.studies.")}
    return found & set(STUDY_FILES)     # modules, not the package's helpers


def study_of(module):
    """The study a module of studies/ belongs to: the listed study whose
    name begins its name (modelTermsFlume is a part of modelTerms)."""
    owners = [s for s in STUDIES.values() if module.startswith(s)]
    return max(owners, key=len) if owners else None


@pytest.mark.parametrize("name", STUDY_FILES)
def test_no_study_imports_another_study(name):
    # the parts of one study import each other, never another study's
    others = {m for m in imported_studies(name) if study_of(m) != study_of(name)}
    assert not others, "%s imports the studies %s" % (name, sorted(others))


def test_every_study_module_is_listed_or_part_of_a_listed_one():
    for name in STUDY_FILES:
        assert study_of(name) is not None, name


def test_the_command_line_lists_every_study():
    out = subprocess.run([sys.executable, "-m", "mpsvalidation"], check=True,
                         capture_output=True, text=True).stdout
    for name in STUDIES:
        assert "\n  %s " % name in out


@pytest.mark.parametrize("name", sorted(STUDIES))
def test_each_study_has_an_action_help(name):
    r = subprocess.run([sys.executable, "-m", "mpsvalidation", name, "--help"],
                       capture_output=True, text=True)
    assert r.returncode == 0 and "usage:" in r.stdout


def test_nothing_edits_sys_path():
    for top in ("validation", "tests"):
        for folder, _, files in os.walk(os.path.join(ROOT, top)):
            for f in files:
                if f.endswith(".py") and f != os.path.basename(__file__):
                    with open(os.path.join(folder, f)) as src:
                        assert "sys.path" not in src.read(), os.path.join(folder, f)


def allrun_actions():
    """(study, action) of every `$py STUDY ACTION` line of the studies'
    Allrun scripts (py = python3 -m mpsvalidation)."""
    found = set()
    for folder in os.listdir(os.path.join(ROOT, "validation")):
        path = os.path.join(ROOT, "validation", folder, "Allrun")
        if os.path.isfile(path):
            with open(path) as f:
                found |= set(re.findall(r"\$py (\w+) (\w+)", f.read()))
    return sorted(found)


@pytest.mark.parametrize("study, action", allrun_actions())
def test_every_action_an_allrun_calls_exists(study, action):
    r = subprocess.run([sys.executable, "-m", "mpsvalidation", study, action, "--help"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


MAX_LINES = 400     # issue 19: no file over about 400 lines
PVPYTHON = os.path.join("validation", "paraview")   # ParaView's python runs these


def validation_python():
    """Every Python file of validation/, relative to the project."""
    found = []
    for folder, _, files in os.walk(os.path.join(ROOT, "validation")):
        found += [os.path.relpath(os.path.join(folder, f), ROOT) for f in files
                  if f.endswith(".py")]
    return sorted(found)


@pytest.mark.parametrize("path", validation_python())
def test_no_file_over_400_lines(path):
    with open(os.path.join(ROOT, path)) as f:
        n = sum(1 for _ in f)
    assert n <= MAX_LINES, "%s: %d lines; split it along a seam (studies/__init__.py)" % (path, n)


def test_the_python_outside_the_package_is_pvpython_only():
    # the studies' code is the package's; the only scripts beside it are the
    # pvpython ones, which run in ParaView's interpreter and so do not
    # import the package (snapshots runs them as a command)
    outside = [p for p in validation_python()
               if not p.startswith(os.path.join("validation", "mpsvalidation") + os.sep)]
    for path in outside:
        assert os.path.dirname(path) == PVPYTHON, "%s: move it into mpsvalidation" % path
        with open(os.path.join(ROOT, path)) as f:
            assert not re.search(r"^\s*(from|import)\s+mpsvalidation", f.read(), re.M), path


def validation_allruns():
    """The Allrun scripts of validation/ (and the step sweep's)."""
    found = []
    for folder, _, files in os.walk(os.path.join(ROOT, "validation")):
        found += [os.path.join(folder, f) for f in files if f in ("Allrun", "stepSweep")]
    return sorted(found)


@pytest.mark.parametrize("path", validation_allruns(),
                         ids=lambda p: os.path.relpath(p, ROOT))
def test_no_allrun_runs_a_python_script(path):
    # every study's Python runs as python3 -m mpsvalidation STUDY ACTION
    with open(path) as f:
        code = [l.split("#", 1)[0] for l in f]
    scripts = [l.strip() for l in code if re.search(r"python3?\s+\S+\.py\b", l)]
    assert not scripts, scripts


def test_no_function_assigns_a_name_its_module_imports():
    """A local named like an imported module hides the module in the whole
    function: stabilityMap's setup_rest built `cases = []` and then called
    `cases.copy_case`, which failed only when the full study ran (the CI
    study runs its grid part alone)."""
    found = []
    for folder, _, files in os.walk(PACKAGE):
        for name in files:
            if not name.endswith(".py"):
                continue
            path = os.path.join(folder, name)
            with open(path) as f:
                tree = ast.parse(f.read())
            imported = set()
            for node in tree.body:
                if isinstance(node, ast.Import):
                    imported |= {(a.asname or a.name).split(".")[0] for a in node.names}
                elif isinstance(node, ast.ImportFrom):
                    imported |= {a.asname or a.name for a in node.names}
            for fn in ast.walk(tree):
                if not isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    continue
                arguments = {a.arg for a in fn.args.args + fn.args.kwonlyargs}
                for node in ast.walk(fn):
                    if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store) \
                            and node.id in imported:
                        found.append("%s:%d %s() assigns %s" % (os.path.relpath(path, ROOT), node.lineno,
                                                                 fn.name, node.id))
                found += ["%s:%d %s() argument %s" % (os.path.relpath(path, ROOT), fn.lineno, fn.name, a)
                          for a in sorted(arguments & imported)]
    assert not found, "locals that hide an imported name: " + ", ".join(found)
