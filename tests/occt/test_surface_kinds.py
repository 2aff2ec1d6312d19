"""OCCT's analytic surfaces as exact rational B-spline surfaces: checked against Geom_*Surface::Value (never an adaptor)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

pytest.importorskip("OCP")

import polarcad
from polarcad.core.bspline_surface import BSplineSurface
from polarcad.occt import surface_kinds
from polarcad.occt.surface_kinds import analytic_surface, native_surface, rectangle, surface_maps
from polarcad.occt.surfaces import is_valid, pole_grid, surface_from_occt, to_topods_face
from tests.hypothesis_settings import fuzz_settings

from OCP.BRepPrimAPI import BRepPrimAPI_MakeCone, BRepPrimAPI_MakeCylinder, BRepPrimAPI_MakeSphere, BRepPrimAPI_MakeTorus
from OCP.Geom import (
    Geom_BezierSurface,
    Geom_BSplineSurface,
    Geom_Circle,
    Geom_ConicalSurface,
    Geom_CylindricalSurface,
    Geom_Ellipse,
    Geom_Hyperbola,
    Geom_Line,
    Geom_OffsetSurface,
    Geom_Parabola,
    Geom_Plane,
    Geom_RectangularTrimmedSurface,
    Geom_SphericalSurface,
    Geom_SurfaceOfLinearExtrusion,
    Geom_SurfaceOfRevolution,
    Geom_ToroidalSurface,
    Geom_TrimmedCurve,
)
from OCP.gp import gp_Ax1, gp_Ax2, gp_Ax3, gp_Dir, gp_Pnt
from OCP.TopAbs import TopAbs_FACE
from OCP.TopExp import TopExp_Explorer

EPS = 2.0**-52
BOUND = 8.0
"""|S(map(u, v)) - Value(u, v)| <= BOUND eps S (S: the largest pole or frame-origin magnitude): analytic_surface's docstring."""

WORST: dict[str, float] = {}
"""The worst ratio error / (eps S) seen per kind (printed by test_report_worst, for the closing note)."""


def _frames() -> list[gp_Ax3]:
    left = gp_Ax3(gp_Pnt(1.0, -2.0, 3.5), gp_Dir(0.3, 0.4, 0.8), gp_Dir(0.8, 0.0, -0.3))
    left.YReverse()  # a left-handed frame: u still runs from XDirection to YDirection
    return [gp_Ax3(), gp_Ax3(gp_Pnt(1.0, -2.0, 3.5), gp_Dir(0.3, 0.4, 0.8), gp_Dir(0.8, 0.0, -0.3)), left,
            gp_Ax3(gp_Pnt(-1e3, 2e3, 0.5), gp_Dir(-1.0, 1.0, 0.25))]


def _ratio(geom, bounds, grid: int = 9) -> float:
    """max |S(map(u, v)) - Value(u, v)| / (eps S) on a grid x grid sample of the rectangle (its edges too)."""
    surface = analytic_surface(geom, bounds)
    assert isinstance(surface, BSplineSurface) and not surface.is_exact
    u_map, v_map = surface_maps(geom, bounds)
    box = rectangle(geom, bounds)
    us, vs = (values.ravel() for values in np.meshgrid(np.linspace(box.u0, box.u1, grid), np.linspace(box.v0, box.v1, grid)))
    points = surface.evaluate(u_map.to_curve(us), v_map.to_curve(vs))
    values = np.array([[p.X(), p.Y(), p.Z()] for p in (geom.Value(u, v) for u, v in zip(us, vs, strict=True))])
    origin = geom.Position().Location() if hasattr(geom, "Position") else gp_Pnt()
    scale = max(float(np.abs(surface.points).max()), abs(origin.X()), abs(origin.Y()), abs(origin.Z()))
    ratio = float(np.abs(points - values).max()) / (EPS * scale)
    kind = type(geom).__name__
    WORST[kind] = max(WORST.get(kind, 0.0), ratio)
    return ratio


RANGES = [(0.0, 2 * math.pi), (0.3, 0.3 + 2 * math.pi), (-1.0, 0.5), (2.0, 2.1), (-math.pi, 3.0)]


