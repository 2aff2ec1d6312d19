"""polarcad.tools.validate end to end: lossy files and seeded defects that OCCT's BRepCheck passes are flagged; clean files are clean.

The rule for rounded REALs is tested in test_reals.py, each check on hand-made records in the other files here.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt import edges
from polarcad.tools.validate import validate_shape, validate_step
from polarcad.tools.validate.reals import needed_digits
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
    # STEP stores a Bezier curve as a one-span B-spline: every edge here is one (the B-spline went as its pieces)
    assert [(edge.occt_type, edge.kind) for edge in report.edges] == [("Geom_BSplineCurve", "Bezier")] * len(report.edges)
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


def rounded_copy(source: Path, target: Path, digits: int) -> Path:
    """``source`` with every REAL of its DATA section rounded to ``digits`` significant digits (a lossy writer)."""
    text = source.read_text()
    start = text.index("DATA;")

    def rounded(match: re.Match[str]) -> str:
        return f"{float(match.group(0)):.{digits - 1}E}"

    data = re.sub(r"(?<![\w.#$'])[+-]?\d+\.\d*(?:E[+-]?\d+)?", rounded, text[start:])
    target.write_text(text[:start] + data)
    return target


def test_occt_default_writer_is_not_lossy_for_its_tolerance_but_is_for_a_tighter_one(tmp_path: Path) -> None:
    path = support.default_writer(
        support.compound([polarcad.to_topods_edge(c) for c in support.wiggly_curves()]), tmp_path / "d.step"
    )
    report = validate_step(path)  # 12 decimals: 13 digits where about 8 are needed for 1e-7 at these magnitudes
    assert report.findings == () and report.reals.written <= 14 and report.reals.needed < report.reals.written
    tight = validate_step(path, tolerance=1e-14)  # 16 digits needed: rounding shows
    assert [(f.check, f.severity) for f in tight.findings if f.check == "lossy-reals"] == [("lossy-reals", "warning")]
    assert (tight.reals.needed, tight.exit_code, validate_step(path, tolerance=1e-14, strict=True).exit_code) == (16, 0, 1)


def test_a_file_rounded_to_six_digits_is_lossy_a_warning(tmp_path: Path) -> None:
    lossless = polarcad.export_step(support.wiggly_curves(), tmp_path / "lossless.step")
    path = rounded_copy(lossless, tmp_path / "six.step", 6)
    report = validate_step(path, ignore="deviation,c0-gap,vertex-gap")  # the rounding moves the curves: not this test
    (lossy,) = [f for f in report.findings if f.check == "lossy-reals"]
    assert lossy.severity == "warning" and (lossy.value, lossy.limit) == (6.0, float(report.reals.needed))
    assert report.reals.needed == needed_digits(report.reals.magnitude, report.tolerance) > 6 and "rounded to 6 digits" in lossy.message
    assert validate_step(lossless).reals.lossy is False  # polarcad's own output: shortest round trip, exact


def test_select_and_ignore_keep_or_drop_checks_by_name(tmp_path: Path) -> None:
    path = support.default_writer(
        support.compound([polarcad.to_topods_edge(c) for c in support.wiggly_curves()]), tmp_path / "d.step"
    )
    assert [f.check for f in validate_step(path, tolerance=1e-14, select=["lossy-reals"]).findings] == ["lossy-reals"]
    assert validate_step(path, tolerance=1e-14, ignore="lossy-reals").findings == ()
    with pytest.raises(polarcad.InvalidParameterError, match=r"expected check names among non-finite, .*g1-gap.*, got kinks"):
        validate_step(path, select="c0-gap,kinks")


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
    with pytest.raises(polarcad.StepError, match=r"damaged: .*it skipped 1: #\d+"):
        polarcad.import_step(path)  # OCCT's reader drops the curve without a word; import_step says so (issue 14, R21)
    report = validate_step(path)
    (weight,) = [f for f in report.findings if f.check == "weights"]
    assert (
        weight.value == -0.5 and weight.entity.startswith("#") and "expected positive finite weights" in weight.message
    )


def test_a_vertex_gap_that_brepcheck_passes_is_flagged(tmp_path: Path) -> None:
    face = support.vertex_gap_face()  # a gap of 1e-4 per side, the vertex tolerance raised to 1e-3
    assert BRepCheck_Analyzer(face).IsValid()  # the vertex tolerance covers the gap
    default = validate_step(support.default_writer(face, tmp_path / "gap-default.step"))
    for report in (validate_shape(face), default):
        # OCCT's writer declares the average of the shape's tolerances, 2e-4: the 1e-4 gaps lie within what
        # the file declares, so they are found against OCCT's own Confusion (1e-7) given as the tolerance
        assert report.tolerance == 2e-4 and report.findings == ()
    for report in (validate_shape(face, tolerance=1e-7), validate_step(tmp_path / "gap-default.step", tolerance=1e-7)):
        gaps = [f for f in report.findings if f.check == "vertex-gap"]
        assert len(gaps) == 2 and all(math.isclose(f.value, 1e-4, rel_tol=1e-6) and f.severity == "error" for f in gaps)
        assert "c0-gap" in checks(report) and report.exit_code == 1
    assert validate_step(tmp_path / "gap-default.step", tolerance=1e-3).findings == ()  # within a looser tolerance


def gap_face(gap: float, tolerance: float):
    """A unit square face whose corner vertex is moved ``gap`` off both its edges, its tolerance set to ``tolerance``."""
    return support.vertex_gap_face(gap, tolerance)


def test_a_gap_beyond_the_declared_uncertainty_is_an_error() -> None:
    face = gap_face(1e-4, 1.5e-4)  # the vertex tolerance just covers the gap, as OCCT's healing sets it
    report = validate_shape(face)
    assert report.tolerance < 1e-4  # the average of the tolerances that OCCT's writer declares
    gaps = [f for f in report.findings if f.check == "vertex-gap"]
    assert len(gaps) == 2 and report.exit_code == 1 and all(f.limit == report.tolerance and f.severity == "error" for f in gaps)
    assert validate_shape(gap_face(1e-4, 1e-2)).findings == ()  # declared 2e-3: within what the file asserts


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
    assert ("g1-gap" in checks(report)) is flagged and report.exit_code == 0  # a kink is a warning


def test_round_off_of_pieces_far_from_the_origin_is_no_g1_gap_but_a_true_kink_is(tmp_path: Path) -> None:
    spline = support.wiggly_curves()[2]
    far = polarcad.BSplineCurve(spline.points + 1e4, spline.knots, spline.weights)
    pieces = edges.to_topods_edges(list(far.bezier_pieces()))
    report = validate_step(polarcad.export_step(pieces, tmp_path / "far.step"))
    assert report.findings == () and len(report.joins) == len(pieces) - 1
    assert all(join.g1_angle <= join.g1_limit < 1e-9 for join in report.joins)
    kinked = [polarcad.BezierCurve(curve.points + [1e4, 1e4, 0.0]) for curve in support.kinked_curves(1e-9)]
    kink = validate_step(polarcad.export_step(edges.to_topods_edges(kinked), tmp_path / "kink.step"))
    assert [(f.check, f.severity) for f in kink.findings] == [("g1-gap", "warning")] and kink.exit_code == 0
    assert validate_step(tmp_path / "kink.step", angle=2e-9).findings == ()  # --angle sets the limit
    assert validate_step(tmp_path / "kink.step", strict=True).exit_code == 1


def test_an_unreadable_file_raises_step_error(tmp_path: Path) -> None:
    (tmp_path / "junk.step").write_bytes(b"solid cube\nendsolid\n")
    with pytest.raises(polarcad.StepError, match=r"junk\.step is not a STEP file"):
        validate_step(tmp_path / "junk.step")
    with pytest.raises(polarcad.InvalidParameterError, match="tolerance must be a finite number"):
        validate_step(tmp_path / "junk.step", tolerance=-1.0)
