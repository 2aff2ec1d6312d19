"""polarcad.tools.validate.report: the verdict, exit code, JSON (NaN as null) and text of a report; no OCP needed."""

from __future__ import annotations

import json
import math

import pytest

from polarcad.tools.validate import CHECKS, SEVERITIES, EdgeReport, Finding, JoinReport, RealsReport, Report


def report(*findings: Finding, skipped: int = 0, strict: bool = False) -> Report:
    edges = (
        EdgeReport(0, "Geom_BSplineCurve", "B-spline", 3, False, (0.0, 1.0), 2.5, 9, (0.0, None), (1e-7, None)),
        EdgeReport(1, "Geom_Circle", "circle", None, None, (0.0, math.pi), math.nan, 0, (None, None), (None, None)),
        EdgeReport(2, "Geom_BSplineCurve", "B-spline", 2, True, (0.0, 2.0), None, 0, (0.0, 0.0), (1e-7, 1e-7)),
    )
    joins = (JoinReport(((0, "end"), (2, "start")), 1e-9, 0.5, 2e-14), JoinReport(((1, "end"), (2, "end")), math.nan, None))
    reals = RealsReport(12, 0, 17, 0, written=17, magnitude=2.0, needed=9)
    return Report("a.step", "OCP 7.9", 1e-7, "given", edges, joins, reals, findings, skipped_edges=skipped, entities=2, strict=strict)


def test_a_clean_report() -> None:
    clean = report()
    assert (clean.verdict, clean.exit_code) == ("clean", 0)
    assert clean.to_text() == (
        "a.step\n"
        "  read by OCCT (OCP 7.9): 3 curve edges (2 B-spline, 1 circle)\n"
        "  tolerance 1e-07 (given)\n"
        "  REALs: 12, longest 17 significant digits; coordinates up to 17 digits (9 needed), 0 rounded\n"
        "  largest deviation from OCCT: 2.5 eps*scale\n"
        "  joins: 2, largest C0 gap 1e-09\n"
        "verdict: clean\n"
    )


def test_findings_are_listed_with_their_place() -> None:
    found = report(
        Finding("deviation", "too far", edge=1), Finding("weights", "negative", entity="#7"), Finding("lossy-reals", "rounded"), skipped=2
    )
    assert (found.verdict, found.exit_code, found.counts()) == ("error", 1, {"error": 2, "warning": 1, "info": 0})
    lines = found.to_text().splitlines()
    assert lines[1].endswith("(2 B-spline, 1 circle), 2 degenerated edges skipped")
    assert lines[-4:] == [
        "  error [deviation] edge 1: too far",
        "  error [weights] entity #7: negative",
        "  warning [lossy-reals] rounded",
        "verdict: error (2 errors, 1 warning, 0 info; exit 1)",
    ]
    assert report(Finding("c0-gap", "apart")).to_text().endswith("verdict: error (1 error, 0 warnings, 0 info; exit 1)\n")


@pytest.mark.parametrize(
    ("findings", "verdict", "exit_code", "strict_exit_code"),
    [
        ((Finding("g1-gap", "kink", edge=0), Finding("occt-reader", "font", entity="#3", severity="info")), "warning", 0, 1),
        ((Finding("occt-reader", "font", entity="#3", severity="info"),), "info", 0, 0),
        ((Finding("lossy-reals", "rounded"), Finding("c0-gap", "apart")), "error", 1, 1),
        ((), "clean", 0, 0),
    ],
)
def test_only_errors_fail_unless_strict(findings: tuple[Finding, ...], verdict: str, exit_code: int, strict_exit_code: int) -> None:
    assert (report(*findings).verdict, report(*findings).exit_code) == (verdict, exit_code)
    assert report(*findings, strict=True).exit_code == strict_exit_code


def test_every_check_has_a_severity() -> None:
    assert set(CHECKS.values()) <= set(SEVERITIES) and SEVERITIES == ("error", "warning", "info")
    assert [check for check, severity in CHECKS.items() if severity == "warning"] == ["g1-gap", "lossy-reals", "occt-reader"]
    assert Finding("vertex-gap", "x").severity == "error" and Finding("occt-reader", "x", severity="info").severity == "info"


def test_without_measurements_the_text_says_so() -> None:
    empty = Report("b.step", "OCP 8.0", 1e-7, "given", (), (), RealsReport(0, 0, 0, 0), ())
    lines = empty.to_text().splitlines()
    assert lines[1] == "  read by OCCT (OCP 8.0): 0 curve edges (none)"
    assert lines[4:] == ["  no deviation measured", "  joins: 0", "verdict: clean"]


def test_the_json_has_every_key_and_null_for_nan() -> None:
    data = json.loads(json.dumps(report(Finding("g1-gap", "kink", edge=0, value=math.nan, limit=1e-12)).to_dict(), allow_nan=False))
    assert list(data) == [
        "path",
        "verdict",
        "exit_code",
        "strict",
        "counts",
        "occt",
        "tolerance",
        "tolerance_source",
        "skipped_edges",
        "bspline_entities",
        "reals",
        "findings",
        "edges",
        "joins",
    ]
    reals = {"count": 12, "rounded": 0, "longest": 17, "non_finite": 0, "examples": []}
    assert data["reals"] == {**reals, "written": 17, "magnitude": 2.0, "needed": 9, "lossy": False}
    assert data["findings"] == [
        {"check": "g1-gap", "message": "kink", "edge": 0, "entity": None, "value": None, "limit": 1e-12, "severity": "warning"}
    ]
    assert data["edges"][1]["deviation"] is None and data["edges"][0]["vertex_gaps"] == [0.0, None]
    assert list(data["edges"][0]) == [
        "index",
        "occt_type",
        "kind",
        "degree",
        "rational",
        "range",
        "deviation",
        "samples",
        "vertex_gaps",
        "vertex_tolerances",
    ]
    assert data["joins"] == [
        {"ends": [[0, "end"], [2, "start"]], "c0_gap": 1e-9, "g1_angle": 0.5, "g1_limit": 2e-14},
        {"ends": [[1, "end"], [2, "end"]], "c0_gap": None, "g1_angle": None, "g1_limit": None},
    ]
    assert (data["verdict"], data["exit_code"], data["bspline_entities"]) == ("warning", 0, 2)
    assert (data["strict"], data["counts"]) == (False, {"error": 0, "warning": 1, "info": 0})


def test_lossy_means_rounded_coordinates_with_fewer_digits_than_needed() -> None:
    assert RealsReport(5, 1, 15, 0, written=8, needed=9).lossy
    assert not RealsReport(5, 1, 15, 0, written=9, needed=9).lossy and not RealsReport(5, 0, 12, 0, written=8, needed=9).lossy
    assert not RealsReport(5, 1, 15, 0, written=8).lossy  # needed 0: not judged


def test_one_skipped_edge_is_singular() -> None:
    line = report(Finding("deviation", "too far", edge=1), skipped=1).to_text().splitlines()[1]
    assert line.endswith("3 curve edges (2 B-spline, 1 circle), 1 degenerated edge skipped")
