"""Where two curves meet, and where one crosses itself: :func:`intersect` and ``self_intersections``.

``self_intersections`` lives on a mixin that both curve classes inherit (through
:class:`polarcad.core.queries.CurveQueries`), so it is written once for Bezier and
B-spline curves, polynomial and rational.

The method
----------
1. Every curve is its Bezier spans (:func:`polarcad.core.pieces.bezier_spans`).
2. Subdivision with interval bounds (:func:`polarcad.core.kernels.clipping.candidates`):
   a pair of pieces is discarded only when the boxes of their control points
   (which hold the convex hulls, which hold the pieces) are farther apart than
   the tolerance plus the round-off of the subdivision; the other pairs are
   halved until both pieces are flat and can meet at most once (their
   chords' lines farther apart than the pieces' edge cones:
   :func:`~polarcad.core.kernels.clipping.separated`) or are both less than
   sqrt(tau S) across, and each such pair gives a first guess (the closest
   points of the chords). Crossings closer together than sqrt(tau S) may be
   reported as one (tangential) intersection.
3. Newton polish on the curves themselves (Levenberg-Marquardt on
   |A(s) - B(t)|^2, derivatives from :meth:`~polarcad.BezierCurve.derivatives`;
   a step is kept only if it brings the points closer, and s, t stay in the
   domains): a guess is kept when the points end within the tolerance.
4. Guesses of one intersection (neighbouring pieces, span ends) are merged:
   two are the same when the curves are within 4 tau at their midpoint (two
   tangential guesses also when each curve's midpoint is within 4 tau of the
   other curve: a contact of high order, parametrized differently).

Tolerance and accuracy
----------------------
S is the larger max |P_i| of the two curves (w_max / w_min times that for
rational curves), eps = 2**-52, d the larger degree. Two curves meet where
|A(s) - B(t)| <= tau, tau = ``tolerance`` (a distance, in the curves' units)
or by default 2**10 eps S, and never less than the round-off floor
16 (d + 1) eps S. In 3D curves rarely cross exactly: near-misses within tau
count, and ``distance`` says how near.

* transversal (the tangents at the point make an angle theta with
  sin(theta) > 2**-16): ``|point - exact| <= 16 (d + 1) eps S / sin(theta)``,
  and s, t within that divided by |A'(s)|, |B'(t)| (tested against exact
  Fraction references and closed forms);
* tangential (sin(theta) <= 2**-16, flagged ``tangential``): the curves are
  within tau over a parameter range of width about sqrt(2 tau / k) (k their
  relative curvature): the point is within ``8 sqrt(tau S)`` of the exact one
  for curvatures up to 1/S, s and t to about sqrt(eps) relative.

Overlaps (a common piece, infinitely many intersections) raise
:class:`~polarcad.UnsupportedOperationError` naming the overlapping parameter
intervals (found by probing points of each curve at 2**-10 .. 1 of its
domain either side of the intersection for their distance to the other: to
within a factor 2 of the common piece's extent from the intersection). Work is bounded: at most 48
halvings and 2**16 piece pairs per level; beyond that (only overlaps and
near-overlaps get there) the same error is raised.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from polarcad.core.base import CurveBase
from polarcad.core.kernels import clipping
from polarcad.core.pieces import bezier_spans
from polarcad.errors import DegenerateCurveError, InvalidCurveError, InvalidParameterError, UnsupportedCurveError, UnsupportedOperationError

if TYPE_CHECKING:
    from polarcad.core.bezier import BezierCurve
    from polarcad.core.bspline import BSplineCurve
    from polarcad.core.queries import CurveQueries

__all__ = ["IntersectMixin", "Intersection", "intersect"]

EPS = clipping.EPS
TANGENTIAL_SINE = 2.0**-16
"""sin(theta) at or below which an intersection is reported as tangential."""


class Intersection(NamedTuple):
    """One intersection of two curves (or of a curve with itself).

    Attributes
    ----------
    s : float
        The parameter on the first curve (native parameters for a B-spline,
        [0, 1] for a Bezier curve).
    t : float
        The parameter on the second curve (for a self-intersection: the later
        parameter on the same curve, s < t).
    point : numpy.ndarray, shape (dim,)
        The midpoint of A(s) and B(t).
    tangential : bool
        True when the tangents are parallel there (sin of their angle <= 2**-16,
        or either tangent is 0): the lower, sqrt(eps)-scale accuracy applies.
    distance : float
        |A(s) - B(t)| (at most the tolerance; about eps S for a crossing in 2D).
    """

    s: float
    t: float
    point: np.ndarray
    tangential: bool
    distance: float


class _Prepared(NamedTuple):
    curve: BezierCurve | BSplineCurve  # the float64 curve
    values: np.ndarray  # (spans, d + 1, D): control points, or homogeneous points
    starts: np.ndarray
    ends: np.ndarray
    rational: bool
    scale: float  # max |P_i| times w_max / w_min
    domain: tuple[float, float]


def _prepare(curve: object, what: str) -> _Prepared:
    from polarcad.core.bezier import BezierCurve
    from polarcad.core.bspline import BSplineCurve

    if not isinstance(curve, (BezierCurve, BSplineCurve)):
        raise UnsupportedCurveError(f"{what} must be a polarcad BezierCurve or BSplineCurve, got {type(curve).__name__}")
    floating = curve.to_float()
    if bool(np.all(floating.points == floating.points[:1])):
        raise DegenerateCurveError(f"{what} is a single point (all control points equal): expected a curve")
    spans = bezier_spans(floating)
    values = np.array([span.piece._values() for span in spans], dtype=np.float64)
    starts = np.array([float(span.start) for span in spans])
    ends = np.array([float(span.end) for span in spans])
    points = np.asarray(floating.points, dtype=np.float64)
    scale = float(np.max(np.abs(points))) if points.size else 0.0
    if floating.is_rational:
        weights = np.asarray(floating.weights, dtype=np.float64)
        scale *= float(weights.max() / weights.min())
    return _Prepared(floating, values, starts, ends, floating.is_rational, scale, (float(starts[0]), float(ends[-1])))


def _tolerance(tolerance: float | None, scale: float, degree: int) -> float:
    floor = 16 * (degree + 1) * EPS * scale
    if tolerance is None:
        return max(2.0**10 * EPS * scale, floor)
    if isinstance(tolerance, bool) or not isinstance(tolerance, (int, float, np.floating, np.integer)):
        raise InvalidParameterError(f"tolerance must be a non-negative finite distance or None, got {tolerance!r}")
    value = float(tolerance)
    if not np.isfinite(value) or value < 0:
        raise InvalidParameterError(f"tolerance must be a non-negative finite distance or None, got {value!r}")
    return max(value, floor)


def _point_tangent(prepared: _Prepared, ts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    table = prepared.curve.derivatives(ts, 1, extrapolate=True)
    return np.asarray(table[:, 0], dtype=np.float64), np.asarray(table[:, 1], dtype=np.float64)


@np.errstate(over="ignore", invalid="ignore", divide="ignore")
def _polish(a: _Prepared, b: _Prepared, s: np.ndarray, t: np.ndarray, iterations: int = 40) -> tuple[np.ndarray, ...]:
    """Levenberg-Marquardt on |A(s) - B(t)|^2 from (s, t): a step is kept only if the distance does not grow."""
    bounds = []
    for prepared in (a, b):
        low, high = prepared.domain
        pad = 2.0**-26 * (high - low)
        bounds.append((low - pad, high + pad))
    s, t = np.clip(s, *bounds[0]).copy(), np.clip(t, *bounds[1]).copy()
    pa, da = (array.copy() for array in _point_tangent(a, s))
    pb, db = (array.copy() for array in _point_tangent(b, t))
    residual = pa - pb
    error = np.sum(residual * residual, axis=1)
    damping = np.full(len(s), 1e-6)
    settled = (EPS * max(a.scale, b.scale) / 4) ** 2  # |A - B| at round-off: nothing left to polish
    active = error > settled
    for _ in range(iterations):
        rows = np.flatnonzero(active)
        if not len(rows):
            break
        jacobian = np.stack([da[rows], -db[rows]], axis=-1)
        h = np.einsum("kdi,kdj->kij", jacobian, jacobian)
        g = np.einsum("kdi,kd->ki", jacobian, residual[rows])
        step, ok = clipping.solve_step(g, h, damping[rows])
        s_new = np.clip(s[rows] + step[:, 0], *bounds[0])
        t_new = np.clip(t[rows] + step[:, 1], *bounds[1])
        pa_new, da_new = _point_tangent(a, s_new)
        pb_new, db_new = _point_tangent(b, t_new)
        error_new = np.sum((pa_new - pb_new) ** 2, axis=1)
        better = ok & (error_new <= error[rows])
        kept = rows[better]
        s[kept], t[kept], error[kept] = s_new[better], t_new[better], error_new[better]
        pa[kept], pb[kept], da[kept], db[kept] = pa_new[better], pb_new[better], da_new[better], db_new[better]
        residual[kept] = pa[kept] - pb[kept]
        damping[rows] = np.where(better, np.maximum(damping[rows] / 16, 1e-14), damping[rows] * 8)
        tiny_s = np.abs(step[:, 0]) <= 4 * EPS * (np.abs(s[rows]) + (a.domain[1] - a.domain[0]))
        tiny_t = np.abs(step[:, 1]) <= 4 * EPS * (np.abs(t[rows]) + (b.domain[1] - b.domain[0]))
        stuck = better & tiny_s & tiny_t  # converged: the parameters move by round-off only
        active[rows] = (error[rows] > settled) & (damping[rows] < 1e10) & ~stuck
    return s, t, pa, pb, da, db


def _clamp(prepared: _Prepared, values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Parameters clamped to the domain, and which were inside it (or within the polishing pad of it)."""
    low, high = prepared.domain
    pad = 2.0**-26 * (high - low)
    inside = (values >= low - pad) & (values <= high + pad)
    return np.clip(values, low, high), inside


