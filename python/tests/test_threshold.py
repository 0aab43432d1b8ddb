"""Threshold queries and max_expansions: pqh.quality(points, threshold=q), quality_batch(...,
threshold=q), the result's above / threshold / stopped_by, and their bad input."""

import math
import pickle

import numpy as np
import pytest
from hypothesis import given, strategies as st

import pqh
import pqh.testing

AGREEMENT = 1e-9


def cross_polytope(d):
    """+-e_i: the facets lie at 1 / sqrt(d) from the origin."""
    return np.vstack([np.eye(d), -np.eye(d)])


@pytest.mark.parametrize("d", [2, 3, 6])
def test_either_side_of_the_cross_polytope(d):
    q = 1 / math.sqrt(d)
    above = pqh.quality(cross_polytope(d), threshold=0.5 * q)
    below = pqh.quality(cross_polytope(d), threshold=1.5 * q)
    assert above.above is True and above.lower_bound > 0.5 * q
    assert below.above is False and below.upper_bound <= 1.5 * q
    assert above.threshold == 0.5 * q
    assert above.to_dict()["above"] is True and below.to_dict()["threshold"] == 1.5 * q


def test_a_far_threshold_stops_early_and_says_so():
    points = pqh.sample_grasp("bar", contacts=4, edges=8, seed=3)
    full = pqh.quality(points)
    assert full.certified and full.force_closure
    query = pqh.quality(points, threshold=10 * full.quality)
    assert query.above is False
    assert query.stopped_by == "threshold"
    assert query.iterations < full.iterations
    assert query.lower_bound <= full.upper_bound and full.lower_bound <= query.upper_bound


def test_no_threshold_leaves_the_keys_out():
    result = pqh.quality(cross_polytope(3))
    assert result.above is None and result.stopped_by is None and math.isnan(result.threshold)
    assert "above" not in result.to_dict() and "threshold" not in result.to_dict()


def test_max_expansions_brackets_hold_the_answer():
    points = pqh.sample_grasp("bar", contacts=4, edges=8, seed=5)
    full = pqh.quality(points, algorithm="pqh-heap")
    for n in range(full.iterations):
        partial = pqh.quality(points, algorithm="pqh-heap", max_expansions=n)
        assert partial.stopped_by == "max_expansions"
        assert partial.lower_bound <= full.upper_bound and full.lower_bound <= partial.upper_bound


def test_batch_takes_one_threshold_for_every_set():
    sets = [pqh.sample_grasp("bar", contacts=4, edges=8, seed=seed) for seed in range(1, 21)]
    full = pqh.quality_batch(sets, threads=2)
    q = float(np.median([r.quality for r in full]))
    asked = pqh.quality_batch(sets, threads=2, threshold=q)
    for whole, query in zip(full, asked):
        if whole.lower_bound > q:
            assert query.above is True
        if whole.upper_bound <= q:
            assert query.above is False


def test_a_stopped_result_pickles_with_its_answer():
    result = pqh.quality(pqh.sample_grasp("bar", contacts=4, edges=8, seed=3), threshold=1.0)
    again = pickle.loads(pickle.dumps(result))
    assert again.above is result.above and again.stopped_by == result.stopped_by
    assert again.threshold == result.threshold


@pytest.mark.parametrize("bad", [math.inf, -math.inf, math.nan, "0.5", True, [0.1]])
def test_a_bad_threshold_is_a_value_error(bad):
    with pytest.raises(ValueError, match="threshold"):
        pqh.quality(cross_polytope(3), threshold=bad)


@pytest.mark.parametrize("bad", [-1, 0.5, True, "3"])
def test_a_bad_max_expansions_is_a_value_error(bad):
    with pytest.raises(ValueError, match="max_expansions"):
        pqh.quality(cross_polytope(3), max_expansions=bad)


def test_qhull_refuses_a_threshold():
    with pytest.raises(ValueError, match="core algorithm"):
        pqh.quality(cross_polytope(3), algorithm="qhull", threshold=0.1)


@given(pqh.testing.point_sets(d=4), st.sampled_from([0.0, 1e-6, -1e-6, 1e-2, -1e-2, 0.3, -0.3]))
def test_threshold_answers_match_the_exact_quality(points, move):
    exact = pqh.exact(points)
    s = float(np.abs(points).max())
    q = exact.quality + move * s
    result = pqh.quality(points, threshold=q)
    assert result.status in ("ok", "not_full_dimensional")
    ulps = 4 * np.finfo(float).eps * s
    assert result.lower_bound <= exact.quality + ulps and exact.quality - ulps <= result.upper_bound
    if result.above is True:
        assert exact.quality + ulps > q
    elif result.above is False:
        assert exact.quality - ulps <= q
    else:
        assert abs(exact.quality - q) <= AGREEMENT * s
