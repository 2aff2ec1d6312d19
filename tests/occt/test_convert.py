"""polarcad.occt.convert: curves <-> Geom_BezierCurve / Geom_TrimmedCurve / edges, and their errors."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt import compat, convert
from tests.occt.support import raw_geom, xyz

from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeFace, BRepBuilderAPI_Transform
from OCP.Geom import Geom_Circle, Geom_Line, Geom_OffsetCurve, Geom_TrimmedCurve
from OCP.gp import gp_Ax1, gp_Ax2, gp_Dir, gp_Pln, gp_Trsf, gp_Vec

RNG = np.random.default_rng(5)


def test_to_occt_keeps_every_pole_and_weight_bit_for_bit() -> None:
    for rational in (False, True):
        curve = polarcad.BezierCurve(RNG.normal(size=(8, 3)) * 1e3, RNG.uniform(0.5, 2, 8) if rational else None)
        geom = polarcad.to_occt(curve)
        assert geom.Degree() == 7 and geom.IsRational() == rational
        poles = np.array([xyz(geom.Pole(i)) for i in range(1, 9)])
        assert poles.tobytes() == np.ascontiguousarray(curve.points).tobytes()
        if rational:
            assert np.array([geom.Weight(i) for i in range(1, 9)]).tobytes() == curve.weights.tobytes()
        assert polarcad.from_occt(geom) == curve


def test_low_dimensions_are_embedded_with_zeros() -> None:
    geom = polarcad.to_occt(polarcad.BezierCurve([[1.0, 2.0], [3.0, 4.0]]))
    assert xyz(geom.Pole(2)).tolist() == [3.0, 4.0, 0.0]
    geom = polarcad.to_occt(polarcad.BezierCurve([[1.0], [3.0]]))
    assert xyz(geom.Pole(2)).tolist() == [3.0, 0.0, 0.0]


def test_exact_curves_are_rounded_to_nearest() -> None:
    geom = polarcad.to_occt(polarcad.BezierCurve([[Fraction(1, 3)], [Fraction(1)]]))
    assert geom.Pole(1).X() == 1 / 3


def test_degree_25_is_exported() -> None:
    geom = polarcad.to_occt(polarcad.BezierCurve(RNG.normal(size=(26, 3))))
    assert geom.Degree() == 25


@pytest.mark.parametrize(
    ("curve", "error", "message"),
    [
        (
            polarcad.BezierCurve(np.ones((27, 3))),
            polarcad.DegreeLimitError,
            r"degree at most 25 \(26 control points per span\), got degree 26",
        ),
        (polarcad.BezierCurve([[1.0, 2.0]]), polarcad.DegenerateCurveError, r"single point \(degree 0\)"),
        (polarcad.BezierCurve(np.ones((3, 4))), polarcad.InvalidCurveError, r"expected dim 1, 2 or 3, got dim 4"),
        ("not a curve", polarcad.UnsupportedCurveError, r"must be a polarcad.BezierCurve or BSplineCurve, got str"),
    ],
)
def test_to_occt_refuses_what_occt_cannot_hold(curve, error, message: str) -> None:
    with pytest.raises(error, match=message):
        polarcad.to_occt(curve)


def test_degree_limit_error_is_a_polarcad_value_error() -> None:
    assert issubclass(polarcad.DegreeLimitError, (polarcad.PolarcadError, ValueError))


def test_from_occt_applies_a_trim_and_an_edge_range_exactly() -> None:
    curve = polarcad.BezierCurve(RNG.normal(size=(6, 3)))
    geom = raw_geom(curve)
    assert polarcad.from_occt(Geom_TrimmedCurve(geom, 0.2, 0.7)) == curve.segment(0.2, 0.7)
    assert polarcad.from_occt(BRepBuilderAPI_MakeEdge(geom, 0.1, 0.4).Edge()) == curve.segment(0.1, 0.4)
    assert polarcad.from_occt(BRepBuilderAPI_MakeEdge(geom).Edge()) == curve


def test_from_occt_applies_the_edge_location() -> None:
    curve = polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [2.0, 0.0, 0.0]])
    edge = BRepBuilderAPI_MakeEdge(raw_geom(curve)).Edge()
    move = gp_Trsf()
    move.SetTranslation(gp_Vec(0.0, 0.0, 5.0))
    moved = edge.Moved(compat_location(move))
    np.testing.assert_array_equal(polarcad.from_occt(moved).points[:, 2], [5.0, 5.0, 5.0])
    copied = BRepBuilderAPI_Transform(edge, move, True).Shape()
    np.testing.assert_array_equal(polarcad.from_occt(copied).points[:, 2], [5.0, 5.0, 5.0])


def compat_location(transformation):
    from OCP.TopLoc import TopLoc_Location

    return TopLoc_Location(transformation)


def test_from_occt_names_what_it_cannot_convert() -> None:
    circle = Geom_Circle(gp_Ax2(), 1.0)
    offset = Geom_OffsetCurve(circle, 0.5, gp_Dir(0, 0, 1))
    with pytest.raises(polarcad.UnsupportedCurveError, match="Geom_OffsetCurve is not a polynomial or rational curve"):
        polarcad.from_occt(offset)
    with pytest.raises(polarcad.UnsupportedCurveError, match="Geom_OffsetCurve is not a polynomial or rational curve"):
        polarcad.from_occt(BRepBuilderAPI_MakeEdge(offset).Edge())
    face = BRepBuilderAPI_MakeFace(gp_Pln(), 0.0, 1.0, 0.0, 1.0).Face()
    with pytest.raises(polarcad.UnsupportedCurveError, match="a shape of type TopAbs_FACE"):
        convert.from_occt(face)  # the curve layer refuses faces; polarcad.from_occt gives their surface (issue 16)
    plane = polarcad.from_occt(face)
    assert isinstance(plane, polarcad.BSplineSurface) and plane.degrees == (1, 1)
    with pytest.raises(polarcad.UnsupportedCurveError, match="got int"):
        polarcad.from_occt(3)
    with pytest.raises(polarcad.UnsupportedCurveError, match="a bare Geom_Line is infinite"):
        polarcad.from_occt(Geom_Line(gp_Ax1()))
    assert issubclass(polarcad.UnsupportedCurveError, TypeError)


def test_from_occt_refuses_the_nan_poles_occt_accepts() -> None:
    geom = raw_geom(polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]))
    geom.SetPole(2, compat.gp_Pnt(float("nan"), 1.0, 0.0))
    message = r"the Geom_BezierCurve does not make a curve: control points must be finite, got nan"
    with pytest.raises(polarcad.InvalidCurveError, match=message):
        polarcad.from_occt(geom)


def test_ocp_version_is_reported() -> None:
    assert compat.ocp_version().startswith("cadquery-ocp")
    assert compat.OCP_MAJOR in (7, 8)
    assert convert.MAX_DEGREE == 25


def test_the_plain_case_needs_no_more_checks_than_the_coordinate_limit() -> None:
    """_plain_bezier_poles skips occt_weights' knot and derivative checks: they hold for every plain curve."""
    from polarcad.occt import helpers

    for degree in range(1, convert.MAX_DEGREE + 1):  # knots [0, 1]: the shortest span 1
        assert helpers.derivative_scale(helpers.MAX_COORDINATE, degree, 1.0) <= helpers.MAX_DERIVATIVE_SCALE
    assert 1.0 < helpers.INFINITE


