"""The generator: one stack's adapter functions, made from the table of operations.

Each generated function is a real function with its own ``__name__``,
``__qualname__``, ``__module__`` (the stack module's), ``__doc__`` (the table's
NumPy-style template in the stack's words, with an example in its idiom),
``__signature__`` and ``__annotations__`` (the table's ``Protocol`` with the
stack's edge class in place of ``E``). doctest takes a function for one of
the module's own by its ``__module__``, so ``--doctest-modules`` runs each stack
module's generated examples.
"""

from __future__ import annotations

import functools
import inspect
import operator
import string
import types
import typing
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, Generic, TypeVar, cast

from polarcad.adapters.stack import Examples, Stack
from polarcad.adapters.table import OPERATIONS, BezierEdges, EdgeCurveOf, FromEdge, OcctFunction, Operation, ToEdge, Trim, TrimByMode
from polarcad.core.bezier import BezierCurve
from polarcad.errors import UnsupportedOperationError

__all__ = ["Adapter", "Binding", "finish", "generate", "render", "signature_of"]

E = TypeVar("E")

_SEGMENT_EDGE = OcctFunction("polarcad.occt.edges.segment_edge")
_NOTE = (
    "Needs ``pip install \".[{extra}]\"`` (in a clone of polarcad). Made from the one table of operations\n"
    "(:mod:`{table}`) that makes this function for every CAD stack."
)


@dataclass(frozen=True)
class Adapter(Generic[E]):
    """The functions :func:`generate` made for one stack."""

    stack: Stack[E]
    to_edge: ToEdge[E]
    from_edge: FromEdge[E]
    edge_curve: EdgeCurveOf[E]
    trim: Trim[E]
    bezier_edges: BezierEdges[E]

    def trim_by_mode(self) -> TrimByMode[E]:
        """:attr:`trim` of a stack with ``modes``, typed with its ``mode=`` parameter.

        Examples
        --------
        >>> from polarcad.adapters import Examples, Stack, generate
        >>> made = generate(Stack("toy", object, "toy.Edge", "toy", object, id, Examples(*"abcdefghij"), "parameter"))
        >>> made.trim_by_mode()
        Traceback (most recent call last):
        ...
        polarcad.errors.UnsupportedOperationError: the stack toy has no modes: its trim takes by= only
        """
        if not self.stack.modes:
            raise UnsupportedOperationError(f"the stack {self.stack.module} has no modes: its trim takes by= only")
        return cast(TrimByMode[E], self.trim)

    def bezier_segment(self, points: Sequence[Sequence[float]], a: float, b: float, weights: Sequence[float] | None = None) -> E:
        """The stack's edge of the piece [a, b] of a Bezier curve, reparametrized to [0, 1].

        The stacks' own idioms (build123d's ``BezierSegment``, CadQuery's
        ``Workplane.bezier_segment``) build on this: the curve with these
        control points (and weights: rational) is cut through its polar form,
        a > b reversed, outside [0, 1] extrapolated
        (:func:`polarcad.occt.edges.segment_edge`).

        Examples
        --------
        >>> from polarcad.adapters import Examples, Stack, generate
        >>> made = generate(Stack("toy", object, "toy.Edge", "toy", object, id, Examples(*"abcdefghij"), "parameter"))
        >>> made.bezier_segment([(0, 0), (float("nan"), 1)], 0.25, 0.75)  # checked before OCCT sees it
        Traceback (most recent call last):
        ...
        polarcad.errors.InvalidCurveError: control points must be finite, got nan at index (1, 0)
        """
        return self.stack.wrap(_SEGMENT_EDGE(BezierCurve(points, weights), a, b))


class _Idioms(string.Formatter):
    """``{kind:piece}`` is the stack's ``kind`` template applied to the name ``piece``; ``{edge}`` plain text."""

    def format_field(self, value: Any, format_spec: str) -> str:
        return str(value).format(format_spec) if format_spec else str(value)


Binding = Callable[[TypeVar], type]
"""The stack's class for a type variable of the tables (the edge class for ``E``; the face class for ``F``)."""


def _bind(hint: Any, binding: Binding) -> Any:
    """A hint of the table with the stack's classes in place of its type variables."""
    if isinstance(hint, TypeVar):
        return binding(hint)
    origin, args = typing.get_origin(hint), typing.get_args(hint)
    if origin is list:
        return types.GenericAlias(list, (_bind(args[0], binding),))
    if origin in (typing.Union, types.UnionType):  # E | Reduced[E]: each member bound
        return functools.reduce(operator.or_, [_bind(arg, binding) for arg in args])
    if origin is not None and any(isinstance(arg, TypeVar) for arg in args):  # Reduced[E]
        return origin[tuple(_bind(arg, binding) for arg in args)]
    return hint


