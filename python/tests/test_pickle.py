"""Results and errors pickle, so pqh works in multiprocessing (and Dask or Ray) workers."""

import multiprocessing
import pickle

import numpy as np
import pytest

import pqh
from conftest import comparable


def sets():
    rng = np.random.default_rng(21)
    return [rng.uniform(-1, 1, (30, 4)) + shift for shift in (0.0, 0.9, 3.0)]


def same_result(a, b, drop=()):
    assert type(a) is type(b) is pqh.Result
    assert comparable(a.to_dict(), drop) == comparable(b.to_dict(), drop)
    for name in ("nearest_facet", "nearest_normal", "witness_indices", "witness_weights", "skipped_points", "coned_dents"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    assert a.nearest_offset == b.nearest_offset and a.message == b.message
    assert repr(a) == repr(b)


@pytest.mark.parametrize("protocol", [2, pickle.HIGHEST_PROTOCOL])
def test_results_survive_pickling(protocol):
    for points in sets():
        for algorithm in ("pqh-fast", "quickhull"):
            result = pqh.quality(points, algorithm)
            same_result(pickle.loads(pickle.dumps(result, protocol)), result)
    flat = pqh.quality(np.zeros((4, 3)))
    assert flat.status == "not_full_dimensional"
    same_result(pickle.loads(pickle.dumps(flat, protocol)), flat)


def test_exact_and_check_results_survive_pickling():
    points = sets()[1]
    exact = pqh.exact(points)
    assert pickle.loads(pickle.dumps(exact)) == exact
    verdict = pqh.check(points)
    copy = pickle.loads(pickle.dumps(verdict))
    assert copy.agree == verdict.agree and copy.exact == verdict.exact and copy.findings == verdict.findings
    same_result(copy.core, verdict.core)


def test_a_corrupt_pickle_state_is_refused():
    with pytest.raises((ValueError, TypeError)):
        pqh.Result.__new__(pqh.Result).__setstate__((99,))


def test_errors_survive_pickling():
    with pytest.raises(ValueError) as error:
        pqh.quality([[np.nan, 0.0], [1.0, 1.0], [0.0, 1.0]])
    copy = pickle.loads(pickle.dumps(error.value))
    assert type(copy) is ValueError and str(copy) == str(error.value) == "point 0, coordinate 1: NaN is not allowed"


def quality_in_worker(points):
    return pqh.quality(points)


def test_a_process_pool_returns_the_same_results_and_raises_the_same_errors():
    inputs = sets()
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        remote = pool.map(quality_in_worker, inputs)
        for mine, theirs in zip((pqh.quality(points) for points in inputs), remote):
            same_result(theirs, mine, drop=("seconds",))  # another run: another time
        with pytest.raises(ValueError, match="empty input: no points"):
            pool.apply(quality_in_worker, (np.zeros((0, 3)),))
