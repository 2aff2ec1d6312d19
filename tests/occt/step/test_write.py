"""polarcad.occt.step.write: lossless STEP files that round-trip bit for bit (and gmsh reads them alike)."""

from __future__ import annotations

import json
import math
import os
import re
import subprocess
import sys
import textwrap
from decimal import Decimal
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

pytest.importorskip("OCP")

import polarcad
from polarcad.occt import edges
from tests.occt.step_support import (
    compound,
    data_reals,
    default_writer,
    geom_data,
    same_bits,
    significant_digits,
    wiggly_curves,
)

from OCP.BRep import BRep_Tool
from OCP.Geom import Geom_Circle, Geom_Ellipse, Geom_Line
from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt
from OCP.Interface import Interface_Static
from OCP.STEPControl import STEPControl_Controller


def exact_pieces() -> list:
    """Untrimmed edges of trimmed pieces: conic arcs, a line, a B-spline across its knots (trim_edge)."""
    frame = gp_Ax2(gp_Pnt(1.0, 2.0, 3.0), gp_Dir(0.3, 0.4, 0.5))
    spline = polarcad.BSplineCurve(
        [[0, 0, 0], [1, 2, 0.5], [3, 2, -1], [4, 0, 2], [6, 1, 1], [7, 3, 0]],
        [0, 0, 0, 0.3, 0.5, 0.8, 1, 1, 1],
        [1.0, 0.7, 1.4, 0.9, 1.1, 1.0],
    )
    return [
        edges.trim_edge(Geom_Circle(frame, 7.5), 0.3, 2.9, keep_kind=False),
        edges.trim_edge(Geom_Circle(frame, 7.5), -1.0, 4.0, keep_kind=False),  # across the seam, several pieces
        edges.trim_edge(Geom_Ellipse(frame, 9.0, 2.0 / 3.0), 0.1, 6.2, keep_kind=False),
        edges.trim_edge(Geom_Line(gp_Pnt(1.0, 2.0, 3.0), gp_Dir(1.0, 1.0, 0.3)), -math.pi, math.e, keep_kind=False),
        edges.trim_edge(polarcad.to_topods_edge(spline), 0.1, 0.77),
        edges.trim_edge(polarcad.to_topods_edge(spline), 0.9, 0.2),  # reversed
    ]

@pytest.fixture(scope="module")
def round_trip(tmp_path_factory: pytest.TempPathFactory) -> tuple[list, list, str]:
    """Curves and exact pieces, exported once and read back once."""
    items = wiggly_curves() + exact_pieces()
    path = polarcad.export_step(items, tmp_path_factory.mktemp("step") / "round trip.step")
    return items, polarcad.import_step(path), path.read_text()

def test_curves_round_trip_bit_for_bit(round_trip: tuple[list, list, str]) -> None:
    items, back, _ = round_trip
    assert len(back) == len(items)
    bezier, rational, spline = items[:3]
    assert isinstance(back[0], polarcad.BezierCurve) and isinstance(back[1], polarcad.BezierCurve)
    same_bits(back[0], bezier.points, None)
    same_bits(back[1], rational.points, rational.weights)
    assert isinstance(back[2], polarcad.BSplineCurve)
    same_bits(back[2], spline.points, spline.weights, spline.knots)


def test_trimmed_pieces_round_trip_bit_for_bit(round_trip: tuple[list, list, str]) -> None:
    items, back, _ = round_trip
    for edge, curve in zip(items[3:], back[3:], strict=True):
        points, weights, knots = geom_data(edge)
        same_bits(curve, points, weights, None if isinstance(curve, polarcad.BezierCurve) else knots)
        domain = (0.0, 1.0) if isinstance(curve, polarcad.BezierCurve) else curve.domain
        assert domain == BRep_Tool.Range_s(edge)  # the piece itself, untrimmed


def test_every_real_is_the_shortest_exact_decimal(round_trip: tuple[list, list, str]) -> None:
    """Each REAL is repr's digits in ISO 10303-21 form: no shorter decimal reads back to the same double."""
    from polarcad.occt.step.write import shortest_real

    reals = data_reals(round_trip[2])
    assert len(reals) > 200
    assert all(token == shortest_real(float(token)) for token in reals)
    assert all("." in token and "e" not in token for token in reals)  # a STEP REAL keeps its decimal point: 0., not 0
    digits = {significant_digits(token) for token in reals if float(token) != 0.0}
    assert max(digits) == 17 and min(digits) == 1  # 17 where a double needs them, 1 for 0.5 or 2.


