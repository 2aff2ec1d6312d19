"""One curve edge: its data as OCCT holds it (NaN, infinities, weights, degree) and polarcad's deviation from OCCT's ``Value``.

The units and the samples of the deviation are described in :mod:`polarcad.tools.validate`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

from polarcad.errors import PolarcadError
from polarcad.tools.validate.gaps import vertex_gaps
from polarcad.tools.validate.report import EdgeReport, Finding

if TYPE_CHECKING:
    from polarcad.occt.step.records import EdgeRecord, RawGeom

__all__ = ["EPS", "DEVIATION_LIMIT", "KINDS", "edge_kind", "as_floats", "where_non_finite", "data_findings", "deviation", "check_edge"]

EPS = 2.0**-52
"""float64 machine epsilon, the deviation's unit (times the scale)."""

DEVIATION_LIMIT = 64.0
"""Largest acceptable deviation of polarcad's curve from OCCT's value, in units of eps * scale."""

KINDS = {
    "Geom_BezierCurve": "Bezier",
    "Geom_BSplineCurve": "B-spline",
    "Geom_Line": "line",
    "Geom_Circle": "circle",
    "Geom_Ellipse": "ellipse",
    "Geom_Parabola": "parabola",
    "Geom_Hyperbola": "hyperbola",
}
"""The report's name of each OCCT curve type (other types are reported by their OCCT name)."""



def edge_kind(record: EdgeRecord) -> str:
    """The report's name of an edge's curve: :data:`KINDS`, and ``"Bezier"`` for a one-span B-spline.

    STEP has no entity OCCT writes a Bezier curve as: a Bezier edge is written
    as a B_SPLINE_CURVE_WITH_KNOTS with two distinct knots (multiplicity d + 1
    each) and read back as a ``Geom_BSplineCurve``. A non-periodic OCCT
    B-spline is clamped, so two distinct knots mean one span: a Bezier curve.

    >>> raw = {"degree": 3, "poles": None, "weights": None, "knots": [0.0, 1.0], "multiplicities": [4, 4], "periodic": False}
    >>> edge_kind({"type": "Geom_BSplineCurve", "raw": raw}), edge_kind({"type": "Geom_Circle", "raw": raw})
    ('Bezier', 'circle')
    """
    raw = record["raw"]
    if record["type"] == "Geom_BSplineCurve" and raw["knots"] is not None and len(raw["knots"]) == 2 and not raw["periodic"]:
        return "Bezier"
    return KINDS.get(record["type"], record["type"])


_AFFINE = ("Geom_BezierCurve", "Geom_Line", "Geom_Parabola")
"""OCCT curve types whose parameter polarcad's piece maps affinely onto [0, 1]."""


def as_floats(values: Any) -> np.ndarray:
    """``values`` as a float array, None as an empty one.

    >>> as_floats(None).shape, as_floats([1, 2]).dtype
    ((0,), dtype('float64'))
    """
    return np.asarray(values if values is not None else [], dtype=float)


def where_non_finite(values: Any) -> list[int]:
    """The indices of the NaN or infinite numbers (of the points with one, for an array of points).

    >>> where_non_finite([[0.0, 1.0], [float("nan"), 0.0]]), where_non_finite([1.0, float("inf")]), where_non_finite(None)
    ([1], [1], [])
    """
    array = as_floats(values)
    if array.ndim == 2:
        return np.flatnonzero(~np.isfinite(array).all(axis=1)).tolist()
    return np.flatnonzero(~np.isfinite(array)).tolist()


def _degree_of(record: EdgeRecord) -> int | None:
    raw = record["raw"]
    if raw["degree"] is not None:
        return int(raw["degree"])
    curve = record["curve"]
    if curve is None:
        return None
    if curve["knots"] is None:
        return len(curve["points"]) - 1
    return len(curve["knots"]) - len(curve["points"]) - 1


