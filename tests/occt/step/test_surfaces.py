"""Surfaces in STEP files: export_step writes them losslessly, import_step (and OCCT's own reader) reads them bit for bit."""

from __future__ import annotations

import re
import tempfile
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

pytest.importorskip("OCP")

import polarcad
from polarcad.core.bspline_surface import BSplineSurface
from polarcad.core.surface import BezierSurface
from polarcad.occt import compat
from polarcad.occt.step import read_step_records
from tests.hypothesis_settings import fuzz_settings

from OCP.BRep import BRep_Tool
from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeCylinder
from OCP.STEPControl import STEPControl_Reader
from OCP.TopAbs import TopAbs_FACE
from OCP.TopExp import TopExp

SPECIAL = (-0.0, 5e-324, 2.2250738585072014e-309)
"""A negative zero and two subnormals: placed in every surface's poles, they must come back bit for bit."""


def _knots(degree: int, spans: int, rng: np.random.Generator) -> list[float]:
    """A clamped knot vector on [-0.5, 2.25] (not [0, 1]: the surface stays a B-spline) with ``spans`` spans."""
    inner = sorted(rng.uniform(-0.5, 2.25, spans - 1).tolist())
    return [-0.5] * (degree + 1) + inner + [2.25] * (degree + 1)


def _grid(rows: int, columns: int, rng: np.random.Generator) -> np.ndarray:
    points = rng.standard_normal((rows, columns, 3)) * 10.0 / 3.0
    points[0, 0, :] = SPECIAL
    return points


def surfaces_1_to_25(rational: bool, seed: int) -> list:
    """Surfaces whose degrees run through 1..25 in u and in v, Bezier and B-spline, with the special values."""
    rng = np.random.default_rng(seed)
    found: list = []
    for du in range(1, 26):
        dv = (7 * du) % 25 + 1  # every degree 1..25 in v once as well
        if du % 2:
            points = _grid(du + 1, dv + 1, rng)
            weights = rng.uniform(0.25, 4.0, points.shape[:2]) if rational else None
            found.append(BezierSurface(points, weights))
        else:
            u_knots, v_knots = _knots(du, 1 + du % 3, rng), _knots(dv, 1 + dv % 2, rng)
            points = _grid(len(u_knots) - du - 1, len(v_knots) - dv - 1, rng)
            weights = rng.uniform(0.25, 4.0, points.shape[:2]) if rational else None
            found.append(BSplineSurface(points, u_knots, v_knots, weights))
    return found


def same_surface_bits(read, written) -> bool:
    """Same class, poles, weights and knots, byte for byte."""
    if type(read) is not type(written) or read.points.tobytes() != written.points.tobytes():
        return False
    if (read.weights is None) != (written.weights is None):
        return False
    if read.weights is not None and read.weights.tobytes() != written.weights.tobytes():
        return False
    if isinstance(written, BSplineSurface):
        return read.u_knots.tobytes() == written.u_knots.tobytes() and read.v_knots.tobytes() == written.v_knots.tobytes()
    return True


def occt_faces(path: Path, millimetres_per_unit: float = 1.0) -> list:
    """The faces' Geom surfaces as OCCT's own STEPControl_Reader reads the file (in this process: a third party).

    ``millimetres_per_unit``: the reader's system unit, the file's (OCCT would convert its numbers to mm).
    """
    reader = STEPControl_Reader()
    assert reader.ReadFile(str(path)).name == "IFSelect_RetDone"
    reader.SetSystemLengthUnit(millimetres_per_unit)
    reader.TransferRoots()
    faces = compat.shape_map()
    TopExp.MapShapes_s(reader.OneShape(), TopAbs_FACE, faces)
    return [BRep_Tool.Surface_s(compat.as_face(faces.FindKey(i))) for i in range(1, faces.Extent() + 1)]


def occt_matches(geom, surface) -> bool:
    """OCCT's surface holds the polarcad surface's poles, weights and knot vectors bit for bit."""
    rows, columns = geom.NbUPoles(), geom.NbVPoles()
    poles = np.array([[list(geom.Pole(i, j).Coord()) for j in range(1, columns + 1)] for i in range(1, rows + 1)])
    if poles.tobytes() != surface.points.tobytes():
        return False
    if surface.weights is not None:
        weights = np.array([[geom.Weight(i, j) for j in range(1, columns + 1)] for i in range(1, rows + 1)])
        if weights.tobytes() != surface.weights.tobytes():
            return False
    if isinstance(surface, BSplineSurface):
        knots = [geom.UKnot(i) for i in range(1, geom.NbUKnots() + 1) for _ in range(geom.UMultiplicity(i))]
        if np.array(knots).tobytes() != surface.u_knots.tobytes():
            return False
        knots = [geom.VKnot(i) for i in range(1, geom.NbVKnots() + 1) for _ in range(geom.VMultiplicity(i))]
        return np.array(knots).tobytes() == surface.v_knots.tobytes()
    return True


