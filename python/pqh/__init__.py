"""pqh: the Ferrari-Canny grasp quality by Partial QuickHull, with certified results.

Point sets are numpy arrays of shape (n, d), one point a row (as scipy.spatial.ConvexHull takes them),
2 <= d <= 8. Anything numpy.asarray accepts works; it is converted to float64.

    >>> import numpy, pqh
    >>> r = pqh.quality(numpy.random.default_rng(1).uniform(-1, 1, (100, 6)))
    >>> r.force_closure, r.quality > 0
    (True, True)

Bad input (NaN, Inf, a wrong shape, no points, a dimension outside 2..8, values that are not real
numbers) raises ValueError with a one-line message, the core's own where the core finds the fault.
"""

import fractions as _fractions
import math as _math

import numpy as _np

from . import _pqh
from ._pqh import Result

__all__ = [
    "Result",
    "ExactResult",
    "CheckResult",
    "quality",
    "quality_batch",
    "exact",
    "check",
    "grasp_wrenches",
    "sample_grasp",
    "sample_contacts",
    "DEFAULT_ALGORITHM",
    "ALGORITHMS",
    "OBJECTS",
]

#: The algorithm used when none is named (DESIGN.md: the fastest one certified on the whole corpus).
DEFAULT_ALGORITHM = _pqh.default_algorithm
#: Every name `algorithm=` takes.
ALGORITHMS = ("quickhull", "pqh", "pqh-heap", "pqh-fast", "qhull")
#: The objects sample_grasp() samples contacts on (pqh grasp --object).
OBJECTS = ("bar", "box", "cylinder", "sphere")

_REAL_KINDS = "fiu"  # float, signed and unsigned integer dtypes convert to float64


def _one_line(error):
    text = str(error).strip().splitlines()
    return text[0] if text else type(error).__name__


def _as_float_array(value, ndim, what, shape_text):
    """value as a C-ordered float64 array with `ndim` dimensions, or ValueError naming the fault."""
    if isinstance(value, _np.ndarray) and value.dtype == _np.float64:
        array = value
    else:
        try:
            array = _np.asarray(value)
        except (TypeError, ValueError, OverflowError) as error:
            raise ValueError(f"{what}: not an array of numbers ({_one_line(error)})") from None
        kind = array.dtype.kind
        if kind in _REAL_KINDS:
            array = array.astype(_np.float64)
        elif kind == "O":
            try:
                array = array.astype(_np.float64)
            except (TypeError, ValueError, OverflowError) as error:
                raise ValueError(f"{what}: an object array that does not convert to float64 ({_one_line(error)})") from None
        else:
            raise ValueError(f"{what}: dtype {array.dtype} is not a real number type")
    allowed = ndim if isinstance(ndim, tuple) else (ndim,)
    if array.ndim not in allowed:
        dims = " or ".join(f"{count}-D" for count in allowed)
        raise ValueError(f"{what}: expected a {dims} array of shape {shape_text}, got shape {array.shape}")
    return _np.ascontiguousarray(array)


def _as_points(value, what="points"):
    return _as_float_array(value, 2, what, "(n, d), one point a row")


def quality(points, algorithm=None, threshold=None, max_expansions=None):
    """The quality of conv(points) as a Result; algorithm None means DEFAULT_ALGORITHM.

    Result's attributes are the JSON keys of `pqh quality` (quality, force_closure, status,
    certified, lower_bound, upper_bound, error_bound, nearest_facet, ...); index arrays refer to rows
    of `points`. A Result whose status is iteration_limit or numerical_failure is returned, not raised,
    as the command line prints it; invalid input raises ValueError.

    threshold: a finite number q. The run answers "is Q > q?" in `above` (True, False, or None when
    q lies within 1e-9 s of Q) and stops as soon as its proved [lower_bound, upper_bound] excludes q
    (stopped_by "threshold"). max_expansions: an integer N >= 0; the run stops after N expansions
    and reports the bracket proved so far (stopped_by "max_expansions").
    """
    return _pqh.quality(_as_points(points), algorithm, _threshold(threshold),
                        None if max_expansions is None else _integer(max_expansions, "max_expansions", 0, 2**62))


def quality_batch(sets, algorithm=None, threads=0, threshold=None):
    """quality() of every set, in input order, on `threads` workers (0: one per core).

    sets: a sequence of (n_i, d_i) arrays, or one (m, n, d) array. The GIL is released while the
    batch runs. Bad input in any set raises ValueError naming the set, before anything is computed.
    threshold: as quality()'s, the same q for every set.
    """
    threshold = _threshold(threshold)
    if isinstance(sets, _np.ndarray) and sets.ndim != 1:
        stack = _as_float_array(sets, 3, "sets", "(m, n, d), or a sequence of (n, d) arrays")
        return _pqh.quality_batch(stack, algorithm, _threads(threads), _as_points, threshold)
    try:
        items = list(sets)
    except TypeError:
        raise ValueError("sets: expected a sequence of (n, d) arrays or one (m, n, d) array") from None
    return _pqh.quality_batch(items, algorithm, _threads(threads), _as_points, threshold)


