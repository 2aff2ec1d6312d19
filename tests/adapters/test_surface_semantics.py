"""The face adapters against each framework's own calls, on the framework's own faces, in both stacks.

For faces the framework makes as its users make them (a cylinder, a sphere, a
box, a torus, a cone, a lofted B-spline solid, a B-spline surface through points, a
rational Bezier face, a moved cylinder whose face carries a Location, and the box's
REVERSED planes), and for polarcad faces of random Bezier surfaces of degrees 1..25
each way, rational or not:

- ``patch(face, u0, u1, v0, v1)`` takes the framework's own convention
  (build123d: normalized 0..1 over the UV bounds, as ``Face.position_at``;
  CadQuery: native parameters, as ``Face.positionAt``): the patch's point at the
  fraction (s, t) of its own parameter range, asked through the framework's own
  call, is the face's point at (u0 + s (u1 - u0), v0 + t (v1 - v0)), asked the same
  way, within ``POINT_ULPS`` (m + n + 2) eps S (S the largest coordinate magnitude of
  the face's poles, or of its points for an analytic face), intervals inside and
  reversed (an analytic face's exact rational patch at the images of the native parameters under
  ``polarcad.occt.surface_kinds.surface_maps``);
- the framework's normal of the patch is the face's own at every interior sample
  (the patch keeps the face's orientation: ``TopAbs_REVERSED`` faces and reversed
  intervals), within ``NORMAL_ULPS`` (m + n + 2) eps / (the sine of the smallest angle
  of the parameter lines, here 1);
- a whole-face patch of a B-spline, Bezier or plane face has the framework's area of the face
  (``Face.area`` / ``Area``) within ``AREA_ULPS`` eps relative (the same surface); of a cylinder,
  sphere or torus the closed-form area by OCCT's adaptive integration (the frameworks' fixed-order
  default is 2e-3 off on rational surfaces); every patch is BRepCheck valid (``is_valid`` / ``isValid``);
- against the exact reference: the patch of a polarcad Bezier face at the sample
  parameters is the Fraction surface at the mapped parameters within the same bound.

``python -m tests.adapters.test_surface_semantics`` prints the measured worst error / bound.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from fractions import Fraction
from types import ModuleType
from typing import Any

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

pytest.importorskip("OCP", reason="no CAD stack here: the face adapters' framework comparisons run in .venv/build123d and .venv/cadquery")

import polarcad
from polarcad.core.surface import BezierSurface
from polarcad.occt import surface_kinds
from tests.hypothesis_settings import fuzz_settings

from OCP.BRepTools import BRepTools
from OCP.TopAbs import TopAbs_EDGE, TopAbs_REVERSED
from OCP.TopExp import TopExp_Explorer

EPS = sys.float_info.epsilon
POINT_ULPS = 4
"""The bound on patch vs face at mapped parameters, in units of (m + n + 2) eps S: OCCT's own evaluation (through a span's
polynomial coefficients) is most of it, 1.24 (m + n + 2) eps S at worst on the degree 13 x 2 loft in 150 random rectangles."""
NORMAL_ULPS = 2
"""The bound on the patch's normal vs the face's at the same point, in units of (m + n + 2) eps (measured worst: 0.40)."""
AREA_ULPS = 4
"""The bound on a whole-face patch's area vs the face's, relative, in units of eps (measured: equal, the same surface)."""
ADAPTIVE_AREA = 1e-12
"""The relative accuracy asked of OCCT's adaptive area integration (``BRepGProp::SurfaceProperties(shape, props, eps)``);
it reaches 9.3e-12 at best (measured on the whole cylinder, sphere and torus), so the bound is 16 times it."""
RECTANGLES = [(0.1, 0.6, 0.2, 0.9), (0.6, 0.1, 0.2, 0.9), (0.1, 0.6, 0.9, 0.2), (0.7, 0.05, 0.95, 0.3), (0.0, 1.0, 0.0, 1.0)]
"""Fractions of the face's UV bounds: inside, u reversed, v reversed, both, the whole face."""
SAMPLES = np.linspace(0.0, 1.0, 5)
INSIDE = np.linspace(0.1, 0.9, 4)


