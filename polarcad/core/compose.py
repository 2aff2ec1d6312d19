"""Curves built from curves: derivative curves, joins of consecutive curves into one B-spline.

:func:`join` is the public function (``polarcad.join``); :func:`derivative_curve` is
what :meth:`~polarcad.BezierCurve.derivative` and :meth:`~polarcad.BSplineCurve.derivative`
call (the rules are in the method's docstring).
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from fractions import Fraction
from typing import Any

import numpy as np

from polarcad.core import _checks
from polarcad.core._numbers import describe
from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.core.kernels import derivatives as kernels
from polarcad.core.kernels.knots import knot_runs
from polarcad.core.pieces import bezier_spans
from polarcad.core.types import ParametersLike
from polarcad.errors import InvalidCurveError, InvalidParameterError, UnsupportedOperationError

__all__ = ["derivative_curve", "join"]

EPS = 2.0**-52


def derivative_curve(curve: BezierCurve | BSplineCurve, order: int) -> BezierCurve | BSplineCurve:
    """The derivative curve of order >= 1 (the rules: :meth:`polarcad.BezierCurve.derivative`).

    >>> derivative_curve(BezierCurve([[0.0], [1.0], [4.0]]), 1).points[:, 0].tolist()
    [2.0, 6.0]
    """
    if isinstance(curve, BezierCurve):
        return _bezier_derivative(curve, order)
    return _spline_derivative(curve, order)


def _bezier_derivative(curve: BezierCurve, order: int) -> BezierCurve:
    """The derivative curve of a Bezier curve (see :meth:`DifferentialMixin.derivative`)."""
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




# --------------------------------------------------------------------------- join
def _as_clamped_spline(curve: Any, index: int) -> BSplineCurve:
    if isinstance(curve, BezierCurve):
        return BSplineCurve.from_bezier(curve if curve.degree else curve.elevate(1))
    if isinstance(curve, BSplineCurve):
        return curve if curve.is_clamped else curve.trim(*curve.domain)
    raise InvalidCurveError(
        f"join needs polarcad.BezierCurve or polarcad.BSplineCurve values, got {type(curve).__name__} (curve {index + 1})"
    )


def _join_check(left: BSplineCurve, right: BSplineCurve, k: int, tolerance: Any, exact: bool) -> None:
    """Raise unless the end of ``left`` is the start of ``right`` (bitwise, or within ``tolerance`` eps S)."""
    end, start = left.points[-1], right.points[0]
    if bool((end == start).all()):
        return
    difference = np.asarray(end - start, dtype=np.float64)
    distance = float(np.sqrt(np.dot(difference, difference)))
    allowed = None
    if tolerance is not None and not exact:
        scale = float(max(np.abs(left.points).max(), np.abs(right.points).max()))
        allowed = tolerance * EPS * scale
        if distance <= allowed:
            return
    expected = "the same point bit for bit" if allowed is None else f"a distance <= {allowed!r} ({tolerance} eps S, S = max |P_i|)"
    raise InvalidCurveError(
        f"curves {k + 1} and {k + 2} do not join: curve {k + 1} ends at [{', '.join(_checks.format_number(x) for x in end)}], "
        f"curve {k + 2} starts at [{', '.join(_checks.format_number(x) for x in start)}], distance {distance!r}; expected {expected}"
    )


def join(
    curves: Sequence[BezierCurve | BSplineCurve], tolerance: float | None = None, breaks: ParametersLike | None = None
) -> BSplineCurve:
    """Consecutive curves as one clamped B-spline, C0 at the joins (knot multiplicity d there).

    Parameters
    ----------
    curves : sequence of BezierCurve or BSplineCurve
        Mixed kinds, degrees, polynomial and rational, all float64 or all exact,
        one dimension. The lower degrees are raised (``elevate``) to the
        highest; if any curve is rational, the polynomial ones get unit weights
        and each curve's weights are scaled by a constant (which does not change
        a rational curve) so the weights agree at every join. A degree 0 Bezier
        curve is first written with degree 1; an unclamped B-spline is trimmed
        to its domain.
    tolerance : float, optional
        None (default): the end of each curve must be the start of the next
        bit for bit. A number t (float64 curves): the two points may differ by
        at most t eps S, S = the largest |coordinate| of the two curves'
        control points; the next curve's first control point is then replaced
        by the previous curve's last (so that curve moves by at most that
        distance).
    breaks : array_like, shape (len(curves) + 1,), optional
        Strictly increasing parameters: curve k is reparametrized affinely to
        [breaks[k], breaks[k + 1]] (:meth:`~polarcad.BSplineCurve.reparametrize`).
        Default: each B-spline keeps its parameter span, each Bezier curve gets
        a span of length 1, shifted so that each continues where the previous
        ended; the first starts at its own start (0 for a Bezier curve).

    Returns
    -------
    BSplineCurve
        Equal to curve k on its interval: exactly for exact curves; in float64
        the elevation keeps every control point within
        :func:`polarcad.core.kernels.elevation.elevation_bound` of the exact
        one and shifted knots round once, rational weights scaled round once
        each.

    Raises
    ------
    InvalidCurveError
        No curves, mixed arithmetic or dimensions, a value that is not a curve,
        or a join that does not meet (naming the join, the two points and the
        distance).

    Examples
    --------
    >>> import polarcad
    >>> line = polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.0]])
    >>> arc = polarcad.BezierCurve([[1.0, 0.0], [2.0, 0.0], [2.0, 1.0]], weights=[1.0, 2**-0.5, 1.0])
    >>> joined = join([line, arc])
    >>> joined.degree, joined.knots.tolist(), joined.is_rational
    (2, [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 2.0], True)
    >>> bool((joined(1.5) == arc(0.5)).all())
    True
    """
    if isinstance(curves, (str, bytes)) or not isinstance(curves, Iterable):
        raise InvalidCurveError(f"join needs a sequence of curves, got {describe(curves)}")
    items = list(curves)
    if not items:
        raise InvalidCurveError("join needs at least one curve, got none")
    splines = [_as_clamped_spline(curve, k) for k, curve in enumerate(items)]
    exact, dim = splines[0].is_exact, splines[0].dim
    if any(s.is_exact != exact or s.dim != dim for s in splines):
        raise InvalidCurveError("join needs curves of one arithmetic (all float64 or all exact) and one dimension")
    degree = max(s.degree for s in splines)
    splines = [s.elevate(degree - s.degree) for s in splines]
    if breaks is not None:
        bounds = _checks.as_parameters(breaks, exact, "breaks")
        if bounds.shape[0] != len(splines) + 1 or not bool(np.all(bounds[1:] > bounds[:-1])):
            raise InvalidParameterError(f"breaks must be {len(splines) + 1} strictly increasing parameters, got {bounds.tolist()}")
        splines = [s.reparametrize(bounds[k], bounds[k + 1]) for k, s in enumerate(splines)]
    rational = any(s.is_rational for s in splines)
    one = Fraction(1) if exact else 1.0
    points, weights, knots = [np.array(splines[0].points)], [], []
    current = splines[0].weights if splines[0].weights is not None else np.full(len(splines[0].points), one)
    weights.append(np.array(current))
    offset: Any = splines[0].domain[0]
    for k, spline in enumerate(splines):
        start, end = spline.domain
        shifted: Any = spline.knots if breaks is not None or start == offset else spline.knots - start + offset
        knots.append(shifted[:-1] if k == 0 else shifted[degree + 1 : None if k == len(splines) - 1 else -1])
        offset = shifted[-1]
        if k == 0:
            continue
        _join_check(splines[k - 1], spline, k - 1, tolerance, exact)
        own = spline.weights if spline.weights is not None else np.full(len(spline.points), one)
        scaled = own * (weights[-1][-1] / own[0])
        scaled[0] = weights[-1][-1]
        weights.append(scaled)
        points.append(np.array(spline.points[1:]))
    if len(splines) == 1:
        knots = [splines[0].knots]
    all_weights = np.concatenate([weights[0]] + [w[1:] for w in weights[1:]]) if rational else None
    return BSplineCurve(np.concatenate(points), np.concatenate(knots), all_weights)
