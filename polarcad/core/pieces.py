"""A curve as Bezier spans over native parameters: the one shape the queries work on.

A :class:`~polarcad.BezierCurve` is one span, itself on [0, 1]; a
:class:`~polarcad.BSplineCurve` is its :meth:`~polarcad.BSplineCurve.bezier_pieces`
over the knot intervals of its non-empty spans (each piece lives on [0, 1]: the
native parameter t of span [t_k, t_(k+1)] is t_k + (t_(k+1) - t_k) u).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple

from polarcad.core.types import Real

if TYPE_CHECKING:
    from polarcad.core.base import CurveBase
    from polarcad.core.bezier import BezierCurve

__all__ = ["Span", "bezier_spans"]


class Span(NamedTuple):
    """One Bezier piece (on [0, 1]) and the native parameter interval [start, end] it covers."""

    piece: BezierCurve
    start: Real
    end: Real


def bezier_spans(curve: CurveBase) -> tuple[Span, ...]:
    """The curve's Bezier pieces with their native parameter intervals, in order.

    Examples
    --------
    >>> import polarcad
    >>> spline = polarcad.BSplineCurve([[0.0], [1.0], [3.0], [4.0]], [0, 0, 0, 0.5, 1, 1, 1])
    >>> [(span.piece.points[:, 0].tolist(), span.start, span.end) for span in bezier_spans(spline)]
    [([0.0, 1.0, 2.0], 0.0, 0.5), ([2.0, 3.0, 4.0], 0.5, 1.0)]
    >>> bezier_spans(polarcad.BezierCurve([[0.0], [1.0]]))[0][1:]
    (0.0, 1.0)
    """
    from polarcad.core.bezier import BezierCurve
    from polarcad.core.bspline import BSplineCurve

    if isinstance(curve, BezierCurve):
        zero, one = curve._parameter(0), curve._parameter(1)
        return (Span(curve, zero, one),)
    assert isinstance(curve, BSplineCurve)
    knots = curve.knots
    exact = curve.is_exact
    bounds = [(knots[k], knots[k + 1]) if exact else (float(knots[k]), float(knots[k + 1])) for k in curve.spans]
    return tuple(Span(piece, start, end) for piece, (start, end) in zip(curve.bezier_pieces(), bounds, strict=True))
