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

from fractions import Fraction

import numpy as np

from polarcad.core import _checks
from polarcad.core._numbers import as_count, check_batch
from polarcad.core.blossom import NO_POINT_HINT, check_arguments, check_power_coefficients
from polarcad.core.kernels import batch, nli, rational
from polarcad.core.queries import CurveQueries
from polarcad.core.results import NLITable, RationalSegments
from polarcad.core.types import IntervalsLike, ParametersLike, PointsLike, Real, Scalar, WeightsLike
from polarcad.errors import InvalidParameterError, UnsupportedOperationError

__all__ = ["MAX_DEGREE_ELEVATED", "MAX_SEGMENT_DEPTH", "BezierCurve", "NLITable", "RationalSegments"]

MAX_DEGREE_ELEVATED = 1024
"""The highest degree :meth:`BezierCurve.elevate` (and :meth:`~polarcad.BSplineCurve.elevate`) may reach.

Far above OCCT's 25; elevation to it takes milliseconds for a Bezier curve. It
bounds the work and memory of a call whose ``times`` came from outside
(``elevate(10**6)`` would never return)."""

MAX_SEGMENT_DEPTH = 1100
"""The most bisections :meth:`BezierCurve.segment_pieces` may be asked for: float64's dyadic points in [0, 1]
have at most 1074 binary digits, so deeper bisection separates nothing more."""


