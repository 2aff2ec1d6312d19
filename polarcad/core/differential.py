"""Derivatives and the differential geometry of a curve, and its reparametrization.

``derivatives``, ``derivative(order)``, ``tangent``, ``normal``, ``binormal``, ``curvature``,
``torsion``, ``reparametrize``.

The methods live on a mixin that both curve classes inherit (through
:class:`polarcad.core.queries.CurveQueries`), so each is written once for Bezier and
B-spline curves, polynomial and rational. The numerical work is in
:mod:`polarcad.core.kernels.derivatives` (its docstring derives the accuracy bounds).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from polarcad.core import _checks
from polarcad.core.base import CurveBase
from polarcad.core.kernels import derivatives as kernels
from polarcad.core.types import ParametersLike
from polarcad.errors import InvalidCurveError, InvalidParameterError

__all__ = ["DifferentialMixin"]


def _order(order: Any, what: str = "order") -> int:
    if isinstance(order, (bool, np.bool_)) or not isinstance(order, (int, np.integer)) or order < 0:
        raise InvalidParameterError(f"{what} must be a non-negative integer, got {order!r}")
    return int(order)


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
