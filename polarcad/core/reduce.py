"""Lean representations: ``reduce_degree`` with a certified deviation bound and (B-splines) ``remove_knot`` with the achieved deviation.

The methods live on a mixin that both curve classes inherit (through
:class:`polarcad.core.queries.CurveQueries`), so each is written once for Bezier and
B-spline curves, polynomial and rational. The mathematics (least-squares reduction
with the ends kept, Tiller's removal, and why the bounds hold) is in
:mod:`polarcad.core.kernels.reduction`.

Every bound returned is CERTIFIED: the two curves are written in one basis in
exact arithmetic (the reduced curve elevated back, or the removed knot inserted
back) and the control-point differences bound the curves' distance at every
parameter of the range (partition of unity; for rational curves through the
weights, see the kernel). The bound is about the curves the control points
define; evaluating a float64 curve adds its own rounding (``evaluate``'s bound).
"""

from __future__ import annotations

import math
import sys
from fractions import Fraction
from typing import TYPE_CHECKING, Any, Generic, NamedTuple, Self, TypeVar

import numpy as np

from polarcad.core import _checks
from polarcad.core.base import CurveBase
from polarcad.core.kernels import nli, reduction
from polarcad.core.types import Real, Scalar
from polarcad.errors import InvalidParameterError, UnsupportedOperationError

if TYPE_CHECKING:
    from polarcad.core.bezier import BezierCurve
    from polarcad.core.bspline import BSplineCurve

__all__ = ["FLOOR", "MAX_SPLITS", "REMOVAL_ULPS", "ReduceMixin", "Reduced", "point_scale"]

T = TypeVar("T", covariant=True)

EPS = sys.float_info.epsilon

REMOVAL_ULPS = 256
"""A float64 ``remove_knot(..., tolerance=None)`` accepts up to ``REMOVAL_ULPS * degree * eps * scale * W + FLOOR``.

``scale`` is :func:`point_scale` (max |P_i|), ``W`` = max w_i / min w_i (1 for a
polynomial curve). It is what re-removing a knot that ``insert_knot`` put in costs
in float64, certification included. Measured: at most 18.4 d eps S over 300 random
polynomial curves of degree 1 to 9 (the float64 certificate's own a-priori rounding
term most of it), but up to 66 d eps S W for rational curves with a knot close to an
end (Tiller's sweeps divide by alpha = (u - t_i) / (t_(i+d+1) - t_i), small there;
found by the suite's Hypothesis test once; 44 was the worst of 1,500 further random
cases): 256 keeps a factor of about 4 over the worst seen. It is an
acceptance threshold, not a derived bound; the deviation returned is certified.
"""

FLOOR = 2.0**-1000
"""The absolute part of the float64 removal tolerance: what certifying in float64 costs near underflow."""

MAX_SPLITS = 30
"""``to_max_degree`` halves a piece at most this many times before it gives up (naming the bound reached)."""


class Reduced(NamedTuple, Generic[T]):
    """What an export with ``degree_tolerance=`` gives: the exported object, the certified bound, the curve exported.

    ``value`` is the OCCT curve, ``TopoDS_Edge`` or framework edge; ``bound`` a
    float64 upper bound on max_t |C(t) - R(t)| between the curve given and the
    curve exported (0.0 when the degree was already at most 25 and the curve
    went out as it is); ``curve`` the polarcad curve exported (a C0
    ``BSplineCurve`` of degree 25 when the degree was above 25).

    >>> Reduced("edge", 0.0, None).bound
    0.0
    """

    value: T
    bound: float
    curve: BezierCurve | BSplineCurve


def _removal_tolerance(spline: CurveBase) -> float:
    """The default tolerance of a float64 removal: REMOVAL_ULPS * d * eps * S * W + FLOOR (W = max w / min w, 1 if polynomial)."""
    spread = 1.0 if spline.weights is None else float(spline.weights.max() / spline.weights.min())
    return REMOVAL_ULPS * spline.degree * EPS * point_scale(spline) * spread + FLOOR