_Trivial = Callable[[np.ndarray, np.ndarray], np.ndarray]


def _together(a: _Prepared, b: _Prepared, s: np.ndarray, t: np.ndarray, tau: float) -> np.ndarray:
    """True where A(s) is within 4 tau of curve B and B(t) within 4 tau of curve A (closest points, any parametrization)."""
    _, to_b = a.curve.closest_points(b.curve.evaluate(t)) if len(t) else (None, np.zeros(0))
    _, to_a = b.curve.closest_points(a.curve.evaluate(s)) if len(s) else (None, np.zeros(0))
    return (np.asarray(to_a, dtype=np.float64) <= 4 * tau) & (np.asarray(to_b, dtype=np.float64) <= 4 * tau)


def _same_edges(
    a: _Prepared, b: _Prepared, s: np.ndarray, t: np.ndarray, tangential: np.ndarray, tau: float, window: int = 64
) -> tuple[np.ndarray, np.ndarray]:
    """Pairs of guesses (sorted by s) that are one intersection: the curves within 4 tau at their midpoint.

    For two tangential guesses the midpoint of the parameters need not be a
    common point (a contact of high order, curves parametrized differently):
    there each midpoint point is tested against the other curve.
    """
    reach_a = 2.0**-6 * (a.domain[1] - a.domain[0])
    reach_b = 2.0**-6 * (b.domain[1] - b.domain[0])
    firsts, seconds = [], []
    for offset in range(1, min(window, len(s) - 1) + 1):
        i = np.arange(len(s) - offset)
        j = i + offset
        near = (np.abs(s[j] - s[i]) <= reach_a) & (np.abs(t[j] - t[i]) <= reach_b)
        i, j = i[near], j[near]
        if not len(i):
            continue
        gap = a.curve.evaluate(0.5 * (s[i] + s[j])) - b.curve.evaluate(0.5 * (t[i] + t[j]))
        same = np.sqrt(np.sum(np.asarray(gap, dtype=np.float64) ** 2, axis=1)) <= 4 * tau
        retry = ~same & tangential[i] & tangential[j]
        if np.any(retry):
            same[retry] = _together(a, b, 0.5 * (s[i[retry]] + s[j[retry]]), 0.5 * (t[i[retry]] + t[j[retry]]), tau)
        firsts.append(i[same])
        seconds.append(j[same])
    if not firsts:
        return np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp)
    return np.concatenate(firsts), np.concatenate(seconds)