@dataclass(frozen=True)
class Framework:
    """One stack's own face calls, as its users write them."""

    name: str
    module: ModuleType
    by: str
    position: Callable[[Any, float, float], np.ndarray]
    normal: Callable[[Any, float, float], np.ndarray]
    area: Callable[[Any], float]
    valid: Callable[[Any], bool]
    kind: Callable[[Any], str]
    made: Callable[[], dict[str, list[Any]]]

    def span(self, face: Any) -> tuple[float, float, float, float]:
        """The face's range in the framework's convention: (0, 1, 0, 1) normalized, else its native UV bounds."""
        return (0.0, 1.0, 0.0, 1.0) if self.by == "normalized" else tuple(BRepTools.UVBounds_s(face.wrapped))

    def at(self, face: Any, x: float, y: float) -> tuple[float, float]:
        """The framework-convention (u, v) at the fractions (x, y) of the face's range."""
        u0, u1, v0, v1 = self.span(face)
        return u0 + x * (u1 - u0), v0 + y * (v1 - v0)

    def rectangle(self, face: Any, fractions: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
        """``patch``'s u0, u1, v0, v1 in the framework's convention, at the fractions of the face's range."""
        a, c = self.at(face, fractions[0], fractions[2])
        b, d = self.at(face, fractions[1], fractions[3])
        return a, b, c, d


def _build123d() -> Framework:
    bd = pytest.importorskip("build123d", reason="build123d is not installed here: its comparisons run in .venv/build123d")
    import polarcad.build123d

    def made() -> dict[str, list[Any]]:
        loft = bd.Solid.make_loft(
            [
                bd.Wire.make_circle(2),
                bd.Wire.make_ellipse(3, 1.5).moved(bd.Location((0, 0, 4))),
                bd.Wire.make_circle(1.5).moved(bd.Location((0, 0, 8))),
            ]
        )
        grid = [[(x, y, math.sin(x) * math.cos(y)) for y in np.linspace(0, 3, 5)] for x in np.linspace(0, 4, 6)]
        bezier = [[(i, j, (i - 1.5) * (j - 1) * 0.5) for j in range(3)] for i in range(4)]
        weights = [[1.0, 2.0, 1.0], [1.5, 0.5, 1.0], [1.0, 1.0, 3.0], [0.75, 1.0, 1.0]]
        motion = bd.Location((5.0, -3.0, 2.0)) * bd.Location((0, 0, 0), (1, 1, 1), 30.0)
        return {
            "cylinder": list(bd.Solid.make_cylinder(2, 5).faces()),
            "sphere": list(bd.Solid.make_sphere(3).faces()),
            "box": list(bd.Solid.make_box(1, 2, 3).faces()),
            "torus": list(bd.Solid.make_torus(5, 1).faces()),
            "cone": list(bd.Solid.make_cone(3, 1, 4).faces())[:1] + list(bd.Solid.make_cone(3, 0, 4).faces())[:1],  # then an apex
            "loft": [face for face in loft.faces() if face.geom_type.name == "BSPLINE"],
            "spline surface": [bd.Face.make_surface_from_array_of_points(grid)],
            "rational bezier": [bd.Face.make_bezier_surface(bezier, weights)],
            "moved cylinder": list(bd.Solid.make_cylinder(2, 5).moved(motion).faces())[:1],
        }

    return Framework(
        name="build123d",
        module=polarcad.build123d,
        by="normalized",
        position=lambda face, u, v: np.array(tuple(face.position_at(u, v))),
        normal=lambda face, u, v: np.array(tuple(face.normal_at(u, v))),
        area=lambda face: face.area,
        valid=lambda face: face.is_valid,
        kind=lambda face: face.geom_type.name,
        made=made,
    )


def _cadquery() -> Framework:
    cq = pytest.importorskip("cadquery", reason="CadQuery is not installed here: its comparisons run in .venv/cadquery")
    import polarcad.cadquery

    def made() -> dict[str, list[Any]]:
        loft = cq.Workplane().circle(2).workplane(offset=4).ellipse(3, 1.5).workplane(offset=4).circle(1.5).loft().val()
        grid = [[cq.Vector(x, y, math.sin(x) * math.cos(y)) for y in np.linspace(0, 3, 5)] for x in np.linspace(0, 4, 6)]
        motion = cq.Location(cq.Vector(5.0, -3.0, 2.0)) * cq.Location(cq.Vector(0, 0, 0), cq.Vector(1, 1, 1), 30.0)
        return {
            "cylinder": cq.Workplane().cylinder(5, 2).val().Faces(),
            "sphere": cq.Workplane().sphere(3).val().Faces(),
            "box": cq.Workplane().box(1, 2, 3).val().Faces(),
            "torus": cq.Solid.makeTorus(5, 1).Faces(),
            "cone": cq.Solid.makeCone(3, 1, 4).Faces()[:1] + cq.Solid.makeCone(3, 0, 4).Faces()[:1],  # then an apex
            "loft": [face for face in loft.Faces() if face.geomType() == "BSPLINE"],
            "spline surface": [cq.Face.makeSplineApprox(grid)],
            "moved cylinder": cq.Solid.makeCylinder(2, 5).moved(motion).Faces()[:1],
        }

    return Framework(
        name="cadquery",
        module=polarcad.cadquery,
        by="parameter",
        position=lambda face, u, v: np.array(face.positionAt(u, v).toTuple()),
        normal=lambda face, u, v: np.array(face.normalAt(u, v)[0].toTuple()),
        area=lambda face: face.Area(),
        valid=lambda face: face.isValid(),
        kind=lambda face: face.geomType(),
        made=made,
    )


FRAMEWORKS = {"build123d": _build123d, "cadquery": _cadquery}
NAMES = ["cylinder", "sphere", "box", "torus", "cone", "loft", "spline surface", "rational bezier", "moved cylinder"]


@pytest.fixture(params=list(FRAMEWORKS))
def framework(request: pytest.FixtureRequest) -> Framework:
    return FRAMEWORKS[request.param]()


# --------------------------------------------------------------------------- scales and degrees


def degrees(face: Any) -> tuple[int, int]:
    """The degrees of the face's exact surface (polarcad's ``surface``)."""
    from polarcad.occt import surfaces

    exact = surfaces.surface_from_occt(face.wrapped)
    return exact.degree_u, exact.degree_v


def scale(framework: Framework, face: Any) -> float:
    """S: the largest coordinate magnitude of the face's exact surface's poles and of its sampled points."""
    from polarcad.occt import surfaces

    exact = surfaces.surface_from_occt(face.wrapped)
    points = [framework.position(face, *framework.at(face, x, y)) for x in SAMPLES for y in SAMPLES]
    return max(float(np.abs(exact.points).max()), float(np.abs(points).max()))


@dataclass
class Measured:
    """The worst deviations one comparison found, each over its bound."""

    point: float = 0.0
    normal: float = 0.0
    area: float = 0.0
    patches: int = 0

    def add(self, other: Measured) -> None:
        self.point, self.normal, self.area = max(self.point, other.point), max(self.normal, other.normal), max(self.area, other.area)
        self.patches += other.patches


def _native(face: Any, x: float, y: float) -> tuple[float, float]:
    """The native (u, v) at the fractions (x, y) of the face's UV bounds (the formula of both frameworks' calls)."""
    u0, u1, v0, v1 = BRepTools.UVBounds_s(face.wrapped)
    return u0 + x * (u1 - u0), v0 + y * (v1 - v0)


def _mapped(framework: Framework, face: Any, piece: Any, fractions: tuple[float, ...], s: float, t: float) -> tuple[float, float]:
    """The patch's framework-convention (u, v) whose point is the face's at the fractions (x, y) of its range.

    The patch's parameters are an affine image of the face's (so: the fractions (s, t) of the patch's
    range), except for the exact rational patch of an analytic face, whose parameters are
    :func:`polarcad.occt.surface_kinds.surface_maps`' images of the native ones (reversed: lo + hi - p).
    """
    if framework.kind(piece) not in ("BSPLINE", "BEZIER") or framework.kind(face) in ("BSPLINE", "BEZIER"):
        return framework.at(piece, s, t)
    x, y = fractions[0] + s * (fractions[1] - fractions[0]), fractions[2] + t * (fractions[3] - fractions[2])
    corners = [_native(face, fractions[0], fractions[2]), _native(face, fractions[1], fractions[3])]
    (a, c), (b, d) = corners
    geom, _ = surface_kinds.native_surface(face.wrapped)
    u_map, v_map = surface_kinds.surface_maps(geom, (min(a, b), max(a, b), min(c, d), max(c, d)))
    u, v = _native(face, x, y)
    p, q = float(u_map.to_curve(u)), float(v_map.to_curve(v))
    p, q = (min(a, b) + max(a, b) - p if a > b else p), (min(c, d) + max(c, d) - q if c > d else q)
    low_u, high_u, low_v, high_v = BRepTools.UVBounds_s(piece.wrapped)
    if framework.by == "normalized":
        return (p - low_u) / (high_u - low_u), (q - low_v) / (high_v - low_v)
    return p, q


def compare(framework: Framework, face: Any, fractions: tuple[float, float, float, float]) -> Measured:
    """One patch against the face through the framework's own calls: points, normals, area (each / its bound)."""
    u0, u1, v0, v1 = framework.rectangle(face, fractions)
    piece = framework.module.patch(face, u0, u1, v0, v1)
    assert framework.valid(piece), (framework.kind(face), fractions)
    m, n = degrees(face)
    factor = (m + n + 2) * EPS
    size = scale(framework, face)
    measured = Measured(patches=1)
    for grid, what in ((SAMPLES, "point"), (INSIDE, "normal")):
        for s in grid:
            for t in grid:
                x, y = fractions[0] + s * (fractions[1] - fractions[0]), fractions[2] + t * (fractions[3] - fractions[2])
                here, there = _mapped(framework, face, piece, fractions, s, t), framework.at(face, x, y)
                if what == "point":
                    gap = float(np.abs(framework.position(piece, *here) - framework.position(face, *there)).max())
                    measured.point = max(measured.point, gap / (POINT_ULPS * factor * size))
                    continue
                ours, theirs = framework.normal(piece, *here), framework.normal(face, *there)
                assert float(ours @ theirs) > 0.0, "the patch's normal points the other way"
                measured.normal = max(measured.normal, float(np.abs(ours - theirs).max()) / (NORMAL_ULPS * factor))
    if fractions == (0.0, 1.0, 0.0, 1.0) and framework.kind(face) in ("BSPLINE", "BEZIER", "PLANE") and _rectangular(framework, face):
        measured.area = abs(framework.area(piece) - framework.area(face)) / (AREA_ULPS * EPS * framework.area(face))
    return measured


def _rectangular(framework: Framework, face: Any) -> bool:
    """Whether the face's boundary is its UV rectangle (a whole-face patch then is the face): not a disk-shaped cap."""
    explorer, count = TopExp_Explorer(face.wrapped, TopAbs_EDGE), 0
    while explorer.More():
        count, _ = count + 1, explorer.Next()
    return not (framework.kind(face) == "PLANE" and count < 4)


def faces(framework: Framework, name: str) -> Iterator[Any]:
    yield from framework.made()[name]


@pytest.mark.parametrize("name", NAMES)
def test_a_patch_is_the_face_at_the_frameworks_own_parameters(framework: Framework, name: str) -> None:
    if name not in framework.made():
        pytest.skip(f"{framework.name} has no {name} face of its own")
    for face in faces(framework, name):
        for fractions in RECTANGLES:
            found = compare(framework, face, fractions)
            assert found.point <= 1.0 and found.normal <= 1.0 and found.area <= 1.0, (framework.kind(face), fractions, found)


def test_reversed_faces_keep_their_orientation(framework: Framework) -> None:
    """The box's REVERSED planes: the patch is REVERSED (once more per reversed interval) and its normal is the face's."""
    reversed_faces = [face for face in framework.made()["box"] if face.wrapped.Orientation() == TopAbs_REVERSED]
    assert len(reversed_faces) == 3
    for face in reversed_faces:
        for fractions in RECTANGLES:
            piece = framework.module.patch(face, *framework.rectangle(face, fractions))
            flips = (fractions[0] > fractions[1]) + (fractions[2] > fractions[3])
            assert (piece.wrapped.Orientation() == TopAbs_REVERSED) is (flips % 2 == 0)
            for s in INSIDE:
                x, y = fractions[0] + s * (fractions[1] - fractions[0]), fractions[2] + s * (fractions[3] - fractions[2])
                ours, theirs = framework.normal(piece, *framework.at(piece, s, s)), framework.normal(face, *framework.at(face, x, y))
                assert np.array_equal(ours, theirs) or float(np.abs(ours - theirs).max()) <= NORMAL_ULPS * 2 * EPS


def test_the_corners_are_the_frameworks_points_bitwise_on_planes(framework: Framework) -> None:
    """A plane's patch: its corners are the framework's own points of the face, to the last bit or an ulp of the size."""
    for face in framework.made()["box"]:
        for fractions in RECTANGLES:
            piece = framework.module.patch(face, *framework.rectangle(face, fractions))
            for s, t in ((0, 0), (1, 0), (0, 1), (1, 1)):
                x, y = fractions[0] + s * (fractions[1] - fractions[0]), fractions[2] + t * (fractions[3] - fractions[2])
                ours = framework.position(piece, *framework.at(piece, s, t))
                theirs = framework.position(face, *framework.at(face, x, y))
                assert float(np.abs(ours - theirs).max()) <= 4 * EPS * 3


def adaptive_area(face: Any) -> float:
    """OCCT's area of the face integrated adaptively to ``ADAPTIVE_AREA`` (not the frameworks' fixed-order default)."""
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    properties = GProp_GProps()
    BRepGProp.SurfaceProperties_s(face.wrapped, properties, ADAPTIVE_AREA)
    return float(properties.Mass())


CLOSED_FORM_AREAS = {"cylinder": 2 * math.pi * 2 * 5, "sphere": 4 * math.pi * 3**2, "torus": 4 * math.pi**2 * 5 * 1}


@pytest.mark.parametrize("name", list(CLOSED_FORM_AREAS))
def test_a_whole_rational_patch_has_the_faces_area_where_occt_integrates_it_adaptively(framework: Framework, name: str) -> None:
    """The exact rational patch of a whole cylinder, sphere, torus: the framework's own area is off (fixed-order Gauss
    on a rational surface, about 2e-3 relative), OCCT's adaptive integration gives the closed form within its accuracy."""
    face = framework.made()[name][0]
    piece = framework.module.patch(face, *framework.rectangle(face, (0.0, 1.0, 0.0, 1.0)))
    assert framework.kind(piece) == "BSPLINE" and framework.valid(piece)
    exact = CLOSED_FORM_AREAS[name]
    assert abs(framework.area(face) - exact) <= 8 * EPS * exact  # the analytic face: the framework's area is right
    assert abs(framework.area(piece) - exact) > 1e-4 * exact  # the framework's area of a rational surface: not
    assert abs(adaptive_area(piece) - exact) <= 16 * ADAPTIVE_AREA * exact


def test_analytic_faces_extend_within_their_surfaces(framework: Framework) -> None:
    """extrapolate=True: a cylinder face grows along its axis and around up to one turn; more than a turn, or a sphere's
    v past its pole, is refused naming the surface's limit."""
    side = framework.made()["cylinder"][0]
    u_low, u_high, v_low, v_high = framework.span(side)
    longer = framework.module.patch(side, u_low, u_high, v_low - (v_high - v_low), v_high, extrapolate=True)
    assert framework.valid(longer)
    assert abs(adaptive_area(longer) - 2 * CLOSED_FORM_AREAS["cylinder"]) <= 16 * ADAPTIVE_AREA * 2 * CLOSED_FORM_AREAS["cylinder"]
    with pytest.raises(polarcad.InvalidParameterError, match="lies outside the face's u range"):
        framework.module.patch(side, u_low, u_high + 0.25 * (u_high - u_low), v_low, v_high)
    with pytest.raises(polarcad.InvalidParameterError, match=r"is more than one turn .* long: expected at most one turn"):
        framework.module.patch(side, u_low, u_high + 0.25 * (u_high - u_low), v_low, v_high, extrapolate=True)
    sphere = framework.made()["sphere"][0]
    u_low, u_high, v_low, v_high = framework.span(sphere)
    with pytest.raises(polarcad.InvalidParameterError, match=r"a sphere's v \(latitude\) lies in \[-pi/2, pi/2\]"):
        framework.module.patch(sphere, u_low, u_high, v_low, v_high + 0.25 * (v_high - v_low), extrapolate=True)


def test_cadquerys_own_face_trim_agrees_where_it_is_consistent(framework: Framework) -> None:
    """CadQuery's ``Face.trim(u0, u1, v0, v1)`` (native, like the adapter's patch): the same points on FORWARD faces with
    increasing intervals; on a REVERSED face its trim is FORWARD (the normal flips), the adapter's keeps the face's."""
    if framework.name != "cadquery":
        pytest.skip("CadQuery's Face.trim only")
    checked = flipped = 0
    for name in ("cylinder", "box", "sphere", "loft", "moved cylinder"):
        for face in framework.made()[name]:
            u0, u1, v0, v1 = framework.rectangle(face, RECTANGLES[0])
            ours, theirs = framework.module.patch(face, u0, u1, v0, v1), face.trim(u0, u1, v0, v1)
            size = scale(framework, face)
            for s in INSIDE:
                for t in INSIDE:
                    here, there = _mapped(framework, face, ours, RECTANGLES[0], s, t), framework.at(theirs, s, t)
                    assert float(np.abs(framework.position(ours, *here) - framework.position(theirs, *there)).max()) <= 4 * EPS * size
                    agree = float(framework.normal(ours, *here) @ framework.normal(theirs, *there)) > 0
                    assert agree is (face.wrapped.Orientation() != TopAbs_REVERSED)
            checked += 1
            flipped += face.wrapped.Orientation() == TopAbs_REVERSED
    assert checked >= 8 and flipped >= 3


def test_iso_edges_end_at_the_frameworks_corners_of_the_face(framework: Framework) -> None:
    """The boundary iso-curve edges of the framework's faces run between the face's corners as the framework gives them
    (collapsed sides, a sphere's poles and a cone's apex, left out; a lofted circle's boundary row, closed up to
    round-off, a closed edge)."""
    counts = {}
    for name in ("cylinder", "sphere", "torus", "cone", "loft", "spline surface", "moved cylinder"):
        for face in framework.made()[name]:
            corners = np.array([framework.position(face, *framework.at(face, x, y)) for x in (0.0, 1.0) for y in (0.0, 1.0)])
            size = scale(framework, face)
            edges = framework.module.iso_edges(face)
            for edge in edges:
                curve = framework.module.from_edge(edge, oriented=False)
                domain = (0.0, 1.0) if isinstance(curve, polarcad.BezierCurve) else curve.domain
                for end in np.asarray(curve.evaluate(np.array(domain, dtype=float))):
                    assert float(np.abs(corners - end).max(axis=1).min()) <= 16 * EPS * size, (name, end, corners)
            counts[name] = counts.get(name, 0) + len(edges)
    assert counts["sphere"] == 2 and counts["torus"] == 4 and counts["cone"] == 4 + 3  # a sphere: its seam twice; the apex


_FRACTION = st.floats(0.0, 1.0)
_DISTINCT = st.tuples(_FRACTION, _FRACTION).filter(lambda pair: abs(pair[0] - pair[1]) > 1e-3)


@pytest.mark.parametrize("name", ["loft", "cylinder", "box"])
def test_any_rectangle_in_any_order_is_the_face_there(framework: Framework, name: str) -> None:
    """Hypothesis: any rectangle of the face's range, each direction either way: the patch's corners and middle are the
    face's points there (the framework's own calls), and its normal is the face's."""
    face = framework.made()[name][-1]
    size, (m, n) = scale(framework, face), degrees(face)

    @fuzz_settings(default=12)
    @given(_DISTINCT, _DISTINCT)
    def check(us: tuple[float, float], vs: tuple[float, float]) -> None:
        fractions = (us[0], us[1], vs[0], vs[1])
        piece = framework.module.patch(face, *framework.rectangle(face, fractions))
        for s, t in ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0), (0.5, 0.5)):
            x, y = us[0] + s * (us[1] - us[0]), vs[0] + t * (vs[1] - vs[0])
            here, there = _mapped(framework, face, piece, fractions, s, t), framework.at(face, x, y)
            gap = float(np.abs(framework.position(piece, *here) - framework.position(face, *there)).max())
            assert gap <= POINT_ULPS * (m + n + 2) * EPS * size
            assert float(framework.normal(piece, *here) @ framework.normal(face, *there)) > 0.0

    check()


