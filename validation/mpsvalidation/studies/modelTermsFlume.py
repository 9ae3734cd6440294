"""The flume part of the modelTerms study: model no more than a scene
needs, on the seed flumeRuns.  Not a study of its own: modelTerms runs it
(`python3 -m mpsvalidation modelTerms flume RUN [--jobs N]`) and adds its
table to the report (report(RUN) -> Markdown lines).

The flume tutorials at 10 mm (the CI's resolution: 3 particles over the
step's 3 cm of water), one model term changed at a time (VARIANTS): MPS
viscosity off, stabilisation dynamic or none in place of the collision
model, 2 wall-particle layers instead of 3, the corrected gradient; VOF
viscosity off and surface tension off (the air phase stays: interFoam has
no single-phase mode).  Each base run is repeated with maxCo (and maxDeltaT
or maxAlphaCo) x 0.95 and x 1.05: the impact amplifies any change, so the
replicates' spread is the threshold a term's effect must pass.

Measured per run (flumeRuns.measure_case): the largest
wall peak over the 16 probes, raw and 1 ms averaged, in rho g H; the peak
force on the probes; the wall arrival; the solver's CPU time.  When the
speed-accuracy flume study has run (flumeRuns.STUDY_RUN), also each variant's
error against its reference, the finest interFoam run (4 mm): the RMS over
the 16 probes of peak p - the reference's, as that study measures it, so a
term that changes the answer is also seen to improve or spoil it.
"""

import os

import numpy as np

from mpsvalidation import flumeRuns
from mpsvalidation.cases import VALIDATION, foam_set, set_top_entry
from mpsvalidation.metrics import REL_MIN, matters
from mpsvalidation.mpsSchemes import write_schemes
from mpsvalidation.tables import fmt

DX = 0.01

# (folder, solver, term, changes: {file: {entry: value}}, schemes)
VARIANTS = [
    ("mps_base", "mpsFoam", "base: tutorial (standard, collision)", {}, None),
    ("mps_viscosity0", "mpsFoam", "viscosity 0 (off; 1e-6 m^2/s)",
     {"constant/mpsProperties": {"viscosity": 0}}, None),
    ("mps_stabilisationDynamic", "mpsFoam",
     "stabilisation dynamic (in place of collision)", {},
     {"stabilisation": "dynamic"}),
    ("mps_stabilisationNone", "mpsFoam", "stabilisation none (collision off)",
     {}, {"stabilisation": "none"}),
    ("mps_wallLayers2", "mpsFoam", "wallLayers 2 (from 3)",
     {"constant/mpsProperties": {"wallLayers": 2}}, None),
    ("mps_gradientCorrected", "mpsFoam", "gradient corrected (from standard)",
     {}, {"gradient": "corrected"}),
    ("vof_base", "interFoam", "base: tutorial", {}, None),
    ("vof_nu0", "interFoam", "viscosity 0 (both phases)",
     {"constant/transportProperties": {"water/nu": 0, "air/nu": 0}}, None),
    ("vof_sigma0", "interFoam", "surface tension 0 (from 0.07 N/m)",
     {"constant/transportProperties": {"sigma": 0}}, None),
]
REPLICATES = (0.95, 1.05)
CONTROLS = {"mpsFoam": {"maxCo": 0.2, "maxDeltaT": 1e-3},
            "interFoam": {"maxCo": 0.5, "maxAlphaCo": 0.5}}
# (key, label): what a term must move to count
KEYS = (("peak", "largest wall peak (rho g H)"),
        ("peak_ma", "largest 1 ms wall peak (rho g H)"),
        ("force", "peak force on the probes (N/m)"),
        ("arrival", "wall arrival (s)"))


def all_variants():
    out = list(VARIANTS)
    for solver, base in CONTROLS.items():
        for f in REPLICATES:
            out.append(("%s_replicate%g" % ("mps" if solver == "mpsFoam"
                                            else "vof", f), solver,
                        "replicate: %s x %g" % (", ".join(base), f),
                        {"system/controlDict": {k: "%.6g" % (f*v)
                                                for k, v in base.items()}},
                        None))
    return out


def run(run_dir, jobs=1):
    prepared = []
    for folder, solver, _, changes, schemes in all_variants():
        if os.path.isfile(os.path.join(flumeRuns.case_dir(run_dir, solver,
                                                      folder=folder),
                                       "log." + solver)):
            continue
        case, env = flumeRuns.setup(run_dir, solver, DX, folder)
        for path, entries in changes.items():
            for key, value in entries.items():
                # top-level MPS entries by text (foamDictionary would drop
                # mpsProperties' #includeIfPresent "particleSpacing": those
                # runs were at 5 mm); VOF's phase entries with foamDictionary
                (foam_set if "/" in key else set_top_entry)(
                    os.path.join(case, path), key, value)
        if schemes:
            write_schemes(os.path.join(case, "constant",
                                             "mpsProperties"),
                                ("flumeTerms", folder, schemes, None))
        prepared.append((case, env))
    flumeRuns.run_pool(prepared, jobs)


