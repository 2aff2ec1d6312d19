"""polarcad for CadQuery users: exact Bezier edges as ``cadquery.Edge``, and Workplane methods.

Importing this module needs CadQuery (``pip install ".[cadquery]"`` in a clone of polarcad) and
registers the Workplane plugin method :func:`bezier_segment` the way CadQuery
plugins do (a function attached to ``cq.Workplane``). CadQuery's own
``Workplane.bezier`` has no weights; ``bezier_segment`` gives rational curves too.
``to_edge``, ``from_edge``, ``edge_curve``, ``trim`` and ``bezier_edges`` are made from the
table of :mod:`polarcad.adapters` (the same functions as in :mod:`polarcad.build123d`), in
CadQuery's conventions: ``trim(edge, u0, u1)`` takes native parameters like ``Edge.trim``
(``mode="length"`` fractions of the arc length like ``positionAt``; ``by=`` any convention),
applies the edge's location (CadQuery's own ``Edge.trim`` drops it) and goes from u0 to u1
(CadQuery's goes the long way round a circle for u0 > u1), exact, a trimmed arc still an arc;
every function follows the edge's orientation (``oriented=False`` for the raw curve).
``face``, ``surface``, ``patch`` and ``iso_edges`` are made from the face table
(:mod:`polarcad.adapters.faces`): ``patch(face, u0, u1, v0, v1)`` takes native parameters
like ``Face.positionAt`` and ``Face.trim(u0, u1, v0, v1)`` and gives the exact patch of the
face's surface (the face's Location applied, its orientation kept).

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

from polarcad.adapters import BezierEdges, EdgeCurveOf, Examples, FromEdge, Stack, ToEdge, TrimByMode, generate, missing_stack
from polarcad.adapters.faces import FaceExamples, FaceStack, IsoEdges, Patch, SurfaceOf, ToFace, generate_faces
from polarcad.core import _checks
from polarcad.errors import InvalidParameterError

try:
    import cadquery as cq
except ImportError:  # pragma: no cover - exercised in the build123d environment
    raise missing_stack(__name__, "CadQuery", "cadquery") from None

__all__ = ["to_edge", "from_edge", "edge_curve", "trim", "bezier_edges", "bezier_segment", "face", "surface", "patch", "iso_edges"]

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
            line="cq.Edge.makeLine(cq.Vector(0, 0, 0), cq.Vector(10, 0, 0))",
            circle="cq.Edge.makeCircle(3)",
            reversed="{}.reverse()",
            radius="{}.radius()",
            middle="2.5, 7.5",
        ),
        trim_by="parameter",  # Edge.trim(u0, u1): native parameters
        modes={"parameter": "parameter", "length": "fraction"},  # positionAt(d, mode=...)
        trim_differs=(
            "CadQuery's own ``Edge.trim(u0, u1)`` drops the edge's Location (a moved edge is trimmed\n"
            "where it was before the move), goes the long way round a circle for u0 > u1, gives the\n"
            "piece from u1 to u0 for u0 > u1 on other curves, and extends silently out of range;\n"
            "its ``positionAt(d, mode=\"length\")`` measures from the curve's first parameter, where\n"
            "``mode=\"length\"`` here measures from the edge's start point."
        ),
    )
)

to_edge: ToEdge[cq.Edge] = _MADE.to_edge
from_edge: FromEdge[cq.Edge] = _MADE.from_edge
edge_curve: EdgeCurveOf[cq.Edge] = _MADE.edge_curve
trim: TrimByMode[cq.Edge] = _MADE.trim_by_mode()
bezier_edges: BezierEdges[cq.Edge] = _MADE.bezier_edges

_FACES = generate_faces(
    FaceStack(
        edges=_MADE.stack,
        face_type=cq.Face,
        face_name="cadquery.Face",
        wrap=cq.Face,
        unwrap=attrgetter("wrapped"),
        by="parameter",  # Face.positionAt(u, v), normalAt(u, v), Face.trim(u0, u1, v0, v1): native parameters
        examples=FaceExamples(
            setup="import cadquery as cq",
            cylinder="cq.Solid.makeCylinder(2, 5).Faces()[0]",
            quarter="0.0, math.pi / 2, 0.0, 5.0",
            outside="0.0, 2.5 * math.pi, 0.0, 5.0",
            kind="{}.geomType()",
            area="{}.Area()",
            valid="{}.isValid()",
            corner="{0}.positionAt(*{0}.uvBounds()[::2]).toTuple()",
        ),
    )
)

face: ToFace[cq.Face] = _FACES.face
surface: SurfaceOf[cq.Face] = _FACES.surface
patch: Patch[cq.Face] = _FACES.patch
iso_edges: IsoEdges[cq.Face, cq.Edge] = _FACES.iso_edges


def bezier_segment(
    self: T,
    points: Iterable[cq.occ_impl.geom.VectorLike],
    start: float = 0.0,
    end: float = 1.0,
    weights: Sequence[float] | None = None,
    forConstruction: bool = False,
    includeCurrent: bool = False,
    makeWire: bool = False,
    connect: bool = False,
    extrapolate: bool = False,
) -> T:
    """Workplane method: the exact piece [start, end] of a (rational) Bezier curve, as a pending edge.

    Like ``Workplane.bezier``, it takes ONE list of control points, in the
    workplane's local coordinates (2D or 3D, ``Vector`` too); the curve is
    cut to its parameter interval [start, end] through the polar form
    (``start > end`` reversed) and the edge's curve is the piece itself.
    The old positional form ``bezier_segment(points, a, b)`` reads the same.

    While a wire is in progress (edges are pending), the piece must start at
    the current point (the end of the last edge on the stack, or the point of
    a ``moveTo`` after it): farther from it than OCCT's
    ``Precision::Confusion`` (1e-7), CadQuery would assemble a wire with a
    gap and build an invalid solid, so that is an error, unless
    ``connect=True``, which adds a straight edge from the current point to
    the piece's start. A fresh workplane, ``center`` or ``pushPoints`` start
    no wire (no check, like ``Workplane.bezier``); construction edges are not
    checked.

    :param points: control points of the whole curve
    :param start: start of the piece, in the curve's parameter [0, 1]
    :param end: end of the piece
    :param weights: positive weights, one per control point (with ``includeCurrent``, one more): rational
    :param forConstruction: a construction edge, not added to the pending edges
    :param includeCurrent: use the current point as the first control point
    :param makeWire: return the edge (after the connecting line, if any) as a wire
    :param connect: join the current point to the piece's start by a line when they differ
    :param extrapolate: allow start and end outside [0, 1] (the curve extends)
    :return: a Workplane whose current point is the end of the piece
    :raises InvalidParameterError: start or end not a finite real, outside [0, 1] without ``extrapolate``,
        or equal; the control points not one list; the piece not starting at the current point
    :raises InvalidCurveError: a point not 2 or 3 finite reals or a Vector; fewer than 2 points; bad weights

    >>> import cadquery as cq
    >>> import polarcad.cadquery
    >>> cq.Workplane("XZ").bezier_segment([(0, 0), (1, 1), (2, 0)], 0.0, 0.5).val().endPoint().toTuple()
    (1.0, 0.0, 0.5)
    >>> cq.Workplane().lineTo(2, 0).bezier_segment([(2, 0), (1, 2), (0, 0)], start=0.25)
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: bezier_segment's piece starts at (1.5, 0.75, 0.0), not at the current
    point (2.0, 0.0, 0.0) (0.901 away): CadQuery would assemble a wire with a gap; start the piece there, or pass
    connect=True to join them by a line
    >>> wire = cq.Workplane().lineTo(2, 0).bezier_segment([(2, 0), (1, 2), (0, 0)], start=0.25, connect=True).close()
    >>> wire.extrude(1.0).val().isValid()
    True
    """
    _check_one_list(points, start, end)
    local = _checks.stack_points(points, "bezier_segment's control point")
    piece_start, piece_end = _checks.unit_piece(start, end, extrapolate)
    flags = {"forConstruction": forConstruction, "includeCurrent": includeCurrent, "makeWire": makeWire, "connect": connect}
    for name, flag in flags.items():
        if not isinstance(flag, bool):
            raise InvalidParameterError(f"{name} must be True or False, got {flag!r}")
    world = self._toVectors(local, includeCurrent)
    edge = _MADE.bezier_segment([vector.toTuple() for vector in world], piece_start, piece_end, weights)
    edges = [edge] if forConstruction else [*_link(self, edge, connect), edge]
    if makeWire:
        wire = cq.Wire.assembleEdges(edges)
        if not forConstruction:
            self._addPendingWire(wire)
        return self.newObject([wire])
    if not forConstruction:
        for pending in edges:
            self._addPendingEdge(pending)
    return self.newObject([edge])


def _check_one_list(points: object, start: object, end: object) -> None:
    """Refuse build123d's style ``bezier_segment((0, 0), (1, 2), (2, 0))`` with a message that shows CadQuery's."""
    if _checks.is_point(points) or _checks.is_point(start) or _checks.is_point(end):
        raise InvalidParameterError(
            "bezier_segment takes ONE list of control points, like Workplane.bezier: write "
            f"bezier_segment([(0, 0), (1, 2), (2, 0)]), not bezier_segment((0, 0), (1, 2), (2, 0)); got points={points!r}, "
            f"start={start!r}, end={end!r}"
        )


def _current_point(workplane: cq.Workplane) -> cq.Vector | None:
    """The point the next edge must start at, in world coordinates, or None (no edges pending, a wire on the stack)."""
    if not workplane.ctx.pendingEdges or not workplane.objects:
        return None
    try:
        return workplane._findFromPoint(False)
    except ValueError:  # CadQuery's "Cannot convert object type ... to vector": no current point
        return None


def _link(workplane: cq.Workplane, edge: cq.Edge, connect: bool) -> list[cq.Edge]:
    """The line from the current point to the piece's start ([] when they coincide); an error unless ``connect``."""
    from polarcad.occt.helpers import CONFUSION

    current = _current_point(workplane)
    if current is None:
        return []
    begin = edge.startPoint()
    gap = (begin - current).Length
    if gap <= CONFUSION:
        return []
    if not connect:
        raise InvalidParameterError(
            f"bezier_segment's piece starts at {begin.toTuple()}, not at the current point {current.toTuple()} ({gap:.3g} away): "
            "CadQuery would assemble a wire with a gap; start the piece there, or pass connect=True to join them by a line"
        )
    return [cq.Edge.makeLine(current, begin)]


cq.Workplane.bezier_segment = bezier_segment  # type: ignore[attr-defined]  # a plugin method, attached the way CadQuery plugins are
