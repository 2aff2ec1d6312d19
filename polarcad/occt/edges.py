"""Exact edges: untrimmed curves with explicit vertices at the end control points.

Why explicit vertices (measured with OCCT 7.9 and 8.0): ``BRepBuilderAPI_MakeEdge(curve)``
places its vertices at OCCT's evaluation of the curve ends, which can lie many
ulps from the control points (6e-9 away for a pole at 8e7), so consecutive
pieces would not join exactly; ``MakeEdge(curve, V1, V2)`` projects the vertices
and fails on wiggly high-degree curves. polarcad builds each vertex at exactly
Q_0 and Q_d and uses the overload with explicit parameters, which compares the
vertex against ``GeomAdaptor_Curve`` (a power-basis cache that can be off by
many ulps at high degree): the vertex tolerance is the measured gap times two,
at least ``Precision::Confusion()`` (1e-7), and its point stays exact.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Iterable, Sequence
from typing import Any, overload

import numpy as np

from polarcad.core._checks import as_parameter
from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.core.reduce import Reduced
from polarcad.errors import DegenerateCurveError, InvalidParameterError, NumericalOverflowError, OcctError, UnsupportedCurveError
from polarcad.occt import convert, trim
from polarcad.occt.helpers import CONFUSION, check_flag

from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
from OCP.BRepLib import BRepLib
from OCP.Geom import Geom_BezierCurve
from OCP.GeomAdaptor import GeomAdaptor_Curve
from OCP.gp import gp_Pnt
from OCP.TopoDS import TopoDS_Edge, TopoDS_Vertex

__all__ = [
    "lean_curve",
    "to_topods_edge",
    "to_topods_edges",
    "segment_edge",
    "trim_edge",
    "bezier_pieces",
    "bezier_edges",
    "bezier_curves",
    "bezier_topods_edges",
]

_BUILDER = BRep_Builder()
_make_vertex, _make_edge_of, _add, _set_range = _BUILDER.MakeVertex, _BUILDER.MakeEdge, _BUILDER.Add, _BUILDER.Range
_precision = BRepLib.Precision_s


def _vertex(point: gp_Pnt, gap: float) -> TopoDS_Vertex:
    vertex = TopoDS_Vertex()
    _BUILDER.MakeVertex(vertex, point, max(CONFUSION, 2.0 * gap))
    return vertex


def _distance(p: list[float], q: list[float]) -> float:
    """``gp_Pnt::Distance`` of two points in Python, the same operations in the same order: bit for bit."""
    dx, dy, dz = p[0] - q[0], p[1] - q[1], p[2] - q[2]
    return math.sqrt(dx * dx + dy * dy + dz * dz)


def _make_edge(geom: Any, start: list[float], end: list[float], first: float, last: float,
               start_vertex: TopoDS_Vertex | None = None) -> tuple[TopoDS_Edge, TopoDS_Vertex]:
    """The edge of ``geom`` on [first, last] with vertices exactly at ``start`` and ``end``."""
    adaptor = GeomAdaptor_Curve(geom)
    p_start = gp_Pnt(start[0], start[1], start[2])
    start_gap = adaptor.Value(first).Distance(p_start)
    if start == end:
        end_gap = adaptor.Value(last).Distance(p_start)
    else:
        p_end = gp_Pnt(end[0], end[1], end[2])
        end_gap = adaptor.Value(last).Distance(p_end)
    if not (math.isfinite(start_gap) and math.isfinite(end_gap)):  # the safety net behind exportable's limits
        raise NumericalOverflowError(
            f"OCCT evaluates the curve's ends (BRepAdaptor_Curve::Value at {first!r} and {last!r}) {start_gap} and {end_gap} "
            f"away from its end points {tuple(start)} and {tuple(end)}: expected finite distances; the edge would hold "
            "NaN or inf"
        )
    if start == end:
        start_vertex = end_vertex = _vertex(p_start, max(start_gap, end_gap))
    else:
        if _distance(start, end) <= CONFUSION:
            raise DegenerateCurveError(
                f"the curve's ends {tuple(start)} and {tuple(end)} differ but lie closer than OCCT's "
                f"Precision::Confusion ({CONFUSION}): OCCT would take it for a closed curve; "
                "expected ends either equal (a closed curve) or farther apart (a longer piece)"
            )
        if start_vertex is None:
            start_vertex = _vertex(p_start, start_gap)
        end_vertex = _vertex(p_end, end_gap)
    maker = BRepBuilderAPI_MakeEdge(geom, start_vertex, end_vertex, first, last)
    if not maker.IsDone():
        raise OcctError(f"OCCT could not make the edge: BRepBuilderAPI_MakeEdge says {maker.Error().name}")
    edge = maker.Edge()
    if BRep_Tool.Degenerated_s(edge):  # a closed curve OCCT finds shorter than its precision: no 3D curve kept
        raise DegenerateCurveError(
            f"the closed curve from {tuple(start)} stays within OCCT's Precision::Confusion ({CONFUSION}) of its "
            "end point: OCCT makes a degenerated edge without a 3D curve (invalid in OCCT 7.9); expected a closed "
            "curve of non-zero size"
        )
    return edge, end_vertex


def _check_edge_curve(curve: Any) -> tuple[BezierCurve | BSplineCurve, list[float], list[float]]:
    """The exportable float curve and its end points in 3D (exactly its ends), or a clear error."""
    curve = convert.exportable(curve)
    pad = [0.0] * (3 - curve.dim)
    if isinstance(curve, BSplineCurve) and not curve.is_clamped:
        start_point, end_point = curve.evaluate(np.array(curve.domain, dtype=float))
    else:
        start_point, end_point = curve.points[0], curve.points[-1]
    start, end = start_point.tolist() + pad, end_point.tolist() + pad
    if start == end and bool((curve.points == curve.points[0]).all()):
        raise DegenerateCurveError(
            "the curve is a single point (all its control points are equal): an edge needs a curve of non-zero length"
        )
    return curve, start, end


Joint = tuple[list[float], TopoDS_Vertex, float]
"""A curve's end point, the vertex there and its tolerance: the next edge shares it when it starts there bitwise."""


