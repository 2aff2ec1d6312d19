"""The range rule of :func:`polarcad.occt.edges.trim_edge` and its native-kind pieces (lines and conics kept as they are).

Range: native parameters [a, b] must lie on the edge's range (an edge's or
``Geom_TrimmedCurve``'s [first, last]; a bare curve's own domain: [0, 1] for a
Bezier curve, a B-spline's domain; bare lines, parabolas and hyperbolas are
unbounded), an end at most 4 ulps of the range's magnitude past it put on the
end (the round-off rule of :func:`polarcad.occt.convert.clamp_to_domain`),
farther ones refused unless ``extrapolate``. A closed periodic range (a circle
or ellipse, bare or over one whole period, a periodic B-spline likewise) wraps:
any a, b at most one period apart (a span within 4 ulps of one period is one
period exactly: the whole closed curve), across the seam too; on a periodic curve's
shorter range, a and b a whole number of periods away from it (the same
places, as OCCT moves edge ranges itself) are accepted as they are.

Native kinds: a piece of a line, circle, ellipse, parabola or hyperbola is an
edge on a copy of its located native curve over the new range -- exact already,
a circle still a circle (``GeomAbs_Circle``, same radius and centre). The edge is
FORWARD and runs from a to b: for a > b its curve is the ``Reversed()`` copy,
over the reversed parameters. OCCT moves a periodic curve's range by whole
periods into [0, period) (``BRepLib_MakeEdge``); the points are the same.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from polarcad.errors import DegenerateCurveError, InvalidParameterError, OcctError
from polarcad.occt import convert
from polarcad.occt.helpers import CONFUSION, INFINITE, check_point_magnitude, type_name, xyz
from polarcad.occt.pieces import check_hyperbola_range
from polarcad.occt.places import into_range, past

from OCP.BRep import BRep_Builder
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
from OCP.Geom import Geom_BezierCurve, Geom_Circle, Geom_Ellipse, Geom_Hyperbola, Geom_Line, Geom_Parabola
from OCP.gp import gp_Pnt
from OCP.TopoDS import TopoDS_Edge, TopoDS_Shape, TopoDS_Vertex

__all__ = ["NATIVE_KINDS", "trim_range", "native_edge"]

NATIVE_KINDS = (Geom_Line, Geom_Circle, Geom_Ellipse, Geom_Parabola, Geom_Hyperbola)
"""The curves whose pieces ``keep_kind=True`` keeps as they are."""


def _range_of(geom: Any, first: float | None, last: float | None) -> tuple[float, float] | None:
    if first is not None and last is not None:
        return first, last
    if isinstance(geom, (Geom_Line, Geom_Parabola, Geom_Hyperbola)):
        return None
    if isinstance(geom, Geom_BezierCurve):
        return 0.0, 1.0
    return geom.FirstParameter(), geom.LastParameter()


def _on(value: float, low: float, high: float) -> float | None:
    """``value`` on [low, high] (within 4 ulps of an end: the end), or None."""
    slack = convert.DOMAIN_ULPS * math.ulp(max(abs(low), abs(high)))
    return float(np.clip(value, low, high)) if low - slack <= value <= high + slack else None


def _whole_turn(a: float, b: float, period: float) -> tuple[float, float]:
    """(a, b) one period apart up to round-off, moved by an ulp or two so that b - a is exactly +-period.

    A whole turn is a closed piece (its ends the same point) only when the difference is exactly the period:
    b = fl(a + p), then a = fl(b - p), until b - a == p (where the ends are too large for that, within an ulp of them).

    >>> _whole_turn(6.283185307179585, 12.566370614359172, 6.283185307179586)
    (6.283185307179586, 12.566370614359172)
    """
    turn = math.copysign(period, b - a)
    for _ in range(4):
        b = a + turn
        if b - a == turn:
            break
        a = b - turn
    return a, b


def trim_range(obj: Any, a: float, b: float, extrapolate: bool) -> tuple[Any, float, float]:
    """The untrimmed located curve of ``obj`` and [a, b] checked against its range (see the module docstring).

    >>> import polarcad
    >>> geom = polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0]]))
    >>> trim_range(geom, 0.25, 1.0000000000000002, extrapolate=False)[1:]
    (0.25, 1.0)
    """
    geom, first, last = convert.native_curve(obj)
    bounds = _range_of(geom, first, last)
    what = "the edge" if isinstance(obj, TopoDS_Shape) else f"the {type_name(obj)}"
    if bounds is None:
        return geom, a, b
    low, high = bounds
    if geom.IsPeriodic():
        period = geom.Period()
        if abs(abs(b - a) - period) <= convert.DOMAIN_ULPS * math.ulp(max(abs(a), abs(b), period)):
            a, b = _whole_turn(a, b, period)
        if abs(b - a) > period + convert.DOMAIN_ULPS * math.ulp(max(abs(a), abs(b), period)):
            raise InvalidParameterError(
                f"a piece of {what}'s periodic {type_name(geom)} spans at most one period ({period!r}), got [{a!r}, {b!r}]"
            )
        if abs((high - low) - period) <= convert.DOMAIN_ULPS * math.ulp(max(abs(low), abs(high), period)):
            return geom, a, b  # closed: any a, b, across the seam too
        moved = into_range(a, b, low, high, period)  # the same places a whole number of periods away
        if moved != (a, b):
            return geom, a, b  # as given: the native curve takes them, and its values at them are the ends
    if extrapolate:
        return geom, a, b
    ends = []
    for name, value in (("a", a), ("b", b)):
        placed = _on(value, low, high)
        if placed is None:
            raise InvalidParameterError(
                f"trim_edge: {name} = {value!r} lies outside {what}'s range [{low!r}, {high!r}] (native parameters "
                f"of its {type_name(geom)}, {past(value, low, high)}); pass extrapolate=True "
                "(`--extrapolate` on the command line) to extend its curve"
            )
        ends.append(placed)
    return geom, ends[0], ends[1]


def _vertex(point: gp_Pnt, gap: float) -> TopoDS_Vertex:
    vertex = TopoDS_Vertex()
    BRep_Builder().MakeVertex(vertex, point, max(CONFUSION, 2.0 * gap))
    return vertex


def native_edge(geom: Any, a: float, b: float) -> TopoDS_Edge:
    """A FORWARD edge on a copy of the native curve ``geom`` from native a to native b (a > b: on its reverse).

    Its vertices are exactly ``geom.Value(a)`` and ``geom.Value(b)`` (one vertex for a whole period), also
    when it runs on the reversed copy (whose own values there may differ by an ulp).

    >>> from OCP.BRep import BRep_Tool
    >>> from OCP.Geom import Geom_Circle
    >>> from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt
    >>> edge = native_edge(Geom_Circle(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2.0), 1.0, 0.5)
    >>> BRep_Tool.Curve_s(edge, 0.0, 0.0).DynamicType().Name(), BRep_Tool.Range_s(edge)
    ('Geom_Circle', (5.283185307179586, 5.783185307179586))
    """
    if isinstance(geom, Geom_Hyperbola):
        check_hyperbola_range(a, b)
    if not max(abs(a), abs(b)) < INFINITE:
        raise InvalidParameterError(
            f"the piece [{a!r}, {b!r}] of the {type_name(geom)}: OCCT takes native parameters at or beyond "
            f"Precision::IsInfinite ({INFINITE:.6g}) for infinite; expected parameters of smaller magnitude"
        )
    copy = geom.Copy()
    start, end = copy.Value(a), copy.Value(b)
    for name, value, point in (("start", a, start), ("end", b, end)):
        check_point_magnitude(xyz(point), f"the piece's {name} (native parameter {value!r} of the {type_name(geom)})")
    whole = geom.IsPeriodic() and abs(b - a) == geom.Period()
    if not whole and start.Distance(end) <= CONFUSION:
        raise DegenerateCurveError(
            f"the piece [{a!r}, {b!r}] of the {type_name(geom)} has ends {start.Distance(end):.3g} apart: expected "
            f"ends farther apart than OCCT's Precision::Confusion ({CONFUSION}), or a whole period"
        )
    curve, first, last = (copy, a, b) if a < b else (copy.Reversed(), copy.ReversedParameter(a), copy.ReversedParameter(b))
    start_vertex = _vertex(start, curve.Value(first).Distance(start))
    end_vertex = start_vertex if whole else _vertex(end, curve.Value(last).Distance(end))
    maker = BRepBuilderAPI_MakeEdge(curve, start_vertex, end_vertex, first, last)
    if not maker.IsDone():
        raise OcctError(f"OCCT could not make the edge: BRepBuilderAPI_MakeEdge says {maker.Error().name}")
    return maker.Edge()