@pytest.mark.parametrize("frame", range(4))
def test_plane_cylinder_cone(frame: int) -> None:
    axes = _frames()[frame]
    assert _ratio(Geom_Plane(axes), (-2.0, 3.0, 0.5, 7.0)) <= BOUND
    for u0, u1 in RANGES:
        assert _ratio(Geom_CylindricalSurface(axes, 2.5), (u0, u1, -1.0, 4.0)) <= BOUND
        assert _ratio(Geom_ConicalSurface(axes, 0.4, 1.5), (u0, u1, -1.0, 3.0)) <= BOUND
        assert _ratio(Geom_ConicalSurface(axes, -0.7, 0.2), (u0, u1, 0.0, 0.1)) <= BOUND


def test_cone_through_its_apex() -> None:
    cone = Geom_ConicalSurface(_frames()[1], 0.4, 1.5)
    apex = -1.5 / math.sin(0.4)
    assert _ratio(cone, (0.0, 2 * math.pi, apex, 2.0)) <= BOUND  # the first row is the apex (up to round-off)
    surface = analytic_surface(cone, (0.0, 2 * math.pi, apex, 2.0))
    row = surface.points[:, 0]
    assert float(np.abs(row - row[0]).max()) <= 4 * EPS * float(np.abs(surface.points).max())
    assert _ratio(cone, (0.0, math.pi, apex - 1.0, apex + 1.0)) <= BOUND  # the apex inside


@pytest.mark.parametrize("frame", range(4))
def test_sphere_and_torus(frame: int) -> None:
    axes = _frames()[frame]
    sphere = Geom_SphericalSurface(axes, 1.7)
    assert _ratio(sphere, None) <= BOUND  # both poles
    for u0, u1 in RANGES:
        assert _ratio(sphere, (u0, u1, -0.4, 1.2)) <= BOUND
        assert _ratio(Geom_ToroidalSurface(axes, 3.0, 1.0), (u0, u1, *RANGES[(int(u1) + 1) % 5])) <= BOUND
    assert _ratio(Geom_ToroidalSurface(axes, 3.0, 1.0), None) <= BOUND
    assert _ratio(Geom_ToroidalSurface(axes, 1.0, 2.5), None) <= BOUND  # a spindle torus


def test_sphere_poles_are_rows_at_the_pole() -> None:
    surface = analytic_surface(Geom_SphericalSurface(gp_Ax3(), 2.0), None)
    assert surface.degrees == (2, 2) and surface.points.shape == (9, 5, 3)
    for column, z in ((0, -2.0), (-1, 2.0)):
        row = surface.points[:, column]
        assert np.all(row[:, 2] == z) and float(np.abs(row[:, :2]).max()) <= 2 * EPS  # OCCT's R cos(pi/2) from the axis
    assert np.array_equal(surface.points[0], surface.points[-1])  # a whole turn closes bit for bit


def _basis_curves() -> list[tuple[object, tuple[float, float]]]:
    """Meridians in the xz plane (x > 0) with a range of their native parameters."""
    circle = Geom_Circle(gp_Ax2(gp_Pnt(3.0, 0.0, 0.0), gp_Dir(0.0, 1.0, 0.0)), 1.0)
    ellipse = Geom_Ellipse(gp_Ax2(gp_Pnt(4.0, 0.0, 1.0), gp_Dir(0.0, 1.0, 0.0)), 2.0, 0.5)
    hyperbola = Geom_Hyperbola(gp_Ax2(gp_Pnt(4.0, 0.0, 0.0), gp_Dir(0.0, 1.0, 0.0)), 1.0, 0.5)
    line = Geom_Line(gp_Pnt(1.0, 0.0, 0.0), gp_Dir(1.0, 0.0, 2.0))
    parabola = Geom_Parabola(gp_Ax2(gp_Pnt(2.0, 0.0, 0.0), gp_Dir(0.0, 1.0, 0.0)), 0.5)
    bezier = polarcad.to_occt(polarcad.BezierCurve([[1, 0, 0], [2, 0, 1], [1.5, 0, 2], [3, 0, 3]], [1.0, 2.0, 0.5, 1.0]))
    spline = polarcad.to_occt(polarcad.BSplineCurve([[1, 0, 0], [2, 0, 1], [1.5, 0, 2], [3, 0, 3], [2, 0, 4]],
                                                    [0, 0, 0, 0.4, 0.7, 1, 1, 1]))
    periodic = polarcad.to_occt(polarcad.BSplineCurve([[2, 0, 0], [3, 0, 1], [2, 0, 2], [1, 0, 1], [2, 0, 0]],
                                                      [-1, 0, 0, 1, 2, 3, 3, 4]))
    periodic.SetPeriodic()
    return [(circle, (0.0, 2 * math.pi)), (circle, (-1.0, 2.0)), (ellipse, (0.5, 5.0)), (hyperbola, (-1.5, 2.0)),
            (line, (-0.5, 2.0)), (parabola, (-1.0, 1.5)), (bezier, (0.0, 1.0)), (bezier, (0.2, 0.7)),
            (spline, (0.1, 0.9)), (periodic, (-0.5, 1.5)), (Geom_TrimmedCurve(circle, 0.0, 2.0), (0.5, 1.5))]


