"""Metamorphic properties of the quality, drawn by Hypothesis from pqh.testing's degenerate families.

Each property holds exactly for the exact quality, which pqh.exact() checks on these small sets with
fractions.Fraction (no tolerance at all). The float quality must follow within its own error bounds:
|Q(P) - Q(P')| <= error_bound(P) + error_bound(P') when the exact values are equal, since each bounds
its distance to the exact value.
"""

import fractions

import numpy as np
from hypothesis import assume, given, note
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import pqh
import pqh.testing as pt

SMALL = dict(max_points=10)  # the oracle takes milliseconds on these


def exact_key(exact):
    """The exact signed squared quality: ordered as the quality is, compared without rounding."""
    return exact.signed_squared()


def within_bounds(a, b, slack=0.0):
    """Two results whose exact qualities differ by at most `slack`."""
    return abs(a.quality - b.quality) <= a.error_bound + b.error_bound + slack


def usable(result):
    return result.status in ("ok", "not_full_dimensional")


@given(pt.point_sets(**SMALL))
def test_every_family_agrees_with_the_exact_oracle(points):
    verdict = pqh.check(points)
    note(f"{points.tolist()!r}: {verdict.findings}")
    assert verdict.agree, verdict.findings
    core, exact = verdict.core, verdict.exact
    assert core.lower_bound <= exact.quality <= core.upper_bound


@given(pt.grasp_wrench_sets(contacts=(2, 4), edges=(3, 8)))
def test_grasps_on_the_four_objects_agree_with_the_exact_oracle(wrenches):
    verdict = pqh.check(wrenches)
    assert verdict.agree, verdict.findings


@given(pt.point_sets(**SMALL), st.randoms(use_true_random=False))
def test_a_permutation_leaves_the_quality_unchanged(points, random):
    order = list(range(points.shape[0]))
    random.shuffle(order)
    moved = points[order]
    assert exact_key(pqh.exact(moved)) == exact_key(pqh.exact(points))
    a, b = pqh.quality(points), pqh.quality(moved)
    assert usable(a) and usable(b)
    assert within_bounds(a, b)


@given(pt.point_sets(**SMALL), st.integers(-60, 60))
def test_a_power_of_two_scaling_scales_the_quality(points, exponent):
    scaled = np.ldexp(points, exponent)
    # Exact when nothing overflows or loses bits to underflow: then scaling back restores every bit.
    assume(np.isfinite(scaled).all() and np.array_equal(np.ldexp(scaled, -exponent), points))
    assert exact_key(pqh.exact(scaled)) == exact_key(pqh.exact(points)) * fractions.Fraction(2) ** (2 * exponent)
    a, b = pqh.quality(points), pqh.quality(scaled)
    assert usable(a) and usable(b)
    tiny = 2 * np.finfo(float).smallest_subnormal  # np.ldexp of a quality may round once
    assert abs(np.ldexp(a.quality, exponent) - b.quality) <= np.ldexp(a.error_bound, exponent) + b.error_bound + tiny


@given(pt.point_sets(**SMALL), st.data())
def test_duplicating_a_point_leaves_the_quality_unchanged(points, data):
    row = data.draw(st.integers(0, points.shape[0] - 1))
    more = np.vstack([points, points[row : row + 1]])
    assert exact_key(pqh.exact(more)) == exact_key(pqh.exact(points))
    assert within_bounds(pqh.quality(points), pqh.quality(more))


@given(pt.grid_points(**SMALL), st.data())
def test_adding_a_point_inside_the_hull_leaves_the_quality_unchanged(points, data):
    # On the grid the midpoint of two points is exact, so it lies in the hull exactly.
    a = data.draw(st.integers(0, points.shape[0] - 1))
    b = data.draw(st.integers(0, points.shape[0] - 1))
    midpoint = (points[a] + points[b]) / 2
    more = np.vstack([points, midpoint])
    assert exact_key(pqh.exact(more)) == exact_key(pqh.exact(points))
    assert within_bounds(pqh.quality(points), pqh.quality(more))


@given(pt.point_sets(**SMALL), st.data())
def test_adding_a_point_never_lowers_the_quality(points, data):
    d = points.shape[1]
    extra = data.draw(hnp.arrays(np.float64, (1, d), elements=st.floats(-1, 1, width=64)))
    more = np.vstack([points, extra])
    assert exact_key(pqh.exact(more)) >= exact_key(pqh.exact(points))
    before, after = pqh.quality(points), pqh.quality(more)
    assert after.quality >= before.quality - before.error_bound - after.error_bound


def random_rotation(d, seed):
    """A random orthogonal matrix (QR of a Gaussian matrix, signs fixed: Haar measure)."""
    q, r = np.linalg.qr(np.random.default_rng(seed).standard_normal((d, d)))
    return q * np.sign(np.diag(r))


@given(pt.point_sets(**SMALL), st.integers(0, 2**32 - 1))
def test_an_orthogonal_change_of_coordinates_moves_the_quality_by_at_most_the_error_bound(points, seed):
    n, d = points.shape
    rotation = random_rotation(d, seed)
    turned = points @ rotation.T
    # Q = min over unit u of max_p u.p (the support function), so moving every point by at most m
    # moves Q by at most m. Each turned point is within m of U p, U the orthogonal matrix nearest
    # the computed R: rounding the product adds at most sqrt(d) gamma_d |p| (Higham's bound for a
    # length-d dot product, per coordinate, with rows of norm ~1), and R - U at most |R^T R - I|.
    u = np.finfo(float).eps / 2
    gamma = d * u / (1 - d * u)
    defect = np.linalg.norm(rotation.T @ rotation - np.eye(d), 2) + 4 * d * u
    radius = np.linalg.norm(points, axis=1).max()
    moved = (1.01 * np.sqrt(d) * gamma + defect) * radius
    exact_before, exact_after = pqh.exact(points), pqh.exact(turned)
    assert abs(exact_before.quality - exact_after.quality) <= moved + (abs(exact_before.quality) + abs(exact_after.quality)) * u
    before, after = pqh.quality(points), pqh.quality(turned)
    assert within_bounds(before, after, moved)


@given(pt.flat(**SMALL))
def test_flat_sets_are_flat(points):
    # An axis-collapsed flat is exactly flat. A projected one may be flat only to rounding, which
    # the exact oracle sees as full-dimensional: then the points lie in a slab as wide as the
    # projection's rounding (of points of norm <= 1, the cube's), the centred matrix's least
    # singular value, and the core must still agree with the oracle.
    n, d = points.shape
    exact = pqh.exact(points)
    if exact.affine_dimension == d:
        width = np.linalg.svd(points - points.mean(axis=0), compute_uv=False)[-1]
        assert width <= 64 * n * d * np.finfo(float).eps
        verdict = pqh.check(points)
        assert verdict.agree, verdict.findings
    else:
        assert pqh.quality(points).status == "not_full_dimensional"


@given(pt.duplicates(**SMALL))
def test_duplicates_hold_a_repeated_point(points):
    assert np.unique(points, axis=0).shape[0] < points.shape[0]


@given(pt.power_of_two_scaled(d=3, **SMALL))
def test_huge_and_tiny_sets_agree_with_the_exact_oracle(points):
    verdict = pqh.check(points)
    assert verdict.agree, verdict.findings