def _plain_edge(curve: Any, previous: Joint | None = None) -> tuple[TopoDS_Edge, Joint] | None:
    """:func:`_make_edge`'s edge for a plain curve with distinct ends, in one flat function, and its end; None otherwise.

    The common case of exporting many pieces (issue 17): a float64 polynomial Bezier curve
    (:func:`convert._plain_bezier_poles`) whose ends differ. ``previous``: the end of the edge
    before (:func:`to_topods_edges`), whose vertex this edge starts on when its start equals that
    end bitwise. Everything else -- closed curves, single points, ends closer than
    ``Precision::Confusion``, a gap OCCT cannot evaluate, a case ``BRepLib_MakeEdge`` would refuse
    -- returns None, and the general path builds the edge or raises its error.

    The edge is ``BRepBuilderAPI_MakeEdge(geom, V1, V2, 0, 1)``'s, built as ``BRepLib_MakeEdge::Init``
    builds it once its checks pass (``BRep_Builder``: ``MakeEdge`` with tolerance
    ``BRepLib::Precision()``, the vertices added FORWARD and REVERSED, ``Range`` 0, 1; not degenerated,
    not closed), its checks done here on the same values: the adaptor's ends farther apart than the
    precision (else OCCT takes the curve for closed), each vertex within max(precision, its tolerance)
    of the adaptor's end point (only a shared start vertex can fail it). The same poles, range, vertex
    points, tolerances and flags as the general path: compared field by field in tests/occt/test_edges.py
    (both stacks). One scratch point serves the poles and both vertices (``MakeVertex`` copies it).
    """
    plain = convert._plain_bezier_poles(curve)
    if plain is None:
        return None
    poles, start, end, point = plain
    if start == end or _distance(start, end) <= CONFUSION:
        return None
    geom = Geom_BezierCurve(poles)
    adaptor = GeomAdaptor_Curve(geom)
    a_start, a_end = adaptor.Value(0.0), adaptor.Value(1.0)
    precision = _precision()
    end_gap = a_end.Distance(point)  # point: the last pole, the curve's end
    if not end_gap < math.inf or a_start.Distance(a_end) <= precision:
        return None  # NaN or inf, or OCCT's closed curve with two vertices: the general path says so
    end_tolerance = max(CONFUSION, 2.0 * end_gap)
    end_vertex = TopoDS_Vertex()
    _make_vertex(end_vertex, point, end_tolerance)
    point.SetCoord(start[0], start[1], start[2])
    start_gap = a_start.Distance(point)
    if not start_gap < math.inf:
        return None
    if previous is not None and previous[0] == start:
        start_vertex = previous[1]
        if start_gap > max(precision, previous[2]):
            return None  # BRepLib_DifferentsPointAndParameter: the general path says so
    else:
        start_vertex = TopoDS_Vertex()
        _make_vertex(start_vertex, point, max(CONFUSION, 2.0 * start_gap))
    edge = TopoDS_Edge()
    _make_edge_of(edge, geom, precision)
    _add(edge, start_vertex)  # made FORWARD
    _add(edge, end_vertex.Reversed())
    _set_range(edge, 0.0, 1.0)
    return edge, (end, end_vertex, end_tolerance)


