"""polarcad.occt.edges: exact, untrimmed edges checked against OCCT's own evaluation."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

pytest.importorskip("OCP")

import polarcad
from polarcad.occt import edges
from tests.hypothesis_settings import fuzz_settings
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


@pytest.mark.parametrize("size", [1e-7, 5e-8, 1e-9])
def test_a_closed_curve_smaller_than_occts_precision_is_refused_not_made_degenerated(size: float) -> None:
    # OCCT (BRepLib_MakeEdge) marks such an edge degenerated and keeps no 3D curve: 7.9's BRepCheck calls it invalid
    tiny = polarcad.BezierCurve([[0.0, 0.0], [size, 0.0], [0.0, 0.0]])
    with pytest.raises(polarcad.DegenerateCurveError, match=r"closed curve .* within OCCT's Precision::Confusion"):
        polarcad.to_topods_edge(tiny)
    just_larger = polarcad.BezierCurve([[0.0, 0.0], [1e-6, 0.0], [0.0, 1e-6], [0.0, 0.0]])
    edge = polarcad.to_topods_edge(just_larger)
    assert not BRep_Tool.Degenerated_s(edge)
    assert BRepCheck_Analyzer(edge).IsValid()


def test_bezier_edges_of_a_trimmed_edge() -> None:
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge

    curve = polarcad.BezierCurve(np.random.default_rng(10).normal(size=(5, 3)))
    edge = BRepBuilderAPI_MakeEdge(raw_geom(curve), 0.3, 0.8).Edge()
    (piece,) = edges.bezier_edges(edge)
    check_exact_edge(piece, curve.segment(0.3, 0.8))


# ---------------------------------------------------------------- the plain path (issue 17)
# to_topods_edge builds the edge of a plain float64 polynomial Bezier curve in one flat function
# (edges._plain_edge, BRep_Builder calls as BRepLib_MakeEdge makes them); every other curve, and every
# case that function declines, goes the general path (_check_edge_curve, geom_of, _make_edge,
# BRepBuilderAPI_MakeEdge). The two must give the same edge in every field, and the same errors.


def _flags(shape) -> tuple[bool, ...]:
    return (shape.Free(), shape.Modified(), shape.Checked(), shape.Orientable(), shape.Closed(), shape.Infinite(),
            shape.Convex(), shape.Locked())  # fmt: skip


def _vertex_fields(vertex, exact: bool = True) -> tuple:
    """A vertex's orientation, location, flags, point representations; its point and tolerance when ``exact``."""
    own = (vertex.Orientation(), vertex.Location().IsIdentity(), _flags(vertex), vertex.TShape().Points().Size())
    if not exact:
        return own
    return (*own, xyz(vertex.TShape().Pnt()).tobytes(), vertex.TShape().Tolerance())


def edge_fields(edge, exact_vertices: bool = True) -> dict:
    """Everything of an edge (its curve's poles bit for bit, range, tolerances, flags, vertices and their sharing)."""
    from OCP.TopoDS import TopoDS_Iterator

    geom = BRep_Tool.Curve_s(edge, 0.0, 0.0)  # None: a degenerated edge (a closed curve within Confusion of a point)
    poles = np.array([xyz(geom.Pole(i)) for i in range(1, geom.NbPoles() + 1)]) if geom is not None else np.zeros(0)
    vertices = []
    iterator = TopoDS_Iterator(edge)
    while iterator.More():
        vertices.append(iterator.Value())
        iterator.Next()
    return {
        "curve": (geom.DynamicType().Name(), geom.Degree(), geom.IsRational(), poles.tobytes()) if geom is not None else None,
        "range": BRep_Tool.Range_s(edge),
        "tolerance": BRep_Tool.Tolerance_s(edge),
        "edge flags": (BRep_Tool.Degenerated_s(edge), BRep_Tool.SameParameter_s(edge), BRep_Tool.SameRange_s(edge)),
        "shape flags": _flags(edge),
        "orientation": (edge.Orientation(), edge.Location().IsIdentity()),
        "curve representations": edge.TShape().Curves().Size(),
        "vertices": [_vertex_fields(vertex, exact_vertices) for vertex in vertices],
        "vertex sharing": [[a.IsSame(b) for b in vertices] for a in vertices],
    }


