"""Degree elevation of B-splines, with its up-front limits (issue 14, R15; float64 kernel: issue 17).

:meth:`polarcad.BSplineCurve.elevate` runs here. An unclamped curve is clamped
first (trim of its domain); the new knot vector is the old one with every
distinct knot's multiplicity grown by ``times``, in float64 and in Fractions.

* A float64 curve (polynomial or rational) is elevated in float64 by
  :mod:`polarcad.core.kernels.elevation`: every blossom through convex de Boor
  stages only (:func:`~polarcad.core.kernels.elevation.elevate_float`),
  ``times`` steps of O(n d^2) work (a step of degree d <= 3 with simple
  interior knots, the common cubic, reads its index plan off a per-degree
  template: the same operations and bits, measured 1.4-1.6x faster than
  OCCT's Copy + IncreaseDegree on 1000 spans, benchmarks/bench_elevate.py); a curve in Bezier form (clamped, every
  interior knot of multiplicity d: one Bezier piece per span, as
  :func:`polarcad.join` builds; a single span too) by the Bezier formula on all
  pieces at once (:func:`~polarcad.core.kernels.elevation.elevate_bezier_form`:
  O(n) per step, faster and more accurate). Bound for both, every coordinate
  against the exact elevation of the same float curve: the control points of
  a polynomial curve within
  :func:`~polarcad.core.kernels.elevation.elevation_bound` ``(d, times, S)`` =
  sum_(k=d)^(d+times-1) (3k + 2) eps S, S the largest absolute coordinate of
  its control points. A rational curve is elevated in homogeneous points
  (w P, w), S their largest absolute coordinate (weights included): its
  weights within B = that bound + eps / 2 S (the eps / 2 S: the rounding of
  w P in the input), its points within
  :func:`~polarcad.core.kernels.elevation.rational_point_bound` ``(B, ...)``,
  and the homogeneous points of the result (w P from its stored points and
  weights) within that bound + 1.01 eps S. The end points are copied bit for
  bit, and the knots are the exact path's.
* An exact (Fraction) curve is elevated exactly: in Bezier form piece by
  piece by the Bezier formula (the same knots, hence the same control points,
  much faster than the cross-span blossoms), any other through the blossoms of
  :func:`polarcad.core.kernels.deboor.elevate_once`, within
  :data:`MAX_ELEVATION_WORK`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from polarcad.core._numbers import as_count
from polarcad.core.bezier import MAX_DEGREE_ELEVATED
from polarcad.core.kernels import deboor
from polarcad.core.kernels.elevation import elevate_bezier_form, elevate_float
from polarcad.errors import InvalidParameterError

if TYPE_CHECKING:
    from polarcad.core.bspline import BSplineCurve

__all__ = ["MAX_ELEVATION_WORK", "elevate_spline"]

MAX_ELEVATION_WORK = 20_000
"""The most work one :meth:`BSplineCurve.elevate` of an EXACT (Fraction) B-spline may take: n times**4, n control points.

Exact elevation's cost grows about like that, 0.7e-4 to 2e-4 s per unit
(measured: 4 control points of degree 3, times 8: 0.9 s; 40 points, times 4:
2.2 s; 6 points, times 12: 8.5 s; 2 points of degree 1, times 16: 4.2 s): the
limit keeps one call to a few seconds. Beyond it elevate fewer times per
call, or elevate the float64 curve (no such limit: O(n d^2) per step). Float64
curves and exact curves in Bezier form (elevated piece by piece) are not
counted against it; :data:`~polarcad.core.bezier.MAX_DEGREE_ELEVATED` bounds them all."""


def _in_bezier_form(curve: BSplineCurve) -> bool:
    """Clamped, and every interior knot of multiplicity d (so each span is one Bezier piece, C0 joins).

    The interior knots of a valid clamped vector form runs of d equal values
    exactly when they split into consecutive groups of d equal values (two
    neighbouring equal groups, or a first group equal to the end knot, would
    exceed the allowed multiplicity): one comparison, no run search.
    """
    if not curve.is_clamped:
        return False
    d, knots = curve.degree, curve._knots
    inner = knots[d + 1 : knots.shape[0] - d - 1]
    if inner.shape[0] % d:
        return False
    groups = inner.reshape(-1, d)
    return bool((groups == groups[:, :1]).all())


def elevate_spline(curve: BSplineCurve, times: object) -> BSplineCurve:
    """``curve`` with degree d + times (see :meth:`polarcad.BSplineCurve.elevate`), limits checked first.

    >>> import polarcad
    >>> line = polarcad.BSplineCurve([[0.0], [3.0]], [0, 0, 1, 1])
    >>> elevate_spline(line, 2).points[:, 0].tolist()
    [0.0, 1.0, 2.0, 3.0]
    """
    from polarcad.core.bspline import BSplineCurve

    limit = f"MAX_DEGREE_ELEVATED {MAX_DEGREE_ELEVATED} - degree {curve.degree}"
    count = as_count(times, "times", 0, MAX_DEGREE_ELEVATED - curve.degree, limit)
    result = curve if curve.is_clamped else curve.trim(*curve.domain)
    if count == 0:
        return result
    bezier_form = _in_bezier_form(result)
    if not curve.is_exact:  # convex combinations in float64, within the module docstring's bound
        elevate = elevate_bezier_form if bezier_form else elevate_float
        values, knots = elevate(result._values(), result._knots, result.degree, count)
        return result._from_values(values, knots, "the elevated curve")
    if bezier_form:
        pieces = [piece.elevate(count) for piece in result.bezier_pieces()]
        breaks = [result.knots[k] for k in result.spans] + [result.knots[-1]]
        return BSplineCurve.from_bezier_pieces(pieces, breaks)
    work = curve.points.shape[0] * count**4
    if work > MAX_ELEVATION_WORK:
        raise InvalidParameterError(
            f"elevate({count}) of an exact degree {curve.degree} B-spline with {curve.points.shape[0]} control points is "
            f"{work} units of work (n times**4), more than MAX_ELEVATION_WORK {MAX_ELEVATION_WORK} (about 3 s: exact "
            "arithmetic); elevate fewer times per call, or elevate the float64 curve (curve.to_float())"
        )
    for _ in range(count):
        values, knots = deboor.elevate_once(result._values(), result._knots, result.degree, result._span_table())
        if result._weights is None:
            values[0], values[-1] = result._points[0], result._points[-1]
        result = result._from_values(values, knots, "the elevated curve")
    return result
