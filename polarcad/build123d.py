"""polarcad for build123d users: exact Bezier edges as ``build123d.Edge``, and exact trims that speak build123d.

Importing this module needs build123d (``pip install ".[build123d]"`` in a clone of polarcad).
``to_edge``, ``from_edge``, ``edge_curve``, ``trim`` and ``bezier_edges`` are made
from the table of :mod:`polarcad.adapters` (the same functions as in
:mod:`polarcad.cadquery`), in build123d's conventions: ``trim(edge, start, end)``
takes what ``Edge.trim`` takes (fractions of the arc length from
``start_point()``, or points on the edge; ``by=`` names another convention) and
gives the same piece, exact, a trimmed arc still an arc; every function follows
the edge's orientation (``oriented=False`` for the raw curve). ``face``,
``surface``, ``patch`` and ``iso_edges`` are made from the face table
(:mod:`polarcad.adapters.faces`): ``patch(face, u0, u1, v0, v1)`` takes u, v as
``Face.position_at`` does (normalized 0..1 over the face's UV bounds) and gives the
exact patch of the face's surface, keeping its orientation. This module adds
the builder-mode object :class:`BezierSegment`.

>>> from build123d import BuildLine, BuildSketch, make_face
>>> from polarcad.build123d import BezierSegment
>>> with BuildSketch() as sketch:
...     with BuildLine():
...         arc = BezierSegment((0, 0), (1, 2), (2, 0))
...         back = BezierSegment([(2, 0), (1, -2), (0, 0)])
...     face = make_face()
>>> round(sketch.sketch.area, 12)
2.666666666667
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from operator import attrgetter

from polarcad.adapters import BezierEdges, EdgeCurveOf, Examples, FromEdge, Stack, ToEdge, Trim, generate, missing_stack
from polarcad.adapters.faces import FaceExamples, FaceStack, IsoEdges, Patch, SurfaceOf, ToFace, generate_faces
from polarcad.core import _checks

try:
    from build123d import BuildLine, Edge, Face, Mode, VectorLike
    from build123d.objects_curve import BaseEdgeObject
except ImportError:  # pragma: no cover - exercised in the CadQuery environment
    raise missing_stack(__name__, "build123d", "build123d") from None

__all__ = ["to_edge", "from_edge", "edge_curve", "trim", "bezier_edges", "BezierSegment", "face", "surface", "patch", "iso_edges"]

_MADE = generate(
    Stack(
        module=__name__,
        edge_type=Edge,
        edge_name="build123d.Edge",
        extra="build123d",
        wrap=Edge,
        unwrap=attrgetter("wrapped"),
        examples=Examples(
            setup="from build123d import Edge",
            bezier="Edge.make_bezier((0, 0), (1, 2), (2, 0))",
            kind="{}.geom_type.name",
            start="tuple({}.start_point())",
            end="tuple({}.end_point())",
            line="Edge.make_line((0, 0), (10, 0))",
            circle="Edge.make_circle(3)",
            reversed="{}.reversed()",
            radius="{}.radius",
            middle="0.25, 0.75",
        ),
        trim_by="fraction",  # Edge.trim(start, end): fractions of the arc length along the oriented edge
        trim_differs=(
            "build123d's own ``Edge.trim`` gives the same piece (to its numerical arc length,\n"
            "GCPnts_AbscissaPoint, up to 2.5e-6 x the part size off on a B-spline where this one is exact)\n"
            "except on a reversed edge with start > end, where it returns the piece from ``end`` to\n"
            "``start``, and out of range, where it extends the edge silently."
        ),
    )
)

to_edge: ToEdge[Edge] = _MADE.to_edge
from_edge: FromEdge[Edge] = _MADE.from_edge
edge_curve: EdgeCurveOf[Edge] = _MADE.edge_curve
trim: Trim[Edge] = _MADE.trim
bezier_edges: BezierEdges[Edge] = _MADE.bezier_edges

_FACES = generate_faces(
    FaceStack(
        edges=_MADE.stack,
        face_type=Face,
        face_name="build123d.Face",
        wrap=Face,
        unwrap=attrgetter("wrapped"),
        by="normalized",  # Face.position_at(u, v), normal_at, location_at: 0..1 over the face's UV bounds
        examples=FaceExamples(
            setup="from build123d import Solid",
            cylinder="Solid.make_cylinder(2, 5).faces()[0]",
            quarter="0.0, 0.25, 0.0, 1.0",
            outside="0.0, 1.25, 0.0, 1.0",
            kind="{}.geom_type.name",
            area="{}.area",
            valid="{}.is_valid",
            corner="tuple({}.position_at(0, 0))",
        ),
    )
)

face: ToFace[Face] = _FACES.face
surface: SurfaceOf[Face] = _FACES.surface
patch: Patch[Face] = _FACES.patch
iso_edges: IsoEdges[Face, Edge] = _FACES.iso_edges


class BezierSegment(BaseEdgeObject):
    """Line Object: the exact piece [start, end] of a Bezier curve, for ``BuildLine``.

    Written like build123d's ``Bezier(*cntl_pnts, weights=..., mode=...)``:
    the control points as separate arguments or one sequence of them
    (VectorLike: tuples, lists, ``Vector``, ``Vertex``; 2-d points get z = 0),
    in the coordinates of the BuildLine's workplane, placed by the workplane
    and by ``Locations`` as build123d places its own ``Bezier``. The curve
    with these control points (and weights: rational) is cut to its parameter
    interval [start, end] through the polar form: the edge's curve is the
    piece itself, Q_i = F[start^(d-i), end^i], ``start > end`` reversed.
    Degree up to 25 (26 points).

    Parameters
    ----------
    *points : VectorLike or Iterable[VectorLike]
        The control points of the whole curve, one by one or in sequences.
    weights : Sequence[float], optional
        Positive weights, one per point: a rational curve. Defaults to None.
    start, end : float, optional
        The piece, in the curve's parameter [0, 1]. Default 0 and 1.
    extrapolate : bool, optional
        Allow ``start`` and ``end`` outside [0, 1] (the curve extends). Defaults to False.
    mode : Mode, optional
        Combination mode. Defaults to Mode.ADD.

    Raises
    ------
    InvalidParameterError
        ``start`` or ``end`` not a finite real, outside [0, 1] without ``extrapolate``,
        or equal; a number among the points (``start=`` and ``end=`` are keywords).
    InvalidCurveError
        A point that is not 2 or 3 finite real numbers, a Vector or a Vertex;
        fewer than 2 points; weights not one positive finite real per point.
    DegreeLimitError
        More than 26 points.

    Examples
    --------
    >>> from build123d import BuildLine, Plane
    >>> with BuildLine(Plane.XZ) as line:  # placed on the workplane, as build123d places its Bezier
    ...     piece = BezierSegment((0, 0), (1, 2), (2, 0), start=0.25, end=0.75)
    >>> [tuple(line.line.edges()[0] @ position) for position in (0, 1)]
    [(0.5, 0.0, 0.75), (1.5, 0.0, 0.75)]
    >>> with BuildLine():
    ...     BezierSegment([(0, 0), (1, 2), (2, 0)], 0.25, 0.75)
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: BezierSegment got the number 0.25 among its control points:
    start= and end= are keywords now, write BezierSegment(points, start=0.25, end=...)
    """

    _applies_to = [BuildLine._tag]

    def __init__(
        self,
        *points: VectorLike | Iterable[VectorLike],
        weights: Sequence[float] | None = None,
        start: float = 0.0,
        end: float = 1.0,
        extrapolate: bool = False,
        mode: Mode = Mode.ADD,
    ):
        flat = _checks.flat_points(points, _OLD_FORM)
        control = _checks.stack_points(flat, "BezierSegment's control point")
        piece_start, piece_end = _checks.unit_piece(start, end, extrapolate)
        edge = _MADE.bezier_segment(control, piece_start, piece_end, weights)
        super().__init__(edge, mode=mode)


_OLD_FORM = (
    "BezierSegment got the number {number} among its control points: start= and end= are keywords now, "
    "write BezierSegment(points, start={number}, end=...)"
)
