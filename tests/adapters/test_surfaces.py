"""The face adapters of both stacks (the ``stack`` fixture; the absent stack skips): made from one table, checked at the edge.

``face``, ``surface``, ``patch`` and ``iso_edges`` are each stack's own functions
(name, module, signature with the stack's classes, NumPy docstring whose example
passes); faces of degrees 1..25 each way are valid and give their surface back bit for
bit; degree 26 is refused naming the direction; iso-curve edges carry the surface's
boundary rows bit for bit; every bad input is a PolarcadError saying what was expected.
"""

from __future__ import annotations

import doctest
import inspect
import math
import re
import sys
import typing
from typing import Any

import numpy as np
import pytest

pytest.importorskip("OCP", reason="no CAD stack here: the face adapters' tests run in .venv/build123d and .venv/cadquery")

import polarcad
from polarcad.adapters.faces import FACE_OPERATIONS
from polarcad.core.bspline_surface import BSplineSurface
from polarcad.core.surface import BezierSurface
from tests.adapters.stacks import StackUnderTest

EPS = sys.float_info.epsilon
SAMPLE_POINTS = [[[0.0, 0.0, 0.0], [0.0, 1.0, 0.5], [0.0, 2.0, 0.0]], [[1.0, 0.0, 1.0], [1.0, 1.0, 2.0], [1.0, 2.0, 1.0]]]


def face_class(stack: StackUnderTest) -> type:
    if stack.name == "build123d":
        import build123d

        return build123d.Face
    import cadquery

    return cadquery.Face


def random_bezier(m: int, n: int, rational: bool, seed: int = 7) -> BezierSurface:
    rng = np.random.default_rng(seed)
    points = rng.uniform(-3.0, 3.0, size=(m + 1, n + 1, 3))
    return BezierSurface(points, rng.uniform(0.5, 2.0, size=(m + 1, n + 1)) if rational else None)


def valid(stack: StackUnderTest, face: Any) -> bool:
    return bool(face.is_valid if stack.name == "build123d" else face.isValid())


# --------------------------------------------------------------------------- the generated functions


@pytest.mark.parametrize("name", [operation.name for operation in FACE_OPERATIONS])
def test_face_functions_are_the_stacks_own_with_a_passing_example(stack: StackUnderTest, name: str) -> None:
    function = getattr(stack.module, name)
    assert inspect.isfunction(function)
    assert function.__name__ == function.__qualname__ == name and function.__module__ == stack.module.__name__
    hints = typing.get_type_hints(function)
    faces = face_class(stack)
    surfaces = BezierSurface | BSplineSurface
    by = typing.Literal["normalized", "parameter"]
    expected = {
        "face": {"surface": surfaces, "return": faces},
        "surface": {"face": faces, "return": surfaces},
        "patch": {"face": faces, "u0": float, "u1": float, "v0": float, "v1": float, "by": by, "extrapolate": bool, "return": faces},
        "iso_edges": {"face": faces, "return": list[stack.Edge]},
    }[name]
    assert hints == expected == function.__annotations__
    doc = function.__doc__
    for section in ["Parameters", "Returns", "Raises", "See Also", "Notes", "Examples"]:
        assert f"\n{section}\n{'-' * len(section)}\n" in doc
    assert not re.search(r"\{\w*(:\w+)?\}", doc), "a template field was left unfilled"
    assert {"build123d": "cadquery", "cadquery": "build123d"}[stack.name] not in doc
    (test,) = [test for test in doctest.DocTestFinder().find(stack.module) if test.name == f"{stack.module.__name__}.{name}"]
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    report: list[str] = []
    result = runner.run(test, out=report.append)
    assert result.failed == 0 and result.attempted >= 3, "".join(report)


def test_patch_takes_the_frameworks_convention_by_default(stack: StackUnderTest) -> None:
    parameters = inspect.signature(stack.module.patch).parameters
    assert parameters["by"].default == {"build123d": "normalized", "cadquery": "parameter"}[stack.name]
    assert all(parameters[name].kind is inspect.Parameter.KEYWORD_ONLY for name in ("by", "extrapolate"))


# --------------------------------------------------------------------------- faces of every degree


@pytest.mark.parametrize(("m", "n"), [(1, 1), (1, 25), (25, 1), (4, 9), (25, 25)])
@pytest.mark.parametrize("rational", [False, True], ids=["polynomial", "rational"])
def test_faces_of_degrees_1_to_25_are_valid_and_give_their_surface_back(stack: StackUnderTest, m: int, n: int, rational: bool) -> None:
    surface = random_bezier(m, n, rational, seed=m * 31 + n)
    made = stack.module.face(surface)
    assert isinstance(made, face_class(stack)) and valid(stack, made)
    back = stack.module.surface(made)
    assert back.degrees == (m, n)
    assert back.points.tobytes() == surface.points.tobytes()
    assert (back.weights is None) is (not rational)
    if rational:
        assert back.weights.tobytes() == surface.weights.tobytes()