def test_trimmed_curve_parameters_are_the_exact_domain_ends(round_trip: tuple[list, list, str]) -> None:
    """OCCT writes TRIMMED_CURVE even for untrimmed edges: its parameters are exactly the curve's domain ends."""
    items, _, text = round_trip
    trims = re.findall(
        r"TRIMMED_CURVE\(\s*'',\s*#\d+,\s*\(\s*#\d+,\s*PARAMETER_VALUE\(\s*([^)\s]*)\s*\)\s*\)\s*,\s*"
        r"\(\s*#\d+,\s*PARAMETER_VALUE\(\s*([^)\s]*)\s*\)",
        text,
    )
    assert len(trims) == len(items)
    expected = []
    for item in items:
        if isinstance(item, polarcad.BezierCurve):
            expected.append((0.0, 1.0))
        elif isinstance(item, polarcad.BSplineCurve):
            expected.append(item.domain)
        else:
            expected.append(BRep_Tool.Range_s(item))
    assert [(float(a), float(b)) for a, b in trims] == [tuple(map(float, pair)) for pair in expected]
    assert "CIRCLE(" not in text and "ELLIPSE(" not in text and "LINE(" not in text  # pieces, not full curves


def test_loose_trimmed_edges_of_shapes_are_written_as_their_exact_pieces(tmp_path: Path) -> None:
    """A sub-range edge (what build123d and CadQuery make for arcs) is written as polarcad's piece, not a full circle."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge

    arc = BRepBuilderAPI_MakeEdge(Geom_Circle(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 10.0), 0.0, math.pi / 2).Edge()
    line = BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(1 / 3, 2 / 3, 0.1)).Edge()
    path = polarcad.export_step([compound([arc, line])], tmp_path / "shapes.step")
    text = path.read_text()
    assert "CIRCLE(" not in text and "LINE(" not in text
    back = polarcad.import_step(path)
    expected = [polarcad.from_occt(arc), polarcad.from_occt(line)]
    for curve, reference in zip(back, expected, strict=True):
        same_bits(curve, reference.points, reference.weights)
    # the default writer keeps the full circle and trims it with a rounded parameter
    lossy = default_writer(arc, tmp_path / "default.step").read_text()
    assert "CIRCLE(" in lossy and "PARAMETER_VALUE(1.570796326795)" in lossy


def test_the_default_writer_rounds_and_polarcad_does_not(tmp_path: Path) -> None:
    curve = wiggly_curves()[0]
    default = default_writer(polarcad.to_topods_edge(curve), tmp_path / "default.step")
    assert max(significant_digits(token) for token in data_reals(default.read_text())) <= 14
    (back,) = polarcad.import_step(default)
    assert back.points.tobytes() != curve.points.tobytes()  # what polarcad's export fixes


def test_cad_framework_shapes_export(tmp_path: Path) -> None:
    """build123d or CadQuery objects (anything with .wrapped) and a solid: faces as OCCT writes them."""
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox

    class Wrapped:  # what build123d and CadQuery shapes look like to export_step
        def __init__(self, shape) -> None:
            self.wrapped = shape

    box = BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape()
    curve = wiggly_curves()[1]
    path = polarcad.export_step([Wrapped(box), curve], tmp_path / "box.step")
    back = polarcad.import_step(path)
    assert len(back) == 13  # the box's 12 edges, then the curve
    same_bits(back[-1], curve.points, curve.weights)


def test_workplanes_are_unwrapped_by_interop_and_occt_knows_no_framework(tmp_path: Path) -> None:
    """polarcad.export_step takes a Workplane's objects (.vals()); polarcad.occt.step refuses what it does not know."""
    from polarcad.occt import step

    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox

    class Wrapped:
        def __init__(self, shape) -> None:
            self.wrapped = shape

    class Workplane:  # what a CadQuery Workplane looks like to export_step
        def vals(self) -> list:
            return [Wrapped(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape())]

    assert len(polarcad.import_step(polarcad.export_step([Workplane()], tmp_path / "workplane.step"))) == 12
    with pytest.raises(polarcad.UnsupportedCurveError, match=r"export_step takes polarcad curves.*got Wrapped at index 1"):
        step.export_step([wiggly_curves()[1], Wrapped(BRepPrimAPI_MakeBox(1.0, 1.0, 1.0).Shape())], tmp_path / "b.step")
    assert not (tmp_path / "b.step").exists()


