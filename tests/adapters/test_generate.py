"""The table and the generator on their own: a toy stack, no CAD package, no OCP."""

from __future__ import annotations

import dataclasses
import inspect
import re

import pytest

import polarcad
import polarcad.adapters.generator as generator
from polarcad.adapters import BY, OPERATIONS, Examples, Stack, Trim, generate, missing_stack
from polarcad.adapters.table import OcctFunction, StackDefault
from polarcad.core.reduce import Reduced
from tests.adapters.stacks import run_without


class ToyEdge:
    def __init__(self, shape: object) -> None:
        self.shape = shape


TOY = Stack(
    module="toy.cad",
    edge_type=ToyEdge,
    edge_name="toy.Edge",
    extra="toy",
    wrap=ToyEdge,
    unwrap=lambda edge: edge.shape,
    examples=Examples(
        setup="import toy", bezier="toy.bezier(0, 1, 2)", kind="{}.KIND", start="{}.START", end="{}.END",
        line="toy.line(10)", circle="toy.circle(3)", reversed="{}.REVERSED", radius="{}.RADIUS", middle="0.25, 0.75",
    ),
    trim_by="fraction",
)
MODES = dataclasses.replace(TOY, module="toy.modes", trim_by="parameter", modes={"parameter": "parameter", "length": "fraction"})


def test_the_table_has_one_row_per_adapter_function_each_naming_its_occt_function() -> None:
    assert [row.name for row in OPERATIONS] == ["to_edge", "from_edge", "edge_curve", "trim", "bezier_edges"]
    assert [row.occt.path for row in OPERATIONS] == [
        "polarcad.occt.edges.to_topods_edge",
        "polarcad.occt.convert.from_occt",
        "polarcad.occt.positions.edge_curve",
        "polarcad.occt.edges.trim_edge",
        "polarcad.occt.edges.bezier_edges",
    ]


def test_generated_functions_are_the_stacks_own() -> None:
    made = generate(TOY)
    for row in OPERATIONS:
        function = getattr(made, row.name)
        assert inspect.isfunction(function)
        assert (function.__name__, function.__qualname__, function.__module__) == (row.name, row.name, "toy.cad")
        assert function.__doc__.startswith(row.summary.format(edge="toy.Edge") + "\n")
        assert not re.search(r"\{\w+(:[^}]*)?\}", function.__doc__), "a template field was left unfilled"
    toy = f"{ToyEdge.__module__}.ToyEdge"
    position = "float | collections.abc.Iterable[float]"
    by = "Literal['parameter', 'normalized', 'length', 'fraction', 'point']"
    assert str(inspect.signature(made.trim)) == (
        f"(edge: {toy}, start: {position}, end: {position}, *, by: {by} = 'fraction', extrapolate: bool = False,"
        f" keep_kind: bool = True) -> {toy}"
    )
    assert str(inspect.signature(made.from_edge)).startswith(f"(edge: {toy}, *, oriented: bool = True) -> ")
    assert made.bezier_edges.__annotations__ == {"edge": ToyEdge, "oriented": bool, "return": list[ToyEdge]}
    assert made.to_edge.__annotations__ == {
        "curve": polarcad.BezierCurve | polarcad.BSplineCurve,
        "degree_tolerance": float | None,
        "return": ToyEdge | Reduced[ToyEdge],
    }


def test_the_examples_are_written_in_the_stacks_idiom() -> None:
    made = generate(TOY)
    example = ">>> import toy\n>>> from toy.cad import trim\n>>> line = toy.line(10)\n>>> piece = trim(line, 0.25, 0.75)  # by='fraction'"
    assert example in made.trim.__doc__
    assert ">>> arc = trim(toy.circle(3), 0.0, 0.25, by='fraction')" in made.trim.__doc__
    assert ">>> piece.START, piece.END\n" in made.trim.__doc__ and ">>> arc.KIND, arc.RADIUS\n" in made.trim.__doc__
    assert "from_edge(edge.REVERSED, oriented=False)" in made.from_edge.__doc__
    assert ">>> [piece.KIND for piece in bezier_edges(edge)]" in made.bezier_edges.__doc__
    assert "edge : toy.Edge\n" in made.trim.__doc__ and "list of toy.Edge\n" in made.bezier_edges.__doc__
    assert 'Needs ``pip install ".[toy]"`` (in a clone of polarcad).' in made.to_edge.__doc__


@pytest.mark.parametrize("name", ["from_edge", "trim", "bezier_edges"])
def test_a_foreign_object_is_refused_before_occt_is_asked(name: str) -> None:
    interval = (0.0, 1.0) if name == "trim" else ()
    with pytest.raises(polarcad.UnsupportedCurveError, match="expected a toy.Edge, got dict"):
        getattr(generate(TOY), name)({}, *interval)


def test_the_generator_refuses_a_row_whose_body_and_signature_disagree(monkeypatch: pytest.MonkeyPatch) -> None:
    broken = dataclasses.replace(OPERATIONS[0], signature=Trim)  # to_edge's body, trim's signature
    monkeypatch.setattr(generator, "OPERATIONS", (broken, *OPERATIONS[1:]))
    with pytest.raises(TypeError, match="the table's to_edge disagrees with itself"):
        generate(TOY)


