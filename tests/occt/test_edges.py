"""polarcad.occt.edges: exact, untrimmed edges checked against OCCT's own evaluation."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt import edges
from tests.occt.support import raw_geom, worst_deviation, xyz

from OCP.BRep import BRep_Tool
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.Geom import Geom_BezierCurve, Geom_BSplineCurve
from OCP.TopExp import TopExp

KINDS = ["inside", "reversed", "extrapolated", "tiny"]


def _interval(rng: np.random.Generator, kind: str) -> tuple[float, float]:
    if kind == "inside":
        return tuple(sorted(rng.uniform(0, 1, 2).tolist()))
    if kind == "reversed":
        return tuple(sorted(rng.uniform(0, 1, 2).tolist(), reverse=True))
    if kind == "extrapolated":
        return float(rng.uniform(-0.4, 0.0)), float(rng.uniform(1.0, 1.4))
    a = float(rng.uniform(0, 1))
    return a, a + 1e-5


def _curve(rng: np.random.Generator, degree: int, dim: int, rational: bool) -> polarcad.BezierCurve:
    points = rng.uniform(-1, 1, (degree + 1, dim)) * 10.0 ** rng.integers(0, 3)
    return polarcad.BezierCurve(points, rng.uniform(0.5, 2.0, degree + 1) if rational else None)


def _weight_function_positive(curve: polarcad.BezierCurve, a: float, b: float) -> bool:
    if curve.weights is None:
        return True
    weight = polarcad.BezierCurve(curve.weights[:, None])
    return bool(weight.evaluate(np.linspace(min(a, b), max(a, b), 4001)).min() > 0)


def check_exact_edge(edge, curve: polarcad.BezierCurve | None = None) -> None:
    """Valid, untrimmed, vertices bitwise at the end control points."""
    assert BRepCheck_Analyzer(edge).IsValid()
    geom = BRep_Tool.Curve_s(edge, 0.0, 0.0)
    assert isinstance(geom, (Geom_BezierCurve, Geom_BSplineCurve)), type(geom)
    assert BRep_Tool.Range_s(edge) == (0.0, 1.0)
    first, last = geom.Pole(1), geom.Pole(geom.NbPoles())
    assert xyz(BRep_Tool.Pnt_s(TopExp.FirstVertex_s(edge))).tobytes() == xyz(first).tobytes()
    assert xyz(BRep_Tool.Pnt_s(TopExp.LastVertex_s(edge))).tobytes() == xyz(last).tobytes()
    if curve is not None:
        padded = np.zeros((curve.degree + 1, 3))
        padded[:, : curve.dim] = curve.points
        assert xyz(first).tobytes() == padded[0].tobytes() and xyz(last).tobytes() == padded[-1].tobytes()


@pytest.mark.parametrize("rational", [False, True], ids=["polynomial", "rational"])
@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("degree", range(1, 26))
def test_exported_segments_match_occt_evaluation_of_the_original(degree: int, dim: int, rational: bool) -> None:
    rng = np.random.default_rng(100 * degree + 10 * dim + rational)
    curve = _curve(rng, degree, dim, rational)
    for kind in KINDS:
        a, b = _interval(rng, kind)
        extrapolate = kind == "extrapolated"  # past the edge's range [0, 1]: only on request
        if extrapolate:
            with pytest.raises(polarcad.InvalidParameterError, match=r"outside the edge's range \[0.0, 1.0\]"):
                edges.trim_edge(polarcad.to_topods_edge(curve), a, b)
        if not _weight_function_positive(curve, a, b):
            with pytest.raises(polarcad.InvalidCurveError, match="weight function is 0"):
                edges.trim_edge(polarcad.to_topods_edge(curve), a, b, extrapolate=extrapolate)
            continue
        if rational:  # mixed-sign weights are split into a B-spline edge
            edge = edges.trim_edge(polarcad.to_topods_edge(curve), a, b, extrapolate=extrapolate)
        else:
            piece = curve.segment(a, b)
            edge = polarcad.to_topods_edge(piece)
            check_exact_edge(edge, piece)
        check_exact_edge(edge)
        worst = worst_deviation(curve, a, b, BRep_Tool.Curve_s(edge, 0.0, 0.0))
        assert worst <= 8, f"{kind} [{a}, {b}]: deviation {worst:.3g} d eps scale"


def test_trim_of_a_rational_piece_with_mixed_weights_is_one_bspline_edge() -> None:
    quarter = polarcad.BezierCurve([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], weights=[1.0, 2**-0.5, 1.0])
    a, b = -1.0, 2.0
    with pytest.raises(polarcad.InvalidCurveError):
        quarter.segment(a, b)
    edge = edges.trim_edge(polarcad.to_topods_edge(quarter), a, b, extrapolate=True)
    check_exact_edge(edge)
    geom = BRep_Tool.Curve_s(edge, 0.0, 0.0)
    assert isinstance(geom, Geom_BSplineCurve)
    assert min(geom.Weight(i) for i in range(1, geom.NbPoles() + 1)) > 0
    assert worst_deviation(quarter, a, b, geom, samples=41) <= 8
    for s in np.linspace(0, 1, 9):
        x, y, _ = xyz(geom.Value(s))
        assert abs(x * x + y * y - 1.0) <= 8 * 2.0**-52


def test_degree_26_is_refused_cleanly() -> None:
    curve = polarcad.BezierCurve(np.random.default_rng(26).normal(size=(27, 3)))
    with pytest.raises(polarcad.DegreeLimitError, match="degree at most 25"):
        polarcad.to_topods_edge(curve)
    check_exact_edge(polarcad.to_topods_edge(polarcad.BezierCurve(curve.points[:26])))


@pytest.mark.parametrize(
    ("curve", "message"),
    [
        (polarcad.BezierCurve([[1.0, 2.0, 3.0]]), r"single point \(degree 0\)"),
        (polarcad.BezierCurve([[1.0, 2.0], [1.0, 2.0], [1.0, 2.0]]), r"single point \(all its control points are equal\)"),
        (polarcad.BezierCurve([[0.0, 1.0], [2.0, 3.0]]).segment(0.5, 0.5), r"all its control points are equal"),
        (polarcad.BezierCurve([[0.0, 0.0], [1e-8, 0.0]]), r"closer than OCCT's Precision::Confusion"),
    ],
)
def test_what_cannot_be_an_edge_is_refused_before_occt(curve: polarcad.BezierCurve, message: str) -> None:
    with pytest.raises(polarcad.DegenerateCurveError, match=message):
        polarcad.to_topods_edge(curve)


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), "x", None])
def test_trim_refuses_non_finite_parameters_before_occt(bad) -> None:
    edge = polarcad.to_topods_edge(polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0]]))
    with pytest.raises(polarcad.InvalidParameterError, match="trim needs finite real parameters"):
        edges.trim_edge(edge, bad, 0.5)
    with pytest.raises(polarcad.InvalidParameterError, match="trim needs finite real parameters"):
        edges.trim_edge(edge, 0.5, bad)


def test_trim_refuses_an_empty_interval() -> None:
    edge = polarcad.to_topods_edge(polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0]]))
    with pytest.raises(polarcad.InvalidParameterError, match=r"non-empty interval \(a != b\), got a = b = 0.25"):
        edges.trim_edge(edge, 0.25, 0.25)


def test_large_coordinates_keep_vertices_exact() -> None:
    rng = np.random.default_rng(8)
    curve = polarcad.BezierCurve(rng.uniform(-1, 1, (16, 3)) * 8e7)
    for a, b in [(0.0, 0.4), (0.4, 1.0), (1.2, -0.1)]:
        piece = curve.segment(a, b)
        check_exact_edge(polarcad.to_topods_edge(piece), piece)


def test_consecutive_edges_share_their_join_vertex() -> None:
    curve = polarcad.BezierCurve(np.random.default_rng(9).normal(size=(6, 3)))
    pieces = curve.split(0.25, 0.5, 0.75)
    made = edges.to_topods_edges(pieces)
    for left, right in zip(made[:-1], made[1:], strict=True):
        assert TopExp.LastVertex_s(left).IsSame(TopExp.FirstVertex_s(right))
    for edge, piece in zip(made, pieces, strict=True):
        check_exact_edge(edge, piece)


def test_a_closed_curve_has_one_vertex() -> None:
    loop = polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 0.0]])
    edge = polarcad.to_topods_edge(loop)
    check_exact_edge(edge, loop)
    assert TopExp.FirstVertex_s(edge).IsSame(TopExp.LastVertex_s(edge))


def test_bezier_edges_of_a_trimmed_edge() -> None:
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge

    curve = polarcad.BezierCurve(np.random.default_rng(10).normal(size=(5, 3)))
    edge = BRepBuilderAPI_MakeEdge(raw_geom(curve), 0.3, 0.8).Edge()
    (piece,) = edges.bezier_edges(edge)
    check_exact_edge(piece, curve.segment(0.3, 0.8))
