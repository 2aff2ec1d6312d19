"""polarcad surfaces <-> OCCT: bit-for-bit poles, Value agreement in eps * scale, exact faces that BRepCheck accepts."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

pytest.importorskip("OCP")

import polarcad
from polarcad import interop
from polarcad.core.bspline_surface import BSplineSurface
from polarcad.core.surface import BezierSurface
from polarcad.occt import helpers, surface_kinds, surfaces
from polarcad.occt.surfaces import iso_edges, surface_from_occt, surface_to_occt, to_topods_face
from tests.hypothesis_settings import fuzz_settings

from OCP.BRep import BRep_Tool
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.Geom import Geom_BezierSurface, Geom_BSplineSurface, Geom_ConicalSurface, Geom_SphericalSurface, Geom_ToroidalSurface
from OCP.gp import gp_Ax3
from OCP.TopAbs import TopAbs_EDGE, TopAbs_REVERSED, TopAbs_VERTEX
from OCP.TopExp import TopExp_Explorer
from OCP.TopoDS import TopoDS

EPS = 2.0**-52
WORST = {"value": 0.0}
"""The worst ratio |Value - evaluate| / ((m + n) eps S) seen (printed by test_report, for the closing note)."""
FACES = {"valid": 0, "made": 0, "occt_valid": 0}
"""How many faces BRepCheck found valid: ours, and OCCT's own BRepBuilderAPI_MakeFace on the same surfaces."""


def _bezier(rng: np.random.Generator, m: int, n: int, rational: bool, dim: int = 3) -> BezierSurface:
    weights = rng.uniform(0.25, 4.0, size=(m + 1, n + 1)) if rational else None
    return BezierSurface(rng.normal(size=(m + 1, n + 1, dim)) * 10.0 ** rng.uniform(-2, 3), weights)


def _knots(rng: np.random.Generator, count: int, degree: int, clamped: bool) -> np.ndarray:
    inner = np.sort(rng.uniform(-1.0, 2.0, size=count - degree - 1))
    if degree >= 2 and inner.size >= 2 and rng.uniform() < 0.5:  # a double knot
        inner[1] = inner[0]
    if clamped:
        return np.concatenate([[-1.0] * (degree + 1), inner, [2.0] * (degree + 1)])
    return np.concatenate([np.sort(rng.uniform(-3.0, -1.0, size=degree + 1)), inner, np.sort(rng.uniform(2.0, 4.0, size=degree + 1))])


def _bspline(rng: np.random.Generator, m: int, n: int, rational: bool, clamped: bool = True) -> BSplineSurface:
    rows, columns = m + 1 + int(rng.integers(0, 4)), n + 1 + int(rng.integers(0, 4))
    weights = rng.uniform(0.25, 4.0, size=(rows, columns)) if rational else None
    return BSplineSurface(rng.normal(size=(rows, columns, 3)), _knots(rng, rows, m, clamped), _knots(rng, columns, n, clamped), weights)


def _read_back(geom, surface) -> None:
    """Every pole, weight and knot of ``geom`` equals the surface's, bit for bit (OCCT's 1-based (u, v) indices)."""
    points = np.array([[surfaces.xyz(geom.Pole(i, j)) for j in range(1, geom.NbVPoles() + 1)] for i in range(1, geom.NbUPoles() + 1)])
    expected = np.zeros((*surface.points.shape[:2], 3))
    expected[:, :, : surface.dim] = np.asarray(surface.points, dtype=float)
    assert points.tobytes() == expected.tobytes()
    if surface.weights is not None:
        weights = np.array([[geom.Weight(i, j) for j in range(1, geom.NbVPoles() + 1)] for i in range(1, geom.NbUPoles() + 1)])
        assert weights.tobytes() == np.asarray(surface.weights, dtype=float).tobytes()
    if isinstance(surface, BSplineSurface):
        for direction, knots in (("u", surface.u_knots), ("v", surface.v_knots)):
            assert np.array(surface_kinds._knot_vector(geom, direction)).tobytes() == np.asarray(knots, dtype=float).tobytes()


