"""The helpers around the cases and the pictures, on known answers: which
written frame a snapshot shows, where the rendered picture lies in the
flume, paths as the reports print them, flume numbers from dictionaries."""

import os

import pytest

from mpsvalidation import cases, flumeCase, snapshots


def test_distinct_written_frames():
    written = [2.3, 2.35, 2.4, 2.45, 2.5, 2.55]
    # phases 2-4 all nearest to 2.45: each earlier one steps back a frame,
    # the last (the wall impact) keeps its nearest
    assert snapshots.distinct_written([2.429, 2.430, 2.432, 2.532], written) == \
        [2.35, 2.4, 2.45, 2.55]
    # far enough apart: the nearest each
    assert snapshots.distinct_written([2.31, 2.41, 2.52], written) == [2.3, 2.4, 2.5]
    # nothing earlier left: the nearest after all
    assert snapshots.distinct_written([0.0, 0.0], [1.0]) == [1.0, 1.0]


def test_view_extent_of_the_rendered_picture():
    view = dict(width=1600, height=420, xrange=(1.8, 3.0), yrange=(0.0, 0.45))
    x0, x1, y0, y1 = snapshots.view_extent(view)
    # half height 0.55 max(0.45, 1.2 * 420 / 800) = 0.3465, centred on the ranges
    assert (y0, y1) == pytest.approx((0.225 - 0.3465, 0.225 + 0.3465))
    assert (x1 - x0) / (y1 - y0) == pytest.approx(800 / 420)
    assert 0.5 * (x0 + x1) == pytest.approx(2.4)
    assert x0 < 1.8 and x1 > 3.0


def test_project_path():
    inside = os.path.join(cases.ROOT, "validation", "damBreak", "run", "x")
    assert cases.project_path(inside) == os.path.join("validation", "damBreak", "run", "x")
    assert cases.project_path("/elsewhere/case") == "/elsewhere/case"


def test_flume_entry_takes_the_first_dictionary_that_has_the_number(data):
    props = data("mpsCase", "constant", "mpsProperties")
    transport = data("vofCase", "constant", "transportProperties")
    assert flumeCase.flume_entry([data("missing"), props], "density") == 998.0
    assert flumeCase.flume_entry([transport, props], "rho") == 1000.0
    # a text value is no number: the next dictionary, then the default
    assert flumeCase.flume_entry([props], "cloudName", 7.0) == 7.0
    assert flumeCase.gravity(data("mpsCase")) == 9.81      # no constant/g


def test_largest_jet():
    import numpy as np
    from mpsvalidation.pointClusters import clusters, largest_jet
    # a 3-point group in one column, a 4-point group over two columns, a lone point
    x = np.array([0.0, 0.0, 0.0, 1.0, 1.1, 1.0, 1.1, 5.0])
    y = np.array([0.0, 0.1, 0.2, 0.0, 0.0, 0.1, 0.1, 5.0])
    column = np.array([0, 0, 0, 10, 11, 10, 11, 50])
    assert sorted(map(sorted, clusters(x, y, 0.15))) == [[0, 1, 2], [3, 4, 5, 6], [7]]
    everything = np.arange(len(x))
    assert sorted(largest_jet(x, y, everything, column, 0.15, 3, 2)) == [3, 4, 5, 6]
    assert list(largest_jet(x, y, everything, column, 0.15, 5, 1)) == []
    # only the candidates count: without point 6 the two-column group has 3
    some = np.array([0, 1, 2, 3, 4, 5])
    assert sorted(largest_jet(x, y, some, column, 0.15, 3, 1)) in ([0, 1, 2], [3, 4, 5])


def test_set_top_entry_keeps_the_includes(tmp_path):
    """A size study's spacing override stays in force: the entry is set by
    text, the #includeIfPresent line and the rest of the file kept (with
    foamDictionary -set the modelTerms flume's viscosity and wall-layer
    variants lost it and ran at 5 mm instead of 10)."""
    path = tmp_path / "mpsProperties"
    path.write_text('particleSpacing 0.005;\n#includeIfPresent "particleSpacing"\n'
                    "viscosity       1e-06;\nstabilisation { type collision; }\n")
    cases.set_top_entry(str(path), "viscosity", 0)
    cases.set_top_entry(str(path), "wallLayers", 2)
    text = path.read_text()
    assert '#includeIfPresent "particleSpacing"' in text
    assert "viscosity       0;" in text and "1e-06" not in text
    assert text.rstrip().endswith("wallLayers 2;")
    assert "stabilisation { type collision; }" in text


def test_set_top_entry_without_add_refuses_a_missing_entry(tmp_path):
    """stabilityMap's higher waves set flumeParameters' waveHeight: a file
    without one stops the study rather than getting one added."""
    path = tmp_path / "flumeParameters"
    path.write_text("depth 0.13;\nwaveHeight 0.09;\n")
    cases.set_top_entry(str(path), "waveHeight", "0.107", add=False)
    assert path.read_text() == "depth 0.13;\nwaveHeight 0.107;\n"
    with pytest.raises(SystemExit):
        cases.set_top_entry(str(path), "gauge1", "0.5", add=False)
