"""polarcad.tools.workflows: the trim and bezierize commands' STEP workflows."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.tools import workflows
from tests.occt.step_support import same_bits, wiggly_curves


def test_trim_step_writes_the_exact_piece(tmp_path: Path) -> None:
    curve = wiggly_curves()[0]
    source = polarcad.export_step(curve, tmp_path / "in.step")
    piece = workflows.trim_step(source, tmp_path / "out.step", 0, 0.2, 0.9)
    reference = curve.segment(0.2, 0.9)
    same_bits(piece, reference.points, None)
    (back,) = polarcad.import_step(tmp_path / "out.step")
    same_bits(back, reference.points, None)
    with pytest.raises(polarcad.InvalidParameterError, match=r"in\.step: edge 0: .*1\.3.*range.*extrapolate"):
        workflows.trim_step(source, tmp_path / "out.step", 0, 0.2, 1.3)  # a Bezier edge no longer extends silently
    piece = workflows.trim_step(source, tmp_path / "out.step", 0, 0.2, 1.3, extrapolate=True)  # on request it does
    same_bits(piece, curve.segment(0.2, 1.3).points, None)
    with pytest.raises(polarcad.InvalidParameterError, match=r"expected an edge number from 0 to 0 .*got 3"):
        workflows.trim_step(source, tmp_path / "out.step", 3, 0.2, 0.4)
    with pytest.raises(polarcad.InvalidParameterError, match="non-empty interval"):
        workflows.trim_step(source, tmp_path / "out.step", 0, 0.2, 0.2)
    with pytest.raises(polarcad.InvalidParameterError, match="expected by among .*'fraction'.*got 'angle'"):
        workflows.trim_step(source, tmp_path / "out.step", 0, 0.2, 0.4, by="angle")
    with pytest.raises(polarcad.InvalidParameterError, match="2 or 3 coordinates, got shape \\(4,\\)"):
        workflows.trim_step(source, tmp_path / "out.step", 0, [0.0, 1.0, 2.0, 3.0], 0.4, by="point")
    with pytest.raises(polarcad.InvalidParameterError, match="start's coordinate must be a finite real number, got nan"):
        workflows.trim_step(source, tmp_path / "out.step", 0, [0.0, float("nan")], 0.4, by="point")


def test_bezierize_step_writes_exact_pieces_with_exact_joins(tmp_path: Path) -> None:
    spline = wiggly_curves()[2]
    source = polarcad.export_step(spline, tmp_path / "in.step")
    result = workflows.bezierize_step(source, tmp_path / "out.step")
    assert result.pieces == len(spline.bezier_pieces()) == 4 and result.replaced_edges == 1
    assert result.summary == "0 solids, 0 shells, 0 faces kept; 1 edge replaced by 4 exact Bezier pieces"
    back = polarcad.import_step(tmp_path / "out.step")
    for piece, reference in zip(back, spline.bezier_pieces(), strict=True):
        same_bits(piece, reference.points, reference.weights)
    for left, right in zip(back[:-1], back[1:], strict=True):
        assert left.points[-1].tobytes() == right.points[0].tobytes()


CORPUS = Path(__file__).resolve().parents[2] / ".." / "shared" / "corpus"
SOLID_FILES = ["catia5_sg1.stp", "cocreate_io1.stp", "ideas_dm1.stp", "ug19_io1.stp", "occt75_ap203_0406.step"]


def _solids_and_faces(path: Path) -> tuple[int, int]:
    from polarcad.occt import compat

    from OCP.STEPControl import STEPControl_Reader
    from OCP.TopAbs import TopAbs_FACE, TopAbs_SOLID
    from OCP.TopExp import TopExp

    reader = STEPControl_Reader()
    reader.ReadFile(str(path))
    reader.TransferRoots()
    counts = []
    for kind in (TopAbs_SOLID, TopAbs_FACE):
        found = compat.shape_map()
        TopExp.MapShapes_s(reader.OneShape(), kind, found)
        counts.append(found.Extent())
    return counts[0], counts[1]


def test_bezierize_step_keeps_a_solid(tmp_path: Path) -> None:
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder

    source = polarcad.export_step(BRepPrimAPI_MakeCylinder(3.0, 5.0).Shape(), tmp_path / "in.step")
    result = workflows.bezierize_step(source, tmp_path / "out.step")
    assert (result.solids, result.shells, result.faces, result.invalid) == (1, 1, 3, 0)
    assert result.summary == "1 solid, 1 shell, 3 faces kept; 3 edges replaced by 9 exact Bezier pieces"
    assert _solids_and_faces(tmp_path / "out.step") == (1, 3)
    text = (tmp_path / "out.step").read_text()
    assert text.count("VERTEX_POINT(") == 8 and "MANIFOLD_SOLID_BREP" in text  # the 2 vertices, and 3 joins on each circle


def test_bezierize_step_errors(tmp_path: Path) -> None:
    with pytest.raises(polarcad.StepError, match="no STEP file at"):
        workflows.bezierize_step(tmp_path / "missing.step", tmp_path / "out.step")
    with pytest.raises(polarcad.InvalidParameterError, match="timeout must be a positive number"):
        workflows.bezierize_step(polarcad.export_step(wiggly_curves()[0], tmp_path / "in.step"), tmp_path / "o.step", timeout=0)
    (tmp_path / "folder").mkdir()
    with pytest.raises(polarcad.StepError, match="cannot write the STEP file"):
        workflows.bezierize_step(tmp_path / "in.step", tmp_path / "folder")


@pytest.mark.skipif(not CORPUS.is_dir(), reason="the shared corpus (../shared/corpus next to the clone) is absent")
@pytest.mark.parametrize("name", SOLID_FILES)
def test_bezierize_step_keeps_the_corpus_solids(name: str, tmp_path: Path) -> None:
    source = CORPUS / name
    result = workflows.bezierize_step(source, tmp_path / "out.step")
    solids, faces = _solids_and_faces(source)
    assert solids > 0 and (result.solids, result.faces) == (solids, faces) == _solids_and_faces(tmp_path / "out.step")
    assert result.invalid == 0 and result.replaced_edges > 0


def test_the_library_workflows_refuse_to_write_over_their_input(tmp_path: Path) -> None:
    """Issue 14 (R26): trim_step and bezierize_step, not only the CLI, refuse an output that is their input."""
    import os

    from polarcad.tools.workflows import bezierize_step, trim_step

    source = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [4.0, 1.0]]), tmp_path / "in.step")
    before = source.read_bytes()
    os.link(source, tmp_path / "hard.step")
    for target in (source, tmp_path / "." / "in.step", tmp_path / "hard.step"):
        with pytest.raises(polarcad.InvalidParameterError, match="another file than the input"):
            trim_step(source, target, 0, 0.25, 0.75)
        with pytest.raises(polarcad.InvalidParameterError, match="another file than the input"):
            bezierize_step(source, target)
    assert source.read_bytes() == before
