"""Every class of bad input raises ValueError with a one-line message, from every entry point."""

import fractions

import numpy as np
import pytest

import pqh

GOOD = np.random.default_rng(11).uniform(-1, 1, (20, 4))


def with_value(row, column, value):
    points = GOOD.copy()
    points[row, column] = value
    return points


# (name, input, the message or a part of it). Messages from the core keep its wording (rows are
# "point j", columns "coordinate i + 1").
BAD_POINTS = [
    ("nan", with_value(3, 1, np.nan), "point 3, coordinate 2: NaN is not allowed"),
    ("inf", with_value(0, 0, np.inf), "point 0, coordinate 1: Inf is not allowed"),
    ("minus-inf", with_value(19, 3, -np.inf), "point 19, coordinate 4: Inf is not allowed"),
    ("empty-rows", np.zeros((0, 4)), "empty input: no points"),
    ("empty-list", [], "expected a 2-D array of shape (n, d)"),
    ("dimension-1", np.zeros((5, 1)), "dimension 1 is outside 2..8"),
    ("dimension-9", np.zeros((12, 9)), "dimension 9 is outside 2..8"),
    ("dimension-0", np.zeros((3, 0)), "dimension 0 is outside 2..8"),
    ("one-dimensional", np.arange(6.0), "expected a 2-D array of shape (n, d), one point a row, got shape (6,)"),
    ("three-dimensional", np.zeros((2, 5, 3)), "got shape (2, 5, 3)"),
    ("scalar", 3.0, "got shape ()"),
    ("ragged", [[0.0, 1.0], [1.0]], "not an array of numbers"),
    ("huge-integers", [[10**400, 0], [0, 1], [1, 0]], "does not convert to float64"),
    # numpy converts None to NaN, which the core then refuses.
    ("object-none", np.array([[None, 1.0], [0.0, 1.0], [1.0, 0.0]], dtype=object), "point 0, coordinate 1: NaN is not allowed"),
    ("object-text", np.array([["a", 1.0], [0.0, 1.0], [1.0, 0.0]], dtype=object), "does not convert to float64"),
    ("strings", np.array([["0", "1"], ["1", "0"], ["1", "1"]]), "dtype <U1 is not a real number type"),
    ("complex", GOOD.astype(complex), "dtype complex128 is not a real number type"),
    ("bool", GOOD > 0, "dtype bool is not a real number type"),
    ("datetime", np.zeros((3, 2), dtype="datetime64[s]"), "is not a real number type"),
]


def one_line(error):
    text = str(error.value)
    assert "\n" not in text and text
    return text


@pytest.mark.parametrize("name,points,message", BAD_POINTS, ids=[case[0] for case in BAD_POINTS])
@pytest.mark.parametrize("entry", ["quality", "exact", "check", "batch-list", "batch-list-first"])
def test_bad_points_raise_value_error_with_the_message(entry, name, points, message):
    with pytest.raises(ValueError) as error:
        if entry == "quality":
            pqh.quality(points)
        elif entry == "exact":
            pqh.exact(points)
        elif entry == "check":
            pqh.check(points)
        elif entry == "batch-list":
            pqh.quality_batch([GOOD, GOOD, points])
        else:
            pqh.quality_batch([points], threads=1)
    text = one_line(error)
    assert message in text
    if entry == "batch-list":
        assert text.startswith("set 2")
    if entry == "batch-list-first":
        assert text.startswith("set 0")


def test_bad_sets_in_a_stacked_array_are_named():
    stack = np.zeros((4, 6, 3))
    stack[2, 5, 1] = np.nan
    with pytest.raises(ValueError, match=r"^set 2: point 5, coordinate 2: NaN is not allowed$"):
        pqh.quality_batch(stack)
    with pytest.raises(ValueError, match=r"dimension 9 is outside 2\.\.8"):
        pqh.quality_batch(np.zeros((2, 10, 9)))
    with pytest.raises(ValueError, match=r"empty input: no points"):
        pqh.quality_batch(np.zeros((2, 0, 3)))
    with pytest.raises(ValueError, match=r"dtype complex128"):
        pqh.quality_batch(np.zeros((2, 4, 3), dtype=complex))


@pytest.mark.parametrize("sets", [5, None, 2.5])
def test_batch_needs_a_sequence(sets):
    with pytest.raises(ValueError, match="sets: expected a sequence"):
        pqh.quality_batch(sets)


@pytest.mark.parametrize("threads,message", [(-1, "outside 0..4096"), (10**6, "outside 0..4096"),
                                             (1.5, "expected an integer"), ("2", "expected an integer"),
                                             (True, "expected an integer")])
