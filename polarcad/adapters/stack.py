"""What the generator needs to know of a CAD stack: its edge type, how it wraps a ``TopoDS_Edge``, its conventions, its idioms.

A stack module (:mod:`polarcad.build123d`, :mod:`polarcad.cadquery`) imports its
framework, describes it in one :class:`Stack` and hands that to
:func:`polarcad.adapters.generate`. Nothing here imports a framework or OCP.

The conventions are the framework's own: ``trim_by`` is what its ``Edge.trim``
takes (build123d: ``"fraction"`` of the arc length; CadQuery: native
``"parameter"``), the default of the generated ``trim``; ``modes`` are the
framework's other names for conventions (CadQuery's ``positionAt(mode=...)``),
which the generated ``trim`` then also takes as ``mode=``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Generic, TypeVar

from polarcad.core.types import BY, By
from polarcad.errors import InvalidParameterError, MissingDependencyError, UnsupportedCurveError

if TYPE_CHECKING:
    from OCP.TopoDS import TopoDS_Edge

__all__ = ["BY", "By", "Examples", "Stack", "missing_stack", "unwrapped"]

E = TypeVar("E")



@dataclass(frozen=True)
class Examples:
    """How a stack's own idiom reads in a docstring example (the same examples in every stack).

    Parameters
    ----------
    setup : str
        The import line the examples need, e.g. ``"from build123d import Edge"``.
    bezier : str
        An expression giving the stack's edge of the Bezier curve with control points (0, 0), (1, 2), (2, 0).
    kind : str
        A template (``{}`` is the edge) giving the edge's curve kind as a string, e.g. ``'BEZIER'``.
    start, end : str
        Templates (``{}`` is the edge) giving the edge's start and end point as a tuple of three floats.
    line : str
        An expression giving the stack's edge of the line from (0, 0, 0) to (10, 0, 0).
    circle : str
        An expression giving the stack's edge of the whole circle of radius 3 about the origin in the XY plane,
        starting at (3, 0, 0) (native parameter: the angle).
    reversed : str
        A template (``{}`` is the edge) giving the same edge with its orientation reversed.
    radius : str
        A template (``{}`` is the edge) giving a circle edge's radius as a float.
    middle : str
        The stack's default-convention positions, written ``start, end``, of the middle half of :attr:`line`
        (from x = 2.5 to x = 7.5): ``"0.25, 0.75"`` for fractions, ``"2.5, 7.5"`` for native parameters.
    """

    setup: str
    bezier: str
    kind: str
    start: str
    end: str
    line: str
    circle: str
    reversed: str
    radius: str
    middle: str


@dataclass(frozen=True)
class Stack(Generic[E]):
    """A CAD stack as the adapter generator sees it.

    Parameters
    ----------
    module : str
        The adapter module's name (``"polarcad.build123d"``): the generated functions' ``__module__``.
    edge_type : type
        The stack's edge class (``build123d.Edge``, ``cadquery.Edge``).
    edge_name : str
        How docstrings and error messages name that class (``"build123d.Edge"``).
    extra : str
        polarcad's extra that installs the stack (``pip install ".[build123d]"`` in a clone of polarcad), for the docstrings.
    wrap : callable
        A ``TopoDS_Edge`` into the stack's edge.
    unwrap : callable
        The stack's edge to its ``TopoDS_Edge`` (only ever given an instance of ``edge_type``).
    examples : Examples
        The stack's idioms for the docstring examples.
    trim_by : {"parameter", "normalized", "length", "fraction", "point"}
        What the framework's own ``Edge.trim`` takes (:data:`BY`): the default ``by`` of the generated ``trim``.
    modes : mapping of str to str, optional
        The framework's own names of conventions, each to its ``by`` (CadQuery's ``positionAt``:
        ``{"parameter": "parameter", "length": "fraction"}``); when given, the generated ``trim`` also takes
        ``mode=`` (one of these names, instead of ``by``). Defaults to none.
    """

    module: str
    edge_type: type[E]
    edge_name: str
    extra: str
    wrap: Callable[[TopoDS_Edge], E]
    unwrap: Callable[[E], TopoDS_Edge]
    examples: Examples
    trim_by: By
    modes: Mapping[str, By] = field(default_factory=dict)
    trim_differs: str = ""

    def __post_init__(self) -> None:
        named = {"trim_by": self.trim_by} | {f"modes[{mode!r}]": by for mode, by in self.modes.items()}
        for name, by in named.items():
            if by not in BY:
                raise InvalidParameterError(f"a stack's {name} is one of {', '.join(map(repr, BY))}, got {by!r}")

    def shape_of(self, edge: object) -> TopoDS_Edge:
        """The ``TopoDS_Edge`` of one of the stack's edges, or a clear error for anything else.

        Examples
        --------
        >>> stack = Stack("toy", dict, "toy.Edge", "toy", dict, lambda edge: edge["shape"], Examples(*"abcdefghij"), "parameter")
        >>> stack.shape_of({"shape": "the TopoDS_Edge"})
        'the TopoDS_Edge'
        >>> stack.shape_of("edge")
        Traceback (most recent call last):
        ...
        polarcad.errors.UnsupportedCurveError: expected a toy.Edge, got str
        """
        return unwrapped(edge, self.edge_type, self.edge_name, self.unwrap)


def unwrapped(obj: object, expected: type, name: str, unwrap: Callable[[Any], Any]) -> Any:
    """``unwrap(obj)`` for an ``expected`` (a stack's edge or face class, called ``name``), else a clear error.

    The check behind ``Stack.shape_of`` and ``FaceStack.shape_of``.

    >>> unwrapped({"shape": 1}, dict, "toy.Edge", lambda edge: edge["shape"])
    1
    >>> unwrapped(None, dict, "toy.Face", len)
    Traceback (most recent call last):
    ...
    polarcad.errors.UnsupportedCurveError: expected a toy.Face, got NoneType
    """
    if not isinstance(obj, expected):
        raise UnsupportedCurveError(f"expected a {name}, got {type(obj).__name__}")
    return unwrap(obj)


def missing_stack(module: str, package: str, extra: str) -> MissingDependencyError:
    """The error a stack module raises when its framework is not installed, naming the extra to install.

    Parameters
    ----------
    module : str
        The adapter module (``"polarcad.cadquery"``).
    package : str
        The framework as its users name it (``"CadQuery"``).
    extra : str
        polarcad's extra that installs it (``"cadquery"``).

    Returns
    -------
    MissingDependencyError
        To be raised ``from None`` in the module's ``except ImportError``.

    Examples
    --------
    >>> print(missing_stack("polarcad.cadquery", "CadQuery", "cadquery"))
    polarcad.cadquery needs CadQuery: in a clone of polarcad, pip install ".[cadquery]"
    """
    return MissingDependencyError(f'{module} needs {package}: in a clone of polarcad, pip install ".[{extra}]"')