def _overlap_error(a: _Prepared, b: _Prepared, s: np.ndarray, t: np.ndarray, what: str) -> UnsupportedOperationError:
    return UnsupportedOperationError(
        f"{what} overlap (a common piece: infinitely many intersections): s in [{s.min():.17g}, {s.max():.17g}] "
        f"on the first curve, t in [{t.min():.17g}, {t.max():.17g}] on the second (to within a factor 2 of the probing steps); "
        "expected curves that meet at isolated points (split them at the ends of the common piece)"
    )


def _stretch(a: _Prepared, b: _Prepared, s: float, tau: float) -> tuple[float, float, np.ndarray]:
    """How far from s the points of A stay within tau of B: probes at 2**-10 .. 1 of A's domain either side.

    Returns the lowest and highest probe parameters reached without a gap (s
    itself when none), and B's closest parameters of the reached probes.
    """
    low, high = a.domain
    offsets = 2.0 ** np.arange(-10, 1) * (high - low)
    probes = np.clip(np.concatenate([s - offsets[::-1], [s], s + offsets]), low, high)
    closest, distances = b.curve.closest_points(a.curve.evaluate(probes))
    near = np.asarray(distances, dtype=np.float64) <= tau
    middle = len(offsets)
    if not near[middle]:
        return s, s, np.zeros(0)
    first = middle - int(np.argmin(np.r_[near[middle::-1], False])) + 1
    last = middle + int(np.argmin(np.r_[near[middle:], False])) - 1
    return float(probes[first]), float(probes[last]), np.asarray(closest, dtype=np.float64)[first : last + 1]


