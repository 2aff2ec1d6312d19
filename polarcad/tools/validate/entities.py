"""The file's B-spline entities as parsed (before OCCT drops what it cannot hold), and what OCCT's reader reported.

An entity is named by its ``#N`` label when the file's labels line up with
OCCT's model (:func:`polarcad.tools.validate.reals.entity_labels`), else by
OCCT's entity number.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from polarcad.tools.validate.edges import as_floats, where_non_finite
from polarcad.tools.validate.report import Finding

if TYPE_CHECKING:
    from polarcad.occt.step.records import EntityRecord, MessageRecord

__all__ = ["NON_GEOMETRIC", "entity_name", "is_geometric", "entity_findings", "message_findings"]

NON_GEOMETRIC = (
    "STYLE", "COLOUR", "COLOR", "FONT", "TEXT", "PRESENTATION", "DRAUGHTING", "ANNOTATION", "DIMENSION",
    "TOLERANCE", "DATUM", "PROPERTY", "LAYER", "INVISIBILITY", "CAMERA", "VIEW", "PRODUCT", "APPROVAL",
    "PERSON", "ORGANIZATION", "DATE", "DOCUMENT", "SECURITY", "CLASSIFICATION", "DESCRIPTIVE", "ATTRIBUTE",
    "SHAPE_ASPECT", "FILL_AREA", "SYMBOL", "MARKER", "PRE_DEFINED", "MEASURE_REPRESENTATION_ITEM", "GROUP",
)  # fmt: skip
"""Words in an entity's type that mark it as no geometry: styles, fonts, presentation, PMI, product data."""
_SAID = ("FONT", "STYLE", "COLOUR", "COLOR", "PRESENTATION", "LAYER")
"""Words in the reader's message (the parameter it names) that mark it as about no geometry."""


def entity_name(number: int, labels: Sequence[str] | None) -> str:
    """``#label`` of OCCT's entity ``number`` (1-based), or ``number N`` without labels for it.

    >>> entity_name(2, ["10", "12"]), entity_name(3, ["10", "12"]), entity_name(2, None)
    ('#12', 'number 3', 'number 2')
    """
    return f"#{labels[number - 1]}" if labels and 0 < number <= len(labels) else f"number {number}"


def _entity_checks(entity: EntityRecord, name: str) -> list[Finding]:
    """The non-finite, weight and degree findings of one entity."""
    from polarcad.occt.helpers import MAX_DEGREE

    findings = []
    kind = entity["type"].replace("StepGeom_", "")
    bad = where_non_finite(entity["points"]) if entity["points"] else []
    if bad:
        point = entity["points"][bad[0]]
        message = f"expected finite control points in the {kind}, got NaN or infinite coordinates at index {bad[0]}: {point!r}"
        findings.append(Finding("non-finite", message, entity=name))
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


def is_geometric(entity_type: str, said: str = "") -> bool:
    """Whether a reader message is about geometry: neither the entity's type nor the message names a non-geometric thing.

    >>> is_geometric("B_SPLINE_CURVE_WITH_KNOTS"), is_geometric("SURFACE_STYLE_USAGE"), is_geometric("", "Parameter n0.6 (font)")
    (True, False, False)
    """
    kind, text = entity_type.upper(), said.upper()
    return not any(word in kind for word in NON_GEOMETRIC) and not any(word in text for word in _SAID)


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
    for message in messages:
        dropped = [text for text in message["warnings"] if "not mapped" in text] if message["stage"] == "transfer" else []
        texts = message["fails"] + dropped
        if not texts:
            continue
        action = "parse" if message["stage"] == "load" else "transfer"
        said = "; ".join(text.strip() for text in texts)
        name = entity_name(message["number"], labels)
        severity = "warning" if is_geometric((types or {}).get(name, ""), said) else "info"
        text = f"expected OCCT's reader to {action} the entity, it says: {said}"
        findings.append(Finding("occt-reader", text, entity=name, severity=severity))
    return findings