def test_a_b_spline_face_gives_its_surface_back(stack: StackUnderTest) -> None:
    rng = np.random.default_rng(3)
    knots_u, knots_v = [0, 0, 0, 0.5, 1, 1, 1], [0, 0, 0, 0, 0.25, 0.75, 1, 1, 1, 1]
    surface = BSplineSurface(rng.normal(size=(4, 6, 3)), knots_u, knots_v, rng.uniform(0.5, 2.0, size=(4, 6)))
    made = stack.module.face(surface)
    assert valid(stack, made)
    back = stack.module.surface(made)
    assert isinstance(back, BSplineSurface)
    assert back.points.tobytes() == surface.points.tobytes() and back.weights.tobytes() == surface.weights.tobytes()
    assert back.u_knots.tobytes() == surface.u_knots.tobytes() and back.v_knots.tobytes() == surface.v_knots.tobytes()


@pytest.mark.parametrize(("m", "n", "direction"), [(26, 2, "u"), (3, 26, "v")])
def test_degree_26_is_refused_naming_the_direction(stack: StackUnderTest, m: int, n: int, direction: str) -> None:
    with pytest.raises(polarcad.DegreeLimitError, match=rf"\b{direction}\b.*26|26.*\b{direction}\b"):
        stack.module.face(random_bezier(m, n, False))


def test_iso_edges_carry_the_boundary_rows_bit_for_bit(stack: StackUnderTest) -> None:
    surface = random_bezier(3, 5, True)
    edges = stack.module.iso_edges(stack.module.face(surface))
    assert len(edges) == 4 and all(isinstance(edge, stack.Edge) and stack.is_valid(edge) for edge in edges)
    rows = [surface.points[0], surface.points[-1], surface.points[:, 0], surface.points[:, -1]]
    expected = {row.tobytes() for row in rows} | {row[::-1].tobytes() for row in rows}
    found = [stack.module.from_edge(edge, oriented=False).points for edge in edges]
    assert all(np.ascontiguousarray(points).tobytes() in expected for points in found)
    assert len({np.ascontiguousarray(points).tobytes() for points in found}) == 4


# --------------------------------------------------------------------------- extrapolation


def test_extrapolate_extends_a_bezier_face(stack: StackUnderTest) -> None:
    surface = BezierSurface(SAMPLE_POINTS)
    made = stack.module.face(surface)
    with pytest.raises(polarcad.InvalidParameterError, match=r"u0 -0.25 lies outside the face's u range \[0.0, 1.0\]"):
        stack.module.patch(made, -0.25, 1.0, 0.0, 1.0)
    piece = stack.module.patch(made, -0.25, 1.25, 0.0, 1.0, extrapolate=True)
    exact = stack.module.surface(piece)
    assert isinstance(exact, BezierSurface)
    expected = surface.patch(-0.25, 1.25, 0.0, 1.0)
    assert np.abs(exact.points - expected.points).max() <= 8 * EPS * 4


# --------------------------------------------------------------------------- periodic faces