@pytest.mark.skipif(
    not any(__import__("importlib").util.find_spec(name) for name in ("build123d", "cadquery")),
    reason="neither build123d nor CadQuery is installed here",
)
def test_framework_arc_exports_as_its_exact_piece(tmp_path: Path) -> None:
    try:
        import build123d

        arc = build123d.Edge.make_circle(10, start_angle=0, end_angle=90)
    except ImportError:
        import cadquery

        arc = cadquery.Edge.makeCircle(10, angle1=0, angle2=90)
    (back,) = polarcad.import_step(polarcad.export_step(arc, tmp_path / "arc.step"))
    reference = polarcad.from_occt(arc)
    same_bits(back, reference.points, reference.weights, reference.knots)


def test_the_file_declares_the_unit_asked_whatever_occt_works_in(tmp_path: Path) -> None:
    """The file says the unit asked for (mm by default, not OCCT's process-wide working unit) and keeps the numbers."""
    STEPControl_Controller.Init_s()
    saved = Interface_Static.CVal_s("xstep.cascade.unit")
    Interface_Static.SetCVal_s("xstep.cascade.unit", "M")
    curve = wiggly_curves()[1]
    try:
        default = polarcad.export_step(curve, tmp_path / "default.step")
        metres = polarcad.export_step(curve, tmp_path / "metres.step", unit="metre")
        assert Interface_Static.CVal_s("xstep.cascade.unit") == "M"  # restored to what it was
    finally:
        Interface_Static.SetCVal_s("xstep.cascade.unit", saved)
    assert "SI_UNIT(.MILLI.,.METRE.)" in default.read_text()
    assert "SI_UNIT($,.METRE.)" in metres.read_text()
    for path, unit in ((default, "mm"), (metres, "m")):
        back = polarcad.import_step(path)
        assert back.unit == unit
        same_bits(back[0], curve.points, curve.weights)


def test_an_unknown_unit_is_refused_before_anything_is_written(tmp_path: Path) -> None:
    for unit in ("yard", "", "MMM", 25.4):
        with pytest.raises(polarcad.InvalidParameterError, match=r"expected a STEP length unit \(mm, cm, m, .*got"):
            polarcad.export_step(wiggly_curves()[1], tmp_path / "a.step", unit=unit)  # type: ignore[arg-type]
    assert not list(tmp_path.iterdir())


def test_export_leaves_occt_settings_as_they_were(tmp_path: Path) -> None:
    STEPControl_Controller.Init_s()
    names = ["write.step.schema", "write.step.unit", "write.step.assembly", "xstep.cascade.unit"]
    before = [Interface_Static.CVal_s(name) for name in names]
    polarcad.export_step(wiggly_curves()[1], tmp_path / "a.step", unit="inch")
    assert [Interface_Static.CVal_s(name) for name in names] == before


def test_export_errors_are_clear(tmp_path: Path) -> None:
    with pytest.raises(polarcad.UnsupportedCurveError, match=r"export_step takes polarcad curves.*got str at index 0"):
        polarcad.export_step(["not a curve"], tmp_path / "a.step")
    with pytest.raises(polarcad.InvalidParameterError, match="at least one item"):
        polarcad.export_step([], tmp_path / "a.step")
    with pytest.raises(polarcad.StepError, match=r"cannot write the STEP file .*no-such-folder"):
        polarcad.export_step(wiggly_curves()[1], tmp_path / "no-such-folder" / "a.step")
    assert not list(tmp_path.iterdir())  # nothing half-written


# --------------------------------------------------------------------------------------------- gmsh


GMSH_SCRIPT = textwrap.dedent(
    """
    import json, sys
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.occ.importShapes(sys.argv[1])
    gmsh.model.occ.synchronize()
    curves = []
    for dim, tag in gmsh.model.getEntities(1):
        low, high = gmsh.model.getParametrizationBounds(1, tag)
        params = [low[0] + (high[0] - low[0]) * k / 16 for k in range(17)]
        curves.append({"params": params, "values": list(gmsh.model.getValue(1, tag, params))})
    gmsh.finalize()
    print(json.dumps(curves))
    """
)


