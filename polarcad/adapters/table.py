"""The ONE table of the adapters' operations: what each takes, which occt function works, what it gives.

Every stack module (:mod:`polarcad.build123d`, :mod:`polarcad.cadquery`) has the
same five functions, made by :func:`polarcad.adapters.generate` from
:data:`OPERATIONS`; a row holds

- the signature, as a ``Protocol`` generic in the stack's edge type ``E``
  (stack modules annotate their functions with it, so a type checker sees
  ``trim: Trim[build123d.Edge]`` with every parameter's name and default);
- the :mod:`polarcad.occt` function that does the work, imported at its first
  call (the table imports no OCP and no framework);
- the body, given the stack: unwrap the stack's edge, call occt, wrap the result;
- the NumPy-style docstring with ``{edge}`` (the stack's edge class),
  ``{module}`` and ``{by}`` (the stack's default convention) in it, and one
  example written with the stack's idioms (:class:`polarcad.adapters.Examples`:
  ``{kind:piece}`` is the stack's way to ask the edge ``piece`` for its curve kind).

The adapters speak as the framework does: ``from_edge``, ``edge_curve``,
``trim`` and ``bezier_edges`` follow the edge's orientation (``oriented=True``:
the curve runs from the edge's start point to its end point as the framework
shows them; ``oriented=False``: the raw OCCT curve); ``trim(edge, start, end)``
takes positions in the framework's own convention by default (the stack's
``trim_by``: build123d's ``Edge.trim`` takes fractions of the arc length,
CadQuery's native parameters) or the one ``by=`` names (:data:`BY`), refuses
positions off the edge unless ``extrapolate=True``, and keeps a line or conic
its own kind (``keep_kind=True``).

>>> [operation.name for operation in OPERATIONS]
['to_edge', 'from_edge', 'edge_curve', 'trim', 'bezier_edges']
>>> OPERATIONS[3].occt.path
'polarcad.occt.edges.trim_edge'
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol, TypeVar, cast, overload

from polarcad.adapters.stack import BY, By, Stack
from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.core.reduce import Reduced
from polarcad.errors import InvalidParameterError

if TYPE_CHECKING:
    from polarcad.occt.positions import EdgeCurve

__all__ = [
    "OPERATIONS", "BezierEdges", "EdgeCurveOf", "FromEdge", "OcctFunction", "Operation", "Position", "StackDefault",
    "ToEdge", "Trim", "TrimByMode",
]  # fmt: skip

E = TypeVar("E")
E_co = TypeVar("E_co", covariant=True)
E_contra = TypeVar("E_contra", contravariant=True)

Position = float | Iterable[float]
"""A place on an edge: a number in the convention ``by``, or a point (a sequence of 2 or 3 numbers, a framework vector)."""


class ToEdge(Protocol[E_co]):
    """``to_edge(curve, *, degree_tolerance=None)`` of a stack whose edges are ``E_co`` (a ``Reduced[E_co]`` with the option)."""

    @overload
    def __call__(self, curve: BezierCurve | BSplineCurve, *, degree_tolerance: None = None) -> E_co: ...
    @overload
    def __call__(self, curve: BezierCurve | BSplineCurve, *, degree_tolerance: float) -> Reduced[E_co]: ...
    def __call__(self, curve: BezierCurve | BSplineCurve, *, degree_tolerance: float | None = None) -> E_co | Reduced[E_co]:
        """The operation's parameters, named and typed as the stack module's function has them."""


class FromEdge(Protocol[E_contra]):
    """``from_edge(edge, *, oriented=True)`` of a stack whose edges are ``E_contra``."""

    def __call__(self, edge: E_contra, *, oriented: bool = True) -> BezierCurve | BSplineCurve:
        """The operation's parameters, named and typed as the stack module's function has them."""


class EdgeCurveOf(Protocol[E_contra]):
    """``edge_curve(edge, *, oriented=True)`` of a stack whose edges are ``E_contra``."""

    def __call__(self, edge: E_contra, *, oriented: bool = True) -> EdgeCurve:
        """The operation's parameters, named and typed as the stack module's function has them."""


class Trim(Protocol[E]):
    """``trim(edge, start, end, *, by=<the stack's trim_by>, extrapolate=False, keep_kind=True)`` of a stack whose edges are ``E``."""

    def __call__(
        self, edge: E, start: Position, end: Position, *, by: By = "parameter", extrapolate: bool = False, keep_kind: bool = True
    ) -> E:
        """The operation's parameters, named and typed as the stack module's function has them (``by``'s default: the stack's)."""


class TrimByMode(Protocol[E]):
    """:class:`Trim` of a stack with ``modes`` (its own names of conventions): ``mode=`` too, instead of ``by``."""

    def __call__(
        self, edge: E, start: Position, end: Position, *, by: By = "parameter", mode: str | None = None,
        extrapolate: bool = False, keep_kind: bool = True,
    ) -> E:  # fmt: skip
        """The operation's parameters, named and typed as the stack module's function has them (``by``'s default: the stack's)."""


class BezierEdges(Protocol[E]):
    """``bezier_edges(edge, *, oriented=True)`` of a stack whose edges are ``E``."""

    def __call__(self, edge: E, *, oriented: bool = True) -> list[E]:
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


class StackDefault(str):
    """A stack's default of a parameter (``trim``'s ``by``): equal to its string, told apart from it given explicitly.

    ``mode=`` with ``by=`` is refused; ``by`` left at its default is not ``by`` given.

    >>> default = StackDefault("parameter")
    >>> default == "parameter", default is StackDefault("parameter"), repr(default)
    (True, False, "'parameter'")
    """

    __slots__ = ()


@dataclass(frozen=True)
class Operation:
    """One row of the table (see the module docstring).

    ``parameters`` are (name, type, description), ``returns`` is (type,
    description), ``raises`` are (error, when); every text may name
    ``{edge}``, ``{module}``, ``{by}``, ``{modes}`` and ``{mode_error}``, the
    example also the stack's idioms. A parameter named in ``stack_defaults``
    takes its default from the stack (the body's), not from ``signature``;
    ``mode_signature`` is the signature of a stack with ``modes``;
    ``stack_note`` names the :class:`~polarcad.adapters.Stack` field whose text
    the Notes add (``trim_differs``).
    """

    name: str
    signature: type
    occt: OcctFunction
    build: Callable[[Any, OcctFunction], Callable[..., Any]]  # given the stack (a Stack, or a FaceStack for the face rows)
    summary: str
    description: str
    parameters: tuple[tuple[str, str, str], ...]
    returns: tuple[str, str]
    raises: tuple[tuple[str, str], ...]
    see_also: str
    example: str
    stack_defaults: tuple[str, ...] = ()
    mode_signature: type | None = None
    stack_note: str = ""


def _to_edge(stack: Stack[E], work: OcctFunction) -> ToEdge[E]:
    def to_edge(curve: BezierCurve | BSplineCurve, *, degree_tolerance: float | None = None) -> Any:
        if degree_tolerance is None:
            return stack.wrap(work(curve))
        made: Reduced[Any] = work(curve, degree_tolerance=degree_tolerance)
        return made._replace(value=stack.wrap(made.value))

    return to_edge


def _from_edge(stack: Stack[E], work: OcctFunction) -> FromEdge[E]:
    def from_edge(edge: E, *, oriented: bool = True) -> BezierCurve | BSplineCurve:
        curve: BezierCurve | BSplineCurve = work(stack.shape_of(edge), oriented=oriented)
        return curve

    return from_edge


def _edge_curve(stack: Stack[E], work: OcctFunction) -> EdgeCurveOf[E]:
    def edge_curve(edge: E, *, oriented: bool = True) -> EdgeCurve:
        found: EdgeCurve = work(stack.shape_of(edge), oriented=oriented)
        return found

    return edge_curve


_NATIVE_PARAMETERS = OcctFunction("polarcad.occt.positions.native_parameters")


def _check_by(by: Any, stack: Stack[Any], mode: str | None, default: StackDefault) -> By:
    """The convention ``by`` names (or ``mode``, a stack's own name of one), or a clear error."""
    if mode is not None:
        if mode not in stack.modes:
            names = " or ".join(repr(name) for name in stack.modes)
            raise InvalidParameterError(f"mode is {names} (the framework's own names of conventions), got {mode!r}")
        if by is not default:
            raise InvalidParameterError(f"give by= or mode=, not both: got by={by!r} and mode={mode!r}")
        return stack.modes[mode]
    if by not in BY:
        raise InvalidParameterError(f"by is one of {', '.join(map(repr, BY))}, got {by!r}")
    return cast(By, str(by))


def _trim(stack: Stack[E], work: OcctFunction) -> Callable[..., E]:
    default = StackDefault(stack.trim_by)
    stack_by = cast(By, default)  # a By to a type checker; `is default` tells it from an explicit by= at run time

    def cut(edge: E, start: Position, end: Position, by: By, extrapolate: bool, keep_kind: bool) -> E:
        shape = stack.shape_of(edge)
        a, b = _NATIVE_PARAMETERS(shape, start, end, by=by, extrapolate=extrapolate, oriented=True)  # points: duck-typed there
        return stack.wrap(work(shape, a, b, extrapolate=extrapolate, keep_kind=keep_kind))

    def trim(edge: E, start: Position, end: Position, *, by: By = stack_by, extrapolate: bool = False, keep_kind: bool = True) -> E:
        return cut(edge, start, end, _check_by(by, stack, None, default), extrapolate, keep_kind)

    def trim_by_mode(
        edge: E, start: Position, end: Position, *, by: By = stack_by, mode: str | None = None,
        extrapolate: bool = False, keep_kind: bool = True,
    ) -> E:  # fmt: skip
        return cut(edge, start, end, _check_by(by, stack, mode, default), extrapolate, keep_kind)

    return trim_by_mode if stack.modes else trim


def _bezier_edges(stack: Stack[E], work: OcctFunction) -> BezierEdges[E]:
    def bezier_edges(edge: E, *, oriented: bool = True) -> list[E]:
        return [stack.wrap(piece) for piece in work(stack.shape_of(edge), oriented=oriented)]

    return bezier_edges


_NOT_AN_EDGE = ("UnsupportedCurveError", "``edge`` is not a ``{edge}``, or its curve is of a kind polarcad does not convert (offset, ...).")
_BAD_CURVE = ("InvalidCurveError", "NaN or infinite poles, weights or knots, or non-positive weights.")
_ANY_EDGE = "An edge of a Bezier, B-spline (periodic too), line, circle, ellipse, parabola or hyperbola curve."
_ORIENTED = (
    "oriented",
    "bool, optional",
    "True (default): the curve runs as the edge does, from its start point to its end point as {edge} shows\n"
    "    them (reversed for an edge whose orientation is ``TopAbs_REVERSED``); False: as its OCCT curve runs.",
)
_POSITION = "float or point"
_BY_MEANING = (
    "How ``start`` and ``end`` are measured (:data:`polarcad.occt.positions.BY`): ``'parameter'`` the native\n"
    "    parameter of the edge's curve, ``'normalized'`` 0 to 1 over its parameter range, ``'length'`` the arc length,\n"
    "    ``'fraction'`` the fraction of the arc length, ``'point'`` a point on the edge; positions along the edge\n"
    "    are measured from its start point (its orientation applied). Defaults to ``{by}`` (what {edge}.trim takes)."
)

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
        summary="The polarcad curve of an edge, restricted exactly to the edge's range, running as the edge does.",
        description=(
            "An edge on [f, l] gives the exact piece of its curve over the native parameters\n"
            "[f, l]: a Bezier curve's ``segment(f, l)``, a B-spline's piece on [f, l], a line or\n"
            "conic as its exact rational form (see :mod:`polarcad.occt.convert`; :func:`edge_curve`\n"
            "gives the map of its parameter to the native one). The edge's location is applied,\n"
            "and its orientation: the curve starts at the edge's start point (``oriented=False``:\n"
            "at the start of its OCCT curve's range), so the curves of a wire's edges in order chain\n"
            "end to start."
        ),
        parameters=(("edge", "{edge}", _ANY_EDGE), _ORIENTED),
        returns=("BezierCurve or BSplineCurve", "The float64 curve of the edge's range."),
        raises=(_NOT_AN_EDGE, _BAD_CURVE, ("DegenerateCurveError", "The edge is degenerated (a point in 3D).")),
        see_also="polarcad.occt.convert.from_occt : The same for OCCT curves and ``TopoDS_Edge`` (raw by default).",
        example=(
            ">>> {setup}\n"
            ">>> from {module} import from_edge\n"
            ">>> edge = {bezier}\n"
            ">>> from_edge(edge).points[0].tolist(), from_edge({reversed:edge}).points[0].tolist()\n"
            "([0.0, 0.0, 0.0], [2.0, 0.0, 0.0])\n"
            ">>> from_edge({reversed:edge}, oriented=False).points[0].tolist()  # the raw curve\n"
            "[0.0, 0.0, 0.0]"
        ),
    ),
    Operation(
        name="edge_curve",
        signature=EdgeCurveOf,
        occt=OcctFunction("polarcad.occt.positions.edge_curve"),
        build=_edge_curve,
        summary="The exact curve of an edge (:func:`from_edge`) and the exact map of its parameter to the edge's native one.",
        description=(
            "``.curve`` is :func:`from_edge`'s curve; ``.map`` (a\n"
            ":class:`polarcad.occt.positions.ParameterMap`) converts both ways, ``to_curve(u)`` and\n"
            "``to_native(t)``: affine for Bezier curves, lines and parabolas, the identity for\n"
            "B-splines, and for circles and ellipses (hyperbolas: tanh) exactly\n"
            "tan((u - m) / 2) = tan(h / 2) (2 s - 1) on each rational piece of native half-width h and\n"
            "middle m; ``.at_native(u)`` evaluates the curve at native parameters (an angle on a circle)."
        ),
        parameters=(("edge", "{edge}", _ANY_EDGE), _ORIENTED),
        returns=("polarcad.occt.positions.EdgeCurve", "``(curve, map)``, with ``at_native(u)``."),
        raises=(_NOT_AN_EDGE, _BAD_CURVE, ("DegenerateCurveError", "The edge is degenerated (a point in 3D).")),
        see_also="polarcad.occt.positions.edge_curve : The same for OCCT curves and ``TopoDS_Edge`` (raw by default).",
        example=(
            ">>> import math\n"
            ">>> {setup}\n"
            ">>> from {module} import edge_curve\n"
            ">>> arc = edge_curve({circle})\n"
            ">>> arc.map.kind, arc.curve.degree\n"
            "('circular', 2)\n"
            ">>> [round(float(x), 12) for x in arc.at_native(math.pi / 6)]  # the point at 30 degrees\n"
            "[2.598076211353, 1.5, 0.0]"
        ),
    ),
    Operation(
        name="trim",
        signature=Trim,
        occt=OcctFunction("polarcad.occt.edges.trim_edge"),
        build=_trim,
        summary="ONE exact edge: the piece of the edge from ``start`` to ``end``, positions in {edge}.trim's convention by default.",
        description=(
            "``start`` and ``end`` are measured as ``by`` says, by default as {edge}.trim measures\n"
            "them (``by={by}``); a point is a point whatever ``by``. The piece starts at ``start``\n"
            "(``start`` after ``end`` along the edge gives the reversed piece) and is exact: a\n"
            "line, circle, ellipse, parabola or hyperbola stays its own kind over the new range\n"
            "(``keep_kind=True``: radius, centre and circle selectors work), any other curve is the\n"
            "exact polynomial or rational piece. A position off the edge is an error naming the\n"
            "edge's range unless ``extrapolate=True``; a closed periodic edge (a whole circle, a\n"
            "periodic B-spline) wraps across its seam instead (at most one period)."
        ),
        parameters=(
            ("edge", "{edge}", _ANY_EDGE),
            ("start", _POSITION, "Where the piece starts: a number in the convention ``by``, or a point (2 or 3 numbers, a vector)."),
            ("end", _POSITION, "Where the piece ends; ``start`` == ``end`` is refused."),
            ("by", "{{'parameter', 'normalized', 'length', 'fraction', 'point'}}, optional", _BY_MEANING),
            ("mode", "str, optional", "The framework's own name of a convention, instead of ``by``: {modes}."),
            (
                "extrapolate",
                "bool, optional",
                "Let positions off the edge extend its curve: a line or circle in any convention, other curves by\n"
                "    ``'parameter'`` or ``'normalized'`` only (no arc length is measured past their ends). Defaults to False.",
            ),
            (
                "keep_kind",
                "bool, optional",
                "True (default): a line or conic edge stays its kind over the new range; False: the exact\n"
                "    polynomial or rational piece (a conic as a rational B-spline).",
            ),
        ),
        returns=("{edge}", "One edge running from ``start`` to ``end`` (FORWARD)."),
        raises=(
            (
                "InvalidParameterError",
                "A position off the edge without ``extrapolate`` (the message names the range in ``by``'s units),\n"
                "    a point not on the edge, ``start`` == ``end``, a value that is not finite, an unknown ``by``{mode_error}.",
            ),
            _NOT_AN_EDGE,
            ("InvalidCurveError", "NaN or infinite poles, weights or knots, or a rational piece whose weight function vanishes."),
        ),
        see_also=(
            "polarcad.occt.edges.trim_edge : The same for ``TopoDS_Edge``, in native parameters.\n"
            "polarcad.occt.positions.native_parameters : Positions in any convention to native parameters."
        ),
        example=(
            ">>> {setup}\n"
            ">>> from {module} import trim\n"
            ">>> line = {line}\n"
            ">>> piece = trim(line, {middle})  # by={by}, what {edge}.trim takes\n"
            ">>> {start:piece}, {end:piece}\n"
            "((2.5, 0.0, 0.0), (7.5, 0.0, 0.0))\n"
            ">>> back = trim({reversed:line}, 0.25, 0.5, by='fraction')  # the reversed edge starts at x = 10\n"
            ">>> {start:back}, {end:back}\n"
            "((7.5, 0.0, 0.0), (5.0, 0.0, 0.0))\n"
            ">>> arc = trim({circle}, 0.0, 0.25, by='fraction')  # a circle stays a circle\n"
            ">>> {kind:arc}, {radius:arc}\n"
            "('CIRCLE', 3.0)\n"
            ">>> trim(line, 0.5, 1.25, by='fraction')  # doctest: +ELLIPSIS\n"
            "Traceback (most recent call last):\n"
            "...\n"
            "polarcad.errors.InvalidParameterError: end 1.25 lies outside the edge's range [0.0, 1.0] (by='fraction', ...);\n"
            "pass extrapolate=True ..."
        ),
        stack_defaults=("by",),
        mode_signature=TrimByMode,
        stack_note="trim_differs",
    ),
    Operation(
        name="bezier_edges",
        signature=BezierEdges,
        occt=OcctFunction("polarcad.occt.edges.bezier_edges"),
        build=_bezier_edges,
        summary="Exact Bezier edges covering the edge's range in the edge's direction, joins bitwise equal (any curve kind).",
        description=(
            "The edge's curve on its range (:func:`from_edge`, with the same ``oriented``) is cut\n"
            "at its knots into Bezier pieces, each on [0, 1], in order from the edge's start point\n"
            "to its end point; consecutive edges share their join vertex."
        ),
        parameters=(("edge", "{edge}", _ANY_EDGE), _ORIENTED),
        returns=("list of {edge}", "One Bezier edge per knot span of the edge's range (one for a Bezier edge)."),
        raises=(_NOT_AN_EDGE, _BAD_CURVE),
        see_also="polarcad.occt.edges.bezier_edges : The same as ``TopoDS_Edge`` objects (raw by default).",
        example=(
            ">>> import polarcad\n"
            ">>> from {module} import bezier_edges, to_edge\n"
            ">>> spline = polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1])\n"
            ">>> edge = to_edge(spline)\n"
            ">>> [{kind:piece} for piece in bezier_edges(edge)]\n"
            "['BEZIER', 'BEZIER']\n"
            ">>> backwards = bezier_edges({reversed:edge})\n"
            ">>> {start:backwards[0]}, {end:backwards[-1]}\n"
            "((4.0, 0.0, 0.0), (0.0, 0.0, 0.0))"
        ),
    ),
)
