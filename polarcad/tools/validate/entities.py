"""The file's B-spline entities as parsed (before OCCT drops what it cannot hold), and what OCCT's reader reported.

An entity is named by its ``#N`` label when the file's labels line up with
OCCT's model (:func:`polarcad.occt.step.tokens.entity_labels`), else by
OCCT's entity number. What counts as skipped, and as geometric, is
:func:`polarcad.occt.step.tokens.skipped_entities`'s: the same rule by which
:func:`polarcad.import_step` refuses a damaged file.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from polarcad.occt.step.tokens import NON_GEOMETRIC, entity_name, is_geometric, skipped_entities
from polarcad.tools.validate.edges import as_floats
from polarcad.tools.validate.report import Finding

if TYPE_CHECKING:
    from polarcad.occt.step.records import EntityRecord, MessageRecord

__all__ = ["NON_GEOMETRIC", "entity_name", "is_geometric", "entity_findings", "message_findings"]
# NON_GEOMETRIC, entity_name, is_geometric: polarcad.occt.step.tokens's (import_step refuses what these call skipped)


def _point_checks(points: Sequence[Sequence[float] | None], kind: str, name: str) -> list[Finding]:
    """The ``unreadable`` (a point missing, or points of two dimensions) and ``non-finite`` findings of the control points."""
    findings = []
    missing = [index for index, point in enumerate(points) if point is None]
    if missing:
        message = (
            f"expected a CARTESIAN_POINT for every control point of the {kind}, got none (an unresolved or ill-typed "
            f"reference) at index {missing[0]}" + (f" and {len(missing) - 1} more" if len(missing) > 1 else "")
        )
        findings.append(Finding("unreadable", message, entity=name))
    sizes = sorted({len(point) for point in points if point is not None})
    if len(sizes) > 1:
        first = next(index for index, point in enumerate(points) if point is not None and len(point) != sizes[-1])
        message = (
            f"expected control points of one dimension in the {kind}, got {sizes} coordinates "
            f"(index {first} has {len(points[first] or [])})"
        )
        findings.append(Finding("unreadable", message, entity=name))
    bad = [index for index, point in enumerate(points) if point is not None and not np.isfinite(as_floats(point)).all()]
    if bad:
        point = points[bad[0]]
        message = f"expected finite control points in the {kind}, got NaN or infinite coordinates at index {bad[0]}: {point!r}"
        findings.append(Finding("non-finite", message, entity=name))
    return findings


def _entity_checks(entity: EntityRecord, name: str) -> list[Finding]:
    """The non-finite, weight and degree findings of one entity."""
    from polarcad.occt.helpers import MAX_DEGREE

    kind = entity["type"].replace("StepGeom_", "")
    findings = _point_checks(entity["points"] or [], kind, name)
    if entity["weights"] is not None:
        weights = as_floats(entity["weights"])
        bad = np.flatnonzero(~(weights > 0)).tolist()
        if bad:
            value = float(weights[bad[0]])
            message = f"expected positive finite weights in the {kind}, got {value!r} at index {bad[0]} (OCCT's reader drops such a curve)"
            findings.append(Finding("weights", message, entity=name, value=value, limit=0.0))
    if entity["degree"] > MAX_DEGREE:
        message = f"expected degree at most {MAX_DEGREE} in the {kind}, got {entity['degree']} (OCCT's reader drops such a curve)"
        findings.append(Finding("degree", message, entity=name, value=float(entity["degree"]), limit=float(MAX_DEGREE)))
    return findings


def entity_findings(entities: Sequence[EntityRecord], labels: Sequence[str] | None) -> list[Finding]:
    """The ``non-finite``, ``weights`` and ``degree`` findings of the file's B-spline curve entities, entity by entity.

    Parameters
    ----------
    entities : sequence of EntityRecord
        The entities as :func:`polarcad.occt.step.read_step_records` parses them (``entities=True``).
    labels : sequence of str, optional
        The file's ``#N`` labels in order (see :func:`entity_name`).

    Returns
    -------
    list of Finding
        Empty when every entity is sound.

    Examples
    --------
    >>> points = [[0.0, 0.0], [1.0, float("nan")]]
    >>> entity = {"number": 1, "type": "StepGeom_BSplineCurveWithKnots", "degree": 1, "points": points, "weights": [1.0, -0.5]}
    >>> [(finding.check, finding.entity, finding.value) for finding in entity_findings([entity], ["7"])]
    [('non-finite', '#7', None), ('weights', '#7', -0.5)]
    """
    findings = []
    for entity in entities:
        findings += _entity_checks(entity, entity_name(entity["number"], labels))
    return findings


def message_findings(
    messages: Sequence[MessageRecord], labels: Sequence[str] | None, types: Mapping[str, str] | None = None
) -> list[Finding]:
    """The ``occt-reader`` findings: every failure OCCT's reader reported, and every entity it dropped in transfer.

    Transfer warnings are mostly healing notes ("Missing seam-edge added"): the one kept says a curve was
    dropped ("not mapped to TopoDS"). A message about a geometric entity is a warning, one about a
    non-geometric entity (:func:`is_geometric`, from ``types``: ``#label`` to the entity's type) is info.

    Examples
    --------
    >>> warnings = ["Missing seam-edge added", "Entity not mapped to TopoDS "]
    >>> messages = [{"number": 2, "stage": "transfer", "fails": [], "warnings": warnings}]
    >>> [(finding.entity, finding.severity, finding.message) for finding in message_findings(messages, ["1", "5"])]
    [('#5', 'warning', "expected OCCT's reader to transfer the entity, it says: Entity not mapped to TopoDS")]
    >>> [finding.severity for finding in message_findings(messages, ["1", "5"], {"#5": "CURVE_STYLE"})]
    ['info']
    """
    findings = []
    for name, action, said, geometric in skipped_entities(messages, labels, types):
        text = f"expected OCCT's reader to {action} the entity, it says: {said}"
        findings.append(Finding("occt-reader", text, entity=name, severity="warning" if geometric else "info"))
    return findings
