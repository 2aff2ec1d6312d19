"""What the generator needs to know of a CAD stack: its edge type, how it wraps a ``TopoDS_Edge``, its idioms.

A stack module (:mod:`polarcad.build123d`, :mod:`polarcad.cadquery`) imports its
framework, describes it in one :class:`Stack` and hands that to
:func:`polarcad.adapters.generate`. Nothing here imports a framework or OCP.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Generic, TypeVar

from polarcad.errors import MissingDependencyError, UnsupportedCurveError

if TYPE_CHECKING:
    from OCP.TopoDS import TopoDS_Edge

__all__ = ["Examples", "Stack", "missing_stack"]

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
    """

    setup: str
    bezier: str
    kind: str
    start: str
    end: str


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
    """

    module: str
    edge_type: type[E]
    edge_name: str
    extra: str
    wrap: Callable[[TopoDS_Edge], E]
    unwrap: Callable[[E], TopoDS_Edge]
    examples: Examples

    def shape_of(self, edge: object) -> TopoDS_Edge:
        """The ``TopoDS_Edge`` of one of the stack's edges, or a clear error for anything else.

        Examples
        --------
        >>> stack = Stack("toy", dict, "toy.Edge", "toy", dict, lambda edge: edge["shape"], Examples("", "", "", "", ""))
        >>> stack.shape_of({"shape": "the TopoDS_Edge"})
        'the TopoDS_Edge'
        >>> stack.shape_of("edge")
        Traceback (most recent call last):
        ...
        polarcad.errors.UnsupportedCurveError: expected a toy.Edge, got str
        """
        if not isinstance(edge, self.edge_type):
            raise UnsupportedCurveError(f"expected a {self.edge_name}, got {type(edge).__name__}")
        return self.unwrap(edge)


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