def point_scale(curve: CurveBase) -> float:
    """The scale S of a curve's accuracy statements here: max_i |P_i| (Euclidean), at least the smallest normal float.

    >>> import polarcad
    >>> point_scale(polarcad.BezierCurve([[3.0, 4.0], [0.0, 1.0]]))
    5.0
    """
    points = np.asarray(curve.points, dtype=np.float64)
    return max(float(reduction.row_norms(points).max()), sys.float_info.min)


def _count(times: Any, least: int = 1, what: str = "times") -> int:
    if isinstance(times, (bool, np.bool_)) or not isinstance(times, (int, np.integer)) or times < least:
        raise InvalidParameterError(f"{what} must be an integer >= {least}, got {times!r}")
    return int(times)


def _tolerance(tolerance: Any, required: bool = False) -> float | None:
    if tolerance is None and not required:
        return None
    if isinstance(tolerance, (bool, np.bool_)) or not isinstance(tolerance, (int, float, Fraction, np.integer, np.floating)):
        raise InvalidParameterError(f"tolerance must be a finite real >= 0, got {tolerance!r}")
    value = float(tolerance)
    if not (math.isfinite(value) and value >= 0):
        raise InvalidParameterError(f"tolerance must be a finite real >= 0, got {value}")
    return value


def _exact_values(curve: CurveBase, lo: int = 0, hi: int | None = None) -> np.ndarray:
    """The exact homogeneous values (or points) of rows lo .. hi - 1 of a curve (a float curve's converted exactly)."""
    points = reduction.exact_array(np.asarray(curve.points[lo:hi]))
    if curve.weights is None:
        return points
    weights = reduction.exact_array(np.asarray(curve.weights[lo:hi]))
    return np.concatenate([points * weights[:, None], weights[:, None]], axis=1)


def _reduce_piece(piece: BezierCurve, reference: np.ndarray | None, times: int) -> tuple[BezierCurve | None, float]:
    """The piece written with degree d - times (ends kept) and the certified bound against ``reference`` (exact values).

    ``reference`` None: the piece is its own reference (a float64 polynomial piece certified in float64).
    """
    from polarcad.core.bezier import BezierCurve

    exact = piece.is_exact
    reduced = reduction.reduce_values(piece._values(), times, exact)
    if reference is None:
        checked = _checks.check_result(reduced, "the reduced curve")
        return BezierCurve._trusted(checked, None, False), reduction.float_elevation_bound(piece.points, checked, times)
    if piece.weights is None:
        result = BezierCurve._trusted(_checks.check_result(reduced, "the reduced curve"), None, exact)
    else:
        weights = np.array(reduced[:, -1])
        if not bool((weights > 0).all()):
            return None, math.inf
        points = _checks.check_result(reduced[:, :-1] / weights[:, None], "the reduced curve")
        points[0], points[-1] = piece.points[0], piece.points[-1]  # the ends, bit for bit
        weights[0], weights[-1] = piece.weights[0], piece.weights[-1]
        result = BezierCurve._trusted(points, weights, exact)
    elevated = nli.elevate_kernel(_exact_values(result), times, True)
    return result, reduction.deviation_bound(reference, elevated, piece.is_rational, bezier=True)


def _refuse(what: str, bound: float, tolerance: float | None) -> None:
    if tolerance is not None and not bound <= tolerance:
        raise InvalidParameterError(
            f"{what}: expected a deviation of at most the tolerance {tolerance!r}, got a certified bound of {bound!r} "
            "(raise the tolerance, or split the curve first; to_max_degree subdivides until a tolerance is met)"
        )


