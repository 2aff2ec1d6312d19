"""Joins: the curve ends that meet at a vertex, their C0 gap and, for two ends, their G1 angle.

Ends meet when their edges share a vertex, or when vertices of different edges
lie within the tolerance of each other (a file may repeat a vertex instead of
sharing it). Each question is a function: :func:`curve_ends` (which ends have a
vertex), :func:`meeting_groups` (which of them meet), :func:`c0_gap` (how far
apart the curve ends are), :func:`g1_angle` (by how much the curve turns),
:func:`g1_limit` (how much round-off can turn it), :func:`join_findings`
(what is wrong with one join).

The G1 limit is derived from the error analysis of the pieces. An end control
point P0 or P1 of a piece cut exactly from a smooth curve of degree d lies
within

    delta = 4 * (d + 2) * eps * S

of its exact place, S the largest coordinate magnitude of the piece's control
points (and ends): a blossom value is d rounds of affine combinations of
points of magnitude up to S, each off by at most eps * S twice over, and two
rounds more cover the parameter map and a conic's trigonometry (a circle's
pieces come from cos, sin and 1 / cos of the half angle; measured on the
corpus: 2.45e-14 rad where 4 d eps S gave 2.27e-14). The end leg P1 - P0, of
length L, then turns by at most 2 * delta / L, and the join of two ends a and
b by at most

    limit = 2 * delta_a / L_a + 2 * delta_b / L_b + 8 * eps

(8 eps: the angle's own rounding). A tangent join of polarcad's own pieces
turns by less; a turn beyond the limit and below ``corner_angle`` is a
``g1-gap`` (a warning: a kink may be intended). Where polarcad has no clamped
control polygon the leg is |C'(u)| / d, from OCCT's derivative.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from polarcad.core.bspline import BSplineCurve
from polarcad.errors import PolarcadError
from polarcad.tools.validate.gaps import SIDES
from polarcad.tools.validate.report import Finding, JoinReport

if TYPE_CHECKING:
    from polarcad.occt.step.records import EdgeRecord

__all__ = [
    "ANGULAR_TOLERANCE",
    "CORNER_ANGLE",
    "CurveEnd",
    "end_tangents",
    "curve_ends",
    "meeting_groups",
    "c0_gap",
    "g1_angle",
    "g1_limit",
    "join_findings",
    "find_joins",
]

EPS = 2.0**-52
"""float64 machine epsilon."""

ANGULAR_TOLERANCE = 1e-12
"""OCCT's ``Precision::Angular()`` (kept for reference: the G1 limit is derived per join, see above)."""

CORNER_ANGLE = 0.01
"""A join that turns by more (radians, about 0.57 degrees) is a corner, not a G1 gap."""


@dataclass(frozen=True)
class CurveEnd:
    """One end of an edge's curve that has a vertex.

    ``outgoing`` is the curve's tangent direction leaving the vertex: along
    the curve at its start, against it at its end. ``leg`` is the length of
    the end leg and ``delta`` the round-off bound of its end points (see
    :func:`g1_limit`).
    """

    edge: int
    side: str
    vertex: int
    point: np.ndarray
    value: np.ndarray
    outgoing: np.ndarray
    leg: float = 0.0
    delta: float = 0.0


def end_tangents(record: EdgeRecord) -> tuple[np.ndarray, np.ndarray]:
    """The curve's tangent directions at its start and end, along the curve.

    From polarcad's control polygon where the curve is clamped (exact
    directions: the first and last non-zero sides; also for positive rational
    weights), else from the derivative of ``Geom_Curve::D1``.

    Examples
    --------
    >>> points = [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [2.0, 1.0, 0.0]]
    >>> curve = {"kind": "bezier", "points": points, "weights": None, "knots": None}
    >>> start, end = end_tangents({"curve": curve, "ends": [{"derivative": [0.0, 0.0, 0.0]}] * 2})
    >>> start.tolist(), end.tolist()
    ([1.0, 1.0, 0.0], [1.0, 0.0, 0.0])
    """
    start, end, _ = _tangents(record)
    return start, end