@pytest.mark.parametrize("degrees", [(1, 1), (2, 3), (5, 1), (25, 1), (1, 25), (13, 8), (25, 25)])
@pytest.mark.parametrize("rational", [False, True])
def test_bezier_round_trip_is_bit_for_bit(degrees: tuple[int, int], rational: bool) -> None:
    rng = np.random.default_rng(sum(degrees) + rational)
    surface = _bezier(rng, *degrees, rational)
    geom = surface_to_occt(surface)
    assert isinstance(geom, Geom_BezierSurface) and (geom.UDegree(), geom.VDegree()) == degrees
    _read_back(geom, surface)
    assert surface_from_occt(geom) == surface


@pytest.mark.parametrize("clamped", [True, False])
@pytest.mark.parametrize("rational", [False, True])
def test_bspline_round_trip_is_bit_for_bit(clamped: bool, rational: bool) -> None:
    rng = np.random.default_rng(7 + 2 * clamped + rational)
    for degrees in ((1, 1), (3, 2), (25, 4), (2, 25)):
        surface = _bspline(rng, *degrees, rational, clamped)
        geom = surface_to_occt(surface)
        assert isinstance(geom, Geom_BSplineSurface) and (geom.UDegree(), geom.VDegree()) == degrees
        assert geom.IsURational() or geom.IsVRational() or not rational
        _read_back(geom, surface)
        assert surface_from_occt(geom) == surface


@fuzz_settings(40)
@given(st.integers(1, 25), st.integers(1, 25), st.booleans(), st.booleans(), st.integers(0, 2**32 - 1))
def test_any_surface_goes_to_occt_and_back_bit_for_bit(m: int, n: int, bspline: bool, rational: bool, seed: int) -> None:
    rng = np.random.default_rng(seed)
    surface = _bspline(rng, m, n, rational, clamped=bool(seed % 2)) if bspline else _bezier(rng, m, n, rational)
    geom = surface_to_occt(surface)
    _read_back(geom, surface)
    assert surface_from_occt(geom) == surface


def test_exact_and_planar_surfaces() -> None:
    exact = BezierSurface([[[Fraction(1, 3), 0], [0, 1]], [[1, 0], [1, Fraction(2, 7)]]], [[1, Fraction(1, 2)], [2, 1]])
    geom = surface_to_occt(exact)
    _read_back(geom, exact.to_float())  # rounded to the nearest float64, lifted to z = 0
    assert surface_from_occt(geom).points[:, :, 2].tolist() == [[0.0, 0.0], [0.0, 0.0]]
    tiny = BezierSurface(np.random.default_rng(3).normal(size=(3, 2, 3)), np.full((3, 2), 2.0**-100) * [1.0, 2.0])
    weights = np.array([[surface_to_occt(tiny).Weight(i, j) for j in (1, 2)] for i in (1, 2, 3)])
    assert weights.tolist() == [[0.5, 1.0]] * 3  # scaled by one power of two: the same surface


def _scale_ratio(surface, geom, grid: int = 11) -> float:
    """max |Value(u, v) - evaluate(u, v)| / ((m + n) eps S), S the absolute homogeneous poles' evaluation over the weight."""
    if isinstance(surface, BezierSurface):
        (u0, u1), (v0, v1) = (0.0, 1.0), (0.0, 1.0)
        absolute = BezierSurface(np.abs(surface.homogeneous_points))
    else:
        (u0, u1), (v0, v1) = surface.u_domain, surface.v_domain
        absolute = BSplineSurface(np.abs(surface.homogeneous_points), surface.u_knots, surface.v_knots)
    us, vs = (values.ravel() for values in np.meshgrid(np.linspace(u0, u1, grid), np.linspace(v0, v1, grid)))
    mine = surface.evaluate(us, vs)
    theirs = np.array([surfaces.xyz(geom.Value(u, v)) for u, v in zip(us.tolist(), vs.tolist(), strict=True)])
    scale = absolute.evaluate(us, vs)
    weight = np.ones(len(us)) if surface.weights is None else np.abs(
        (BezierSurface if isinstance(surface, BezierSurface) else BSplineSurface)(
            surface.homogeneous_points[:, :, -1:], *([] if isinstance(surface, BezierSurface) else [surface.u_knots, surface.v_knots])
        ).evaluate(us, vs)[:, 0])
    bound = sum(surface.degrees) * EPS * (scale[:, :3] + np.abs(mine) * scale[:, 3:]) / weight[:, None]
    ratio = float(np.max(np.divide(np.abs(theirs - mine), bound, out=np.zeros_like(bound), where=bound > 0)))
    WORST["value"] = max(WORST["value"], ratio)
    return ratio