# --------------------------------------------------------------------------- polarcad's faces, degrees 1..25, exact reference


def random_bezier(m: int, n: int, rational: bool, seed: int) -> BezierSurface:
    rng = np.random.default_rng(seed)
    points = rng.uniform(-4.0, 4.0, size=(m + 1, n + 1, 3))
    points[..., 2] += 8.0  # away from the origin: the scale is not a cancellation
    return BezierSurface(points, rng.uniform(0.5, 2.0, size=(m + 1, n + 1)) if rational else None)


DEGREES = [(1, 1), (1, 4), (3, 2), (5, 7), (12, 3), (25, 1), (2, 25), (25, 25)]


def exact_point(surface: BezierSurface, u: Fraction, v: Fraction) -> np.ndarray:
    """The surface at (u, v) by the Bernstein double sum in Fractions (independent of polarcad's evaluation)."""
    m, n = surface.degree_u, surface.degree_v
    bu = [math.comb(m, i) * (1 - u) ** (m - i) * u**i for i in range(m + 1)]
    bv = [math.comb(n, j) * (1 - v) ** (n - j) * v**j for j in range(n + 1)]
    weights = surface.weights if surface.weights is not None else np.ones(surface.points.shape[:2])
    numerator = [Fraction(0)] * 3
    denominator = Fraction(0)
    for i in range(m + 1):
        for j in range(n + 1):
            w = Fraction(float(weights[i, j])) * bu[i] * bv[j]
            denominator += w
            for k in range(3):
                numerator[k] += w * Fraction(float(surface.points[i, j, k]))
    return np.array([float(value / denominator) for value in numerator])


