"""The ONE table of the adapters' operations: what each takes, which occt function works, what it gives.

Every stack module (:mod:`polarcad.build123d`, :mod:`polarcad.cadquery`) has the
same four functions, made by :func:`polarcad.adapters.generate` from
:data:`OPERATIONS`; a row holds

- the signature, as a ``Protocol`` generic in the stack's edge type ``E``
  (stack modules annotate their functions with it, so a type checker sees
  ``trim: Trim[build123d.Edge]`` with every parameter's name and default);
- the :mod:`polarcad.occt` function that does the work, imported at its first
  call (the table imports no OCP and no framework);
- the body, given the stack: unwrap the stack's edge, call occt, wrap the result;
- the NumPy-style docstring with ``{edge}`` (the stack's edge class) and
  ``{module}`` in it, and one example written with the stack's idioms
  (:class:`polarcad.adapters.Examples`: ``{kind:piece}`` is the stack's way to
  ask the edge ``piece`` for its curve kind).

Cutting, as everywhere in polarcad: ``trim(edge, a, b)`` keeps the native
parameters of the edge's curve (a == b refused, a > b reversed);
``bezier_edges(edge)`` gives the Bezier pieces, each on [0, 1].

>>> [operation.name for operation in OPERATIONS]
['to_edge', 'from_edge', 'trim', 'bezier_edges']
>>> OPERATIONS[2].occt.path
'polarcad.occt.edges.trim_edge'
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Protocol, TypeVar, overload

from polarcad.adapters.stack import Stack
from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.core.reduce import Reduced

__all__ = ["OPERATIONS", "BezierEdges", "FromEdge", "OcctFunction", "Operation", "ToEdge", "Trim"]

E = TypeVar("E")
E_co = TypeVar("E_co", covariant=True)
E_contra = TypeVar("E_contra", contravariant=True)


class ToEdge(Protocol[E_co]):
    """``to_edge(curve, *, degree_tolerance=None)`` of a stack whose edges are ``E_co`` (a ``Reduced[E_co]`` with the option)."""

    @overload
    def __call__(self, curve: BezierCurve | BSplineCurve, *, degree_tolerance: None = None) -> E_co: ...
    @overload
    def __call__(self, curve: BezierCurve | BSplineCurve, *, degree_tolerance: float) -> Reduced[E_co]: ...
    def __call__(self, curve: BezierCurve | BSplineCurve, *, degree_tolerance: float | None = None) -> E_co | Reduced[E_co]:
        """The operation's parameters, named and typed as the stack module's function has them."""


class FromEdge(Protocol[E_contra]):
    """``from_edge(edge)`` of a stack whose edges are ``E_contra``."""

    def __call__(self, edge: E_contra) -> BezierCurve | BSplineCurve:
        """The operation's parameters, named and typed as the stack module's function has them."""


class Trim(Protocol[E]):
    """``trim(edge, a, b, extrapolate=False)`` of a stack whose edges are ``E``."""

    def __call__(self, edge: E, a: float, b: float, extrapolate: bool = False) -> E:
        """The operation's parameters, named and typed as the stack module's function has them."""


class BezierEdges(Protocol[E]):
    """``bezier_edges(edge)`` of a stack whose edges are ``E``."""

    def __call__(self, edge: E) -> list[E]:
        """The operation's parameters, named and typed as the stack module's function has them."""


class OcctFunction:
    """A function of :mod:`polarcad.occt`, named by its dotted path and imported at its first call.

    >>> work = OcctFunction("polarcad.occt.edges.trim_edge")
    >>> work.path
    'polarcad.occt.edges.trim_edge'
    """

    def __init__(self, path: str) -> None:
        self.path = path
        self._function: Callable[..., Any] | None = None

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        """The occt function's result (imported now if this is its first call)."""
        if self._function is None:
            module, _, name = self.path.rpartition(".")
            self._function = getattr(importlib.import_module(module), name)
        return self._function(*args, **kwargs)


@dataclass(frozen=True)
class Operation:
    """One row of the table (see the module docstring).

    ``parameters`` are (name, type, description), ``returns`` is (type,
    description), ``raises`` are (error, when); every text may name
    ``{edge}`` and ``{module}``, the example also the stack's idioms.
    """

    name: str
    signature: type
    occt: OcctFunction
    build: Callable[[Stack[Any], OcctFunction], Callable[..., Any]]
    summary: str
    description: str
    parameters: tuple[tuple[str, str, str], ...]
    returns: tuple[str, str]
    raises: tuple[tuple[str, str], ...]
    see_also: str
    example: str