def test_occt_functions_are_imported_at_their_first_call() -> None:
    work = OcctFunction("math.hypot")
    assert work._function is None
    assert work(3.0, 4.0) == 5.0
    assert work._function is not None


def test_missing_stack_names_the_extra() -> None:
    error = missing_stack("polarcad.cadquery", "CadQuery", "cadquery")
    assert isinstance(error, polarcad.MissingDependencyError) and isinstance(error, ImportError)
    assert str(error) == 'polarcad.cadquery needs CadQuery: in a clone of polarcad, pip install ".[cadquery]"'


def test_the_adapters_package_imports_no_framework_and_no_ocp() -> None:
    code = """
        import sys
        from polarcad.adapters import Examples, Stack, generate
        made = generate(Stack("toy", object, "toy.Edge", "toy", object, id, Examples(*"abcdefghij"), "fraction"))
        print(made.trim.__name__, made.edge_curve.__annotations__["return"])
        print(sorted(name for name in sys.modules if name.split(".")[0] in {"OCP", "build123d", "cadquery"}))
    """
    result = run_without({"OCP", "build123d", "cadquery"}, code)
    assert result.returncode == 0, result.stderr
    assert result.stdout.split("\n")[:2] == ["trim typing.Any", "[]"]  # edge_curve's EdgeCurve is an occt type: Any here


# --------------------------------------------------------------------------- trim's conventions, stack by stack


def test_the_stacks_default_by_is_in_the_signature_and_the_docstring() -> None:
    for stack, framework in [(TOY, "'fraction'"), (MODES, "'parameter'")]:
        made = generate(stack)
        default = inspect.signature(made.trim).parameters["by"].default
        assert isinstance(default, StackDefault) and default == stack.trim_by and repr(default) == framework
        assert f"Defaults to ``{framework}`` (what toy.Edge.trim takes)." in made.trim.__doc__
        assert f"# by={framework}, what toy.Edge.trim takes" in made.trim.__doc__


def test_a_stack_with_modes_gets_a_mode_parameter_and_the_others_do_not() -> None:
    plain, moded = generate(TOY), generate(MODES)
    assert "mode" not in inspect.signature(plain.trim).parameters and "\nmode : " not in plain.trim.__doc__
    mode = inspect.signature(moded.trim).parameters["mode"]
    assert mode.kind is inspect.Parameter.KEYWORD_ONLY and mode.default is None
    assert "mode : str, optional\n    The framework's own name of a convention, instead of ``by``: ``'parameter'``" in moded.trim.__doc__
    assert "``'length'`` (``by='fraction'``)" in moded.trim.__doc__ and ", or both ``by`` and ``mode``." in moded.trim.__doc__
    assert moded.trim_by_mode() is moded.trim
    with pytest.raises(polarcad.UnsupportedOperationError, match="the stack toy.cad has no modes: its trim takes by= only"):
        plain.trim_by_mode()


@pytest.mark.parametrize(
    ("stack", "options", "message"),
    [
        (TOY, {"by": "length fraction"}, "by is one of 'parameter', 'normalized', 'length', 'fraction', 'point', got 'length fraction'"),
        (TOY, {"by": None}, "by is one of .*, got None"),
        (MODES, {"mode": "fraction"}, "mode is 'parameter' or 'length' \\(the framework's own names of conventions\\), got 'fraction'"),
        (MODES, {"by": "fraction", "mode": "length"}, "give by= or mode=, not both: got by='fraction' and mode='length'"),
        (MODES, {"by": "parameter", "mode": "parameter"}, "give by= or mode=, not both: got by='parameter' and mode='parameter'"),
    ],
)
def test_a_bad_convention_is_refused_before_occt_is_asked(stack: Stack[ToyEdge], options: dict[str, object], message: str) -> None:
    with pytest.raises(polarcad.InvalidParameterError, match=message):
        generate(stack).trim(ToyEdge("not a TopoDS_Edge"), 0.0, 1.0, **options)


def test_a_stack_names_its_conventions_among_by() -> None:
    with pytest.raises(polarcad.InvalidParameterError, match="a stack's trim_by is one of 'parameter', .*, got 'arc length'"):
        dataclasses.replace(TOY, trim_by="arc length")
    with pytest.raises(polarcad.InvalidParameterError, match="a stack's modes\\['length'\\] is one of .*, got 'length fraction'"):
        dataclasses.replace(TOY, modes={"length": "length fraction"})
    assert BY == ("parameter", "normalized", "length", "fraction", "point")


def test_a_stack_default_is_the_string_and_not_the_string_given() -> None:
    default = StackDefault("fraction")
    assert default == "fraction" and hash(default) == hash("fraction") and str(default) == "fraction"
    assert default is not "fraction"  # noqa: F632 - identity is the point: the explicit string is another object


def test_the_stacks_note_on_its_own_trim_joins_trims_notes_only() -> None:
    made = generate(dataclasses.replace(TOY, trim_differs="toy's own Edge.trim extends silently."))
    notes = made.trim.__doc__.split("\nNotes\n-----\n")[1].split("\nExamples\n")[0]
    assert notes.strip().endswith("that makes this function for every CAD stack.\n\ntoy's own Edge.trim extends silently.")
    assert "extends silently" not in made.from_edge.__doc__ and "extends silently" not in generate(TOY).trim.__doc__