def _threshold(value):
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float, _np.integer, _np.floating)):
        raise ValueError(f"threshold: expected a finite number, got {value!r}")
    number = float(value)
    if not _np.isfinite(number):
        raise ValueError(f"threshold: expected a finite number, got {value!r}")
    return number


def _threads(threads):
    if isinstance(threads, bool) or not isinstance(threads, (int, _np.integer)):
        raise ValueError(f"threads: expected an integer >= 0, got {threads!r}")
    if threads < 0 or threads > 4096:
        raise ValueError(f"threads: {threads} is outside 0..4096 (0: one per core)")
    return int(threads)


class _Record:
    """A plain result record: attributes from a dict, a readable repr, pickles by value."""

    _repr_keys = ()

    def __init__(self, fields):
        self.__dict__.update(fields)

    def to_dict(self):
        return dict(self.__dict__)

    def __repr__(self):
        shown = ", ".join(f"{key}={getattr(self, key)!r}" for key in self._repr_keys)
        return f"pqh.{type(self).__name__}({shown})"

    def __eq__(self, other):
        if type(other) is not type(self):
            return NotImplemented
        mine, theirs = self.__dict__, other.__dict__
        if mine.keys() != theirs.keys():
            return False
        for key, value in mine.items():
            if isinstance(value, _np.ndarray):
                if not _np.array_equal(value, theirs[key]):
                    return False
            elif value != theirs[key] and not (_is_nan(value) and _is_nan(theirs[key])):
                return False
        return True

    __hash__ = None


def _is_nan(value):
    return isinstance(value, float) and _math.isnan(value)


class ExactResult(_Record):
    """The exact quality (CGAL/GMP oracle): squared_distance is a fractions.Fraction, sign is +1
    (force closure), -1 (origin outside) or 0 (on the boundary, or a flat hull holding the origin),
    and quality is sign * sqrt(squared_distance) rounded to the nearest double."""

    _repr_keys = ("quality", "sign", "squared_distance", "force_closure", "status")

    def signed_squared(self):
        """sign * squared_distance: exact, and ordered as the quality is."""
        return self.sign * self.squared_distance


class CheckResult(_Record):
    """`pqh check` for one set: agree is True when the core's result agrees with the exact quality
    (DESIGN.md's rule, oracle compare()) and its certificate verifies (oracle verify()). core is the
    Result, exact the ExactResult, verify and compare the checkers' dicts; findings lists every
    (failure, message) either checker reported."""

    _repr_keys = ("agree", "verified", "certificate", "error", "tolerance")


def _exact_record(fields):
    fields = dict(fields)
    fields["squared_distance"] = _fractions.Fraction(fields["squared_distance"])
    return ExactResult(fields)


def exact(points):
    """The exact quality of conv(points) as an ExactResult (squared_distance a fractions.Fraction)."""
    return _exact_record(_pqh.exact(_as_points(points)))


def check(points, algorithm=None):
    """Runs the core (algorithm None: DEFAULT_ALGORITHM) and the exact oracle on points; returns a
    CheckResult with agree, verified, certificate, error, tolerance, findings, core and exact."""
    fields = _pqh.check(_as_points(points), algorithm)
    verify, compare = fields["verify"], fields["compare"]
    return CheckResult({
        "agree": fields["agree"],
        "verified": verify["ok"],
        "certificate": verify["certificate"],
        "error": compare["error"],
        "tolerance": compare["tolerance"],
        "findings": list(verify["findings"]) + list(compare["findings"]),
        "core": fields["core"],
        "exact": _exact_record(fields["exact"]),
        "verify": verify,
        "compare": compare,
    })


def _number(value, what):
    if isinstance(value, bool):
        raise ValueError(f"{what}: expected a number, got {value!r}")
    try:
        return float(value)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(f"{what}: expected a number, got {value!r}") from None


def _integer(value, what, low, high):
    if isinstance(value, bool) or not isinstance(value, (int, _np.integer)):
        raise ValueError(f"{what}: expected an integer, got {value!r}")
    if not low <= value <= high:
        raise ValueError(f"{what}: {value} is outside {low}..{high}")
    return int(value)