def _check_overlap(a: _Prepared, b: _Prepared, s: float, t: float, tau: float, what: str) -> None:
    """Raise if the curves stay within tau of each other on a stretch around the tangential intersection (s, t).

    Both ways: points of A near s closest to B, and points of B near t closest
    to A (a curve whose speed vanishes at the point is probed by the other).
    """
    s_low, s_high, t_reached = _stretch(a, b, s, tau)
    t_low, t_high, s_reached = _stretch(b, a, t, tau)
    if s_high - s_low >= 2.0**-11 * (a.domain[1] - a.domain[0]) or t_high - t_low >= 2.0**-11 * (b.domain[1] - b.domain[0]):
        s_all = np.r_[s_low, s_high, s_reached]
        t_all = np.r_[t_low, t_high, t_reached]
        raise _overlap_error(a, b, s_all, t_all, what)


def _records(
    a: _Prepared,
    b: _Prepared,
    found: clipping.Candidates,
    maps: tuple[np.ndarray, ...],
    tau: float,
    what: str,
    trivial: _Trivial | None = None,
) -> list[Intersection]:
    """Polish the guesses, keep those within tau (and not ``trivial``), merge those of one intersection, detect overlaps."""
    span_a, low_a, high_a, span_b, low_b, high_b = maps
    u = low_a[found.index_a] + (high_a[found.index_a] - low_a[found.index_a]) * found.u
    v = low_b[found.index_b] + (high_b[found.index_b] - low_b[found.index_b]) * found.v
    ia, ib = span_a[found.index_a], span_b[found.index_b]
    s0 = a.starts[ia] + (a.ends[ia] - a.starts[ia]) * u
    t0 = b.starts[ib] + (b.ends[ib] - b.starts[ib]) * v
    s, t, _, _, _, _ = _polish(a, b, s0, t0)
    s, inside_a = _clamp(a, s)
    t, inside_b = _clamp(b, t)
    pa, da = _point_tangent(a, s)
    pb, db = _point_tangent(b, t)
    distance = np.sqrt(np.sum((pa - pb) ** 2, axis=1))
    keep = inside_a & inside_b & (distance <= tau)
    if trivial is not None:
        s, t = np.minimum(s, t), np.maximum(s, t)
        keep &= ~trivial(s, t)
    s, t, pa, pb, da, db, distance = (array[keep] for array in (s, t, pa, pb, da, db, distance))
    if found.exhausted:
        raise _overlap_error(a, b, s, t, what) if len(s) else UnsupportedOperationError(
            f"{what}: the subdivision did not converge within its work bound (2**16 piece pairs, 48 levels)"
        )
    order = np.lexsort((t, s))
    s, t, pa, pb, da, db, distance = (array[order] for array in (s, t, pa, pb, da, db, distance))
    sines = clipping.sines(da, db)
    labels = clipping.components(len(s), *_same_edges(a, b, s, t, sines <= TANGENTIAL_SINE, tau))
    records = []
    for label in np.unique(labels):
        members = np.flatnonzero(labels == label)
        extent_s, extent_t = np.ptp(s[members]), np.ptp(t[members])
        if len(members) >= 3 and (extent_s > 2.0**-10 * (a.domain[1] - a.domain[0]) or extent_t > 2.0**-10 * (b.domain[1] - b.domain[0])):
            raise _overlap_error(a, b, s[members], t[members], what)
        best = members[np.argmin(distance[members])]
        spread = extent_s > 2.0**-30 * (a.domain[1] - a.domain[0]) or extent_t > 2.0**-30 * (b.domain[1] - b.domain[0])
        tangential = bool(sines[best] <= TANGENTIAL_SINE or spread)
        if tangential:
            _check_overlap(a, b, float(s[best]), float(t[best]), tau, what)
        point = 0.5 * pa[best] + 0.5 * pb[best]
        records.append(Intersection(float(s[best]), float(t[best]), point, tangential, float(distance[best])))
    return sorted(records, key=lambda record: (record.s, record.t))