@pytest.mark.parametrize("case", range(11))
def test_revolution_and_extrusion(case: int) -> None:
    basis, (low, high) = _basis_curves()[case]
    for axis in (gp_Ax1(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0)), gp_Ax1(gp_Pnt(1.0, 2.0, -1.0), gp_Dir(0.3, -0.5, 1.0))):
        for u0, u1 in RANGES:
            assert _ratio(Geom_SurfaceOfRevolution(basis, axis), (u0, u1, low, high)) <= BOUND
    for direction in (gp_Dir(0.0, 1.0, 0.0), gp_Dir(0.2, -0.7, 0.4)):
        assert _ratio(Geom_SurfaceOfLinearExtrusion(basis, direction), (low, high, -2.0, 3.0)) <= BOUND


def test_default_bounds_of_revolution_and_trimmed_surface() -> None:
    circle = Geom_Circle(gp_Ax2(gp_Pnt(3.0, 0.0, 0.0), gp_Dir(0.0, 1.0, 0.0)), 1.0)
    revolution = Geom_SurfaceOfRevolution(circle, gp_Ax1(gp_Pnt(0.0, 0.0, 0.0), gp_Dir(0.0, 0.0, 1.0)))
    assert _ratio(revolution, None) <= BOUND  # a torus: both directions whole turns
    trimmed = Geom_RectangularTrimmedSurface(Geom_CylindricalSurface(gp_Ax3(), 2.0), 0.5, 2.0, -1.0, 1.0)
    geom, bounds = native_surface(trimmed)
    assert isinstance(geom, Geom_CylindricalSurface) and bounds == (0.5, 2.0, -1.0, 1.0)
    assert analytic_surface(geom, bounds).u_domain == (0.5, 2.0)


def _first_face(shape, kind):
    explorer = TopExp_Explorer(shape, TopAbs_FACE)
    while explorer.More():
        geom, bounds = native_surface(explorer.Current())
        if isinstance(geom, kind):
            return geom, bounds
        explorer.Next()
    raise AssertionError(f"no face on a {kind.__name__}")


def test_faces_of_primitives_over_their_uv_bounds() -> None:
    cases = [(BRepPrimAPI_MakeCylinder(2.0, 3.0).Shape(), Geom_CylindricalSurface),
             (BRepPrimAPI_MakeCone(1.0, 0.0, 2.0).Shape(), Geom_ConicalSurface),
             (BRepPrimAPI_MakeSphere(1.5, 1.0).Shape(), Geom_SphericalSurface),
             (BRepPrimAPI_MakeTorus(3.0, 1.0).Shape(), Geom_ToroidalSurface)]
    for shape, kind in cases:
        geom, bounds = _first_face(shape, kind)
        assert _ratio(geom, bounds) <= BOUND
        surface = analytic_surface(geom, bounds)
        assert surface.u_domain == (bounds.u0, bounds.u1) and surface.v_domain == (bounds.v0, bounds.v1)
    face = TopExp_Explorer(BRepPrimAPI_MakeSphere(1.5).Shape(), TopAbs_FACE).Current()  # a face itself: its UV bounds
    assert analytic_surface(face) == analytic_surface(*native_surface(face))
    assert surface_maps(face) == surface_maps(*native_surface(face))


