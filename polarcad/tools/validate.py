"""Checks of STEP files: what ``polarcad validate`` reports.

OCCT's own checker (``BRepCheck_Analyzer``) calls an edge with NaN poles valid,
and its STEP reader silently enlarges a vertex's tolerance until it covers the
vertex's distance from its curve, or silently drops a curve it cannot hold (a
negative weight, degree 26). :func:`validate_step` reads the file as OCCT does
(in a child process, :func:`polarcad.occt.step.read_step_records`) and checks
the data directly:

==================  ==========================================================================
check               a finding when
==================  ==========================================================================
``non-finite``      a pole, weight or knot of an edge's OCCT curve, or a coordinate or weight
                    of a B-spline entity of the file, is NaN or infinite (read directly from
                    the ``Geom`` curve / the parsed entity, not through a polarcad curve,
                    which refuses NaN)
``weights``         a weight is zero or negative (edge curve or file entity)
``degree``          a degree above 25, OCCT's limit (OCCT drops such curves)
``unreadable``      polarcad cannot make the edge's curve (an offset curve, ...)
``deviation``       polarcad's curve (:func:`polarcad.import_step`) differs from OCCT's
                    ``Geom_Curve::D1`` value (never an adaptor) at a sample point by more than
                    ``deviation_limit`` units of eps * scale (below)
``vertex-gap``      a vertex lies farther from its curve end than the tolerance
``c0-gap``          the curve ends meeting at a vertex are farther apart than the tolerance
``g1-gap``          two curves meeting at a vertex turn by an angle between
                    ``angle_tolerance`` (OCCT's ``Precision::Angular``, 1e-12 rad) and
                    ``corner_angle`` (0.01 rad): meant to be tangent, but not
``lossy-reals``     the file's REALs look rounded (rule below)
``occt-reader``     OCCT's reader reported a failure, or an entity it could not transfer
                    ("not mapped to TopoDS"; its healing notes are not findings)
==================  ==========================================================================

The tolerance is described below. A ``TRIMMED_CURVE``'s trim points are not
vertices (OCCT builds the edge from its parameters), so a wireframe's vertices
have no gap to check. OCCT's reader projects a B-rep vertex onto its curve to
find the edge's range, so a gap shows as the distance of the vertex from the
curve.

Deviation units: at a sample the deviation is ``max_i |polarcad_i - occt_i| /
(eps * scale)``, eps = 2**-52, scale = ``S + |C'(u)| (|a| + |b|)`` where S is
the largest control point coordinate of polarcad's piece (times max w / min w
for a rational curve) and the second term, used where polarcad's parameter maps
affinely onto OCCT's native [a, b] (Bezier curves, lines, parabolas), covers the
rounding of that map. Samples: where the two parametrizations are the same
point (see :mod:`polarcad.occt.convert`): evenly in s for affine maps,
max(8, degree + 1) per span of a B-spline, the knots and piece middles of a
conic.

Rule for rounded REALs: a float64 needs up to 17 significant digits to be
read back exactly, while OCCT's default writer keeps 12 decimals (``%.12E`` or
``%.12f``, trailing zeros cut: 12 to 14 significant digits, fewer only when
the cut digits were zeros). A REAL token of the DATA section is
*rounded-looking* when it has from 9 to 15 significant digits (trailing zeros
count: they were written) and its decimal value is not exactly a float64.
Shorter values prove nothing and are ignored: exact ones (``0.``, ``1.``,
``0.5``, ``-0.375``, ``1024.``) and short decimals (``0.1``, ``2.54``,
``1.E-07``), which every writer, lossless or not, writes the same way and which
read back as the float64 they came from when that was the nearest to them.
The finding is raised when there are rounded-looking values and no REAL of
the file has 16 or more significant digits: a writer that keeps 16-17 digits
for the values that need them (polarcad writes 17 always; a
shortest-round-trip writer writes pi as ``3.141592653589793``) is not
rounding. ``NAN`` or ``INF`` written where a REAL belongs counts as non-finite.

Tolerance: by default the smaller of the uncertainty the file declares (its
``UNCERTAINTY_MEASURE_WITH_UNIT`` length value, the smallest if several) and
OCCT's ``Precision::Confusion`` (1e-7). A STEP file holds no vertex
tolerances: OCCT's reader gives every vertex the declared uncertainty and then
enlarges it to cover the vertex's gap (which is why the read shape passes
``BRepCheck``), and OCCT's writer declares the average of the shape's
tolerances, inflated ones included -- so a tolerance taken from the file alone
can hide the very gap. polarcad's own edges have gap 0 (vertices exactly at
the end control points). Pass ``tolerance`` to check against another value.

>>> import tempfile, pathlib, polarcad
>>> from polarcad.tools.validate import validate_step
>>> with tempfile.TemporaryDirectory() as folder:
...     path = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0 / 3.0], [2.0, 0.0]]), pathlib.Path(folder) / "a.step")
...     report = validate_step(path)
>>> report.verdict, report.exit_code, len(report.edges)
('clean', 0, 1)
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import sys
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass, field
from decimal import Decimal, InvalidOperation
from pathlib import Path
from typing import Any

import numpy as np

from polarcad.core.bspline import BSplineCurve
from polarcad.errors import InvalidParameterError, PolarcadError, StepError

__all__ = [
    "EPS",
    "ANGULAR_TOLERANCE",
    "CORNER_ANGLE",
    "CONFUSION",
    "DEVIATION_LIMIT",
    "MAX_DEGREE",
    "Finding",
    "EdgeReport",
    "JoinReport",
    "RealsReport",
    "Report",
    "scan_reals",
    "validate_step",
    "validate_shape",
]

EPS = 2.0**-52
"""float64 machine epsilon, the deviation's unit (times the scale)."""