def _setup(curve_a: object, curve_b: object) -> tuple[_Prepared, _Prepared]:
    a, b = _prepare(curve_a, "curve_a"), _prepare(curve_b, "curve_b")
    if a.curve.dim != b.curve.dim:
        raise InvalidCurveError(f"curves to intersect must have the same dimension, got dim {a.curve.dim} and dim {b.curve.dim}")
    return a, b


def _bounds(a: _Prepared, b: _Prepared, tolerance: float | None, levels: int = 0) -> tuple[float, float, float, float, float]:
    """(tau, margin, growth, flat, resolution) of a subdivision of a against b (see the module docstring)."""
    scale = max(a.scale, b.scale)
    degree = max(a.values.shape[1], b.values.shape[1]) - 1
    tau = _tolerance(tolerance, scale, degree)
    growth = 2 * (degree + 1) * EPS * scale
    return tau, tau + levels * growth, growth, max(2.0**-10 * scale, tau), float(np.sqrt(tau * scale))


def intersect(curve_a: CurveQueries, curve_b: CurveQueries, tolerance: float | None = None) -> tuple[Intersection, ...]:
    """Every point where two curves meet: Bezier subdivision with interval bounds, then Newton polish.

    Parameters
    ----------
    curve_a, curve_b : BezierCurve or BSplineCurve
        Polynomial or rational, float64 or exact (an exact curve is intersected
        through its float64 image: intersections are roots of polynomials, not
        rational in general), of the same dimension (2D or 3D or more).
    tolerance : float, optional
        The distance within which the curves count as meeting (their units).
        Default 2**10 eps S (S: the larger max |P_i|, times w_max / w_min for
        rational curves); never below the round-off floor 16 (d + 1) eps S.

    Returns
    -------
    tuple of Intersection
        ``(s, t, point, tangential, distance)`` sorted by s, then t: s on
        curve_a's parameters, t on curve_b's (native parameters for a
        B-spline, [0, 1] for a Bezier curve), ``point`` the midpoint of both
        curves' points. An intersection at a B-spline's knot (two spans) is
        reported once.

    Raises
    ------
    UnsupportedOperationError
        The curves overlap (a common piece): the message names the parameter
        intervals.
    InvalidCurveError
        The dimensions differ (DegenerateCurveError: a curve is a single point).

    Accuracy
    --------
    Transversal intersections: ``|point - exact| <= 16 (d + 1) eps S / sin(theta)``
    (theta the angle of the tangents; s, t within that divided by the speeds
    |A'(s)|, |B'(t)|). Tangential ones (``tangential`` True, sin(theta) <= 2**-16):
    within ``8 sqrt(tau S)``. See the module docstring.

    Examples
    --------
    >>> import polarcad
    >>> from polarcad.core.intersect import intersect
    >>> arch = polarcad.BezierCurve([[0.0, 0.0], [0.5, 1.0], [1.0, 0.0]])
    >>> line = polarcad.BezierCurve([[0.0, 0.375], [1.0, 0.375]])
    >>> [(hit.s, hit.t, hit.point.tolist(), hit.tangential) for hit in intersect(arch, line)]
    [(0.25, 0.25, [0.25, 0.375], False), (0.75, 0.75, [0.75, 0.375], False)]
    """
    a, b = _setup(curve_a, curve_b)
    tau, margin, growth, flat, resolution = _bounds(a, b, tolerance)
    count_a, count_b = len(a.starts), len(b.starts)
    start = (np.repeat(np.arange(count_a), count_b), np.tile(np.arange(count_b), count_a))
    found = clipping.candidates(a.values, b.values, start, (a.rational, b.rational), margin, growth, flat, resolution)
    maps = (np.arange(count_a), np.zeros(count_a), np.ones(count_a), np.arange(count_b), np.zeros(count_b), np.ones(count_b))
    return tuple(_records(a, b, found, maps, tau, "the curves"))