def test_batch_threads_must_be_a_count(threads, message):
    with pytest.raises(ValueError, match=message):
        pqh.quality_batch([GOOD], threads=threads)


@pytest.mark.parametrize("algorithm,message", [("hull", "unknown algorithm 'hull'"), ("PQH", "unknown algorithm"),
                                               (3, "algorithm: expected a name"), (b"pqh", "expected a name")])
@pytest.mark.parametrize("entry", ["quality", "check", "batch"])
def test_unknown_algorithms_are_refused(entry, algorithm, message):
    with pytest.raises(ValueError, match=message):
        if entry == "quality":
            pqh.quality(GOOD, algorithm)
        elif entry == "check":
            pqh.check(GOOD, algorithm)
        else:
            pqh.quality_batch([GOOD], algorithm)


CONTACT = dict(positions=[[0.5, 0.0, 0.0], [-0.5, 0.0, 0.0]], normals=[[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])

BAD_GRASPS = [
    ("zero-normal", dict(normals=[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]), "zero normal"),
    ("nan-position", dict(positions=[[np.nan, 0.0, 0.0], [-0.5, 0.0, 0.0]]), "not finite"),
    ("inf-normal", dict(normals=[[np.inf, 0.0, 0.0], [1.0, 0.0, 0.0]]), "not finite"),
    ("negative-friction", dict(friction=-0.1), "friction: mu must be finite and >= 0"),
    ("nan-friction", dict(friction=float("nan")), "friction: mu must be finite and >= 0"),
    ("two-edges", dict(edges=2), "edges: k must be >= 3"),
    ("too-many-edges", dict(edges=5000), "exceeds the limit"),
    ("float-edges", dict(edges=8.0), "edges: expected an integer"),
    ("zero-torque-scale", dict(torque_scale=0.0), "torque_scale: must be finite and > 0"),
    ("negative-torsion", dict(model="soft", torsion=-1.0), "torsion: must be finite and >= 0"),
    ("unknown-model", dict(model="sticky"), "model: 'sticky' is not hard, frictionless or soft"),
    ("unknown-wrench-set", dict(wrench_set="sum"), "wrench_set: 'sum' is not union or minkowski"),
    ("minkowski-too-big", dict(positions=np.zeros((8, 3)), normals=np.tile([0.0, 0.0, 1.0], (8, 1)),
                               edges=64, wrench_set="minkowski"), "minkowski needs"),
    ("mismatched-shapes", dict(normals=[[1.0, 0.0, 0.0]]), "one per position"),
    ("two-coordinates", dict(positions=[[0.0, 0.0], [1.0, 0.0]], normals=[[1.0, 0.0], [0.0, 1.0]]),
     "positions: expected shape (c, 3)"),
    ("no-contacts", dict(positions=np.zeros((0, 3)), normals=np.zeros((0, 3))), "at least one contact"),
    ("text-friction", dict(friction="high"), "friction: expected a number"),
    ("object-positions", dict(positions=[["x", 0, 0], [0, 0, 0]]), "is not a real number type"),
]


@pytest.mark.parametrize("name,change,message", BAD_GRASPS, ids=[case[0] for case in BAD_GRASPS])
def test_bad_grasps_raise_value_error_with_the_message(name, change, message):
    with pytest.raises(ValueError) as error:
        pqh.grasp_wrenches(**(CONTACT | change))
    assert message in one_line(error)


BAD_SAMPLES = [
    ("teapot", dict(object="teapot"), "object: 'teapot' is not bar, box, cylinder or sphere"),
    ("no-contacts", dict(contacts=0), "contacts: 0 is outside 1..65536"),
    ("negative-seed", dict(seed=-1), "seed: -1 is outside 0..18446744073709551615"),
    ("huge-seed", dict(seed=2**64), "seed: 18446744073709551616 is outside"),
    ("float-seed", dict(seed=1.0), "seed: expected an integer"),
    ("two-edges", dict(edges=2), "edges: k must be >= 3"),
    ("negative-friction", dict(friction=-1), "friction: mu must be finite and >= 0"),
    ("unknown-wrench-set", dict(wrench_set="W3"), "wrench_set: 'W3' is not union or minkowski"),
    ("fraction-contacts", dict(contacts=fractions.Fraction(4)), "contacts: expected an integer"),
]


@pytest.mark.parametrize("name,change,message", BAD_SAMPLES, ids=[case[0] for case in BAD_SAMPLES])
def test_bad_samples_raise_value_error_with_the_message(name, change, message):
    with pytest.raises(ValueError) as error:
        pqh.sample_grasp(**change)
    assert message in one_line(error)
