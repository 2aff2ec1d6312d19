"""polarcad for build123d users: exact Bezier edges as ``build123d.Edge``.

Importing this module needs build123d (``pip install polarcad[build123d]``).

>>> from build123d import BuildLine, BuildSketch, make_face
>>> from polarcad.build123d import BezierSegment
>>> with BuildSketch() as sketch:
...     with BuildLine():
...         arc = BezierSegment([(0, 0), (1, 2), (2, 0)], 0.0, 1.0)
...         back = BezierSegment([(2, 0), (1, -2), (0, 0)], 0.0, 1.0)
...     face = make_face()
>>> round(sketch.sketch.area, 12)
2.666666666667
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import MissingDependencyError, UnsupportedCurveError

try:
    from build123d import BuildLine, Edge, Mode, Vector
    from build123d.objects_curve import BaseEdgeObject
except ImportError:  # pragma: no cover - exercised in the CadQuery environment
    raise MissingDependencyError("polarcad.build123d needs build123d: pip install polarcad[build123d]") from None

from polarcad.occt import convert, edges

__all__ = ["to_edge", "from_edge", "trim", "bezier_edges", "BezierSegment"]


def _wrapped(edge: Edge) -> object:
    if not isinstance(edge, Edge):
        raise UnsupportedCurveError(f"expected a build123d.Edge, got {type(edge).__name__}")
    return edge.wrapped


def to_edge(curve: BezierCurve | BSplineCurve) -> Edge:
    """An exact, untrimmed ``build123d.Edge`` of ``curve`` (vertices bitwise at Q_0 and Q_d).

    Examples
    --------
    >>> import polarcad
    >>> from polarcad.build123d import to_edge
    >>> edge = to_edge(polarcad.BezierCurve([[0, 0], [1, 2], [2, 0]]).segment(0.25, 0.75))
    >>> edge.geom_type.name, tuple(edge.vertices()[0])
    ('BEZIER', (0.5, 0.75, 0.0))
    """
    return Edge(edges.to_topods_edge(curve))


def from_edge(edge: Edge) -> BezierCurve | BSplineCurve:
    """The polarcad curve of an edge, restricted exactly to the edge's range.

    >>> from build123d import Edge
    >>> from polarcad.build123d import from_edge
    >>> from_edge(Edge.make_bezier((0, 0), (1, 2), (2, 0))).degree
    2
    """
    return convert.from_occt(_wrapped(edge))


def trim(edge: Edge, a: float, b: float, extrapolate: bool = False) -> Edge:
    """ONE edge: the exact piece of the edge's curve over its native parameters [a, b].

    The parameters are those of the untrimmed curve under the edge (a Bezier
    curve's are [0, 1], a circle's are angles); a > b gives the reversed
    piece. Bezier, B-spline, line, circle, ellipse, parabola and hyperbola
    edges all work (a conic becomes its exact rational form: see
    :mod:`polarcad.occt.convert` for how its parameter maps); Bezier pieces
    extrapolate freely, a B-spline only with ``extrapolate=True``. The result
    is untrimmed: its curve is the piece itself.

    Examples
    --------
    >>> from build123d import Edge
    >>> from polarcad.build123d import trim
    >>> piece = trim(Edge.make_bezier((0, 0), (1, 2), (2, 0)), 0.5, 0.0)
    >>> tuple(piece.start_point()), tuple(piece.end_point())
    ((1.0, 1.0, 0.0), (0.0, 0.0, 0.0))
    """
    return Edge(edges.trim_edge(_wrapped(edge), a, b, extrapolate=extrapolate))


def bezier_edges(edge: Edge) -> list[Edge]:
    """Exact Bezier edges covering the edge's range, in order, joins bitwise equal (any curve kind).

    >>> from build123d import Edge
    >>> from polarcad.build123d import bezier_edges
    >>> len(bezier_edges(Edge.make_bezier((0, 0), (1, 2), (2, 0))))
    1
    """
    return [Edge(piece) for piece in edges.bezier_topods_edges(_wrapped(edge))]


class BezierSegment(BaseEdgeObject):
    """Line Object: the exact piece [a, b] of a Bezier curve, for ``BuildLine``.

    The curve with these control points (and weights: rational) is cut to its
    parameter interval [a, b] through the polar form: the edge's curve is the
    piece itself, Q_i = F[a^(d-i), b^i], with a > b reversed and values
    outside [0, 1] extrapolated. Degree up to 25 (26 points).

    Args:
        points (Sequence[VectorLike]): control points of the whole curve
        a (float, optional): start of the piece, in the curve's parameter. Defaults to 0.
        b (float, optional): end of the piece. Defaults to 1.
        weights (Sequence[float], optional): positive weights; rational when given. Defaults to None.
        mode (Mode, optional): combination mode. Defaults to Mode.ADD

    Examples
    --------
    >>> from build123d import BuildLine
    >>> with BuildLine() as line:
    ...     piece = BezierSegment([(0, 0), (1, 2), (2, 0)], 0.25, 0.75)
    >>> tuple(line.line.edges()[0].start_point())
    (0.5, 0.75, 0.0)
    """

    _applies_to = [BuildLine._tag]

    def __init__(
        self,
        points: Sequence[object] | Iterable[object],
        a: float = 0.0,
        b: float = 1.0,
        weights: Sequence[float] | None = None,
        mode: Mode = Mode.ADD,
    ):
        curve = BezierCurve([tuple(Vector(point)) for point in points], weights)
        super().__init__(Edge(edges.segment_edge(curve, a, b)), mode=mode)
