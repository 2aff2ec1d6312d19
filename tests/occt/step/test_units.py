"""STEP units (issue 10): every file polarcad writes declares the unit its numbers are in.

A file in each unit (mm, inch, cm, m) is made with OCCT's own writer
(``write.step.unit``: OCCT converts the millimetre model to that unit), then
``trim`` and ``bezierize`` (:mod:`polarcad.tools.workflows`) run on it, and
gmsh -- a third-party reader with its own OCCT, told to convert to
millimetres (``Geometry.OCCTargetUnit``) -- must see the output at the
input's size. The same runs over the shared corpus files that declare inch,
cm or m (skipped without ``../shared/corpus``).

How close is "the same size": the output holds the input's numbers unchanged
(same unit), so gmsh multiplies both by the same factor; what differs is
only the evaluation of a B-spline at a knot against the end point of its
Bezier piece, a few ulps. The bound is :data:`ULPS` ulps of the model size
(``numpy.spacing`` of the largest coordinate); a unit error is off by a
factor of 2.54 at least.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt.step.read import StepCurves, read_step_records
from polarcad.tools.workflows import bezierize_step, trim_step

from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
from OCP.gp import gp_Pnt
from OCP.Interface import Interface_Static
from OCP.STEPControl import STEPControl_AsIs, STEPControl_Controller, STEPControl_Writer

CORPUS = Path(__file__).resolve().parents[3] / ".." / "shared" / "corpus"

ULPS = 64
"""Ulps of the model size two readings of the same point may differ by (see the module docstring)."""

UNITS = {"mm": ("MM", 1.0), "inch": ("INCH", 25.4), "cm": ("CM", 10.0), "m": ("M", 1000.0)}
"""The units made here: name -> (OCCT's write.step.unit, mm per unit)."""

CORPUS_UNITS = {
    "ideas_dm1.stp": "inch",
    "proe2001_k1.stp": "inch",
    "sw2013_featuretype.step": "inch",
    "stdev_colorsegment_42811.stp": "cm",
    "onshape_glue_connector_top_A.step": "m",
}
"""The shared corpus files that are not in millimetres, with the unit their unit entities declare."""

GMSH = textwrap.dedent(
    """
    import json, sys
    import gmsh
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setString("Geometry.OCCTargetUnit", "MM")
    gmsh.model.occ.importShapes(sys.argv[1])
    gmsh.model.occ.synchronize()
    params = json.loads(sys.argv[2])
    vertices = [list(gmsh.model.getValue(0, tag, [])) for _, tag in gmsh.model.getEntities(0)]
    curves = []
    for _, tag in gmsh.model.getEntities(1):
        low, high = gmsh.model.getParametrizationBounds(1, tag)
        at = [low[0], high[0], *params]
        curves.append(list(gmsh.model.getValue(1, tag, at)))
    gmsh.finalize()
    print(json.dumps({"vertices": vertices, "curves": curves}))
    """
)


def gmsh_reads(path: Path, params: tuple[float, ...] = ()) -> tuple[np.ndarray, list[np.ndarray]]:
    """gmsh's vertices (n x 3, mm) and, per curve, its points at its two ends then at ``params``, in millimetres."""
    probe = subprocess.run([sys.executable, "-c", "import gmsh"], capture_output=True, text=True, check=False)
    if probe.returncode != 0:
        pytest.skip(f"gmsh cannot be imported here: {probe.stderr.strip().splitlines()[-1:]}")
    done = subprocess.run(
        [sys.executable, "-c", GMSH, str(path), json.dumps(list(params))],
        capture_output=True,
        text=True,
        check=True,
        timeout=300,
        env={**os.environ, "OMP_NUM_THREADS": "1"},
    )
    data = json.loads(done.stdout.strip().splitlines()[-1])
    return np.array(data["vertices"]).reshape(-1, 3), [np.array(values).reshape(-1, 3) for values in data["curves"]]


def occt_file(shape: object, path: Path, unit: str) -> Path:
    """``shape`` (in millimetres) written by OCCT's own writer in ``unit``: OCCT converts the numbers."""
    STEPControl_Controller.Init_s()
    saved = Interface_Static.CVal_s("write.step.unit")
    Interface_Static.SetCVal_s("write.step.unit", UNITS[unit][0])
    try:
        writer = STEPControl_Writer()
        writer.Transfer(shape, STEPControl_AsIs)
        writer.Write(str(path))
    finally:
        Interface_Static.SetCVal_s("write.step.unit", saved)
    return path


def spline_edge() -> object:
    """A cubic B-spline edge with two interior knots, in millimetres (about 60 mm across)."""
    spline = polarcad.BSplineCurve(
        [[0, 0, 0], [10, 25, 5], [30, 20, -10], [40, -5, 20], [50, 15, 0], [60, 10, 10]], [0, 0, 0, 0, 0.3, 0.7, 1, 1, 1, 1]
    )
    return polarcad.to_topods_edge(spline)


def box() -> object:
    """A solid box, in millimetres: its vertices are exact in any unit's numbers (lines only, no conic round-off)."""
    return BRepPrimAPI_MakeBox(gp_Pnt(5.0, -3.0, 2.0), 12.5, 30.0, 7.25).Shape()


def ends(curve: polarcad.BezierCurve | polarcad.BSplineCurve) -> np.ndarray:
    """The curve's two end points (a Bezier curve on [0, 1], a B-spline on its domain)."""
    return curve.evaluate([0.0, 1.0] if isinstance(curve, polarcad.BezierCurve) else list(curve.domain))


def bound(points: np.ndarray) -> float:
    """:data:`ULPS` ulps of the model size: the largest coordinate's magnitude."""
    return float(ULPS * np.spacing(np.abs(points).max()))


def assert_each_near_one(found: np.ndarray, among: np.ndarray, tolerance: float) -> None:
    """Every point of ``found`` is within ``tolerance`` (per coordinate) of some point of ``among``."""
    for point in found:
        assert np.abs(among - point).max(axis=1).min() <= tolerance, f"{point} is not in the input (as gmsh reads it)"


# --------------------------------------------------------------------------------------------- own files, each unit


@pytest.fixture(scope="module", params=list(UNITS))
def unit_files(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> tuple[str, Path, Path]:
    """(unit, a one-edge B-spline file, a solid box's file), written by OCCT in that unit."""
    unit = request.param
    folder = tmp_path_factory.mktemp(f"unit-{unit}")
    return unit, occt_file(spline_edge(), folder / "curve.step", unit), occt_file(box(), folder / "model.step", unit)


def test_import_step_says_the_unit_of_its_numbers(unit_files: tuple[str, Path, Path]) -> None:
    unit, curve_file, _ = unit_files
    curves = polarcad.import_step(curve_file)
    assert isinstance(curves, StepCurves) and isinstance(curves, list)
    assert (curves.unit, curves.millimetres_per_unit) == (unit, UNITS[unit][1])
    records = read_step_records(curve_file)
    assert (records["unit"], records["millimetres_per_unit"]) == (unit, UNITS[unit][1])
    (spline,) = curves  # the numbers are the file's: 60 mm is 60 / factor units
    assert np.abs(spline.points).max() * UNITS[unit][1] == pytest.approx(60.0, rel=1e-12)


def test_trim_keeps_the_size_gmsh_sees(unit_files: tuple[str, Path, Path], tmp_path: Path) -> None:
    """gmsh (converting to mm) sees the trimmed piece's ends where it sees the input curve at a and b."""
    unit, source, _ = unit_files
    a, b = 0.2, 0.85
    piece = trim_step(source, tmp_path / "piece.step", 0, a, b)
    _, (theirs,) = gmsh_reads(source, (a, b))
    _, (ours,) = gmsh_reads(tmp_path / "piece.step")
    tolerance = bound(theirs)
    assert np.abs(ours[:2] - theirs[2:]).max() <= tolerance
    assert f"{unit}" == polarcad.import_step(tmp_path / "piece.step").unit
    in_mm = ends(piece) * UNITS[unit][1]  # polarcad's numbers, in the source's unit, times its factor
    assert np.abs(in_mm - ours[:2]).max() <= tolerance


def test_bezierize_keeps_the_size_gmsh_sees(unit_files: tuple[str, Path, Path], tmp_path: Path) -> None:
    """Every vertex gmsh sees in the input is a vertex of the output (a solid), and so are a spline's knot points."""
    unit, curve_file, model_file = unit_files
    for name, source in (("model", model_file), ("curve", curve_file)):
        bezierize_step(source, tmp_path / f"{name}.step")
        assert polarcad.import_step(tmp_path / f"{name}.step").unit == unit
    theirs, _ = gmsh_reads(model_file)
    ours, _ = gmsh_reads(tmp_path / "model.step")
    assert len(theirs) and len(ours) >= len(theirs)
    assert_each_near_one(theirs, ours, bound(theirs))
    _, (spline,) = gmsh_reads(curve_file, (0.3, 0.7))  # the spline's interior knots: its pieces join there
    _, pieces = gmsh_reads(tmp_path / "curve.step")
    assert len(pieces) == 3
    joins = np.vstack([piece[:2] for piece in pieces])
    assert_each_near_one(spline, joins, bound(spline))
    assert_each_near_one(joins, spline, bound(spline))


# --------------------------------------------------------------------------------------------- the shared corpus


def corpus_file(name: str) -> Path:
    path = CORPUS / name
    if not path.is_file():
        pytest.skip(f"the shared corpus (../shared/corpus next to the clone) is absent: no {name}")
    return path


@pytest.mark.parametrize("name", sorted(CORPUS_UNITS))
def test_corpus_files_keep_their_unit_and_size(name: str, tmp_path: Path) -> None:
    """Inch, cm and m files from other CAD systems: trim and bezierize write their unit, gmsh sees the same size."""
    source, unit = corpus_file(name), CORPUS_UNITS[name]
    factor = polarcad.occt.step.records.LENGTH_UNITS[unit][1]
    records = read_step_records(source)
    assert (records["unit"], records["millimetres_per_unit"]) == (unit, factor)
    edge = next(index for index, record in enumerate(records["edges"]) if record["curve"] is not None)
    first, last = records["edges"][edge]["range"]
    piece = trim_step(source, tmp_path / "piece.step", edge, first + (last - first) / 4, last - (last - first) / 4)
    _, (ours,) = gmsh_reads(tmp_path / "piece.step")
    model_size = np.abs([record["ends"][0]["value"] for record in records["edges"]]).max() * factor
    tolerance = float(ULPS * np.spacing(model_size))
    assert np.abs(ends(piece) * factor - ours[:2]).max() <= tolerance
    bezierize_step(source, tmp_path / "pieces.step")
    assert polarcad.import_step(tmp_path / "pieces.step").unit == unit
    theirs, _ = gmsh_reads(source)
    mine, _ = gmsh_reads(tmp_path / "pieces.step")
    assert_each_near_one(theirs, mine, tolerance)