def _range(curve: BezierCurve | BSplineCurve) -> tuple[float, float]:
    if isinstance(curve, BezierCurve):
        return 0.0, 1.0
    first, last = curve.domain
    return float(first), float(last)


def lean_curve(curve: Any, degree_tolerance: float) -> tuple[BezierCurve | BSplineCurve, float]:
    """The float64 curve to export for ``degree_tolerance=``, and the certified bound against ``curve``.

    Degree <= 25: the curve itself (as :func:`~polarcad.occt.convert.exportable`
    gives it), bound 0.0. Above: :meth:`~polarcad.BSplineCurve.to_max_degree`
    (25, ``degree_tolerance``, float64), a C0 B-spline of degree 25 over the
    curve's own parameters, each piece halved until its certified bound meets
    the tolerance; the bound holds at every parameter against the curve given.

    >>> import numpy as np, polarcad
    >>> lean, bound = lean_curve(polarcad.BezierCurve(np.random.default_rng(0).normal(size=(31, 2))), 1e-9)
    >>> lean.degree, bound <= 1e-9
    (25, True)
    """
    if not isinstance(curve, (BezierCurve, BSplineCurve)):
        convert.exportable(curve)
    spline, bound = curve.to_max_degree(convert.MAX_DEGREE, degree_tolerance, float64=True)
    return convert.exportable(curve if curve.degree <= convert.MAX_DEGREE else spline), bound