def test_gmsh_reads_polarcad_files_and_agrees(tmp_path: Path) -> None:
    """gmsh (its own OCCT, in a child process: it must not share this one's) evaluates the curves as polarcad does."""
    probe = subprocess.run([sys.executable, "-c", "import gmsh"], capture_output=True, text=True, check=False)
    if probe.returncode != 0:
        pytest.skip(f"gmsh cannot be imported here: {probe.stderr.strip().splitlines()[-1:]}")
    path = polarcad.export_step(wiggly_curves(), tmp_path / "for gmsh.step")
    result = subprocess.run(
        [sys.executable, "-c", GMSH_SCRIPT, str(path)],
        capture_output=True,
        text=True,
        check=True,
        timeout=120,
        env={**os.environ, "OMP_NUM_THREADS": "1"},
    )
    curves = json.loads(result.stdout.strip().splitlines()[-1])
    ours = polarcad.import_step(path)
    assert len(curves) == len(ours)
    for theirs, curve in zip(curves, ours, strict=True):
        values = np.array(theirs["values"]).reshape(-1, 3)
        scale = np.abs(curve.points).max()
        assert np.abs(curve.evaluate(theirs["params"]) - values).max() <= 1e-12 * scale


# --------------------------------------------------------------------------------------------- shortest REALs


def parsed_control_points(text: bytes, tmp_path: Path) -> list[list[float]]:
    """The control points of every B-spline curve entity as OCCT's STEP parser reads them (no transfer)."""
    from OCP.STEPControl import STEPControl_Reader
    from OCP.StepGeom import StepGeom_BSplineCurve

    path = tmp_path / "parsed.step"
    path.write_bytes(text)
    reader = STEPControl_Reader()
    reader.ReadFile(str(path))
    model, found = reader.StepModel(), []
    for number in range(1, model.NbEntities() + 1):
        entity = model.Value(number)
        if isinstance(entity, StepGeom_BSplineCurve):
            for i in range(1, entity.NbControlPointsList() + 1):
                point = entity.ControlPointsListValue(i)
                found.append([point.CoordinatesValue(k) for k in range(1, point.NbCoordinates() + 1)])
    return found


SPECIAL = [
    0.1, 1.0 / 3.0, 100.0, 1e-05, -2.5e16, -0.0, 0.0, 5e-324, -5e-324, 2.2250738585072009e-308, 2.2250738585072014e-308,
    1.7976931348623157e308, -1.7976931348623157e308, 1e22, 1e23, 9007199254740993.0, 0.30000000000000004, 123456.789,
]


def test_special_doubles_are_read_back_bit_for_bit_by_occt_parser(tmp_path: Path) -> None:
    """Subnormals, the largest double, -0.0, halfway-looking decimals: OCCT's parser reads each shortest REAL exactly."""
    from polarcad.occt.step.write import shortest_real, step_bytes

    middle = [[SPECIAL[i], SPECIAL[(i + 5) % len(SPECIAL)], SPECIAL[(i + 11) % len(SPECIAL)]] for i in range(len(SPECIAL))]
    points = [[0.0, 0.0, 0.0], *middle, [1.0, 1.0, 1.0]]
    # export_step refuses coordinates past polarcad.occt.helpers.MAX_COORDINATE (issue 14): the curve is written
    # with placeholders, each then replaced by the writer's own token of its special double
    holders = [[1000.25 + 3 * i + k for k in range(3)] for i in range(len(middle))]
    text = step_bytes(polarcad.BezierCurve([points[0], *holders, points[-1]][:24]))
    for holder, special in zip((x for row in holders for x in row), (x for row in middle for x in row), strict=True):
        text = re.sub(rb"(?<![\w.])" + re.escape(shortest_real(holder).encode()) + rb"(?![\w.])", shortest_real(special).encode(), text)
    back = np.array(parsed_control_points(text, tmp_path))
    assert np.array_equal(back.view(np.int64), np.array(points[:24]).view(np.int64))  # bitwise: -0.0 is not 0.0
    assert b"-0.," in text and b"5.E-324" in text and b"1.7976931348623157E+308" in text


doubles = st.floats(allow_nan=False, allow_infinity=False)


