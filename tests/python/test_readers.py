"""The readers of both solvers' output on small fixture files (data/):
OpenFOAM probes, the lagrangian cloud, dictionaries, interFoam and mpsFoam
logs, and the case-level measures built on them."""

import numpy as np
import pytest

from mpsvalidation import cases, damBreakTank, foamio, gauges, reference


# ------------------------------------------------------------------ probes

def test_read_probes_of_an_interFoam_run_with_a_probe_outside_the_mesh(data):
    pts, t, v = foamio.read_probes(data("vofCase/postProcessing/floorAlpha/0/alpha.water"))
    assert pts.shape == (4, 3) and pts[3].tolist() == [0.7, 0.003, 0.005]
    assert t.tolist() == [0.0, 0.1, 0.2]
    assert v.shape == (3, 4)
    assert v[1, :3].tolist() == [1.0, 0.8, 0.2]
    assert np.isnan(v[:, 3]).all()               # "Not Found"


def test_read_probes_of_a_restarted_run(data):
    _, t, v = foamio.read_probes(data("vofCase/postProcessing/wallPressure/0/p"))
    # the restart's rows replace the first run's; the truncated last line is dropped
    assert t.tolist() == [0.1, 0.2, 0.3, 0.4]
    assert v[:, 0].tolist() == [10.0, 25.0, 35.0, 45.0]


def test_read_probes_of_a_vector_field(data):
    pts, t, v = foamio.read_probes(data("vofCase/postProcessing/wallPressure/0/U"))
    assert v.shape == (2, 2, 3)
    assert v[1, 1].tolist() == [10.0, 11.0, 12.0]


def test_read_probes_of_an_mpsFoam_run(data):
    pts, t, v = foamio.read_probes(data("mpsCase/postProcessing/wallPressure/0/p"))
    assert pts[:, 1].tolist() == [0.01, 0.02]
    assert v[2].tolist() == [50.0, 60.0]


# ------------------------------------------------------------------- cloud

def test_list_times(data):
    assert foamio.list_times(data("mpsCase")) == ["0", "0.05", "0.1"]
    assert foamio.list_times(data("mpsCase"), cloud="mpsCloud") == ["0", "0.1"]


def test_read_cloud(data):
    c = foamio.read_cloud(data("mpsCase"), "0.1")
    assert c["positions"].shape == (5, 3)
    assert c["positions"][1].tolist() == [0.11, 0.03, 0.005]
    assert c["celli"].tolist() == [0, 1, 2, 3, 4]
    assert c["kind"].dtype.kind == "i" and c["kind"].tolist() == [0, 0, 0, 1, 2]
    assert c["p"].tolist() == [100.0, 90.0, 10.0, 0.0, 0.0]
    assert c["U"].shape == (5, 3) and (c["U"][:, 0] == 1.0).all()   # N{value}
    assert "n" not in c                                                # not written
    only = foamio.read_cloud(data("mpsCase"), "0", fields=("kind",))
    assert sorted(only) == ["celli", "kind", "positions"]


def test_particle_counts(data):
    assert foamio.particle_counts(data("mpsCase")) == dict(fluid=3, wall=1, dummy=1, total=5)


# ------------------------------------------------------ dictionaries, logs

def test_read_entry(data):
    props = data("mpsCase/constant/mpsProperties")
    assert foamio.read_entry(props, "density") == 998.0
    assert foamio.read_entry(props, "cloudName") == "mpsCloud"
    # the #includeIfPresent of Allrun -coarse overrides the entry
    assert foamio.read_entry(props, "particleSpacing") == 0.04
    assert foamio.read_entry(props, "missing", 1.5) == 1.5
    with pytest.raises(KeyError):
        foamio.read_entry(props, "missing")
    # the first rho: water's
    assert foamio.read_entry(data("vofCase/constant/transportProperties"), "rho") == 1000.0


def test_execution_time_of_both_solvers(data):
    assert foamio.execution_time(data("mpsCase/log.mpsFoam")) == (0.5, 1.0)
    assert foamio.log_info(data("vofCase"), "interFoam") == (0.06, 1.0)
    assert foamio.log_info(data("logs/incomplete"), "interFoam") == (2.0, None)
    assert foamio.log_info(data("vofCase"), "mpsFoam") == (None, None)


def test_execution_time_adds_the_segments_of_a_restarted_log(tmp_path):
    # a run to t = 4.49 s and its restart appended: ExecutionTime falls
    # back, so the first segment's last value is added
    log = tmp_path / "log.mpsFoam"
    log.write_text("ExecutionTime = 10.5 s  ClockTime = 12 s\n"
                   "ExecutionTime = 2823.05 s  ClockTime = 7109 s\n"
                   "Reading cloud mpsCloud at time 4.487542\n"
                   "ExecutionTime = 2.28 s  ClockTime = 2 s\n"
                   "ExecutionTime = 2935.55 s  ClockTime = 3664 s\n")
    cpu, clock = foamio.execution_time(str(log))
    assert cpu == pytest.approx(2823.05 + 2935.55)
    assert clock == pytest.approx(7109 + 3664)