def _rational_of(record: EdgeRecord) -> bool | None:
    if record["raw"]["degree"] is not None:
        return record["raw"]["weights"] is not None
    return None if record["curve"] is None else record["curve"]["weights"] is not None


def _non_finite_findings(index: int, raw: RawGeom) -> list[Finding]:
    """NaN or infinite poles, weights or knots of the OCCT curve (OCCT's BRepCheck does not look)."""
    findings = []
    bad = where_non_finite(raw["poles"])
    if bad:
        pole = raw["poles"][bad[0]] if raw["poles"] is not None else []
        findings.append(
            Finding(
                "non-finite",
                f"expected finite control points, got {len(bad)} with NaN or infinite coordinates, the first at index "
                f"{bad[0]}: ({', '.join(repr(x) for x in pole)}) (OCCT's BRepCheck calls this edge valid)",
                edge=index,
            )
        )
    for name, values in (("weights", raw["weights"]), ("knots", raw["knots"])):
        bad = where_non_finite(values)
        if bad and values is not None:
            findings.append(Finding("non-finite", f"expected finite {name}, got {values[bad[0]]!r} at index {bad[0]}", edge=index))
    return findings


def data_findings(index: int, record: EdgeRecord) -> list[Finding]:
    """The ``non-finite``, ``weights`` and ``degree`` findings of a Bezier or B-spline edge's OCCT curve.

    Parameters
    ----------
    index : int
        The edge's number.
    record : EdgeRecord
        The edge as :func:`polarcad.occt.step.read_step_records` reads it (``raw``: OCCT's data).

    Returns
    -------
    list of Finding
        Empty for other curve kinds and for sound data.

    Examples
    --------
    >>> raw = {"degree": 26, "poles": [[0.0, 0.0, 0.0]] * 27, "weights": [1.0] * 26 + [-2.0], "knots": [0.0, 1.0]}
    >>> [(finding.check, finding.value) for finding in data_findings(0, {"raw": raw})]
    [('weights', -2.0), ('degree', 26.0)]
    """
    from polarcad.occt.helpers import MAX_DEGREE

    raw = record["raw"]
    if raw["degree"] is None:
        return []
    findings = _non_finite_findings(index, raw)
    if raw["weights"] is not None:
        weights = as_floats(raw["weights"])
        bad = np.flatnonzero(weights <= 0).tolist()
        if bad:
            value = float(weights[bad[0]])
            message = f"expected positive weights, got {value!r} at index {bad[0]}"
            findings.append(Finding("weights", message, edge=index, value=value, limit=0.0))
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


def _scale(points: np.ndarray, weights: Any) -> float:
    """The largest control point coordinate, times max w / min w for a rational curve."""
    scale = float(np.max(np.abs(points))) if points.size else 0.0
    if weights is not None:
        magnitudes = np.abs(np.asarray(weights, dtype=float))
        scale *= float(magnitudes.max() / magnitudes.min())
    return scale


def deviation(record: EdgeRecord) -> tuple[float | None, int]:
    """Worst deviation of polarcad's curve from OCCT's ``Geom_Curve::Value`` at the samples, in units of eps * scale.

    Parameters
    ----------
    record : EdgeRecord
        The edge as :func:`polarcad.occt.step.read_step_records` reads it with ``samples=True``.

    Returns
    -------
    tuple of (float or None, int)
        The deviation (None: no curve or no samples; NaN: a sample is not finite) and the number of samples.

    Raises
    ------
    PolarcadError
        polarcad cannot make or evaluate the record's curve.

    Examples
    --------
    >>> samples = [(s, s, [s, 0.0, 0.0], [1.0, 0.0, 0.0]) for s in (0.0, 0.5, 1.0)]
    >>> line = {"kind": "bezier", "points": [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], "weights": None, "knots": None}
    >>> deviation({"type": "Geom_Line", "range": [0.0, 1.0], "curve": line, "samples": samples})
    (0.0, 3)
    """
    from polarcad.occt.step import curve_from_record

    if record["curve"] is None or not record["samples"]:
        return None, 0
    curve = curve_from_record(record["curve"])
    samples = record["samples"]
    s = np.array([sample[0] for sample in samples])
    occt = np.array([sample[2] for sample in samples], dtype=float)
    derivative = np.array([sample[3] for sample in samples], dtype=float)
    ours = curve.evaluate(s)
    scale = _scale(np.asarray(curve.points, dtype=float), curve.weights)
    first, last = record["range"]
    parameter_scale = abs(first) + abs(last) if record["type"] in _AFFINE else 0.0
    bound = EPS * (scale + np.linalg.norm(derivative, axis=1) * parameter_scale)
    bound = np.maximum(bound, np.finfo(float).tiny)
    difference = np.max(np.abs(ours - occt), axis=1)
    with np.errstate(invalid="ignore"):
        ratios = difference / bound
    if not np.isfinite(ratios).all():
        return math.nan, len(samples)
    return float(ratios.max()), len(samples)


