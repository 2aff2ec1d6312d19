"""polarcad.tools.validate's surface checks: seeded bad surface files are flagged (face / entity and index named), clean ones are clean."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.core.surface import BezierSurface
from polarcad.tools.validate import validate_step
from polarcad.tools.validate.surfaces import boundary_findings, face_findings, raw_findings, surface_entity_findings

ALL = "non-finite,weights,degree,unreadable,face-boundary,occt-reader,syntax"
"""The checks these tests select."""


def _grid() -> np.ndarray:
    """A 4 x 4 Bezier grid with unique marker values: 0.3125 on a boundary row's inner pole, 0.4375 inside."""
    points = np.array([[[float(i), float(j), 0.0] for j in range(4)] for i in range(4)])
    points[0, 1, 2] = 0.3125
    points[1, 2, 2] = 0.4375
    points[2, 2, 2] = 0.5
    return points


def _points(text: str) -> dict[str, str]:
    return {match.group(1): match.group(2) for match in re.finditer(r"#(\d+) = CARTESIAN_POINT\('',\(([^)]*)\)\);", text)}


def _replace_point(text: str, label: str, old: str, new: str) -> str:
    body = _points(text)[label]
    return text.replace(f"#{label} = CARTESIAN_POINT('',({body}));", f"#{label} = CARTESIAN_POINT('',({body.replace(old, new)}));")


def clean_surface_file(path: Path, weights: np.ndarray | None = None) -> Path:
    return polarcad.export_step(BezierSurface(_grid(), weights), path)


def moved_edge_file(path: Path, by: float = 10.0) -> Path:
    """The surface's face with its first boundary edge's 3-d curve pulled ``by`` off the face (an inner pole moved)."""
    text = clean_surface_file(path).read_text()
    points = _points(text)
    curves = re.findall(r"B_SPLINE_CURVE_WITH_KNOTS\('',3,\(([^)]*)\)", text)
    (label,) = [ref for refs in curves for ref in re.findall(r"#(\d+)", refs) if "0.3125" in points[ref]]
    path.write_text(_replace_point(text, label, "0.3125", repr(0.3125 + by)))
    return path


def nan_pole_file(path: Path) -> Path:
    """The surface's inner pole (1, 2) written as NAN (the token OCCT's writer prints for a NaN)."""
    text = clean_surface_file(path).read_text()
    (label,) = [label for label, body in _points(text).items() if "0.4375" in body]
    path.write_text(_replace_point(text, label, "0.4375", "NAN"))
    return path


def bad_weight_file(path: Path, weight: str) -> Path:
    """A rational surface whose weight (2, 1) is then written as ``weight`` (0. or a negative number)."""
    weights = np.ones((4, 4))
    weights[2, 1] = 0.625
    text = clean_surface_file(path, weights).read_text()
    pattern = re.compile(r"(?<![\d.E+-])0\.625(?![\dE])")
    assert len(pattern.findall(text)) == 1
    path.write_text(pattern.sub(weight, text))
    return path


def test_a_clean_surface_file_is_clean(tmp_path: Path) -> None:
    report = validate_step(clean_surface_file(tmp_path / "clean.step"), select=ALL)
    assert report.verdict == "clean", report.to_text()
    assert report.extra["faces"] == 1 and report.extra["largest_boundary_gap"] < 1e-15
    assert "faces: 1, largest boundary gap" in report.to_text()


def test_a_boundary_edge_moved_off_its_face_is_found(tmp_path: Path) -> None:
    report = validate_step(moved_edge_file(tmp_path / "moved.step"), select=ALL)
    (finding,) = [finding for finding in report.findings if finding.check == "face-boundary"]
    # OCCT's reader enlarged the edge's tolerance to cover the gap (STEP holds none): a note, with the gap measured
    assert finding.severity == "info" and "face 0" in finding.message and "enlarged" in finding.message
    assert finding.edge is not None and 4.0 < finding.value < 5.0
    assert report.extra["largest_boundary_gap"] == finding.value
    default = validate_step(moved_edge_file(tmp_path / "moved.step"))  # a default check: reported unselected too
    assert [f.value for f in default.findings if f.check == "face-boundary"] == [finding.value]


def test_a_gap_the_reader_did_not_cover_is_an_error() -> None:
    record = {"edge": 5, "gap": 2e-5, "at": 0.5, "samples": 11, "tolerance": 1e-7, "geometric": 1.2e-5}
    largest, (finding,) = boundary_findings([{"boundary": []}, {"boundary": [record]}], 1e-6)
    assert largest == 1.2e-5 and finding.severity == "error" and finding.edge == 5
    assert finding.message.startswith("face 1:") and finding.limit == 1e-7 + 1e-6
    nan = {**record, "geometric": float("nan")}
    assert "could not evaluate" in boundary_findings([{"boundary": [nan]}], 1e-6)[1][0].message


def test_a_nan_pole_is_named_by_entity_and_index(tmp_path: Path) -> None:
    report = validate_step(nan_pole_file(tmp_path / "nan.step"), select=ALL)
    named = [finding for finding in report.findings if finding.check == "non-finite" and "index (1, 2)" in finding.message]
    assert len(named) == 1 and named[0].entity is not None and named[0].entity.startswith("#"), report.to_text()
    assert report.exit_code == 1


@pytest.mark.parametrize("weight", ["0.", "-0.625"])
def test_a_weight_that_is_not_positive_is_named_by_entity_and_index(weight: str, tmp_path: Path) -> None:
    report = validate_step(bad_weight_file(tmp_path / "weight.step", weight), select=ALL)
    (finding,) = [finding for finding in report.findings if finding.check == "weights"]
    assert "index (2, 1)" in finding.message and finding.value == float(weight) and finding.entity.startswith("#")
    assert report.exit_code == 1


def test_face_data_findings_name_the_face_and_index() -> None:
    poles = np.zeros((3, 3, 3))
    poles[2, 1, 0] = np.inf
    raw = {"u_degree": 2, "v_degree": 26, "poles": poles.tolist(), "weights": None, "u_knots": [0.0, 1.0], "v_knots": [0.0, float("nan")]}
    findings = face_findings([{"raw": None}, {"raw": raw}])
    assert [finding.check for finding in findings] == ["non-finite", "non-finite", "degree"]
    assert findings[0].message.startswith("face 1:") and "index (2, 1)" in findings[0].message
    assert "v knots" in findings[1].message and "in v" in findings[2].message
    assert raw_findings("face 1", {**raw, "poles": np.zeros((3, 3, 3)).tolist(), "v_degree": 2, "v_knots": None}) == []


def test_entity_findings_of_points_the_file_does_not_name() -> None:
    entity = {"number": 2, "type": "StepGeom_BSplineSurfaceWithKnots", "degrees": [1, 1], "points": [[[0.0] * 3, None]], "weights": None}
    (finding,) = surface_entity_findings([entity], None)
    assert finding.check == "unreadable" and "(0, 1)" in finding.message and finding.entity == "number 2"