@overload
def to_topods_edge(curve: BezierCurve | BSplineCurve, *, degree_tolerance: None = None) -> TopoDS_Edge: ...
@overload
def to_topods_edge(curve: BezierCurve | BSplineCurve, *, degree_tolerance: float) -> Reduced[TopoDS_Edge]: ...
def to_topods_edge(curve: BezierCurve | BSplineCurve, *, degree_tolerance: float | None = None) -> TopoDS_Edge | Reduced[TopoDS_Edge]:
    """An exact ``TopoDS_Edge`` on the untrimmed OCCT curve of ``curve``.

    The edge's parameter range is the curve's own ([0, 1] for a Bezier curve,
    the domain for a B-spline) -- never a ``Geom_TrimmedCurve``; its vertices
    are exactly the curve's ends (Q_0 and Q_d, bitwise; for an unclamped
    B-spline polarcad's evaluation at the domain ends); it passes
    ``BRepCheck_Analyzer``. A closed curve (equal ends) gets one vertex.
    A float64 polynomial Bezier curve (the pieces of a batch export) is built
    without the numpy checks of the general path: the same edge in every field
    (``_plain_edge``), within 1.2x of the raw OCP calls (benchmarks/bench_edges.py).

    Limits: degree 1 to 25 (:data:`~polarcad.occt.helpers.MAX_DEGREE`); ends equal or farther apart
    than ``Precision::Confusion`` (:data:`~polarcad.occt.helpers.CONFUSION`, 1e-7). Only with
    ``degree_tolerance=`` (a distance) is a higher degree exported: as :func:`lean_curve`'s
    degree-25 B-spline, the result then a :class:`~polarcad.core.reduce.Reduced`
    ``(edge, bound, curve)`` for every degree (bound 0.0 at degree <= 25).

    Raises
    ------
    DegenerateCurveError
        Degree 0, all control points equal (a single point), or ends that
        differ by less than Precision::Confusion.
    DegreeLimitError
        Degree above 25 without ``degree_tolerance`` (the message names it).

    Examples
    --------
    >>> import polarcad
    >>> from OCP.BRep import BRep_Tool
    >>> from OCP.TopExp import TopExp
    >>> edge = polarcad.to_topods_edge(polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]))
    >>> BRep_Tool.Pnt_s(TopExp.LastVertex_s(edge)).X()
    2.0
    """
    if degree_tolerance is not None:
        lean, bound = lean_curve(curve, degree_tolerance)
        return Reduced(to_topods_edge(lean), bound, lean)
    plain = _plain_edge(curve)
    if plain is not None:
        return plain[0]
    curve, start, end = _check_edge_curve(curve)
    return _make_edge(convert.geom_of(curve), start, end, *_range(curve))[0]


def to_topods_edges(curves: Sequence[BezierCurve]) -> list[TopoDS_Edge]:
    """Exact edges of consecutive curves; where one ends bitwise where the next starts, they share the vertex.

    Each edge is :func:`to_topods_edge`'s (degree 1 to 25, ends equal or
    farther apart than ``Precision::Confusion``, 1e-7).

    Examples
    --------
    >>> import polarcad
    >>> from OCP.TopExp import TopExp
    >>> left, right = polarcad.BezierCurve([[0.0], [1.0], [2.0]]).split(0.5)
    >>> first, second = to_topods_edges([left, right])
    >>> TopExp.LastVertex_s(first).IsSame(TopExp.FirstVertex_s(second))
    True
    """
    if isinstance(curves, (str, bytes)) or not isinstance(curves, Iterable):
        raise UnsupportedCurveError(f"to_topods_edges takes a sequence of polarcad curves, got {type(curves).__name__}")
    edges = []
    previous_end: Joint | None = None
    for given in curves:
        plain = _plain_edge(given, previous_end)
        if plain is not None:
            edge, previous_end = plain
        else:
            curve, start, end = _check_edge_curve(given)
            shared = previous_end[1] if previous_end is not None and previous_end[0] == start else None
            edge, end_vertex = _make_edge(convert.geom_of(curve), start, end, *_range(curve), shared)
            previous_end = (end, end_vertex, BRep_Tool.Tolerance_s(end_vertex))
        edges.append(edge)
    return edges


def _check_interval(a: Any, b: Any) -> tuple[float, float]:
    start, end = (float(as_parameter(value, False, f"trim needs finite real parameters: {name}")) for name, value in (("a", a), ("b", b)))
    if start == end:
        raise InvalidParameterError(f"trim needs a non-empty interval (a != b), got a = b = {start}")
    return start, end


