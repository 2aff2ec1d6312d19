"""The exact rational pieces of conics and periodic B-splines over native parameters (split from :mod:`~polarcad.occt.convert`).

A circle, ellipse or hyperbola arc on native [a, b] is a rational quadratic
B-spline cut into :func:`conic_breaks`' equal native steps (at most pi/2 on
circles and ellipses, at most 1 on hyperbolas), its knots at those native
parameters; :class:`polarcad.occt.positions.ParameterMap` maps between the two
parameters exactly. A periodic B-spline's piece may run across its seam.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from polarcad.core.bspline import BSplineCurve
from polarcad.errors import InvalidParameterError
from polarcad.occt.helpers import HYPERBOLA_LIMIT, knot_spacing_problem, xyz

from OCP.Geom import Geom_Circle

__all__ = ["check_hyperbola_range", "conic_breaks", "conic_piece", "periodic_piece"]


def check_hyperbola_range(a: float, b: float) -> None:
    """Refuse native hyperbola parameters beyond :data:`~polarcad.occt.helpers.HYPERBOLA_LIMIT` (cosh and sinh overflow).

    >>> check_hyperbola_range(-2.0, 700.0)
    >>> check_hyperbola_range(0.0, 1e15)
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: a hyperbola's native parameters must lie within +-709.782712893384
    (log(DBL_MAX), polarcad.occt.helpers.HYPERBOLA_LIMIT: beyond it cosh and sinh overflow float64), got [0.0, 1000000000000000.0]
    """
    if not max(abs(a), abs(b)) <= HYPERBOLA_LIMIT:
        raise InvalidParameterError(
            f"a hyperbola's native parameters must lie within +-{HYPERBOLA_LIMIT!r} (log(DBL_MAX), "
            f"polarcad.occt.helpers.HYPERBOLA_LIMIT: beyond it cosh and sinh overflow float64), got [{a!r}, {b!r}]"
        )


_TURN_ULPS = 4
"""How far past one whole turn (in ulps of the range's magnitude) a circle's or ellipse's range may reach: round-off."""

_TURN_SLACK = 1e-9
"""And by OCCT's ``Precision::PConfusion()`` more: files written with 12 digits give a whole turn 6.28318530718 (4e-13 over)."""


def conic_breaks(a: float, b: float, hyperbolic: bool) -> tuple[list[float], float]:
    """The native parameters of the rational pieces' ends of a conic arc on [a, b], and the pieces' half-width.

    n = ceil(|b - a| / step) equal steps (step pi/2, or 1 for a hyperbola),
    the breaks a + (b - a) k / n and b; the half-width h = (b - a) / n / 2
    (negative when a > b), whose cosine (cosh) is the middle weight.

    Limits, checked before anything is allocated: a circle's or ellipse's range at most one turn
    (2 pi, up to 1e-9 and 4 ulps: at most 5 pieces); a hyperbola's parameters within
    :data:`~polarcad.occt.helpers.HYPERBOLA_LIMIT` (709.78: at most 1420 pieces); the breaks,
    which become knots, farther apart than OCCT's ``Epsilon(|knot|)``
    (:func:`~polarcad.occt.helpers.knot_spacing_problem`: a range of a few steps at native
    parameters near 1e17 has breaks that round together).

    >>> conic_breaks(0.0, 3.0, hyperbolic=True)
    ([0.0, 1.0, 2.0, 3.0], 0.5)
    >>> conic_breaks(1e17, 1e17 + 16.0, hyperbolic=False)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: the piece [1e+17, 1.0000000000000002e+17] of the circle or ellipse needs 11
    rational pieces whose knots (native parameters) round together at this magnitude: ...
    >>> conic_breaks(0.0, 7.0, hyperbolic=False)
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: the piece [0.0, 7.0] of the circle or ellipse is more than one turn
    (2 pi = 6.283185307179586) long: expected at most one turn
    """
    if hyperbolic:
        check_hyperbola_range(a, b)
    elif abs(b - a) > 2 * math.pi + _TURN_SLACK + _TURN_ULPS * math.ulp(max(abs(a), abs(b), 2 * math.pi)):
        raise InvalidParameterError(
            f"the piece [{a!r}, {b!r}] of the circle or ellipse is more than one turn (2 pi = {2 * math.pi!r}) long: "
            "expected at most one turn"
        )
    step = 1.0 if hyperbolic else math.pi / 2
    count = max(1, math.ceil(abs(b - a) / step * (1 - 1e-12)))
    breaks = [a + (b - a) * k / count for k in range(count)] + [b]
    close = knot_spacing_problem(breaks)
    if close is not None or len(set(breaks)) != len(breaks):
        raise InvalidParameterError(
            f"the piece [{a!r}, {b!r}] of the {'hyperbola' if hyperbolic else 'circle or ellipse'} needs {count} rational "
            f"pieces whose knots (native parameters) round together at this magnitude: OCCT's Geom_BSplineCurve needs "
            "consecutive knots k < k' with k' - k > Epsilon(|k|), the gap from |k| to the next double; expected native "
            "parameters nearer 0 (a circle's or ellipse's a whole number of turns nearer)"
        )
    return breaks, (b - a) / count / 2


def conic_piece(geom: Any, a: float, b: float, hyperbolic: bool) -> BSplineCurve:
    """The rational quadratic B-spline of a circle, ellipse or hyperbola arc on native [a, b].

    >>> from OCP.Geom import Geom_Circle
    >>> from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt
    >>> arc = conic_piece(Geom_Circle(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2.0), 0.0, 3.0, hyperbolic=False)
    >>> arc.knots.tolist()
    [0.0, 0.0, 0.0, 1.5, 1.5, 3.0, 3.0, 3.0]
    """
    frame = geom.Position()
    center = np.array(xyz(frame.Location()))
    x_axis, y_axis = np.array(xyz(frame.XDirection())), np.array(xyz(frame.YDirection()))
    if isinstance(geom, Geom_Circle):
        major = minor = geom.Radius()
    else:
        major, minor = geom.MajorRadius(), geom.MinorRadius()
    breaks, half = conic_breaks(a, b, hyperbolic)
    weight = math.cosh(half) if hyperbolic else math.cos(half)
    cosine, sine = (math.cosh, math.sinh) if hyperbolic else (math.cos, math.sin)
    points, weights = [xyz(geom.Value(a))], [1.0]
    for left, right in zip(breaks[:-1], breaks[1:], strict=True):
        middle = (left + right) / 2
        shoulder = center + (major * cosine(middle) / weight) * x_axis + (minor * sine(middle) / weight) * y_axis
        points += [shoulder.tolist(), xyz(geom.Value(right))]
        weights += [weight, 1.0]
    if not hyperbolic and abs(b - a) == 2 * math.pi:  # a whole turn: one point closes it (cos and sin of 2 pi round)
        points[-1] = points[0]
    knots = [breaks[0]] * 3 + [value for value in breaks[1:-1] for _ in range(2)] + [breaks[-1]] * 3
    if a > b:  # the knots must increase: mirror them, as BSplineCurve.reverse does
        knots = [a + b - value for value in knots]
    return BSplineCurve(points, knots, weights)


def _join_across_seam(curve: BSplineCurve, period: float, low: float, high: float) -> BSplineCurve:
    """The tail of one period, then the head of the next, joined at the seam."""
    start, end = curve.domain
    tail, head = curve.trim(low, end), curve.trim(start, high - period)
    degree = curve.degree
    head_knots = head.knots + period
    head_points = np.array(head.points)
    head_points[0] = tail.points[-1]
    points = np.concatenate([tail.points, head_points[1:]])
    weights = None
    if tail.weights is not None and head.weights is not None:
        weights = np.concatenate([tail.weights, head.weights[1:] * (tail.weights[-1] / head.weights[0])])
    knots = np.concatenate([tail.knots[: -(degree + 1)], [end] * degree, head_knots[degree + 1 :]])
    return BSplineCurve(points, knots, weights)


def periodic_piece(curve: BSplineCurve, period: float, a: float, b: float) -> BSplineCurve:
    """A piece of a periodic B-spline (unperiodized over one period) on any native [a, b], across the seam too.

    The piece's parameters are the native ones (shifted back by the whole periods taken off to reach the
    unperiodized layout), so its domain is [min(a, b), max(a, b)]. An end within 4 ulps of the seam is put on it
    (a piece of a few ulps across it would give knots closer than OCCT's resolution).

    >>> spline = BSplineCurve([[0.0], [1.0], [2.0], [1.0], [0.0]], [0, 0, 0, 1, 2, 3, 3, 3])
    >>> periodic_piece(spline, 3.0, 3.5, 4.5).domain
    (3.5, 4.5)
    """
    start, end = (float(value) for value in curve.domain)
    low, high = min(a, b), max(a, b)
    if high - low > period:
        raise InvalidParameterError(f"a piece of a periodic curve spans at most one period ({period}), got [{a}, {b}]")
    whole = high - low == period  # decided before the shift, whose rounding can move the difference by an ulp
    shift = math.floor((low - start) / period) * period
    low, high = low - shift, high - shift
    slack = _TURN_ULPS * math.ulp(max(abs(start), abs(end), period))
    if high > end and low >= end - slack:  # starts at the seam up to round-off: the piece lies in the next period
        low, high, shift = start, high - period, shift + period
    if end < high <= end + slack:  # ends at the seam up to round-off (a head of a few ulps makes knots OCCT refuses)
        high = end
    result = curve.trim(low, high) if high <= end else _join_across_seam(curve, period, low, high)
    if whole:  # a whole period: one point closes it
        points = np.array(result.points)
        points[-1] = points[0]
        weights = None if result.weights is None else np.array(result.weights)
        if weights is not None:
            weights[-1] = weights[0]
        result = BSplineCurve(points, result.knots, weights)
    if shift:
        result = BSplineCurve(result.points, result.knots + shift, result.weights)
    return result if a < b else result.reverse()
