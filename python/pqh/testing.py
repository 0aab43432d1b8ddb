"""Hypothesis strategies for the point sets and grasps that break convex-hull code.

The families are those the C++ fuzzers' degeneracy mutator and DESIGN.md's corpus know: duplicates,
points 1 ulp off a hull facet, points on a facet, flat sets (affine rank < d), the origin on a facet,
mixed magnitudes, power-of-two scalings (down to 1e-150 and up to 1e150), plus the plain cube and
shifted cube, and grasps on the four objects of `pqh grasp`. Every strategy draws (n, d) float64
arrays, one point a row, the shape pqh.quality() and scipy.spatial.ConvexHull take:

    from hypothesis import given
    import pqh, pqh.testing

    @given(pqh.testing.point_sets(d=6))
    def test_my_quality(points):
        exact = pqh.exact(points)          # ground truth
        assert abs(my_quality(points) - exact.quality) <= 1e-9 * abs(points).max()

Needs Hypothesis (Debian: python3-hypothesis).
"""

import collections

import numpy as np
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import pqh

__all__ = [
    "FAMILIES",
    "point_sets",
    "cube",
    "shifted",
    "duplicates",
    "onto_facet",
    "off_facet_by_ulp",
    "flat",
    "origin_on_facet",
    "mixed_magnitudes",
    "power_of_two_scaled",
    "grid_points",
    "GraspSpec",
    "grasps",
    "grasp_wrench_sets",
]

#: Family names point_sets() draws from (DESIGN.md's corpus names where they exist).
FAMILIES = (
    "cube",
    "shifted",
    "duplicates",
    "onto-facet",
    "near-origin-on-facet",  # 1 ulp off a facet
    "flat",
    "origin-on-facet",
    "mixed-magnitudes",
    "power-of-two",
)


def _dimension(draw, d):
    if d is None:
        return draw(st.integers(pqh._pqh.min_dimension, 6))
    if not pqh._pqh.min_dimension <= d <= pqh._pqh.max_dimension:
        raise ValueError(f"d: {d} is outside {pqh._pqh.min_dimension}..{pqh._pqh.max_dimension}")
    return d


def _count(draw, d, min_points, max_points):
    low = d + 1 if min_points is None else min_points
    high = max(2 * d + 4, low) if max_points is None else max_points
    if not 1 <= low <= high:
        raise ValueError(f"points: need 1 <= min_points <= max_points, got {low}..{high}")
    return draw(st.integers(low, high))


def _uniform(draw, n, d, half_width=0.5):
    element = st.floats(-half_width, half_width, allow_nan=False, allow_infinity=False, width=64)
    # fill=nothing(): every element drawn on its own (a fill value would make most sets flat).
    return draw(hnp.arrays(np.float64, (n, d), elements=element, fill=st.nothing()))


@st.composite
def cube(draw, d=None, min_points=None, max_points=None):
    """Points in [-0.5, 0.5]^d (the corpus's `cube`; Hypothesis shrinks towards 0). Half the draws
    add the negatives of some of them, so that the origin is inside (force closure) as often as
    not, even for a few points; every other family starts from these sets."""
    d = _dimension(draw, d)
    points = _uniform(draw, _count(draw, d, min_points, max_points), d)
    if draw(st.booleans()):
        mirrored = draw(st.integers(1, points.shape[0]))
        points = np.vstack([points, -points[:mirrored]])
    return points


@st.composite
def shifted(draw, d=None, min_points=None, max_points=None):
    """A cube moved by a random vector in [-1, 1]^d, so the origin is often outside (`shifted`)."""
    points = draw(cube(d, min_points, max_points))
    shift = _uniform(draw, 1, points.shape[1], 1.0)
    return points + shift


@st.composite
def duplicates(draw, d=None, min_points=None, max_points=None):
    """A cube with some points repeated, in a shuffled order (`duplicates`)."""
    points = draw(cube(d, min_points, max_points))
    n = points.shape[0]
    repeated = draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=n))
    both = np.vstack([points, points[repeated]])
    order = draw(st.permutations(range(both.shape[0])))
    return np.ascontiguousarray(both[list(order)])


def _hull_plane(points):
    """A facet hyperplane (unit normal, offset) of conv(points): the one nearest the origin."""
    result = pqh.quality(points, "quickhull")
    if result.status != "ok" or result.nearest_normal.shape != (points.shape[1],):
        return None
    return result.nearest_normal, result.nearest_offset


def _project(point, plane):
    normal, offset = plane
    return point - (normal @ point - offset) * normal


@st.composite
def onto_facet(draw, d=None, min_points=None, max_points=None):
    """A cube with one point moved onto the hyperplane of a hull facet (as rounding allows)."""
    points = draw(cube(d, min_points, max_points)).copy()
    plane = _hull_plane(points)
    if plane is not None:
        target = draw(st.integers(0, points.shape[0] - 1))
        points[target] = _project(points[target], plane)
    return points


@st.composite
def off_facet_by_ulp(draw, d=None, min_points=None, max_points=None):
    """onto_facet() with one coordinate of the moved point then 1 ulp up or down: a point just off
    a facet, on either side (the corpus's `near-origin-on-facet` mutation)."""
    points = draw(cube(d, min_points, max_points)).copy()
    plane = _hull_plane(points)
    target = draw(st.integers(0, points.shape[0] - 1))
    if plane is not None:
        points[target] = _project(points[target], plane)
    coordinate = draw(st.integers(0, points.shape[1] - 1))
    direction = np.inf if draw(st.booleans()) else -np.inf
    points[target, coordinate] = np.nextafter(points[target, coordinate], direction)
    return points