def parsed_points(text: bytes, folder: Path) -> list[list[float]]:
    """Every CARTESIAN_POINT of a file, in entity order, as OCCT's STEP parser reads it."""
    from OCP.STEPControl import STEPControl_Reader
    from OCP.StepGeom import StepGeom_CartesianPoint

    path = folder / "points.step"
    path.write_bytes(text)
    reader = STEPControl_Reader()
    reader.ReadFile(str(path))
    model = reader.StepModel()
    entities = (model.Value(number) for number in range(1, model.NbEntities() + 1))
    return [
        [point.CoordinatesValue(k) for k in range(1, point.NbCoordinates() + 1)]
        for point in entities
        if isinstance(point, StepGeom_CartesianPoint)
    ]


@given(st.lists(st.tuples(doubles, doubles, doubles), min_size=1, max_size=40))
@settings(max_examples=30, deadline=None)
def test_random_doubles_round_trip_through_occt_parser(points: list[tuple[float, float, float]]) -> None:
    """Any finite doubles (as vertices: OCCT makes no edge of some), written shortest, parse back bit for bit."""
    import tempfile

    from polarcad.occt.step.write import step_bytes

    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex

    text = step_bytes(compound([BRepBuilderAPI_MakeVertex(gp_Pnt(*point)).Vertex() for point in points]))
    with tempfile.TemporaryDirectory() as folder:
        back = np.array(parsed_points(text, Path(folder))[-len(points) :])
    assert np.array_equal(back.view(np.int64), np.array(points).view(np.int64))


@given(doubles)
@settings(max_examples=2000)
def test_the_shortest_real_is_repr_in_iso_form_and_exact(value: float) -> None:
    from polarcad.occt.step.write import REAL_FORMAT, shortest_real, shortest_reals

    token = shortest_real(value)
    assert re.fullmatch(r"-?\d+\.\d*(E[+-]\d+)?", token)
    assert math.copysign(1.0, float(token)) == math.copysign(1.0, value) and float(token) == value
    assert Decimal(token) == Decimal(repr(value)) and len(token) <= len(repr(value)) + 1  # repr's digits, a point added
    assert len(token) <= len(REAL_FORMAT % value)
    assert shortest_reals(f"DATA;#1=A('{REAL_FORMAT % value}',{REAL_FORMAT % value});".encode()) == (
        f"DATA;#1=A('{REAL_FORMAT % value}',{token});".encode()
    )


def test_shortest_real_refuses_what_step_cannot_write() -> None:
    from polarcad.occt.step.write import shortest_real

    for value in (math.nan, math.inf, -math.inf):
        with pytest.raises(polarcad.InvalidParameterError, match=r"a STEP REAL must be finite, got"):
            shortest_real(value)


CORPUS = Path(__file__).resolve().parents[3] / ".." / "shared" / "corpus"
CORPUS_FILES = sorted(path.name for path in CORPUS.glob("*.st*p")) if CORPUS.is_dir() else ["(no shared corpus)"]


@pytest.mark.parametrize("name", CORPUS_FILES)
def test_corpus_models_written_shortest_parse_as_with_17_digits(name: str, tmp_path: Path) -> None:
    """Each real model of the shared corpus: the shortest REALs are the same doubles, as Python and OCCT's parser read them."""
    if not (CORPUS / name).is_file():
        pytest.skip("the shared corpus (../shared/corpus next to the clone) is absent")
    from polarcad.occt.helpers import quiet_messenger
    from polarcad.occt.step import write
    from polarcad.occt.step.child import _load, kept_unit

    with write._LOCK, quiet_messenger():
        reader, unit_mm, _ = _load(str(CORPUS / name))
        seventeen = write._print(reader.OneShape(), name, kept_unit(unit_mm))
    shortest = write.shortest_reals(seventeen)
    assert len(shortest) < len(seventeen)
    tokens = [data_reals(text.decode()) for text in (seventeen, shortest)]
    assert [float(token) for token in tokens[0]] == [float(token) for token in tokens[1]]
    assert [math.copysign(1.0, float(token)) for token in tokens[0]] == [math.copysign(1.0, float(token)) for token in tokens[1]]
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    ours, theirs = parsed_points(shortest, tmp_path / "a"), parsed_points(seventeen, tmp_path / "b")
    assert len(ours) > 10
    assert [[x.hex() for x in point] for point in ours] == [[x.hex() for x in point] for point in theirs]  # bitwise