def test_a_moved_face_gives_its_moved_surface() -> None:
    from OCP.BRepBuilderAPI import BRepBuilderAPI_Transform
    from OCP.gp import gp_Trsf, gp_Vec

    move = gp_Trsf()
    move.SetTranslation(gp_Vec(1.0, 2.0, 3.0))
    shape = BRepBuilderAPI_Transform(BRepPrimAPI_MakeCylinder(2.0, 3.0).Shape(), move, False).Shape()  # a located copy
    geom, bounds = _first_face(shape, Geom_CylindricalSurface)
    assert xyz_of(geom.Position().Location()) == [1.0, 2.0, 3.0]
    assert _ratio(geom, bounds) <= BOUND


def _periodic_bspline(geom, v_range: tuple[float, float] | None) -> Geom_BSplineSurface:
    """OCCT's own B-spline form of ``geom`` made periodic in u (and in v when ``v_range`` is None: a torus)."""
    from OCP.GeomConvert import GeomConvert

    whole = geom if v_range is None else Geom_RectangularTrimmedSurface(geom, 0.0, 2 * math.pi, *v_range)
    spline = GeomConvert.SurfaceToBSplineSurface_s(whole)
    spline.SetUPeriodic()
    if v_range is None:
        spline.SetVPeriodic()
    return spline


TURN = 2 * math.pi
PERIODIC_BOXES = [(5.0, 5.0 + math.pi, 0.5, 4.0), (TURN + 0.5, TURN + 2.0, 1.0, 2.0), (-7.0, -5.0, 0.0, 5.0),
                  (-0.5, 0.5, 0.0, 5.0), (1.0, 1.0 + TURN, 0.0, 5.0)]
"""Rectangles past a periodic surface's first period [0, 2 pi] in u: straddling the seam, a later or earlier period, a whole turn."""


@pytest.mark.parametrize("torus", [False, True])
@pytest.mark.parametrize("box", PERIODIC_BOXES)
def test_a_periodic_bspline_over_any_period(box: tuple[float, float, float, float], torus: bool) -> None:
    """A face (or bounds) past the first period of a periodic B-spline: its surface over those native parameters.

    Was: InvalidParameterError, the rectangle outside the unperiodized [0, 2 pi]. Now the point at (u, v) is
    OCCT's periodic Value(u, v) within BOUND eps max|P| (measured worst 2.6, both ways on the torus).
    """
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace
    from OCP.BRepTools import BRepTools

    spline = _periodic_bspline(Geom_ToroidalSurface(gp_Ax3(), 3.0, 1.0), None) if torus else _periodic_bspline(
        Geom_CylindricalSurface(gp_Ax3(), 2.0), (0.0, 5.0))
    boxes = [box] + ([(1.0, 2.0, *box[:2])] if torus else [])  # the same past the v period too
    for rectangle_ in boxes:
        face = BRepBuilderAPI_MakeFace(spline, *rectangle_, 1e-7).Face()
        for bounds, surface in ((BRepTools.UVBounds_s(face), surface_from_occt(face)),
                                (rectangle_, surface_from_occt(spline, rectangle_))):
            assert isinstance(surface, BSplineSurface)
            assert surface.u_domain == bounds[:2] and surface.v_domain == bounds[2:]
            us, vs = (grid.ravel() for grid in np.meshgrid(np.linspace(*bounds[:2], 9), np.linspace(*bounds[2:], 9)))
            expected = np.array([xyz_of(spline.Value(u, v)) for u, v in zip(us, vs, strict=True)])
            error = float(np.abs(surface.evaluate(us, vs) - expected).max()) / (EPS * float(np.abs(surface.points).max()))
            WORST["periodic B-spline"] = max(WORST.get("periodic B-spline", 0.0), error)
            assert error <= BOUND
            if bounds[1] - bounds[0] == TURN:  # a whole turn from u = 1: closed bit for bit (one seam edge)
                start, end = surface.iso_u(bounds[0]), surface.iso_u(bounds[1])
                assert start.points.tobytes() == end.points.tobytes()
                assert is_valid(to_topods_face(surface))