def segment_edge(curve: BezierCurve, a: float, b: float) -> TopoDS_Edge:
    """ONE exact edge: the piece of a Bezier ``curve`` over [a, b], reparametrized to [0, 1].

    ``a > b`` gives the reversed piece; a and b may lie outside [0, 1] (the
    polynomial extrapolates). For a rational curve whose piece's weights come
    out with mixed signs while its weight function stays positive on [a, b],
    the piece is split until every part's weights are positive
    (:meth:`BezierCurve.segment_pieces`) and the edge's curve is the
    ``Geom_BSplineCurve`` made of those parts (joins exact, the same point set,
    knots at the dyadic breakpoints in [0, 1]); where the weight function
    vanishes on [a, b], a clear error.

    Limits: the curve's degree at most 25 (:data:`~polarcad.occt.helpers.MAX_DEGREE`); the piece's
    ends equal or farther apart than ``Precision::Confusion`` (:data:`~polarcad.occt.helpers.CONFUSION`, 1e-7).

    Raises
    ------
    InvalidParameterError
        a or b not finite, or a == b (an empty piece).
    InvalidCurveError
        The weight function vanishes on [a, b].

    Examples
    --------
    >>> import polarcad
    >>> from OCP.BRep import BRep_Tool
    >>> edge = segment_edge(polarcad.BezierCurve([[0.0, 0.0], [2.0, 2.0], [4.0, 0.0]]), 0.25, 0.75)
    >>> BRep_Tool.Range_s(edge), BRep_Tool.Curve_s(edge, 0.0, 0.0).Pole(2).Y()
    ((0.0, 1.0), 1.25)
    """
    if not isinstance(curve, BezierCurve):
        raise UnsupportedCurveError(
            f"segment_edge cuts a polarcad.BezierCurve, got {type(curve).__name__}; a B-spline's piece is trim_edge's "
            "(or BSplineCurve.trim, then to_topods_edge)"
        )
    start, end = _check_interval(a, b)
    breaks, pieces = curve.segment_pieces(start, end)
    if len(pieces) == 1:
        return to_topods_edge(pieces[0])
    return to_topods_edge(BSplineCurve.from_bezier_pieces(pieces, breaks))


def trim_edge(obj: Any, a: float, b: float, extrapolate: bool = False, keep_kind: bool = True) -> TopoDS_Edge:
    """ONE exact edge: the piece of ``obj``'s curve over its native parameters [a, b], FORWARD, running from a to b.

    ``obj`` is an edge or curve of any kind :func:`polarcad.occt.convert.native_curve`
    takes; [a, b] are native parameters of its untrimmed curve (a > b: the
    reversed piece) and must lie on ``obj``'s range: an edge's (or trimmed
    curve's) [first, last], a bare curve's own domain (Bezier [0, 1], a
    B-spline's domain; bare lines, parabolas, hyperbolas are unbounded),
    within 4 ulps of its magnitude (round-off, put on the end), unless
    ``extrapolate``: then Bezier curves, lines and conics extend freely and a
    B-spline's end span does. A closed periodic range (a circle or ellipse, a
    periodic B-spline, over one whole period) wraps: any a, b at most one period
    apart, across the seam too (see :mod:`polarcad.occt.trim`).

    ``keep_kind=True``: lines, circles, ellipses, parabolas and hyperbolas stay
    their native kind (the located native curve over the new range: a circle
    stays a circle); Bezier curves and B-splines (and ``keep_kind=False``) give
    polarcad's exact polynomial or rational piece: the edge's curve keeps the
    native parameters where polarcad's piece does (B-splines and conics: see
    :mod:`polarcad.occt.convert`); a Bezier piece lives on [0, 1].

    Limits: degree at most 25 (:data:`~polarcad.occt.helpers.MAX_DEGREE`); the piece's ends equal or
    farther apart than ``Precision::Confusion`` (:data:`~polarcad.occt.helpers.CONFUSION`, 1e-7).

    Raises
    ------
    InvalidParameterError
        a or b not finite, a == b, a periodic curve's piece longer than a
        period, or an end outside the range without ``extrapolate`` (the
        message names the range).

    Examples
    --------
    >>> import math, polarcad
    >>> from OCP.BRep import BRep_Tool
    >>> from OCP.BRepAdaptor import BRepAdaptor_Curve
    >>> from OCP.Geom import Geom_Circle
    >>> from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt
    >>> circle = Geom_Circle(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2.0)
    >>> arc = trim_edge(circle, 0.0, math.pi / 2)
    >>> BRep_Tool.Range_s(arc) == (0.0, math.pi / 2), BRepAdaptor_Curve(arc).GetType().name
    (True, 'GeomAbs_Circle')
    >>> BRep_Tool.Curve_s(trim_edge(circle, 0.0, math.pi / 2, keep_kind=False), 0.0, 0.0).DynamicType().Name()
    'Geom_BSplineCurve'
    """
    start, end = _check_interval(a, b)
    check_flag(extrapolate, "extrapolate")
    check_flag(keep_kind, "keep_kind")
    geom, start, end = trim.trim_range(obj, start, end, extrapolate)
    if keep_kind and isinstance(geom, trim.NATIVE_KINDS):
        return trim.native_edge(geom, start, end)
    if isinstance(geom, Geom_BezierCurve):
        return segment_edge(convert.read_bezier(geom), start, end)
    return to_topods_edge(convert.piece(geom, start, end, extrapolate=extrapolate))


