"""polarcad.tools.validate.joins on hand-made records: which ends meet, the C0 gap, the G1 angle, the findings."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("OCP")

from polarcad.tools.validate.joins import (
    CORNER_ANGLE,
    EPS,
    c0_gap,
    curve_ends,
    end_tangents,
    find_joins,
    g1_angle,
    g1_limit,
    join_findings,
    meeting_groups,
)
from polarcad.tools.validate.report import JoinReport
from tests.tools.validate.records import curve, edge

TOL = 1e-7


def turned(angle: float) -> list[float]:
    return [1.0 + math.cos(angle), math.sin(angle), 0.0]


def test_ends_that_share_a_vertex_meet_and_a_straight_continuation_is_g1() -> None:
    records = [edge([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], (1, 2)), edge([[1.0, 0.0, 0.0], [3.0, 0.0, 0.0]], (2, 3))]
    joins, findings = find_joins(records, TOL)
    assert findings == []
    limit = 2 * (4 * 3 * EPS * 1.0) / 1.0 + 2 * (4 * 3 * EPS * 3.0) / 2.0 + 8 * EPS  # delta = 4 (d + 2) eps S, legs 1 and 2
    assert joins == [JoinReport(((0, "end"), (1, "start")), 0.0, 0.0, limit)]


def test_the_g1_limit_grows_with_the_coordinates_and_shrinks_with_the_legs() -> None:
    def limit(offset: float, leg: float) -> float:
        a, b, c = [offset, 0.0, 0.0], [offset + leg, 0.0, 0.0], [offset + 2 * leg, 0.0, 0.0]
        (join,), _ = find_joins([edge([a, b], (1, 2)), edge([b, c], (2, 3))], TOL)
        return join.g1_limit

    assert limit(1e4, 1.0) > 1000 * limit(1.0, 1.0)  # round-off is relative to the coordinates, not to the piece
    assert limit(1.0, 1e-3) > 100 * limit(1.0, 1.0)  # a short leg turns more for the same error
    ends = curve_ends([edge([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0]], (1, 2), derivatives=([0.0] * 3, [0.0] * 3))])
    assert g1_limit(ends[0], ends[1]) == math.inf  # no leg: nothing to judge


@pytest.mark.parametrize(
    ("angle", "flagged"), [(1e-14, False), (1e-13, True), (1e-9, True), (0.0099, True), (0.01 + 1e-9, False), (math.pi / 2, False)]
)
def test_a_turn_between_the_derived_limit_and_a_corner_is_a_g1_gap(angle: float, flagged: bool) -> None:
    records = [edge([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], (1, 2)), edge([[1.0, 0.0, 0.0], turned(angle)], (2, 3))]
    (join,), findings = find_joins(records, TOL)
    assert math.isclose(join.g1_angle, angle, rel_tol=1e-6, abs_tol=1e-15)
    expected = 2 * 12 * EPS * 1.0 + 2 * 12 * EPS * (1.0 + math.cos(angle)) + 8 * EPS  # legs of length 1, S = 1 and 1 + cos
    assert abs(join.g1_limit - expected) <= 4 * EPS * expected  # 2.3e-14 rad for these unit legs
    assert [(finding.check, finding.severity) for finding in findings] == ([("g1-gap", "warning")] if flagged else [])
    if flagged:
        (finding,) = findings
        assert finding.edge == 0 and finding.value == join.g1_angle and finding.limit == join.g1_limit
        assert finding.message.startswith(
            f"expected a tangent join (a turn <= {join.g1_limit:.3g} rad) or a corner (>= {CORNER_ANGLE:g} rad)"
        )
        assert finding.message.endswith("rad between edge 0 end and edge 1 start")


def test_the_angle_limits_are_the_callers() -> None:
    records = [edge([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], (1, 2)), edge([[1.0, 0.0, 0.0], turned(0.1)], (2, 3))]
    assert find_joins(records, TOL)[1] == []  # 0.1 rad is a corner by default
    (finding,) = find_joins(records, TOL, angle_tolerance=1e-3, corner_angle=0.2)[1]
    assert finding.check == "g1-gap" and finding.limit == 1e-3


def test_vertices_of_different_edges_within_the_tolerance_meet_and_their_gap_is_a_c0_gap() -> None:
    near = [1.0 + 0.6 * TOL, 0.0, 0.0]
    far = [1.0 + 1.5 * TOL, 0.0, 0.0]
    records = [
        edge([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], (1, 2)),
        edge([near, [2.0, 0.0, 0.0]], (3, 4)),  # a repeated vertex, within the tolerance
        edge([far, [1.0, 5.0, 0.0]], (5, 6)),  # farther than the tolerance from the first, but near the second
    ]
    (join,), findings = find_joins(records, TOL)
    assert join.ends == ((0, "end"), (1, "start"), (2, "start")) and join.g1_angle is None  # three ends: no G1 angle
    assert math.isclose(join.c0_gap, 1.5 * TOL, rel_tol=1e-6)
    (finding,) = findings
    assert finding.check == "c0-gap" and finding.edge == 0 and finding.value == join.c0_gap and finding.limit == TOL
    assert finding.message == (
        f"expected the curve ends meeting at a vertex within the tolerance {TOL:g}, got {join.c0_gap:.6g} "
        "between edge 0 end and edge 1 start and edge 2 start"
    )
    assert find_joins(records[:1] + records[2:], TOL) == ([], [])  # 1.5 tolerances apart: they do not meet


def test_the_c0_gap_is_between_the_curve_values_not_the_vertices() -> None:
    records = [
        edge([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], (1, 2), values=(None, [1.0, 1e-4, 0.0])),
        edge([[1.0, 0.0, 0.0], [2.0, 0.0, 0.0]], (2, 3)),
    ]
    (join,), (finding,) = find_joins(records, TOL)
    assert math.isclose(join.c0_gap, 1e-4, rel_tol=1e-9) and finding.check == "c0-gap"


def test_the_two_ends_of_one_edge_meet_only_through_a_shared_vertex() -> None:
    loop = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 0.0, 0.0]]
    assert find_joins([edge(loop, (1, 2))], TOL) == ([], [])  # close, but the same edge's ends are not a join by distance
    (join,), findings = find_joins([edge(loop, (1, 1))], TOL)
    assert join.ends == ((0, "start"), (0, "end")) and findings == []
    assert math.isclose(join.g1_angle, 3 * math.pi / 4, rel_tol=1e-12)  # leaves along +x, arrives along -(1, 1)


def test_more_than_four_ends_are_named_four_and_an_ellipsis() -> None:
    records = [edge([[0.0, 0.0, 0.0], [math.cos(k), math.sin(k), 0.0]], (1, k + 2), values=([0.0, 0.0, 1e-6 * k], None)) for k in range(5)]
    (join,), (finding,) = find_joins(records, TOL)
    assert len(join.ends) == 5 and finding.check == "c0-gap"
    assert finding.message.endswith("between edge 0 start and edge 1 start and edge 2 start and edge 3 start ...")


def test_ends_without_vertex_or_with_a_non_finite_vertex() -> None:
    nan = [math.nan, 0.0, 0.0]
    records = [
        edge([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], (None, 2)),
        edge([[1.0, 0.0, 0.0], [2.0, 0.0, 0.0]], (3, None), at=(nan, None)),  # a NaN vertex meets nothing by distance
    ]
    ends = curve_ends(records)
    assert [(end.edge, end.side, end.vertex) for end in ends] == [(0, "end", 2), (1, "start", 3)]
    assert meeting_groups(ends, TOL) == []
    assert c0_gap([end.value for end in ends]) == 0.0  # the curve values themselves are the same point


def test_tangents_come_from_the_control_polygon_where_it_is_exact() -> None:
    derivative = ([0.0, 5.0, 0.0], [0.0, 7.0, 0.0])
    start, end = end_tangents(edge([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 2.0, 0.0]], derivatives=derivative))
    assert start.tolist() == [1.0, 0.0, 0.0] and end.tolist() == [0.0, 2.0, 0.0]  # the first and last non-zero sides
    for record in (
        edge([[1.0, 1.0, 1.0], [1.0, 1.0, 1.0]], derivatives=derivative),  # every side zero
        edge([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], derivatives=derivative, with_curve=False),  # polarcad refused the curve
        edge([[0.0, 0.0, 0.0], [math.nan, 0.0, 0.0]], derivatives=derivative),  # polarcad cannot make it
    ):
        start, end = end_tangents(record)
        assert start.tolist() == derivative[0] and end.tolist() == derivative[1]  # OCCT's D1


def test_an_unclamped_b_spline_takes_occt_derivatives() -> None:
    derivative = ([0.0, 5.0, 0.0], [0.0, 7.0, 0.0])
    record = edge([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 1.0, 0.0]], derivatives=derivative)
    record["curve"] = curve(record["curve"]["points"], knots=[0.0, 1.0, 2.0, 3.0, 4.0, 5.0])
    start, end = end_tangents(record)
    assert start.tolist() == derivative[0] and end.tolist() == derivative[1]


def test_g1_angle_is_none_for_a_zero_or_non_finite_tangent() -> None:
    records = [edge([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], (1, 2)), edge([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]], (2, 3))]
    ends = curve_ends(records)
    assert g1_angle(ends[1], ends[2]) is None  # the second curve is a point: no direction, no G1 verdict
    bad = curve_ends([edge([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], (1, 2), derivatives=([0.0] * 3, [math.inf, 0.0, 0.0]), with_curve=False)])
    assert g1_angle(bad[0], ends[0]) is None and np.isinf(bad[1].outgoing).any()


def test_the_g1_gap_interval_is_open_at_both_ends() -> None:
    for angle in (1e-12, CORNER_ANGLE):
        assert join_findings(JoinReport(((0, "end"), (1, "start")), 0.0, angle, 1e-12), TOL, CORNER_ANGLE) == []
    assert join_findings(JoinReport(((0, "end"), (1, "start")), TOL, None), TOL, CORNER_ANGLE) == []  # a gap of the tolerance
    assert join_findings(JoinReport(((0, "end"), (1, "start")), 0.0, 1e-3, None), TOL, CORNER_ANGLE) == []  # no limit: not judged


def test_join_findings_compare_nan_as_a_gap() -> None:
    (finding,) = join_findings(JoinReport(((0, "end"), (1, "start")), math.nan, None), TOL, CORNER_ANGLE)
    assert finding.check == "c0-gap" and "got nan between edge 0 end and edge 1 start" in finding.message
