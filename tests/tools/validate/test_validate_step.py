"""polarcad.tools.validate end to end: lossy files and seeded defects that OCCT's BRepCheck passes are flagged; clean files are clean.

The rule for rounded REALs is tested in test_reals.py, each check on hand-made records in the other files here.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt import edges
from polarcad.tools.validate import validate_shape, validate_step
from tests.occt import step_support as support

from OCP.BRepCheck import BRepCheck_Analyzer


def checks(report) -> list[str]:
    return sorted({finding.check for finding in report.findings})


@pytest.fixture(scope="module")
def clean_report(tmp_path_factory: pytest.TempPathFactory):
    """Lossless curves, a B-spline's Bezier pieces (tangent joins) and two curves meeting at a corner."""
    bezier, rational, spline = support.wiggly_curves()
    pieces = edges.to_topods_edges(list(spline.bezier_pieces()))
    corner = support.kinked_curves(math.pi / 2)
    path = tmp_path_factory.mktemp("clean") / "clean.step"
    polarcad.export_step([bezier, rational, *pieces, *corner], path)
    return validate_step(path)


def test_a_lossless_file_is_clean(clean_report) -> None:
    report = clean_report
    assert report.findings == () and report.verdict == "clean" and report.exit_code == 0
    assert [edge.kind for edge in report.edges] == ["B-spline"] * len(report.edges)  # STEP stores Beziers as B-splines
    assert [edge.degree for edge in report.edges] == [25, 4, 3, 3, 3, 3, 3, 3]
    assert [edge.rational for edge in report.edges] == [False, True, True, True, True, True, False, False]
    assert max(edge.deviation for edge in report.edges) < 16  # polarcad and OCCT's Geom Value agree to round-off
    assert all(edge.samples >= 9 for edge in report.edges)
    assert report.reals.longest == 17 and report.reals.rounded == 0
    assert all(gap == 0.0 for edge in report.edges for gap in edge.vertex_gaps)


def test_joins_of_exact_pieces_are_c0_and_g1(clean_report) -> None:
    joins = [join for join in clean_report.joins if len(join.ends) == 2]
    assert len(joins) == len(clean_report.joins) == 4  # three joins of the spline's pieces, the corner
    assert all(join.c0_gap == 0.0 for join in joins)
    angles = sorted(join.g1_angle for join in joins)
    assert angles[0] < 1e-14 and math.isclose(angles[-1], math.pi / 2, rel_tol=1e-12)


def test_the_report_is_json(clean_report) -> None:
    data = json.loads(json.dumps(clean_report.to_dict(), allow_nan=False))
    assert data["verdict"] == "clean" and data["exit_code"] == 0 and len(data["edges"]) == len(clean_report.edges)
    assert "verdict: clean" in clean_report.to_text()


def test_a_file_from_occt_default_writer_is_flagged_lossy(tmp_path: Path) -> None:
    path = support.default_writer(
        support.compound([polarcad.to_topods_edge(c) for c in support.wiggly_curves()]), tmp_path / "d.step"
    )
    report = validate_step(path)
    assert checks(report) == ["lossy-reals"]
    assert report.exit_code == 1 and report.reals.longest <= 14 and report.reals.rounded > 100
    assert "the exporter rounded them" in report.findings[0].message


def test_a_nan_pole_that_brepcheck_passes_is_flagged(tmp_path: Path) -> None:
    edge = support.nan_pole_file(tmp_path / "nan.step")
    assert BRepCheck_Analyzer(edge).IsValid()  # OCCT's checker calls it valid
    report = validate_step(tmp_path / "nan.step")
    assert "non-finite" in checks(report)
    (edge_finding,) = [f for f in report.findings if f.check == "non-finite" and f.edge == 0]
    assert "index 1" in edge_finding.message and "nan" in edge_finding.message
    assert any(f.check == "non-finite" and f.entity for f in report.findings)  # the parsed entity too
    assert report.exit_code == 1


def test_a_negative_weight_that_occt_drops_silently_is_flagged(tmp_path: Path) -> None:
    path = support.negative_weight_file(tmp_path / "negative.step")
    assert polarcad.import_step(path) == []  # OCCT's reader drops the curve without a word
    report = validate_step(path)
    (weight,) = [f for f in report.findings if f.check == "weights"]
    assert (
        weight.value == -0.5 and weight.entity.startswith("#") and "expected positive finite weights" in weight.message
    )


def test_a_vertex_gap_that_brepcheck_passes_is_flagged(tmp_path: Path) -> None:
    face = support.vertex_gap_face()
    assert BRepCheck_Analyzer(face).IsValid()  # the vertex tolerance covers the gap
    default = validate_step(support.default_writer(face, tmp_path / "gap-default.step"))
    for report in (validate_shape(face), default):
        gaps = [f for f in report.findings if f.check == "vertex-gap"]
        assert len(gaps) == 2 and all(math.isclose(f.value, 1e-4, rel_tol=1e-6) for f in gaps)
        assert "c0-gap" in checks(report)
    assert validate_step(tmp_path / "gap-default.step", tolerance=1e-3).findings == ()  # within a looser tolerance


def test_a_degree_above_25_is_flagged(tmp_path: Path) -> None:
    report = validate_step(support.degree_26_file(tmp_path / "degree.step"))
    assert any(f.check == "degree" and f.value == 26 for f in report.findings)


@pytest.mark.parametrize(("angle", "flagged"), [(1e-6, True), (0.005, True), (1e-15, False), (0.5, False)])
def test_a_near_tangent_kink_is_a_g1_gap(tmp_path: Path, angle: float, flagged: bool) -> None:
    path = polarcad.export_step(
        edges.to_topods_edges(support.kinked_curves(angle)), tmp_path / "kink.step"
    )
    report = validate_step(path)
    (join,) = report.joins
    assert math.isclose(join.g1_angle, angle, rel_tol=1e-6) or (angle < 1e-12 and join.g1_angle < 1e-12)
    assert ("g1-gap" in checks(report)) is flagged


def test_an_unreadable_file_raises_step_error(tmp_path: Path) -> None:
    (tmp_path / "junk.step").write_bytes(b"solid cube\nendsolid\n")
    with pytest.raises(polarcad.StepError, match=r"junk\.step is not a STEP file"):
        validate_step(tmp_path / "junk.step")
    with pytest.raises(polarcad.InvalidParameterError, match="tolerance must be a finite number"):
        validate_step(tmp_path / "junk.step", tolerance=-1.0)