@st.composite
def origin_on_facet(draw, d=None, min_points=None, max_points=None):
    """A cube moved so that a facet's hyperplane passes through the origin (as rounding allows):
    quality 0 or within rounding of it (`origin-on-facet`)."""
    points = draw(cube(d, min_points, max_points))
    plane = _hull_plane(points)
    if plane is None:
        return points
    normal, offset = plane
    return points - offset * normal


@st.composite
def flat(draw, d=None, min_points=None, max_points=None):
    """Points in an affine flat of rank < d (`flat`): 1 to d - 1 directions collapsed, each either
    a coordinate set to a constant (exactly flat) or a projection along a random unit normal."""
    points = draw(cube(d, min_points, max_points)).copy()
    n, d = points.shape
    for _ in range(draw(st.integers(1, d - 1))):
        anchor = points[draw(st.integers(0, n - 1))].copy()
        normal = None if draw(st.booleans()) else _uniform(draw, 1, d, 1.0)[0]
        if normal is None or np.linalg.norm(normal) < 0.25:  # too short to normalise well
            axis = draw(st.integers(0, d - 1))
            points[:, axis] = anchor[axis]
        else:
            normal /= np.linalg.norm(normal)
            points -= np.outer(points @ normal - anchor @ normal, normal)
    return points


@st.composite
def mixed_magnitudes(draw, d=None, min_points=None, max_points=None):
    """A cube whose points are scaled by powers of ten from 1e-8 to 1e8, each its own, and whose
    coordinates by another 1e-4 to 1e4, each column its own."""
    points = draw(cube(d, min_points, max_points))
    n, d = points.shape
    rows = draw(hnp.arrays(np.int64, (n, 1), elements=st.integers(-8, 8), fill=st.nothing()))
    columns = draw(hnp.arrays(np.int64, (1, d), elements=st.integers(-4, 4), fill=st.nothing()))
    return points * 10.0 ** rows * 10.0 ** columns


@st.composite
def power_of_two_scaled(draw, d=None, min_points=None, max_points=None, max_exponent=498):
    """A cube scaled by 2^k, |k| <= max_exponent (498: the corpus's `huge` and `tiny`, 1e+-150):
    exact in floating point, so the exact quality scales by exactly 2^k."""
    points = draw(cube(d, min_points, max_points))
    exponent = draw(st.integers(-max_exponent, max_exponent))
    return np.ldexp(points, exponent)


@st.composite
def grid_points(draw, d=None, min_points=None, max_points=None, bits=10):
    """Points on the grid 2^-bits Z^d inside [-1, 1]^d: sums and halves of a few of them are exact,
    so a midpoint of two points is exactly inside their hull (for tests that add inside points)."""
    d = _dimension(draw, d)
    n = _count(draw, d, min_points, max_points)
    scale = 2 ** bits
    integers = draw(hnp.arrays(np.int64, (n, d), elements=st.integers(-scale, scale), fill=st.nothing()))
    return np.ldexp(integers.astype(np.float64), -bits)


_BY_NAME = {
    "cube": cube,
    "shifted": shifted,
    "duplicates": duplicates,
    "onto-facet": onto_facet,
    "near-origin-on-facet": off_facet_by_ulp,
    "flat": flat,
    "origin-on-facet": origin_on_facet,
    "mixed-magnitudes": mixed_magnitudes,
    "power-of-two": power_of_two_scaled,
}


def point_sets(d=None, min_points=None, max_points=None, families=FAMILIES):
    """(n, d) float64 point sets from the named families (default: all of FAMILIES).

    d: the dimension (2..8), or None to draw it from 2..6. min_points, max_points: the number of
    points drawn before any are mirrored or repeated (defaults d + 1 and max(2 d + 4, d + 1)); a
    set may hold up to twice that, and `duplicates` up to twice that again.
    """
    unknown = [name for name in families if name not in _BY_NAME]
    if unknown or not families:
        raise ValueError(f"families: unknown {unknown}; choose from {FAMILIES}")
    return st.one_of([_BY_NAME[name](d, min_points, max_points) for name in families])


#: The arguments of pqh.sample_grasp() (and `pqh grasp`): sample_grasp(**spec._asdict()).
GraspSpec = collections.namedtuple("GraspSpec", "object contacts edges friction seed wrench_set")


@st.composite
def grasps(draw, objects=pqh.OBJECTS, contacts=(2, 6), edges=(3, 16), friction=(0.05, 1.0),
           wrench_set="union"):
    """GraspSpec values: a random grasp on one of `objects` with a contact count and cone edges in
    the given inclusive ranges, friction in the given range, and a 64-bit seed."""
    return GraspSpec(
        object=draw(st.sampled_from(objects)),
        contacts=draw(st.integers(*contacts)),
        edges=draw(st.integers(*edges)),
        friction=draw(st.floats(*friction, allow_nan=False)),
        seed=draw(st.integers(0, 2**64 - 1)),
        wrench_set=wrench_set,
    )


def grasp_wrench_sets(**kwargs):
    """The (N, 6) wrench sets of grasps(**kwargs): what `pqh grasp` prints for the same spec."""
    return grasps(**kwargs).map(lambda spec: pqh.sample_grasp(**spec._asdict()))
