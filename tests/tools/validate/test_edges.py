"""polarcad.tools.validate.edges and .gaps on hand-made records: data findings, deviation, vertex gaps."""

from __future__ import annotations

import math

import pytest

pytest.importorskip("OCP")

import polarcad.tools.validate as validate
from polarcad.occt import helpers
from polarcad.tools.validate.edges import EPS, check_edge, data_findings, deviation
from polarcad.tools.validate.gaps import vertex_gaps
from tests.tools.validate.records import edge, raw

LINE = [[0.0, 0.0, 0.0], [2.0, 0.0, 0.0]]


def sampled(points, kind="Geom_BezierCurve", error=0.0):
    """A straight edge with OCCT's values at five samples, the middle one moved by ``error``."""
    samples = []
    for k in range(5):
        s = k / 4
        value = [2.0 * s + (error if k == 2 else 0.0), 0.0, 0.0]
        samples.append((s, s, value, [2.0, 0.0, 0.0]))
    return edge(points, kind=kind, samples=samples)


def test_occt_limits_are_asked_of_occt_not_defined_again() -> None:
    assert validate.MAX_DEGREE is helpers.MAX_DEGREE and validate.CONFUSION is helpers.CONFUSION
    assert (validate.MAX_DEGREE, validate.CONFUSION) == (25, 1e-7)
    with pytest.raises(AttributeError, match="has no attribute 'NO_SUCH_LIMIT'"):
        _ = validate.NO_SUCH_LIMIT


def test_non_finite_data_is_found_pole_weight_and_knot() -> None:
    record = edge(LINE)
    record["raw"] = raw(1, [[0.0, 0.0, 0.0], [math.inf, 0.0, math.nan], [1.0, math.nan, 0.0]], [1.0, math.nan, 2.0], [0.0, math.inf])
    poles, weights, knots = data_findings(4, record)
    assert poles.check == weights.check == knots.check == "non-finite" and poles.edge == weights.edge == knots.edge == 4
    assert poles.message == (
        "expected finite control points, got 2 with NaN or infinite coordinates, the first at index 1: (inf, 0.0, nan) "
        "(OCCT's BRepCheck calls this edge valid)"
    )
    assert weights.message == "expected finite weights, got nan at index 1"
    assert knots.message == "expected finite knots, got inf at index 1"


def test_weights_must_be_positive_and_the_degree_at_most_occt_limit() -> None:
    record = edge(LINE)
    record["raw"] = raw(helpers.MAX_DEGREE + 1, [[0.0, 0.0, 0.0]] * 27, [1.0] * 25 + [0.0, -1.0])
    weight, degree = data_findings(0, record)
    assert (weight.check, weight.value, weight.limit) == ("weights", 0.0, 0.0)
    assert weight.message == "expected positive weights, got 0.0 at index 25"
    assert (degree.check, degree.value, degree.limit) == ("degree", 26.0, 25.0)
    assert degree.message == "expected degree at most 25 (OCCT's limit), got 26"
    record["raw"] = raw(helpers.MAX_DEGREE, [[0.0, 0.0, 0.0]] * 26, [1.0] * 26)
    assert data_findings(0, record) == []


def test_other_curve_kinds_have_no_data_findings() -> None:
    record = edge(LINE, kind="Geom_Line")
    record["raw"] = raw()
    assert data_findings(0, record) == []


def test_the_deviation_is_in_units_of_eps_times_the_scale() -> None:
    assert deviation(sampled(LINE)) == (0.0, 5)
    # scale: largest coordinate 2 plus |C'| (|a| + |b|) = 2 * 1 for an affine map: 4 eps per unit of deviation
    value, count = deviation(sampled(LINE, error=8 * EPS))
    assert count == 5 and math.isclose(value, 8 / 4, rel_tol=1e-12)
    value, _ = deviation(sampled(LINE, kind="Geom_BSplineCurve", error=8 * EPS))  # native parameters: no parameter term
    assert math.isclose(value, 8 / 2, rel_tol=1e-12)
    value, _ = deviation(sampled(LINE, error=math.nan))
    assert math.isnan(value)
    assert deviation(edge(LINE)) == (None, 0)  # no samples
    assert deviation(edge(LINE, with_curve=False, samples=sampled(LINE)["samples"])) == (None, 0)  # no polarcad curve