VALUE_BOUND = 2.0
"""OCCT's Value against polarcad's evaluate: within 2 (m + n) eps S (both are backward stable, each within (m + n) eps S)."""


@pytest.mark.parametrize("degree", range(1, 26))
@pytest.mark.parametrize("rational", [False, True])
def test_value_agrees_with_evaluate(degree: int, rational: bool) -> None:
    rng = np.random.default_rng(100 * degree + rational)
    for degrees in ((degree, degree), (degree, 26 - degree)):
        surface = _bezier(rng, *degrees, rational)
        assert _scale_ratio(surface, surface_to_occt(surface)) <= VALUE_BOUND
    spline = _bspline(rng, degree, max(1, degree // 3), rational)
    assert _scale_ratio(spline, surface_to_occt(spline)) <= VALUE_BOUND


PATCH_BOUND = 1.0
"""An exported patch's Value(s, t) against the original's evaluate at (a + (b - a) s, c + (d - c) t): within
PATCH_BOUND (m + n) eps (4 S + 4 S_patch + S_Q) (the original's evaluation, the patch's poles, OCCT's evaluation)."""


def _patch_ratio(surface: BezierSurface, a: float, b: float, c: float, d: float) -> float:
    from polarcad.core.kernels import surface as kernel

    patch = surface.patch(a, b, c, d)
    geom = surface_to_occt(patch)
    ss, ts = (values.ravel() for values in np.meshgrid(np.arange(9) / 8, np.arange(9) / 8))
    us, vs = a + (b - a) * ss, c + (d - c) * ts  # dyadic: exact
    mine = surface.evaluate(us, vs)
    theirs = np.array([surfaces.xyz(geom.Value(s, t)) for s, t in zip(ss.tolist(), ts.tolist(), strict=True)])
    grid = np.asarray(surface.homogeneous_points, dtype=float)
    scale = (4 * kernel.evaluate_error_scale(grid, us, vs)
             + 4 * kernel.evaluate_error_scale(kernel.patch_error_scale(grid, a, b, c, d), ss, ts)
             + kernel.evaluate_error_scale(np.asarray(patch.homogeneous_points, dtype=float), ss, ts))
    weight = np.abs(kernel.evaluate(grid[:, :, -1:], us, vs)[:, 0])
    bound = sum(surface.degrees) * EPS * (scale[:, :3] + np.abs(mine) * scale[:, 3:]) / weight[:, None]
    ratio = float(np.max(np.divide(np.abs(theirs - mine), bound, out=np.zeros_like(bound), where=bound > 0)))
    WORST["patch"] = max(WORST.get("patch", 0.0), ratio)
    return ratio


@pytest.mark.parametrize("degrees", [(1, 1), (3, 2), (10, 10), (25, 3), (25, 25)])
@pytest.mark.parametrize("rational", [False, True])
def test_exported_patches_agree_inside_reversed_and_extrapolated(degrees: tuple[int, int], rational: bool) -> None:
    rng = np.random.default_rng(sum(degrees) + 50 * rational)
    i, j = np.meshgrid(np.arange(degrees[0] + 1) / degrees[0], np.arange(degrees[1] + 1) / degrees[1], indexing="ij")
    weights = 1.0 + 0.5 * i * j if rational else None  # the weight function 1 + uv / 2: positive on every box below
    surface = BezierSurface(rng.normal(size=(degrees[0] + 1, degrees[1] + 1, 3)), weights)
    for box in ((0.25, 0.75, 0.125, 0.5), (0.75, 0.25, 1.0, 0.0), (-0.5, 1.5, -0.25, 1.25), (1.5, -0.25, 0.5, 0.5 + 2**-10)):
        assert _patch_ratio(surface, *box) <= PATCH_BOUND


def test_periodic_bspline_surface_is_unperiodized() -> None:
    """A periodic OCCT surface (built with plain OCP calls) reads back as its unperiodized copy: the same points."""
    from polarcad.occt import compat

    rng = np.random.default_rng(5)
    poles = rng.normal(size=(6, 3, 3))
    knots, counts = compat.real_array([0, 1, 2, 3, 4, 5, 6]), compat.integer_array([1] * 7)
    geom = Geom_BSplineSurface(surfaces.pole_grid(poles), knots, compat.real_array([0, 1]), counts,
                               compat.integer_array([3, 3]), 3, 2, True, False)
    surface = surface_from_occt(geom)
    assert isinstance(surface, BSplineSurface) and surface.u_domain == (0.0, 6.0)
    us, vs = np.linspace(0.0, 6.0, 13), np.linspace(0.0, 1.0, 13)
    values = np.array([surfaces.xyz(geom.Value(u, v)) for u, v in zip(us, vs, strict=True)])
    assert float(np.abs(surface.evaluate(us, vs) - values).max()) <= 16 * EPS * float(np.abs(poles).max())


def test_refusals() -> None:
    rng = np.random.default_rng(9)
    with pytest.raises(polarcad.DegreeLimitError, match="got degree 26 in u"):
        surface_to_occt(BezierSurface(rng.normal(size=(27, 2, 3))))
    with pytest.raises(polarcad.DegreeLimitError, match="B-spline surfaces of degree at most 25 .* got degree 26 in v"):
        surface_to_occt(BSplineSurface(rng.normal(size=(2, 27, 3)), [0, 0, 1, 1], [0] * 27 + [1] * 27))
    with pytest.raises(polarcad.DegenerateCurveError, match="degree 0 in u"):
        surface_to_occt(BezierSurface(rng.normal(size=(1, 3, 3))))
    for dim in (1, 4):
        with pytest.raises(polarcad.InvalidCurveError, match=f"expected dim 2 .* or 3, got dim {dim}"):
            surface_to_occt(BezierSurface(rng.normal(size=(2, 2, dim))))
    with pytest.raises(polarcad.InvalidCurveError, match="ratio largest / smallest of 1e"):
        surface_to_occt(BezierSurface(rng.normal(size=(2, 2, 3)), [[1.0, 1e13], [1.0, 1.0]]))
    with pytest.raises(polarcad.NumericalOverflowError, match=r"in u \(its rows of poles as one curve\)'s control point 1"):
        surface_to_occt(BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1e200, 0.0, 0.0], [1.0, 1.0, 0.0]]]))
    with pytest.raises(polarcad.InvalidCurveError, match=r"in v .*'s distinct knots"):
        surface_to_occt(BSplineSurface(rng.normal(size=(2, 4, 3)), [0, 0, 1, 1], [0, 0, 0.5, 0.5 + 2.0**-53, 1, 1]))
    with pytest.raises(polarcad.UnsupportedCurveError, match="must be a polarcad.BezierSurface or BSplineSurface, got BezierCurve"):
        surface_to_occt(polarcad.BezierCurve([[0.0], [1.0]]))
    with pytest.raises(polarcad.DegenerateCurveError, match="a single point"):
        to_topods_face(BezierSurface(np.ones((2, 3, 3))))
    rational = _bezier(rng, 3, 2, True)  # was: a zero-area face that BRepCheck passes
    with pytest.raises(polarcad.DegenerateCurveError, match=r"does not depend on u \(the same poles and weights along u\): a curve"):
        to_topods_face(rational.patch(0.5, 0.5, 0.0, 1.0))
    with pytest.raises(polarcad.DegenerateCurveError, match="does not depend on v"):
        to_topods_face(BSplineSurface(np.repeat(rng.normal(size=(3, 1, 3)), 4, axis=1), [0, 0, 0, 1, 1, 1], [0, 0, 0.25, 0.5, 1, 1]))
    with pytest.raises(polarcad.InvalidParameterError, match="extrapolate must be True or False"):
        surface_from_occt(surface_to_occt(_bezier(rng, 1, 1, False)), extrapolate="yes")


