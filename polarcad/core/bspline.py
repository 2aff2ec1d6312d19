"""B-spline curves (polynomial and rational, clamped or not) through blossoms.

A degree-d B-spline with knots t_0 <= .. <= t_(n+d+1) and control (de Boor)
points P_0 .. P_n is, on each non-empty span [t_k, t_(k+1)] (d <= k <= n), a
polynomial curve with polar form F_k; its de Boor points are blossom values::

    P_j = F_k[t_(j+1), .., t_(j+d)]        for k - d <= j <= k.

So knot insertion, Bezier extraction, trimming across knots and degree
elevation are all blossom evaluations: the new control points of ANY knot
vector that refines the curve are F_k at d consecutive new knots, with k the
span that holds them. F_k is evaluated by the de Boor-Ramshaw recurrence (NLI
whose interpolation weights are knot ratios)::

    P_j^r = ((t_(j+d+1-r) - u_r) P_(j-1)^(r-1) + (u_r - t_j) P_j^(r-1)) / (t_(j+d+1-r) - t_j).

Everything is vectorised over spans and parameters (no Python loop over the
spans of a long curve), and runs unchanged in exact Fraction arithmetic.

Accuracy (float64): each stage is a combination ``beta x + alpha y`` with
alpha, beta computed from knot differences to within 2 eps relative, so a
computed value is the exact blossom of control points perturbed by O(d eps)
relative, as for the Bezier kernels (with S the same recurrence on |P| with
|alpha|, |beta|); at original knots alpha and beta are exactly 0 and 1, so
unaffected control points come back bit for bit.

The domain is [t_d, t_(n+1)]. Parameters outside it are refused unless
``extrapolate=True``, which extends the first or last span's polynomial.
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from polarcad.core import _checks
from polarcad.core._value import CurveValue
from polarcad.core.bezier import BezierCurve, _format_number, _weight_sign
from polarcad.errors import InvalidCurveError, InvalidParameterError

__all__ = ["BSplineCurve"]

Real = float | Fraction


def _ramshaw_stage(points: np.ndarray, local_knots: np.ndarray, r: int, u: Any, degree: int) -> np.ndarray:
    """Stage r of de Boor-Ramshaw for a batch of spans.

    ``points``: (m, d + 2 - r, c), stage r - 1 values for j = k-d+r-1 .. k;
    ``local_knots``: (m, 2d) = t_(k-d+1) .. t_(k+d); ``u``: scalar or (m,).
    """
    lefts = local_knots[:, r - 1 : degree]
    rights = local_knots[:, degree : 2 * degree + 1 - r]
    u = np.asarray(u, dtype=local_knots.dtype)
    if u.ndim:
        u = u[:, None]
    width = rights - lefts
    alpha = (u - lefts) / width
    beta = (rights - u) / width
    return beta[..., None] * points[:, :-1] + alpha[..., None] * points[:, 1:]


class BSplineCurve(CurveValue):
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
    BSplineCurve(degree=2, dim=2, polynomial, float64, points=[[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]], knots=[0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0])
    >>> curve(0.5)
    array([2., 2.])
    >>> [piece.points.tolist() for piece in curve.bezier_pieces()]
    [[[0.0, 0.0], [1.0, 2.0], [2.0, 2.0]], [[2.0, 2.0], [3.0, 2.0], [4.0, 0.0]]]
    """

    __slots__ = ("_points", "_weights", "_knots", "_exact", "_span_cache")

    def __init__(self, points: ArrayLike, knots: ArrayLike, weights: ArrayLike | None = None) -> None:
        point_array, point_kind = _checks.as_array(points, "control points", 2)
        knot_array, knot_kind = _checks.as_array(knots, "knots", 1)
        kinds = [point_kind, knot_kind]
        weight_array = None
        if weights is not None:
            weight_array, weight_kind = _checks.as_array(weights, "weights", 1)
            kinds.append(weight_kind)
            if weight_array.shape[0] != point_array.shape[0]:
                raise InvalidCurveError(
                    f"a B-spline with {point_array.shape[0]} control points needs {point_array.shape[0]} weights, "
                    f"got {weight_array.shape[0]}"
                )
        exact = _checks.combine_kinds(*kinds) == "exact"
        converted_points = _checks.convert(point_array, exact)
        _checks.check_finite(converted_points, "control points")
        converted_knots = _checks.convert(knot_array, exact)
        _checks.check_finite(converted_knots, "knots")
        converted_weights = None if weight_array is None else _checks.positive_weights(weight_array, exact)
        _check_knots(converted_knots, converted_points.shape[0])
        self._set(converted_points, converted_weights, converted_knots, exact)

    def _set(self, points: np.ndarray, weights: np.ndarray | None, knots: np.ndarray, exact: bool) -> None:
        object.__setattr__(self, "_points", _checks.frozen(points))
        object.__setattr__(self, "_weights", None if weights is None else _checks.frozen(weights))
        object.__setattr__(self, "_knots", _checks.frozen(knots))
        object.__setattr__(self, "_exact", exact)
        object.__setattr__(self, "_span_cache", None)

    def _span_table(self) -> tuple[tuple[int, ...], np.ndarray]:
        """The non-empty spans' knot indices and left knots (computed once, when first needed)."""
        if self._span_cache is None:
            degree, count = self.degree, self._points.shape[0]
            nonempty = np.asarray(self._knots[degree:count] < self._knots[degree + 1 : count + 1], dtype=bool)
            spans = np.flatnonzero(nonempty) + degree
            object.__setattr__(self, "_span_cache", (tuple(spans.tolist()), _checks.frozen(self._knots[spans])))
        return self._span_cache

    @classmethod
    def _trusted(cls, points: np.ndarray, weights: np.ndarray | None, knots: np.ndarray, exact: bool) -> BSplineCurve:
        curve = object.__new__(cls)
        curve._set(points, weights, knots, exact)
        return curve

    @classmethod
    def from_bezier(cls, curve: BezierCurve, domain: tuple[Real, Real] = (0, 1)) -> BSplineCurve:
        """The Bezier curve as a clamped B-spline on ``domain`` (one span).

        >>> import polarcad
        >>> BSplineCurve.from_bezier(polarcad.BezierCurve([[0.0], [1.0]])).knots.tolist()
        [0.0, 0.0, 1.0, 1.0]
        """
        if not isinstance(curve, BezierCurve):
            raise InvalidCurveError(f"from_bezier needs a polarcad.BezierCurve, got {type(curve).__name__}")
        if curve.degree < 1:
            raise InvalidCurveError("a B-spline needs degree >= 1, got a degree 0 Bezier curve")
        start, end = (_checks.as_parameter(x, curve.is_exact, "the domain") for x in domain)
        if not start < end:
            raise InvalidParameterError(f"the domain must be an interval [a, b] with a < b, got [{start}, {end}]")
        knots = np.array([start] * (curve.degree + 1) + [end] * (curve.degree + 1), dtype=object if curve.is_exact else np.float64)
        weights = None if curve.weights is None else np.array(curve.weights)
        return cls._trusted(np.array(curve.points), weights, knots, curve.is_exact)

    @classmethod
    def from_bezier_pieces(cls, pieces: tuple[BezierCurve, ...] | list[BezierCurve], breaks: ArrayLike) -> BSplineCurve:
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
        degree, rational, exact = pieces[0].degree, pieces[0].is_rational, pieces[0].is_exact
        if any((p.degree, p.is_rational, p.is_exact, p.dim) != (degree, rational, exact, pieces[0].dim) for p in pieces):
            raise InvalidCurveError("from_bezier_pieces needs pieces of one degree, dimension, kind and arithmetic")
        if degree < 1:
            raise InvalidCurveError("a B-spline needs degree >= 1, got degree 0 pieces")
        breaks = [_checks.as_parameter(b, exact, "breaks") for b in np.asarray(breaks, dtype=object)]
        if len(breaks) != len(pieces) + 1 or any(not x < y for x, y in zip(breaks, breaks[1:])):
            raise InvalidParameterError(
                f"expected {len(pieces) + 1} strictly increasing breaks for {len(pieces)} pieces, got {breaks}"
            )
        for k, (left, right) in enumerate(zip(pieces, pieces[1:])):
            same = bool((left.points[-1] == right.points[0]).all())
            if rational:
                same = same and bool(left.weights[-1] == right.weights[0])
            if not same:
                raise InvalidCurveError(f"pieces {k + 1} and {k + 2} do not join exactly (the last and first control points differ)")
        points = np.concatenate([pieces[0].points] + [piece.points[1:] for piece in pieces[1:]])
        weights = None
        if rational:
            weights = np.concatenate([pieces[0].weights] + [piece.weights[1:] for piece in pieces[1:]])
        knots = [breaks[0]] * (degree + 1) + [b for b in breaks[1:-1] for _ in range(degree)] + [breaks[-1]] * (degree + 1)
        return cls._trusted(np.array(points), weights, np.array(knots, dtype=object if exact else np.float64), exact)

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
        start, end = self._knots[self.degree], self._knots[self._points.shape[0]]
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

    @property
    def homogeneous_points(self) -> np.ndarray:
        """(w_i P_i, w_i), ``(n + 1, dim + 1)``; (P_i, 1) for a polynomial curve."""
        one = Fraction(1) if self._exact else 1.0
        weights = self._weights if self._weights is not None else np.full(self._points.shape[0], one, dtype=object if self._exact else np.float64)
        return _checks.frozen(np.concatenate([self._points * weights[:, None], weights[:, None]], axis=1))

    def _values(self) -> np.ndarray:
        return self.homogeneous_points if self._weights is not None else self._points

    def _project(self, values: np.ndarray, what: str) -> np.ndarray:
        if self._weights is None:
            return _checks.check_result(np.array(values), what)
        weights = values[..., -1]
        if not bool(np.all(weights != 0)):
            raise InvalidParameterError(
                "the rational curve has no point there: its weight function is 0 at the given parameters"
            )
        return _checks.check_result(values[..., :-1] / weights[..., None], what)

    # ------------------------------------------------------------------ spans and blossoms
    def _span_of(self, parameter: Real) -> int:
        """The span k whose polynomial holds ``parameter`` (right-continuous; ends extend)."""
        index = int(np.searchsorted(self._span_table()[1], parameter, side="right")) - 1
        return self._span_table()[0][min(max(index, 0), len(self._span_table()[0]) - 1)]

    def _spans_of(self, parameters: np.ndarray) -> np.ndarray:
        index = np.clip(np.searchsorted(self._span_table()[1], parameters, side="right") - 1, 0, len(self._span_table()[0]) - 1)
        return np.asarray(self._span_table()[0], dtype=np.intp)[index]

    def _local(self, spans: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Control points (m, d + 1, c) and knots (m, 2d) that define each span's polynomial."""
        d = self.degree
        values = self._values()
        rows = spans[:, None] + np.arange(-d, 1)[None, :]
        knot_rows = spans[:, None] + np.arange(-d + 1, d + 1)[None, :]
        return values[rows], self._knots[knot_rows]

    def _blossoms(self, spans: np.ndarray, arguments: list[Any]) -> np.ndarray:
        """F_k[arguments] for each span k; ``arguments``: d scalars or (m,) arrays. Returns (m, c)."""
        points, local_knots = self._local(spans)
        for r, u in enumerate(arguments, start=1):
            points = _ramshaw_stage(points, local_knots, r, u, self.degree)
        return points[:, 0]

    def _parameter(self, value: Any, what: str, extrapolate: bool) -> Real:
        parameter = _checks.as_parameter(value, self._exact, what)
        start, end = self.domain
        if not extrapolate and not start <= parameter <= end:
            raise InvalidParameterError(
                f"{what} must lie in the domain [{_format_number(start)}, {_format_number(end)}], got {parameter} "
                "(pass extrapolate=True to extend the first or last span's polynomial)"
            )
        return parameter

    @_checks.quiet
    def blossom(self, span: int, *us: Real) -> np.ndarray:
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
            raise InvalidParameterError(f"span must be the knot index of a non-empty span, one of {list(self._span_table()[0])}; got {span!r}")
        if len(us) != self.degree:
            raise InvalidParameterError(
                f"a degree {self.degree} span's polar form takes exactly {self.degree} arguments, got {len(us)}"
            )
        arguments = [_checks.as_parameter(u, self._exact, f"blossom argument {k + 1}") for k, u in enumerate(us)]
        value = self._blossoms(np.array([int(span)], dtype=np.intp), arguments)[0]
        return _checks.frozen(self._project(value, "the blossom"))

    @_checks.quiet
    def evaluate(self, ts: ArrayLike, extrapolate: bool = False) -> np.ndarray:
        """The curve at many parameters (de Boor, vectorised over the parameters).

        Examples
        --------
        >>> curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> curve.evaluate([0.0, 0.25, 1.0])
        array([[0.],
               [1.],
               [4.]])
        """
        parameters = _checks.as_parameters(ts, self._exact, "parameters")
        if parameters.shape[0] == 0:
            return _checks.frozen(np.zeros((0, self.dim), dtype=object if self._exact else np.float64))
        start, end = self.domain
        if not extrapolate:
            outside = [p for p in parameters if not start <= p <= end]
            if outside:
                self._parameter(outside[0], "parameters", False)
        values = self._blossoms(self._spans_of(parameters), [parameters] * self.degree)
        return _checks.frozen(self._project(values, "the curve's values"))

    def __call__(self, t: Real, extrapolate: bool = False) -> np.ndarray:
        """The point at one parameter.

        >>> BSplineCurve([[0.0], [2.0]], [0, 0, 1, 1])(0.25)
        array([0.5])
        """
        parameter = self._parameter(t, "parameter", extrapolate)
        return self.evaluate(np.array([parameter], dtype=object if self._exact else np.float64), extrapolate=True)[0]

    # ------------------------------------------------------------------ refinement through blossoms
    def _spans_for(self, knots: np.ndarray, degree: int) -> np.ndarray:
        """For each control point j of a refined knot vector of this degree: the span of THIS curve to blossom.

        Point j of the new vector is the polar form at knots[j+1 .. j+degree] of
        the polynomial on any non-empty new span m with j <= m <= j + degree
        inside the new domain; each new span lies in one span k of this curve
        (the refinement keeps every knot inside), and k is returned.
        """
        count = knots.shape[0] - degree - 1
        spans = np.empty(count, dtype=np.intp)
        for j in range(count):
            low, high = max(j, degree), min(j + degree, count - 1)
            m = next((m for m in range(low, high + 1) if knots[m] < knots[m + 1]), low)
            spans[j] = self._span_of(knots[m])
        return spans

    def _with_knots(self, knots: np.ndarray) -> BSplineCurve:
        d = self.degree
        count = knots.shape[0] - d - 1
        spans = self._spans_for(knots, d)
        rows = np.arange(count)[:, None] + np.arange(1, d + 1)[None, :]
        arguments = knots[rows]
        values = self._blossoms(spans, [arguments[:, r] for r in range(d)])
        return self._from_values(values, knots, "the refined curve")

    def _from_values(self, values: np.ndarray, knots: np.ndarray, what: str) -> BSplineCurve:
        if self._weights is None:
            points = _checks.check_result(np.array(values), what)
            return BSplineCurve._trusted(points, None, np.array(knots), self._exact)
        values = values * _weight_sign(values[:, -1], what)
        weights = _checks.check_result(np.array(values[:, -1]), what)
        points = _checks.check_result(values[:, :-1] / weights[:, None], what)
        return BSplineCurve._trusted(np.array(points), np.array(weights), np.array(knots), self._exact)

    def _knot_array(self, values: list[Any]) -> np.ndarray:
        return np.array(values, dtype=object if self._exact else np.float64)

    def _insert(self, values: np.ndarray, knots: list[Any], u: Real) -> tuple[np.ndarray, list[Any]]:
        """Boehm's insertion of u once: every new point a convex combination of two old ones.

        With k the span holding u (the last span at the domain's end) and s the
        multiplicity of u among t_(k-d+1) .. t_k, the new points j = k-d+1 .. k-s
        are (1 - alpha) P_(j-1) + alpha P_j with alpha = (u - t_j) / (t_(j+d) - t_j)
        in [0, 1] -- the blossom identity F_k[t_(j+1) .. u .. t_(j+d-1)] --, the
        others are the old points, bit for bit.
        """
        d = self.degree
        count = values.shape[0]
        spans = [k for k in range(d, count) if knots[k] < knots[k + 1]]
        k = spans[-1] if u >= knots[spans[-1]] else max(k for k in spans if knots[k] <= u)
        s = sum(1 for index in range(k - d + 1, k + 1) if knots[index] == u)
        changed = np.arange(k - d + 1, k - s + 1)
        lefts = np.array([knots[j] for j in changed], dtype=values.dtype)
        rights = np.array([knots[j + d] for j in changed], dtype=values.dtype)
        width = rights - lefts
        alpha = ((u - lefts) / width)[:, None]
        beta = ((rights - u) / width)[:, None]
        middle = beta * values[changed - 1] + alpha * values[changed]
        new_values = np.concatenate([values[: k - d + 1], middle, values[k - s :]])
        return new_values, knots[: k + 1] + [u] + knots[k + 1 :]

    @_checks.quiet
    def insert_knot(self, u: Real, times: int = 1) -> BSplineCurve:
        """The same curve with the knot u inserted ``times`` times (Boehm, through blossoms).

        u must lie in the domain; the resulting multiplicity may not exceed the
        degree (d + 1 at the extreme knot values). Every new control point is a
        convex combination of two old ones (so float64 errors stay at a few eps
        of the curve's own scale); control points the insertion does not touch
        come back bit for bit; exact in Fraction mode.

        Examples
        --------
        >>> curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> refined = curve.insert_knot(0.25)
        >>> refined.knots.tolist(), refined.points[:, 0].tolist()
        ([0.0, 0.0, 0.0, 0.25, 0.5, 1.0, 1.0, 1.0], [0.0, 0.5, 1.5, 3.0, 4.0])
        """
        if isinstance(times, bool) or not isinstance(times, (int, np.integer)) or times < 1:
            raise InvalidParameterError(f"times must be a positive integer, got {times!r}")
        parameter = self._parameter(u, "the knot u", False)
        d = self.degree
        knots = list(self._knots)
        multiplicity = sum(1 for k in knots if k == parameter) + int(times)
        limit = d + 1 if parameter in (knots[0], knots[-1]) else d
        if multiplicity > limit:
            raise InvalidParameterError(
                f"inserting {_format_number(parameter)} {times} time(s) makes its multiplicity {multiplicity}, "
                f"more than {limit} (the degree{' + 1 at the end knots' if limit == d + 1 else ''})"
            )
        values = self._values()
        for _ in range(int(times)):
            values, knots = self._insert(values, knots, parameter)
        return self._from_values(values, self._knot_array(knots), "the refined curve")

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
        d = self.degree
        spans = np.asarray(self._span_table()[0], dtype=np.intp)
        points, local_knots = self._local(spans)
        starts, ends = self._knots[spans], self._knots[spans + 1]
        stages = [points]
        for r in range(1, d + 1):
            stages.append(_ramshaw_stage(stages[-1], local_knots, r, starts, d))
        rows = []
        for i in range(d + 1):
            current = stages[d - i]
            for r in range(d - i + 1, d + 1):
                current = _ramshaw_stage(current, local_knots, r, ends, d)
            rows.append(current[:, 0])
        values = np.stack(rows, axis=1)  # (m, d + 1, c)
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
        return tuple(BezierCurve._trusted(p, w, self._exact) for p, w in zip(points, weights))

    @_checks.quiet
    def segment(self, a: Real, b: Real, extrapolate: bool = False) -> BSplineCurve:
        """The curve exactly on [a, b], clamped, keeping only the knots inside (a, b).

        The result's knots are a^(d+1), the knots strictly between a and b (with
        their multiplicities), b^(d+1); its control points are blossom values, so
        the point set and the parameter are unchanged: result(t) = curve(t) on
        [a, b]. Inside the domain it is computed by Boehm knot insertions (every
        step a convex combination); a > b gives the reversed piece on [b, a]: result(t) = curve(a + b - t).
        Outside the domain only with ``extrapolate=True`` (the first or last
        span's polynomial extends).

        Examples
        --------
        >>> curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> piece = curve.segment(0.25, 0.75)
        >>> piece.knots.tolist(), piece.points[:, 0].tolist()
        ([0.25, 0.25, 0.25, 0.5, 0.75, 0.75, 0.75], [1.0, 1.5, 2.5, 3.0])
        """
        start = self._parameter(a, "the interval start a", extrapolate)
        end = self._parameter(b, "the interval end b", extrapolate)
        if start == end:
            raise InvalidParameterError(f"a B-spline segment needs a non-empty interval (a != b), got a = b = {start}")
        if start > end:
            return self.segment(end, start, extrapolate).reverse()
        if (start, end) == self.domain and self.is_clamped:  # the curve itself, bit for bit (no (w P) / w)
            return self
        d = self.degree
        low, high = self.domain
        if not (low <= start and end <= high):  # extrapolation: blossoms of the first / last span
            inside = [k for k in self._knots if max(start, low) < k < min(end, high)]  # beyond: one polynomial
            return self._with_knots(self._knot_array([start] * (d + 1) + inside + [end] * (d + 1)))
        first_span, last_span = self._span_of(start), self._span_left_of(end)
        if last_span - first_span >= d:  # far apart: only the two ends' de Boor triangles change
            return self._segment_far(start, end, first_span, last_span)
        window = slice(first_span - d, last_span + 1)  # the local curve on [t_k(a), t_(k(b)+1)]
        local = BSplineCurve._trusted(self._points[window], None if self._weights is None else self._weights[window],
                                      self._knots[first_span - d : last_span + d + 2], self._exact)
        values, knots = local._values(), list(local._knots)
        self = local
        for u in (start, end):  # Boehm insertions: convex combinations only
            for _ in range(max(0, d - knots.count(u))):
                values, knots = self._insert(values, knots, u)
        last_start = max(index for index, k in enumerate(knots) if k == start)
        first_end = min(index for index, k in enumerate(knots) if k == end)
        piece_values = values[last_start - d : first_end]
        piece_knots = [start] * (d + 1) + knots[last_start + 1 : first_end] + [end] * (d + 1)
        return self._from_values(np.array(piece_values), self._knot_array(piece_knots), "the segment")

    def _span_left_of(self, parameter: Real) -> int:
        """The span k with t_k < parameter <= t_(k+1) (left-continuous; ends extend)."""
        index = int(np.searchsorted(self._span_table()[1], parameter, side="left")) - 1
        return self._span_table()[0][min(max(index, 0), len(self._span_table()[0]) - 1)]

    def _segment_far(self, start: Real, end: Real, first_span: int, last_span: int) -> BSplineCurve:
        """segment(a, b) when at least d spans lie between: the de Boor triangles at a and at b.

        Stage r of de Boor-Ramshaw at a on span k(a) holds F[a^r, t_(j+1) .. t_(j+d-r)];
        its last entry (j = k(a)) is the piece's control point d - r, so the r
        stages give the first d points; at b on span k(b) each stage's first
        entry gives the last d; the points between are the curve's own, bit for
        bit. a and b lie in their spans, so every step is a convex combination.
        """
        d = self.degree
        values = self._values()
        spans = np.array([first_span, last_span], dtype=np.intp)
        stage, local_knots = self._local(spans)
        parameters = self._knot_array([start, end])
        heads, tails = [], []
        for r in range(1, d + 1):  # both triangles at once: row 0 at a on k(a), row 1 at b on k(b)
            stage = _ramshaw_stage(stage, local_knots, r, parameters, d)
            heads.append(stage[0, -1])
            tails.append(stage[1, 0])
        piece_values = np.concatenate([np.stack(heads[::-1]), values[first_span : last_span - d + 1], np.stack(tails)])
        inner = self._knots[first_span + 1 : last_span + 1]
        piece_knots = np.concatenate([self._knot_array([start] * (d + 1)), inner, self._knot_array([end] * (d + 1))])
        return self._from_values(piece_values, piece_knots, "the segment")

    @_checks.quiet
    def split(self, *ts: Real) -> tuple[BSplineCurve, ...]:
        """Consecutive clamped pieces of the domain at ts, joins bitwise equal.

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
        pieces = [self.segment(bounds[k], bounds[k + 1]) for k in range(len(bounds) - 1)]
        result = []
        for k, piece in enumerate(pieces):
            points = np.array(piece.points)
            weights = None if piece.weights is None else np.array(piece.weights)
            if k + 1 < len(pieces):  # the join, once: the next piece's first point
                points[-1] = pieces[k + 1].points[0]
                if weights is not None:
                    weights[-1] = pieces[k + 1].weights[0]
            result.append(BSplineCurve._trusted(points, weights, np.array(piece.knots), self._exact))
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
        return BSplineCurve._trusted(self._points[::-1].copy(), weights, np.array(knots), self._exact)

    @_checks.quiet
    def elevate(self, times: int = 1) -> BSplineCurve:
        """The same curve with degree d + times, clamped on its domain.

        Through the polar form: the elevated blossom is
        G[u_1 .. u_(d+1)] = (1 / (d + 1)) sum_q F[u without u_q], and the new
        control points are G at consecutive knots of the vector in which every
        distinct knot's multiplicity grows by one. Rational curves elevate their
        homogeneous points. An unclamped curve is clamped first (segment of its
        domain). Those blossoms extrapolate span polynomials across neighbouring
        spans, which is not backward stable in float64, so a float curve is
        elevated in exact arithmetic and rounded once: every control point,
        weight and knot is the float64 nearest to the exact one.

        Examples
        --------
        >>> curve = BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> raised = curve.elevate()
        >>> raised.degree, raised.knots.tolist()
        (3, [0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 1.0, 1.0])
        >>> bool(abs(raised(0.3) - curve(0.3)).max() < 1e-15)
        True
        """
        if isinstance(times, bool) or not isinstance(times, (int, np.integer)) or times < 0:
            raise InvalidParameterError(f"times must be a non-negative integer, got {times!r}")
        if not self._exact:  # blossoms that span several knot intervals extrapolate: compute exactly, round once
            return self.to_exact().elevate(times).to_float()
        curve = self if self.is_clamped else self.segment(*self.domain)
        for _ in range(int(times)):
            curve = curve._elevate_once()
        return curve

    def _elevate_once(self) -> BSplineCurve:
        d = self.degree
        knots = list(self._knots)
        distinct = sorted(set(knots))
        new_knots = self._knot_array([k for value in distinct for k in [value] * (knots.count(value) + 1)])
        count = new_knots.shape[0] - (d + 1) - 1
        spans = self._spans_for(new_knots, d + 1)
        rows = np.arange(count)[:, None] + np.arange(1, d + 2)[None, :]
        arguments = new_knots[rows]  # (count, d + 1)
        total = None
        for q in range(d + 1):
            kept = [arguments[:, r] for r in range(d + 1) if r != q]
            value = self._blossoms(spans, kept)
            total = value if total is None else total + value
        values = total / (Fraction(d + 1) if self._exact else float(d + 1))
        if self._weights is None:
            values[0], values[-1] = self._points[0], self._points[-1]
        return self._from_values(values, new_knots, "the elevated curve")

    # ------------------------------------------------------------------ conversions
    def to_exact(self) -> BSplineCurve:
        """The same curve in exact arithmetic (each float converted exactly)."""
        if self._exact:
            return self
        exact = np.vectorize(Fraction, otypes=[object])
        weights = None if self._weights is None else exact(self._weights)
        return BSplineCurve._trusted(exact(self._points), weights, exact(self._knots), True)

    def to_float(self) -> BSplineCurve:
        """The same curve in float64 (each Fraction rounded to nearest)."""
        if not self._exact:
            return self
        with np.errstate(over="ignore", invalid="ignore"):
            points = _checks.check_result(self._points.astype(np.float64), "the float64 points")
            weights = None if self._weights is None else _checks.check_result(self._weights.astype(np.float64), "the float64 weights")
            knots = _checks.check_result(self._knots.astype(np.float64), "the float64 knots")
        return BSplineCurve._trusted(points, weights, knots, False)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, BSplineCurve):
            return NotImplemented
        if self._exact != other._exact or self._points.shape != other._points.shape:
            return False
        if self._knots.shape != other._knots.shape or (self._weights is None) != (other._weights is None):
            return False
        same = bool(np.array_equal(self._points, other._points)) and bool(np.array_equal(self._knots, other._knots))
        return same and (self._weights is None or bool(np.array_equal(self._weights, other._weights)))

    def __hash__(self) -> int:
        weights = None if self._weights is None else tuple(self._weights.tolist())
        return hash((self._exact, tuple(self._points.ravel().tolist()), tuple(self._knots.tolist()), weights))

    def __repr__(self) -> str:
        kind = "rational" if self._weights is not None else "polynomial"
        arithmetic = "exact" if self._exact else "float64"

        def listing(values: list[str]) -> str:
            if len(values) > 8:
                values = values[:3] + ["..."] + values[-2:]
            return "[" + ", ".join(values) + "]"

        rows = [f"[{', '.join(_format_number(x) for x in row)}]" for row in self._points]
        text = (
            f"BSplineCurve(degree={self.degree}, dim={self.dim}, {kind}, {arithmetic}, points={listing(rows)}, "
            f"knots={listing([_format_number(k) for k in self._knots])}"
        )
        if self._weights is not None:
            text += f", weights={listing([_format_number(w) for w in self._weights])}"
        return text + ")"

    def __reduce__(self) -> tuple[Any, ...]:
        return (BSplineCurve, (self._points, self._knots, self._weights))


def _check_knots(knots: np.ndarray, count: int) -> None:
    """Raise InvalidCurveError unless ``knots`` is a valid knot vector for ``count`` points."""
    degree = knots.shape[0] - count - 1
    if degree < 1:
        raise InvalidCurveError(
            f"a B-spline with {count} control points needs at least {count + 2} knots (degree >= 1), "
            f"got {knots.shape[0]}"
        )
    for index in range(1, knots.shape[0]):
        if knots[index] < knots[index - 1]:
            raise InvalidCurveError(
                f"knots must be non-decreasing, got {_format_number(knots[index])} after "
                f"{_format_number(knots[index - 1])} at index {index}"
            )
    values = list(knots)
    first, last = values[0], values[-1]
    for value in sorted(set(values)):
        multiplicity = values.count(value)
        if value in (first, last):
            if multiplicity > degree + 1:
                which = "first" if value == first else "last"
                raise InvalidCurveError(
                    f"the {which} knot {_format_number(value)} has multiplicity {multiplicity}, "
                    f"more than degree + 1 = {degree + 1}"
                )
        elif multiplicity > degree:
            raise InvalidCurveError(
                f"interior knot {_format_number(value)} has multiplicity {multiplicity}, more than the degree {degree}"
            )
    if not knots[degree] < knots[count]:
        raise InvalidCurveError(
            f"the domain [t_{degree}, t_{count}] = [{_format_number(knots[degree])}, {_format_number(knots[count])}] is empty"
        )