def test_check_edge_reports_deviation_and_unreadable_curves() -> None:
    report, findings = check_edge(3, sampled(LINE, error=1e-9), 1e-7, 64.0)
    assert (report.index, report.kind, report.degree, report.rational, report.range, report.samples) == (
        3,
        "Bezier",
        1,
        False,
        (0.0, 1.0),
        5,
    )
    (finding,) = findings
    assert finding.check == "deviation" and finding.edge == 3 and finding.limit == 64.0 and finding.value == report.deviation
    assert finding.message == f"expected polarcad's curve within 64 eps*scale of OCCT's Geom value, got {report.deviation:.4g} eps*scale"

    refused = sampled(LINE)
    refused["curve"], refused["error"] = None, ("InvalidCurveError", "an offset curve")
    report, findings = check_edge(1, refused, 1e-7, 64.0)
    assert [f.message for f in findings] == ["polarcad cannot make this Geom_BezierCurve: an offset curve"]
    assert report.deviation is None and report.samples == 0

    broken = sampled([[0.0, 0.0, 0.0], [math.nan, 0.0, 0.0]])
    broken["raw"] = raw()
    report, findings = check_edge(2, broken, 1e-7, 64.0)
    (finding,) = findings
    assert finding.check == "unreadable" and finding.message.startswith("polarcad cannot evaluate this Geom_BezierCurve: ")
    assert math.isnan(report.deviation) and report.samples == 0


def test_kind_degree_and_rational_of_curves_without_occt_data() -> None:
    record = edge([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]], kind="Geom_Hyperbola")
    record["raw"] = raw()
    record["curve"]["weights"] = [1.0, 2.0, 1.0]
    report, _ = check_edge(0, record, 1e-7, 64.0)
    assert (report.kind, report.degree, report.rational) == ("hyperbola", 2, True)
    record["curve"] = {"kind": "bspline", "points": [[0.0] * 3] * 4, "weights": None, "knots": [0.0] * 3 + [0.5] + [1.0] * 3}
    record["type"] = "Geom_OffsetCurve"
    report, _ = check_edge(0, record, 1e-7, 64.0)
    assert (report.kind, report.degree, report.rational) == ("Geom_OffsetCurve", 2, False)
    record["curve"] = None
    report, _ = check_edge(0, record, 1e-7, 64.0)
    assert (report.degree, report.rational) == (None, None)


def test_vertex_gaps_against_the_tolerance() -> None:
    record = edge(LINE, (1, 2), at=([0.0, 3e-7, 0.0], [2.0, 0.0, 4e-8]))
    gaps, tolerances, findings = vertex_gaps(6, record, 1e-7)
    assert gaps == pytest.approx([3e-7, 4e-8], rel=1e-12) and tolerances == [1e-7, 1e-7]
    (finding,) = findings
    assert (finding.check, finding.edge, finding.limit) == ("vertex-gap", 6, 1e-7) and finding.value == gaps[0]
    assert finding.message == (
        "expected the start vertex within the tolerance 1e-07 of the curve's start (parameter 0.0), got a gap of 3e-07 "
        "(OCCT's reader set the vertex tolerance to 1e-07)"
    )
    assert vertex_gaps(6, record, 3e-7)[2] == []


def test_no_vertex_no_gap_and_a_non_finite_curve_end_is_not_a_gap_finding() -> None:
    record = edge(LINE, (None, 2), values=(None, [math.nan, 0.0, 0.0]))
    gaps, tolerances, findings = vertex_gaps(0, record, 1e-7)
    assert gaps[0] is None and math.isnan(gaps[1]) and tolerances == [None, 1e-7] and findings == []