def _trivial_rule(prepared: _Prepared, tau: float) -> _Trivial:
    """Self-intersection guesses that are no crossing: a tiny arc from s to t (a join, a cusp), or a closed curve's ends."""
    low, high = prepared.domain
    closed_pad = 2.0**-20 * (high - low)
    closed = bool(np.sqrt(np.sum((prepared.curve.evaluate([low, high])[0] - prepared.curve.evaluate([low, high])[1]) ** 2)) <= tau)
    smallest = np.sqrt(tau * prepared.scale)

    def trivial(s: np.ndarray, t: np.ndarray) -> np.ndarray:
        if not len(s):
            return np.zeros(0, dtype=bool)
        samples = s[:, None] + (t - s)[:, None] * np.linspace(0.0, 1.0, 17)[None, :]
        points = np.asarray(prepared.curve.evaluate(samples.ravel()), dtype=np.float64).reshape(len(s), 17, -1)
        diameter = np.sqrt(np.sum((points.max(axis=1) - points.min(axis=1)) ** 2, axis=1))
        ends = closed & (s <= low + closed_pad) & (t >= high - closed_pad)
        return (diameter <= smallest) | ends

    return trivial


class IntersectMixin(CurveBase):
    """The methods of :mod:`polarcad.core.intersect` (a mixin of both curve classes).

    Examples
    --------
    >>> import polarcad
    >>> issubclass(polarcad.BezierCurve, IntersectMixin)
    True
    """

    __slots__ = ()

    def self_intersections(self, tolerance: float | None = None) -> tuple[Intersection, ...]:
        """Every point where the curve crosses (or touches) itself: records with s < t on this curve.

        The curve is split into pieces that cannot cross themselves (each
        control polygon monotone in some direction: hyperplanes across it meet
        it once, so they meet the piece once), and the pieces are intersected
        pairwise as :func:`intersect` does. Not self-intersections: the joins of
        consecutive pieces, a cusp (its two branches touch only at the cusp),
        any pair (s, t) whose arc between s and t is less than sqrt(tau S)
        across (a loop that small cannot be told from a cusp at tolerance tau),
        and the ends of a closed curve (where start and end meet).

        Parameters
        ----------
        tolerance : float, optional
            As for :func:`intersect` (default 2**10 eps S).

        Returns
        -------
        tuple of Intersection
            ``(s, t, point, tangential, distance)`` with s < t (native parameters),
            sorted by s; accuracy as for :func:`intersect`. A retraced piece
            (the curve runs back over itself) raises
            :class:`~polarcad.UnsupportedOperationError` naming the intervals.

        Examples
        --------
        The nodal cubic (t^2, t^3 - t) on t in [-3/2, 3/2], u = (t + 3/2) / 3,
        crosses itself at t = -1 and t = 1 (u = 1/6 and 5/6), at (1, 0):

        >>> from fractions import Fraction as Fr
        >>> import polarcad
        >>> c = [[Fr(9, 4), Fr(-15, 8)], [Fr(-9), Fr(69, 4)], [Fr(9), Fr(-81, 2)], [Fr(0), Fr(27)]]
        >>> loop = polarcad.BezierCurve.from_power(c)
        >>> [(round(hit.s * 6, 12), round(hit.t * 6, 12)) for hit in loop.self_intersections()]
        [(1.0, 5.0)]
        """
        prepared = _prepare(self, "the curve")
        tau, margin, growth, flat, resolution = _bounds(prepared, prepared, tolerance, levels=24)
        pieces, index, low, high = clipping.monotone_pieces(prepared.values, prepared.rational, tau)
        first, second = np.triu_indices(len(index), 1)
        rational = (prepared.rational, prepared.rational)
        found = clipping.candidates(pieces, pieces, (first, second), rational, margin, growth, flat, resolution)
        maps = (index, low, high, index, low, high)
        trivial = _trivial_rule(prepared, tau)
        return tuple(_records(prepared, prepared, found, maps, tau, "the curve's pieces", trivial))
