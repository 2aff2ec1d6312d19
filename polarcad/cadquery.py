"""polarcad for CadQuery users: exact Bezier edges as ``cadquery.Edge``, and Workplane methods.

Importing this module needs CadQuery (``pip install ".[cadquery]"`` in a clone of polarcad) and
registers the Workplane plugin method :func:`bezier_segment` the way CadQuery
plugins do (a function attached to ``cq.Workplane``). CadQuery's own
``Workplane.bezier`` has no weights; ``bezier_segment`` gives rational curves too.
``to_edge``, ``from_edge``, ``trim`` and ``bezier_edges`` are made from the
table of :mod:`polarcad.adapters` (the same functions as in :mod:`polarcad.build123d`).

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
from operator import attrgetter
from typing import TypeVar

from polarcad.adapters import BezierEdges, Examples, FromEdge, Stack, ToEdge, Trim, generate, missing_stack

try:
    import cadquery as cq
except ImportError:  # pragma: no cover - exercised in the build123d environment
    raise missing_stack(__name__, "CadQuery", "cadquery") from None

__all__ = ["to_edge", "from_edge", "trim", "bezier_edges", "bezier_segment"]

T = TypeVar("T", bound=cq.Workplane)

_MADE = generate(
    Stack(
        module=__name__,
        edge_type=cq.Edge,
        edge_name="cadquery.Edge",
        extra="cadquery",
        wrap=cq.Edge,
        unwrap=attrgetter("wrapped"),
        examples=Examples(
            setup="import cadquery as cq",
            bezier="cq.Edge.makeBezier([cq.Vector(0, 0, 0), cq.Vector(1, 2, 0), cq.Vector(2, 0, 0)])",
            kind="{}.geomType()",
            start="{}.startPoint().toTuple()",
            end="{}.endPoint().toTuple()",
        ),
    )
)

to_edge: ToEdge[cq.Edge] = _MADE.to_edge
from_edge: FromEdge[cq.Edge] = _MADE.from_edge
trim: Trim[cq.Edge] = _MADE.trim
bezier_edges: BezierEdges[cq.Edge] = _MADE.bezier_edges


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
    edge = _MADE.bezier_segment([vector.toTuple() for vector in world], a, b, weights)
    if makeWire:
        wire = cq.Wire.assembleEdges([edge])
        if not forConstruction:
            self._addPendingWire(wire)
        return self.newObject([wire])
    if not forConstruction:
        self._addPendingEdge(edge)
    return self.newObject([edge])


cq.Workplane.bezier_segment = bezier_segment  # type: ignore[attr-defined]  # a plugin method, attached the way CadQuery plugins are
