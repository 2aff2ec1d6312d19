"""Derivatives and the differential geometry of a curve, and its reparametrization.

``derivatives``, ``derivative(order)``, ``tangent``, ``normal``, ``binormal``, ``curvature``,
``torsion``, ``reparametrize``.

The methods live on a mixin that both curve classes inherit (through
:class:`polarcad.core.queries.CurveQueries`), so each is written once for Bezier and
B-spline curves, polynomial and rational. The numerical work is in
:mod:`polarcad.core.kernels.derivatives` (its docstring derives the accuracy bounds).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Self

import numpy as np

from polarcad.core import _checks
from polarcad.core.base import CurveBase
from polarcad.core.kernels import derivatives as kernels
from polarcad.core.types import ParametersLike
from polarcad.errors import InvalidCurveError, InvalidParameterError, UnsupportedOperationError

if TYPE_CHECKING:
    from polarcad.core.bezier import BezierCurve
    from polarcad.core.bspline import BSplineCurve

EPS = 2.0**-52

__all__ = ["DifferentialMixin"]


def _order(order: Any, what: str = "order") -> int:
    if isinstance(order, (bool, np.bool_)) or not isinstance(order, (int, np.integer)) or order < 0:
        raise InvalidParameterError(f"{what} must be a non-negative integer, got {order!r}")
    return int(order)


def _bezier_derivative(curve: BezierCurve, order: int) -> BezierCurve:
    """The derivative curve of a Bezier curve (see :meth:`DifferentialMixin.derivative`)."""
    from polarcad.core.bezier import BezierCurve

    exact, degree = curve.is_exact, curve.degree
    if degree == 0 or (order > degree and curve.weights is None):
        return BezierCurve._trusted(np.array(curve.points[:1] * 0), None, exact)
    if curve.weights is None:
        points = _checks.check_result(kernels.hodograph_points(curve.points, order), "the derivative")
        return BezierCurve._trusted(np.array(points), None, exact)
    numerator, weights = kernels.rational_derivative(curve.homogeneous_points, order)
    points = _checks.check_result(numerator / weights[:, None], "the derivative")
    return BezierCurve._trusted(np.array(points), _checks.check_result(np.array(weights), "the derivative"), exact)


def _jump(left: np.ndarray, right: np.ndarray, scale: Any, exact: bool) -> bool:
    """True when two values that should agree differ by more than rounding (exactly: at all)."""
    if exact:
        return bool((left != right).any())
    return bool(np.max(np.abs(np.asarray(left, dtype=np.float64) - np.asarray(right, dtype=np.float64))) > scale)


def _corner(knot: Any, order: int) -> UnsupportedOperationError:
    return UnsupportedOperationError(
        f"the derivative of order {order} jumps at the knot {_checks.format_number(knot)} (the curve is not "
        f"C{order} there): a B-spline cannot represent it; split the curve at that knot (split) or take "
        "values with derivatives()"
    )


def _spline_hodograph(curve: BSplineCurve, order: int) -> tuple[np.ndarray, np.ndarray, int]:
    """One derivative of a polynomial B-spline: control points, knots, degree; jumps merged or refused."""
    from polarcad.core.kernels.knots import knot_runs

    points, knots = kernels.spline_hodograph(curve.points, curve.knots, curve.degree)
    degree, exact = curve.degree - 1, curve.is_exact
    old = np.abs(np.asarray(curve.points, dtype=np.float64))
    widths = np.abs(np.asarray(knots[degree + 1 : degree + 1 + points.shape[0]] - knots[: points.shape[0]], dtype=np.float64))
    scales = curve.degree * (old[1:] + old[:-1]).max(axis=1) / widths  # S_i of the rounding in Q_i
    starts, lengths = knot_runs(knots)
    runs = [int(start) for start, length in zip(starts[1:-1], lengths[1:-1], strict=True) if length > degree]
    keep = np.ones(points.shape[0], dtype=bool)
    keep_knots = np.ones(knots.shape[0], dtype=bool)
    for s in runs:  # knots of multiplicity degree + 1: the derivative's left value Q_(s-1), right value Q_s
        if _jump(points[s - 1], points[s], 8 * EPS * (scales[s - 1] + scales[s]), exact):
            raise _corner(knots[s], order)
        keep[s], keep_knots[s] = False, False
    return _checks.check_result(np.array(points[keep]), "the derivative"), np.array(knots[keep_knots]), degree


def _spline_derivative(curve: BSplineCurve, order: int) -> BSplineCurve:
    """The derivative curve of a B-spline (see :meth:`DifferentialMixin.derivative`)."""
    from polarcad.core.bspline import BSplineCurve
    from polarcad.core.pieces import bezier_spans

    if curve.weights is None:
        for step in range(1, order + 1):
            points, knots, degree = _spline_hodograph(curve, step)
            if degree == 0:  # constant on every span; merged above only where no jump: one constant
                start, end = curve.domain
                knots = np.array([start, start, end, end], dtype=object if curve.is_exact else np.float64)
                points = np.array([points[0], points[0]])
            curve = BSplineCurve._trusted(points, None, curve.is_exact, knots)
        return curve
    spans = bezier_spans(curve)
    pieces = []
    for span in spans:
        piece = _bezier_derivative(span.piece, order)
        factor = (span.end - span.start) ** order
        pieces.append(type(piece)._trusted(np.array(piece.points / factor), piece.weights, piece.is_exact))
    for k in range(1, len(pieces)):
        left, right = pieces[k - 1], pieces[k]
        assert left.weights is not None and right.weights is not None
        factor = 64 * (order + 1) * curve.degree * EPS
        scale = factor * float(np.max(np.abs(np.asarray(np.vstack([left.points, right.points]), dtype=np.float64))))
        weight_scale = factor * float(max(left.weights[-1], right.weights[0]))
        if _jump(left.points[-1], right.points[0], scale, curve.is_exact) or _jump(
            left.weights[-1:], right.weights[:1], weight_scale, curve.is_exact
        ):
            raise _corner(spans[k].start, order)
        points, weights = np.array(right.points), np.array(right.weights)
        points[0], weights[0] = left.points[-1], left.weights[-1]
        pieces[k] = type(right)._trusted(points, weights, right.is_exact)
    return BSplineCurve.from_bezier_pieces(pieces, [span.start for span in spans] + [spans[-1].end])


class DifferentialMixin(CurveBase):
    """The methods of :mod:`polarcad.core.differential` (a mixin of both curve classes).

    Examples
    --------
    >>> import polarcad
    >>> issubclass(polarcad.BezierCurve, DifferentialMixin)
    True
    """

    __slots__ = ()

    # ------------------------------------------------------------------ helpers
    def _checked_parameters(self, ts: ParametersLike, extrapolate: bool) -> np.ndarray:
        """The parameters as an array in the curve's arithmetic; a B-spline's inside its domain unless ``extrapolate``."""
        parameters = _checks.as_parameters(ts, self._exact, "parameters")
        domain = getattr(self, "domain", None)
        if domain is not None and not extrapolate and parameters.shape[0]:
            start, end = domain
            outside = np.flatnonzero(~np.asarray((parameters >= start) & (parameters <= end), dtype=bool))
            if outside.size:
                raise InvalidParameterError(
                    f"parameters must lie in the domain [{_checks.format_number(start)}, {_checks.format_number(end)}], "
                    f"got {parameters[outside[0]]} at index {int(outside[0])} "
                    "(pass extrapolate=True to extend the first or last span's polynomial)"
                )
        return parameters

    def _raw_derivatives(self, parameters: np.ndarray, order: int) -> np.ndarray:
        """Derivatives 0 .. order of the kernel values (the homogeneous curve of a rational one)."""
        from polarcad.core.bspline import BSplineCurve
        from polarcad.core.kernels import knots as knot_kernels

        if not isinstance(self, BSplineCurve):
            return kernels.bezier_derivatives(self._values(), parameters, order)
        spans = knot_kernels.span_indices(*self._span_table(), parameters)
        return kernels.spline_derivatives(self._values(), self.knots, self.degree, spans, parameters, order)

    def _project_derivatives(self, raw: np.ndarray, parameters: np.ndarray) -> np.ndarray:
        if self._weights is None:
            return raw
        zero = np.flatnonzero(np.asarray(raw[:, 0, -1] == 0, dtype=bool))
        if zero.size:
            raise InvalidCurveError(
                f"the curve's weight function is 0 at parameter {parameters[zero[0]]} (index {int(zero[0])}): "
                "expected a positive weight, but the curve passes through infinity there"
            )
        return kernels.project_derivatives(raw)

    # ------------------------------------------------------------------ derivatives
    @_checks.quiet
    def derivatives(self, ts: ParametersLike, order: int = 1, extrapolate: bool = False) -> np.ndarray:
        """The point and its derivatives up to ``order`` at every parameter.

        Parameters
        ----------
        ts : array_like, shape (N,)
            Finite parameters. A Bezier curve lives on [0, 1] and extrapolates
            freely (as :meth:`~polarcad.BezierCurve.evaluate` does; ``extrapolate`` is
            ignored); a B-spline takes native parameters inside its domain, or
            outside with ``extrapolate=True`` (the first or last span's
            polynomial). At a knot the right-hand span's polynomial is used (the
            last span at the domain's end), as in ``evaluate``.
        order : int, default 1
            Any non-negative integer; orders above the degree of a polynomial
            curve are 0.
        extrapolate : bool, default False
            B-splines only (see ``ts``).

        Returns
        -------
        numpy.ndarray, shape (N, order + 1, dim)
            Row m is C^(m)(t) (row 0 the point). float64, or Fractions (exact)
            for an exact curve: every entry is then the exact derivative.

        Accuracy
        --------
        Polynomial curves (float64), componentwise:
        ``|computed - exact| <= 4 d eps S_m`` with, for a Bezier curve,
        S_m(t) = d!/(d-m)! sum_i |B^(d-m)_i(t)| sum_j C(m, j) |P_(i+j)|
        (the hodograph's own evaluation scale; for m = 0 the bound of
        ``evaluate``), and for a B-spline the same de Boor stages run on |P| with
        |alpha|, |beta| and |knot widths|. Rational curves: the quotient rule on
        the homogeneous curve, within ``4 (d + m + 1) eps R_m`` (first order),
        R_m the propagated running scale. The derivations and the scales are in
        :mod:`polarcad.core.kernels.derivatives` (``bezier_error_scales``,
        ``spline_error_scales``, ``projected_error_scales``).

        Raises
        ------
        InvalidParameterError
            Non-finite parameters, a B-spline parameter outside the domain, a
            negative or non-integer order.
        InvalidCurveError
            A rational curve whose weight function is 0 at a parameter.

        Examples
        --------
        >>> import polarcad
        >>> curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
        >>> curve.derivatives([0.5], order=2)[0]
        array([[ 1.,  1.],
               [ 2.,  0.],
               [ 0., -8.]])
        >>> from fractions import Fraction as Fr
        >>> quarter = polarcad.BezierCurve([[Fr(1), Fr(0)], [Fr(1), Fr(1)], [Fr(0), Fr(1)]], weights=[2, 1, 1])
        >>> [[str(x) for x in row] for row in quarter.derivatives([0], order=1)[0]]
        [['1', '0'], ['0', '1']]
        """
        count = _order(order)
        parameters = self._checked_parameters(ts, extrapolate)
        if parameters.shape[0] == 0:
            return _checks.frozen(np.zeros((0, count + 1, self.dim), dtype=object if self._exact else np.float64))
        raw = self._raw_derivatives(parameters, count)
        result = self._project_derivatives(raw, parameters)
        return _checks.frozen(_checks.check_result(np.ascontiguousarray(result), "the derivatives"))

    @_checks.quiet
    def derivative(self, order: int = 1) -> Self:
        """The derivative curve C^(m), of the same class (native parameters kept).

        * polynomial Bezier: the hodograph, degree d - m, control points
          d!/(d-m)! Delta^m P_i; for m > d (or any degree 0 curve, rational
          too) the zero curve of degree 0 (polynomial);
        * polynomial B-spline: the derivative B-spline, degree d - 1 per order,
          Q_i = d (P_(i+1) - P_i) / (t_(i+d+1) - t_(i+1)) on the knots without the
          first and last. Where a knot has multiplicity d the derivative may
          jump: if Q_(s-1) and Q_s agree (exactly for an exact curve; in float64
          within 8 eps (S_(s-1) + S_s), S_i = d (|P_i| + |P_(i+1)|) / width_i, the
          rounding of the stored points) one copy of the knot goes, else
          :class:`UnsupportedOperationError` names the knot. A derivative of
          degree 0 (m = d) is a constant only: it comes back as a degree 1
          B-spline with two equal points on the same domain (a jump between
          spans is refused as above); higher orders are the zero curve so;
        * rational Bezier: C^(m) = N_m / w^(m+1), a rational curve of degree
          (m + 1) d (2d for m = 1): N_1 = A' w - A w' and N_m = N_(m-1)' w - m w' N_(m-1)
          (A = w C the homogeneous numerator), elevated to (m + 1) d; the
          weights are the Bernstein coefficients of w^(m+1) (positive);
        * rational B-spline: the rational derivatives of its Bezier pieces,
          scaled by 1 / width^m, joined by :meth:`~polarcad.BSplineCurve.from_bezier_pieces`
          (interior knots of multiplicity (m + 1) d); a join whose two sides
          differ by more than 64 (m + 1) d eps times the pieces' largest
          control point (exactly: at all) is a corner of the derivative and is
          refused, otherwise the left side's value is kept.

        ``order=0`` is the curve itself. Exact curves give exact derivative curves.

        Accuracy (float64), per control point and coordinate, against the exact
        derivative curve of the stored data:

        * polynomial Bezier: ``(m + 1) eps M_i``, M_i = d!/(d-m)! sum_j C(m, j) |P_(i+j)|
          (m levels of differences and the factor: gamma_(m+1));
        * polynomial B-spline, each order: ``2 eps S_i``, S_i = d (|P_i| + |P_(i+1)|) / width_i
          (difference, factor, width and quotient: gamma_4);
        * rational Bezier: the homogeneous points (N_m, w^(m+1)) within
          ``4 (m + 1) (d + 1) eps S``, S the same computation on absolute values
          with every difference a sum (``kernels.derivatives.rational_derivative(...,
          absolute=True)``): each of the m steps meets at most d + 7 roundings on
          any term (hodograph 2, Bernstein product d + 4, the factor m and the
          difference 2), each of the m final elevations 4, so gamma_(m (d + 11)),
          below the stated bound.

        Examples
        --------
        >>> import polarcad
        >>> polarcad.BezierCurve([[0.0], [1.0], [4.0]]).derivative().points[:, 0]
        array([2., 6.])
        >>> spline = polarcad.BSplineCurve([[0.0], [1.0], [3.0], [0.0]], [0, 0, 0, 0.5, 1, 1, 1])
        >>> hodograph = spline.derivative()
        >>> hodograph.degree, hodograph.knots.tolist(), hodograph.points[:, 0].tolist()
        (1, [0.0, 0.0, 0.5, 1.0, 1.0], [4.0, 4.0, -12.0])
        >>> circle = polarcad.BezierCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], weights=[1.0, 2**-0.5, 1.0])
        >>> circle.derivative().degree
        4
        """
        count = _order(order)
        if count == 0:
            return self
        from polarcad.core.bezier import BezierCurve
        from polarcad.core.bspline import BSplineCurve

        if isinstance(self, BezierCurve):
            return _bezier_derivative(self, count)  # type: ignore[return-value]
        assert isinstance(self, BSplineCurve)
        return _spline_derivative(self, count)  # type: ignore[return-value]
