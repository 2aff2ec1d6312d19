"""polarcad for CadQuery users: exact Bezier edges as ``cadquery.Edge``, and Workplane methods.

Importing this module needs CadQuery (``pip install polarcad[cadquery]``) and
registers the Workplane plugin method :func:`bezier_segment` the way CadQuery
plugins do (a function attached to ``cq.Workplane``). CadQuery's own
``Workplane.bezier`` has no weights; ``bezier_segment`` gives rational curves too.

>>> import cadquery as cq
>>> import polarcad.cadquery  # registers Workplane.bezier_segment
>>> solid = (
...     cq.Workplane("XY")
...     .bezier_segment([(0, 0), (1, 2), (2, 0)])
...     .bezier_segment([(2, 0), (1, -2), (0, 0)])
...     .close()
...     .extrude(1.0)
... )
>>> solid.val().isValid(), round(solid.val().Volume(), 12)
(True, 2.666666666667)
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import TypeVar

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import MissingDependencyError, UnsupportedCurveError

try:
    import cadquery as cq
except ImportError:  # pragma: no cover - exercised in the build123d environment
    raise MissingDependencyError("polarcad.cadquery needs CadQuery: pip install polarcad[cadquery]") from None

from polarcad.occt import convert, edges

__all__ = ["to_edge", "from_edge", "trim", "bezier_edges", "bezier_segment"]

T = TypeVar("T", bound=cq.Workplane)


def _wrapped(edge: cq.Edge) -> object:
    if not isinstance(edge, cq.Edge):
        raise UnsupportedCurveError(f"expected a cadquery.Edge, got {type(edge).__name__}")
    return edge.wrapped


def to_edge(curve: BezierCurve | BSplineCurve) -> cq.Edge:
    """An exact, untrimmed ``cadquery.Edge`` of ``curve`` (vertices bitwise at Q_0 and Q_d).

    >>> import polarcad
    >>> from polarcad.cadquery import to_edge
    >>> edge = to_edge(polarcad.BezierCurve([[0, 0], [1, 2], [2, 0]]).segment(0.25, 0.75))
    >>> edge.geomType(), edge.startPoint().toTuple()
    ('BEZIER', (0.5, 0.75, 0.0))
    """
    return cq.Edge(edges.to_topods_edge(curve))


def from_edge(edge: cq.Edge) -> BezierCurve | BSplineCurve:
    """The polarcad curve of an edge, restricted exactly to the edge's range.

    >>> import cadquery as cq
    >>> from polarcad.cadquery import from_edge
    >>> from_edge(cq.Edge.makeBezier([cq.Vector(0, 0, 0), cq.Vector(1, 2, 0), cq.Vector(2, 0, 0)])).degree
    2
    """
    return convert.from_occt(_wrapped(edge))


def trim(edge: cq.Edge, a: float, b: float, extrapolate: bool = False) -> cq.Edge:
    """ONE edge: the exact piece of the edge's curve over its native parameters [a, b].

    The parameters are those of the untrimmed curve under the edge (a Bezier
    curve's are [0, 1], a circle's are angles); a > b gives the reversed
    piece. Bezier, B-spline, line, circle, ellipse, parabola and hyperbola
    edges all work (a conic becomes its exact rational form: see
    :mod:`polarcad.occt.convert` for how its parameter maps); Bezier pieces
    extrapolate freely, a B-spline only with ``extrapolate=True``. The result
    is untrimmed: its curve is the piece itself.

    >>> import cadquery as cq
    >>> from polarcad.cadquery import trim
    >>> edge = cq.Edge.makeBezier([cq.Vector(0, 0, 0), cq.Vector(1, 2, 0), cq.Vector(2, 0, 0)])
    >>> trim(edge, 0.5, 0.0).startPoint().toTuple()
    (1.0, 1.0, 0.0)
    """
    return cq.Edge(edges.trim_edge(_wrapped(edge), a, b, extrapolate=extrapolate))


def bezier_edges(edge: cq.Edge) -> list[cq.Edge]:
    """Exact Bezier edges covering the edge's range, in order, joins bitwise equal (any curve kind).

    >>> import cadquery as cq
    >>> from polarcad.cadquery import bezier_edges
    >>> len(bezier_edges(cq.Edge.makeBezier([cq.Vector(0, 0, 0), cq.Vector(1, 2, 0), cq.Vector(2, 0, 0)])))
    1
    """
    return [cq.Edge(piece) for piece in edges.bezier_topods_edges(_wrapped(edge))]


def bezier_segment(
    self: T,
    points: Iterable[cq.occ_impl.geom.VectorLike],
    a: float = 0.0,
    b: float = 1.0,
    weights: Sequence[float] | None = None,
    forConstruction: bool = False,
    includeCurrent: bool = False,
    makeWire: bool = False,
) -> T:
    """Workplane method: the exact piece [a, b] of a (rational) Bezier curve, as a pending edge.

    The control points are in the workplane's local coordinates (2D or 3D),
    like ``Workplane.bezier``; the curve is cut to its parameter interval
    [a, b] through the polar form (a > b reversed, outside [0, 1]
    extrapolated) and the edge's curve is the piece itself.

    :param points: control points of the whole curve
    :param a: start of the piece, in the curve's parameter
    :param b: end of the piece
    :param weights: positive weights, one per control point (with ``includeCurrent``, one more): rational
    :param forConstruction: a construction edge, not added to the pending edges
    :param includeCurrent: use the current point as the first control point
    :param makeWire: return the edge as a wire
    :return: a Workplane whose current point is the end of the piece

    >>> import cadquery as cq
    >>> import polarcad.cadquery
    >>> cq.Workplane("XZ").bezier_segment([(0, 0), (1, 1), (2, 0)], 0.0, 0.5).val().endPoint().toTuple()
    (1.0, 0.0, 0.5)
    """
    world = self._toVectors(points, includeCurrent)
    curve = BezierCurve([vector.toTuple() for vector in world], weights)
    edge = cq.Edge(edges.segment_edge(curve, a, b))
    if makeWire:
        wire = cq.Wire.assembleEdges([edge])
        if not forConstruction:
            self._addPendingWire(wire)
        return self.newObject([wire])
    if not forConstruction:
        self._addPendingEdge(edge)
    return self.newObject([edge])


cq.Workplane.bezier_segment = bezier_segment