def _tangents(record: EdgeRecord) -> tuple[np.ndarray, np.ndarray, bool]:
    """:func:`end_tangents`, and whether they are the control polygon's end legs (else OCCT's derivatives)."""
    from polarcad.occt.step import curve_from_record

    fallback = (np.asarray(record["ends"][0]["derivative"], dtype=float), np.asarray(record["ends"][1]["derivative"], dtype=float), False)
    if record["curve"] is None:
        return fallback
    try:
        curve = curve_from_record(record["curve"])
    except PolarcadError:
        return fallback
    if isinstance(curve, BSplineCurve) and not curve.is_clamped:
        return fallback
    sides = np.diff(np.asarray(curve.points, dtype=float), axis=0)
    moving = np.flatnonzero(np.any(sides != 0, axis=1))
    if moving.size == 0:
        return fallback
    return sides[moving[0]], sides[moving[-1]], True


def _round_off(record: EdgeRecord, tangents: tuple[np.ndarray, np.ndarray], from_polygon: bool) -> tuple[tuple[float, float], float]:
    """The two end legs' lengths and delta = 4 (d + 2) eps S of an edge's curve (see the module docstring)."""
    curve = record["curve"]
    points = np.asarray(curve["points"], dtype=float) if curve is not None else np.zeros((0, 3))
    if curve is not None and curve["knots"] is not None:
        degree = len(curve["knots"]) - len(points) - 1
    else:
        degree = len(points) - 1 if len(points) else int(record["raw"]["degree"] or 1) if "raw" in record else 1
    degree = max(degree, 1)
    values = [np.asarray(end["value"], dtype=float) for end in record["ends"]]
    scale = float(np.max(np.abs(np.concatenate([points.ravel(), *values])))) if len(points) or values else 0.0
    legs = tuple(float(np.linalg.norm(t)) / (1 if from_polygon else degree) for t in tangents)
    return (legs[0], legs[1]), 4 * (degree + 2) * EPS * (scale if math.isfinite(scale) else math.inf)


def curve_ends(records: Sequence[EdgeRecord]) -> list[CurveEnd]:
    """Every curve end that has a vertex, edge by edge, start before end.

    Examples
    --------
    >>> ends = [{"value": [0.0, 0.0, 0.0], "derivative": [1.0, 0.0, 0.0]}, {"value": [1.0, 0.0, 0.0], "derivative": [1.0, 0.0, 0.0]}]
    >>> record = {"curve": None, "ends": ends, "vertices": [None, {"index": 7, "point": [1.0, 0.0, 0.0]}]}
    >>> [(end.edge, end.side, end.vertex, end.outgoing.tolist()) for end in curve_ends([record])]
    [(0, 'end', 7, [-1.0, -0.0, -0.0])]
    """
    found = []
    for index, record in enumerate(records):
        start, stop, from_polygon = _tangents(record)
        tangents = (start, stop)
        legs, delta = _round_off(record, tangents, from_polygon)
        for end, side in enumerate(SIDES):
            vertex = record["vertices"][end]
            if vertex is None:
                continue
            outgoing = tangents[0] if end == 0 else -tangents[1]
            value = np.asarray(record["ends"][end]["value"], dtype=float)
            point = np.asarray(vertex["point"], dtype=float)
            found.append(CurveEnd(index, side, vertex["index"], point, value, outgoing, legs[end], delta))
    return found


class _Union:
    """Union-find over 0 .. size - 1 (path halving)."""

    def __init__(self, size: int) -> None:
        self.parent = list(range(size))

    def find(self, item: int) -> int:
        while self.parent[item] != item:
            self.parent[item] = self.parent[self.parent[item]]
            item = self.parent[item]
        return item

    def join(self, a: int, b: int) -> None:
        self.parent[self.find(a)] = self.find(b)


def _join_shared_vertices(ends: Sequence[CurveEnd], union: _Union) -> None:
    """Ends at the same vertex (the same index in the file's vertex map) meet."""
    first: dict[int, int] = {}
    for k, end in enumerate(ends):
        if end.vertex in first:
            union.join(k, first[end.vertex])
        else:
            first[end.vertex] = k