class PathSpy:
    """Counts the general path's edges (``_make_edge`` calls); ``general=True`` sends every curve that way."""

    def __init__(self, monkeypatch: pytest.MonkeyPatch, general: bool = False) -> None:
        from polarcad.occt import convert

        self.general_edges = 0
        make_edge = edges._make_edge

        def counted(*args, **kwargs):
            self.general_edges += 1
            return make_edge(*args, **kwargs)

        monkeypatch.setattr(edges, "_make_edge", counted)
        if general:
            monkeypatch.setattr(convert, "_plain_bezier_poles", lambda curve: None)


def _general(function, *args, monkeypatch: pytest.MonkeyPatch):
    """``function(*args)`` with the plain path off: what the general path gives, or its error."""
    with monkeypatch.context() as patched:
        spy = PathSpy(patched, general=True)
        try:
            return function(*args), spy.general_edges
        except polarcad.PolarcadError as error:
            return error, spy.general_edges


def _random_curve(rng: np.random.Generator, degree: int, dim: int) -> polarcad.BezierCurve:
    return polarcad.BezierCurve(rng.normal(size=(degree + 1, dim)) * 10.0 ** rng.uniform(-3, 9))


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("degree", range(1, 26))
def test_the_plain_path_builds_the_general_paths_edge_field_by_field(degree: int, dim: int, monkeypatch: pytest.MonkeyPatch) -> None:
    rng = np.random.default_rng(1000 + 10 * degree + dim)
    for _ in range(3):
        curve = _random_curve(rng, degree, dim)
        spy = PathSpy(monkeypatch)
        plain = polarcad.to_topods_edge(curve)
        assert spy.general_edges == 0  # it did take the plain path
        general, count = _general(polarcad.to_topods_edge, curve, monkeypatch=monkeypatch)
        assert count == 1
        assert edge_fields(plain) == edge_fields(general)
        assert BRepCheck_Analyzer(plain).IsValid()
        check_exact_edge(plain, curve)


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("degree", [1, 2, 3, 7, 25])
def test_the_plain_edge_is_brepbuilderapi_makeedges_on_the_same_curve_but_for_exact_vertices(degree: int, dim: int) -> None:
    """Against OCCT's own one-call edge of the same Geom curve: its vertices lie at the adaptor's ends instead."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    from OCP.GeomAdaptor import GeomAdaptor_Curve

    rng = np.random.default_rng(2000 + 10 * degree + dim)
    for _ in range(3):
        curve = _random_curve(rng, degree, dim)
        ours = polarcad.to_topods_edge(curve)
        geom = BRep_Tool.Curve_s(ours, 0.0, 0.0)
        occt = BRepBuilderAPI_MakeEdge(geom).Edge()
        assert edge_fields(ours, exact_vertices=False) == edge_fields(occt, exact_vertices=False)
        adaptor = GeomAdaptor_Curve(geom)
        for ends, parameter in ((TopExp.FirstVertex_s, 0.0), (TopExp.LastVertex_s, 1.0)):
            pole = geom.Pole(1 if parameter == 0.0 else geom.NbPoles())
            gap = adaptor.Value(parameter).Distance(pole)
            assert xyz(BRep_Tool.Pnt_s(ends(occt))).tobytes() == xyz(adaptor.Value(parameter)).tobytes()
            assert xyz(BRep_Tool.Pnt_s(ends(ours))).tobytes() == xyz(pole).tobytes()
            assert BRep_Tool.Tolerance_s(ends(occt)) == edges.CONFUSION
            assert BRep_Tool.Tolerance_s(ends(ours)) == max(edges.CONFUSION, 2.0 * gap)


def test_a_chain_of_plain_and_general_pieces_shares_the_same_vertices_either_way(monkeypatch: pytest.MonkeyPatch) -> None:
    from fractions import Fraction

    rng = np.random.default_rng(11)
    for dim in (1, 2, 3):
        curve = polarcad.BezierCurve(rng.normal(size=(6, dim)) * 1e4)
        pieces = list(curve.split(*np.sort(rng.uniform(0, 1, 9)).tolist()))
        pieces[3] = polarcad.BezierCurve(pieces[3].points, np.ones(6))  # rational: the general path, then back
        pieces[6] = pieces[6].to_exact()  # exact: the general path
        pieces.append(polarcad.BezierCurve([pieces[-1].points[-1], pieces[0].points[0] + Fraction(1, 2)]))
        pieces.append(polarcad.BezierCurve(rng.normal(size=(4, dim))))  # starts elsewhere: a vertex of its own
        spy = PathSpy(monkeypatch)
        plain = edges.to_topods_edges(pieces)
        assert spy.general_edges == 2
        general, count = _general(edges.to_topods_edges, pieces, monkeypatch=monkeypatch)
        assert count == len(pieces)
        assert [edge_fields(edge) for edge in plain] == [edge_fields(edge) for edge in general]
        for made in (plain, general):
            joins = [TopExp.LastVertex_s(left).IsSame(TopExp.FirstVertex_s(right)) for left, right in zip(made, made[1:], strict=False)]
            assert joins == [True] * (len(pieces) - 2) + [False]
            assert all(BRepCheck_Analyzer(edge).IsValid() for edge in made)


def test_a_plain_joint_records_the_tolerance_occt_holds() -> None:
    curve = polarcad.BezierCurve(np.random.default_rng(12).normal(size=(26, 3)) * 1e9)  # a large end gap
    made = edges._plain_edge(curve)
    assert made is not None
    edge, (end, vertex, tolerance) = made
    assert end == curve.points[-1].tolist() and tolerance > edges.CONFUSION
    assert BRep_Tool.Tolerance_s(vertex) == tolerance == BRep_Tool.Tolerance_s(TopExp.LastVertex_s(edge))
    assert vertex.IsSame(TopExp.LastVertex_s(edge))


def _trusted(points) -> polarcad.BezierCurve:
    """A curve past the constructor's checks (NaN, inf): what only the general path's checks can catch."""
    return polarcad.BezierCurve._trusted(np.array(points, dtype=float), None, False)


@pytest.mark.parametrize(
    "curve",
    [
        polarcad.BezierCurve([[0.0, 1e150], [1.0, 2.0]]),  # at MAX_COORDINATE
        polarcad.BezierCurve([[0.0, -1e150, 0.0], [1.0, 2.0, -1e150]]),
        polarcad.BezierCurve([[0.0], [1e-7 * (1 + 2**-52)]]),  # the ends just farther apart than Confusion
        polarcad.BezierCurve([[0.0, 0.0], [0.0, 0.0], [1.0, 0.0], [1.0, 0.0]]),
    ],
)
def test_the_plain_path_takes_curves_at_the_limits(curve, monkeypatch: pytest.MonkeyPatch) -> None:
    spy = PathSpy(monkeypatch)
    edge = polarcad.to_topods_edge(curve)
    assert spy.general_edges == 0
    general, _ = _general(polarcad.to_topods_edge, curve, monkeypatch=monkeypatch)
    assert edge_fields(edge) == edge_fields(general)
    assert BRepCheck_Analyzer(edge).IsValid()


@pytest.mark.parametrize(
    ("curve", "error"),
    [
        (_trusted([[0.0, float("nan")], [1.0, 2.0]]), polarcad.NumericalOverflowError),
        (_trusted([[0.0, 1.0], [float("inf"), 2.0]]), polarcad.NumericalOverflowError),
        (_trusted([[0.0], [float("-inf")], [1.0]]), polarcad.NumericalOverflowError),
        (_trusted([[0.0, 1.0], [2.0, 3.0], [float("nan"), 1.0]]), polarcad.NumericalOverflowError),
        (polarcad.BezierCurve([[0.0, 1.0], [1.0000000000000002e150, 2.0]]), polarcad.NumericalOverflowError),
        (polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [-1e200, 1.0, 0.0]]), polarcad.NumericalOverflowError),
        (polarcad.BezierCurve([[1.0, 2.0]]), polarcad.DegenerateCurveError),
        (polarcad.BezierCurve(np.ones((27, 3)) * np.arange(27)[:, None]), polarcad.DegreeLimitError),
        (polarcad.BezierCurve(np.arange(8.0).reshape(2, 4)), polarcad.InvalidCurveError),
        (polarcad.BezierCurve([[1.0, 2.0], [1.0, 2.0], [1.0, 2.0]]), polarcad.DegenerateCurveError),
        (polarcad.BezierCurve([[0.0, 0.0], [1e-8, 0.0]]), polarcad.DegenerateCurveError),
        (polarcad.BezierCurve([[0.0, 0.0], [0.0, 1e-7]]), polarcad.DegenerateCurveError),  # at Confusion: still closer
        (polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 6e-8]]), polarcad.DegenerateCurveError),
        (polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], [1.0, 1e13, 1.0]), polarcad.InvalidCurveError),
        (polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 0.0]]), None),  # closed: one vertex
        (polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]], [1.0, 2.0, 1.0]), None),  # rational
        (polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.0]]).to_exact(), None),
        (polarcad.BezierCurve(np.ones((27, 2)) * np.arange(27)[:, None]).to_max_degree(25, 1e-9, float64=True)[0], None),
    ],
)
def test_what_the_plain_path_declines_the_general_path_builds_or_refuses(curve, error, monkeypatch: pytest.MonkeyPatch) -> None:
    assert edges._plain_edge(curve) is None
    general, count = _general(polarcad.to_topods_edge, curve, monkeypatch=monkeypatch)
    spy = PathSpy(monkeypatch)
    if error is None:
        assert count == 1
        edge = polarcad.to_topods_edge(curve)
        assert spy.general_edges == 1
        assert edge_fields(edge) == edge_fields(general)
        assert BRepCheck_Analyzer(edge).IsValid()
        return
    assert type(general) is error
    with pytest.raises(error) as raised:
        polarcad.to_topods_edge(curve)
    assert str(raised.value) == str(general)
    before = polarcad.BezierCurve([[5.0] * curve.dim, [4.0] * curve.dim])
    if curve.degree > 0 and edges._plain_edge(_trusted([[5.0] * curve.dim, curve.points[0]])):
        before = _trusted([[5.0] * curve.dim, curve.points[0]])  # a plain piece that ends where it starts
    with pytest.raises(error) as raised:  # in a chain too
        edges.to_topods_edges([before, curve])
    assert str(raised.value) == str(general)


def test_the_plain_path_declines_other_kinds_of_curves() -> None:
    spline = polarcad.BSplineCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]], [0, 0, 0, 0.5, 1, 1, 1])
    assert edges._plain_edge(spline) is None
    assert edges._plain_edge(polarcad.BezierCurve([[0.0], [1.0]]).to_exact()) is None
    assert edges._plain_edge("a curve") is None
    with pytest.raises(polarcad.UnsupportedCurveError, match="must be a polarcad.BezierCurve or BSplineCurve, got str"):
        polarcad.to_topods_edge("a curve")


class _ShiftedAdaptor:
    """A stand-in for GeomAdaptor_Curve whose point at ``parameter`` is moved to ``moved_to`` (the cases OCCT never gave)."""

    def __init__(self, parameter: float, moved_to) -> None:
        from OCP.GeomAdaptor import GeomAdaptor_Curve

        self.parameter, self.moved_to, self.make = parameter, moved_to, GeomAdaptor_Curve

    def __call__(self, geom):
        adaptor, parameter, moved_to = self.make(geom), self.parameter, self.moved_to

        class Shifted:
            def Value(self, u: float):
                return moved_to(adaptor) if u == parameter else adaptor.Value(u)

        return Shifted()


def test_the_plain_path_declines_what_brepbuilderapi_makeedge_would_refuse(monkeypatch: pytest.MonkeyPatch) -> None:
    """Measured with OCCT 7.9 and 8.0, the adaptor's start is the first pole bit for bit and its ends never close up
    when the poles' do not: the two checks behind that are exercised with a stand-in adaptor, and OCCT's refusals
    that they mirror with real OCCT edges."""
    from polarcad.occt import convert

    from OCP.gp import gp_Pnt

    curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]])
    end = edges._plain_edge(polarcad.BezierCurve([[-1.0, 0.0], [0.0, 0.0]]))[1]  # a joint of tolerance Confusion
    assert end[2] == edges.CONFUSION
    with monkeypatch.context() as patched:  # the start 1e-6 off the first pole: a shared vertex too far
        patched.setattr(edges, "GeomAdaptor_Curve", _ShiftedAdaptor(0.0, lambda adaptor: gp_Pnt(1e-6, 0.0, 0.0)))
        assert edges._plain_edge(curve, end) is None
        edge, _ = edges._plain_edge(curve)  # a vertex of its own covers the gap
        assert BRep_Tool.Tolerance_s(TopExp.FirstVertex_s(edge)) == 2e-6
    with monkeypatch.context() as patched:  # the adaptor's ends within Confusion: OCCT's closed curve
        patched.setattr(edges, "GeomAdaptor_Curve", _ShiftedAdaptor(1.0, lambda adaptor: adaptor.Value(0.0)))
        assert edges._plain_edge(curve) is None
    with monkeypatch.context() as patched:  # a NaN end
        patched.setattr(edges, "GeomAdaptor_Curve", _ShiftedAdaptor(1.0, lambda adaptor: gp_Pnt(float("nan"), 0.0, 0.0)))
        assert edges._plain_edge(curve) is None
    geom = convert.geom_of(curve)
    far = edges._vertex(gp_Pnt(1e-6, 0.0, 0.0), 0.0)
    with pytest.raises(polarcad.OcctError, match="BRepBuilderAPI_DifferentsPointAndParameter"):
        edges._make_edge(geom, [0.0, 0.0, 0.0], [3.0, 1.0, 0.0], 0.0, 1.0, far)
    loop = convert.geom_of(polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [0.0, 0.0]]))
    with pytest.raises(polarcad.OcctError, match="BRepBuilderAPI_DifferentPointsOnClosedCurve"):
        edges._make_edge(loop, [0.0, 0.0, 0.0], [1e-6, 0.0, 0.0], 0.0, 1.0)


def test_distance_is_gp_pnt_distance_bit_for_bit() -> None:
    from OCP.gp import gp_Pnt

    rng = np.random.default_rng(13)
    for _ in range(2000):
        p, q = ((rng.normal(size=3) * 10.0 ** rng.uniform(-10, 10, 3)).tolist() for _ in range(2))
        if rng.uniform() < 0.3:
            q = (np.array(p) + rng.normal(size=3) * 1e-7).tolist()
        assert edges._distance(p, q) == gp_Pnt(*p).Distance(gp_Pnt(*q))


@st.composite
def _plain_candidates(draw) -> polarcad.BezierCurve:
    """Float64 polynomial Bezier curves around the plain path's limits: huge, tiny and equal coordinates, close ends."""
    degree, dim = draw(st.integers(1, 26)), draw(st.integers(1, 3))
    exponent = draw(st.sampled_from([-300, -8, 0, 8, 149, 150, 151, 300]))
    coordinates = st.floats(-(10.0**exponent), 10.0**exponent, allow_nan=False, allow_infinity=False, width=64) | st.sampled_from(
        [0.0, 1e150, -1e150, 1.0000000000000002e150]
    )
    points = np.array(draw(st.lists(st.lists(coordinates, min_size=dim, max_size=dim), min_size=degree + 1, max_size=degree + 1)))
    ends = draw(st.sampled_from(["free", "closed", "close", "at confusion"]))
    if ends != "free":
        points[-1] = points[0]
        points[-1, 0] += {"closed": 0.0, "close": 5e-8, "at confusion": 1e-7}[ends]
    return polarcad.BezierCurve(points)


