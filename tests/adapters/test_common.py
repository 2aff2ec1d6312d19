"""The adapter functions every stack has (to_edge, from_edge, trim, bezier_edges), one suite for both stacks.

Each test runs once per stack (the ``stack`` fixture); in an environment without
a stack, that stack's runs skip with the reason.
"""

from __future__ import annotations

import doctest
import inspect
import itertools
import re
import typing
from collections.abc import Iterable

import numpy as np
import pytest

pytest.importorskip("OCP", reason="no CAD stack here: the adapters' shared tests run in .venv/build123d and .venv/cadquery")

import polarcad
from polarcad.adapters import OPERATIONS
from polarcad.core.reduce import Reduced
from tests.adapters.stacks import StackUnderTest, run_without
from tests.occt.support import check_real_edge
from tests.occt.test_edges import check_exact_edge

from OCP.BRep import BRep_Tool

ROWS = {operation.name: operation for operation in OPERATIONS}


def test_to_edge_and_back(stack: StackUnderTest) -> None:
    curve = polarcad.BezierCurve(np.random.default_rng(1).normal(size=(7, 3)))
    edge = stack.module.to_edge(curve)
    assert isinstance(edge, stack.Edge) and stack.kind(edge) == "BEZIER"
    check_exact_edge(edge.wrapped, curve)
    assert stack.module.from_edge(edge) == curve


def test_trim_by_parameter_uses_the_native_parameters_of_the_curve(stack: StackUnderTest) -> None:
    from_edge, trim = stack.module.from_edge, stack.module.trim
    curve = polarcad.BezierCurve(np.random.default_rng(2).normal(size=(5, 3)))
    edge = stack.module.to_edge(curve)
    for a, b in [(0.2, 0.6), (0.9, 0.1)]:
        piece = trim(edge, a, b, by="parameter")
        check_exact_edge(piece.wrapped, curve.segment(a, b))
        assert from_edge(piece) == curve.segment(a, b)
    with pytest.raises(polarcad.InvalidParameterError, match=r"start -0.3 lies outside the edge's range \[0\.0, 1\.0\] \(by='parameter'"):
        trim(edge, -0.3, 1.2, by="parameter")
    assert from_edge(trim(edge, -0.3, 1.2, by="parameter", extrapolate=True)) == curve.segment(-0.3, 1.2)
    # An edge trimmed by the stack itself still trims in its curve's own parameters, inside its range
    partial = edge.trim(0.25, 0.75)
    first, last = BRep_Tool.Range_s(partial.wrapped)
    middle = (first + last) / 2
    assert from_edge(trim(partial, first, middle, by="parameter")) == curve.segment(first, middle)
    assert from_edge(partial) == curve.segment(first, last)


def test_the_conventions_are_the_occt_layers(stack: StackUnderTest) -> None:
    from polarcad.adapters import BY
    from polarcad.occt import positions

    assert BY is positions.BY and typing.get_args(positions.By) == BY  # one list, read from polarcad.core.types
    assert inspect.signature(stack.module.trim).parameters["by"].default == stack.trim_by


CUBIC = [(0, 0, 0), (1, 2, 0), (3, 1, 0), (4, 0, 0)]
QUADRATIC = [(0, 0, 0), (1, 2, 0), (3, 1, 0)]


@pytest.mark.parametrize("points", [CUBIC, QUADRATIC], ids=["cubic", "quadratic"])
def test_bezier_edges_cover_the_edge(stack: StackUnderTest, points: list[tuple[float, float, float]]) -> None:
    edge = stack.bezier(points)
    (piece,) = stack.module.bezier_edges(edge)
    check_exact_edge(piece.wrapped)
    assert stack.start(piece) == stack.start(edge)


def test_degree_25_is_exported_and_26_refused(stack: StackUnderTest) -> None:
    points = np.random.default_rng(3).normal(size=(27, 3))
    check_exact_edge(stack.module.to_edge(polarcad.BezierCurve(points[:26])).wrapped)
    with pytest.raises(polarcad.DegreeLimitError, match="degree at most 25"):
        stack.module.to_edge(polarcad.BezierCurve(points))


@pytest.mark.parametrize("operation", ["from_edge", "edge_curve", "trim", "bezier_edges"])
def test_functions_of_an_edge_want_the_stacks_edge(stack: StackUnderTest, operation: str) -> None:
    interval = (0.0, 1.0) if operation == "trim" else ()
    with pytest.raises(polarcad.UnsupportedCurveError, match=f"expected a {re.escape(stack.edge_name)}, got str"):
        getattr(stack.module, operation)("edge", *interval)
    shape = stack.module.to_edge(polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0]])).wrapped
    with pytest.raises(polarcad.UnsupportedCurveError, match=f"expected a {re.escape(stack.edge_name)}, got TopoDS_Edge"):
        getattr(stack.module, operation)(shape, *interval)


@pytest.mark.parametrize("kind", ["glyph outlines", "fillet edges", "splines", "circles and ellipses"])
def test_real_edges_trim_and_cut_into_exact_bezier_pieces(stack: StackUnderTest, kind: str) -> None:
    from_edge = stack.module.from_edge
    for edge in stack.real_edges()[kind]:
        check_real_edge(edge.wrapped)
        pieces = stack.module.bezier_edges(edge)
        assert all(stack.kind(piece) == "BEZIER" for piece in pieces)
        for left, right in itertools.pairwise(pieces):
            assert from_edge(left).points[-1].tobytes() == from_edge(right).points[0].tobytes()
        first, last = BRep_Tool.Range_s(edge.wrapped)
        assert stack.is_valid(stack.module.trim(edge, first + 0.25 * (last - first), first + 0.5 * (last - first), by="parameter"))
        assert stack.is_valid(stack.module.trim(edge, 0.25, 0.5, by="normalized"))


