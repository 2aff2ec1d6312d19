"""Polar forms (blossoms) on arrays: :func:`blossom`, and the argument checks the curve classes share.

The NLI kernels that used to live here are in :mod:`polarcad.core.kernels.nli`
(their accuracy bound is documented there); they are re-exported from this
module for existing imports (``from polarcad.core.blossom import error_scale``).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from polarcad.core import _checks
from polarcad.core.kernels.nli import (
    bezier_to_power_matrix,
    blossom_kernel,
    error_scale,
    evaluate_kernel,
    nli_stages,
    power_to_bezier_matrix,
    segment_kernel,
)
from polarcad.core.kernels.rational import homogeneous
from polarcad.core.types import PointsLike, Scalar, WeightsLike
from polarcad.errors import InvalidCurveError, InvalidParameterError

__all__ = [
    "bezier_to_power_matrix",
    "blossom",
    "blossom_kernel",
    "check_arguments",
    "check_power_coefficients",
    "error_scale",
    "evaluate_kernel",
    "nli_stages",
    "power_to_bezier_matrix",
    "segment_kernel",
]

NO_POINT_HINT = " (expected parameters where sum w_i B_i(t) != 0)"
"""What the zero-weight error of a rational Bezier curve adds: the parameters it expected."""


@_checks.quiet
def blossom(points: PointsLike, us: Sequence[Scalar], weights: WeightsLike | None = None) -> np.ndarray:
    """The polar form F[u_1, .., u_d] of the Bezier curve with these control points.

    A function on arrays for users who do not want curve objects: the same NLI
    and the same checks as :meth:`polarcad.BezierCurve.blossom`.

    Parameters
    ----------
    points : array_like, shape (d + 1, dim)
        Control points; Fractions give exact arithmetic.
    us : sequence of d real numbers
        The blossom's arguments, exactly as many as the degree.
    weights : array_like, shape (d + 1,), optional
        Positive weights of a rational curve (the homogeneous points are blossomed).

    Returns
    -------
    numpy.ndarray, shape (dim,)
        float64, or Fractions for exact input.

    Raises
    ------
    InvalidCurveError
        Points or weights that do not make a curve (NaN, ragged, empty, ...).
    InvalidParameterError
        The wrong number of arguments, or a non-finite one.

    Examples
    --------
    >>> import polarcad
    >>> from fractions import Fraction
    >>> P = [[Fraction(2), Fraction(-1)], [Fraction(3), Fraction(4)], [Fraction(1), Fraction(3)]]
    >>> [str(x) for x in polarcad.blossom(P, [0, 1])]   # control point property: F[0, 1] = P_1
    ['3', '4']
    >>> polarcad.blossom([[0.0], [1.0], [4.0]], [0.5, 0.5])
    array([1.5])
    """
    checked, checked_weights, exact, _ = _checks.curve_arrays(points, weights)
    arguments = check_arguments(us, checked.shape[0] - 1, exact)
    if checked_weights is None:
        value = blossom_kernel(checked, arguments)
    else:
        value, _ = _checks.split_homogeneous(blossom_kernel(homogeneous(checked, checked_weights, exact), arguments), NO_POINT_HINT)
    return _checks.frozen(_checks.check_result(np.array(value), "the blossom"))


def check_arguments(us: Sequence[Any], degree: int, exact: bool) -> list[Any]:
    """Check a blossom's argument list: exactly ``degree`` finite reals, in the curve's arithmetic.

    >>> check_arguments([0, 0.5], 2, False)
    [0.0, 0.5]
    """
    if isinstance(us, np.ndarray) and us.ndim != 1:
        raise InvalidParameterError(f"a blossom's arguments must be a sequence of {degree} real numbers, got an array of shape {us.shape}")
    if not isinstance(us, (Sequence, np.ndarray)) or isinstance(us, (str, bytes)):
        raise InvalidParameterError(f"a blossom's arguments must be a sequence of {degree} real numbers, got {_checks.describe(us)}")
    if len(us) != degree:
        raise InvalidParameterError(f"a degree {degree} curve's polar form takes exactly {degree} arguments, got {len(us)}")
    return [_checks.as_parameter(u, exact, f"blossom argument {k + 1}") for k, u in enumerate(us)]


def check_power_coefficients(coefficients: PointsLike) -> tuple[np.ndarray, bool]:
    """Power-form point coefficients a_0 .. a_d as a checked ``(d + 1, dim)`` array, and whether they are exact.

    >>> check_power_coefficients([[1, 3], [0, 1]])[0]
    array([[1., 3.],
           [0., 1.]])
    """
    array, kind = _checks.as_array(coefficients, "power-form coefficients", 2)
    exact = _checks.combine_kinds(kind) == "exact"
    result = _checks.convert(array, exact)
    _checks.check_finite(result, "power-form coefficients", InvalidCurveError)
    return result, exact