def _to_edge(stack: Stack[E], work: OcctFunction) -> ToEdge[E]:
    def to_edge(curve: BezierCurve | BSplineCurve, *, degree_tolerance: float | None = None) -> Any:
        if degree_tolerance is None:
            return stack.wrap(work(curve))
        made: Reduced[Any] = work(curve, degree_tolerance=degree_tolerance)
        return made._replace(value=stack.wrap(made.value))

    return to_edge


def _from_edge(stack: Stack[E], work: OcctFunction) -> FromEdge[E]:
    def from_edge(edge: E) -> BezierCurve | BSplineCurve:
        curve: BezierCurve | BSplineCurve = work(stack.shape_of(edge))
        return curve

    return from_edge


def _trim(stack: Stack[E], work: OcctFunction) -> Trim[E]:
    def trim(edge: E, a: float, b: float, extrapolate: bool = False) -> E:
        return stack.wrap(work(stack.shape_of(edge), a, b, extrapolate=extrapolate))

    return trim


def _bezier_edges(stack: Stack[E], work: OcctFunction) -> BezierEdges[E]:
    def bezier_edges(edge: E) -> list[E]:
        return [stack.wrap(piece) for piece in work(stack.shape_of(edge))]

    return bezier_edges


_NOT_AN_EDGE = ("UnsupportedCurveError", "``edge`` is not a ``{edge}``, or its curve is of a kind polarcad does not convert (offset, ...).")
_BAD_CURVE = ("InvalidCurveError", "NaN or infinite poles, weights or knots, or non-positive weights.")
_ANY_EDGE = "An edge of a Bezier, B-spline (periodic too), line, circle, ellipse, parabola or hyperbola curve."