def polarcad_face_gaps(framework: Framework, m: int, n: int, rational: bool) -> tuple[float, float]:
    """The worst (exact gap, framework gap) of the patches of one random polarcad Bezier face, each / its bound.

    exact: the patch's own surface (``surface(patch)``, its poles as OCCT holds them) evaluated in
    Fractions at the patch's (s, t), against the Fraction surface at the mapped (u, v): the polar-form
    patch and the convention, free of any float evaluation; bound ``POINT_ULPS (m + n + 2) eps S``.
    framework: ``position_at`` / ``positionAt`` of the patch against the face's, beyond what OCCT's own
    evaluation of the two surfaces misses the exact points by (OCCT evaluates a span through its
    polynomial coefficients, at degree 25 far from float64 accuracy); same bound.
    """
    surface = random_bezier(m, n, rational, seed=100 * m + n + rational)
    face = framework.module.face(surface)
    bound = POINT_ULPS * (m + n + 2) * EPS * float(np.abs(surface.points).max())
    exact_worst = framework_worst = 0.0
    for fractions in RECTANGLES[:4]:
        piece = framework.module.patch(face, *framework.rectangle(face, fractions))
        assert framework.valid(piece)
        own = framework.module.surface(piece)
        for s in (0.0, 0.5, 1.0):
            for t in (0.0, 0.25, 1.0):
                x, y = fractions[0] + s * (fractions[1] - fractions[0]), fractions[2] + t * (fractions[3] - fractions[2])
                u, v = _native(face, x, y)  # a Bezier face's native (u, v) is its [0, 1]^2 parameter
                exact = exact_point(surface, Fraction(u), Fraction(v))
                p, q = _native(piece, s, t)
                mine = exact_point(own, Fraction(p), Fraction(q))
                exact_worst = max(exact_worst, float(np.abs(mine - exact).max()) / bound)
                ours, theirs = framework.position(piece, *framework.at(piece, s, t)), framework.position(face, *framework.at(face, x, y))
                occt = float(np.abs(ours - mine).max()) + float(np.abs(theirs - exact).max())  # OCCT's own evaluation errors
                framework_worst = max(framework_worst, max(0.0, float(np.abs(ours - theirs).max()) - occt) / bound)
    return exact_worst, framework_worst