def _poles(array) -> np.ndarray:
    return np.array([xyz(array.Value(i)) for i in range(array.Lower(), array.Upper() + 1)])


@pytest.mark.parametrize("dim", [1, 2, 3])
@pytest.mark.parametrize("degree", [1, 2, 3, 12, 25])
def test_plain_poles_are_the_exported_poles_bit_for_bit(degree: int, dim: int) -> None:
    rng = np.random.default_rng(10 * degree + dim)
    curve = polarcad.BezierCurve(rng.normal(size=(degree + 1, dim)) * 10.0 ** rng.uniform(-300, 149, (degree + 1, dim)))
    plain = convert._plain_bezier_poles(curve)
    assert plain is not None
    poles, start, end, point = plain
    geom = polarcad.to_occt(curve)
    exported = np.array([xyz(geom.Pole(i)) for i in range(1, degree + 2)])
    assert (poles.Lower(), poles.Upper()) == (1, degree + 1)
    assert _poles(poles).tobytes() == exported.tobytes()
    assert np.array([start, end]).tobytes() == exported[[0, -1]].tobytes() and xyz(point).tobytes() == exported[-1].tobytes()
    assert convert.exportable(curve) is curve and convert.occt_weights(curve) is None


def test_the_scratch_poles_and_point_are_copied_by_occt() -> None:
    """The scratch array and point are reused: Geom_BezierCurve and BRep_Builder::MakeVertex must copy them."""
    from OCP.BRep import BRep_Builder, BRep_Tool
    from OCP.Geom import Geom_BezierCurve
    from OCP.TopoDS import TopoDS_Vertex

    poles, _, _, point = convert._plain_bezier_poles(polarcad.BezierCurve([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]))
    geom = Geom_BezierCurve(poles)
    vertex = TopoDS_Vertex()
    BRep_Builder().MakeVertex(vertex, point, 1e-7)
    again, _, _, same_point = convert._plain_bezier_poles(polarcad.BezierCurve([[-1.0, -2.0, -3.0], [-4.0, -5.0, -6.0]]))
    assert again is poles and same_point is point  # the same scratch objects, refilled
    assert _poles(again).tolist() == [[-1.0, -2.0, -3.0], [-4.0, -5.0, -6.0]]
    assert [xyz(geom.Pole(i)).tolist() for i in (1, 2)] == [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]
    assert xyz(BRep_Tool.Pnt_s(vertex)).tolist() == [4.0, 5.0, 6.0]


def test_each_thread_has_its_own_scratch() -> None:
    from concurrent.futures import ThreadPoolExecutor

    curve = polarcad.BezierCurve([[0.0], [1.0]])
    mine = convert._plain_bezier_poles(curve)
    with ThreadPoolExecutor(1) as pool:
        theirs = pool.submit(convert._plain_bezier_poles, curve).result()
    assert mine[0] is not theirs[0] and mine[3] is not theirs[3]


@pytest.mark.parametrize(
    "curve",
    [
        polarcad.BezierCurve([[0.0], [1.0]]).to_exact(),
        polarcad.BezierCurve([[0.0], [1.0]], [1.0, 2.0]),
        polarcad.BezierCurve([[0.0, 1.0]]),
        polarcad.BezierCurve(np.arange(27.0)[:, None]),
        polarcad.BezierCurve(np.ones((2, 4))),
        polarcad.BezierCurve([[0.0], [1.0000000000000002e150]]),
        polarcad.BezierCurve([[0.0, -1e151], [1.0, 0.0]]),
        polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 0.0, 2e150]]),
        polarcad.BezierCurve._trusted(np.array([[0.0, 1.0], [float("nan"), 2.0]]), None, False),
        polarcad.BezierCurve._trusted(np.array([[0.0], [1.0], [float("inf")]]), None, False),
        polarcad.BSplineCurve([[0.0], [1.0], [3.0]], [0.0, 0.0, 0.5, 1.0, 1.0]),
        "not a curve",
    ],
)
def test_plain_poles_are_none_where_exportable_changes_or_refuses_the_curve(curve) -> None:
    assert convert._plain_bezier_poles(curve) is None
