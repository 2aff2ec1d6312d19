"""Bezier curves, polynomial and rational, as immutable values.

Everything here is an evaluation of the polar form (:mod:`polarcad.core.blossom`):
the control points of any piece ``curve((1 - s) a + s b)`` are
Q_i = F[a^(d-i), b^i] (the reparametrization property), computed by nested
linear interpolation for ANY real a, b (reversed, extrapolated, empty).

A rational curve with weights w_i is the projection of the polynomial curve
with homogeneous control points (w_i P_i, w_i); polarcad blossoms those and
projects.

Arithmetic
----------
Points and weights given as :class:`fractions.Fraction` (ints allowed beside
them) make an *exact* curve: every operation returns Fractions (object arrays).
A float parameter on an exact curve is converted with ``Fraction(x)``, exactly
(0.1 is 3602879701896397/36028797018963968, not 1/10). Floats or ints make a
float64 curve; a Fraction parameter on it is rounded to the nearest float.
Fractions mixed with floats are refused.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from polarcad.core import _checks, batch
from polarcad.core import blossom as _blossom
from polarcad.core._value import CurveValue
from polarcad.errors import InvalidCurveError, InvalidParameterError, UnsupportedOperationError

__all__ = ["BezierCurve", "NLITable", "RationalSegments"]

Real = float | Fraction


class RationalSegments(NamedTuple):
    """The batch result of :meth:`BezierCurve.segments` for a rational curve.

    Attributes
    ----------
    points : numpy.ndarray, shape (N, d + 1, dim)
        The projected control points of each piece.
    weights : numpy.ndarray, shape (N, d + 1)
        Their weights, all positive.
    """

    points: np.ndarray
    weights: np.ndarray


@dataclass(frozen=True)
class NLITable:
    """The whole nested-linear-interpolation triangle of a blossom evaluation.

    ``stages[0]`` is the control polygon (d + 1 points); ``stages[k]`` holds the
    d + 1 - k points after interpolating with ``parameters[k - 1]``:
    F[u_1 .. u_k, 0^(d-k-j), 1^j] for j = 0 .. d - k, as the seed's diagrams
    draw the table column by column. For a rational curve the stages are the
    projected points and ``weights`` holds their weights.
    """

    parameters: tuple[Real, ...]
    stages: tuple[np.ndarray, ...]
    weights: tuple[np.ndarray, ...] | None = None

    @property
    def value(self) -> np.ndarray:
        """The last point of the triangle: F[u_1, .., u_d]."""
        return self.stages[-1][0]

    def __iter__(self) -> Iterator[np.ndarray]:
        return iter(self.stages)

    def __len__(self) -> int:
        return len(self.stages)


def _format_number(value: Any) -> str:
    return str(value) if isinstance(value, Fraction) else repr(float(value))


class BezierCurve(CurveValue):
    """A Bezier curve of degree d in any dimension, polynomial or rational.

    Parameters
    ----------
    points : array_like, shape (d + 1, dim)
        The control points P_0 .. P_d, dim >= 1. Fractions (with ints) give an
        exact curve; floats or ints a float64 one.
    weights : array_like, shape (d + 1,), optional
        Positive finite weights; given, the curve is rational:
        curve(t) = sum w_i B_i(t) P_i / sum w_i B_i(t).

    Raises
    ------
    InvalidCurveError
        Empty, 1-d or ragged point arrays, non-numeric or non-finite values,
        Fractions mixed with floats, weights of the wrong length or not positive.

    Examples
    --------
    >>> import polarcad
    >>> curve = polarcad.BezierCurve([[2, -1], [3, 4], [1, 3]])
    >>> curve
    BezierCurve(degree=2, dim=2, polynomial, float64, points=[[2.0, -1.0], [3.0, 4.0], [1.0, 3.0]])
    >>> curve(0.5)
    array([2.25, 2.5 ])
    >>> quarter = polarcad.BezierCurve([[1, 0], [1, 1], [0, 1]], weights=[1, 2 ** -0.5, 1])
    >>> x, y = quarter(0.3)
    >>> print(round(float(x * x + y * y), 15))
    1.0
    """

    __slots__ = ("_points", "_weights", "_exact")

    _points: np.ndarray
    _weights: np.ndarray | None
    _exact: bool

    def __init__(self, points: ArrayLike, weights: ArrayLike | None = None) -> None:
        array, kind = _checks.as_array(points, "control points", 2)
        if weights is None:
            weight_array, weight_kind = None, kind
        else:
            weight_array, weight_kind = _checks.as_array(weights, "weights", 1)
            if weight_array.shape[0] != array.shape[0]:
                raise InvalidCurveError(
                    f"a curve with {array.shape[0]} control points needs {array.shape[0]} weights, "
                    f"got {weight_array.shape[0]}"
                )
        exact = _checks.combine_kinds(kind, weight_kind) == "exact"
        converted = _checks.convert(array, exact)
        _checks.check_finite(converted, "control points")
        converted_weights = None if weight_array is None else _checks.positive_weights(weight_array, exact)
        object.__setattr__(self, "_points", converted)
        object.__setattr__(self, "_weights", converted_weights)
        object.__setattr__(self, "_exact", exact)

    @classmethod
    def _trusted(cls, points: np.ndarray, weights: np.ndarray | None, exact: bool) -> BezierCurve:
        """A curve from arrays polarcad computed itself (already checked)."""
        curve = object.__new__(cls)
        object.__setattr__(curve, "_points", _checks.frozen(points))
        object.__setattr__(curve, "_weights", None if weights is None else _checks.frozen(weights))
        object.__setattr__(curve, "_exact", exact)
        return curve

    # ------------------------------------------------------------------ attributes
    @property
    def degree(self) -> int:
        """d: one less than the number of control points."""
        return self._points.shape[0] - 1

    @property
    def homogeneous_points(self) -> np.ndarray:
        """(w_i P_i, w_i) as a ``(d + 1, dim + 1)`` array; (P_i, 1) for a polynomial curve.

        >>> BezierCurve([[1.0, 2.0], [3.0, 4.0]], weights=[2.0, 1.0]).homogeneous_points
        array([[2., 4., 2.],
               [3., 4., 1.]])
        """
        weights = self._weights if self._weights is not None else np.full(self.degree + 1, 1 if self._exact else 1.0)
        if self._exact:
            weights = weights.astype(object)
        return _checks.frozen(np.concatenate([self._points * weights[:, None], weights[:, None]], axis=1))

    def _values(self) -> np.ndarray:
        """The array the NLI runs on: the points, or the homogeneous points."""
        return self.homogeneous_points if self._weights is not None else self._points

    def _project(self, values: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """Split NLI results (..., dim or dim + 1) into points and weights."""
        if self._weights is None:
            return values, None
        weights = values[..., -1]
        if not bool(np.all(weights != 0)):
            raise InvalidParameterError(
                "the rational curve has no point there: its weight function is 0 at the given parameters "
                "(expected parameters where sum w_i B_i(t) != 0)"
            )
        return values[..., :-1] / weights[..., None], weights

    def _parameter(self, value: Any, what: str = "parameter") -> Real:
        return _checks.as_parameter(value, self._exact, what)

    # ------------------------------------------------------------------ polar form
    @_checks.quiet
    def blossom(self, *us: Real) -> np.ndarray:
        """The polar form F[u_1, .., u_d] by nested linear interpolation.

        Parameters
        ----------
        *us : real
            Exactly ``degree`` arguments, in any order (F is symmetric).

        Returns
        -------
        numpy.ndarray, shape (dim,)
            The point F[u_1 .. u_d]; for a rational curve the projection of the
            homogeneous blossom. Float64 results satisfy
            ``|F - exact| <= 4 d eps S`` (see :mod:`polarcad.core.blossom`).

        Examples
        --------
        >>> from fractions import Fraction as Fr
        >>> curve = BezierCurve([[Fr(2), Fr(-1)], [Fr(3), Fr(4)], [Fr(1), Fr(3)]])
        >>> [str(x) for x in curve.blossom(0, 1)]
        ['3', '4']
        >>> [str(x) for x in curve.blossom(Fr(1, 2), Fr(1, 3))]
        ['7/3', '13/6']
        """
        arguments = _blossom.check_arguments(us, self.degree, self._exact)
        value = _blossom.blossom_kernel(self._values(), arguments)
        points, _ = self._project(value)
        return _checks.frozen(_checks.check_result(np.array(points), "the blossom"))

    @_checks.quiet
    def nli_table(self, *us: Real) -> NLITable:
        """The whole NLI triangle of ``blossom(*us)``, stage by stage.

        Examples
        --------
        >>> table = BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]).nli_table(0.5, 0.25)
        >>> [stage.shape for stage in table.stages]
        [(3, 2), (2, 2), (1, 2)]
        >>> table.value
        array([0.75, 1.  ])
        """
        arguments = _blossom.check_arguments(us, self.degree, self._exact)
        stages = _blossom.nli_stages(self._values(), arguments)
        projected = [self._project(stage) for stage in stages]
        points = tuple(_checks.frozen(_checks.check_result(np.array(p), "the NLI table")) for p, _ in projected)
        weights = None if self._weights is None else tuple(_checks.frozen(np.array(w)) for _, w in projected)
        return NLITable(tuple(arguments), points, weights)

    @_checks.quiet
    def evaluate(self, ts: ArrayLike) -> np.ndarray:
        """The curve at many parameters at once (vectorised, :mod:`polarcad.core.batch`).

        Parameters
        ----------
        ts : array_like, shape (N,)
            Real parameters, any finite values (outside [0, 1] extrapolates).

        Returns
        -------
        numpy.ndarray, shape (N, dim)

        Examples
        --------
        >>> BezierCurve([[0.0], [1.0], [4.0]]).evaluate([0.0, 0.5, 1.0, 2.0])
        array([[ 0. ],
               [ 1.5],
               [ 4. ],
               [12. ]])
        """
        parameters = _checks.as_parameters(ts, self._exact, "parameters")
        values = batch.evaluate(self._values(), parameters)
        points, _ = self._project(values)
        return _checks.frozen(_checks.check_result(points, "the curve's values"))

    @_checks.quiet
    def __call__(self, t: Real) -> np.ndarray:
        """The point at one parameter t, F[t, .., t].

        >>> BezierCurve([[0.0, 0.0], [1.0, 1.0]])(0.25)
        array([0.25, 0.25])
        """
        parameter = self._parameter(t)
        value = _blossom.evaluate_kernel(self._values(), parameter)
        points, _ = self._project(value)
        return _checks.frozen(_checks.check_result(np.array(points), "the curve's value"))

    # ------------------------------------------------------------------ pieces
    def _piece(self, values: np.ndarray, what: str, ends: tuple[Real | None, Real | None] = (None, None)) -> BezierCurve:
        """A curve from NLI results: projected, with weights made positive.

        ``ends`` are the parameters of the piece's first and last points; where
        one is 0 or 1 the piece starts (ends) at the curve's own P_0 or P_d, bit
        for bit (a projection (w P) / w could round).
        """
        if self._weights is None:
            points, weights = np.array(_checks.check_result(values, what)), None
        else:
            values = values * _weight_sign(values[:, -1], what)
            weights = np.array(_checks.check_result(values[:, -1], what))
            points = np.array(_checks.check_result(values[:, :-1] / weights[:, None], what))
        for row, parameter in zip((0, -1), ends):
            if parameter is not None and parameter in (0, 1):
                points[row] = self._points[0 if parameter == 0 else -1]
        return BezierCurve._trusted(points, weights, self._exact)

    @_checks.quiet
    def segment(self, a: Real, b: Real) -> BezierCurve:
        """The curve on [a, b], reparametrized to [0, 1]: Q_i = F[a^(d-i), b^i].

        Any real a and b: a > b gives the reversed piece, values outside [0, 1]
        extrapolate, and a == b gives a constant curve (every Q_i the point
        curve(a)).

        Accuracy: every float64 control point satisfies
        ``|Q_i - exact Q_i| <= 4 d eps S_i``, where S_i is the same NLI run on
        |P| with weights |1 - a|, |a|, |1 - b|, |b|
        (:func:`polarcad.core.blossom.error_scale`); at every degree, for every
        interval. For a rational curve the bound holds for the homogeneous
        points (w_i Q_i, w_i); a projected point Q_i is then within
        ``4 (d + 1) eps (S_i + |Q_i| S^w_i) / w_i``.

        Rational curves: if every weight of the piece comes out negative the
        homogeneous points are negated (the same curve); if they have mixed signs
        or a zero the weight function changes sign near [a, b] and
        :class:`InvalidCurveError` says so (split the interval, or see
        ``polarcad.to_topods_edge`` which splits where the curve allows).

        Examples
        --------
        >>> from fractions import Fraction as Fr
        >>> curve = BezierCurve([[Fr(2), Fr(-1)], [Fr(3), Fr(4)], [Fr(1), Fr(3)]])
        >>> [[str(x) for x in point] for point in curve.segment(Fr(1, 2), 1).points]
        [['9/4', '5/2'], ['2', '7/2'], ['1', '3']]
        >>> BezierCurve([[0.0], [1.0], [4.0]]).segment(2, 1).points   # reversed and extrapolated
        array([[12.],
               [ 7.],
               [ 4.]])
        """
        start = self._parameter(a, "the interval start a")
        end = self._parameter(b, "the interval end b")
        if (start, end) == (0, 1) or self.degree == 0:  # the curve itself, bit for bit (no projection round trip)
            return self
        if (start, end) == (1, 0):
            return self.reverse()
        values = _blossom.segment_kernel(self._values(), start, end)
        return self._piece(values, f"the segment on [{a}, {b}]", (start, end))

    @_checks.quiet
    def segment_pieces(self, a: Real, b: Real, max_depth: int = 40) -> tuple[tuple[Real, ...], tuple[BezierCurve, ...]]:
        """The curve on [a, b] as consecutive pieces that all have positive weights.

        A rational piece's weights can come out with mixed signs although its
        weight function w(s) = sum w_i B_i(s) stays positive on [0, 1] (typical
        for extrapolated intervals); OCCT refuses such curves. This bisects [0, 1]
        (at dyadic points, exact in float64) until the weights of every piece
        have one sign, and returns the breakpoints and the pieces; piece k is the
        curve on [a, b] restricted to [s_k, s_(k+1)] and reparametrized to [0, 1].
        Joins are bitwise equal (each computed once). A polynomial curve, or a
        piece whose weights already have one sign, gives ``((0, 1), (segment,))``.

        Raises
        ------
        InvalidCurveError
            If the weight function vanishes on [a, b] (the curve passes through
            infinity there), or comes so close to 0 that ``max_depth`` bisections
            do not separate it.

        Examples
        --------
        >>> curve = BezierCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], weights=[1.0, 0.5, 1.0])
        >>> breaks, pieces = curve.segment_pieces(-0.5, 1.5)
        >>> breaks
        (0.0, 0.5, 1.0)
        >>> all(bool((piece.weights > 0).all()) for piece in pieces)
        True
        """
        start = self._parameter(a, "the interval start a")
        end = self._parameter(b, "the interval end b")
        zero, half, one = (Fraction(0), Fraction(1, 2), Fraction(1)) if self._exact else (0.0, 0.5, 1.0)
        values = _blossom.segment_kernel(self._values(), start, end)
        what = f"the segment on [{a}, {b}]"
        if self._weights is None or _one_sign(values[:, -1]):
            return (zero, one), (self.segment(start, end),)
        breaks = _sign_breaks(values[:, -1:], zero, one, half, max_depth, what)
        ends = [values[0], *(_blossom.evaluate_kernel(values, s) for s in breaks[1:-1]), values[-1]]
        pieces = []
        for k in range(len(breaks) - 1):
            piece = np.array(_blossom.segment_kernel(values, breaks[k], breaks[k + 1]))
            piece[0], piece[-1] = ends[k], ends[k + 1]
            known = (start if k == 0 else None, end if k == len(breaks) - 2 else None)
            pieces.append(self._piece(piece, f"{what}, piece {k + 1}", known))
        return tuple(breaks), tuple(pieces)

    @_checks.quiet
    def segments(self, intervals: ArrayLike) -> np.ndarray | RationalSegments:
        """The control points of many pieces at once: a vectorised :meth:`segment`.

        Parameters
        ----------
        intervals : array_like, shape (N, 2)
            Rows (a, b), any finite reals (reversed, extrapolated, a == b).

        Returns
        -------
        numpy.ndarray or RationalSegments
            A polynomial curve gives the ``(N, d + 1, dim)`` control points; a
            rational curve a :class:`RationalSegments` of ``points``
            ``(N, d + 1, dim)`` and ``weights`` ``(N, d + 1)``. float64, or
            Fractions (object arrays) for an exact curve. Same accuracy bound as
            :meth:`segment` (``4 d eps S_i`` per control point), by the O(d^2)
            kernel of :mod:`polarcad.core.batch`: a row can differ from
            :meth:`segment`'s in the last bits; exact rows are identical.

        Examples
        --------
        >>> curve = BezierCurve([[0.0], [1.0], [4.0]])
        >>> curve.segments([[0.0, 0.5], [2.0, 1.0]])[:, :, 0]
        array([[ 0. ,  0.5,  1.5],
               [12. ,  7. ,  4. ]])
        """
        array = _checks.as_parameters(intervals, self._exact, "intervals", ndim=2)
        if array.shape[1:] != (2,):
            raise InvalidParameterError(f"intervals must have shape (N, 2), got an array of shape {array.shape}")
        values = batch.segments(self._values(), array[:, 0], array[:, 1])
        if self._weights is None:
            return _checks.frozen(_checks.check_result(values, "the segments"))
        values = values * _batch_weight_signs(values[..., -1])[:, None, None]
        weights = values[..., -1]
        points = _checks.check_result(values[..., :-1] / weights[..., None], "the segments")
        for row, column in ((0, 0), (-1, 1)):  # as in segment(): the curve's own ends, bit for bit
            for parameter, source in ((0, 0), (1, -1)):
                points[array[:, column] == parameter, row] = self._points[source]
        for interval, polygon, polygon_weights in (
            ((0, 1), self._points, self._weights),
            ((1, 0), self._points[::-1], self._weights[::-1]),
        ):  # as in segment(): the whole curve, or its reverse, bit for bit
            rows = (array[:, 0] == interval[0]) & (array[:, 1] == interval[1])
            points[rows], weights[rows] = polygon, polygon_weights
        if self.degree == 0:  # as in segment(): a constant curve's pieces are the curve
            points[:], weights[:] = self._points, self._weights
        return RationalSegments(_checks.frozen(points), _checks.frozen(weights))

    @_checks.quiet
    def split(self, *ts: Real) -> tuple[BezierCurve, ...]:
        """Consecutive pieces [0, t_1], [t_1, t_2], .., [t_k, 1], joins bitwise equal.

        Each join point is computed once and used as the last control point of
        one piece and the first of the next; the first and last points are the
        curve's own P_0 and P_d.

        Parameters
        ----------
        *ts : real
            Strictly increasing parameters inside (0, 1).

        Examples
        --------
        >>> left, right = BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]).split(0.3)
        >>> bool((left.points[-1] == right.points[0]).all())
        True
        >>> right.points[-1]
        array([2., 0.])
        """
        parameters = [self._parameter(t, f"split parameter {k + 1}") for k, t in enumerate(ts)]
        for k, t in enumerate(parameters):
            if not 0 < t < 1:
                raise InvalidParameterError(f"split parameters must lie strictly inside (0, 1), got {t} (parameter {k + 1})")
            if k and not parameters[k - 1] < t:
                raise InvalidParameterError(
                    f"split parameters must be strictly increasing, got {parameters[k - 1]} then {t}"
                )
        if not parameters or self.degree == 0:  # a constant curve: every piece is the curve
            return (self,) * (len(parameters) + 1)
        values = self._values()
        ends = [values[0], *(_blossom.evaluate_kernel(values, t) for t in parameters), values[-1]]
        pieces = []
        for k in range(len(parameters) + 1):
            start = 0 if k == 0 else parameters[k - 1]
            end = 1 if k == len(parameters) else parameters[k]
            piece = np.array(_blossom.segment_kernel(values, start, end))
            piece[0], piece[-1] = ends[k], ends[k + 1]
            pieces.append(self._piece(piece, f"the piece on [{start}, {end}]", (start, end)))
        return tuple(pieces)

    def reverse(self) -> BezierCurve:
        """The same point set traversed backwards: curve(1 - t).

        >>> BezierCurve([[0.0], [1.0], [3.0]]).reverse().points[:, 0]
        array([3., 1., 0.])
        """
        weights = None if self._weights is None else self._weights[::-1].copy()
        return BezierCurve._trusted(self._points[::-1].copy(), weights, self._exact)

    @_checks.quiet
    def elevate(self, times: int = 1) -> BezierCurve:
        """The same curve written with degree ``degree + times``.

        Through the polar form: G[u_1 .. u_(d+1)] = (1 / (d + 1)) sum_k F[u without u_k],
        so R_i = G[0^(d+1-i), 1^i] = (i P_(i-1) + (d + 1 - i) P_i) / (d + 1).
        Rational curves elevate their homogeneous points.

        Examples
        --------
        >>> BezierCurve([[0.0], [3.0]]).elevate(2).points[:, 0]
        array([0., 1., 2., 3.])
        """
        if isinstance(times, (bool, np.bool_)) or not isinstance(times, (int, np.integer)) or times < 0:
            raise InvalidParameterError(f"times must be a non-negative integer, got {times!r}")
        values = self._values()
        for _ in range(int(times)):
            d = values.shape[0] - 1
            one = Fraction(1) if self._exact else 1.0
            i = np.arange(1, d + 1)
            if self._exact:
                left = np.array([Fraction(int(k), d + 1) for k in i], dtype=object)[:, None]
            else:
                left = (i / (d + 1))[:, None]
            middle = left * values[:-1] + (one - left) * values[1:]
            values = np.concatenate([values[:1], middle, values[-1:]])
        return self._piece(values, "the elevated curve")

    @_checks.quiet
    def derivative(self) -> BezierCurve:
        """The hodograph curve'(t), a polynomial curve of degree d - 1.

        Its control points are d (P_(i+1) - P_i) = d (F[0^(d-1-i), 1^(i+1)] - F[0^(d-1-i), 1^i]),
        so curve'(t) = d (F[t^(d-1), 1] - F[t^(d-1), 0]). A degree 0 curve's
        derivative is the zero curve of degree 0.

        Raises
        ------
        UnsupportedOperationError
            For a rational curve (its derivative is not a Bezier curve of the
            same kind).

        Examples
        --------
        >>> BezierCurve([[0.0], [1.0], [4.0]]).derivative().points[:, 0]
        array([2., 6.])
        """
        if self._weights is not None:
            raise UnsupportedOperationError(
                "derivative() needs a polynomial curve, got a rational one (its derivative is rational of "
                "degree 2d); evaluate it from the homogeneous curve instead"
            )
        if self.degree == 0:
            return BezierCurve._trusted(self._points * 0, None, self._exact)
        difference = self.degree * (self._points[1:] - self._points[:-1])
        return BezierCurve._trusted(_checks.check_result(difference, "the derivative"), None, self._exact)

    # ------------------------------------------------------------------ power form
    @classmethod
    @_checks.quiet
    def from_power(cls, coefficients: ArrayLike) -> BezierCurve:
        """The Bezier curve of curve(t) = sum_k a_k t^k, through the polar form.

        F[u_1 .. u_d] = sum_k a_k e_k(u) / C(d, k), so P_i = sum_k a_k C(i, k) / C(d, k).
        Exact for Fraction input; for floats each P_i is a sum of d + 1 products
        with positive weights (accurate to about (d + 1) eps sum_k |a_k|).

        Parameters
        ----------
        coefficients : array_like, shape (d + 1, dim)
            The point coefficients a_0, .., a_d.

        Examples
        --------
        The seed's example (1, 3) + (0, 1) t + (-1, 2) t^2:

        >>> from fractions import Fraction as Fr
        >>> curve = BezierCurve.from_power([[Fr(1), Fr(3)], [Fr(0), Fr(1)], [Fr(-1), Fr(2)]])
        >>> [[str(x) for x in point] for point in curve.points]
        [['1', '3'], ['1', '7/2'], ['0', '6']]
        """
        array, exact = _blossom.check_power_coefficients(coefficients)
        matrix = _blossom.power_to_bezier_matrix(array.shape[0] - 1, exact)
        points = _checks.check_result(matrix @ array, "the control points")
        return cls._trusted(np.array(points), None, exact)

    @_checks.quiet
    def to_power(self) -> np.ndarray:
        """The point coefficients a_0 .. a_d with curve(t) = sum_k a_k t^k.

        Exact for an exact curve. In float64 the power basis is ill-conditioned
        (the coefficients can lose about log10(2^d) digits): polarcad never uses
        it internally.

        Examples
        --------
        >>> BezierCurve([[1.0, 3.0], [1.0, 3.5], [0.0, 6.0]]).to_power()
        array([[ 1.,  3.],
               [ 0.,  1.],
               [-1.,  2.]])
        """
        if self._weights is not None:
            raise UnsupportedOperationError("to_power() needs a polynomial curve, got a rational one")
        matrix = _blossom.bezier_to_power_matrix(self.degree, self._exact)
        return _checks.frozen(_checks.check_result(matrix @ self._points, "the power-form coefficients"))

    # ------------------------------------------------------------------ conversions
    def to_exact(self) -> BezierCurve:
        """The same curve in exact arithmetic (each float converted exactly).

        >>> BezierCurve([[0.5], [0.25]]).to_exact().points[:, 0].tolist()
        [Fraction(1, 2), Fraction(1, 4)]
        """
        if self._exact:
            return self
        points = _checks.convert(np.vectorize(Fraction, otypes=[object])(self._points), True)
        weights = None
        if self._weights is not None:
            weights = _checks.convert(np.vectorize(Fraction, otypes=[object])(self._weights), True)
        return BezierCurve._trusted(np.array(points), None if weights is None else np.array(weights), True)

    def to_float(self) -> BezierCurve:
        """The same curve in float64 (each Fraction rounded to nearest).

        >>> BezierCurve([[Fraction(1, 3)], [Fraction(1)]]).to_float().points[:, 0]
        array([0.33333333, 1.        ])
        """
        if not self._exact:
            return self
        with np.errstate(over="ignore", invalid="ignore"):
            points = _checks.check_result(self._points.astype(np.float64), "the float64 points")
            weights = None if self._weights is None else self._weights.astype(np.float64)
        if weights is not None:
            _checks.check_result(weights, "the float64 weights")
        return BezierCurve._trusted(points, weights, False)

    # ------------------------------------------------------------------ value semantics
    def __eq__(self, other: object) -> bool:
        if not isinstance(other, BezierCurve):
            return NotImplemented
        if self._exact != other._exact or self._points.shape != other._points.shape:
            return False
        if (self._weights is None) != (other._weights is None):
            return False
        same_points = bool(np.array_equal(self._points, other._points))
        if self._weights is None:
            return same_points
        return same_points and bool(np.array_equal(self._weights, other._weights))

    def __hash__(self) -> int:
        weights = None if self._weights is None else tuple(self._weights.tolist())
        return hash((self._exact, self._points.shape, tuple(self._points.ravel().tolist()), weights))

    def __repr__(self) -> str:
        kind = "rational" if self._weights is not None else "polynomial"
        arithmetic = "exact" if self._exact else "float64"
        rows = [f"[{', '.join(_format_number(x) for x in row)}]" for row in self._points]
        if len(rows) > 6:
            rows = rows[:3] + ["..."] + rows[-2:]
        text = f"BezierCurve(degree={self.degree}, dim={self.dim}, {kind}, {arithmetic}, points=[{', '.join(rows)}]"
        if self._weights is not None:
            weights = [_format_number(w) for w in self._weights]
            if len(weights) > 6:
                weights = weights[:3] + ["..."] + weights[-2:]
            text += f", weights=[{', '.join(weights)}]"
        return text + ")"

    def __reduce__(self) -> tuple[Any, ...]:
        return (BezierCurve, (self._points, self._weights))


def _one_sign(weights: np.ndarray) -> bool:
    return bool((weights > 0).all() or (weights < 0).all())


def _sign_breaks(weights: np.ndarray, zero: Real, one: Real, half: Real, max_depth: int, what: str) -> list[Real]:
    """Dyadic breakpoints of [0, 1] where the Bernstein coefficients of w have one sign on each piece."""
    breaks = [zero]
    pending = [(zero, one, 0)]
    while pending:
        s0, s1, depth = pending.pop()
        coefficients = _blossom.segment_kernel(weights, s0, s1)[:, 0]
        if coefficients[0] == 0 or coefficients[-1] == 0 or depth > max_depth:
            where = f"at s = {s0 if coefficients[0] == 0 else s1}"
            if coefficients[0] != 0 and coefficients[-1] != 0:
                where = f"between s = {float(s0)!r} and s = {float(s1)!r}"
            raise InvalidCurveError(
                f"{what} has no finite control polygon: its weight function is 0 {where} (s in [0, 1] "
                "along the interval); expected a weight function of one sign on the interval, but the curve "
                "passes through infinity there"
            )
        if _one_sign(coefficients):
            breaks.append(s1)
            continue
        middle = s0 + (s1 - s0) * half
        pending.append((middle, s1, depth + 1))
        pending.append((s0, middle, depth + 1))
    signs = {bool(_blossom.evaluate_kernel(weights, s)[0] > 0) for s in breaks}
    if len(signs) > 1:
        raise InvalidCurveError(
            f"{what} has no finite control polygon: its weight function changes sign on the interval "
            "(expected a weight function of one sign; the curve passes through infinity there)"
        )
    return breaks


def _weight_sign(weights: np.ndarray, what: str) -> int:
    """+1 if a piece's weights are all positive, -1 if all negative, else an error."""
    if bool((weights > 0).all()):
        return 1
    if bool((weights < 0).all()):
        return -1
    raise InvalidCurveError(
        f"{what} is not a rational Bezier curve with positive weights: its weights are "
        f"[{', '.join(_format_number(w) for w in weights)}] (mixed signs or a zero mean the weight function "
        "vanishes on or near the interval); split the interval into pieces whose weights stay positive"
    )


def _batch_weight_signs(weights: np.ndarray) -> np.ndarray:
    """+1 or -1 per row of ``(N, d + 1)`` weights, or an error naming the first bad row."""
    positive = (weights > 0).all(axis=1)
    negative = (weights < 0).all(axis=1)
    bad = np.flatnonzero(~(positive | negative))
    if bad.size:
        row = int(bad[0])
        _weight_sign(weights[row], f"the segment in row {row} of the intervals")
    return np.where(positive, 1, -1)