ANGULAR_TOLERANCE = 1e-12
"""OCCT's ``Precision::Angular()``: a join that turns by less is G1."""

CORNER_ANGLE = 0.01
"""A join that turns by more (radians, about 0.57 degrees) is a corner, not a G1 gap."""

CONFUSION = 1e-7
"""OCCT's ``Precision::Confusion()``: the tolerance when the file declares none."""

DEVIATION_LIMIT = 64.0
"""Largest acceptable deviation of polarcad's curve from OCCT's value, in units of eps * scale."""

MAX_DEGREE = 25
"""OCCT's largest Bezier / B-spline degree."""

_KINDS = {
    "Geom_BezierCurve": "Bezier",
    "Geom_BSplineCurve": "B-spline",
    "Geom_Line": "line",
    "Geom_Circle": "circle",
    "Geom_Ellipse": "ellipse",
    "Geom_Parabola": "parabola",
    "Geom_Hyperbola": "hyperbola",
}


def _clean(value: Any) -> Any:
    """JSON-safe: NaN and infinities become None, tuples lists, dataclasses dicts."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {key: _clean(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(item) for item in value]
    if hasattr(value, "to_dict"):
        return value.to_dict()
    return value


@dataclass(frozen=True)
class Finding:
    """One defect: the check that found it, a message saying what was expected and what was found."""

    check: str
    message: str
    edge: int | None = None
    entity: str | None = None
    value: float | None = None
    limit: float | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields."""
        return _clean(self.__dict__)


@dataclass(frozen=True)
class EdgeReport:
    """What was measured on one curve edge (numbered as :func:`polarcad.import_step` lists them)."""

    index: int
    occt_type: str
    kind: str
    degree: int | None
    rational: bool | None
    range: tuple[float, float]
    deviation: float | None
    samples: int
    vertex_gaps: tuple[float | None, float | None]
    vertex_tolerances: tuple[float | None, float | None]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields (NaN as null)."""
        return _clean(self.__dict__)


@dataclass(frozen=True)
class JoinReport:
    """Curve ends meeting at one vertex: (edge, "start" or "end") pairs, the C0 gap, the G1 angle (two ends only)."""

    ends: tuple[tuple[int, str], ...]
    c0_gap: float
    g1_angle: float | None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields."""
        return _clean(self.__dict__)