def xyz_of(point) -> list[float]:
    return [point.X(), point.Y(), point.Z()]


def test_the_map_is_needed() -> None:
    """Evaluated at the native angle instead of its mapped parameter, the cylinder misses OCCT's point: the check can fail."""
    geom = Geom_CylindricalSurface(gp_Ax3(), 1.0)
    surface = analytic_surface(geom, (0.0, math.pi / 2, 0.0, 1.0))
    point = geom.Value(0.3, 0.5)
    assert float(np.abs(surface(0.3, 0.5) - [point.X(), point.Y(), point.Z()]).max()) > 1e-3


def test_refusals() -> None:
    cylinder = Geom_CylindricalSurface(gp_Ax3(), 1.0)
    with pytest.raises(polarcad.UnsupportedCurveError, match="Geom_OffsetSurface is neither polynomial nor rational"):
        native_surface(Geom_OffsetSurface(cylinder, 0.5))
    with pytest.raises(polarcad.UnsupportedCurveError, match="expected one of the analytic surfaces"):
        analytic_surface(Geom_BezierSurface(pole_grid(np.zeros((2, 2, 3)))), (0.0, 1.0, 0.0, 1.0))
    with pytest.raises(polarcad.InvalidParameterError, match="infinite that way"):
        analytic_surface(cylinder)
    with pytest.raises(polarcad.InvalidParameterError, match="increasing interval"):
        analytic_surface(cylinder, (1.0, 0.0, 0.0, 1.0))
    with pytest.raises(polarcad.InvalidParameterError, match="must be a finite real number"):
        analytic_surface(cylinder, (0.0, float("nan"), 0.0, 1.0))
    with pytest.raises(polarcad.InvalidParameterError, match="finite real number"):
        analytic_surface(cylinder, (0.0, True, 0.0, 1.0))
    with pytest.raises(polarcad.InvalidParameterError, match="four numbers"):
        analytic_surface(cylinder, (0.0, 1.0, 0.0))
    with pytest.raises(polarcad.InvalidParameterError, match="more than one turn"):
        analytic_surface(cylinder, (0.0, 7.0, 0.0, 1.0))
    with pytest.raises(polarcad.InvalidParameterError, match=r"a sphere's v \(latitude\) lies in \[-pi/2, pi/2\]"):
        analytic_surface(Geom_SphericalSurface(gp_Ax3(), 1.0), (0.0, 1.0, 0.0, 1.6))
    with pytest.raises(polarcad.UnsupportedCurveError, match="got int"):
        native_surface(3)


_BOUND_VALUES = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.booleans(), st.text(max_size=3), st.none(),
                          st.integers(-10**120, 10**120), st.lists(st.floats(), max_size=2),
                          st.builds(np.array, st.floats()), st.builds(np.array, st.lists(st.floats(), max_size=5)))


@fuzz_settings(60)
@given(st.one_of(st.lists(_BOUND_VALUES, min_size=0, max_size=5), _BOUND_VALUES))
def test_any_bounds_are_checked_before_occt(bounds) -> None:
    """Whatever the bounds, a surface or a clear InvalidParameterError (never NaN handed to OCCT, never another error)."""
    cylinder = Geom_CylindricalSurface(gp_Ax3(), 1.0)
    bezier = Geom_BezierSurface(pole_grid(np.arange(12.0).reshape(2, 2, 3)))
    for call in (lambda: analytic_surface(cylinder, bounds), lambda: surface_from_occt(bezier, bounds)):
        try:
            result = call()
        except polarcad.InvalidParameterError:
            continue
        assert np.isfinite(np.asarray(result.points, dtype=float)).all()


def test_supported_names_every_kind() -> None:
    for kind in surface_kinds.ANALYTIC:
        assert kind.__name__ in surface_kinds.SUPPORTED


def test_report_worst() -> None:
    """Prints the worst ratios per kind (run with -s for the closing note's figures)."""
    print({kind: round(value, 2) for kind, value in sorted(WORST.items())})
    assert all(value <= BOUND for value in WORST.values())