def measure(run_dir):
    rows = {}
    for folder, solver, term, _, _ in all_variants():
        case = flumeRuns.case_dir(run_dir, solver, folder=folder)
        if not os.path.isdir(case):
            continue
        m = flumeRuns.measure_case(case, solver, DX)
        if m["status"] == "not run":
            continue
        r = dict(folder=folder, solver=solver, term=term, status=m["status"],
                 message=m["message"], cpu=m["cpu"], arrival=m["arrival"],
                 force=m["F_peak"], peak=np.nan, peak_ma=np.nan)
        if "peak" in m:
            r["profile"] = m["peak"]
            r["peak"] = float(np.max(m["peak"]))/flumeRuns.RHO_G_H
            r["peak_ma"] = float(np.max(m["peak_ma"]))/flumeRuns.RHO_G_H
        rows[folder] = r
    return rows


def profile_error(r, ref):
    """flumeRuns.profile_error of a finished run, NaN without one or a
    reference."""
    if ref is None or r["status"] != "ok" or "profile" not in r:
        return np.nan
    return flumeRuns.profile_error(r["profile"], ref["peak"])


def report(run_dir):
    """Markdown lines: the flume's term table and what the defaults drop."""
    rows = measure(run_dir)
    ref = flumeRuns.reference()
    L = ["## The seed flume at %g mm" % (1e3*DX), ""]
    if "mps_base" not in rows or "vof_base" not in rows:
        return L + ["Not run (`Allrun -flume` runs it: %d runs, ~45 min of "
                    "CPU)." % len(all_variants()), ""], []
    spread = {}
    for prefix in ("mps", "vof"):
        base = rows[prefix + "_base"]
        reps = [rows.get("%s_replicate%g" % (prefix, f)) for f in REPLICATES]
        reps = [r for r in reps if r and r["status"] == "ok"]
        spread[prefix] = {k: max([abs(r[k] - base[k]) for r in reps]
                                 or [np.nan]) for k, _ in KEYS}
    L += ["tutorials/*/breakingWaveStep at l0 = dx = %g mm, one term "
          "changed at a time; spread = the largest |delta| of the base's "
          "two replicates (%s x 0.95 and x 1.05): MPS %s; VOF %s. A term "
          "changes the answer when a delta passes the spread and %g %% of "
          "the base. CPU: the solver's ExecutionTime, one core per run (other "
          "runs shared the 2-core machine, so CPU differences under ~10 %% "
          "are not resolved)." % (
              1e3*DX, "the Courant limits",
              ", ".join("%s %s" % (lab.split(" (")[0], fmt(spread["mps"][k],
                                                           "%.3g"))
                        for k, lab in KEYS),
              ", ".join("%s %s" % (lab.split(" (")[0], fmt(spread["vof"][k],
                                                           "%.3g"))
                        for k, lab in KEYS), 100*REL_MIN), "",
          "Error: %s" % (
              "RMS over the probes of peak p - the reference's (rho g H), "
              "the reference being interFoam at %g mm from %s (largest "
              "peak %.2f rho g H, force %.0f N/m)."
              % (1e3*ref["dx"], os.path.relpath(flumeRuns.STUDY_RUN, VALIDATION),
                 float(np.max(ref["peak"]))/flumeRuns.RHO_G_H, ref["F_peak"])
              if ref is not None else
              "n/a (run validation/speedAccuracy/Allrun -flume for its "
              "reference)"), "",
          "| variant | status | largest peak | 1 ms peak | peak force (N/m) "
          "| arrival (s) | error vs reference | CPU (s) | delta CPU | "
          "verdict |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    drops = []
    for folder, solver, term, _, _ in all_variants():
        r = rows.get(folder)
        if r is None:
            continue
        prefix = "mps" if solver == "mpsFoam" else "vof"
        base = rows[prefix + "_base"]
        verdict = "-"
        if not (folder.endswith("_base") or "replicate" in folder):
            if r["status"] != "ok":
                verdict = "**run %s**: the term is needed" % r["status"]
            else:
                moved = [lab for k, lab in KEYS
                         if matters(r[k] - base[k], spread[prefix][k],
                                    base[k])]
                verdict = ("changes the %s" % ", the ".join(moved) if moved
                           else "no change beyond the spread")
                drops.append((prefix, term, not moved, r["cpu"]/base["cpu"]
                              - 1))

        def cell(k, spec):
            # a run that stopped has no impact to measure: what its probes
            # held before the stop is not one
            if r["status"] != "ok":
                return "n/a"
            d = "" if folder.endswith("_base") else " (%s)" % fmt(
                r[k] - base[k], "%+" + spec[1:])
            return fmt(r[k], spec) + d
        message = r["message"].split(" The last good state")[0]
        L.append("| %s %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |"
                 % ("MPS" if prefix == "mps" else "VOF", term,
                    r["status"] + (": " + message if message else ""),
                    cell("peak", "%.2f"), cell("peak_ma", "%.2f"),
                    cell("force", "%.0f"), cell("arrival", "%.3f"),
                    fmt(profile_error(r, ref), "%.2f"),
                    fmt(r["cpu"], "%.0f"),
                    fmt(100*(r["cpu"]/base["cpu"] - 1), "%+.0f %%"),
                    verdict))
    L.append("")
    return L, drops