@pytest.fixture(scope="module")
def written(tmp_path_factory: pytest.TempPathFactory) -> tuple[list, Path]:
    """Fifty surfaces (degrees 1..25 each way, polynomial and rational) in one file, written once."""
    surfaces = surfaces_1_to_25(False, 1) + surfaces_1_to_25(True, 2)
    path = polarcad.export_step(surfaces, tmp_path_factory.mktemp("surfaces") / "surfaces.step", unit="inch")
    return surfaces, path


def test_every_surface_reads_back_bit_for_bit(written: tuple[list, Path]) -> None:
    surfaces, path = written
    back = polarcad.import_step(path)
    assert back.unit == "inch" and back.unconverted == ()
    identical = [same_surface_bits(read, surface) for read, surface in zip(back.surfaces, surfaces, strict=True)]
    print(f"import_step: {sum(identical)} of {len(surfaces)} surfaces read back identical")
    assert all(identical)
    assert {s.degree_u for s in surfaces} == {s.degree_v for s in surfaces} == set(range(1, 26))


def test_occt_own_reader_sees_the_same_numbers(written: tuple[list, Path]) -> None:
    surfaces, path = written
    geoms = occt_faces(path, 25.4)
    assert len(geoms) == len(surfaces)
    identical = [occt_matches(geom, surface) for geom, surface in zip(geoms, surfaces, strict=True)]
    print(f"STEPControl_Reader: {sum(identical)} of {len(surfaces)} surfaces hold the written numbers")
    assert all(identical)


def test_what_the_file_holds(written: tuple[list, Path]) -> None:
    surfaces, path = written
    text = path.read_text()
    beziers = sum(isinstance(surface, BezierSurface) for surface in surfaces)
    assert len(re.findall(r"ADVANCED_FACE\s*\(", text)) == len(surfaces)
    assert len(re.findall(r"RATIONAL_B_SPLINE_SURFACE\s*\(", text)) == sum(surface.is_rational for surface in surfaces)
    assert len(re.findall(r"\.PIECEWISE_BEZIER_KNOTS\.\s*\)", text)) >= beziers  # Bezier surfaces (their edges' curves too)
    assert "BEZIER_SURFACE" not in text
    assert re.search(r"CONVERSION_BASED_UNIT\('INCH'", text)
    # no REAL longer than the shortest round-trip form: the writer's 17 digits were shortened
    assert "0.33333333333333331" not in text


def test_a_closed_surface_reads_back_as_written_not_periodic(tmp_path: Path) -> None:
    """OCCT's reader makes a B-spline surface with equal first and last rows periodic: the file's entity is read."""
    rng = np.random.default_rng(5)
    points = rng.standard_normal((5, 4, 3))
    points[-1] = points[0]
    points[0, 0, 0] = points[-1, 0, 0] = -0.0
    weights = rng.uniform(0.5, 2.0, (5, 4))
    weights[-1] = weights[0]
    closed = BSplineSurface(points, [0, 0, 0, 0.5, 0.75, 4 / 3, 4 / 3, 4 / 3], [0, 0, 0, 0, 1, 1, 1, 1], weights)
    path = polarcad.export_step([closed], tmp_path / "closed.step")
    records = read_step_records(path)
    assert [face["source"] for face in records["faces"]] == ["entity"]
    (back,) = polarcad.import_step(path).surfaces
    assert same_surface_bits(back, closed)
    assert occt_faces(path)[0].IsUPeriodic()  # what OCCT's reader does with the same file


def test_surfaces_curves_and_shapes_mix_in_one_file(tmp_path: Path) -> None:
    curve = polarcad.BezierCurve([[0.0, 0.0, 5.0], [1.0, 1.0 / 3.0, 5.0], [2.0, 0.0, 5.0]])
    third = Fraction(1, 3)
    surface = BezierSurface([[[0, 0, 0], [0, 1, third]], [[1, 0, third / 2], [1, 1, third]]])  # exact: written rounded
    box = BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape()
    back = polarcad.import_step(polarcad.export_step([curve, [surface, box]], tmp_path / "mixed.step"))
    assert sum(read.points.tobytes() == curve.points.tobytes() for read in back) == 1  # the loose curve, among face edges
    assert sum(same_surface_bits(read, surface.to_float()) for read in back.surfaces) == 1  # order: OCCT's, not the list's
    planes = [read for read in back.surfaces if isinstance(read, BSplineSurface)]
    assert len(planes) == 6 and all(isinstance(plane, BSplineSurface) and plane.degrees == (1, 1) for plane in planes)
    corners = {tuple(point) for plane in planes for point in plane.points.reshape(-1, 3).tolist()}
    assert corners == {(x, y, z) for x in (0.0, 1.0) for y in (0.0, 2.0) for z in (0.0, 3.0)}