def _join_near_vertices(ends: Sequence[CurveEnd], tolerance: float, union: _Union) -> None:
    """Vertices of different edges within ``tolerance`` of each other meet (a grid of cells of that size)."""
    cells: dict[tuple[int, ...], list[int]] = {}
    cell = max(tolerance, 1e-300)
    for k, end in enumerate(ends):
        if not np.isfinite(end.point).all() or np.abs(end.point / cell).max() > 2.0**62:
            continue
        key = tuple(int(math.floor(x / cell)) for x in end.point)
        for offset in itertools.product((-1, 0, 1), repeat=len(key)):
            for other in cells.get(tuple(a + b for a, b in zip(key, offset, strict=True)), ()):
                if ends[other].edge != end.edge and np.linalg.norm(ends[other].point - end.point) <= tolerance:
                    union.join(k, other)
        cells.setdefault(key, []).append(k)


def meeting_groups(ends: Sequence[CurveEnd], tolerance: float) -> list[list[int]]:
    """The groups of ends that meet (indices into ``ends``), two or more each, in order of their first end.

    Examples
    --------
    >>> def end(edge, vertex, x):
    ...     return CurveEnd(edge, "start", vertex, np.array([x, 0.0, 0.0]), np.array([x, 0.0, 0.0]), np.zeros(3))
    >>> meeting_groups([end(0, 1, 0.0), end(1, 1, 0.0), end(2, 2, 5.0), end(3, 3, 5.0 + 1e-9), end(4, 4, 9.0)], 1e-7)
    [[0, 1], [2, 3]]
    """
    union = _Union(len(ends))
    _join_shared_vertices(ends, union)
    _join_near_vertices(ends, tolerance, union)
    groups: dict[int, list[int]] = {}
    for k in range(len(ends)):
        groups.setdefault(union.find(k), []).append(k)
    return [members for members in groups.values() if len(members) >= 2]


def c0_gap(values: Sequence[np.ndarray]) -> float:
    """The largest distance between two of the curve ends' points (NaN when one is not finite).

    >>> c0_gap([np.array([0.0, 0.0, 0.0]), np.array([3.0, 4.0, 0.0]), np.array([0.0, 1.0, 0.0])])
    5.0
    """
    return max(float(np.linalg.norm(a - b)) for i, a in enumerate(values) for b in values[i + 1 :])


def _angle(a: np.ndarray, b: np.ndarray) -> float | None:
    """The angle between two directions (None when one is zero or not finite)."""
    if not (np.isfinite(a).all() and np.isfinite(b).all()):
        return None
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if na == 0 or nb == 0:
        return None
    return float(math.atan2(np.linalg.norm(np.cross(a / na, b / nb)), float(np.dot(a / na, b / nb))))


def g1_angle(first: CurveEnd, second: CurveEnd) -> float | None:
    """The angle by which the curve turns through a join of two ends: 0 for a tangent join, pi/2 for a square corner.

    None when a tangent is zero or not finite.

    >>> def end(direction):
    ...     return CurveEnd(0, "start", 1, np.zeros(3), np.zeros(3), np.array(direction))
    >>> g1_angle(end([-1.0, 0.0, 0.0]), end([1.0, 0.0, 0.0])), round(g1_angle(end([-1.0, 0.0, 0.0]), end([0.0, 1.0, 0.0])), 12)
    (0.0, 1.570796326795)
    """
    return _angle(first.outgoing, -second.outgoing)


def g1_limit(first: CurveEnd, second: CurveEnd) -> float:
    """The largest turn round-off can give a tangent join of two ends: 2 delta_a / L_a + 2 delta_b / L_b + 8 eps.

    Infinite when a leg is zero (no direction to judge).

    >>> def end(leg, delta):
    ...     return CurveEnd(0, "start", 1, np.zeros(3), np.zeros(3), np.zeros(3), leg, delta)
    >>> g1_limit(end(1.0, 1e-14), end(0.5, 1e-14)) == 2e-14 + 4e-14 + 8 * EPS
    True
    """
    if not (first.leg > 0 and second.leg > 0):
        return math.inf
    return 2 * first.delta / first.leg + 2 * second.delta / second.leg + 8 * EPS


def _names(label: Sequence[tuple[int, str]]) -> str:
    """The ends of a join as a message names them (the first four)."""
    return " and ".join(f"edge {edge} {side}" for edge, side in label[:4]) + (" ..." if len(label) > 4 else "")


