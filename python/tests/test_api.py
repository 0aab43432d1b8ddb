"""pqh.quality, quality_batch, exact and check on sets whose answers are known."""

import fractions
import json
import subprocess
import sys
import threading

import numpy as np
import pytest

import pqh
from conftest import CLI, comparable

# DESIGN.md's agreement rule: |quality - exact| <= 1e-9 s, s = max |p_ij|.
AGREEMENT = 1e-9


def square(shift=(0.0, 0.0)):
    """The corners of [-1, 1]^2, moved by shift."""
    return np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]]) + np.array(shift)


def cube_set(seed, n=100, d=6):
    return np.random.default_rng(seed).uniform(-1, 1, (n, d))


def write_qhull(points):
    rows = "\n".join(" ".join(repr(float(x)) for x in row) for row in points)
    return f"{points.shape[1]}\n{points.shape[0]}\n{rows}\n"


def test_the_readme_line_gives_force_closure_with_the_default_algorithm():
    points = np.random.default_rng(1).uniform(-1, 1, (100, 6))
    result = pqh.quality(points)
    assert result.status == "ok"
    assert result.algorithm == pqh.DEFAULT_ALGORITHM == "pqh-fast"
    assert result.force_closure and result.quality > 0
    exact = pqh.exact(points)
    assert exact.force_closure
    assert abs(result.quality - exact.quality) <= max(result.error_bound, AGREEMENT * np.abs(points).max())
    assert "pqh.Result(quality=" in repr(result) and "force_closure=True" in repr(result)


def test_the_square_has_quality_one_and_its_shift_minus_two():
    inside = pqh.quality(square())
    assert inside.quality == pytest.approx(1.0, abs=1e-15) and inside.force_closure
    assert sorted(inside.nearest_facet.tolist()) in ([0, 1], [1, 2], [2, 3], [0, 3])
    outside = pqh.quality(square((3.0, 0.0)))
    assert outside.quality == pytest.approx(-2.0, abs=1e-15) and not outside.force_closure
    # The witness: the min-norm point, a convex combination of rows.
    assert isinstance(outside.witness_indices, np.ndarray) and outside.witness_indices.dtype == np.int64
    weights = outside.witness_weights
    assert weights.sum() == pytest.approx(1.0) and (weights >= 0).all()
    witness = weights @ square((3.0, 0.0))[outside.witness_indices]
    assert np.linalg.norm(witness) == pytest.approx(2.0)


def test_the_attributes_are_the_json_keys_of_pqh_quality():
    points = cube_set(2, 40, 5)
    for algorithm in ("pqh-fast", "quickhull"):
        line = subprocess.run([str(CLI), "quality", "--algorithm", algorithm, "-"], input=write_qhull(points),
                              capture_output=True, text=True, check=True).stdout
        cli = json.loads(line)
        mine = pqh.quality(points, algorithm).to_dict()
        assert set(mine) == set(cli)
        for key, value in cli.items():
            if key == "seconds":
                continue
            if value is None:  # JSON has no Inf or NaN: nlohmann::json writes them as null
                assert not np.isfinite(mine[key]), key
                continue
            assert mine[key] == value, key
            attribute = getattr(pqh.quality(points, algorithm), key)
            if isinstance(attribute, np.ndarray):
                assert attribute.tolist() == value, key
            else:
                assert attribute == value, key


def test_fortran_order_lists_integers_and_float32_give_the_same_answer():
    points = cube_set(3, 30, 4)
    reference = pqh.quality(points)
    assert pqh.quality(np.asfortranarray(points)).to_dict().items() >= {"quality": reference.quality}.items()
    assert pqh.quality(points.tolist()).quality == reference.quality
    assert pqh.quality(points[::1, ::1].T.copy().T).quality == reference.quality  # non-contiguous view
    integers = np.array([[-2, -2, -2], [3, 0, 0], [0, 3, 0], [0, 0, 3]], dtype=np.int32)
    assert pqh.quality(integers).quality == pqh.quality(integers.astype(float)).quality
    small = points.astype(np.float32)
    assert pqh.quality(small).quality == pqh.quality(small.astype(np.float64)).quality
    objects = np.array([[fractions.Fraction(1, 2), 1], [-1, 0.5], [0, -1]], dtype=object)
    assert pqh.quality(objects).quality == pqh.quality(np.array([[0.5, 1], [-1, 0.5], [0, -1]])).quality


@pytest.mark.parametrize("algorithm", pqh.ALGORITHMS)
def test_every_algorithm_agrees_with_the_exact_quality(algorithm):
    for points in (cube_set(4, 60, 4), cube_set(5, 60, 4) + 0.8):
        result = pqh.quality(points, algorithm)
        assert result.algorithm == algorithm and result.status == "ok"
        exact = pqh.exact(points)
        assert abs(result.quality - exact.quality) <= AGREEMENT * np.abs(points).max()
        assert result.force_closure == exact.force_closure