def test_a_cylinder_face_comes_as_its_exact_rational_surface(tmp_path: Path) -> None:
    path = polarcad.export_step(BRepPrimAPI_MakeCylinder(2.0, 3.0).Shape(), tmp_path / "cylinder.step")
    records = read_step_records(path)
    back = polarcad.import_step(path)
    assert sorted(face["source"] for face in records["faces"]) == ["analytic"] * 3
    side = next(surface for surface in back.surfaces if surface.degrees == (2, 1))
    u = np.linspace(0.0, 2.0 * np.pi, 9)
    radii = np.hypot(*side.evaluate(u, np.full(9, 1.5))[:, :2].T)
    assert np.max(np.abs(radii - 2.0)) <= 8 * np.finfo(float).eps * 3.0  # the 8 eps S of analytic_surface, S = 3


def test_a_surface_above_degree_25_is_refused_naming_the_item(tmp_path: Path) -> None:
    surface = BezierSurface(np.zeros((27, 2, 3)) + np.arange(27.0)[:, None, None])
    with pytest.raises(polarcad.DegreeLimitError, match="item 1"):
        polarcad.export_step([polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.0]]), surface], tmp_path / "high.step")
    assert not (tmp_path / "high.step").exists()


def test_a_face_whose_data_is_not_a_surface_is_listed_not_raised() -> None:
    """NaN poles or a weight that is not positive leave the face out (named, with why); the file's curves still read."""
    from polarcad.occt.step.surface_data import file_surfaces
    from polarcad.occt.step.surfaces import surface_data

    poles = np.zeros((3, 4, 3)).tolist()
    poles[1][2][1] = float("nan")
    raw = {"u_degree": 2, "v_degree": 3, "poles": poles, "weights": None, "u_knots": None, "u_multiplicities": None,
           "v_knots": None, "v_multiplicities": None, "periodic": [False, False]}  # fmt: skip
    data, error = surface_data(raw)
    assert data is None and error is not None and "index (1, 2)" in error[1] and "nan" in error[1]
    zero_weight = [[1.0] * 4, [1.0, 0.0, 1.0, 1.0], [1.0] * 4]
    weighted, refusal = surface_data({**raw, "poles": np.zeros((3, 4, 3)).tolist(), "weights": zero_weight})
    assert weighted is None and refusal is not None and "index (1, 1)" in refusal[1]
    face = {"type": "Geom_BSplineSurface", "source": "face", "raw": raw, "surface": data, "error": error, "boundary": []}
    surfaces, left_out = file_surfaces({"faces": [face]})
    assert surfaces == [] and left_out[0].face == 0 and "index (1, 2)" in left_out[0].reason


finite = st.one_of(st.floats(min_value=-1e6, max_value=1e6, allow_subnormal=True), st.sampled_from(SPECIAL))
"""Pole coordinates: any double within 1e6 (subnormals and -0.0 among them). Wider is not a STEP round trip:
measured, OCCT's reader (both stacks) fails on the face of poles 0, 3, 1e10 and 6.5e97 ("Exception is raised.
Entity was not translated"), which polarcad builds valid and writes."""


@given(
    st.lists(finite, min_size=18, max_size=18),
    st.lists(st.floats(min_value=0.125, max_value=8.0), min_size=6, max_size=6),
    st.booleans(),
)
@fuzz_settings(10)
def test_any_finite_poles_and_weights_read_back_bit_for_bit(values: list, weights: list, rational: bool) -> None:
    """Whatever doubles a 1 x 2 surface holds (subnormals, -0.0, up to 1e6), OCCT's reader reads the written file's bits."""
    from polarcad.occt.step.write import step_bytes

    surface = BezierSurface(np.array(values).reshape(2, 3, 3), np.array(weights).reshape(2, 3) if rational else None)
    try:
        text = step_bytes(surface)
    except polarcad.PolarcadError:  # a degenerate surface (its corners one point, ...): refused before OCCT, not written
        assume(False)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "fuzz.step"
        path.write_bytes(text)
        (geom,) = occt_faces(path)
    assert occt_matches(geom, surface)


def test_export_step_verifies_surfaces_against_what_reads_back(tmp_path: Path) -> None:
    """The surface is written as a shell of its face, so the file reads back as the shape written (topology included)."""
    surfaces = surfaces_1_to_25(True, 9)[:4]
    path = polarcad.export_step(surfaces, tmp_path / "verified.step", verify=True)
    assert re.search(r"OPEN_SHELL\s*\(", path.read_text())
    assert all(same_surface_bits(read, surface) for read, surface in zip(polarcad.import_step(path).surfaces, surfaces, strict=True))