def join_findings(join: JoinReport, tolerance: float, corner_angle: float) -> list[Finding]:
    """The ``c0-gap`` (an error) and ``g1-gap`` (a warning) findings of one join; its ``g1_limit`` is the G1 limit.

    Examples
    --------
    >>> join = JoinReport(((0, "end"), (1, "start")), 2e-7, 1e-6, 1e-12)
    >>> [(finding.check, finding.severity) for finding in join_findings(join, 1e-7, 0.01)]
    [('c0-gap', 'error'), ('g1-gap', 'warning')]
    >>> join_findings(JoinReport(((0, "end"), (1, "start")), 0.0, 0.5, 1e-12), 1e-7, 0.01)
    []
    """
    findings = []
    names, edge, gap, angle = _names(join.ends), join.ends[0][0], join.c0_gap, join.g1_angle
    angle_tolerance = math.inf if join.g1_limit is None else join.g1_limit
    if not gap <= tolerance:
        message = f"expected the curve ends meeting at a vertex within the tolerance {tolerance:g}, got {gap:.6g} between {names}"
        findings.append(Finding("c0-gap", message, edge=edge, value=gap, limit=tolerance))
    if angle is not None and angle_tolerance < angle < corner_angle:
        message = (
            f"expected a tangent join (a turn <= {angle_tolerance:.3g} rad) or a corner (>= {corner_angle:g} "
            f"rad), got a kink of {angle:.3g} rad between {names}"
        )
        findings.append(Finding("g1-gap", message, edge=edge, value=angle, limit=angle_tolerance))
    return findings


def find_joins(
    records: Sequence[EdgeRecord], tolerance: float, angle_tolerance: float | None = None, corner_angle: float = CORNER_ANGLE
) -> tuple[list[JoinReport], list[Finding]]:
    """Every join of the edges' curve ends, measured (C0 gap, G1 angle), and its findings.

    Parameters
    ----------
    records : sequence of EdgeRecord
        The edges as :func:`polarcad.occt.step.read_step_records` reads them.
    tolerance : float
        Vertices of different edges this close meet; the largest acceptable C0 gap.
    angle_tolerance : float, optional
        The G1 limit (radians, ``--angle``); default :func:`g1_limit` of each join.
    corner_angle : float
        A join of two ends turning by more than the limit and less than this (radians) is a G1 gap.

    Returns
    -------
    tuple of (list of JoinReport, list of Finding)
        The joins in order of their first end, and the findings, join by join.

    Examples
    --------
    >>> def record(a, b, vertices):
    ...     line = {"kind": "bezier", "points": [a, b], "weights": None, "knots": None}
    ...     ends = [{"value": a, "derivative": [0.0, 0.0, 0.0]}, {"value": b, "derivative": [0.0, 0.0, 0.0]}]
    ...     return {"curve": line, "ends": ends, "vertices": [{"index": v, "point": p} for v, p in zip(vertices, (a, b), strict=True)]}
    >>> edges = [record([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], (1, 2)), record([1.0, 0.0, 0.0], [1.0, 1.0, 0.0], (2, 3))]
    >>> joins, findings = find_joins(edges, 1e-7)
    >>> [(join.ends, join.c0_gap, round(join.g1_angle, 12)) for join in joins], findings
    ([(((0, 'end'), (1, 'start')), 0.0, 1.570796326795)], [])
    >>> joins[0].g1_limit < 1e-13  # 2 * 12 eps * 1 / 1 twice + 8 eps: round-off of unit legs near the origin
    True
    """
    ends = curve_ends(records)
    joins, findings = [], []
    for members in meeting_groups(ends, tolerance):
        angle = limit = None
        if len(members) == 2:
            angle = g1_angle(ends[members[0]], ends[members[1]])
            limit = g1_limit(ends[members[0]], ends[members[1]]) if angle_tolerance is None else angle_tolerance
        labels = tuple((ends[k].edge, ends[k].side) for k in members)
        join = JoinReport(labels, c0_gap([ends[k].value for k in members]), angle, limit)
        joins.append(join)
        findings += join_findings(join, tolerance, corner_angle)
    return joins, findings
