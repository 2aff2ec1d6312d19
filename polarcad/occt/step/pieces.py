"""The exact curves the STEP reader's child makes of an edge: on its range, and the piece ``polarcad trim`` asks for.

:func:`curve_on_range` is what :func:`polarcad.import_step` lists for an edge
(a B-spline over its whole domain as is, bit for bit; a range a few ulps past
a B-spline's domain clamped); :func:`trimmed_piece` is the piece of
``polarcad trim`` and ``polarcad plot --from/--to``: positions in one of the
conventions of :mod:`polarcad.occt.positions`, measured along the edge as the
file lists it, made native parameters by
:func:`~polarcad.occt.positions.native_parameters` and cut by
:func:`~polarcad.occt.edges.trim_edge` (``keep_kind=False``: the exact
polynomial or rational piece a STEP B-spline holds).

>>> import polarcad
>>> edge = polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [2.0], [4.0]]))
>>> trimmed_piece(edge, 1.0, 3.0, by="length").points[:, 0].tolist()
[1.0, 2.0, 3.0]
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import InvalidParameterError
from polarcad.occt import convert, edges
from polarcad.occt.helpers import knot_vector, poles, weights
from polarcad.occt.positions import BY, native_parameters
from polarcad.occt.step.records import ClampRecord, Position

from OCP.Geom import Geom_BSplineCurve

__all__ = ["as_is", "native_range", "curve_on_range", "trimmed_curve", "trimmed_piece"]

Curve = BezierCurve | BSplineCurve


def as_is(geom: Geom_BSplineCurve) -> BSplineCurve:
    """The polarcad B-spline with OCCT's poles, weights and knots, bit for bit.

    >>> import polarcad
    >>> spline = polarcad.BSplineCurve([[0.0], [1.0], [3.0]], [0.0, 0.0, 0.5, 1.0, 1.0])
    >>> as_is(polarcad.to_occt(spline)).knots.tolist()
    [0.0, 0.0, 0.5, 1.0, 1.0]
    """
    given = weights(geom)  # float64 arrays: the constructor's fast path for floats (the same numbers bit for bit)
    return BSplineCurve(
        np.array(poles(geom), dtype=np.float64),
        np.array(knot_vector(geom), dtype=np.float64),
        None if given is None else np.array(given, dtype=np.float64),
    )


def native_range(edge: Any) -> tuple[Any, float, float]:
    """The edge's untrimmed OCCT curve and the edge's range (an edge always has one).

    >>> import polarcad
    >>> native_range(polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [1.0]])))[1:]
    (0.0, 1.0)
    """
    geom, first, last = convert.native_curve(edge)
    if first is None or last is None:  # pragma: no cover - native_curve gives an edge's range
        first, last = geom.FirstParameter(), geom.LastParameter()
    return geom, first, last


def _whole(geom: Any, first: float, last: float) -> bool:
    return (
        isinstance(geom, Geom_BSplineCurve)
        and not geom.IsPeriodic()
        and (first, last) == (geom.FirstParameter(), geom.LastParameter())
    )


def curve_on_range(edge: Any) -> tuple[Curve, list[ClampRecord]]:
    """Polarcad's exact curve of the edge on its range, and the ends clamped onto its B-spline's domain.

    A range at most 4 ulps past a non-periodic B-spline's domain (OCCT's reader makes them: the rule and why
    are in :func:`polarcad.occt.convert.clamp_to_domain`) is clamped first; a B-spline edge then over its
    whole domain is the B-spline itself. Farther out: InvalidParameterError.

    >>> import polarcad
    >>> curve, clamps = curve_on_range(polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [1.0]])))
    >>> curve.points[:, 0].tolist(), clamps
    ([0.0, 1.0], [])
    """
    geom, first, last = native_range(edge)
    first, last, clamps = convert.clamp_to_domain(geom, first, last, "the edge's range")
    records: list[ClampRecord] = [{"end": clamp.end, "value": clamp.value, "ulps": clamp.ulps} for clamp in clamps]
    if _whole(geom, first, last):  # as is: a rational B-spline's trim over its own domain recomputes w * P / w
        return as_is(geom), records
    return convert.from_occt(edge), records


def _check_on_range(edge: Any, a: float, b: float) -> tuple[float, float]:
    """[a, b] on the edge's native range: ends at most 4 ulps outside clamped, farther ones refused.

    The rule of :func:`polarcad.occt.convert.clamp_to_domain` (4 ulps of the range's magnitude), applied to the
    edge's own range (a Bezier curve's polar form would extend silently).
    """
    _, first, last = native_range(edge)
    low, high = min(first, last), max(first, last)
    scale = max(abs(low), abs(high))
    placed = []
    for name, value in (("start", a), ("end", b)):
        nearest = min(max(value, low), high)
        ulps = abs(value - nearest) / math.ulp(scale)
        if ulps > convert.DOMAIN_ULPS:
            raise InvalidParameterError(
                f"the piece's {name} parameter {value!r} lies outside the edge's range [{low!r}, {high!r}] "
                f"(by='parameter'); pass extrapolate=True to extend its curve (`polarcad trim --extrapolate`)"
            )
        placed.append(nearest)
    return placed[0], placed[1]


def trimmed_curve(edge: Any, a: float, b: float, extrapolate: bool = False) -> Curve:
    """The exact piece of the edge's curve over native [a, b] (a polynomial or rational curve, never a conic).

    [a, b] lies on the edge's range (up to the 4-ulp rule) unless ``extrapolate``. A B-spline of one span on
    [0, 1] (how STEP stores a Bezier curve) is cut as the Bezier curve it is: by its polar form,
    F[a^(d-i), b^i], as :func:`polarcad.occt.edges.segment_edge` does (a Bezier piece on [0, 1]). Everything
    else is :func:`polarcad.occt.edges.trim_edge` with ``keep_kind=False``.

    >>> import polarcad
    >>> edge = polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [4.0]]))
    >>> trimmed_curve(edge, 0.75, 0.25).points[:, 0].tolist()
    [3.0, 1.0]
    """
    geom, _, _ = convert.native_curve(edge)
    if isinstance(geom, Geom_BSplineCurve) and not geom.IsPeriodic():
        spline = as_is(geom)
        if spline.domain == (0.0, 1.0) and len(spline.spans) == 1:
            if not extrapolate:
                a, b = _check_on_range(edge, a, b)
            bezier = BezierCurve(spline.points, spline.weights)
            return curve_on_range(edges.segment_edge(bezier, a, b))[0]
    return curve_on_range(edges.trim_edge(edge, a, b, extrapolate=extrapolate, keep_kind=False))[0]


def _trimmed_position(value: Position) -> float | tuple[float, ...]:
    """A request's position as :func:`polarcad.occt.positions.native_parameters` takes it (a point as a tuple)."""
    return tuple(value) if isinstance(value, list) else value


def trimmed_piece(edge: Any, start: Position, end: Position, by: str = "parameter", extrapolate: bool = False) -> Curve:
    """The exact piece of ``edge`` from ``start`` to ``end`` in the convention ``by``: what ``polarcad trim`` writes.

    The positions run along the edge as the file lists it (``oriented=False``: the curve's direction, as
    ``polarcad edges`` and :func:`polarcad.import_step` show it); a point (a list of 2 or 3 floats) is a
    point whatever ``by``. They become native parameters with
    :func:`polarcad.occt.positions.native_parameters` (out of range: an error naming the range in the
    convention's units, unless ``extrapolate``), then the piece is :func:`trimmed_curve`'s.

    >>> import polarcad
    >>> edge = polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [4.0]]))
    >>> trimmed_piece(edge, 0.25, 0.5).points[:, 0].tolist()
    [1.0, 2.0]
    """
    if by not in BY:
        raise InvalidParameterError(f"expected a position convention among {', '.join(BY)}, got by={by!r}")
    a, b = native_parameters(
        edge, _trimmed_position(start), _trimmed_position(end), by=by, extrapolate=extrapolate, oriented=False
    )
    return trimmed_curve(edge, a, b, extrapolate)
