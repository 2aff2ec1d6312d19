"""Edge ranges a few ulps past a B-spline's domain (issue 10): clamped within 4 ulps and recorded, refused beyond.

The rule is :func:`polarcad.occt.convert.clamp_to_domain`'s: 4 ulp of max(|start|, |end|). The domain
[0.0343473898569683, 0.103968381835347] is the one OCCT's reader pushed 1 ulp past in a real file
(``fusion_atf_screw.stp`` of the shared corpus, edge 5: 0.10396838183534701).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.occt import compat, convert, edges
from polarcad.occt.step import child
from polarcad.tools import workflows
from polarcad.tools.cli import main

from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge

START, END = 0.0343473898569683, 0.103968381835347  # the corpus file's domain
ULP = math.ulp(END)  # ulp of the domain's magnitude max(|start|, |end|)
CORPUS = Path(__file__).resolve().parents[2] / ".." / "shared" / "corpus"
SCREW = CORPUS / "fusion_atf_screw.stp"
RNG = np.random.default_rng(10)


def spline(start: float = START, end: float = END, rational: bool = False) -> polarcad.BSplineCurve:
    """A cubic B-spline of three spans on [start, end] (interior knots inside, one double)."""
    inner = [start + (end - start) * 0.3, start + (end - start) * 0.6, start + (end - start) * 0.6]
    points = RNG.normal(size=(7, 3)) * 10
    return polarcad.BSplineCurve(points, [start] * 4 + inner + [end] * 4, RNG.uniform(0.5, 2, 7) if rational else None)


def edge_on(curve: polarcad.BSplineCurve, first: float, last: float):
    """An edge of the curve whose range is exactly [first, last], whatever the domain (set with BRep_Builder)."""
    edge = BRepBuilderAPI_MakeEdge(polarcad.to_occt(curve)).Edge()
    BRep_Builder().Range(edge, first, last)
    assert BRep_Tool.Range_s(edge) == (first, last)
    return edge


def past(curve: polarcad.BSplineCurve, end: str, ulps: int) -> tuple[float, float]:
    """The curve's domain with one end moved ``ulps`` ulps of the domain's magnitude outward."""
    start, stop = curve.domain
    step = ulps * math.ulp(max(abs(start), abs(stop)))
    return (start - step, stop) if end == "first" else (start, stop + step)


def same_bits(got: polarcad.BSplineCurve, expected: polarcad.BSplineCurve) -> None:
    assert isinstance(got, polarcad.BSplineCurve)
    assert np.asarray(got.points).tobytes() == np.asarray(expected.points).tobytes()
    assert np.asarray(got.knots).tobytes() == np.asarray(expected.knots).tobytes()
    assert (got.weights is None) == (expected.weights is None)
    if expected.weights is not None:
        assert np.asarray(got.weights).tobytes() == np.asarray(expected.weights).tobytes()


# ------------------------------------------------------------------------------------ the rule, on hand-made edges


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize("end", ["first", "last"])
@pytest.mark.parametrize("ulps", [1, 4])
def test_a_range_up_to_4_ulps_out_is_clamped_to_the_domain_bit_for_bit(ulps: int, end: str, rational: bool) -> None:
    curve = spline(rational=rational)
    first, last = past(curve, end, ulps)
    edge = edge_on(curve, first, last)
    same_bits(polarcad.from_occt(edge), curve.trim(*curve.domain))
    value = first if end == "first" else last
    assert convert.clamp_to_domain(polarcad.to_occt(curve), first, last) == (
        *curve.domain,
        [convert.Clamp(end, value, float(ulps))],
    )
    piece = edges.trim_edge(edge, first, last)  # the user's a, b: the same rule
    same_bits(polarcad.from_occt(piece), curve.trim(*curve.domain))


def test_a_reversed_piece_clamps_both_ends() -> None:
    curve = spline(rational=True)
    a, b = END + 3 * ULP, START - 2 * ULP
    assert convert.clamp_to_domain(polarcad.to_occt(curve), a, b) == (
        END,
        START,
        [convert.Clamp("first", a, 3.0), convert.Clamp("last", b, 2.0)],
    )
    piece = polarcad.from_occt(edges.trim_edge(polarcad.to_occt(curve), a, b))
    same_bits(piece, curve.trim(END, START))


def test_the_scale_is_the_domains_magnitude_not_the_knot_at_that_end() -> None:
    curve = spline(0.0, 1.0)
    first, last = -4 * math.ulp(1.0), 1.0  # 4 ulp of 1.0 below a first knot 0.0: round-off of a map onto [0, 1]
    _, _, clamps = convert.clamp_to_domain(polarcad.to_occt(curve), first, last)
    assert clamps == [convert.Clamp("first", first, 4.0)]
    same_bits(polarcad.from_occt(edge_on(curve, first, last)), curve.trim(0.0, 1.0))


@pytest.mark.parametrize("end", ["first", "last"])
@pytest.mark.parametrize("ulps", [5, 1000])
def test_a_range_farther_out_is_a_clear_error(ulps: int, end: str) -> None:
    curve = spline()
    first, last = past(curve, end, ulps)
    edge = edge_on(curve, first, last)
    value = first if end == "first" else last
    side = "below the domain's start" if end == "first" else "above the domain's end"
    with pytest.raises(polarcad.InvalidParameterError) as caught:
        polarcad.from_occt(edge)
    message = str(caught.value)
    assert message.startswith(f"the edge's range [{first!r}, {last!r}] reaches past its B-spline's domain [{START!r}, {END!r}]")
    assert f"its {end} parameter {value!r} lies {ulps} ulp {side} (ulps of the domain's magnitude {END!r})" in message
    assert "expected at most 4 ulp" in message
    assert "pass extrapolate=True" in message and "`polarcad trim --extrapolate`" in message
    extended = polarcad.from_occt(edge, extrapolate=True)  # the advice works
    same_bits(extended, curve.trim(first, last, extrapolate=True))
    with pytest.raises(polarcad.InvalidParameterError, match=r"^the piece \[.*lies .* ulp"):
        edges.trim_edge(edge, first, last)


def test_periodic_curves_wrap_and_other_kinds_are_not_affected() -> None:
    geom = polarcad.to_occt(spline())
    geom.SetPeriodic()
    start, end = geom.FirstParameter(), geom.LastParameter()
    assert convert.clamp_to_domain(geom, start - 1000 * ULP, end) == (start - 1000 * ULP, end, [])
    bezier = polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0]]))
    assert convert.clamp_to_domain(bezier, -1.0, 2.0) == (-1.0, 2.0, [])


# ------------------------------------------------------------------------------------ what the STEP child records


def test_the_child_clamps_and_records_the_end_the_value_and_the_distance() -> None:
    curve = spline(rational=True)
    last = END + ULP  # the corpus case
    record = child.edge_record(edge_on(curve, START, last), compat.shape_map(), True)
    assert record is not None and record["error"] is None
    assert record["range"] == [START, last]  # as OCCT gave it
    assert record["clamped"] == [{"end": "last", "value": last, "ulps": 1.0}]
    assert record["curve"] == child.curve_data(curve)  # the B-spline as is, over its whole domain
    assert record["samples"]
    clean = child.edge_record(edge_on(curve, START, END), compat.shape_map(), False)
    assert clean is not None and clean["clamped"] == []


def test_the_child_records_the_refusal_beyond_the_rule() -> None:
    record = child.edge_record(edge_on(spline(), START, END + 5 * ULP), compat.shape_map(), False)
    assert record is not None and record["curve"] is None and record["clamped"] == []
    assert record["error"] is not None and record["error"][0] == "InvalidParameterError"
    assert "lies 5 ulp above the domain's end" in record["error"][1]


# ------------------------------------------------------------------------------------ trim: API and command line


def test_trim_step_clamps_within_the_rule_and_extrapolates_on_request(tmp_path: Path) -> None:
    curve = spline()
    source = polarcad.export_step([curve], tmp_path / "in.step")
    (read,) = polarcad.import_step(source)
    piece = workflows.trim_step(source, tmp_path / "out.step", 0, START, END + 4 * ULP)
    same_bits(piece, read.trim(START, END))
    advice = r"in\.step: edge 0: end .* lies outside the edge's range .* 1000 ulp .*extrapolate=True \(`--extrapolate`"
    with pytest.raises(polarcad.InvalidParameterError, match=advice):
        workflows.trim_step(source, tmp_path / "out.step", 0, START, END + 1000 * ULP)
    piece = workflows.trim_step(source, tmp_path / "out.step", 0, START, END + 1000 * ULP, extrapolate=True)
    same_bits(piece, read.trim(START, END + 1000 * ULP, extrapolate=True))


def test_the_command_line_offers_what_its_error_advises(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    source = polarcad.export_step([spline()], tmp_path / "in.step")
    command = ["trim", str(source), "--edge", "0", "--from", repr(START), "--to", repr(END + 1000 * ULP), "-o", str(tmp_path / "o.step")]
    assert main(command) == 2  # a bad argument
    error = capsys.readouterr().err
    assert "edge 0: end" in error and "1000 ulp" in error and "--extrapolate" in error
    assert main([*command, "--extrapolate"]) == 0
    assert "wrote" in capsys.readouterr().out
    (back,) = polarcad.import_step(tmp_path / "o.step")
    assert back.domain == (START, END + 1000 * ULP)


# ------------------------------------------------------------------------------------ the real file (shared corpus)


@pytest.mark.skipif(not SCREW.is_file(), reason="the shared corpus (../shared/corpus next to the clone) is absent")
def test_the_corpus_file_imports_bezierizes_and_validates(tmp_path: Path) -> None:
    from polarcad.occt.step import read_step_records
    from polarcad.tools.validate import validate_step

    records = read_step_records(SCREW)
    clamped = [(index, edge["clamped"]) for index, edge in enumerate(records["edges"]) if edge["clamped"]]
    assert clamped == [(5, [{"end": "last", "value": 0.10396838183534701, "ulps": 1.0}])]
    assert all(edge["error"] is None for edge in records["edges"])
    curves = polarcad.import_step(SCREW)
    assert len(curves) == len(records["edges"]) and curves[5].domain == (START, END)
    workflows.bezierize_step(SCREW, tmp_path / "pieces.step")  # refused the whole file before
    assert (tmp_path / "pieces.step").stat().st_size > 0
    assert not [finding for finding in validate_step(SCREW).findings if finding.check == "unreadable"]
