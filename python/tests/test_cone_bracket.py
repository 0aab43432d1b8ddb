"""pqh.cone_bracket: the true friction cones' quality between the inscribed and circumscribed pyramids,
against `pqh grasp --cone-bracket`, the exact oracle and bad input."""

import json
import math
import subprocess

import numpy as np
import pytest
from hypothesis import given, note
from hypothesis import strategies as st

import pqh
import pqh.testing as pt
from conftest import CLI

# 4-contact bar grasps (pqh grasp --object bar --contacts 4 --seed S) for these seeds.
SEEDS = range(1, 21)


def bracket_of(seed, edges, **options):
    positions, normals = pqh.sample_contacts("bar", 4, seed=seed)
    return pqh.cone_bracket(positions, normals, edges=edges, **options)


def force_closure_seeds():
    """Seeds whose 4-edge inscribed pyramid is proved force closure (so every finer 2^j one is)."""
    return [seed for seed in SEEDS if bracket_of(seed, 4).inscribed["lower_bound"] > 0]


@pytest.mark.parametrize("seed", [1, 2, 10])
def test_cone_bracket_gives_the_numbers_pqh_grasp_prints(seed):
    command = [str(CLI), "grasp", "--object", "bar", "--contacts", "4", "--edges", "8", "--seed", str(seed),
               "--cone-bracket"]
    printed = json.loads(subprocess.run(command, capture_output=True, text=True, check=True).stdout)
    mine = bracket_of(seed, 8)
    for key in ("true_cone_lower", "true_cone_upper", "certified", "edges", "friction"):
        assert getattr(mine, key) == printed[key], key
    for end in ("inscribed", "circumscribed"):
        for key in ("quality", "lower_bound", "upper_bound", "certified", "friction", "status"):
            assert getattr(mine, end)[key] == printed[end][key], (end, key)


def test_inscribed_end_is_the_quality_of_the_grasp_as_given():
    positions, normals = pqh.sample_contacts("bar", 4, seed=3)
    bracket = pqh.cone_bracket(positions, normals, friction=0.4, edges=6)
    own = pqh.quality(pqh.grasp_wrenches(positions, normals, friction=0.4, edges=6))
    assert bracket.inscribed["quality"] == own.quality
    assert bracket.true_cone_lower == own.lower_bound
    assert bracket.circumscribed["friction"] == pytest.approx(0.4 / math.cos(math.pi / 6), rel=1e-15)
    assert bracket.true_cone_lower <= bracket.inscribed["quality"] <= bracket.circumscribed["quality"]
    assert bracket.circumscribed["quality"] <= bracket.true_cone_upper
    assert bracket.certified is True
    assert set(bracket.to_dict()) >= {"true_cone_lower", "true_cone_upper", "certified", "inscribed",
                                      "circumscribed", "edges", "friction"}


def test_the_exact_quality_of_finer_pyramids_respects_the_bracket():
    seeds = force_closure_seeds()
    assert len(seeds) >= 2
    outside = [seed for seed in SEEDS if seed not in seeds][:1]
    for seed in seeds[:2] + outside:
        bracket = bracket_of(seed, 4)
        positions, normals = pqh.sample_contacts("bar", 4, seed=seed)
        fine = pqh.exact(pqh.grasp_wrenches(positions, normals, edges=16)).quality
        fine_outer = pqh.exact(pqh.grasp_wrenches(positions, normals, edges=16,
                                                  friction=0.5 / math.cos(math.pi / 16))).quality
        assert bracket.true_cone_lower <= fine <= bracket.true_cone_upper, seed
        assert bracket.true_cone_lower <= fine_outer, seed  # W+_16 holds the cones, which hold W-_4


