"""The size studies' layout (mpsvalidation.tutorialSizes) and the stability
map's verdicts on the run-up beach's runs (stabilityMapMeasure.runup_study_rows),
on run folders and measurements made up for the test."""

import os

import numpy as np

from mpsvalidation import runupRuns
from mpsvalidation import tutorialSizes as ts
from mpsvalidation.studies import stabilityMapMeasure


def test_case_folders_are_named_by_solver_and_size_and_read_back(tmp_path):
    run = str(tmp_path)
    assert ts.case_dir(run, "mpsFoam", "solitaryRunup", 0.0025) == os.path.join(
        run, "mpsFoam_2.5mm", "tutorials", "mpsFoam", "solitaryRunup")
    for name in ("mpsFoam_10mm", "mpsFoam_2.5mm", "mpsFoam_5mm", "interFoam_6.25mm",
                 "mpsFoam_notes", "study.txt"):
        os.makedirs(os.path.join(run, name))
    # coarse to fine, one solver's only, other names ignored
    assert ts.sizes_in(run, "mpsFoam") == [0.01, 0.005, 0.0025]
    assert ts.sizes_in(run, "interFoam") == [0.00625]
    assert ts.sizes_in(os.path.join(run, "none"), "mpsFoam") == []
    # the cases: only the folders that hold the tutorial's case
    case = ts.case_dir(run, "mpsFoam", "solitaryRunup", 0.005)
    os.makedirs(case)
    assert ts.cases_in(run, "solitaryRunup") == [("mpsFoam", 0.005, case)]


def measured(solver, dx, status, error=np.nan, mass=np.nan, message=""):
    return dict(solver=solver, dx=dx, case="/run/%s" % solver, status=status,
                message=message, cpu=10.0, clock=20.0, date="", error=error,
                mass=mass, size="", R_max=0.055*(1 + error), law=0.055,
                H_over_d=0.3, within=abs(error) <= runupRuns.BOUND)


def test_runup_runs_are_refused_failed_inaccurate_or_stable(monkeypatch, tmp_path):
    rows = [measured("mpsFoam", 0.0025, "refused",
                     message="particleSpacing 0.0025 leaves the water only 2 particle(s) "
                             "thick."),
            measured("mpsFoam", 0.01, "failed", message="a particle crossed a wall"),
            measured("mpsFoam", 0.005, "ok", error=-0.29, mass=-8e-5),
            measured("interFoam", 0.01, "ok", error=0.058, mass=-2e-3),
            measured("interFoam", 0.005, "ok", error=0.149, mass=-6e-5),
            measured("interFoam", 0.0025, "not run")]
    monkeypatch.setattr(runupRuns, "collect", lambda path: rows)
    got = stabilityMapMeasure.runup_study_rows(str(tmp_path))
    verdicts = [(r["info"]["solver"], r["info"]["dx"], r["verdict"]) for r in got]
    assert verdicts == [("mpsFoam", 0.0025, "refused"), ("mpsFoam", 0.01, "failed"),
                        ("mpsFoam", 0.005, "inaccurate"),
                        # 0.2 % of the water lost: past the 0.1 % bound
                        ("interFoam", 0.01, "failed"),
                        # 14.9 %: inside the 15 % bound
                        ("interFoam", 0.005, "stable")]
    # the solver's message, without its closing full stop
    assert got[0]["why"].endswith("2 particle(s) thick")
    assert got[1]["why"] == "failed: a particle crossed a wall"
    assert "-29 %" in got[2]["why"] and "bound 15 %" in got[2]["why"]
    assert "0.2 %" in got[3]["why"]