class BezierCurve(CurveQueries):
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
    _no_point_hint = NO_POINT_HINT

    def __init__(self, points: PointsLike, weights: WeightsLike | None = None) -> None:
        self._assign(*_checks.curve_arrays(points, weights)[:3])

    # ------------------------------------------------------------------ attributes
    @property
    def degree(self) -> int:
        """d: one less than the number of control points."""
        return self._points.shape[0] - 1

    def _parameter(self, value: Scalar, what: str = "parameter") -> Real:
        return _checks.as_parameter(value, self._exact, what)

    # ------------------------------------------------------------------ polar form
    @_checks.quiet
    def blossom(self, *us: Scalar) -> np.ndarray:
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
            ``|F - exact| <= 4 d eps S`` (see :mod:`polarcad.core.kernels.nli`).

        Examples
        --------
        >>> from fractions import Fraction as Fr
        >>> curve = BezierCurve([[Fr(2), Fr(-1)], [Fr(3), Fr(4)], [Fr(1), Fr(3)]])
        >>> [str(x) for x in curve.blossom(0, 1)]
        ['3', '4']
        >>> [str(x) for x in curve.blossom(Fr(1, 2), Fr(1, 3))]
        ['7/3', '13/6']
        """
        arguments = check_arguments(us, self.degree, self._exact)
        value = nli.blossom_kernel(self._values(), arguments)
        points, _ = self._project(value)
        return _checks.frozen(_checks.check_result(np.array(points), "the blossom"))

    @_checks.quiet
    def nli_table(self, *us: Scalar) -> NLITable:
        """The whole NLI triangle of ``blossom(*us)``, stage by stage.

        Examples
        --------
        >>> table = BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]).nli_table(0.5, 0.25)
        >>> [stage.shape for stage in table.stages]
        [(3, 2), (2, 2), (1, 2)]
        >>> table.value
        array([0.75, 1.  ])
        """
        arguments = check_arguments(us, self.degree, self._exact)
        stages = nli.nli_stages(self._values(), arguments)
        projected = [self._project(stage) for stage in stages]
        points = tuple(_checks.frozen(_checks.check_result(np.array(p), "the NLI table")) for p, _ in projected)
        weights = None if self._weights is None else tuple(_checks.frozen(np.array(w)) for _, w in projected)
        return NLITable(tuple(arguments), points, weights)

    @_checks.quiet
    def evaluate(self, ts: ParametersLike) -> np.ndarray:
        """The curve at many parameters at once (vectorised, :mod:`polarcad.core.kernels.batch`).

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
        check_batch(_checks.batch_rows(ts), 8 * (4 * (self.dim + 1) + self.degree + 4), "evaluate")
        parameters = _checks.as_parameters(ts, self._exact, "parameters")
        values = batch.evaluate(self._values(), parameters)
        points, _ = self._project(values)
        return _checks.frozen(_checks.check_result(points, "the curve's values"))

    @_checks.quiet
    def __call__(self, t: Scalar) -> np.ndarray:
        """The point at one parameter t, F[t, .., t].

        >>> BezierCurve([[0.0, 0.0], [1.0, 1.0]])(0.25)
        array([0.25, 0.25])
        """
        parameter = self._parameter(t)
        value = nli.evaluate_kernel(self._values(), parameter)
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
            values = values * rational.weight_sign(values[:, -1], what)
            weights = np.array(_checks.check_result(values[:, -1], what))
            points = np.array(_checks.check_result(values[:, :-1] / weights[:, None], what))
        for row, parameter in zip((0, -1), ends, strict=True):
            if parameter is not None and parameter in (0, 1):
                points[row] = self._points[0 if parameter == 0 else -1]
        return BezierCurve._trusted(points, weights, self._exact)

    @_checks.quiet
    def segment(self, a: Scalar, b: Scalar) -> BezierCurve:
        """The curve on [a, b], reparametrized to [0, 1]: Q_i = F[a^(d-i), b^i].

        A Bezier curve always lives on [0, 1], so the piece does too (unlike
        :meth:`polarcad.BSplineCurve.trim`, which keeps the knots' native
        parameters); :meth:`segments` is the batch form, :meth:`split` cuts
        into consecutive pieces. Any real a and b: a > b gives the reversed piece, values outside [0, 1]
        extrapolate, and a == b gives a constant curve (every Q_i the point
        curve(a)).

        Accuracy: every float64 control point satisfies
        ``|Q_i - exact Q_i| <= 4 d eps S_i``, where S_i is the same NLI run on
        |P| with weights |1 - a|, |a|, |1 - b|, |b|
        (:func:`polarcad.core.kernels.nli.error_scale`); at every degree, for every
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
        values = nli.segment_kernel(self._values(), start, end)
        return self._piece(values, f"the segment on [{a}, {b}]", (start, end))

    @_checks.quiet
    def segment_pieces(self, a: Scalar, b: Scalar, max_depth: int = 40) -> tuple[tuple[Real, ...], tuple[BezierCurve, ...]]:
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
        depth = as_count(max_depth, "max_depth", 0, MAX_SEGMENT_DEPTH, "MAX_SEGMENT_DEPTH")
        start = self._parameter(a, "the interval start a")
        end = self._parameter(b, "the interval end b")
        zero, half, one = (Fraction(0), Fraction(1, 2), Fraction(1)) if self._exact else (0.0, 0.5, 1.0)
        values = nli.segment_kernel(self._values(), start, end)
        what = f"the segment on [{a}, {b}]"
        if self._weights is None or rational.one_sign(values[:, -1]):
            return (zero, one), (self.segment(start, end),)
        breaks = rational.sign_breaks(values[:, -1:], zero, one, half, depth, what)
        pieces = []
        for k, piece in enumerate(nli.split_kernel(values, breaks)):
            known = (start if k == 0 else None, end if k == len(breaks) - 2 else None)
            pieces.append(self._piece(piece, f"{what}, piece {k + 1}", known))
        return tuple(breaks), tuple(pieces)

    @_checks.quiet
    def segments(self, intervals: IntervalsLike) -> np.ndarray | RationalSegments:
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
            kernel of :mod:`polarcad.core.kernels.batch`: a row can differ from
            :meth:`segment`'s in the last bits; exact rows are identical.

        Examples
        --------
        >>> curve = BezierCurve([[0.0], [1.0], [4.0]])
        >>> curve.segments([[0.0, 0.5], [2.0, 1.0]])[:, :, 0]
        array([[ 0. ,  0.5,  1.5],
               [12. ,  7. ,  4. ]])
        """
        check_batch(_checks.batch_rows(intervals), 8 * (4 * (self.degree + 1) * (self.dim + 1) + 4), "segments")
        array = _checks.as_parameters(intervals, self._exact, "intervals", ndim=2)
        if array.shape[1:] != (2,):
            raise InvalidParameterError(f"intervals must have shape (N, 2), got an array of shape {array.shape}")
        values = batch.segments(self._values(), array[:, 0], array[:, 1])
        if self._weights is None:
            return _checks.frozen(_checks.check_result(values, "the segments"))
        values = values * rational.batch_weight_signs(values[..., -1])[:, None, None]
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
    def split(self, *ts: Scalar) -> tuple[BezierCurve, ...]:
        """Consecutive pieces [0, t_1], [t_1, t_2], .., [t_k, 1], joins bitwise equal.

        Each piece is reparametrized to [0, 1], as :meth:`segment` does
        (:meth:`polarcad.BSplineCurve.split` keeps native parameters). Each
        join point is computed once and used as the last control point of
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
        bounds: list[Real] = [0, *parameters, 1]
        pieces = nli.split_kernel(self._values(), bounds)
        return tuple(
            self._piece(piece, f"the piece on [{start}, {end}]", (start, end))
            for piece, start, end in zip(pieces, bounds[:-1], bounds[1:], strict=True)
        )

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
        Rational curves elevate their homogeneous points. ``times`` is a Python
        or numpy integer >= 0; the new degree may not pass
        :data:`MAX_DEGREE_ELEVATED` (1024).

        Examples
        --------
        >>> BezierCurve([[0.0], [3.0]]).elevate(2).points[:, 0]
        array([0., 1., 2., 3.])
        """
        limit = f"MAX_DEGREE_ELEVATED {MAX_DEGREE_ELEVATED} - degree {self.degree}"
        count = as_count(times, "times", 0, MAX_DEGREE_ELEVATED - self.degree, limit)
        return self._piece(nli.elevate_kernel(self._values(), count, self._exact), "the elevated curve")

    # ------------------------------------------------------------------ power form
    @classmethod
    @_checks.quiet
    def from_power(cls, coefficients: PointsLike) -> BezierCurve:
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
        The lecture's example (1, 3) + (0, 1) t + (-1, 2) t^2:

        >>> from fractions import Fraction as Fr
        >>> curve = BezierCurve.from_power([[Fr(1), Fr(3)], [Fr(0), Fr(1)], [Fr(-1), Fr(2)]])
        >>> [[str(x) for x in point] for point in curve.points]
        [['1', '3'], ['1', '7/2'], ['0', '6']]
        """
        array, exact = check_power_coefficients(coefficients)
        matrix = nli.power_to_bezier_matrix(array.shape[0] - 1, exact)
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
        matrix = nli.bezier_to_power_matrix(self.degree, self._exact)
        return _checks.frozen(_checks.check_result(matrix @ self._points, "the power-form coefficients"))
