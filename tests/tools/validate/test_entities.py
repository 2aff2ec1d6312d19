"""polarcad.tools.validate.entities: findings of the parsed B-spline entities and of OCCT's reader messages."""

from __future__ import annotations

import math

import pytest

pytest.importorskip("OCP")

from polarcad.tools.validate.entities import entity_findings, entity_name, message_findings


def entity(number=1, degree=2, points=None, weights=None, kind="StepGeom_BSplineCurveWithKnots"):
    return {"number": number, "type": kind, "degree": degree, "points": points or [[0.0, 0.0, 0.0]] * 3, "weights": weights}


def test_a_sound_entity_has_no_finding() -> None:
    assert entity_findings([entity(), entity(2, weights=[1.0, 0.5, 1.0])], None) == []


def test_non_finite_coordinates_weights_and_a_large_degree() -> None:
    bad = entity(
        2, 26, [[0.0, 0.0], [0.0, 1.0], [math.inf, 0.0]], [1.0, math.nan, 1.0], "StepGeom_BSplineCurveWithKnotsAndRationalBSplineCurve"
    )
    points, weights, degree = entity_findings([entity(), bad], ["5", "9"])
    assert points.check == "non-finite" and points.entity == "#9"
    assert points.message == (
        "expected finite control points in the BSplineCurveWithKnotsAndRationalBSplineCurve, "
        "got NaN or infinite coordinates at index 2: [inf, 0.0]"
    )
    assert (weights.check, weights.entity, weights.limit) == ("weights", "#9", 0.0) and math.isnan(weights.value)  # NaN is not positive
    assert "got nan at index 1 (OCCT's reader drops such a curve)" in weights.message
    assert (degree.check, degree.value, degree.limit) == ("degree", 26.0, 25.0)
    assert degree.message == (
        "expected degree at most 25 in the BSplineCurveWithKnotsAndRationalBSplineCurve, got 26 (OCCT's reader drops such a curve)"
    )


def test_a_zero_weight_is_found_and_entities_are_numbered_without_labels() -> None:
    (finding,) = entity_findings([entity(7, weights=[1.0, 0.0, 1.0])], None)
    assert (finding.check, finding.entity, finding.value) == ("weights", "number 7", 0.0)


def test_entity_names() -> None:
    assert entity_name(1, ["3", "4"]) == "#3" and entity_name(0, ["3"]) == "number 0" and entity_name(2, []) == "number 2"


def test_reader_failures_and_dropped_curves_are_findings_healing_notes_are_not() -> None:
    messages = [
        {"number": 1, "stage": "load", "fails": ["  Count of Parameters is not 2 "], "warnings": ["ignored"]},
        {"number": 2, "stage": "transfer", "fails": [], "warnings": ["Missing seam-edge added", "Wire not closed: fixed"]},
        {"number": 3, "stage": "transfer", "fails": ["Failed"], "warnings": ["Entity not mapped to TopoDS"]},
        {"number": 4, "stage": "load", "fails": [], "warnings": ["Entity not mapped to TopoDS"]},  # only a transfer drops
    ]
    load, transfer = message_findings(messages, ["10", "20", "30", "40"])
    assert (load.check, load.entity) == ("occt-reader", "#10")
    assert load.message == "expected OCCT's reader to parse the entity, it says: Count of Parameters is not 2"
    assert transfer.entity == "#30"
    assert transfer.message == "expected OCCT's reader to transfer the entity, it says: Failed; Entity not mapped to TopoDS"
    assert [f.entity for f in message_findings(messages, ["10"])] == ["#10", "number 3"]


@pytest.mark.parametrize(
    ("kind", "said", "severity"),
    [
        ("B_SPLINE_CURVE_WITH_KNOTS", "Count of Parameters is not 8", "warning"),  # geometry: look at it
        ("ADVANCED_FACE", "Entity has illegal type", "warning"),
        ("SURFACE_STYLE_USAGE", "Entity has illegal type", "info"),  # presentation
        ("DRAUGHTING_PRE_DEFINED_CURVE_FONT", "Entity has illegal type", "info"),
        ("DATUM_FEATURE", "Entity has illegal type", "info"),  # PMI
        ("", "Parameter n0.6 (font) : Entity has illegal type", "info"),  # the type unknown, the message names a font
        ("", "Parameter n0.1 (styles) : Entity has illegal type", "info"),
    ],
)
def test_reader_messages_about_non_geometric_entities_are_info(kind: str, said: str, severity: str) -> None:
    messages = [{"number": 1, "stage": "load", "fails": [said], "warnings": []}]
    (finding,) = message_findings(messages, ["5"], {"#5": kind} if kind else {})
    assert (finding.check, finding.entity, finding.severity) == ("occt-reader", "#5", severity)