def _edges(face):
    explorer, found = TopExp_Explorer(face, TopAbs_EDGE), []
    while explorer.More():
        found.append(TopoDS.Edge_s(explorer.Current()) if hasattr(TopoDS, "Edge_s") else TopoDS.Edge(explorer.Current()))
        explorer.Next()
    return found


def _check_face(surface) -> None:
    """The face is valid, its edge curves are the boundary rows bit for bit, its vertices exact corner poles."""
    face = to_topods_face(surface)
    FACES["made"] += 1
    FACES["valid"] += surfaces.is_valid(face)
    FACES["occt_valid"] += bool(BRepCheck_Analyzer(BRepBuilderAPI_MakeFace(surface_to_occt(surface), helpers.CONFUSION).Face()).IsValid())
    assert surfaces.is_valid(face)
    float_surface = surface.to_float()
    points = float_surface.points
    if isinstance(float_surface, BezierSurface) or float_surface.is_clamped:  # the boundary rows, the corner poles
        boundaries = [points[0], points[-1], points[:, 0], points[:, -1]]
        corners = {points[i, j].tobytes() for i in (0, -1) for j in (0, -1)}
    else:  # the iso-curves at the domain's ends; the corners within round-off of the surface's corner points
        (u0, u1), (v0, v1) = float_surface.u_domain, float_surface.v_domain
        boundaries = [float_surface.iso_u(u0).points, float_surface.iso_u(u1).points,
                      float_surface.iso_v(v0).points, float_surface.iso_v(v1).points]
        corners = None
        corner_points = float_surface.evaluate(np.array([u0, u1, u0, u1]), np.array([v0, v0, v1, v1]))
    rows = {np.ascontiguousarray(row).tobytes() for row in boundaries}
    for edge in _edges(face):
        if BRep_Tool.Degenerated_s(edge):
            continue
        poles = np.array(helpers.poles(BRep_Tool.Curve_s(edge, 0.0, 0.0)))[:, : surface.dim]
        assert poles.tobytes() in rows
    explorer = TopExp_Explorer(face, TopAbs_VERTEX)
    while explorer.More():
        point = BRep_Tool.Pnt_s(TopoDS.Vertex_s(explorer.Current()) if hasattr(TopoDS, "Vertex_s") else TopoDS.Vertex(explorer.Current()))
        coordinates = np.array(surfaces.xyz(point))[: surface.dim]
        if corners is not None:
            assert coordinates.tobytes() in corners
        else:
            assert float(np.abs(corner_points - coordinates).max(axis=1).min()) <= 64 * EPS * float(np.abs(points).max())
        explorer.Next()
    back = surface_from_occt(face)
    assert back == (float_surface if surface.dim == 3 else surfaces.exportable_surface(surface)[0])


