"""The disturbed start of a tank at rest (mpsvalidation.perturbedStart) on
the fixture cloud: which particles move, by how much, and what the cloud
is then read by."""

import math
import os
import shutil

import numpy as np
import pytest

from mpsvalidation import foamio, perturbedStart


def cloud_copy(data, tmp_path):
    case = str(tmp_path / "case")
    shutil.copytree(data("mpsCase"), case)
    cloud = os.path.join(case, "0.1", "lagrangian", "mpsCloud")
    properties = os.path.join(case, "0.1", "uniform", "lagrangian", "mpsCloud")
    os.makedirs(properties)
    with open(os.path.join(properties, "cloudProperties"), "w") as f:
        f.write("FoamFile { format ascii; class dictionary; object cloudProperties; }\n"
                "geometry coordinates;\n")
    with open(os.path.join(cloud, "coordinates"), "w") as f:
        f.write("barycentric coordinates that no longer match\n")
    return case, cloud


def test_every_fluid_particle_moves_by_the_amplitude_and_no_other(data, tmp_path):
    case, cloud = cloud_copy(data, tmp_path)
    before = foamio.read_cloud(case, "0.1")["positions"]
    moved = perturbedStart.perturb_cloud(cloud, 0.01, 0.02)
    after = foamio.read_cloud(case, "0.1")["positions"]
    distance = np.hypot(*(after - before)[:, :2].T)
    # kinds 0 0 0 1 2: the three fluid particles move 0.01 l0 = 2e-4 m
    assert moved == 3
    assert distance[:3] == pytest.approx([2e-4] * 3, rel=1e-8)
    assert distance[3:].tolist() == [0.0, 0.0]
    assert (after[:, 2] == before[:, 2]).all()
    assert foamio.read_cloud(case, "0.1")["celli"].tolist() == [0, 1, 2, 3, 4]
    # read by positions from now on
    assert not os.path.exists(os.path.join(cloud, "coordinates"))
    with open(os.path.join(case, "0.1", "uniform", "lagrangian", "mpsCloud", "cloudProperties")) as f:
        assert "geometry positions;" in f.read()


def test_the_same_seed_moves_the_same_way_and_below_leaves_the_top(data, tmp_path):
    case, cloud = cloud_copy(data, tmp_path)
    other, other_cloud = cloud_copy(data, tmp_path / "other")
    perturbedStart.perturb_cloud(cloud, 0.05, 0.02)
    perturbedStart.perturb_cloud(other_cloud, 0.05, 0.02)
    assert (foamio.read_cloud(case, "0.1")["positions"]
            == foamio.read_cloud(other, "0.1")["positions"]).all()
    third, third_cloud = cloud_copy(data, tmp_path / "third")
    before = foamio.read_cloud(third, "0.1")["positions"]
    # fluid particles at y = 0.01, 0.03 and 0.1 m: below 0.05 m two move
    assert perturbedStart.perturb_cloud(third_cloud, 0.05, 0.02, below=0.05) == 2
    after = foamio.read_cloud(third, "0.1")["positions"]
    assert (after[2] == before[2]).all()
    assert math.hypot(*(after[1] - before[1])[:2]) == pytest.approx(1e-3, rel=1e-8)