def _removal(spline: BSplineCurve, knot: Real, times: int) -> tuple[BSplineCurve | None, float]:
    """Remove ``knot`` ``times`` times (Tiller, one at a time); the certified deviation (inf: weights not positive)."""
    p, rational = spline.degree, spline.is_rational
    total = Fraction(0)
    for _ in range(times):
        hits = np.flatnonzero(spline.knots == knot)
        r, s = int(hits[-1]), int(hits.size)
        first, last = r - p, r - s
        knots = list(spline.knots[first - 1 : last + p + 2])  # the window Tiller reads, shifted by first - 1
        full = spline._values()
        window, _ = reduction.remove_once(full[first - 1 : last + 2], knots, p, p + 1, s)
        values = np.concatenate([full[: first - 1], window, full[last + 2 :]])
        if rational and not bool((values[:, -1] > 0).all()):
            return None, math.inf
        removed = spline._from_values(values, np.delete(spline.knots, r), "the curve with a knot removed")
        # certify: insert the knot back, exactly; the rows it rebuilds against the original's (rational: with the
        # neighbours whose basis functions overlap theirs, for the weights and points the quotient bound needs)
        if not (rational or spline.is_exact):  # a float64 polynomial: certified in float64 (a-priori rounding bound)
            step = reduction.float_reinsertion_bound(full[first - 1 : last + 2], window, knots, p, p + 1, s)
        else:
            lo, hi = (max(0, first - 1 - p), min(len(full), last + 2 + p)) if rational else (first, last + 1)
            before = _exact_values(spline, lo, hi)
            rebuilt = reduction.reinsert_values(
                _exact_values(removed, first - 1, last + 1), list(reduction.exact_array(np.array(knots))), p, p + 1, s
            )
            other = before.copy()
            other[first - lo : last + 1 - lo] = rebuilt
            step = reduction.deviation_bound(before, other, rational)
        if not math.isfinite(step):
            return None, math.inf
        total += Fraction(step)
        spline = removed
    return spline, reduction.float_up(total)


def _smooth(spline: BSplineCurve) -> tuple[BSplineCurve, float]:
    """Remove every interior knot as often as the curve allows (exact: deviation 0; float: the default tolerance)."""
    tolerance = 0.0 if spline.is_exact else _removal_tolerance(spline)
    total = Fraction(0)
    start, end = spline.domain
    for knot in sorted({k for k in spline.knots if start < k < end}):
        while any(k == knot for k in spline.knots):
            removed, deviation = _removal(spline, knot, 1)
            if removed is None or not deviation <= tolerance:
                break
            spline, total = removed, total + Fraction(deviation)
    return spline, reduction.float_up(total)


def _projected(values: np.ndarray, rational: bool) -> tuple[np.ndarray, np.ndarray | None]:
    """Exact homogeneous values as (points, weights) (the weights positive: a positive curve's pieces stay positive)."""
    if not rational:
        return values, None
    weights = np.array(values[:, -1])
    return values[:, :-1] / weights[:, None], weights


def _piecewise(curve: CurveBase, max_degree: int, tolerance: float, float64: bool) -> tuple[BSplineCurve, float]:
    """Each span reduced to ``max_degree``, halved until its bound meets ``tolerance``; the C0 B-spline and the max bound."""
    from polarcad.core.bezier import BezierCurve
    from polarcad.core.bspline import BSplineCurve
    from polarcad.core.pieces import bezier_spans

    exact, times = curve.is_exact and not float64, curve.degree - max_degree
    pieces: list[BezierCurve] = []
    breaks: list[Real] = []
    worst = 0.0
    spans = bezier_spans(curve.to_exact())
    for span in spans:
        stack: list[tuple[BezierCurve, Fraction, Fraction, int]] = [(span.piece, Fraction(span.start), Fraction(span.end), 0)]
        while stack:
            piece, a, b, depth = stack.pop()
            work = piece if exact else piece.to_float()
            reduced, bound = _reduce_piece(work, piece._values(), times)
            if reduced is not None and bound <= tolerance:
                pieces.append(reduced)
                breaks.append(a if exact else float(a))
                worst = max(worst, bound)
                continue
            if depth >= MAX_SPLITS:
                where = f"[{float(a)!r}, {float(b)!r}]"
                _refuse(f"to_max_degree could not reach degree {max_degree} on {where} after {depth} halvings", bound, tolerance)
            middle = Fraction((a + b) / 2) if exact else Fraction(float(a) + (float(b) - float(a)) / 2)
            halves = reduction.subdivide(piece._values(), (middle - a) / (b - a))
            left, right = (BezierCurve._trusted(*_projected(values, piece.is_rational), True) for values in halves)
            stack += [(right, middle, b, depth + 1), (left, a, middle, depth + 1)]
    breaks.append(spans[-1].end if exact else float(spans[-1].end))
    return BSplineCurve.from_bezier_pieces(pieces, np.array(breaks, dtype=object if exact else np.float64)), worst