def _periodic_face(stack: StackUnderTest) -> Any:
    """A face u in [5, 5 + pi] (across the seam at 2 pi) on OCCT's periodic B-spline form of a cylinder of radius 2."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace
    from OCP.Geom import Geom_CylindricalSurface, Geom_RectangularTrimmedSurface
    from OCP.GeomConvert import GeomConvert
    from OCP.gp import gp_Ax3

    spline = GeomConvert.SurfaceToBSplineSurface_s(
        Geom_RectangularTrimmedSurface(Geom_CylindricalSurface(gp_Ax3(), 2.0), 0.0, 2 * math.pi, 0.0, 5.0))
    spline.SetUPeriodic()
    return face_class(stack)(BRepBuilderAPI_MakeFace(spline, 5.0, 5.0 + math.pi, 0.0, 5.0, 1e-7).Face())


@pytest.mark.parametrize(("a", "b"), [(5.5, 7.0), (7.0, 5.5), (6.0, 8.0)])
def test_a_patch_across_a_periodic_b_splines_seam(stack: StackUnderTest, a: float, b: float) -> None:
    """Was: InvalidParameterError (the face's UV bounds [5, 5 + pi] past the unperiodized [0, 2 pi]).

    The patch's first corner is the framework's own point of the face at (a, 1), within 16 eps max|P|.
    """
    made = _periodic_face(stack)
    if stack.name == "build123d":
        piece = stack.module.patch(made, (a - 5.0) / math.pi, (b - 5.0) / math.pi, 0.2, 0.4)
        corner, expected = piece.position_at(0.0, 0.0), made.position_at((a - 5.0) / math.pi, 0.2)
    else:
        piece = stack.module.patch(made, a, b, 1.0, 2.0)
        corner, expected = piece.positionAt(*piece.uvBounds()[::2]), made.positionAt(a, 1.0)
    assert valid(stack, piece)
    scale = float(np.abs(stack.module.surface(made).points).max())
    gap = corner - expected
    assert (gap.length if stack.name == "build123d" else gap.Length) <= 16 * EPS * scale


# --------------------------------------------------------------------------- bad input


def _plain_face(stack: StackUnderTest) -> Any:
    return stack.module.face(BezierSurface(SAMPLE_POINTS))


BAD_VALUES = [
    (math.nan, r"patch's u0 must be a finite real number, got nan"),
    (math.inf, r"patch's u0 must be a finite real number, got inf"),
    (True, r"patch's u0 must be a finite real number, got True"),
    ("0.5", r"patch's u0 must be a finite real number, got '0.5'"),
    (1 + 0j, r"patch's u0 must be a finite real number, got \(1\+0j\)"),
]


@pytest.mark.parametrize(("value", "message"), BAD_VALUES, ids=["nan", "inf", "bool", "str", "complex"])
def test_bad_parameters_are_refused_before_occt(stack: StackUnderTest, value: Any, message: str) -> None:
    with pytest.raises(polarcad.InvalidParameterError, match=message):
        stack.module.patch(_plain_face(stack), value, 0.5, 0.0, 1.0)


def test_an_empty_interval_is_refused(stack: StackUnderTest) -> None:
    with pytest.raises(polarcad.InvalidParameterError, match=r"patch needs a non-empty v interval \(v0 != v1\), got v0 = v1 = 0.5"):
        stack.module.patch(_plain_face(stack), 0.0, 1.0, 0.5, 0.5)


@pytest.mark.parametrize("by", ["normalized", "parameter"])
def test_out_of_range_names_the_range_in_the_convention(stack: StackUnderTest, by: str) -> None:
    made = stack.module.face(BSplineSurface(np.array(SAMPLE_POINTS), [2, 2, 4, 4], [0, 0, 0, 3, 3, 3]))
    high, (u0, u1) = {"normalized": ("1.0", (0.0, 0.5)), "parameter": ("3.0", (2.0, 3.0))}[by]
    with pytest.raises(
        polarcad.InvalidParameterError,
        match=rf"v1 3.5 lies outside the face's v range \[0.0, {high}\] \(by='{by}'\); pass extrapolate=True",
    ):
        stack.module.patch(made, u0, u1, 0.0, 3.5, by=by)
    low = {"normalized": "0.0", "parameter": "2.0"}[by]
    with pytest.raises(polarcad.InvalidParameterError, match=rf"u0 -1.0 lies outside the face's u range \[{low}, .*\] \(by='{by}'\)"):
        stack.module.patch(made, -1.0, u1, 0.0, 0.5, by=by)


@pytest.mark.parametrize(
    ("keywords", "message"),
    [
        ({"by": "fraction"}, r"by is one of 'normalized', 'parameter', got 'fraction'"),
        ({"by": None}, r"by is one of 'normalized', 'parameter', got None"),
        ({"extrapolate": 1}, r"extrapolate must be True or False, got 1 \(int\)"),
        ({"extrapolate": "yes"}, r"extrapolate must be True or False, got 'yes' \(str\)"),
    ],
)
def test_bad_options_are_refused(stack: StackUnderTest, keywords: dict[str, Any], message: str) -> None:
    with pytest.raises(polarcad.InvalidParameterError, match=message):
        stack.module.patch(_plain_face(stack), 0.0, 0.5, 0.0, 0.5, **keywords)


def test_what_is_not_a_face_is_refused(stack: StackUnderTest) -> None:
    name = {"build123d": "build123d.Face", "cadquery": "cadquery.Face"}[stack.name]
    edge = stack.bezier([(0, 0), (1, 2), (2, 0)])
    for function, argument in [(stack.module.surface, edge), (stack.module.iso_edges, "face")]:
        with pytest.raises(polarcad.UnsupportedCurveError, match=rf"expected a {re.escape(name)}, got \w+"):
            function(argument)
    with pytest.raises(polarcad.UnsupportedCurveError, match=rf"expected a {re.escape(name)}, got \w+"):
        stack.module.patch(edge, 0.0, 1.0, 0.0, 1.0)
    with pytest.raises(polarcad.PolarcadError):
        stack.module.face(polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0]]))


def test_an_offset_surface_is_refused_clearly(stack: StackUnderTest) -> None:
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace
    from OCP.Geom import Geom_CylindricalSurface, Geom_OffsetSurface
    from OCP.gp import gp_Ax3

    offset = Geom_OffsetSurface(Geom_CylindricalSurface(gp_Ax3(), 2.0), 0.5)
    made = face_class(stack)(BRepBuilderAPI_MakeFace(offset, 0.0, 1.0, 0.0, 1.0, 1e-7).Face())
    for call in (lambda: stack.module.patch(made, 0.0, 0.5, 0.0, 0.5), lambda: stack.module.surface(made)):
        with pytest.raises(polarcad.UnsupportedCurveError, match="Geom_OffsetSurface is neither polynomial nor rational"):
            call()