def bezier_pieces(obj: Any, oriented: bool = False) -> list[BezierCurve]:
    """The exact Bezier pieces covering an edge's (or curve's) range, in order, joins bitwise equal.

    ``obj`` is anything :func:`polarcad.occt.convert.from_occt` takes; its
    curve on its range is cut at its knots (:meth:`BSplineCurve.bezier_pieces`),
    each piece on [0, 1]. ``oriented``: for a ``TopAbs_REVERSED`` edge, the
    pieces in the edge's direction (the last first, each reversed: the
    pieces of consecutive edges of an ordered wire chain end to start);
    otherwise in its curve's direction. Formerly ``bezier_curves``.

    Examples
    --------
    >>> import polarcad
    >>> spline = polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1])
    >>> [piece.degree for piece in bezier_pieces(polarcad.to_topods_edge(spline))]
    [2, 2]
    >>> bezier_pieces(polarcad.to_topods_edge(spline).Reversed(), oriented=True)[0].points[0].tolist()
    [4.0, 0.0, 0.0]
    """
    check_flag(oriented, "oriented")
    curve = convert.from_occt(obj)
    pieces = [curve] if isinstance(curve, BezierCurve) else list(curve.bezier_pieces())
    if oriented and convert.is_reversed(obj):
        return [piece.reverse() for piece in reversed(pieces)]
    return pieces


def bezier_edges(obj: Any, oriented: bool = False) -> list[TopoDS_Edge]:
    """Exact Bezier edges covering ``obj``'s range (:func:`bezier_pieces`); consecutive edges share their join vertex.

    ``oriented``: as :func:`bezier_pieces`'s (the edges in the edge's direction, each FORWARD).
    Formerly ``bezier_topods_edges``.

    Examples
    --------
    >>> import polarcad
    >>> spline = polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1])
    >>> len(bezier_edges(polarcad.to_topods_edge(spline)))
    2
    """
    return to_topods_edges(bezier_pieces(obj, oriented))


def bezier_curves(obj: Any) -> list[BezierCurve]:
    """Deprecated alias of :func:`bezier_pieces` (kept one release).

    >>> import warnings, polarcad
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     pieces = bezier_curves(polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [1.0]])))
    >>> len(pieces), caught[0].category.__name__
    (1, 'DeprecationWarning')
    """
    warnings.warn("bezier_curves is deprecated, use bezier_pieces", DeprecationWarning, stacklevel=2)
    return bezier_pieces(obj)


def bezier_topods_edges(obj: Any) -> list[TopoDS_Edge]:
    """Deprecated alias of :func:`bezier_edges` (kept one release).

    >>> import warnings, polarcad
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     found = bezier_topods_edges(polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [1.0]])))
    >>> len(found), caught[0].category.__name__
    (1, 'DeprecationWarning')
    """
    warnings.warn("bezier_topods_edges is deprecated, use bezier_edges", DeprecationWarning, stacklevel=2)
    return bezier_edges(obj)
