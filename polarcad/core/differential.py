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
from polarcad.core._numbers import as_flag, check_batch
from polarcad.core.base import CurveBase
from polarcad.core.kernels import derivatives as kernels
from polarcad.core.kernels import frames
from polarcad.core.types import ParametersLike, Scalar
from polarcad.errors import DegenerateCurveError, InvalidCurveError, InvalidParameterError, UnsupportedOperationError

if TYPE_CHECKING:
    from polarcad.core.bspline import BSplineCurve

__all__ = ["MAX_ORDER", "DifferentialMixin"]


MAX_ORDER = 64
"""The highest derivative order polarcad computes: the m-th derivative's scale grows like d^m
(d!/(d-m)! for a polynomial, faster for a rational curve), so past a few dozen orders no digit of
a float64 result is left, and an unbounded order would allocate ``(N, order + 1, dim)`` arrays
of any size (an order of 10**9 asked for gigabytes)."""


def _order(order: Any, what: str = "order") -> int:
    if isinstance(order, (bool, np.bool_)) or not isinstance(order, (int, np.integer)) or order < 0:
        raise InvalidParameterError(f"{what} must be a non-negative integer, got {order!r}")
    if order > MAX_ORDER:
        raise InvalidParameterError(f"{what} must be at most {MAX_ORDER} (MAX_ORDER), got {order}")
    return int(order)