@pytest.mark.parametrize(("m", "n"), DEGREES)
@pytest.mark.parametrize("rational", [False, True], ids=["polynomial", "rational"])
def test_patches_of_polarcad_faces_are_the_exact_surface_at_the_mapped_parameters(
    framework: Framework, m: int, n: int, rational: bool
) -> None:
    exact, framework_gap = polarcad_face_gaps(framework, m, n, rational)
    assert exact <= 1.0 and framework_gap <= 1.0, (exact, framework_gap)


# --------------------------------------------------------------------------- the figures


def measure(stack: str) -> dict[str, Any]:
    """Worst point, normal and area deviation / bound per face kind, for one stack."""
    framework = FRAMEWORKS[stack]()
    figures: dict[str, Any] = {}
    for m, n in DEGREES:
        for rational in (False, True):
            exact, gap = polarcad_face_gaps(framework, m, n, rational)
            figures[f"polarcad Bezier face {m}x{n}{' rational' if rational else ''}"] = {"exact": exact, "framework": gap}
    for name, found in framework.made().items():
        total = Measured()
        for face in found:
            for fractions in RECTANGLES:
                total.add(compare(framework, face, fractions))
        figures[name] = vars(total)
    return figures


if __name__ == "__main__":
    import pprint

    for stack in FRAMEWORKS:
        try:
            pprint.pprint({stack: measure(stack)}, sort_dicts=False, width=140)
        except pytest.skip.Exception as skipped:
            print(stack, "skipped:", skipped)
