"""polarcad for build123d users: exact Bezier edges as ``build123d.Edge``.

Importing this module needs build123d (``pip install ".[build123d]"`` in a clone of polarcad).
``to_edge``, ``from_edge``, ``trim`` and ``bezier_edges`` are made from the
table of :mod:`polarcad.adapters` (the same functions as in
:mod:`polarcad.cadquery`); this module adds the builder-mode object
:class:`BezierSegment`.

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
from operator import attrgetter

from polarcad.adapters import BezierEdges, Examples, FromEdge, Stack, ToEdge, Trim, generate, missing_stack

try:
    from build123d import BuildLine, Edge, Mode, Vector
    from build123d.objects_curve import BaseEdgeObject
except ImportError:  # pragma: no cover - exercised in the CadQuery environment
    raise missing_stack(__name__, "build123d", "build123d") from None

__all__ = ["to_edge", "from_edge", "trim", "bezier_edges", "BezierSegment"]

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
        ),
    )
)

to_edge: ToEdge[Edge] = _MADE.to_edge
from_edge: FromEdge[Edge] = _MADE.from_edge
trim: Trim[Edge] = _MADE.trim
bezier_edges: BezierEdges[Edge] = _MADE.bezier_edges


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
        edge = _MADE.bezier_segment([tuple(Vector(point)) for point in points], a, b, weights)
        super().__init__(edge, mode=mode)
