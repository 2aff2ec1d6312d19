"""B-spline curves (polynomial and rational, clamped or not): thin methods over :mod:`polarcad.core.kernels.deboor`.

On each non-empty span [t_k, t_(k+1)] a B-spline is a polynomial with polar
form F_k, and its de Boor points are blossom values P_j = F_k[t_(j+1), .., t_(j+d)]:
knot insertion, Bezier extraction, trimming and elevation are blossom
evaluations, done (and their accuracy documented) by the kernels; this module
checks the input once and keeps the curve a value. A B-spline keeps its knots'
parameters (:meth:`BSplineCurve.trim`, :meth:`BSplineCurve.split`); its domain
is [t_d, t_(n+1)], and parameters outside it are refused unless
``extrapolate=True`` (the first or last span's polynomial extends).

Longer than 500 lines because the class is the public edge of every B-spline
operation (each method's checks and runnable examples) and holds the trim fast
path of issue 17 (:meth:`BSplineCurve._far_trim`: the curve's own bytes, read
without numpy calls), which needs the class's private table.
"""

from __future__ import annotations

import bisect
import math
import struct
import warnings
from collections.abc import Sequence
from typing import Any

import numpy as np

from polarcad.core import _checks
from polarcad.core._numbers import as_flag, check_batch
from polarcad.core.bezier import BezierCurve
from polarcad.core.kernels import deboor, rational
from polarcad.core.kernels import knots as knot_kernels
from polarcad.core.queries import CurveQueries
from polarcad.core.types import KnotsLike, ParametersLike, PointsLike, Real, Scalar, WeightsLike
from polarcad.errors import InvalidCurveError, InvalidParameterError

__all__ = ["BSplineCurve"]

_format_number = _checks.format_number
_FLOATS = (float, np.float64)


class _Packers(dict[int, struct.Struct]):
    """``struct.Struct("<count>d")`` for each count, made once (the bytes of a few float64, native order)."""

    def __missing__(self, count: int) -> struct.Struct:
        packer = self[count] = struct.Struct(f"={count}d")
        return packer


_PACK = _Packers()