def _measured_deviation(index: int, record: EdgeRecord, limit: float) -> tuple[float | None, int, list[Finding]]:
    """The deviation, its sample count and its findings (``unreadable`` when polarcad cannot evaluate the curve)."""
    try:
        value, count = deviation(record)
    except PolarcadError as error:
        return math.nan, 0, [Finding("unreadable", f"polarcad cannot evaluate this {record['type']}: {error}", edge=index)]
    if value is not None and not value <= limit:
        message = f"expected polarcad's curve within {limit:g} eps*scale of OCCT's Geom value, got {value:.4g} eps*scale"
        return value, count, [Finding("deviation", message, edge=index, value=value, limit=limit)]
    return value, count, []


def check_edge(index: int, record: EdgeRecord, tolerance: float, deviation_limit: float) -> tuple[EdgeReport, list[Finding]]:
    """Every check of one edge: its data, polarcad's reading of it, the deviation, the vertex gaps.

    Parameters
    ----------
    index : int
        The edge's number.
    record : EdgeRecord
        The edge as :func:`polarcad.occt.step.read_step_records` reads it with ``samples=True``.
    tolerance : float
        The largest acceptable vertex gap.
    deviation_limit : float
        The largest acceptable deviation, in units of eps * scale.

    Returns
    -------
    tuple of (EdgeReport, list of Finding)
        The measurements and the findings, in the order the report lists them.

    Examples
    --------
    >>> line = {"kind": "bezier", "points": [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]], "weights": None, "knots": None}
    >>> ends = [{"parameter": u, "value": [u, 0.0, 0.0], "derivative": [1.0, 0.0, 0.0]} for u in (0.0, 1.0)]
    >>> raw = {"degree": None, "poles": None, "weights": None, "knots": None}
    >>> record = {"type": "Geom_Line", "range": [0.0, 1.0], "raw": raw, "curve": line, "error": None}
    >>> record.update(vertices=[None, None], ends=ends, samples=[])
    >>> report, findings = check_edge(0, record, 1e-7, 64.0)
    >>> report.kind, report.degree, report.deviation, findings
    ('line', 1, None, [])
    """
    findings = data_findings(index, record)
    if record["error"] is not None:
        findings.append(Finding("unreadable", f"polarcad cannot make this {record['type']}: {record['error'][1]}", edge=index))
    value, count, deviation_findings = _measured_deviation(index, record, deviation_limit)
    findings += deviation_findings
    gaps, tolerances, gap_findings = vertex_gaps(index, record, tolerance)
    findings += gap_findings
    report = EdgeReport(
        index=index,
        occt_type=record["type"],
        kind=edge_kind(record),
        degree=_degree_of(record),
        rational=_rational_of(record),
        range=(record["range"][0], record["range"][1]),
        deviation=value,
        samples=count,
        vertex_gaps=(gaps[0], gaps[1]),
        vertex_tolerances=(tolerances[0], tolerances[1]),
    )
    return report, findings
