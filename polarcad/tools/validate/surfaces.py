"""Faces and their surfaces: B-spline / Bezier surface data (NaN, weights, degree, knots) and boundary edges against the surface.

Three sources, as for curves:

* the faces' surfaces as OCCT holds them (``records["faces"]``'s ``raw``, :mod:`polarcad.occt.step.surfaces`):
  NaN or infinite poles, weights or knots, weights that are not positive, a degree above 25 -- a finding per
  face naming the face (OCCT's face order, as :func:`polarcad.import_step` lists ``.surfaces``) and the first
  index ``(i, j)``;
* the file's B-spline surface entities as parsed, before any transfer (``records["surface_entities"]``): OCCT's
  reader drops a surface with a weight that is not positive or a degree above 25 (its face is then missing),
  so these are named by entity, with the index ``(i, j)``;
* the file's text: a ``NAN`` or ``INF`` token in a control point of a ``B_SPLINE_SURFACE`` (OCCT's parser
  reads it as another number, so neither of the above sees it) -- named by entity and ``(i, j)``.

The boundary check (``face-boundary``): every boundary edge of every face with a 3-d curve, its 3-d curve
C(t) against the surface on its p-curve S(p(t)) at 11 evenly spaced parameters
(:func:`polarcad.occt.step.surfaces.boundary_records`). Where that parametric distance exceeds the limit,
the distance of each S(p(t)) from the 3-d curve is measured instead (the geometric gap: a p-curve
parametrized unlike its 3-d curve is not off its face; the child measures it past the edge's
tolerance). The limit is the edge's own tolerance (OCCT's, as the reader made it) plus the
file's declared uncertainty (the gap tolerance of :mod:`polarcad.tools.validate`): an error past it,
naming the face, the edge (its number among the curve edges) and the gap. STEP holds no edge
tolerance: OCCT's reader starts from the declared uncertainty and enlarges an edge's tolerance
until it covers the edge's gap (measured: an inner pole of a boundary curve moved by 10 gives a gap
of 4.4 and a tolerance of 4.43), so a gap past the declared uncertainty but within the enlarged
tolerance is reported as *info* (what the reader healed over), not an error. On the corpus (19
files) the errors are those the reader did not heal over: soliddesigner_k1.stp's circle edges on
spheres, whose p-curves lie up to 1.2e-5 (11 samples; 1.6e-4 at 101) off the circles against a
declared 1e-6 and an edge tolerance of 1e-7, and freecad_occt77_we_pd.stp (7.2e-3 against 5e-4 +
5.9e-3).
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from polarcad.occt.step.tokens import entity_name
from polarcad.tools.validate.report import Finding

if TYPE_CHECKING:
    from polarcad.occt.step.records import FaceRecord, RawSurface

__all__ = ["raw_findings", "face_findings", "surface_entity_findings", "text_findings", "boundary_limit", "boundary_findings"]

_GRID = re.compile(
    rb"B_SPLINE_SURFACE(?:_WITH_KNOTS)?\s*\(\s*(?:'(?:[^']|'')*'\s*,\s*)?\d+\s*,\s*\d+\s*,\s*\(((?:\s*\([^()]*\)\s*,?)+)\)", re.I
)
_ROW = re.compile(rb"\(([^()]*)\)")
_NOT_FINITE = re.compile(rb"(?<![\w.'])[+-]?(?:NAN|INF(?:INITY)?)(?![\w])", re.I)


def _first_bad(mask: np.ndarray) -> tuple[int, tuple[int, int]] | None:
    bad = np.argwhere(mask)
    return None if not len(bad) else (len(bad), (int(bad[0][0]), int(bad[0][1])))


def raw_findings(where: str, raw: RawSurface, name: str | None = None) -> list[Finding]:
    """The ``non-finite``, ``weights`` and ``degree`` findings of one surface's poles, weights, knots and degrees.

    ``where`` starts each message (``"face 3"``); ``name`` is the entity the findings name, if any.

    >>> raw = {"u_degree": 26, "v_degree": 1, "poles": [[[0.0] * 3] * 2] * 27, "weights": [[1.0, 1.0]] * 26 + [[1.0, -2.0]],
    ...        "u_knots": [0.0, 1.0], "v_knots": [0.0, float("inf")]}
    >>> [(finding.check, finding.value) for finding in raw_findings("face 0", raw)]
    [('non-finite', None), ('weights', -2.0), ('degree', 26.0)]
    """
    from polarcad.occt.helpers import MAX_DEGREE

    findings = []
    poles = np.array(raw["poles"], dtype=float).reshape(len(raw["poles"]), -1, 3)
    bad = _first_bad(~np.isfinite(poles).all(axis=2))
    if bad is not None:
        count, (i, j) = bad
        message = (f"{where}: expected finite control points, got {count} with NaN or infinite coordinates, the first at "
                   f"index ({i}, {j}): ({', '.join(repr(x) for x in poles[i, j].tolist())})")  # fmt: skip
        findings.append(Finding("non-finite", message, entity=name))
    for direction in ("u", "v"):
        knots = raw.get(f"{direction}_knots")
        if knots is not None and not np.isfinite(np.asarray(knots, dtype=float)).all():
            findings.append(Finding("non-finite", f"{where}: expected finite {direction} knots, got {knots!r}", entity=name))
    if raw["weights"] is not None:
        findings += _weight_findings(where, np.array(raw["weights"], dtype=float), name)
    for direction in ("u", "v"):
        degree = int(raw[f"{direction}_degree"])  # type: ignore[literal-required]
        if degree > MAX_DEGREE:
            message = f"{where}: expected degree at most {MAX_DEGREE} in {direction} (OCCT's limit), got {degree}"
            findings.append(Finding("degree", message, entity=name, value=float(degree), limit=float(MAX_DEGREE)))
    return findings


def _weight_findings(where: str, weights: np.ndarray, name: str | None) -> list[Finding]:
    bad = _first_bad(~np.isfinite(weights))
    if bad is not None:
        i, j = bad[1]
        return [Finding("non-finite", f"{where}: expected finite weights, got {weights[i, j]!r} at index ({i}, {j})", entity=name)]
    bad = _first_bad(~(weights > 0))
    if bad is None:
        return []
    i, j = bad[1]
    value = float(weights[i, j])
    message = f"{where}: expected positive weights, got {value!r} at index ({i}, {j}) ({bad[0]} not positive)"
    return [Finding("weights", message, entity=name, value=value, limit=0.0)]


def face_findings(faces: Sequence[FaceRecord]) -> list[Finding]:
    """The data findings of every face's B-spline or Bezier surface as OCCT holds it (:func:`raw_findings`).

    >>> raw = {"u_degree": 1, "v_degree": 1, "poles": [[[0.0] * 3] * 2] * 2, "weights": [[1.0, 0.0], [1.0, 1.0]],
    ...        "u_knots": None, "v_knots": None}
    >>> [finding.message for finding in face_findings([{"raw": raw}])]
    ['face 0: expected positive weights, got 0.0 at index (0, 1) (1 not positive)']
    """
    findings = []
    for index, face in enumerate(faces):
        if face["raw"] is not None:
            findings += raw_findings(f"face {index}", face["raw"])
    return findings


def surface_entity_findings(entities: Sequence[Mapping[str, Any]], labels: Sequence[str] | None) -> list[Finding]:
    """The findings of the file's B-spline surface entities as parsed: missing points, weights, degrees.

    >>> entity = {"number": 4, "type": "StepGeom_BSplineSurfaceWithKnots", "degrees": [1, 27],
    ...           "points": [[[0.0, 0.0, 0.0], None]], "weights": [[1.0, -1.0]]}
    >>> [(finding.check, finding.entity) for finding in surface_entity_findings([entity], ["1", "2", "3", "9"])]
    [('unreadable', '#9'), ('weights', '#9'), ('degree', '#9')]
    """
    from polarcad.occt.helpers import MAX_DEGREE

    findings = []
    for entity in entities:
        name = entity_name(entity["number"], labels)
        kind = str(entity["type"]).replace("StepGeom_", "")
        missing = [(i, j) for i, row in enumerate(entity["points"]) for j, point in enumerate(row) if point is None]
        if missing:
            message = f"expected a CARTESIAN_POINT for every control point of the {kind}, got none at index {missing[0]}"
            findings.append(Finding("unreadable", message, entity=name))
        if entity["weights"] is not None:
            findings += _weight_findings(f"the {kind} (OCCT's reader drops such a surface)", np.array(entity["weights"], dtype=float), name)
        for direction, degree in zip("uv", entity["degrees"], strict=True):
            if degree > MAX_DEGREE:
                message = f"expected degree at most {MAX_DEGREE} in {direction} in the {kind}, got {degree} (OCCT's reader drops it)"
                findings.append(Finding("degree", message, entity=name, value=float(degree), limit=float(MAX_DEGREE)))
    return findings


def text_findings(instances: Mapping[int, bytes]) -> list[Finding]:
    """A ``NAN`` or ``INF`` token in a control point of a ``B_SPLINE_SURFACE``: named by entity and index ``(i, j)``.

    >>> surface = b"B_SPLINE_SURFACE_WITH_KNOTS('',1,1,((#2,#3),(#2,#4)),.UNSPECIFIED.,.F.,.F.,.F.,(2,2),(2,2),(0.,1.),(0.,1.),"
    >>> instances = {1: surface + b".UNSPECIFIED.)", 2: b"CARTESIAN_POINT('',(0.,0.,0.))", 3: b"CARTESIAN_POINT('',(0.,1.,0.))",
    ...              4: b"CARTESIAN_POINT('',(1.,NAN,0.))"}
    >>> [(finding.check, finding.entity, finding.message[-27:]) for finding in text_findings(instances)]
    [('non-finite', '#1', "index (1, 1): '(1.,NAN,0.)'")]
    """
    findings = []
    for label, body in instances.items():
        grid = _GRID.search(body) if b"B_SPLINE_SURFACE" in body.upper() else None
        if grid is None:
            continue
        for i, row in enumerate(_ROW.findall(grid.group(1))):
            for j, reference in enumerate(re.findall(rb"#(\d+)", row)):
                point = instances.get(int(reference), b"")
                if _NOT_FINITE.search(point):
                    coordinates = point[point.find(b"(", point.find(b",")) :].rstrip(b")").decode(errors="replace") + ")"
                    message = f"expected finite control points, got a NAN or INF token at index ({i}, {j}): {coordinates!r}"
                    findings.append(Finding("non-finite", message, entity=f"#{label}"))
    return findings


def boundary_limit(edge_tolerance: float, tolerance: float) -> float:
    """The largest acceptable gap between a boundary edge and its face: the edge's tolerance plus the declared one.

    >>> boundary_limit(1e-7, 1e-6)
    1.1e-06
    """
    return edge_tolerance + tolerance


def boundary_findings(faces: Sequence[FaceRecord], tolerance: float) -> tuple[float, list[Finding]]:
    """The largest boundary gap of the file's faces and the ``face-boundary`` findings (see the module docstring).

    An error past :func:`boundary_limit`; info past the declared ``tolerance`` alone, within the edge's tolerance
    (OCCT's reader enlarged the edge's tolerance to cover the gap: STEP holds no edge tolerance).

    >>> record = {"edge": 2, "gap": 3e-3, "at": 0.5, "samples": 11, "tolerance": 1e-7, "geometric": 3e-3}
    >>> healed = {**record, "tolerance": 4e-3}
    >>> largest, findings = boundary_findings([{"boundary": [record, healed]}], 1e-6)
    >>> largest, [(finding.check, finding.edge, finding.value, finding.severity) for finding in findings]
    (0.003, [('face-boundary', 2, 0.003, 'error'), ('face-boundary', 2, 0.003, 'info')])
    """
    largest, findings = 0.0, []
    for index, face in enumerate(faces):
        for record in face["boundary"]:
            limit = boundary_limit(record["tolerance"], tolerance)
            gap = float(record["geometric"])
            if math.isfinite(gap):
                largest = max(largest, gap)
            if not gap <= limit:
                got = f"{gap:.4g}" if math.isfinite(gap) else "a distance OCCT could not evaluate"
                message = (f"face {index}: expected its boundary edge's 3-d curve within {limit:.4g} of the surface on "
                           f"its p-curve (edge tolerance {record['tolerance']:.3g} + declared {tolerance:.3g}), got {got}")  # fmt: skip
                findings.append(Finding("face-boundary", message, edge=record["edge"], value=gap, limit=limit))
            elif gap > tolerance:
                message = (f"face {index}: its boundary edge's 3-d curve lies {gap:.4g} from the surface on its p-curve, more "
                           f"than the declared {tolerance:.3g}: OCCT's reader enlarged the edge's tolerance to "
                           f"{record['tolerance']:.3g} to cover it")  # fmt: skip
                findings.append(Finding("face-boundary", message, edge=record["edge"], value=gap, limit=tolerance, severity="info"))
    return largest, findings
