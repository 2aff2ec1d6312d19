"""Degree elevation of B-splines, with its up-front limits (issue 14, R15).

:meth:`polarcad.BSplineCurve.elevate` runs here. Its blossoms extrapolate span
polynomials across neighbouring spans, which is not backward stable in float64,
so a float curve is elevated in exact arithmetic and rounded once; the cost of
exact elevation grows fast with ``times``, hence :data:`MAX_ELEVATION_WORK`. A
curve in Bezier form (clamped, every interior knot of multiplicity d: one
Bezier piece per span, as :func:`polarcad.join` builds) needs no cross-span
blossom: each piece is elevated exactly by the Bezier formula and the pieces
are joined again. The knots are the same (interior multiplicity d + times, the
new degree), hence the same exact control points, in a fraction of the time.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from polarcad.core._numbers import as_count
from polarcad.core.bezier import MAX_DEGREE_ELEVATED
from polarcad.core.kernels import deboor
from polarcad.core.kernels.knots import knot_runs
from polarcad.errors import InvalidParameterError

if TYPE_CHECKING:
    from polarcad.core.bspline import BSplineCurve

__all__ = ["MAX_ELEVATION_WORK", "elevate_spline"]

MAX_ELEVATION_WORK = 20_000
"""The most work one :meth:`BSplineCurve.elevate` may take: n times**4, n control points.

A B-spline is elevated in exact arithmetic (floats too: see the method), whose
cost grows about like that, 0.7e-4 to 2e-4 s per unit (measured: 4 control
points of degree 3, times 8: 0.9 s; 40 points, times 4: 2.2 s; 6 points, times
12: 8.5 s; 2 points of degree 1, times 16: 4.2 s): the limit keeps one call to a
few seconds. Beyond it (issue 17 will make elevation faster) elevate fewer
times per call."""


def _in_bezier_form(curve: BSplineCurve) -> bool:
    """Clamped, and every interior knot of multiplicity d (so each span is one Bezier piece, C0 joins)."""
    if not curve.is_clamped:
        return False
    _, lengths = knot_runs(curve.knots)
    return all(int(length) == curve.degree for length in lengths[1:-1])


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
    if count == 0:
        return curve if curve.is_clamped else curve.trim(*curve.domain)
    if _in_bezier_form(curve):
        exact = curve.to_exact()
        pieces = [piece.elevate(count) for piece in exact.bezier_pieces()]
        breaks = [exact.knots[k] for k in exact.spans] + [exact.knots[-1]]
        joined = BSplineCurve.from_bezier_pieces(pieces, breaks)
        return joined if curve.is_exact else joined.to_float()
    work = curve.points.shape[0] * count**4
    if work > MAX_ELEVATION_WORK:
        raise InvalidParameterError(
            f"elevate({count}) of a degree {curve.degree} B-spline with {curve.points.shape[0]} control points is {work} "
            f"units of work (n times**4), more than MAX_ELEVATION_WORK {MAX_ELEVATION_WORK} "
            "(about 3 s: the elevation runs in exact arithmetic); elevate fewer times per call"
        )
    if not curve.is_exact:  # blossoms that span several knot intervals extrapolate: compute exactly, round once
        return elevate_spline(curve.to_exact(), count).to_float()
    result = curve if curve.is_clamped else curve.trim(*curve.domain)
    for _ in range(count):
        values, knots = deboor.elevate_once(result._values(), result._knots, result.degree, result._span_table())
        if result._weights is None:
            values[0], values[-1] = result._points[0], result._points[-1]
        result = result._from_values(values, knots, "the elevated curve")
    return result