def _signature(protocol: type, binding: Binding, defaults: dict[str, Any]) -> inspect.Signature:
    """The signature a ``Protocol`` of the table describes, without ``self``, for one stack (``defaults``: the stack's)."""
    call = protocol.__call__
    hints = typing.get_type_hints(call, localns=_occt_names())
    parameters = list(inspect.signature(call).parameters.values())[1:]
    return inspect.Signature(
        [
            parameter.replace(annotation=_bind(hints[parameter.name], binding), default=defaults.get(parameter.name, parameter.default))
            for parameter in parameters
        ],
        return_annotation=_bind(hints["return"], binding),
    )


def _occt_names() -> dict[str, Any]:
    """The occt types the table's signatures name (``EdgeCurve``); ``Any`` without OCP (nothing can call the functions then)."""
    try:
        from polarcad.occt.positions import EdgeCurve
    except ImportError:
        return {"EdgeCurve": Any}
    return {"EdgeCurve": EdgeCurve}


def _words(stack: Stack[Any]) -> dict[str, str]:
    """What the table's texts may name of the stack, beside its idioms."""
    modes = " or ".join(f"``{mode!r}`` (``by={by!r}``)" for mode, by in stack.modes.items())
    return {
        "edge": stack.edge_name,
        "module": stack.module,
        "extra": stack.extra,
        "by": repr(stack.trim_by),
        "modes": modes + ";\n    giving both ``mode`` and ``by`` is an error",
        "mode_error": ", or both ``by`` and ``mode``" if stack.modes else "",
        "table": "polarcad.adapters.table",
    }


def _docstring(stack: Stack[Any], operation: Operation, signature: inspect.Signature) -> str:
    """The table's docstring template in the stack's words (NumPy sections, the example in its idiom)."""
    examples = stack.examples
    idioms = {name: getattr(examples, name) for name in Examples.__dataclass_fields__}
    note = getattr(stack, operation.stack_note) if operation.stack_note else ""
    return render(operation, signature, _words(stack) | idioms, note)


def render(operation: Operation, signature: inspect.Signature, words: dict[str, str], note: str = "") -> str:
    """A row's docstring template with ``words`` (the stack's names and idioms) filled in, NumPy sections in order.

    Examples
    --------
    >>> import inspect
    >>> from polarcad.adapters import OPERATIONS
    >>> words = {"edge": "toy.Edge", "module": "toy", "extra": "toy", "by": "'parameter'", "table": "toy.table"}
    >>> print(render(OPERATIONS[0], inspect.Signature(), words | dict.fromkeys("kind start".split(), "{}")).splitlines()[0])
    An exact, untrimmed ``toy.Edge`` of ``curve`` (vertices bitwise at Q_0 and Q_d).
    """

    def say(text: str) -> str:
        return _Idioms().format(text, **words)

    lines = [say(operation.summary), "", say(operation.description), "", "Parameters", "----------"]
    for name, kind, description in operation.parameters:
        if name in signature.parameters:
            lines += [f"{name} : {say(kind)}", f"    {say(description)}"]
    lines += ["", "Returns", "-------", say(operation.returns[0]), f"    {say(operation.returns[1])}", "", "Raises", "------"]
    for error, when in operation.raises:
        lines += [error, f"    {say(when)}"]
    notes = [say(_NOTE), *([say(note)] if note else [])]
    lines += ["", "See Also", "--------", operation.see_also, "", "Notes", "-----", "\n\n".join(notes)]
    lines += ["", "Examples", "--------", say(operation.example), ""]
    return "\n".join(lines)


def _function(stack: Stack[Any], operation: Operation) -> Callable[..., Any]:
    """One operation of the table as a function of the stack's module."""
    function = operation.build(stack, operation.occt)
    protocol = operation.mode_signature if stack.modes and operation.mode_signature is not None else operation.signature
    signature = signature_of(operation.name, function, protocol, lambda _: stack.edge_type, operation.stack_defaults)
    return finish(function, operation.name, stack.module, signature, _docstring(stack, operation, signature))