@fuzz_settings(40)
@given(curve=_plain_candidates(), chained=st.booleans())
def test_the_plain_path_gives_the_general_paths_edge_or_error(curve: polarcad.BezierCurve, chained: bool) -> None:
    """For any float64 polynomial Bezier curve: the same edge field by field, or the same error, alone or after a piece."""
    with pytest.MonkeyPatch.context() as monkeypatch:
        before = polarcad.BezierCurve([[7.0] * curve.dim, [6.0] * curve.dim])
        if chained and edges._plain_edge(polarcad.BezierCurve([[7.0] * curve.dim, curve.points[0]])) is not None:
            before = polarcad.BezierCurve([[7.0] * curve.dim, curve.points[0]])  # ends where the curve starts: shared
        general, _ = _general(edges.to_topods_edges, [before, curve], monkeypatch=monkeypatch)
        try:
            plain = edges.to_topods_edges([before, curve])
        except polarcad.PolarcadError as error:
            assert type(error) is type(general) and str(error) == str(general)
            return
        assert not isinstance(general, Exception), f"the general path refuses what the plain path takes: {general}"
        assert [edge_fields(edge) for edge in plain] == [edge_fields(edge) for edge in general]
        if edges._plain_edge(curve) is not None:  # (a closed curve within Confusion of a point: OCCT 7.9 says invalid)
            assert BRepCheck_Analyzer(plain[1]).IsValid()
