"""Vertex gaps: how far each vertex of an edge lies from its curve's end (OCCT's ``Value`` there)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from polarcad.tools.validate.report import Finding

if TYPE_CHECKING:
    from polarcad.occt.step.records import EdgeRecord, EndRecord, VertexRecord

__all__ = ["vertex_gaps"]

SIDES = ("start", "end")
"""The names of an edge's two ends, first and last parameter."""


def _gap_finding(index: int, side: str, end: EndRecord, vertex: VertexRecord, gap: float, tolerance: float) -> Finding:
    return Finding(
        "vertex-gap",
        f"expected the {side} vertex within the tolerance {tolerance:g} of the curve's {side} "
        f"(parameter {end['parameter']!r}), got a gap of {gap:.6g} "
        f"(OCCT's reader set the vertex tolerance to {vertex['tolerance']:.6g})",
        edge=index,
        value=gap,
        limit=tolerance,
    )


def vertex_gaps(index: int, record: EdgeRecord, tolerance: float) -> tuple[list[float | None], list[float | None], list[Finding]]:
    """The gaps and OCCT's tolerances of an edge's two vertices (None: no vertex), and the ``vertex-gap`` findings.

    A curve end that is not finite has no gap finding: it is reported as ``non-finite``.

    Parameters
    ----------
    index : int
        The edge's number.
    record : EdgeRecord
        The edge as :func:`polarcad.occt.step.read_step_records` reads it.
    tolerance : float
        The largest acceptable gap.

    Returns
    -------
    tuple of (list, list, list of Finding)
        The two gaps, the two vertex tolerances, the findings.

    Examples
    --------
    >>> ends = [{"parameter": 0.0, "value": [0.0, 0.0, 0.0]}, {"parameter": 1.0, "value": [1.0, 0.0, 0.0]}]
    >>> vertices = [{"point": [0.0, 0.0, 0.0], "tolerance": 1e-7}, {"point": [1.0, 1e-4, 0.0], "tolerance": 2e-4}]
    >>> gaps, tolerances, findings = vertex_gaps(5, {"ends": ends, "vertices": vertices}, 1e-7)
    >>> gaps[0], round(gaps[1], 12), tolerances, [(finding.check, finding.edge) for finding in findings]
    (0.0, 0.0001, [1e-07, 0.0002], [('vertex-gap', 5)])
    """
    gaps: list[float | None] = []
    tolerances: list[float | None] = []
    findings = []
    for end, vertex, side in zip(record["ends"], record["vertices"], SIDES, strict=True):
        if vertex is None:
            gaps.append(None)
            tolerances.append(None)
            continue
        value = np.asarray(end["value"], dtype=float)
        with np.errstate(invalid="ignore", over="ignore"):  # a NaN or infinite probe: a gap of NaN, reported elsewhere
            gap = float(np.linalg.norm(np.asarray(vertex["point"], dtype=float) - value))
        gaps.append(gap)
        tolerances.append(vertex["tolerance"])
        if np.isfinite(value).all() and not gap <= tolerance:
            findings.append(_gap_finding(index, side, end, vertex, gap, tolerance))
    return gaps, tolerances, findings