def test_the_certificate_bracket_holds_the_exact_quality():
    for seed in range(6):
        points = cube_set(seed, 30, 3) + (0.0 if seed % 2 else 0.7)
        result = pqh.quality(points)
        exact = pqh.exact(points)
        assert result.lower_bound <= exact.quality <= result.upper_bound
        # exact.quality is the exact value rounded to a double: half an ulp more.
        assert abs(result.quality - exact.quality) <= result.error_bound + abs(exact.quality) * 2.0**-53


def test_a_flat_set_is_not_full_dimensional():
    points = np.array([[0.0, -1.0, 0.0], [0.0, 1.0, 1.0], [0.0, 1.0, -1.0], [0.0, -0.5, 0.3]])
    result = pqh.quality(points)
    assert result.status == "not_full_dimensional" and result.quality == 0.0 and not result.force_closure
    assert result.message  # the status says why
    exact = pqh.exact(points)
    assert exact.status == "not_full_dimensional" and exact.affine_dimension == 2 and exact.sign == 0


def test_exact_gives_the_squared_distance_as_a_fraction():
    inside = pqh.exact(square())
    assert inside.squared_distance == fractions.Fraction(1) and inside.sign == 1 and inside.quality == 1.0
    outside = pqh.exact(square((3.0, 0.0)))
    assert outside.squared_distance == fractions.Fraction(4) and outside.sign == -1 and outside.quality == -2.0
    # A triangle whose nearest edge is at distance 1/sqrt(5): squared distance 1/5 exactly.
    triangle = np.array([[-1.0, -1.0], [2.0, -1.0], [-1.0, 0.5]])
    # The hypotenuse from (2, -1) to (-1, 0.5): x + 2y = 0, distance 0 -> the origin is on it.
    assert pqh.exact(triangle).sign == 0 and pqh.exact(triangle).squared_distance == 0
    moved = triangle - np.array([0.0, 1.0])  # now x + 2y = -2: the origin is outside, at 2/sqrt(5)
    assert pqh.exact(moved).squared_distance == fractions.Fraction(4, 5) and pqh.exact(moved).sign == -1
    assert isinstance(inside.squared_distance, fractions.Fraction)
    assert inside.signed_squared() == 1 and outside.signed_squared() == -4
    assert "squared_distance=Fraction(1, 1)" in repr(inside)


def test_check_agrees_and_names_the_certificate():
    verdict = pqh.check(cube_set(6, 50, 5))
    assert verdict.agree and verdict.verified and verdict.findings == []
    assert verdict.certificate.startswith("facet")
    assert verdict.core.algorithm == pqh.DEFAULT_ALGORITHM and verdict.exact.force_closure
    assert verdict.error <= verdict.tolerance
    outside = pqh.check(cube_set(7, 50, 5) + 3.0, "pqh")
    assert outside.agree and outside.certificate.startswith("witness") and outside.core.algorithm == "pqh"
    assert "agree=True" in repr(outside)


def test_batch_results_are_quality_of_each_set_in_input_order():
    sets = [cube_set(seed, 20 + seed, 2 + seed % 5) + (seed % 3) * 0.4 for seed in range(25)]
    single = [comparable(pqh.quality(points).to_dict(), drop=("seconds",)) for points in sets]
    for threads in (1, 2, 0):
        batch = pqh.quality_batch(sets, threads=threads)
        assert [comparable(r.to_dict(), drop=("seconds",)) for r in batch] == single
    assert pqh.quality_batch([]) == []
    assert pqh.quality_batch((points for points in sets[:3]), "quickhull")[2].algorithm == "quickhull"


def test_batch_takes_one_stacked_array():
    stack = np.random.default_rng(8).uniform(-1, 1, (12, 30, 6)) + np.linspace(0, 1, 12)[:, None, None]
    batch = pqh.quality_batch(stack, threads=2)
    assert [r.quality for r in batch] == [pqh.quality(points).quality for points in stack]
    assert [r.quality for r in pqh.quality_batch(np.asfortranarray(stack))] == [r.quality for r in batch]
    assert pqh.quality_batch(np.zeros((0, 5, 3))) == []


def test_batch_releases_the_gil():
    # With a switch interval far longer than the batch, the interpreter never takes the GIL from a
    # thread: the main thread can run while the batch is under way only if the batch released it.
    sets = [cube_set(seed, 3000, 6) for seed in range(12)]
    started, done = threading.Event(), threading.Event()

    def work():
        started.set()
        pqh.quality_batch(sets, "quickhull", threads=1)
        done.set()

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        worker = threading.Thread(target=work)
        worker.start()
        started.wait()
        ticks = 0
        for _ in range(100000):
            ticks += 1
        ran_during_batch = not done.is_set()
        worker.join()
    finally:
        sys.setswitchinterval(interval)
    assert ran_during_batch and ticks == 100000