def grasp_wrenches(positions, normals, friction=0.5, edges=8, model="hard", torque_scale=1.0,
                   torsion=0.1, wrench_set="union"):
    """The wrench set of a grasp, as an (N, 6) array (rows: [force, torque / torque_scale]).

    positions, normals: (c, 3) arrays, one contact a row (a single (3,) contact is accepted too);
    normals point into the object and are normalised. model: "hard" (k cone edges per contact),
    "frictionless" (the normal only) or "soft" (2k: each edge with +/- torsion about the normal).
    wrench_set: "union" (W2: the contacts' wrenches together) or "minkowski" (W1: every sum of one
    wrench per contact). Rows are ordered contact by contact, edge by edge.
    """
    positions, normals = _contact_arrays(positions, normals)
    return _pqh.grasp_wrenches(positions, normals, _number(friction, "friction"),
                               _integer(edges, "edges", -2**31, 2**31 - 1), _name(model, "model"),
                               _number(torque_scale, "torque_scale"), _number(torsion, "torsion"),
                               _name(wrench_set, "wrench_set"))


def _contacts(value, what):
    return _np.ascontiguousarray(_np.atleast_2d(_as_float_array(value, (1, 2), what, "(c, 3) or (3,)")))


def _name(value, what):
    if not isinstance(value, str):
        raise ValueError(f"{what}: expected a name, got {value!r}")
    return value


def _sampled(object, contacts, edges, friction, seed, wrench_set):
    return _pqh.sample_grasp(_name(object, "object"), _integer(contacts, "contacts", 1, 2**16),
                             _integer(edges, "edges", -2**31, 2**31 - 1), _number(friction, "friction"),
                             _integer(seed, "seed", 0, 2**64 - 1), _name(wrench_set, "wrench_set"))


def sample_grasp(object="bar", contacts=4, edges=8, friction=0.5, seed=1, wrench_set="union"):
    """The wrench set of a random grasp, an (N, 6) array: the same numbers, in the same order, as
    `pqh grasp --object OBJECT --contacts C --edges K --friction MU --seed S --wrench-set W`
    prints. Objects (centred at their centre of mass): bar 1 x 0.1 x 0.1, box 0.3 x 0.2 x 0.1,
    cylinder radius 0.05 height 0.2, sphere radius 0.1."""
    return _sampled(object, contacts, edges, friction, seed, wrench_set)[0]


def sample_contacts(object="bar", contacts=4, seed=1):
    """The contacts sample_grasp() draws for the same object, count and seed: (positions, normals),
    two (c, 3) arrays (inward unit normals), to pass to grasp_wrenches() with other parameters."""
    _, positions, normals = _sampled(object, contacts, 8, 0.5, seed, "union")
    return positions, normals


def _contact_arrays(positions, normals):
    """positions and normals as two C-ordered (c, 3) float64 arrays, or ValueError naming the fault."""
    positions = _contacts(positions, "positions")
    normals = _contacts(normals, "normals")
    if positions.shape[1] != 3:
        raise ValueError(f"positions: expected shape (c, 3), got {positions.shape}")
    if normals.shape != positions.shape:
        raise ValueError(f"normals: expected shape {positions.shape} (one per position), got {normals.shape}")
    return positions, normals


class ConeBracket(_Record):
    """The quality of the grasp's true friction cones, bracketed: true_cone_lower <= Q_true <=
    true_cone_upper, the inscribed k-edge pyramid's certified lower bound and the circumscribed
    one's (friction mu / cos(pi / k)) certified upper bound. certified is True when both pyramids'
    results are; inscribed and circumscribed are dicts (quality, lower_bound, upper_bound, certified,
    friction, status, seconds). The keys are those `pqh grasp --cone-bracket` prints."""

    _repr_keys = ("true_cone_lower", "true_cone_upper", "certified", "edges", "friction")


def cone_bracket(positions, normals, friction=0.5, edges=8, model="hard", torque_scale=1.0,
                 wrench_set="union", algorithm=None, torsion=0.1):
    """The true-cone bracket of a grasp given as grasp_wrenches() takes it, as a ConeBracket.

    The frictionless model has no cone: both ends are the same run. The soft model's true set is the
    friction disk times the torsion interval, which its pyramids times that interval contain and
    hold in the same way. algorithm None means DEFAULT_ALGORITHM (qhull is refused: the bracket needs
    the core's certified bounds). Bad input, or a circumscribed friction or wrench that overflows a
    double, raises ValueError; an iteration_limit or numerical_failure is returned in status and
    message, with the bounds still proved.
    """
    positions, normals = _contact_arrays(positions, normals)
    return ConeBracket(_pqh.cone_bracket(positions, normals, _number(friction, "friction"),
                                         _integer(edges, "edges", -2**31, 2**31 - 1), _name(model, "model"),
                                         _number(torque_scale, "torque_scale"), _number(torsion, "torsion"),
                                         _name(wrench_set, "wrench_set"), algorithm))


__all__ += ["ConeBracket", "cone_bracket"]