OPERATIONS: tuple[Operation, ...] = (
    Operation(
        name="to_edge",
        signature=ToEdge,
        occt=OcctFunction("polarcad.occt.edges.to_topods_edge"),
        build=_to_edge,
        summary="An exact, untrimmed ``{edge}`` of ``curve`` (vertices bitwise at Q_0 and Q_d).",
        description=(
            "The edge's curve is ``curve`` itself over its own parameter range ([0, 1] for a\n"
            "Bezier curve, the domain for a B-spline), never a trimmed curve; its vertices are\n"
            "exactly the end control points, so the edges of consecutive pieces join bitwise."
        ),
        parameters=(
            ("curve", "BezierCurve or BSplineCurve", "Polynomial or rational, dimension 1 to 3 (an exact curve is rounded to float64)."),
            (
                "degree_tolerance",
                "float, optional",
                "Only when given: a degree above 25 is exported as a degree-25 C0 B-spline within this distance\n"
                "    (``polarcad.occt.edges.lean_curve``), and the result is a ``Reduced(value, bound, curve)``: the\n"
                "    edge, the certified bound on the distance to ``curve``, the curve exported (bound 0.0 at degree <= 25).",
            ),
        ),
        returns=("{edge}", "An edge that passes ``BRepCheck_Analyzer``; a closed curve gets one vertex."),
        raises=(
            ("DegreeLimitError", "Degree above 25, OCCT's limit, without ``degree_tolerance``."),
            ("DegenerateCurveError", "Degree 0, all control points equal, or ends that differ by less than Precision::Confusion."),
            ("InvalidCurveError", "Dimension above 3."),
            ("UnsupportedCurveError", "``curve`` is not a polarcad curve."),
        ),
        see_also="polarcad.occt.edges.to_topods_edge : The same edge as a ``TopoDS_Edge``.",
        example=(
            ">>> import polarcad\n"
            ">>> from {module} import to_edge\n"
            ">>> edge = to_edge(polarcad.BezierCurve([[0, 0], [1, 2], [2, 0]]).segment(0.25, 0.75))\n"
            ">>> {kind:edge}, {start:edge}\n"
            "('BEZIER', (0.5, 0.75, 0.0))"
        ),
    ),
    Operation(
        name="from_edge",
        signature=FromEdge,
        occt=OcctFunction("polarcad.occt.convert.from_occt"),
        build=_from_edge,
        summary="The polarcad curve of an edge, restricted exactly to the edge's range.",
        description=(
            "An edge on [f, l] gives the exact piece of its curve over the native parameters\n"
            "[f, l]: a Bezier curve's ``segment(f, l)``, a B-spline's piece on [f, l], a line or\n"
            "conic as its exact rational form (see :mod:`polarcad.occt.convert`). The edge's\n"
            "location is applied; its orientation is not (the curve runs as its geometry does)."
        ),
        parameters=(("edge", "{edge}", _ANY_EDGE),),
        returns=("BezierCurve or BSplineCurve", "The float64 curve of the edge's range."),
        raises=(_NOT_AN_EDGE, _BAD_CURVE, ("DegenerateCurveError", "The edge is degenerated (a point in 3D).")),
        see_also="polarcad.occt.convert.from_occt : The same for OCCT curves and ``TopoDS_Edge``.",
        example=(
            ">>> {setup}\n"
            ">>> from {module} import from_edge\n"
            ">>> curve = from_edge({bezier})\n"
            ">>> curve.degree, curve.points[1].tolist()\n"
            "(2, [1.0, 2.0, 0.0])"
        ),
    ),
    Operation(
        name="trim",
        signature=Trim,
        occt=OcctFunction("polarcad.occt.edges.trim_edge"),
        build=_trim,
        summary="ONE edge: the exact piece of the edge's curve over its native parameters [a, b].",
        description=(
            "The parameters are those of the untrimmed curve under the edge, whatever the edge's\n"
            "own range (a Bezier curve's are [0, 1], a circle's are angles); a > b gives the\n"
            "reversed piece. Bezier, B-spline, line, circle, ellipse, parabola and hyperbola\n"
            "edges all work (a conic becomes its exact rational form: see\n"
            ":mod:`polarcad.occt.convert` for how its parameter maps); Bezier pieces\n"
            "extrapolate freely, a B-spline only with ``extrapolate=True``. The result\n"
            "is untrimmed: its curve is the piece itself."
        ),
        parameters=(
            ("edge", "{edge}", _ANY_EDGE),
            ("a", "float", "Start of the piece, in the parameter of the edge's untrimmed curve."),
            ("b", "float", "End of the piece; ``a > b`` gives the reversed piece, ``a == b`` is refused."),
            ("extrapolate", "bool, optional", "Let a B-spline's piece reach outside its domain. Defaults to False."),
        ),
        returns=("{edge}", "An untrimmed edge whose curve is the piece itself."),
        raises=(
            ("InvalidParameterError", "a or b not finite, a == b, a B-spline's piece outside its domain, a closed conic's over one turn."),
            _NOT_AN_EDGE,
            ("InvalidCurveError", "NaN or infinite poles, weights or knots, or a rational piece whose weight function vanishes on [a, b]."),
        ),
        see_also="polarcad.occt.edges.trim_edge : The same for OCCT curves and ``TopoDS_Edge``.",
        example=(
            ">>> {setup}\n"
            ">>> from {module} import trim\n"
            ">>> piece = trim({bezier}, 0.5, 0.0)\n"
            ">>> {start:piece}, {end:piece}\n"
            "((1.0, 1.0, 0.0), (0.0, 0.0, 0.0))"
        ),
    ),
    Operation(
        name="bezier_edges",
        signature=BezierEdges,
        occt=OcctFunction("polarcad.occt.edges.bezier_edges"),
        build=_bezier_edges,
        summary="Exact Bezier edges covering the edge's range, in order, joins bitwise equal (any curve kind).",
        description=(
            "The edge's curve on its range (:func:`from_edge`) is cut at its knots into Bezier\n"
            "pieces, each on [0, 1]; consecutive edges share their join vertex."
        ),
        parameters=(("edge", "{edge}", _ANY_EDGE),),
        returns=("list of {edge}", "One Bezier edge per knot span of the edge's range (one for a Bezier edge)."),
        raises=(_NOT_AN_EDGE, _BAD_CURVE),
        see_also="polarcad.occt.edges.bezier_edges : The same as ``TopoDS_Edge`` objects.",
        example=(
            ">>> import polarcad\n"
            ">>> from {module} import bezier_edges, to_edge\n"
            ">>> spline = polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1])\n"
            ">>> [{kind:piece} for piece in bezier_edges(to_edge(spline))]\n"
            "['BEZIER', 'BEZIER']"
        ),
    ),
)
