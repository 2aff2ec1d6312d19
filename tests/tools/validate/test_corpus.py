"""The validator on real files from other CAD systems (``../shared/corpus``; skipped cleanly without it).

Every file exits 0 except ``freecad_occt77_we_pd.step``, whose three gaps of 5.55e-4 lie beyond the 5e-4 it
declares (a true finding). polarcad's own ``bezierize`` output of a sample of the clean files has no G1 or lossy
finding (round-off of exact pieces stays within the derived limit), declares its source's uncertainty and has no
error against it.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

pytest.importorskip("OCP")

from polarcad.tools.validate import Report, validate_step
from polarcad.tools.workflows import bezierize_step

CORPUS = Path(__file__).resolve().parents[3] / ".." / "shared" / "corpus"
FILES = sorted(CORPUS.glob("*.st*p")) if CORPUS.is_dir() else []
TRUE_FINDING = "freecad_occt77_we_pd.step"
BOUNDARY_FINDING = "soliddesigner_k1.stp"
"""Four uses of two circle edges on spheres whose p-curves lie 1.15e-5 off the circle (the file declares 1e-6)."""
BEZIERIZED = ("occt75_ap203_0406.step", "ideas_dm1.stp", "catia5_sg1.stp")
"""A sample (time): an mm file with gaps near 1e-7, an inch file of circles, a CATIA file of B-splines."""

pytestmark = pytest.mark.skipif(not FILES, reason=f"no shared corpus at {CORPUS}")


@pytest.fixture(scope="module")
def reports() -> dict[str, Report]:
    return {path.name: validate_step(path) for path in FILES}


def test_every_file_but_the_one_with_true_gaps_exits_0(reports: dict[str, Report]) -> None:
    assert len(reports) == 19
    failing = {name: [f.message for f in report.findings if f.severity == "error"] for name, report in reports.items() if report.exit_code}
    assert sorted(failing) == sorted([TRUE_FINDING, BOUNDARY_FINDING]), failing


def test_the_true_finding_is_three_gaps_beyond_the_declared_uncertainty(reports: dict[str, Report]) -> None:
    report = reports[TRUE_FINDING]
    assert report.tolerance == 5e-4 and "declared by the context" in report.tolerance_source
    errors = [f for f in report.findings if f.severity == "error" and f.check != "face-boundary"]
    assert {f.check for f in errors} <= {"vertex-gap", "c0-gap"} and len(errors) == 3
    assert all(5e-4 < f.value < 5.6e-4 for f in errors)


def test_no_file_has_lossy_reals_or_g1_warnings(reports: dict[str, Report]) -> None:
    warned = {name: [f.check for f in report.findings if f.severity == "warning"] for name, report in reports.items()}
    assert {name: checks for name, checks in warned.items() if checks} == {}
    assert all(report.reals.written >= report.reals.needed for report in reports.values())


def test_reader_messages_about_styles_and_fonts_are_info(reports: dict[str, Report]) -> None:
    infos = [f for report in reports.values() for f in report.findings if f.severity == "info"]
    assert infos and {f.check for f in infos} == {"occt-reader", "face-boundary"}


def test_the_boundary_finding_is_p_curves_off_their_circles(reports: dict[str, Report]) -> None:
    errors = [f for f in reports[BOUNDARY_FINDING].findings if f.severity == "error"]
    assert {f.check for f in errors} == {"face-boundary"} and len(errors) == 4
    assert all(1e-5 < f.value < 2e-5 for f in errors)


def test_the_tolerance_is_the_declared_one_in_the_file_unit(reports: dict[str, Report]) -> None:
    assert reports["onshape_glue_connector_top_A.step"].tolerance == 5e-6  # a metre file: 5e-6 m, as written
    assert reports["catia5_sg1.stp"].tolerance == 0.005 and reports["cadexchanger381_we_742792510.step"].tolerance == 1e-7


@pytest.mark.parametrize("name", BEZIERIZED)
def test_polarcad_bezierize_output_of_a_clean_file_has_no_finding(name: str, reports: dict[str, Report], tmp_path: Path) -> None:
    output = tmp_path / f"{Path(name).stem}.bezier.step"
    bezierize_step(CORPUS / name, output)
    source = reports[name]
    report = validate_step(output)
    assert [f.check for f in report.findings if f.check in ("g1-gap", "lossy-reals")] == []  # round-off of exact pieces
    joins = [join for join in report.joins if join.g1_angle is not None and join.g1_limit is not None and join.g1_angle < 1e-6]
    assert all(join.g1_angle <= join.g1_limit for join in joins)
    # the output declares its source's uncertainty (bezierize passes it on), so it is judged by the same tolerance
    assert abs(report.tolerance - source.tolerance) <= 4 * math.ulp(source.tolerance), (report.tolerance, source.tolerance)
    assert report.exit_code == 0, [f.message for f in report.findings]
    judged = validate_step(output, tolerance=source.tolerance)
    assert judged.exit_code == 0, [f.message for f in judged.findings]