@pytest.mark.parametrize("degree", [1, 2, 3, 5, 8, 13, 20, 25])
def test_faces_are_valid_and_exact(degree: int) -> None:
    rng = np.random.default_rng(degree)
    for rational in (False, True):
        _check_face(_bezier(rng, degree, max(1, 25 - degree), rational))
        _check_face(_bezier(rng, degree, degree, rational))
        _check_face(_bspline(rng, degree, max(1, degree // 2), rational))
        _check_face(_bspline(rng, max(1, degree // 2), degree, rational, clamped=False))


def test_faces_of_closed_and_degenerate_surfaces() -> None:
    cases = [
        (Geom_SphericalSurface(gp_Ax3(), 2.0), None, 2, 1),  # two poles, one seam
        (Geom_ToroidalSurface(gp_Ax3(), 3.0, 1.0), None, 0, 2),  # two seams
        (Geom_ConicalSurface(gp_Ax3(), 0.4, 1.5), (0.0, 2 * math.pi, -1.5 / math.sin(0.4), 1.0), 1, 1),  # the apex
        (Geom_SphericalSurface(gp_Ax3(), 2.0), (0.0, 1.0, 0.2, math.pi / 2), 1, 0),  # one pole, no seam
    ]
    for geom, bounds, degenerated, seams in cases:
        surface = surface_kinds.analytic_surface(geom, bounds)
        _check_face(surface)
        face = to_topods_face(surface)
        found = _edges(face)
        assert sum(BRep_Tool.Degenerated_s(edge) for edge in found) == degenerated
        assert sum(BRep_Tool.IsClosed_s(edge, face) for edge in found) == 2 * seams  # a seam is met twice
    collapsed = np.random.default_rng(2).normal(size=(4, 3, 3))
    collapsed[:, 0] = collapsed[0, 0]  # the v = 0 row is one point: a triangle-like patch
    _check_face(BezierSurface(collapsed))
    _check_face(BezierSurface(np.random.default_rng(4).normal(size=(3, 3, 2))))  # planar, lifted to z = 0


def test_iso_edges_are_the_boundary_rows() -> None:
    surface = _bezier(np.random.default_rng(11), 4, 3, True)
    sides = iso_edges(surface)
    expected = {"u0": surface.points[0], "u1": surface.points[-1], "v0": surface.points[:, 0], "v1": surface.points[:, -1]}
    for name, edge in sides._asdict().items():
        assert np.array(helpers.poles(BRep_Tool.Curve_s(edge, 0.0, 0.0))).tobytes() == np.ascontiguousarray(expected[name]).tobytes()
    sphere = iso_edges(to_topods_face(surface_kinds.analytic_surface(Geom_SphericalSurface(gp_Ax3(), 1.0))))
    assert sphere.v0 is None and sphere.v1 is None and sphere.u0 is not None


def test_a_side_closed_up_to_round_off_is_a_closed_edge() -> None:
    """A boundary row whose ends differ by round-off (a lofted circle's) gets one vertex: its edge is closed."""
    from OCP.TopExp import TopExp

    points = np.random.default_rng(15).normal(size=(4, 3, 3))
    points[-1, :] = points[0, :] + 1e-15  # the rows at u = 0 and u = 1 meet up to round-off: each v-row is closed
    surface = BezierSurface(points)
    assert surfaces.is_valid(to_topods_face(surface))
    sides = iso_edges(surface)
    for edge in (sides.v0, sides.v1):
        assert edge is not None and TopExp.FirstVertex_s(edge).IsSame(TopExp.LastVertex_s(edge))
    assert sides.u0 is not None and sides.u1 is not None and not sides.u0.IsSame(sides.u1)  # equal only up to round-off: no seam


def test_faces_over_part_of_the_domain() -> None:
    rng = np.random.default_rng(12)
    spline = _bspline(rng, 3, 2, True)
    (u0, u1), (v0, v1) = spline.u_domain, spline.v_domain
    part = BRepBuilderAPI_MakeFace(surface_to_occt(spline), u0 + 0.25, u1 - 0.5, v0, v1 - 0.125, helpers.CONFUSION).Face()
    assert surface_from_occt(part) == spline.trim(u0 + 0.25, u1 - 0.5, v0, v1 - 0.125)
    bezier = _bezier(rng, 3, 3, False)
    part = BRepBuilderAPI_MakeFace(surface_to_occt(bezier), 0.25, 0.75, 0.0, 0.5, helpers.CONFUSION).Face()
    assert surface_from_occt(part) == bezier.patch(0.25, 0.75, 0.0, 0.5)
    whole = BRepBuilderAPI_MakeFace(surface_to_occt(bezier), helpers.CONFUSION).Face()
    assert surface_from_occt(whole) == bezier and surface_from_occt(whole.Reversed()) == bezier


def test_bezier_bounds_past_the_domain_need_extrapolate_as_a_b_splines_do() -> None:
    """Was: a Bezier surface's bounds past [0, 1]^2 extrapolated silently (a B-spline's were refused, as documented)."""
    rng = np.random.default_rng(13)
    bezier = _bezier(rng, 3, 2, False)
    geom = surface_to_occt(bezier)
    with pytest.raises(polarcad.InvalidParameterError, match=r"domain \[0, 1\] x \[0, 1\], got \(0.0, 1.5, 0.0, 1.0\); pass extrapolate"):
        surface_from_occt(geom, (0.0, 1.5, 0.0, 1.0))
    with pytest.raises(polarcad.InvalidParameterError, match=r"got \(0.0, 1.0, -0.25, 1.0\)"):
        surface_from_occt(BRepBuilderAPI_MakeFace(geom, 0.0, 1.0, -0.25, 1.0, helpers.CONFUSION).Face())
    assert surface_from_occt(geom, (0.0, 1.5, 0.0, 1.0), extrapolate=True) == bezier.patch(0.0, 1.5, 0.0, 1.0)
    assert surface_from_occt(geom, (0.0, 1.0 + 2.0**-52, 0.0, 1.0)) == bezier  # round-off past the domain: on it
    spline = BSplineSurface(bezier.points, [0, 0, 0, 0, 1, 1, 1, 1], [0, 0, 0, 1, 1, 1])
    with pytest.raises(polarcad.InvalidParameterError, match="extrapolate=True"):
        surface_from_occt(surface_to_occt(spline), (0.0, 1.5, 0.0, 1.0))


def test_interop_front_doors() -> None:
    surface = _bspline(np.random.default_rng(13), 2, 3, True)
    geom = polarcad.to_occt(surface)
    assert isinstance(geom, Geom_BSplineSurface)
    assert polarcad.from_occt(geom) == surface

    class Face:  # what a build123d or CadQuery Face looks like to polarcad
        wrapped = interop.to_topods_face(surface)

    assert polarcad.from_occt(Face()) == surface
    assert polarcad.from_occt(Face.wrapped, bounds=(*surface.u_domain, *surface.v_domain)) == surface
    with pytest.raises(polarcad.InvalidParameterError, match="degree_tolerance is for curves"):
        polarcad.to_occt(surface, degree_tolerance=1e-6)
    with pytest.raises(polarcad.InvalidParameterError, match="oriented=True is for edges"):
        polarcad.from_occt(Face(), oriented=True)
    with pytest.raises(polarcad.InvalidParameterError, match="bounds=.* are for faces and surfaces"):
        polarcad.from_occt(polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0]])), bounds=(0, 1, 0, 1))
    assert interop.unwrap([surface]) == [surface]


def test_framework_faces() -> None:
    surface = _bezier(np.random.default_rng(14), 3, 2, False)
    face = interop.to_topods_face(surface)
    try:
        from build123d import Face
    except ImportError:
        from cadquery import Face
    assert polarcad.from_occt(Face(face)) == surface
    assert face.Orientation() != TopAbs_REVERSED


def test_report() -> None:
    """Prints the figures of the closing note (run with -s after the tests above)."""
    print(f"value worst {WORST['value']:.3f} of (m + n) eps S (bound {VALUE_BOUND}); patches worst {WORST.get('patch', 0.0):.3f} "
          f"(bound {PATCH_BOUND}); faces valid {FACES['valid']}/{FACES['made']}, "
          f"OCCT's own MakeFace valid {FACES['occt_valid']}/{FACES['made']}")
    assert FACES["valid"] == FACES["made"]
