"""Grasp wrench sets: by hand for single contacts, and bit for bit against `pqh grasp`."""

import subprocess

import numpy as np
import pytest

import pqh
from conftest import CLI


def read_qhull(text):
    lines = [line for line in text.splitlines() if line.strip()]
    d, n = int(lines[0].split()[0]), int(lines[1])
    rows = np.array([[float(x) for x in line.split()] for line in lines[2:]], dtype=np.float64)
    assert rows.shape == (n, d)
    return rows


CLI_CASES = [
    ("bar", 4, 8, 0.5, 1, "union"),
    ("bar", 4, 32, 0.5, 7, "union"),
    ("box", 5, 7, 0.3, 42, "union"),
    ("cylinder", 3, 16, 0.8, 2**63 + 5, "union"),
    ("sphere", 6, 3, 0.05, 0, "union"),
    ("box", 3, 4, 0.5, 9, "minkowski"),
]


@pytest.mark.parametrize("object,contacts,edges,friction,seed,wrench_set", CLI_CASES)
def test_sample_grasp_gives_the_wrenches_pqh_grasp_prints(object, contacts, edges, friction, seed, wrench_set):
    command = [str(CLI), "grasp", "--object", object, "--contacts", str(contacts), "--edges", str(edges),
               "--friction", repr(friction), "--seed", str(seed), "--wrench-set", wrench_set]
    printed = read_qhull(subprocess.run(command, capture_output=True, text=True, check=True).stdout)
    mine = pqh.sample_grasp(object=object, contacts=contacts, edges=edges, friction=friction, seed=seed,
                            wrench_set=wrench_set)
    assert mine.dtype == np.float64 and mine.shape == printed.shape
    expected_rows = contacts * edges if wrench_set == "union" else edges**contacts
    assert mine.shape == (expected_rows, 6)
    assert np.array_equal(mine, printed)  # 17 significant digits read back bit for bit


def test_sample_contacts_and_grasp_wrenches_rebuild_the_sample():
    positions, normals = pqh.sample_contacts("cylinder", 5, seed=3)
    assert positions.shape == normals.shape == (5, 3)
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0)
    again = pqh.grasp_wrenches(positions, normals, friction=0.7, edges=6)
    assert np.array_equal(again, pqh.sample_grasp("cylinder", 5, edges=6, friction=0.7, seed=3))


def test_one_frictionless_contact_pushes_along_its_normal_with_the_cross_product_torque():
    wrench = pqh.grasp_wrenches([1.0, 0.0, 0.0], [0.0, 0.0, 5.0], model="frictionless", torque_scale=2.0)
    # f = n / |n| = (0, 0, 1); p x f = (1, 0, 0) x (0, 0, 1) = (0, -1, 0), divided by 2.
    assert np.array_equal(wrench, [[0.0, 0.0, 1.0, 0.0, -0.5, 0.0]])


def test_hard_contact_edges_lie_on_the_friction_cone():
    mu, k = 0.4, 12
    wrenches = pqh.grasp_wrenches([[0.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]], friction=mu, edges=k)
    assert wrenches.shape == (k, 6)
    forces = wrenches[:, :3]
    assert np.allclose(forces[:, 1], 1.0)  # the normal component
    assert np.allclose(np.hypot(forces[:, 0], forces[:, 2]), mu)  # the tangential one, mu
    assert np.array_equal(wrenches[:, 3:], np.zeros((k, 3)))  # at the torque origin
    angles = np.sort(np.mod(np.arctan2(forces[:, 2], forces[:, 0]), 2 * np.pi))
    assert np.allclose(np.diff(angles), 2 * np.pi / k)  # evenly spaced


def test_soft_contacts_add_torsion_about_the_normal_and_minkowski_sums_contacts():
    normal = [0.0, 0.0, 1.0]
    hard = pqh.grasp_wrenches([0.0, 0.0, 0.0], normal, friction=0.5, edges=4)
    soft = pqh.grasp_wrenches([0.0, 0.0, 0.0], normal, friction=0.5, edges=4, model="soft", torsion=0.25)
    assert soft.shape == (8, 6)
    assert np.array_equal(soft[0::2, :3], hard[:, :3]) and np.array_equal(soft[1::2, :3], hard[:, :3])
    assert np.allclose(soft[0::2, 3:], [0.0, 0.0, 0.25]) and np.allclose(soft[1::2, 3:], [0.0, 0.0, -0.25])
    positions = [[0.1, 0.0, 0.0], [-0.1, 0.0, 0.0]]
    normals = [[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
    union = pqh.grasp_wrenches(positions, normals, edges=3)
    minkowski = pqh.grasp_wrenches(positions, normals, edges=3, wrench_set="minkowski")
    assert union.shape == (6, 6) and minkowski.shape == (9, 6)
    sums = {tuple(np.round(a + b, 12)) for a in union[:3] for b in union[3:]}
    assert {tuple(np.round(row, 12)) for row in minkowski} == sums


def test_a_bar_grasp_quality_agrees_with_the_exact_oracle():
    for seed in range(1, 6):
        wrenches = pqh.sample_grasp("bar", 4, edges=8, seed=seed)
        verdict = pqh.check(wrenches)
        assert verdict.agree, (seed, verdict.findings)