# --------------------------------------------------------------------------- the generated functions themselves


def test_the_public_names_stay(stack: StackUnderTest) -> None:
    idiom = {"build123d": "BezierSegment", "cadquery": "bezier_segment"}[stack.name]
    faces = ["face", "surface", "patch", "iso_edges"]
    assert stack.module.__all__ == ["to_edge", "from_edge", "edge_curve", "trim", "bezier_edges", idiom, *faces]
    assert [operation.name for operation in OPERATIONS] == stack.module.__all__[:5]


def _expected_hints(name: str, edge: type, modes: bool) -> dict[str, object]:
    from polarcad.occt.positions import EdgeCurve

    curve = polarcad.BezierCurve | polarcad.BSplineCurve
    position = float | Iterable[float]
    by = typing.Literal["parameter", "normalized", "length", "fraction", "point"]
    mode = {"mode": str | None} if modes else {}
    return {
        "to_edge": {"curve": curve, "degree_tolerance": float | None, "return": edge | Reduced[edge]},
        "from_edge": {"edge": edge, "oriented": bool, "return": curve},
        "edge_curve": {"edge": edge, "oriented": bool, "return": EdgeCurve},
        "trim": {"edge": edge, "start": position, "end": position, "by": by, **mode, "extrapolate": bool, "keep_kind": bool}
        | {"return": edge},
        "bezier_edges": {"edge": edge, "oriented": bool, "return": list[edge]},
    }[name]


def _expected_defaults(name: str, stack: StackUnderTest) -> list[object]:
    return {
        "to_edge": [None],
        "from_edge": [True],
        "edge_curve": [True],
        "trim": [stack.trim_by, *([None] if stack.modes else []), False, True],
        "bezier_edges": [True],
    }[name]


@pytest.mark.parametrize("name", [operation.name for operation in OPERATIONS])
def test_generated_functions_carry_name_module_signature_and_annotations(stack: StackUnderTest, name: str) -> None:
    function = getattr(stack.module, name)
    assert inspect.isfunction(function)
    assert function.__name__ == function.__qualname__ == name
    assert function.__module__ == stack.module.__name__
    hints = _expected_hints(name, stack.Edge, bool(stack.modes))
    assert typing.get_type_hints(function) == hints == function.__annotations__
    signature = inspect.signature(function)
    assert list(signature.parameters) == [key for key in hints if key != "return"]
    assert {key: parameter.annotation for key, parameter in signature.parameters.items()} | {"return": signature.return_annotation} == hints
    defaults = [parameter.default for parameter in signature.parameters.values() if parameter.default is not inspect.Parameter.empty]
    assert defaults == _expected_defaults(name, stack)
    optional = [parameter for parameter in signature.parameters.values() if parameter.default is not inspect.Parameter.empty]
    assert all(parameter.kind is inspect.Parameter.KEYWORD_ONLY for parameter in optional)
    with pytest.raises(TypeError):  # the signature is the function's own, not a pass-through of *args
        signature.bind("edge", 0.0, 1.0, "one too many")


@pytest.mark.parametrize("name", [operation.name for operation in OPERATIONS])
def test_generated_docstrings_are_numpy_style_in_the_stacks_words_with_a_passing_example(stack: StackUnderTest, name: str) -> None:
    function = getattr(stack.module, name)
    doc = function.__doc__
    row = ROWS[name]
    assert doc.splitlines()[0] == row.summary.format(edge=stack.edge_name)
    headings = [f"\n{section}\n{'-' * len(section)}\n" for section in ["Parameters", "Returns", "Raises", "See Also", "Notes", "Examples"]]
    for heading in headings:
        assert heading in doc, heading
    assert [doc.index(heading) for heading in headings] == sorted(doc.index(heading) for heading in headings)  # numpydoc's order
    assert "\nExamples\n--------\n>>> " in doc
    for parameter in inspect.signature(function).parameters:
        assert re.search(rf"^{parameter} : \S", doc, re.M), parameter
    assert row.occt.path in doc  # the See Also names the occt function that does the work
    assert f'pip install ".[{stack.name}]"' in doc
    assert f">>> from {stack.module.__name__} import " in doc
    assert not re.search(r"\{\w*(:\w+)?\}", doc), "a template field was left unfilled"
    other = {"build123d": "cadquery", "cadquery": "build123d"}[stack.name]
    assert other not in doc, "the docstring speaks of the other stack"
    # doctest takes the function for one of the module's own, and its example passes
    (test,) = [test for test in doctest.DocTestFinder().find(stack.module) if test.name == f"{stack.module.__name__}.{name}"]
    assert len(test.examples) >= 3
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    report: list[str] = []
    result = runner.run(test, out=report.append)
    assert result.failed == 0 and result.attempted == len(test.examples), "".join(report)


# --------------------------------------------------------------------------- a missing stack

_IMPORT = """
import polarcad
try:
    import {module}
except polarcad.MissingDependencyError as error:
    print(type(error).__name__, isinstance(error, ImportError), error)
"""


@pytest.mark.parametrize(
    ("package", "module", "message"),
    [
        ("build123d", "polarcad.build123d", 'polarcad.build123d needs build123d: in a clone of polarcad, pip install ".[build123d]"'),
        ("cadquery", "polarcad.cadquery", 'polarcad.cadquery needs CadQuery: in a clone of polarcad, pip install ".[cadquery]"'),
    ],
)
def test_a_missing_stack_raises_missing_dependency_error_naming_the_extra(package: str, module: str, message: str) -> None:
    result = run_without({package}, _IMPORT.format(module=module))
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == f"MissingDependencyError True {message}"
