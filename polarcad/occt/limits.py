"""What OCCT needs of a curve before it sees it: its own rules, and the limits beyond which its evaluation overflows (issue 14).

Split from :mod:`polarcad.occt.convert` (which re-exports :func:`occt_weights`): every export goes
through :func:`polarcad.occt.convert.exportable` and :func:`polarcad.occt.convert.geom_of`, which call
:func:`occt_weights`. The limits are in :mod:`polarcad.occt.helpers`, each with what was measured:

=================================  ===========================================================
pole coordinates                   at most ``MAX_COORDINATE`` = 1e150 in magnitude
weights                            ratio max / min at most ``MAX_OCCT_WEIGHT_RATIO`` = 1e12;
                                   exported as they are, or scaled by one power of two
                                   (largest in [1, 2)) when the largest is outside [2^-64, 2^64]
distinct knots                     OCCT's rule k' - k > Epsilon(|k|) (``knot_spacing_problem``),
                                   all below ``Precision::IsInfinite`` (1e100)
knot spans                         max|P| (2 d / L)^d at most ``MAX_DERIVATIVE_SCALE`` = 1e300
=================================  ===========================================================
"""

from __future__ import annotations

import math

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import InvalidCurveError, NumericalOverflowError
from polarcad.occt import helpers
from polarcad.occt.helpers import MAX_COORDINATE, MAX_OCCT_WEIGHT_RATIO

__all__ = ["occt_weights"]

Curve = BezierCurve | BSplineCurve


def _check_parameters(curve: Curve, largest: float, what: str) -> None:
    """Knots below ``Precision::Infinite()``, spans long enough for OCCT's derivatives (``helpers.MAX_DERIVATIVE_SCALE``)."""
    knots = np.unique(np.asarray(curve.knots, dtype=float)) if isinstance(curve, BSplineCurve) else np.array([0.0, 1.0])
    if not float(np.abs(knots).max()) < helpers.INFINITE:
        raise InvalidCurveError(
            f"{what}'s knots reach {float(np.abs(knots).max()):.6g}: OCCT takes parameters at or beyond Precision::IsInfinite "
            f"({helpers.INFINITE:.6g}) for infinite (BRepBuilderAPI_MakeEdge: PointWithInfiniteParameter); expected knots "
            "of smaller magnitude (shift or scale them: the same points)"
        )
    shortest = float(np.diff(knots).min())
    scale = helpers.derivative_scale(largest, curve.degree, shortest)
    if scale > helpers.MAX_DERIVATIVE_SCALE:
        raise NumericalOverflowError(
            f"{what}'s shortest knot span {shortest:.6g} at degree {curve.degree} with poles up to {largest:.6g}: OCCT's "
            f"evaluator forms derivatives up to max|P| (2 d / L)^d = {scale:.6g}, expected at most "
            f"{helpers.MAX_DERIVATIVE_SCALE:.6g} (polarcad.occt.helpers.MAX_DERIVATIVE_SCALE), beyond which its points "
            "come out NaN; expected longer spans (scale the knots: the same points) or smaller poles"
        )


_UNTOUCHED = (2.0**-64, 2.0**64)
"""The weights are exported as they are while the largest lies in this range (see the module docstring)."""


def occt_weights(curve: Curve, what: str = "the curve") -> np.ndarray | None:
    """The weights OCCT gets for a float64 ``curve`` (None: polynomial), after checking what OCCT needs.

    Checks, before OCCT sees a value: every pole coordinate at most
    :data:`~polarcad.occt.helpers.MAX_COORDINATE` (1e150) in magnitude; weights within a ratio
    max / min of :data:`~polarcad.occt.helpers.MAX_OCCT_WEIGHT_RATIO` (1e12); a B-spline's distinct
    knots farther apart than OCCT's ``Epsilon(|knot|)`` (:func:`~polarcad.occt.helpers.knot_spacing_problem`).
    The weights come back scaled by a power of two when the largest lies outside [2^-64, 2^64]
    (the largest then in [1, 2): the same curve, every weight far above ``gp::Resolution()``).

    Raises
    ------
    NumericalOverflowError
        A pole coordinate beyond 1e150 (the message names it and the limit).
    InvalidCurveError
        Weights whose ratio exceeds 1e12, or two knots OCCT would take for one (both named, and the rule).

    Examples
    --------
    >>> import polarcad
    >>> occt_weights(polarcad.BezierCurve([[0.0], [1.0], [2.0]], [2.0**-1070, 2.0**-1069, 2.0**-1070])).tolist()  # subnormal
    [0.5, 1.0, 0.5]
    >>> occt_weights(polarcad.BezierCurve([[0.0], [1.0], [2.0]], [1.0, 1e13, 1.0]))
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidCurveError: the curve's weights have a ratio largest / smallest of 1e+13: OCCT evaluates them
    through a power-basis cache that loses weights below about 2.2e-16 of the largest (NaN points); expected a ratio of at
    most 1e+12 (polarcad.occt.helpers.MAX_OCCT_WEIGHT_RATIO)
    """
    points = np.abs(curve.points)
    if points.size and not float(points.max()) <= MAX_COORDINATE:
        index = int(np.argmax(points.max(axis=1)))
        raise NumericalOverflowError(
            f"{what}'s control point {index} has a coordinate of magnitude {float(points.max()):.6g}: expected at most "
            f"{MAX_COORDINATE:.6g} (polarcad.occt.helpers.MAX_COORDINATE), beyond which OCCT's evaluation overflows "
            "(its distances square the coordinates)"
        )
    if isinstance(curve, BSplineCurve):
        close = helpers.knot_spacing_problem(curve.knots)
        if close is not None:
            index, low, high = close
            raise InvalidCurveError(
                f"{what}'s distinct knots {low!r} and {high!r} (numbers {index} and {index + 1}) are {high - low!r} apart: "
                f"OCCT's Geom_BSplineCurve needs consecutive distinct knots k < k' with k' - k > Epsilon(|k|) "
                f"= {float(np.spacing(abs(low)))!r} (the gap from |k| to the next double), else 'Knots interval values too close'"
            )
    _check_parameters(curve, float(points.max()) if points.size else 0.0, what)
    if curve.weights is None:
        return None
    weights = np.asarray(curve.weights, dtype=float)
    largest, smallest = float(weights.max()), float(weights.min())
    if largest > smallest * MAX_OCCT_WEIGHT_RATIO:
        raise InvalidCurveError(
            f"{what}'s weights have a ratio largest / smallest of {largest / smallest:.6g}: OCCT evaluates them "
            "through a power-basis cache that loses weights below about 2.2e-16 of the largest (NaN points); expected a "
            f"ratio of at most {MAX_OCCT_WEIGHT_RATIO:.6g} (polarcad.occt.helpers.MAX_OCCT_WEIGHT_RATIO)"
        )
    if _UNTOUCHED[0] <= largest <= _UNTOUCHED[1]:
        return weights
    return np.ldexp(weights, 1 - math.frexp(largest)[1])