@dataclass(frozen=True)
class RealsReport:
    """The REAL values of the file's DATA section (see the module docstring for the rule)."""

    count: int
    rounded: int
    longest: int
    non_finite: int
    examples: tuple[str, ...] = ()

    @property
    def lossy(self) -> bool:
        """Rounded-looking values, and none with 16 or more significant digits."""
        return self.rounded > 0 and self.longest < 16

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready fields."""
        return {**_clean(self.__dict__), "lossy": self.lossy}


@dataclass(frozen=True)
class Report:
    """The result of :func:`validate_step`: measurements, findings, verdict and exit code."""

    path: str
    occt: str
    tolerance: float
    tolerance_source: str
    edges: tuple[EdgeReport, ...]
    joins: tuple[JoinReport, ...]
    reals: RealsReport
    findings: tuple[Finding, ...]
    skipped_edges: int = 0
    entities: int = 0
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def verdict(self) -> str:
        """``"clean"`` or ``"findings"``."""
        return "findings" if self.findings else "clean"

    @property
    def exit_code(self) -> int:
        """0 clean, 1 findings (2, could not read, is the command's: :func:`validate_step` raises then)."""
        return 1 if self.findings else 0

    def to_dict(self) -> dict[str, Any]:
        """Everything, JSON-ready (NaN as null)."""
        return {
            "path": self.path,
            "verdict": self.verdict,
            "exit_code": self.exit_code,
            "occt": self.occt,
            "tolerance": self.tolerance,
            "tolerance_source": self.tolerance_source,
            "skipped_edges": self.skipped_edges,
            "bspline_entities": self.entities,
            "reals": self.reals.to_dict(),
            "findings": [finding.to_dict() for finding in self.findings],
            "edges": [edge.to_dict() for edge in self.edges],
            "joins": [join.to_dict() for join in self.joins],
        }

    def to_text(self) -> str:
        """A short human summary: counts, then one line per finding, then the verdict."""
        kinds: dict[str, int] = {}
        for edge in self.edges:
            kinds[edge.kind] = kinds.get(edge.kind, 0) + 1
        listing = ", ".join(f"{count} {kind}" for kind, count in sorted(kinds.items())) or "none"
        deviations = [
            edge.deviation for edge in self.edges if edge.deviation is not None and math.isfinite(edge.deviation)
        ]
        gaps = [join.c0_gap for join in self.joins if math.isfinite(join.c0_gap)]
        lines = [
            f"{self.path}",
            f"  read by OCCT ({self.occt}): {len(self.edges)} curve edges ({listing})"
            + (f", {self.skipped_edges} degenerated edges skipped" if self.skipped_edges else ""),
            f"  tolerance {self.tolerance:g} ({self.tolerance_source})",
            f"  REALs: {self.reals.count}, longest {self.reals.longest} significant digits, "
            f"{self.reals.rounded} rounded-looking",
            f"  largest deviation from OCCT: {max(deviations):.3g} eps*scale"
            if deviations
            else "  no deviation measured",
            f"  joins: {len(self.joins)}" + (f", largest C0 gap {max(gaps):.3g}" if gaps else ""),
        ]
        for finding in self.findings:
            where = (
                f"edge {finding.edge}: "
                if finding.edge is not None
                else f"entity {finding.entity}: "
                if finding.entity
                else ""
            )
            lines.append(f"  [{finding.check}] {where}{finding.message}")
        count = len(self.findings)
        lines.append(f"verdict: {self.verdict}" + (f" ({count} finding{'s' if count != 1 else ''})" if count else ""))
        return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------------------------- the file's text

_TOKENS = re.compile(
    rb"'(?:[^']|'')*'"  # strings: skipped
    rb"|/\*.*?\*/"  # comments: skipped
    rb"|(?P<real>(?<![\w.#$])[+-]?\d+\.\d*(?:[eE][+-]?\d+)?)"
    rb"|(?P<bad>(?<![\w.#$'])[+-]?(?:NAN|INF(?:INITY)?)(?![\w.]))",
    re.S | re.I,
)
_UNCERTAINTY = re.compile(
    rb"UNCERTAINTY_MEASURE_WITH_UNIT\s*\(\s*(?:LENGTH_MEASURE\s*\(\s*)?([+-]?\d+\.\d*(?:[eE][+-]?\d+)?)", re.I
)
_IDS = re.compile(rb"(?:^|;)\s*#(\d+)\s*=", re.M)


def _data_section(text: bytes) -> bytes:
    start = text.find(b"DATA;")
    return text[start:] if start >= 0 else text


def _significant_digits(token: str) -> int:
    mantissa = re.split("[eE]", token.lstrip("+-"))[0]
    return len(mantissa.replace(".", "").lstrip("0"))


def _is_exact(token: str) -> bool:
    try:
        return Decimal(token) == Decimal(float(token))
    except (InvalidOperation, OverflowError, ValueError):
        return False


def scan_reals(text: bytes, examples: int = 5) -> RealsReport:
    """Count the REALs of a STEP file's DATA section, and those that look rounded (see the module docstring).

    Parameters
    ----------
    text : bytes
        The file's content.
    examples : int
        How many rounded-looking values to keep as examples.

    Examples
    --------
    >>> scan_reals(b"DATA; #1=CARTESIAN_POINT('',(3.14159265359,0.5,1.E-07)); ENDSEC;")
    RealsReport(count=3, rounded=1, longest=12, non_finite=0, examples=('3.14159265359',))
    >>> scan_reals(b"DATA; #1=CARTESIAN_POINT('',(3.1415926535897931,0.50000000000000000)); ENDSEC;").lossy
    False
    """
    count = rounded = longest = non_finite = 0
    kept: list[str] = []
    for match in _TOKENS.finditer(_data_section(text)):
        if match.group("bad") is not None:
            non_finite += 1
            continue
        token = match.group("real")
        if token is None:
            continue
        token = token.decode("ascii")
        count += 1
        digits = _significant_digits(token)
        longest = max(longest, digits)
        if 9 <= digits <= 15 and not _is_exact(token):
            rounded += 1
            if len(kept) < examples:
                kept.append(token)
    return RealsReport(count, rounded, longest, non_finite, tuple(kept))


def _declared_tolerance(text: bytes) -> float | None:
    values = []
    for match in _UNCERTAINTY.finditer(text):
        try:
            value = float(match.group(1))
        except ValueError:
            continue
        if math.isfinite(value) and value > 0:
            values.append(value)
    return min(values) if values else None


def _entity_labels(text: bytes, count: int | None) -> list[str] | None:
    ids = [match.group(1).decode() for match in _IDS.finditer(_data_section(text))]
    return ids if count is not None and len(ids) == count else None


# --------------------------------------------------------------------------------------------- checks


def _finite_array(values: Any) -> np.ndarray:
    return np.asarray(values if values is not None else [], dtype=float)


def _where_non_finite(values: Any) -> list[int]:
    array = _finite_array(values)
    if array.ndim == 2:
        return np.flatnonzero(~np.isfinite(array).all(axis=1)).tolist()
    return np.flatnonzero(~np.isfinite(array)).tolist()


def _degree_of(record: dict[str, Any]) -> int | None:
    raw = record["raw"]
    if raw["degree"] is not None:
        return int(raw["degree"])
    curve = record["curve"]
    if curve is None:
        return None
    if curve["knots"] is None:
        return len(curve["points"]) - 1
    return len(curve["knots"]) - len(curve["points"]) - 1


def _rational_of(record: dict[str, Any]) -> bool | None:
    if record["raw"]["degree"] is not None:
        return record["raw"]["weights"] is not None
    return None if record["curve"] is None else record["curve"]["weights"] is not None


def _data_findings(index: int, record: dict[str, Any]) -> list[Finding]:
    raw, findings = record["raw"], []
    if raw["degree"] is None:
        return findings
    bad = _where_non_finite(raw["poles"])
    if bad:
        pole = raw["poles"][bad[0]]
        findings.append(
            Finding(
                "non-finite",
                f"expected finite control points, got {len(bad)} with NaN or infinite coordinates, the first at index "
                f"{bad[0]}: ({', '.join(repr(x) for x in pole)}) (OCCT's BRepCheck calls this edge valid)",
                edge=index,
            )
        )
    for name in ("weights", "knots"):
        bad = _where_non_finite(raw[name])
        if bad:
            findings.append(
                Finding(
                    "non-finite", f"expected finite {name}, got {raw[name][bad[0]]!r} at index {bad[0]}", edge=index
                )
            )
    if raw["weights"] is not None:
        weights = _finite_array(raw["weights"])
        bad = np.flatnonzero(weights <= 0).tolist()
        if bad:
            findings.append(
                Finding(
                    "weights",
                    f"expected positive weights, got {float(weights[bad[0]])!r} at index {bad[0]}",
                    edge=index,
                    value=float(weights[bad[0]]),
                    limit=0.0,
                )
            )
    if raw["degree"] > MAX_DEGREE:
        findings.append(
            Finding(
                "degree",
                f"expected degree at most {MAX_DEGREE} (OCCT's limit), got {raw['degree']}",
                edge=index,
                value=float(raw["degree"]),
                limit=float(MAX_DEGREE),
            )
        )
    return findings


def _deviation(record: dict[str, Any]) -> tuple[float | None, int]:
    """Worst deviation of polarcad's curve from OCCT's Geom value at the samples, in units of eps * scale."""
    from polarcad.occt.step import curve_from_record

    if record["curve"] is None or not record["samples"]:
        return None, 0
    curve = curve_from_record(record["curve"])
    samples = record["samples"]
    s = np.array([sample[0] for sample in samples])
    occt = np.array([sample[2] for sample in samples], dtype=float)
    derivative = np.array([sample[3] for sample in samples], dtype=float)
    ours = curve.evaluate(s)
    points = np.asarray(curve.points, dtype=float)
    scale = float(np.max(np.abs(points))) if points.size else 0.0
    if curve.weights is not None:
        weights = np.abs(np.asarray(curve.weights, dtype=float))
        scale *= float(weights.max() / weights.min())
    affine = record["type"] in ("Geom_BezierCurve", "Geom_Line", "Geom_Parabola")
    first, last = record["range"]
    parameter_scale = abs(first) + abs(last) if affine else 0.0
    bound = EPS * (scale + np.linalg.norm(derivative, axis=1) * parameter_scale)
    bound = np.maximum(bound, np.finfo(float).tiny)
    difference = np.max(np.abs(ours - occt), axis=1)
    with np.errstate(invalid="ignore"):
        ratios = difference / bound
    if not np.isfinite(ratios).all():
        return math.nan, len(samples)
    return float(ratios.max()), len(samples)


def _vertex_gaps(
    index: int, record: dict[str, Any], tolerance: float
) -> tuple[list[float | None], list[float | None], list[Finding]]:
    gaps: list[float | None] = []
    tolerances: list[float | None] = []
    findings = []
    for end, (vertex, side) in enumerate(zip(record["vertices"], ("start", "end"))):
        if vertex is None:
            gaps.append(None)
            tolerances.append(None)
            continue
        value = np.asarray(record["ends"][end]["value"], dtype=float)
        gap = float(np.linalg.norm(np.asarray(vertex["point"], dtype=float) - value))
        gaps.append(gap)
        tolerances.append(vertex["tolerance"])
        if not np.isfinite(value).all():
            continue  # a NaN curve: reported as non-finite
        if not gap <= tolerance:
            findings.append(
                Finding(
                    "vertex-gap",
                    f"expected the {side} vertex within the tolerance {tolerance:g} of the curve's {side} "
                    f"(parameter {record['ends'][end]['parameter']!r}), got a gap of {gap:.6g} "
                    f"(OCCT's reader set the vertex tolerance to {vertex['tolerance']:.6g})",
                    edge=index,
                    value=gap,
                    limit=tolerance,
                )
            )
    return gaps, tolerances, findings


class _Union:
    def __init__(self, size: int) -> None:
        self.parent = list(range(size))

    def find(self, item: int) -> int:
        while self.parent[item] != item:
            self.parent[item] = self.parent[self.parent[item]]
            item = self.parent[item]
        return item

    def join(self, a: int, b: int) -> None:
        self.parent[self.find(a)] = self.find(b)


def _angle(a: np.ndarray, b: np.ndarray) -> float | None:
    if not (np.isfinite(a).all() and np.isfinite(b).all()):
        return None
    na, nb = np.linalg.norm(a), np.linalg.norm(b)
    if na == 0 or nb == 0:
        return None
    return float(math.atan2(np.linalg.norm(np.cross(a / na, b / nb)), float(np.dot(a / na, b / nb))))


def _end_tangents(record: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    """The curve's tangent directions at its start and end, along the curve.

    From polarcad's control polygon where the curve is clamped (exact directions:
    the first and last non-zero sides; also for positive rational weights),
    else from ``Geom_Curve::D1``.
    """
    from polarcad.occt.step import curve_from_record

    fallback = tuple(np.asarray(record["ends"][end]["derivative"], dtype=float) for end in (0, 1))
    if record["curve"] is None:
        return fallback
    try:
        curve = curve_from_record(record["curve"])
    except PolarcadError:
        return fallback
    if isinstance(curve, BSplineCurve) and not curve.is_clamped:
        return fallback
    points = np.asarray(curve.points, dtype=float)
    sides = np.diff(points, axis=0)
    moving = np.flatnonzero(np.any(sides != 0, axis=1))
    if moving.size == 0:
        return fallback
    return sides[moving[0]], sides[moving[-1]]


def _joins(
    records: list[dict[str, Any]], tolerance: float, angle_tolerance: float, corner_angle: float
) -> tuple[list[JoinReport], list[Finding]]:
    """Group curve ends that share a vertex, or whose vertices of different edges lie within the tolerance; measure C0 and G1."""
    ends = []  # (edge, side, vertex index, vertex point, curve value, outgoing tangent)
    for index, record in enumerate(records):
        tangents = _end_tangents(record)
        for end, side in enumerate(("start", "end")):
            vertex = record["vertices"][end]
            if vertex is None:
                continue
            outgoing = tangents[0] if end == 0 else -tangents[1]
            ends.append(
                (
                    index,
                    side,
                    vertex["index"],
                    np.asarray(vertex["point"], dtype=float),
                    np.asarray(record["ends"][end]["value"], dtype=float),
                    outgoing,
                )
            )
    union = _Union(len(ends))
    by_vertex: dict[int, int] = {}
    cells: dict[tuple[int, ...], list[int]] = {}
    cell = max(tolerance, 1e-300)
    for k, (edge, _, vertex, point, _, _) in enumerate(ends):
        if vertex in by_vertex:
            union.join(k, by_vertex[vertex])
        else:
            by_vertex[vertex] = k
        if not np.isfinite(point).all() or np.abs(point / cell).max() > 2.0**62:
            continue
        key = tuple(int(math.floor(x / cell)) for x in point)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for other in cells.get((key[0] + dx, key[1] + dy, key[2] + dz), ()):
                        if ends[other][0] != edge and np.linalg.norm(ends[other][3] - point) <= tolerance:
                            union.join(k, other)
        cells.setdefault(key, []).append(k)
    groups: dict[int, list[int]] = {}
    for k in range(len(ends)):
        groups.setdefault(union.find(k), []).append(k)
    joins, findings = [], []
    for members in groups.values():
        if len(members) < 2:
            continue
        values = [ends[k][4] for k in members]
        gap = max(float(np.linalg.norm(a - b)) for i, a in enumerate(values) for b in values[i + 1 :])
        angle = None
        if len(members) == 2:
            angle = _angle(ends[members[0]][5], -ends[members[1]][5])
        label = tuple((ends[k][0], ends[k][1]) for k in members)
        joins.append(JoinReport(label, gap, angle))
        names = " and ".join(f"edge {edge} {side}" for edge, side in label[:4]) + (" ..." if len(label) > 4 else "")
        if not gap <= tolerance:
            findings.append(
                Finding(
                    "c0-gap",
                    f"expected the curve ends meeting at a vertex within the tolerance {tolerance:g}, got "
                    f"{gap:.6g} between {names}",
                    edge=label[0][0],
                    value=gap,
                    limit=tolerance,
                )
            )
        if angle is not None and angle_tolerance < angle < corner_angle:
            findings.append(
                Finding(
                    "g1-gap",
                    f"expected a tangent join (a turn <= {angle_tolerance:g} rad) or a corner (>= {corner_angle:g} "
                    f"rad), got a kink of {angle:.3g} rad between {names}",
                    edge=label[0][0],
                    value=angle,
                    limit=angle_tolerance,
                )
            )
    return joins, findings


def _entity_findings(entities: list[dict[str, Any]], labels: list[str] | None) -> list[Finding]:
    findings = []
    for entity in entities:
        name = f"#{labels[entity['number'] - 1]}" if labels else f"number {entity['number']}"
        kind = entity["type"].replace("StepGeom_", "")
        bad = _where_non_finite(entity["points"]) if entity["points"] else []
        if bad:
            findings.append(
                Finding(
                    "non-finite",
                    f"expected finite control points in the {kind}, got NaN or infinite coordinates at "
                    f"index {bad[0]}: {entity['points'][bad[0]]!r}",
                    entity=name,
                )
            )
        if entity["weights"] is not None:
            weights = _finite_array(entity["weights"])
            bad = np.flatnonzero(~(weights > 0)).tolist()
            if bad:
                findings.append(
                    Finding(
                        "weights",
                        f"expected positive finite weights in the {kind}, got {float(weights[bad[0]])!r} at index "
                        f"{bad[0]} (OCCT's reader drops such a curve)",
                        entity=name,
                        value=float(weights[bad[0]]),
                        limit=0.0,
                    )
                )
        if entity["degree"] > MAX_DEGREE:
            findings.append(
                Finding(
                    "degree",
                    f"expected degree at most {MAX_DEGREE} in the {kind}, got {entity['degree']} (OCCT's reader "
                    "drops such a curve)",
                    entity=name,
                    value=float(entity["degree"]),
                    limit=float(MAX_DEGREE),
                )
            )
    return findings


def _message_findings(messages: list[dict[str, Any]], labels: list[str] | None) -> list[Finding]:
    findings = []
    for message in messages:
        # Transfer warnings are mostly healing notes ("Missing seam-edge added"); the one kept says a curve was dropped.
        dropped = (
            [text for text in message["warnings"] if "not mapped" in text] if message["stage"] == "transfer" else []
        )
        texts = message["fails"] + dropped
        if not texts:
            continue
        number = message["number"]
        name = f"#{labels[number - 1]}" if labels and 0 < number <= len(labels) else f"number {number}"
        findings.append(
            Finding(
                "occt-reader",
                f"expected OCCT's reader to {'parse' if message['stage'] == 'load' else 'transfer'} the "
                f"entity, it says: {'; '.join(text.strip() for text in texts)}",
                entity=name,
            )
        )
    return findings


def _progress(items: Iterable[Any], total: int, enabled: bool) -> Iterable[Any]:
    if not enabled or not sys.stderr.isatty():
        return items
    try:
        from tqdm import tqdm
    except ImportError:  # the bar is a courtesy: without tqdm, no bar
        return items
    return tqdm(items, total=total, desc="checking edges", unit="edge", delay=0.5, leave=False, file=sys.stderr)


def _check_tolerance(value: Any, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
        raise InvalidParameterError(f"{name} must be a finite number >= 0, got {value!r}")
    return float(value)


def validate_step(
    path: str | os.PathLike[str],
    *,
    timeout: float | None = None,
    progress: bool = False,
    deviation_limit: float = DEVIATION_LIMIT,
    angle_tolerance: float = ANGULAR_TOLERANCE,
    corner_angle: float = CORNER_ANGLE,
    tolerance: float | None = None,
) -> Report:
    """Check every curve edge and B-spline entity of a STEP file, and its REALs (see the module docstring).

    Parameters
    ----------
    path : str or os.PathLike
        The STEP file.
    timeout : float, optional
        Seconds OCCT's reader may take (default
        :data:`polarcad.occt.step.DEFAULT_TIMEOUT`).
    progress : bool
        Show a progress bar on stderr over the edges when it is a terminal
        (and the run is long enough to notice).
    deviation_limit : float
        The largest acceptable deviation, in units of eps * scale.
    angle_tolerance, corner_angle : float
        A join that turns by an angle strictly between the two (radians) is a G1 gap.
    tolerance : float, optional
        The largest acceptable vertex and C0 gap; default the smaller of the
        file's declared uncertainty and ``Precision::Confusion`` (1e-7), see
        the module docstring.

    Returns
    -------
    Report
        ``report.findings`` (empty when clean), ``report.exit_code`` (0 or 1),
        ``report.to_dict()`` for JSON, ``report.to_text()`` for people.

    Raises
    ------
    StepError
        The file cannot be read (missing, not STEP, truncated, unparsable, a
        reader crash or time-out).

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = pathlib.Path(folder) / "lossy.step"
    ...     _ = path.write_bytes(b"ISO-10303-21;\\nHEADER;\\nENDSEC;\\nDATA;\\n#1=CARTESIAN_POINT('',(0.666666666667,0.,0.));\\nENDSEC;\\nEND-ISO-10303-21;\\n")
    ...     report = validate_step(path)
    >>> report.verdict, [finding.check for finding in report.findings]
    ('findings', ['lossy-reals'])
    """
    from polarcad.occt import step

    if tolerance is not None:
        tolerance = _check_tolerance(tolerance, "tolerance")
    deviation_limit = _check_tolerance(deviation_limit, "deviation_limit")
    angle_tolerance = _check_tolerance(angle_tolerance, "angle_tolerance")
    corner_angle = _check_tolerance(corner_angle, "corner_angle")
    records = step.read_step_records(
        path, samples=True, entities=True, timeout=step.DEFAULT_TIMEOUT if timeout is None else timeout
    )
    target = Path(os.fspath(path))
    try:
        text = target.read_bytes()
    except OSError as error:
        raise StepError(f"cannot read the STEP file {target}: {error.strerror or error}") from None
    declared = _declared_tolerance(text)
    if tolerance is not None:
        source = "given"
    elif declared is None:
        tolerance, source = CONFUSION, "the file declares none: OCCT's Precision::Confusion"
    elif declared <= CONFUSION * (1 + 1e-9):
        tolerance, source = declared, "declared by the file"
    else:
        tolerance, source = CONFUSION, f"OCCT's Precision::Confusion, below the {declared:g} the file declares"
    reals = scan_reals(text)
    labels = _entity_labels(text, records.get("entity_count"))
    findings: list[Finding] = []
    if reals.lossy:
        findings.append(
            Finding(
                "lossy-reals",
                f"expected REALs that round-trip float64 (up to 17 significant digits), got {reals.rounded} of "
                f"{reals.count} with 9 to 15 significant digits that are not exact binary values and none with 16 "
                f"or more: the exporter rounded them (e.g. {', '.join(reals.examples[:3])})",
                value=float(reals.rounded),
            )
        )
    if reals.non_finite:
        findings.append(
            Finding(
                "non-finite",
                f"expected numbers, got {reals.non_finite} NAN or INF tokens where REALs belong",
                value=float(reals.non_finite),
            )
        )
    edge_reports = []
    edges = records["edges"]
    for index, record in enumerate(_progress(edges, len(edges), progress)):
        findings += _data_findings(index, record)
        if record["error"] is not None:
            findings.append(
                Finding("unreadable", f"polarcad cannot make this {record['type']}: {record['error'][1]}", edge=index)
            )
        try:
            deviation, count = _deviation(record)
        except PolarcadError as error:
            deviation, count = math.nan, 0
            findings.append(
                Finding("unreadable", f"polarcad cannot evaluate this {record['type']}: {error}", edge=index)
            )
        degree = _degree_of(record)
        if deviation is not None and not deviation <= deviation_limit:
            findings.append(
                Finding(
                    "deviation",
                    f"expected polarcad's curve within {deviation_limit:g} eps*scale of OCCT's Geom value, got "
                    f"{deviation:.4g} eps*scale",
                    edge=index,
                    value=deviation,
                    limit=deviation_limit,
                )
            )
        gaps, tolerances, gap_findings = _vertex_gaps(index, record, tolerance)
        findings += gap_findings
        edge_reports.append(
            EdgeReport(
                index=index,
                occt_type=record["type"],
                kind=_KINDS.get(record["type"], record["type"]),
                degree=degree,
                rational=_rational_of(record),
                range=tuple(record["range"]),
                deviation=deviation,
                samples=count,
                vertex_gaps=tuple(gaps),
                vertex_tolerances=tuple(tolerances),
            )
        )
    joins, join_findings = _joins(edges, tolerance, angle_tolerance, corner_angle)
    findings += join_findings
    entities = records["entities"] or []
    findings += _entity_findings(entities, labels)
    findings += _message_findings(records["messages"], labels)
    return Report(
        path=str(target),
        occt=records["occt"],
        tolerance=tolerance,
        tolerance_source=source,
        edges=tuple(edge_reports),
        joins=tuple(joins),
        reals=reals,
        findings=tuple(findings),
        skipped_edges=records["skipped"],
        entities=len(entities),
    )


def validate_shape(items: Any, **options: Any) -> Report:
    """Check what polarcad writes for ``items``: a lossless temporary STEP file, validated (see :func:`validate_step`).

    ``items`` are whatever :func:`polarcad.export_step` takes (curves, build123d
    or CadQuery shapes, TopoDS_Shapes); ``options`` are those of
    :func:`validate_step`. The checks see the shape as a STEP reader does.

    Examples
    --------
    >>> import polarcad
    >>> validate_shape(polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0 / 3.0], [2.0, 0.0]])).verdict
    'clean'
    """
    from polarcad.occt import export_step

    with tempfile.TemporaryDirectory(prefix="polarcad-validate-") as folder:
        report = validate_step(export_step(items, Path(folder) / "shape.step"), **options)
    return dataclasses.replace(report, path="(shape, as polarcad writes it)")