class ReduceMixin(CurveBase):
    """The methods of :mod:`polarcad.core.reduce` (a mixin of both curve classes).

    Examples
    --------
    >>> import polarcad
    >>> issubclass(polarcad.BezierCurve, ReduceMixin)
    True
    """

    __slots__ = ()

    def reduce_degree(self, times: int = 1, tolerance: float | None = None) -> tuple[Self, float]:
        """The curve written with degree d - times, and a certified bound on max |C(t) - R(t)| over the range.

        The reduction keeps both ends (R_0 = P_0, R_m = P_d on every Bezier
        piece) and takes the interior control points that minimise the sum of
        squared control-point differences once R is elevated back (least
        squares, exact with Fractions). Rational curves reduce their homogeneous
        points. A B-spline reduces each span and rejoins the pieces (C0 at every
        knot), then removes each interior knot as often as that changes the
        curve by nothing (exact mode) or by at most the :data:`REMOVAL_ULPS`
        tolerance (float64; added to the bound): the result is as smooth as the
        reduced pieces allow, and an elevated B-spline gets its knot vector back.

        Accuracy: an exactly elevated curve (``c.elevate(times)``) is recognised:
        in exact mode the original points come back and the bound is 0; in
        float64 the points come back within ``8 d eps S W`` and the bound says so
        (``S`` = :func:`point_scale`, ``W`` = max w_i / min w_i, 1 for a
        polynomial curve; plus :data:`FLOOR` = 2**-1000 for subnormal
        coordinates; tested). In general the bound is
        max_i |P_i - E(R)_i| (rounded up; for rational curves the weight-quotient
        bound of :mod:`polarcad.core.kernels.reduction`) and holds at EVERY
        parameter of the range; the tests check it at dense samples exactly.

        Parameters
        ----------
        times : int
            How many degrees to drop (>= 1; the result's degree must stay >= 1).
        tolerance : float, optional
            When given, a bound above it raises (nothing is subdivided here:
            :meth:`to_max_degree` subdivides).

        Returns
        -------
        (curve, bound)
            The same class, arithmetic and parameter range; the bound a float.

        Raises
        ------
        InvalidParameterError
            Bad ``times`` / ``tolerance``, or a bound above ``tolerance`` (the message names both).
        UnsupportedOperationError
            A rational reduction whose weights are not all positive (no certified bound).

        Examples
        --------
        >>> from fractions import Fraction as F
        >>> import polarcad
        >>> line = polarcad.BezierCurve([[F(0), F(0)], [F(3), F(1)]])
        >>> reduced, bound = line.elevate(2).reduce_degree(2)
        >>> reduced == line, bound
        (True, 0.0)
        >>> arch, bound = polarcad.BezierCurve([[0.0], [1.0], [0.0]]).reduce_degree()
        >>> arch.points[:, 0].tolist(), bool(0.5 <= bound < 0.5 + 1e-14)   # the chord; max |2 t (1 - t)| = 0.5
        ([0.0, 0.0], True)
        """
        from polarcad.core.bezier import BezierCurve

        count, limit = _count(times), _tolerance(tolerance)
        if self.degree - count < 1:
            raise InvalidParameterError(f"reduce_degree needs degree - times >= 1, got degree {self.degree} and times {count}")
        if isinstance(self, BezierCurve):
            own = None if not (self.is_exact or self.is_rational) else _exact_values(self)
            reduced, bound = _reduce_piece(self, own, count)
            if reduced is None:
                raise UnsupportedOperationError(
                    "the reduced rational curve has weights that are not all positive: no certified bound; split it first"
                )
            _refuse(f"reduce_degree({count}) of a degree {self.degree} curve", bound, limit)
            return reduced, bound  # type: ignore[return-value]  # Self is BezierCurve here
        return self._reduce_spline(count, limit)  # type: ignore[return-value]  # Self is BSplineCurve here

    def _reduce_spline(self, times: int, tolerance: float | None) -> tuple[BSplineCurve, float]:
        from polarcad.core.bspline import BSplineCurve
        from polarcad.core.pieces import bezier_spans

        assert isinstance(self, BSplineCurve)
        pieces, worst = [], 0.0
        references = bezier_spans(self.to_exact()) if not self.is_exact else None
        for k, span in enumerate(bezier_spans(self)):
            reference = span.piece if references is None else references[k].piece
            reduced, bound = _reduce_piece(span.piece, _exact_values(reference), times)
            if reduced is None:
                raise UnsupportedOperationError(
                    f"span {k} reduced has weights that are not all positive: no certified bound; split it first"
                )
            pieces.append(reduced)
            worst = max(worst, bound)
        breaks = [span.start for span in bezier_spans(self)] + [self.domain[1]]
        joined = BSplineCurve.from_bezier_pieces(pieces, np.array(breaks, dtype=object if self.is_exact else np.float64))
        smooth, extra = _smooth(joined)
        bound = reduction.float_up(Fraction(worst) + Fraction(extra))
        _refuse(f"reduce_degree({times}) of a degree {self.degree} B-spline", bound, tolerance)
        return smooth, bound

    def remove_knot(self, knot: Scalar, times: int = 1, tolerance: float | None = None) -> tuple[BSplineCurve, float]:
        """The B-spline with the interior knot ``knot`` removed ``times`` times, and the certified deviation.

        Tiller's algorithm (The NURBS Book, A5.8; rational curves on their
        homogeneous points). The deviation max_t |C(t) - R(t)| is certified by
        inserting the knot back into R exactly and bounding the control-point
        differences (partition of unity); over several removals the steps' bounds add.

        Accuracy: exact mode removes a removable knot exactly (deviation 0, the
        curve is the original: ``c.insert_knot(u).remove_knot(u)[0] == c``);
        float64 re-removes a knot that ``insert_knot`` put in with a deviation of
        at most ``REMOVAL_ULPS * d * eps * S * W + FLOOR`` (``S`` = :func:`point_scale`,
        ``W`` = max w_i / min w_i, 1 for a polynomial curve, :data:`FLOOR` = 2**-1000; tested).

        Parameters
        ----------
        knot : real
            A knot strictly inside the domain, of multiplicity >= ``times``.
        times : int
            How many times to remove it (>= 1).
        tolerance : float, optional
            The largest deviation accepted. None: the curve must allow the
            removal -- deviation 0 in exact mode, at most
            ``REMOVAL_ULPS * d * eps * S * W + FLOOR`` in float64.

        Returns
        -------
        (curve, deviation)
            The BSplineCurve with the knot's multiplicity lowered, and the bound.

        Raises
        ------
        InvalidParameterError
            The knot is not in the knot vector, is an end knot or outside the
            domain, has multiplicity below ``times``, or the deviation exceeds
            the tolerance (the message names the knot, the deviation and the tolerance).
        UnsupportedOperationError
            On a BezierCurve (it has no knots; split a B-spline or write it as one first).

        Examples
        --------
        >>> from fractions import Fraction as F
        >>> import polarcad
        >>> spline = polarcad.BSplineCurve([[F(0)], [F(1)], [F(3)], [F(4)]], [0, 0, 0, F(1, 2), 1, 1, 1])
        >>> back, deviation = spline.insert_knot(F(1, 4)).remove_knot(F(1, 4))
        >>> back == spline, deviation
        (True, 0.0)
        """
        from polarcad.core.bspline import BSplineCurve

        if not isinstance(self, BSplineCurve):
            raise UnsupportedOperationError(
                f"remove_knot needs a polarcad.BSplineCurve, got a {type(self).__name__} (a Bezier curve has no interior knots)"
            )
        count, limit = _count(times), _tolerance(tolerance)
        value = _checks.as_parameter(knot, self.is_exact, "the knot")
        start, end = self.domain
        multiplicity = int(np.count_nonzero(self.knots == value))
        shown = _checks.format_number(value)
        if multiplicity == 0:
            raise InvalidParameterError(
                f"the knot to remove must be one of the curve's knots, got {shown}, which is not in the knot vector"
            )
        if not start < value < end:
            domain = f"[{_checks.format_number(start)}, {_checks.format_number(end)}]"
            raise InvalidParameterError(
                f"only interior knots can be removed: expected a knot strictly inside the domain {domain}, got {shown}"
            )
        if multiplicity < count:
            raise InvalidParameterError(f"the knot {shown} has multiplicity {multiplicity}: it cannot be removed {count} times")
        if limit is None:
            limit = 0.0 if self.is_exact else _removal_tolerance(self)
        removed, deviation = _removal(self, value, count)
        if removed is None or not deviation <= limit:
            achieved = "no certified bound (a weight would not be positive)" if removed is None else f"a deviation of {deviation!r}"
            raise InvalidParameterError(f"removing the knot {shown} {count} time(s) gives {achieved}, more than the tolerance {limit!r}")
        return removed, deviation

    def to_max_degree(self, max_degree: int, tolerance: float, *, float64: bool = False) -> tuple[BSplineCurve, float]:
        """The curve as a C0 B-spline of degree <= ``max_degree``, each piece within ``tolerance``; the certified bound.

        A curve of degree <= ``max_degree`` is returned as it is (as a
        BSplineCurve; bound 0). Otherwise each span is reduced (as
        :meth:`reduce_degree` does) and halved, over its native parameters, until
        its certified bound is at most ``tolerance``; the pieces are joined C0
        (knots of multiplicity ``max_degree``). This is what the OCCT export's
        ``degree_tolerance=`` option runs for curves above degree 25.

        Accuracy: the returned bound (the largest piece's) holds at every
        parameter of the domain against the exact curve; it is <= ``tolerance``.

        ``float64=True`` computes the pieces in float64 even for an exact curve
        (a float64 result; the bound still against the exact curve given): what
        the OCCT export uses.

        Raises
        ------
        InvalidParameterError
            ``max_degree`` < 1, a bad ``tolerance``, or a piece that still misses
            ``tolerance`` after :data:`MAX_SPLITS` halvings (named with its bound).

        Examples
        --------
        >>> import numpy as np
        >>> import polarcad
        >>> curve = polarcad.BezierCurve(np.random.default_rng(3).normal(size=(31, 3)))
        >>> spline, bound = curve.to_max_degree(25, 1e-9)
        >>> spline.degree, bound <= 1e-9
        (25, True)
        """
        from polarcad.core.bezier import BezierCurve
        from polarcad.core.bspline import BSplineCurve

        degree, limit = _count(max_degree, what="max_degree"), _tolerance(tolerance, required=True)
        assert limit is not None
        if self.degree <= degree:
            if isinstance(self, BezierCurve):
                return BSplineCurve.from_bezier(self), 0.0
            assert isinstance(self, BSplineCurve)
            return self, 0.0
        return _piecewise(self, degree, limit, bool(float64))