def _degenerate(parameters: np.ndarray, rows: np.ndarray, what: str) -> DegenerateCurveError:
    row = int(rows[0])
    return DegenerateCurveError(f"{what} at parameter {parameters[row]} (index {row}, {rows.size} such parameters)")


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
        extrapolate = as_flag(extrapolate, "extrapolate")
        check_batch(_checks.batch_rows(ts), 32 * (self.dim + 1) * (self.degree + 4), "the parameters")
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
            0 .. :data:`MAX_ORDER` (64); orders above the degree of a polynomial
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
            negative or non-integer order, or one above :data:`MAX_ORDER`.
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
          spans is refused as above); the order after that is the zero curve,
          again as a degree 1 B-spline;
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
          difference 2), each of the m final elevations 4: gamma_(m (d + 11)),
          about m (d + 11) / 2 eps, below the stated bound.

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
        from polarcad.core import compose

        return compose.derivative_curve(self, count)  # type: ignore[arg-type, return-value]

    # ------------------------------------------------------------------ differential geometry
    def _table(self, ts: ParametersLike, order: int, extrapolate: bool, what: str) -> tuple[np.ndarray, np.ndarray]:
        if what in ("binormal", "torsion") and self.dim != 3:
            raise UnsupportedOperationError(
                f"{what} needs a 3D curve, got dim = {self.dim} (a planar curve's binormal is +-z and its torsion 0: "
                "embed it with z = 0 to ask)"
            )
        parameters = self._checked_parameters(ts, extrapolate)
        return parameters, self.derivatives(parameters, order, extrapolate=True)

    def tangent(self, ts: ParametersLike, extrapolate: bool = False) -> np.ndarray:
        """The unit tangent C' / |C'| at every parameter, ``(N, dim)`` float64.

        Where C'(t) = 0 exactly (a cusp, or coincident control points at an
        end) it is the right-hand limit of the unit tangent: the first
        non-vanishing derivative C^(m), m <= max(d, 1), normalised. Exact curves:
        the exact vector rounded, then normalised. Accuracy, to first order:
        each component within ``E_m / |C^(m)| + 3 eps`` of the exact unit vector
        (E_m the bound of :meth:`derivatives` for the vector used, plus the
        normalisation's roundings).

        Raises
        ------
        DegenerateCurveError
            Where every derivative vanishes (a curve constant near t), naming the
            parameter.

        Examples
        --------
        >>> import polarcad
        >>> polarcad.BezierCurve([[0.0, 0.0], [0.0, 0.0], [3.0, 4.0]]).tangent([0.0, 1.0])
        array([[0.6, 0.8],
               [0.6, 0.8]])
        """
        parameters, table = self._table(ts, 1, extrapolate, "tangent")
        vectors = np.array(table[:, 1])
        stopped = np.flatnonzero(np.asarray((vectors == 0).all(axis=1), dtype=bool))
        if stopped.size:  # C' = 0 there: the first non-vanishing derivative
            higher, none = frames.first_nonzero(self.derivatives(parameters[stopped], max(self.degree, 1), extrapolate=True))
            if none.size:
                raise _degenerate(parameters, stopped[none], "the tangent is undefined: every derivative of the curve is 0")
            vectors[stopped] = higher
        return _checks.frozen(frames.unit(vectors)[0])

    def curvature(self, ts: ParametersLike, extrapolate: bool = False) -> np.ndarray:
        """The curvature |C' x C''| / |C'|^3 at every parameter, ``(N,)`` float64, in any dimension.

        Through the Gram minors: kappa = sqrt(sum_(i<j) (a_i b_j - a_j b_i)^2) / |a|^3
        with a = C', b = C'' (Lagrange's identity without its cancellation); 0
        for a 1D curve. Exact curves: kappa^2 exactly, one rounding, one square
        root (within 1.5 eps relative). Float64, to first order:
        ``|kappa - exact| <= E_2 / |a|^2 + 3 kappa E_1 / |a| + 8 eps kappa``, E_m the
        Euclidean norm of the bound of :meth:`derivatives` (the derivatives'
        errors, then the minors, norms and quotient; tested against closed forms).

        Raises
        ------
        DegenerateCurveError
            Where C'(t) = 0 exactly (the Frenet formula does not apply; the limit
            may be infinite), naming the parameter.

        Examples
        --------
        >>> import polarcad
        >>> arc = polarcad.BezierCurve([[2.0, 0.0], [2.0, 2.0], [0.0, 2.0]], weights=[1.0, 2**-0.5, 1.0])
        >>> [round(float(k), 14) for k in arc.curvature([0.0, 0.3, 1.0])]   # radius 2
        [0.5, 0.5, 0.5]
        """
        parameters, table = self._table(ts, 2, extrapolate, "curvature")
        stopped = np.flatnonzero(np.asarray((table[:, 1] == 0).all(axis=1), dtype=bool))
        if stopped.size:
            raise _degenerate(parameters, stopped, "the curvature is undefined: the first derivative is 0")
        return _checks.frozen(frames.curvatures(table[:, 1], table[:, 2]))

    def normal(self, ts: ParametersLike, extrapolate: bool = False) -> np.ndarray:
        """The principal unit normal at every parameter, ``(N, dim)`` float64 (towards the centre of curvature).

        N = (C'' - (C''.T) T) / |C'' - (C''.T) T|, T the unit tangent; in 2D too (the
        side the curve turns to, not a fixed rotation of T).

        Raises
        ------
        DegenerateCurveError
            Where the normal is undefined: C' = 0, or zero curvature (C'' parallel
            to C' or zero, e.g. everywhere on a straight line), naming the parameter.

        Examples
        --------
        >>> import polarcad
        >>> arc = polarcad.BezierCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], weights=[1.0, 2**-0.5, 1.0])
        >>> arc.normal([0.0])
        array([[-1.,  0.]])
        """
        parameters, table = self._table(ts, 2, extrapolate, "normal")
        vectors, undefined = frames.normals(table[:, 1], table[:, 2])
        if undefined.size:
            raise _degenerate(parameters, undefined, "the normal is undefined: zero curvature or a zero first derivative")
        return _checks.frozen(vectors)

    def binormal(self, ts: ParametersLike, extrapolate: bool = False) -> np.ndarray:
        """The unit binormal C' x C'' / |C' x C''| = T x N at every parameter, ``(N, 3)`` float64 (3D only).

        Raises
        ------
        UnsupportedOperationError
            For a curve that is not 3D (embed a planar one with z = 0).
        DegenerateCurveError
            Where C' x C'' = 0 (zero curvature or C' = 0), naming the parameter.

        Examples
        --------
        >>> import polarcad
        >>> polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]]).binormal([0.5])
        array([[0., 0., 1.]])
        """
        parameters, table = self._table(ts, 2, extrapolate, "binormal")
        vectors, undefined = frames.binormals(table[:, 1], table[:, 2])
        if undefined.size:
            raise _degenerate(parameters, undefined, "the binormal is undefined: C' x C'' = 0")
        return _checks.frozen(vectors)

    def torsion(self, ts: ParametersLike, extrapolate: bool = False) -> np.ndarray:
        """The torsion (C' x C'') . C''' / |C' x C''|^2 at every parameter, ``(N,)`` float64 (3D only).

        Exact curves: formed exactly and rounded once (0.5 eps relative). 0 for
        a planar curve (exactly 0 when it lies in a coordinate plane). Float64,
        to first order: ``|tau - exact| <= (E_3 |a x b| + 2 (|a| E_2 + |b| E_1) (|c| + 2 |tau| |a x b|)) / |a x b|^2
        + 8 eps |tau|`` (a, b, c = C', C'', C''', E_m as for :meth:`curvature`).

        Raises
        ------
        UnsupportedOperationError
            For a curve that is not 3D.
        DegenerateCurveError
            Where C' x C'' = 0 (the Frenet frame is undefined), naming the parameter.

        Examples
        --------
        >>> import polarcad
        >>> from fractions import Fraction as Fr
        >>> power = [[Fr(0)] * 3, [Fr(1), Fr(0), Fr(0)], [Fr(0), Fr(1), Fr(0)], [Fr(0), Fr(0), Fr(1)]]
        >>> polarcad.BezierCurve.from_power(power).torsion([0, 1]).tolist()   # (t, t^2, t^3): 3 / (9 t^4 + 9 t^2 + 1)
        [3.0, 0.15789473684210525]
        """
        parameters, table = self._table(ts, 3, extrapolate, "torsion")
        result = frames.torsions(table[:, 1], table[:, 2], table[:, 3])
        undefined = np.flatnonzero(np.isnan(result))
        if undefined.size:
            raise _degenerate(parameters, undefined, "the torsion is undefined: C' x C'' = 0")
        return _checks.frozen(result)

    # ------------------------------------------------------------------ reparametrization
    def reparametrize(self, a: Scalar, b: Scalar) -> BSplineCurve:
        """The same curve on the domain [a, b] (an affine change of parameter), as a :class:`~polarcad.BSplineCurve`.

        D(s) = C(t0 + (s - a) (t1 - t0) / (b - a)), [t0, t1] the curve's domain
        ([0, 1] for a Bezier curve, which becomes a one-span B-spline; a degree 0
        Bezier curve is first written with degree 1). a > b reverses the
        direction: the result lives on [b, a] with D(a) = C(t0) and D(b) = C(t1)
        (it is ``reverse().reparametrize(b, a)``). Every knot k maps to
        a + (k - t0) / (t1 - t0) (b - a), the domain's ends to a and b exactly.
        Control points and weights are unchanged, bit for bit; exact curves map
        their knots exactly. In float64 only the knots round: four operations,
        each knot within 2 eps (|a| + |b - a|) of its exact image (the new knot
        vector is checked like any other).

        Raises
        ------
        InvalidParameterError
            a == b, or non-finite a or b.

        Examples
        --------
        >>> import polarcad
        >>> curve = polarcad.BezierCurve([[0.0], [1.0], [4.0]]).reparametrize(2, 6)
        >>> curve.domain, curve(4.0).tolist()
        ((2.0, 6.0), [1.5])
        >>> reversed_ = polarcad.BezierCurve([[0.0], [1.0], [4.0]]).reparametrize(1, 0)
        >>> reversed_.domain, reversed_(1.0).tolist()
        ((0.0, 1.0), [0.0])
        """
        from polarcad.core.bezier import BezierCurve
        from polarcad.core.bspline import BSplineCurve

        start = _checks.as_parameter(a, self._exact, "the new domain start a")
        end = _checks.as_parameter(b, self._exact, "the new domain end b")
        if start == end:
            raise InvalidParameterError(f"reparametrize needs a non-empty domain (a != b), got a = b = {start}")
        if isinstance(self, BezierCurve):
            spline = BSplineCurve.from_bezier(self if self.degree else self.elevate(1))
        else:
            assert isinstance(self, BSplineCurve)
            spline = self
        if start > end:
            return spline.reverse().reparametrize(end, start)
        low, high = spline.domain
        if (low, high) == (start, end):
            return spline
        knots: Any = spline.knots  # float64 or Fractions, with the parameters' arithmetic
        mapped = start + (knots - low) / (high - low) * (end - start)
        mapped[knots == low], mapped[knots == high] = start, end
        return BSplineCurve(spline.points, np.array(mapped), spline.weights)