def signature_of(
    name: str, function: Callable[..., Any], protocol: type, binding: Binding, stack_defaults: Sequence[str] = ()
) -> inspect.Signature:
    """The protocol's signature for one stack, its defaults of ``stack_defaults`` the body's; a body that disagrees is an error.

    Examples
    --------
    >>> from polarcad.adapters import FromEdge
    >>> def from_edge(edge, *, oriented=True): ...
    >>> signature_of("from_edge", from_edge, FromEdge, lambda _: int)
    <Signature (edge: int, *, oriented: bool = True) -> polarcad.core.bezier.BezierCurve | polarcad.core.bspline.BSplineCurve>
    >>> signature_of("from_edge", lambda edge: None, FromEdge, lambda _: int)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    TypeError: the table's from_edge disagrees with itself: its body takes [('edge', ...)], its signature is (edge: int, ...
    """
    own = inspect.signature(function).parameters
    signature = _signature(protocol, binding, {name: own[name].default for name in stack_defaults if name in own})
    body = [(parameter.name, parameter.kind, parameter.default) for parameter in own.values()]
    if body != [(parameter.name, parameter.kind, parameter.default) for parameter in signature.parameters.values()]:
        raise TypeError(f"the table's {name} disagrees with itself: its body takes {body}, its signature is {signature}")
    return signature


def finish(function: Callable[..., Any], name: str, module: str, signature: inspect.Signature, doc: str) -> Callable[..., Any]:
    """``function`` as the stack module's own: its name, module, docstring, signature and annotations set.

    Examples
    --------
    >>> import inspect
    >>> made = finish(lambda x: x, "double", "toy", inspect.Signature(), "Twice.")
    >>> made.__name__, made.__module__, made.__doc__
    ('double', 'toy', 'Twice.')
    """
    function.__name__ = function.__qualname__ = name
    function.__module__ = module
    function.__doc__ = doc
    function.__signature__ = signature  # type: ignore[attr-defined]  # inspect reads it; typeshed does not declare it
    function.__annotations__ = {key: parameter.annotation for key, parameter in signature.parameters.items()}
    function.__annotations__["return"] = signature.return_annotation
    return function


def generate(stack: Stack[E]) -> Adapter[E]:
    """The adapter functions of one stack: every operation of the table, in the stack's words.

    Parameters
    ----------
    stack : Stack
        The stack's edge class, how it wraps and unwraps a ``TopoDS_Edge``, its idioms.

    Returns
    -------
    Adapter
        ``to_edge``, ``from_edge``, ``edge_curve``, ``trim`` and ``bezier_edges`` of the stack.

    Raises
    ------
    TypeError
        A row of the table whose body and signature disagree (a bug of the table).

    Examples
    --------
    A toy stack (no CAD package needed to make the functions; calling them needs OCP):

    >>> import inspect
    >>> from polarcad.adapters import Examples, Stack, generate
    >>> class Edge:
    ...     def __init__(self, shape):
    ...         self.shape = shape
    >>> idioms = Examples(
    ...     "import toy", "toy.bezier((0, 0), (1, 2), (2, 0))", "{}.kind", "{}.start", "{}.end",
    ...     "toy.line(10)", "toy.circle(3)", "{}.reversed()", "{}.radius", "0.25, 0.75",
    ... )
    >>> made = generate(Stack("toy", Edge, "toy.Edge", "toy", Edge, lambda edge: edge.shape, idioms, trim_by="fraction"))
    >>> made.trim.__module__, made.trim.__name__
    ('toy', 'trim')
    >>> signature = inspect.signature(made.trim)
    >>> list(signature.parameters), signature.parameters["by"].default
    (['edge', 'start', 'end', 'by', 'extrapolate', 'keep_kind'], 'fraction')
    >>> made.trim.__annotations__["return"] is Edge
    True
    >>> print(made.trim.__doc__.splitlines()[0])
    ONE exact edge: the piece of the edge from ``start`` to ``end``, positions in toy.Edge.trim's convention by default.
    >>> made.trim("not an edge", 0.0, 1.0)
    Traceback (most recent call last):
    ...
    polarcad.errors.UnsupportedCurveError: expected a toy.Edge, got str
    """
    made = {operation.name: _function(stack, operation) for operation in OPERATIONS}
    return Adapter(
        stack=stack,
        to_edge=made["to_edge"],
        from_edge=made["from_edge"],
        edge_curve=made["edge_curve"],
        trim=made["trim"],
        bezier_edges=made["bezier_edges"],
    )