class BSplineCurve(CurveQueries):
    """A B-spline curve of degree d >= 1, polynomial or rational, in any dimension.

    Parameters
    ----------
    points : array_like, shape (n + 1, dim)
        The control (de Boor) points.
    knots : array_like, shape (n + d + 2,)
        The full knot vector, non-decreasing and finite; the degree is
        ``len(knots) - len(points) - 1``. Clamped or not, uniform or not.
        Interior multiplicity <= d, end multiplicity <= d + 1.
    weights : array_like, shape (n + 1,), optional
        Positive finite weights (rational curve).

    Raises
    ------
    InvalidCurveError
        For every violation above, naming the value and where it is.

    Examples
    --------
    >>> import polarcad
    >>> curve = polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1])
    >>> curve
    BSplineCurve(degree=2, dim=2, polynomial, float64, points=[[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]],
                 knots=[0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0])
    >>> curve(0.5)
    array([2., 2.])
    >>> [piece.points.tolist() for piece in curve.bezier_pieces()]
    [[[0.0, 0.0], [1.0, 2.0], [2.0, 2.0]], [[2.0, 2.0], [3.0, 2.0], [4.0, 0.0]]]
    """

    __slots__ = ("_points", "_weights", "_knots", "_exact", "_span_cache", "_trim_cache")
    _extra_fields = ("knots",)
    _caches = ("_span_cache", "_trim_cache")
    _repr_limit = 8

    _knots: np.ndarray
    _span_cache: deboor.SpanTable | None
    _trim_cache: tuple[Any, ...] | None

    def __init__(self, points: PointsLike, knots: KnotsLike, weights: WeightsLike | None = None) -> None:
        converted_points, converted_weights, exact, (converted_knots,) = _checks.curve_arrays(
            points, weights, "a B-spline", knots=knots
        )
        knot_kernels.check_knots(converted_knots, converted_points.shape[0])
        self._assign(converted_points, converted_weights, exact, converted_knots)

    @classmethod
    def _from_immutable(cls, points: np.ndarray, knots: np.ndarray) -> BSplineCurve:
        """A float64 polynomial curve from arrays polarcad just wrote into immutable bytes: no check, no copy, no freeze.

        The lean :meth:`_trusted` of the fast paths (every array must already be
        what :func:`polarcad.core._numbers.immutable` returns for it).
        """
        curve = object.__new__(cls)
        _set_points(curve, points)  # the slots' own setters: half the cost of object.__setattr__ by name
        _set_weights(curve, None)
        _set_exact(curve, False)
        _set_knots(curve, knots)
        _set_span_cache(curve, None)
        _set_trim_cache(curve, None)
        return curve

    def _trim_table(self) -> tuple[Any, ...]:
        """What :meth:`_far_trim` reads of this curve, made once: () when it does not apply (exact, rational, not contiguous).

        The degree, dimension and domain as Python numbers, the knots as a
        float memoryview (``bisect`` reads it without numpy scalars), the bytes
        of the knots and of the points (``struct`` and ``bytes.join`` read
        them without a copy), the packers of the rows around an end and the
        triangles' kernel (:func:`~polarcad.core.kernels.deboor.far_trim_kernel`).
        """
        points, knots = self._points, self._knots
        table: tuple[Any, ...] = ()
        if self._weights is None and not self._exact and points.flags.c_contiguous and knots.flags.c_contiguous:
            d, dim = self.degree, points.shape[1]
            low, high = knots.item(d), knots.item(points.shape[0])
            point_bytes, knot_bytes = points.data.cast("B"), knots.data.cast("B")
            packers = _PACK[(d + 1) * dim].unpack_from, _PACK[2 * d].unpack_from, _PACK[2 * d * dim].pack, _PACK[1].pack
            kernel = deboor.far_trim_kernel(d, dim)
            table = (d, dim, low, high, knot_bytes.cast("d"), knot_bytes, point_bytes, *packers, kernel)
        object.__setattr__(self, "_trim_cache", table)
        return table

    def _span_table(self) -> deboor.SpanTable:
        """The non-empty spans' knot indices and left knots (computed once, when first needed)."""
        if self._span_cache is None:
            spans, lefts = knot_kernels.span_table(self._knots, self.degree, self._points.shape[0])
            object.__setattr__(self, "_span_cache", (spans, _checks.frozen(lefts)))
        assert self._span_cache is not None
        return self._span_cache

    @classmethod
    def from_bezier(cls, curve: BezierCurve, domain: tuple[Scalar, Scalar] = (0, 1)) -> BSplineCurve:
        """The Bezier curve as a clamped B-spline on ``domain`` (one span).

        >>> import polarcad
        >>> BSplineCurve.from_bezier(polarcad.BezierCurve([[0.0], [1.0]])).knots.tolist()
        [0.0, 0.0, 1.0, 1.0]
        """
        if not isinstance(curve, BezierCurve):
            raise InvalidCurveError(f"from_bezier needs a polarcad.BezierCurve, got {type(curve).__name__}")
        if curve.degree < 1:
            raise InvalidCurveError("a B-spline needs degree >= 1, got a degree 0 Bezier curve")
        if not isinstance(domain, (tuple, list, np.ndarray)) or len(domain) != 2:
            raise InvalidParameterError(f"the domain must be a pair (a, b), got {_checks.describe(domain)}")
        start, end = (_checks.as_parameter(x, curve.is_exact, "the domain") for x in domain)
        if not start < end:
            raise InvalidParameterError(f"the domain must be an interval [a, b] with a < b, got [{start}, {end}]")
        knots = np.array([start] * (curve.degree + 1) + [end] * (curve.degree + 1), dtype=object if curve.is_exact else np.float64)
        weights = None if curve.weights is None else np.array(curve.weights)
        return cls._trusted(np.array(curve.points), weights, curve.is_exact, knots)

    @classmethod
    def from_bezier_pieces(cls, pieces: Sequence[BezierCurve], breaks: ParametersLike) -> BSplineCurve:
        """Consecutive Bezier pieces of one degree as one clamped B-spline; piece k on [breaks[k], breaks[k+1]].

        Interior knots get multiplicity d (the representation is C0; the curve
        is as smooth as the pieces are). Consecutive pieces must join exactly:
        the last control point (and weight) of one is the first of the next.

        >>> import polarcad
        >>> left, right = polarcad.BezierCurve([[0.0], [1.0], [4.0]]).split(0.5)
        >>> spline = BSplineCurve.from_bezier_pieces([left, right], [0.0, 0.5, 1.0])
        >>> spline.knots.tolist(), spline(0.75).tolist()
        ([0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 1.0], [2.625])
        """
        pieces = list(pieces)
        if not pieces or not all(isinstance(piece, BezierCurve) for piece in pieces):
            raise InvalidCurveError("from_bezier_pieces needs a non-empty sequence of polarcad.BezierCurve")
        degree, is_rational, exact = pieces[0].degree, pieces[0].is_rational, pieces[0].is_exact
        if any((p.degree, p.is_rational, p.is_exact, p.dim) != (degree, is_rational, exact, pieces[0].dim) for p in pieces):
            raise InvalidCurveError("from_bezier_pieces needs pieces of one degree, dimension, kind and arithmetic")
        if degree < 1:
            raise InvalidCurveError("a B-spline needs degree >= 1, got degree 0 pieces")
        bounds = list(_checks.as_parameters(breaks, exact, "breaks"))
        if len(bounds) != len(pieces) + 1 or any(not x < y for x, y in zip(bounds, bounds[1:], strict=False)):
            raise InvalidParameterError(f"expected {len(pieces) + 1} strictly increasing breaks for {len(pieces)} pieces, got {bounds}")
        for k, (left, right) in enumerate(zip(pieces, pieces[1:], strict=False)):
            same = bool((left.points[-1] == right.points[0]).all())
            if is_rational:
                same = same and bool(_weights_of(left)[-1] == _weights_of(right)[0])
            if not same:
                raise InvalidCurveError(f"pieces {k + 1} and {k + 2} do not join exactly (the last and first control points differ)")
        points = np.concatenate([pieces[0].points] + [piece.points[1:] for piece in pieces[1:]])
        weights = None
        if is_rational:
            weights = np.concatenate([_weights_of(pieces[0])] + [_weights_of(piece)[1:] for piece in pieces[1:]])
        inner = [b for b in bounds[1:-1] for _ in range(degree)]
        knots = [bounds[0]] * (degree + 1) + inner + [bounds[-1]] * (degree + 1)
        return cls._trusted(np.array(points), weights, exact, np.array(knots, dtype=object if exact else np.float64))

    # ------------------------------------------------------------------ attributes
    @property
    def degree(self) -> int:
        """D = number of knots - number of points - 1."""
        return self._knots.shape[0] - self._points.shape[0] - 1

    @property
    def knots(self) -> np.ndarray:
        """The full knot vector, read-only ``(n + d + 2,)``."""
        return self._knots

    @property
    def domain(self) -> tuple[Real, Real]:
        """(t_d, t_(n+1)): where the curve is defined without extrapolation."""
        start: Real = self._knots[self.degree]
        end: Real = self._knots[int(self._points.shape[0])]
        return (start, end) if self._exact else (float(start), float(end))

    @property
    def spans(self) -> tuple[int, ...]:
        """The knot indices k of the non-empty spans [t_k, t_(k+1)] inside the domain."""
        return self._span_table()[0]

    @property
    def is_clamped(self) -> bool:
        """True when both ends have knots of multiplicity d + 1 (the curve starts at P_0, ends at P_n)."""
        d = self.degree
        return bool(self._knots[0] == self._knots[d] and self._knots[-1] == self._knots[-1 - d])

    def _checked_projection(self, values: np.ndarray, what: str) -> np.ndarray:
        points, _ = self._project(values)
        return _checks.check_result(np.array(points), what)

    def _parameter(self, value: Scalar, what: str, extrapolate: bool) -> Real:
        extrapolate = as_flag(extrapolate, "extrapolate")
        parameter = _checks.as_parameter(value, self._exact, what)
        start, end = self.domain
        if not extrapolate and not start <= parameter <= end:
            raise InvalidParameterError(
                f"{what} must lie in the domain [{_format_number(start)}, {_format_number(end)}], got {parameter} "
                "(pass extrapolate=True to extend the first or last span's polynomial)"
            )
        return parameter

    def _blossoms(self, spans: np.ndarray, arguments: Sequence[Any]) -> np.ndarray:
        return deboor.span_blossoms(self._values(), self._knots, self.degree, spans, arguments)

    # ------------------------------------------------------------------ polar form and values
    @_checks.quiet
    def blossom(self, span: int, *us: Scalar) -> np.ndarray:
        """The polar form F_k[u_1, .., u_d] of span k's polynomial.

        Parameters
        ----------
        span : int
            The knot index k of a non-empty span (one of :attr:`spans`).
        *us : real
            Exactly ``degree`` arguments, any real values.

        Examples
        --------
        >>> curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> curve.blossom(2, 0.0, 0.5)   # P_1 = F_2[t_2, t_3]
        array([1.])
        """
        if isinstance(span, bool) or not isinstance(span, (int, np.integer)) or int(span) not in self._span_table()[0]:
            spans = list(self._span_table()[0])
            raise InvalidParameterError(f"span must be the knot index of a non-empty span, one of {spans}; got {span!r}")
        if len(us) != self.degree:
            raise InvalidParameterError(f"a degree {self.degree} span's polar form takes exactly {self.degree} arguments, got {len(us)}")
        arguments = [_checks.as_parameter(u, self._exact, f"blossom argument {k + 1}") for k, u in enumerate(us)]
        value = self._blossoms(np.array([int(span)], dtype=np.intp), arguments)[0]
        return _checks.frozen(self._checked_projection(value, "the blossom"))

    @_checks.quiet
    def evaluate(self, ts: ParametersLike, extrapolate: bool = False) -> np.ndarray:
        """The curve at many parameters (de Boor, vectorised over the parameters).

        Examples
        --------
        >>> curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> curve.evaluate([0.0, 0.25, 1.0])
        array([[0.],
               [1.],
               [4.]])
        """
        extrapolate = as_flag(extrapolate, "extrapolate")
        check_batch(_checks.batch_rows(ts), 8 * (4 * (self.dim + 1) + 2 * self.degree + 4), "evaluate")
        parameters = _checks.as_parameters(ts, self._exact, "parameters")
        if parameters.shape[0] == 0:
            return _checks.frozen(np.zeros((0, self.dim), dtype=object if self._exact else np.float64))
        start, end = self.domain
        if not extrapolate:
            outside = [p for p in parameters if not start <= p <= end]
            if outside:
                self._parameter(outside[0], "parameters", False)
        spans = knot_kernels.span_indices(*self._span_table(), parameters)
        values = self._blossoms(spans, [parameters] * self.degree)
        return _checks.frozen(self._checked_projection(values, "the curve's values"))

    def __call__(self, t: Scalar, extrapolate: bool = False) -> np.ndarray:
        """The point at one parameter.

        >>> BSplineCurve([[0.0], [2.0]], [0, 0, 1, 1])(0.25)
        array([0.5])
        """
        parameter = self._parameter(t, "parameter", extrapolate)
        return self.evaluate(np.array([parameter], dtype=object if self._exact else np.float64), extrapolate=True)[0]

    # ------------------------------------------------------------------ refinement through blossoms
    def _from_values(self, values: np.ndarray, knots: np.ndarray, what: str) -> BSplineCurve:
        """A curve from kernel results: projected, with weights made positive."""
        if self._weights is None:
            return BSplineCurve._trusted(_checks.check_result(np.array(values), what), None, self._exact, np.array(knots))
        values = values * rational.weight_sign(values[:, -1], what)
        weights = _checks.check_result(np.array(values[:, -1]), what)
        points = _checks.check_result(values[:, :-1] / weights[:, None], what)
        return BSplineCurve._trusted(np.array(points), np.array(weights), self._exact, np.array(knots))

    def _knot_array(self, values: list[Any]) -> np.ndarray:
        return np.array(values, dtype=object if self._exact else np.float64)

    def insert_knot(self, u: Scalar, times: int = 1) -> BSplineCurve:
        """The same curve with the knot u inserted ``times`` times (Boehm, through blossoms).

        u must lie in the domain; the resulting multiplicity may not exceed the
        degree (d + 1 at the extreme knot values). Every new control point is a
        convex combination of two old ones (so float64 errors stay at a few eps
        of the curve's own scale); control points the insertion does not touch
        come back bit for bit; exact in Fraction mode. The work is O(d^2 times)
        on the d + 1 control points of u's span plus one copy of the arrays
        (:func:`~polarcad.core.kernels.deboor.boehm_insert_at`).

        Examples
        --------
        >>> curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> refined = curve.insert_knot(0.25)
        >>> refined.knots.tolist(), refined.points[:, 0].tolist()
        ([0.0, 0.0, 0.0, 0.25, 0.5, 1.0, 1.0, 1.0], [0.0, 0.5, 1.5, 3.0, 4.0])
        """
        if isinstance(times, bool) or not isinstance(times, (int, np.integer)) or times < 1:
            raise InvalidParameterError(f"times must be a positive integer, got {times!r}")
        if type(u) is float:
            refined = self._fast_insert(u, int(times))
            if refined is not None:
                return refined
        return self._insert_knot(u, int(times))

    @_checks.quiet
    def _insert_knot(self, u: Scalar, times: int) -> BSplineCurve:
        """:meth:`insert_knot` in general: every arithmetic and kind, and every error."""
        parameter = self._parameter(u, "the knot u", False)
        d, knots = self.degree, self._knots
        multiplicity = knot_kernels.multiplicity(knots, parameter) + times
        limit = d + 1 if parameter == knots[0] or parameter == knots[-1] else d
        if multiplicity > limit:
            raise InvalidParameterError(
                f"inserting {_format_number(parameter)} {times} time(s) makes its multiplicity {multiplicity}, "
                f"more than {limit} (the degree{' + 1 at the end knots' if limit == d + 1 else ''})"
            )
        span = knot_kernels.span_index(*self._span_table(), parameter)
        values, new_knots = deboor.boehm_insert_at(self._values(), knots, span, parameter, times, d)
        return self._from_values(values, new_knots, "the refined curve")

    def _fast_insert(self, u: float, times: int) -> BSplineCurve | None:
        """:meth:`insert_knot` of a float64 polynomial curve at a float u of its domain in one allocation, or None.

        The operations of :func:`~polarcad.core.kernels.deboor.boehm_insert_at`
        in their order on Python floats (IEEE float64, the same bits), on the
        d + 1 rows of u's span read with ``struct``; the rows and knots around
        them are copied once, straight from this curve's memory, into the
        immutable ``bytes`` behind both arrays, and only the new values are
        checked finite. None when :meth:`_trim_table` does not apply, u lies
        outside the domain or its multiplicity would exceed the limit.
        """
        table = self._trim_cache
        if table is None:
            table = self._trim_table()
        if not table:
            return None
        d, dim, low, high, knot_values, knot_bytes, point_bytes, read_rows, read_knots = table[:9]
        if not low <= u <= high:  # outside, or NaN: the general path says so
            return None
        after = bisect.bisect_right(knot_values, u)
        limit = d + 1 if u == knot_values[0] or u == knot_values[-1] else d
        if after - bisect.bisect_left(knot_values, u) + times > limit:  # the general path says so
            return None
        # the span holding u, right-continuous; at the domain's end the last non-empty span
        k = after - 1 if u < high else bisect.bisect_left(knot_values, high) - 1
        row = dim * 8
        flat = read_rows(point_bytes, (k - d) * row)
        window = [flat[i * dim : (i + 1) * dim] for i in range(d + 1)]  # P_(k-d+i), then the refined local rows
        local = list(read_knots(knot_bytes, (k - d + 1) * 8))  # t_(k-d+1+i)
        at_end = u == knot_values[k + 1]
        for step in range(times):
            o = 0 if at_end else step
            s = local[o : o + d].count(u)
            middle = []
            for i in range(o, o + d - s):
                left, right = local[i], local[i + d]
                width = right - left
                alpha, beta = (u - left) / width, (right - u) / width
                if dim == 3:  # unrolled: the same products and sums, a third of the cost
                    (x0, y0, z0), (x1, y1, z1) = window[i], window[i + 1]
                    middle.append((beta * x0 + alpha * x1, beta * y0 + alpha * y1, beta * z0 + alpha * z1))
                else:
                    middle.append(tuple([beta * p + alpha * q for p, q in zip(window[i], window[i + 1], strict=True)]))
            window[o + 1 : o + d - s] = middle
            local.insert(o + d, u)
        new = [x for values in window for x in values]
        total = sum(new)
        if total - total != 0.0 and not all(map(math.isfinite, new)):  # inf or nan somewhere (a finite sum says none)
            _checks.check_result(np.array(new), "the refined curve")
        data = b"".join(
            (
                point_bytes[: (k - d) * row],
                _PACK[len(new)].pack(*new),
                point_bytes[(k + 1) * row :],
                knot_bytes[: (k - d + 1) * 8],
                _PACK[len(local)].pack(*local),
                knot_bytes[(k + d + 1) * 8 :],
            )
        )
        count = self._points.shape[0] + times
        points = np.ndarray((count, dim), np.float64, data)
        return BSplineCurve._from_immutable(points, np.ndarray((count + d + 1,), np.float64, data, count * row))

    @_checks.quiet
    def bezier_pieces(self) -> tuple[BezierCurve, ...]:
        """One Bezier curve per non-empty span, in order; joins bitwise equal.

        Piece k has control points F_k[t_k^(d-i), t_(k+1)^i] (the
        reparametrization property on the span), reparametrized to [0, 1]. Each
        join is computed once and used on both sides; a clamped curve's first
        and last pieces start and end exactly at P_0 and P_n.

        Examples
        --------
        >>> curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> [piece.points[:, 0].tolist() for piece in curve.bezier_pieces()]
        [[0.0, 1.0, 2.0], [2.0, 3.0, 4.0]]
        """
        spans = np.asarray(self._span_table()[0], dtype=np.intp)
        values = deboor.bezier_extraction(self._values(), self._knots, self.degree, spans)  # (m, d + 1, c)
        values[:-1, -1] = values[1:, 0]  # each join once: the next piece's start
        if self.is_clamped:
            values[0, 0], values[-1, -1] = self._values()[0], self._values()[-1]
        what = "a Bezier piece"
        if self._weights is None:
            values = _checks.frozen(_checks.check_result(values, what))
            return tuple(BezierCurve._trusted(piece, None, self._exact) for piece in values)
        weights = _checks.frozen(_checks.check_result(np.ascontiguousarray(values[:, :, -1]), what))
        points = _checks.check_result(values[:, :, :-1] / weights[:, :, None], what)
        if self.is_clamped:  # the curve's own ends, bit for bit (a projection (w P) / w could round)
            points[0, 0], points[-1, -1] = self._points[0], self._points[-1]
        _checks.frozen(points)
        return tuple(BezierCurve._trusted(p, w, self._exact) for p, w in zip(points, weights, strict=True))

    # ------------------------------------------------------------------ pieces over native parameters
    def trim(self, a: Scalar, b: Scalar, extrapolate: bool = False) -> BSplineCurve:
        """The curve exactly on [a, b] over its native parameters, clamped, keeping only the knots inside (a, b).

        A B-spline keeps its knots' parameters (a :meth:`polarcad.BezierCurve.segment`
        is reparametrized to [0, 1] instead): the result's knots are a^(d+1),
        the knots strictly between a and b (with their multiplicities),
        b^(d+1); its control points are blossom values, so the point set and
        the parameter are unchanged: result(t) = curve(t) on [a, b].

        * a == b is refused (:class:`InvalidParameterError`: a B-spline needs a
          non-empty domain);
        * a > b gives the reversed piece on [b, a]: result(t) = curve(a + b - t);
        * outside the domain only with ``extrapolate=True`` (the first or last
          span's polynomial extends).

        Inside the domain it is computed by Boehm knot insertions, or, when at
        least d spans lie between a and b, by the two ends' de Boor triangles
        (every step a convex combination, :mod:`polarcad.core.kernels.deboor`).
        :meth:`split` cuts into consecutive pieces, :meth:`bezier_pieces` into
        Bezier pieces. This was ``segment`` (still there, deprecated).

        Examples
        --------
        >>> curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> piece = curve.trim(0.25, 0.75)
        >>> piece.knots.tolist(), piece.points[:, 0].tolist()
        ([0.25, 0.25, 0.25, 0.5, 0.75, 0.75, 0.75], [1.0, 1.5, 2.5, 3.0])
        >>> curve.trim(0.75, 0.25).domain   # reversed, on the same interval
        (0.25, 0.75)
        """
        if extrapolate is False and type(a) in _FLOATS and type(b) in _FLOATS:
            piece = self._far_trim(float(a), float(b))
            if piece is not None:
                return piece
        return self._trim(a, b, extrapolate)

    def _far_trim(self, start: float, end: float) -> BSplineCurve | None:
        """:meth:`trim` of a float64 polynomial curve on start < end inside the domain with at least d spans between, or None.

        The general path's result bit for bit at a fraction of its cost (the
        issue 17 fast path): two binary searches for the spans, the two de
        Boor triangles in plain floats (:func:`~polarcad.core.kernels.deboor.far_trim_kernel`,
        the same operations), and the result's two arrays written once, into
        one immutable ``bytes`` that backs both: the untouched control points
        and knots are copied straight from this curve's (already checked)
        memory, and only the 2d new points are checked finite. Anything else
        (exact, rational, a > b, fewer than d spans between, NaN, the domain
        itself) returns None.
        """
        table = self._trim_cache
        if table is None:
            table = self._trim_table()
        if not table:
            return None
        d, dim, low, high, knot_values, knot_bytes, point_bytes, read_rows, read_knots, pack_ends, pack_one, kernel = table
        if not low <= start < end <= high or (start == low and end == high):
            return None
        first = bisect.bisect_right(knot_values, start) - 1  # right-continuous: t_k <= start < t_(k+1)
        last = bisect.bisect_left(knot_values, end) - 1  # left-continuous: t_k < end <= t_(k+1)
        if last - first < d:
            return None
        row = dim * 8
        new = kernel(
            read_rows(point_bytes, (first - d) * row),
            read_rows(point_bytes, (last - d) * row),
            read_knots(knot_bytes, (first - d + 1) * 8),
            read_knots(knot_bytes, (last - d + 1) * 8),
            start,
            end,
        )
        total = sum(new)
        if total - total != 0.0 and not all(map(math.isfinite, new)):  # inf or nan somewhere (a finite sum says none)
            _checks.check_result(np.array(new), "the segment")
        new_bytes = pack_ends(*new)
        middle, count = d * row, last - first + d + 1
        data = b"".join(
            (
                new_bytes[:middle],
                point_bytes[first * row : (last - d + 1) * row],
                new_bytes[middle:],
                pack_one(start) * (d + 1),
                knot_bytes[(first + 1) * 8 : (last + 1) * 8],
                pack_one(end) * (d + 1),
            )
        )
        piece = np.ndarray((count, dim), np.float64, data)
        piece_knots = np.ndarray((count + d + 1,), np.float64, data, count * row)
        return BSplineCurve._from_immutable(piece, piece_knots)

    @_checks.quiet
    def _trim(self, a: Scalar, b: Scalar, extrapolate: bool) -> BSplineCurve:
        """:meth:`trim` in general: every arithmetic, rational curves, extrapolation, a > b."""
        start = self._parameter(a, "the interval start a", extrapolate)
        end = self._parameter(b, "the interval end b", extrapolate)
        if start == end:
            raise InvalidParameterError(f"BSplineCurve.trim needs a non-empty interval (a != b), got a = b = {start}")
        if start > end:
            return self.trim(end, start, extrapolate).reverse()
        if (start, end) == self.domain and self.is_clamped:  # the curve itself, bit for bit (no (w P) / w)
            return self
        d = self.degree
        low, high = self.domain
        if not (low <= start and end <= high):  # extrapolation: blossoms of the first / last span
            inside = [k for k in self._knots if max(start, low) < k < min(end, high)]  # beyond: one polynomial
            new_knots = self._knot_array([start] * (d + 1) + inside + [end] * (d + 1))
            values = deboor.refine(self._values(), self._knots, d, self._span_table(), new_knots)
            return self._from_values(values, new_knots, "the refined curve")
        first_span = knot_kernels.span_index(*self._span_table(), start)
        last_span = knot_kernels.span_index(*self._span_table(), end, "left")
        if last_span - first_span >= d:  # far apart: only the two ends' de Boor triangles change
            piece, piece_knots = deboor.far_trim(self._values(), self._knots, d, start, end, (first_span, last_span))
            return self._from_values(piece, piece_knots, "the segment")
        window = slice(first_span - d, last_span + 1)  # the local curve on [t_k(a), t_(k(b)+1)]
        local_knots = list(self._knots[first_span - d : last_span + d + 2])
        piece, piece_knot_list = deboor.boehm_trim(self._values()[window], local_knots, d, start, end)
        return self._from_values(piece, self._knot_array(piece_knot_list), "the segment")

    def segment(self, a: Scalar, b: Scalar, extrapolate: bool = False) -> BSplineCurve:
        """Deprecated alias of :meth:`trim` (kept one release): the piece over native [a, b].

        Emits :class:`DeprecationWarning`. The name ``segment`` is kept for
        :meth:`polarcad.BezierCurve.segment`, which reparametrizes to [0, 1].

        >>> import warnings
        >>> curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> with warnings.catch_warnings():
        ...     warnings.simplefilter("ignore", DeprecationWarning)
        ...     curve.segment(0.25, 0.75) == curve.trim(0.25, 0.75)
        True
        """
        warnings.warn(
            "BSplineCurve.segment is deprecated, use trim: the same piece over native parameters "
            "(BezierCurve.segment reparametrizes to [0, 1])",
            DeprecationWarning,
            stacklevel=2,
        )
        return self.trim(a, b, extrapolate)

    @_checks.quiet
    def split(self, *ts: Scalar) -> tuple[BSplineCurve, ...]:
        """Consecutive clamped pieces of the domain at ts, joins bitwise equal, over native parameters.

        Each piece is :meth:`trim` of its interval, so it keeps the knots'
        parameters (:meth:`polarcad.BezierCurve.split` reparametrizes each
        piece to [0, 1]); ts must be strictly increasing inside the domain.

        Examples
        --------
        >>> curve = BSplineCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> left, right = curve.split(0.3)
        >>> bool((left.points[-1] == right.points[0]).all()), left.domain, right.domain
        (True, (0.0, 0.3), (0.3, 1.0))
        """
        start, end = self.domain
        parameters = [_checks.as_parameter(t, self._exact, f"split parameter {k + 1}") for k, t in enumerate(ts)]
        previous = start
        for k, t in enumerate(parameters):
            if not previous < t < end:
                raise InvalidParameterError(
                    f"split parameters must be strictly increasing and strictly inside the domain "
                    f"({_format_number(start)}, {_format_number(end)}), got {t} (parameter {k + 1})"
                )
            previous = t
        bounds = [start, *parameters, end]
        pieces = [self.trim(bounds[k], bounds[k + 1]) for k in range(len(bounds) - 1)]
        result = []
        for k, piece in enumerate(pieces):
            points = np.array(piece.points)
            weights = None if piece.weights is None else np.array(piece.weights)
            if k + 1 < len(pieces):  # the join, once: the next piece's first point
                points[-1] = pieces[k + 1].points[0]
                if weights is not None:
                    weights[-1] = _weights_of(pieces[k + 1])[0]
            result.append(BSplineCurve._trusted(points, weights, self._exact, np.array(piece.knots)))
        return tuple(result)

    def reverse(self) -> BSplineCurve:
        """The same point set backwards on the same domain: curve(t_d + t_(n+1) - t).

        >>> BSplineCurve([[0.0], [1.0], [3.0]], [0, 0, 0, 2, 2, 2]).reverse().points[:, 0].tolist()
        [3.0, 1.0, 0.0]
        """
        start, end = self.domain
        original = self._knots[::-1]
        knots = (start + end) - original
        knots[original == end], knots[original == start] = start, end  # the domain stays exactly the domain
        weights = None if self._weights is None else self._weights[::-1].copy()
        return BSplineCurve._trusted(self._points[::-1].copy(), weights, self._exact, np.array(knots))

    @_checks.quiet
    def elevate(self, times: int = 1) -> BSplineCurve:
        """The same curve with degree d + times, clamped on its domain.

        Through the polar form: the elevated blossom is
        G[u_1 .. u_(d+1)] = (1 / (d + 1)) sum_q F[u without u_q], and the new
        control points are G at consecutive knots of the vector in which every
        distinct knot's multiplicity grows by one (the same knots in float64
        and in Fractions). Rational curves elevate their homogeneous points.
        An unclamped curve is clamped first (trim of its domain).

        A float64 curve is elevated in float64, every blossom through convex
        de Boor stages only (a curve in Bezier form, every interior knot of
        multiplicity d, by the Bezier formula on all pieces at once): every
        control point within
        :func:`polarcad.core.kernels.elevation.elevation_bound`
        ``(d, times, S)`` = sum_(k=d)^(d+times-1) (3k + 2) eps S of the exact
        elevation, S the largest absolute coordinate of the control points
        (of the homogeneous points for a rational curve, whose points are then
        within :func:`~polarcad.core.kernels.elevation.rational_point_bound`:
        see :mod:`polarcad.core.elevation`); O(n d^2) per step. An exact curve
        is elevated exactly: in Bezier form piece by piece, any other within
        :data:`polarcad.core.elevation.MAX_ELEVATION_WORK`. ``times`` is an
        integer >= 0, the new degree at most ``MAX_DEGREE_ELEVATED`` (1024).

        Examples
        --------
        >>> curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> raised = curve.elevate()
        >>> raised.degree, raised.knots.tolist()
        (3, [0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 1.0, 1.0])
        >>> bool(abs(raised(0.3) - curve(0.3)).max() < 1e-15)
        True
        """
        from polarcad.core.elevation import elevate_spline

        return elevate_spline(self, times)

_set_points, _set_weights, _set_exact, _set_knots, _set_span_cache, _set_trim_cache = (
    getattr(BSplineCurve, name).__set__ for name in ("_points", "_weights", "_exact", "_knots", "_span_cache", "_trim_cache")
)


def _weights_of(curve: CurveQueries) -> np.ndarray:
    """The weights of a curve known to be rational."""
    assert curve.weights is not None
    return curve.weights