def test_read_probes_joins_a_restart(tmp_path):
    # the run wrote t = 0.1 ... 0.4 into NAME/0; restarted from t = 0.3 it
    # writes NAME/0.3, whose rows replace the first run's from 0.3 on
    head = "# Probe 0 (0.1 0 0.005)\n# Probe 1 (0.1 0.1 0.005)\n#  Time\n"
    for start, rows in (("0", [(0.1, 1, 2), (0.2, 3, 4), (0.3, 5, 6), (0.4, 7, 8)]),
                        ("0.3", [(0.3, 50, 60), (0.4, 70, 80), (0.5, 90, 100)])):
        folder = tmp_path / "postProcessing" / "bottomPressure" / start
        folder.mkdir(parents=True)
        (folder / "p").write_text(head + "".join("%g %g %g\n" % r for r in rows))
    pts, t, v = foamio.read_probes(str(tmp_path / "postProcessing" / "bottomPressure" / "0" / "p"))
    assert pts.shape == (2, 3)
    assert list(t) == [0.1, 0.2, 0.3, 0.4, 0.5]
    assert list(v[:, 0]) == [1, 3, 50, 70, 90]


def test_n_cells(data):
    assert foamio.n_cells(data("vofCase")) == 1600
    assert foamio.n_cells(data("mpsCase")) is None


@pytest.mark.parametrize("folder, solver, ok, status, words", [
    ("mpsCase", "mpsFoam", True, "ok", ""),
    ("logs/failed", "mpsFoam", False, "failed", "left through the wall"),
    ("logs/timedOut", "mpsFoam", False, "timed out", "time limit at t = 0.02 s"),
    ("logs/incomplete", "interFoam", False, "incomplete", "ends at t = 0.5 s"),
    ("vofCase", "mpsFoam", False, "not run", ""),
])
def test_run_status(data, folder, solver, ok, status, words):
    r = cases.run_status(data(folder), solver)
    assert (r["ok"], r["status"]) == (ok, status)
    assert words in r["message"]


def test_fatal_message():
    lines = ["x", "--> FOAM FATAL ERROR: (openfoam-1912)", "bad keyword", "",
             "    From somewhere", "after"]
    assert cases.fatal_message(lines) == "bad keyword"
    assert cases.fatal_message(["all well"]) is None
    # a FatalIOError's location names the run's copy of a file: left out
    io = ["--> FOAM FATAL IO ERROR: (openfoam-1912)", "particleSpacing 0.0125 leaves the water",
          "", "file: /work/run/case/constant/mpsProperties from line 41 to line 62.", "",
          "    From function void Foam::mpsScene::checkWaterThickness"]
    assert cases.fatal_message(io) == "particleSpacing 0.0125 leaves the water"


# --------------------------------------------------- measures on the cases

def test_dam_break_fronts(data):
    t, T, Z = damBreakTank.vof_front(data("vofCase"))
    assert t.tolist() == [0.0, 0.1, 0.2]
    assert (Z * damBreakTank.A).tolist() == pytest.approx([0.146, 0.292, 0.438])
    assert T == pytest.approx(t * np.sqrt(2 * 9.81 / 0.146))
    t, T, Z, l0 = damBreakTank.mps_front(data("mpsCase"))
    assert l0 == 0.04
    # the rightmost fluid particle with y < 2 l0, plus l0/2
    assert (Z * damBreakTank.A).tolist() == pytest.approx([0.05, 0.13])


def test_dam_break_wall_pressure_and_density(data):
    point, t, p = damBreakTank.wall_pressure(data("mpsCase"))
    assert point[1] == 0.01 and p.tolist() == [10.0, 30.0, 50.0]
    assert damBreakTank.density(data("mpsCase"), "mpsFoam") == 998.0
    assert damBreakTank.density(data("vofCase"), "interFoam") == 1000.0


def test_read_gauge(data):
    g = gauges.read_gauge(data("gaugeCase/postProcessing/gauge1/0/alpha.water"))
    assert (g.name, g.x, g.dy) == ("gauge1", 0.5, pytest.approx(0.01))
    assert g.y_bottom == pytest.approx(0.0)
    assert g.eta == pytest.approx([0.0, 0.02])


def test_reference_records_are_read_and_sorted():
    tb, pb = reference.buchner()
    assert len(tb) == len(pb) > 50 and (np.diff(tb) >= 0).all()
    T, Z = reference.martin_moyce()
    assert T[0] < T[-1] and Z.min() >= 1.0


def test_the_cloud_is_the_one_mpsProperties_names(tmp_path):
    constant = tmp_path / "case" / "constant"
    constant.mkdir(parents=True)
    props = constant / "mpsProperties"
    props.write_text("particleSpacing 0.01;\n")
    assert foamio.cloud_name(str(tmp_path / "case")) == "mpsCloud"   # mpsFoam's default
    props.write_text("particleSpacing 0.01;\ncloudName  tankCloud;  // renamed\n")
    assert foamio.cloud_name(str(tmp_path / "case")) == "tankCloud"
