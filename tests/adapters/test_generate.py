"""The table and the generator on their own: a toy stack, no CAD package, no OCP."""

from __future__ import annotations

import dataclasses
import inspect

import pytest

import polarcad
import polarcad.adapters.generator as generator
from polarcad.adapters import OPERATIONS, Examples, Stack, Trim, generate, missing_stack
from polarcad.adapters.table import OcctFunction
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
    examples=Examples(setup="import toy", bezier="toy.bezier(0, 1, 2)", kind="{}.KIND", start="{}.START", end="{}.END"),
)


def test_the_table_has_one_row_per_adapter_function_each_naming_its_occt_function() -> None:
    assert [row.name for row in OPERATIONS] == ["to_edge", "from_edge", "trim", "bezier_edges"]
    assert [row.occt.path for row in OPERATIONS] == [
        "polarcad.occt.edges.to_topods_edge",
        "polarcad.occt.convert.from_occt",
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
        assert "{" not in function.__doc__
    toy = f"{ToyEdge.__module__}.ToyEdge"
    assert str(inspect.signature(made.trim)) == f"(edge: {toy}, a: float, b: float, extrapolate: bool = False) -> {toy}"
    assert made.bezier_edges.__annotations__ == {"edge": ToyEdge, "return": list[ToyEdge]}
    assert made.to_edge.__annotations__ == {
        "curve": polarcad.BezierCurve | polarcad.BSplineCurve,
        "degree_tolerance": float | None,
        "return": ToyEdge | Reduced[ToyEdge],
    }


def test_the_examples_are_written_in_the_stacks_idiom() -> None:
    made = generate(TOY)
    example = ">>> import toy\n>>> from toy.cad import trim\n>>> piece = trim(toy.bezier(0, 1, 2), 0.5, 0.0)\n>>> piece.START, piece.END\n"
    assert example in made.trim.__doc__
    assert ">>> [piece.KIND for piece in bezier_edges(to_edge(spline))]" in made.bezier_edges.__doc__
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
        made = generate(Stack("toy", object, "toy.Edge", "toy", object, id, Examples(*"abcde")))
        print(made.trim.__name__, sorted(name for name in sys.modules if name.split(".")[0] in {"OCP", "build123d", "cadquery"}))
    """
    result = run_without({"OCP", "build123d", "cadquery"}, code)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "trim []"