@given(pt.grasps(contacts=(2, 4), edges=(3, 5)), st.sampled_from(["hard", "soft"]))
def test_random_grasps_bracket_the_exact_quality_of_the_doubled_pyramids(spec, model):
    # The 2k-edge inscribed pyramid holds the k-edge one (same theta_j) and lies in the cones, so its
    # exact Q lies in the k-edge bracket. The 2k-edge circumscribed one holds the cones, so its Q is
    # at least the bracket's lower end; it need not be below the upper end (the circumscribed
    # pyramids are not nested: the 2k-gon's vertices halfway between the k-gon's lie outside it).
    positions, normals = pqh.sample_contacts(spec.object, spec.contacts, seed=spec.seed)
    common = dict(friction=spec.friction, model=model, torsion=0.05)
    bracket = pqh.cone_bracket(positions, normals, edges=spec.edges, **common)
    fine = 2 * spec.edges
    inner = pqh.exact(pqh.grasp_wrenches(positions, normals, edges=fine, **common)).quality
    outer_friction = spec.friction / math.cos(math.pi / fine)
    outer = pqh.exact(pqh.grasp_wrenches(positions, normals, edges=fine, friction=outer_friction, model=model,
                                         torsion=0.05)).quality
    note(f"{spec}, {model}: [{bracket.true_cone_lower}, {bracket.true_cone_upper}], exact {inner}, {outer}")
    assert bracket.true_cone_lower <= inner <= bracket.true_cone_upper
    assert bracket.true_cone_lower <= outer


def test_width_falls_as_the_number_of_edges_grows():
    for seed in force_closure_seeds():
        widths = [bracket_of(seed, k).true_cone_upper - bracket_of(seed, k).true_cone_lower for k in (4, 16, 64)]
        assert widths[0] > widths[1] > widths[2] > 0, (seed, widths)


def test_frictionless_contacts_collapse_the_bracket():
    positions, normals = pqh.sample_contacts("box", 8, seed=2)
    bracket = pqh.cone_bracket(positions, normals, model="frictionless")
    assert bracket.inscribed == bracket.circumscribed
    assert bracket.true_cone_lower == bracket.inscribed["lower_bound"]
    assert bracket.true_cone_upper == bracket.inscribed["upper_bound"]


def test_soft_and_minkowski_grasps_are_bracketed():
    positions, normals = pqh.sample_contacts("bar", 3, seed=4)
    soft = pqh.cone_bracket(positions, normals, edges=4, model="soft", torsion=0.05)
    assert soft.true_cone_lower <= soft.true_cone_upper and soft.status == "ok"
    minkowski = pqh.cone_bracket(positions, normals, edges=4, wrench_set="minkowski")
    assert minkowski.true_cone_lower <= minkowski.true_cone_upper and minkowski.status == "ok"
    assert minkowski.inscribed["quality"] == pqh.quality(
        pqh.grasp_wrenches(positions, normals, edges=4, wrench_set="minkowski")).quality


@pytest.mark.parametrize("arguments,message", [
    (dict(positions=[[0, 0, 0]], normals=[[0, 0, 0]]), "contacts[0].normal: zero normal"),
    (dict(positions=[[0, 0, 0]], normals=[[0, 0, 1]], edges=2), "edges: k must be >= 3"),
    (dict(positions=[[0, 0, 0]], normals=[[0, 0, 1]], friction=-1), "friction: mu must be finite and >= 0"),
    (dict(positions=[[0, 0, 0]], normals=[[0, 0, 1]], friction=1.7e308, edges=3),
     "friction: the circumscribed pyramid's mu / cos(pi/k) overflows a double"),
    (dict(positions=[[0, 0, 2]], normals=[[0, 0, 1]], friction=np.finfo(float).max * 0.375, edges=3),
     "circumscribed pyramid (friction "),
    (dict(positions=[[0, 0, 0]], normals=[[0, 0, 1]], model="sticky"), "model: 'sticky' is not"),
    (dict(positions=[[0, 0, 0]], normals=[[0, 0, 1], [0, 1, 0]]), "normals: expected shape"),
    (dict(positions=[[0, 0, 0]], normals=[[0, 0, 1]], algorithm="qhull"), "qhull is the peer"),
    (dict(positions=[[0, 0, 0]], normals=[[0, 0, 1]], algorithm="fastest"), "unknown algorithm 'fastest'"),
])
def test_bad_input_raises_value_error(arguments, message):
    with pytest.raises(ValueError) as error:
        pqh.cone_bracket(**arguments)
    assert message in str(error.value)
