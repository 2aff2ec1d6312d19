"""The tolerance a STEP file declares for its shapes: representation contexts, their uncertainties and units.

A STEP file states its accuracy per *representation context*: a complex
instance with ``GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#u))`` points to
``#u = UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(value), #unit, ...)``, and
each shape representation (``ADVANCED_BREP_SHAPE_REPRESENTATION``,
``SHAPE_REPRESENTATION``, ``GEOMETRICALLY_BOUNDED_..._SHAPE_REPRESENTATION``,
...) names its context as its last attribute (``context_of_items``). This
module reads that structure from the file's text (no OCCT needed); the choice
among the contexts is described in :mod:`polarcad.tools.validate`.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from polarcad.occt.step.tokens import entity_types, parse_instances  # one tokenizer: the reader's

__all__ = ["ContextTolerance", "parse_instances", "entity_types", "unit_mm", "context_tolerances", "choose_tolerance", "DEFAULT_RELATIVE"]

DEFAULT_RELATIVE = 1e-6
"""Without a declared uncertainty, the tolerance is this fraction of the model size (the diagonal of the points' box)."""

_NAME = re.compile(rb"([A-Za-z_][A-Za-z0-9_]*)\s*\(")
_REF = re.compile(rb"#(\d+)")
_NUMBER = rb"([+-]?\d+\.?\d*(?:[eE][+-]?\d+)?)"
_MEASURE = re.compile(rb"UNCERTAINTY_MEASURE_WITH_UNIT\s*\(\s*(?:LENGTH_MEASURE\s*\(\s*)?" + _NUMBER + rb"\s*\)?\s*,\s*#(\d+)", re.I)
_UNCERTAINTY_CONTEXT = re.compile(rb"GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT\s*\(\s*\(([^)]*)\)", re.I)
_SI = re.compile(rb"SI_UNIT\s*\(\s*(\$|\.\w+\.)\s*,\s*\.METRE\.\s*\)", re.I)
_CONVERSION = re.compile(rb"CONVERSION_BASED_UNIT\s*\([^,]*,\s*#(\d+)", re.I)
_CONVERSION_VALUE = re.compile(rb"MEASURE_WITH_UNIT\s*\(\s*(?:\w+\s*\(\s*)?" + _NUMBER + rb"\s*\)?\s*,\s*#(\d+)", re.I)
_PREFIX_MM = {
    b"$": 1e3, b".KILO.": 1e6, b".HECTO.": 1e5, b".DECA.": 1e4, b".DECI.": 1e2,
    b".CENTI.": 10.0, b".MILLI.": 1.0, b".MICRO.": 1e-3, b".NANO.": 1e-6,
}  # fmt: skip
_PLACEMENTS = frozenset({b"AXIS2_PLACEMENT_3D", b"AXIS2_PLACEMENT_2D", b"AXIS1_PLACEMENT", b"MAPPED_ITEM"})
"""Items of a shape representation that are no geometry of their own (an assembly's placements, instances)."""


@dataclass(frozen=True)
class ContextTolerance:
    """The declared uncertainty of one representation context that holds geometry, in the reader's unit."""

    context: str
    """The context's ``#N`` label."""
    value: float
    representations: int
    """How many shape representations with geometry use this context."""


def _types(body: bytes) -> list[bytes]:
    return [name.upper() for name in _NAME.findall(body)]


def unit_mm(label: int, instances: dict[int, bytes], depth: int = 0) -> float | None:
    """Millimetres per the length unit ``#label`` (an ``SI_UNIT`` of metres or a ``CONVERSION_BASED_UNIT``), None if unknown.

    Examples
    --------
    >>> instances = {1: b"(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.CENTI.,.METRE.))"}
    >>> instances[2] = b"LENGTH_MEASURE_WITH_UNIT(LENGTH_MEASURE(25.4),#3)"
    >>> instances[3] = b"(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.))"
    >>> instances[4] = b"(CONVERSION_BASED_UNIT('INCH',#2) LENGTH_UNIT() NAMED_UNIT(#9))"
    >>> unit_mm(1, instances), unit_mm(4, instances), unit_mm(5, instances)
    (10.0, 25.4, None)
    """
    body = instances.get(label)
    if body is None or depth > 8:
        return None
    si = _SI.search(body)
    if si is not None:
        return _PREFIX_MM.get(si.group(1).upper())
    conversion = _CONVERSION.search(body)
    measure = _CONVERSION_VALUE.search(instances.get(int(conversion.group(1)), b"")) if conversion else None
    if measure is None:
        return None
    base = unit_mm(int(measure.group(2)), instances, depth + 1)
    return None if base is None else float(measure.group(1)) * base


def _uncertainty(label: int, instances: dict[int, bytes], reader_mm: float | None) -> float | None:
    """The length value of ``UNCERTAINTY_MEASURE_WITH_UNIT`` ``#label`` in the reader's unit (None: not a positive length)."""
    match = _MEASURE.search(instances.get(label, b""))
    if match is None:
        return None
    value = float(match.group(1))
    if not (math.isfinite(value) and value > 0):
        return None
    own = unit_mm(int(match.group(2)), instances)
    if own is None or reader_mm is None:
        return value
    return value * own / reader_mm


def _geometric_contexts(instances: dict[int, bytes]) -> dict[int, int]:
    """Context label -> how many shape representations with geometry (an item other than a placement) name it."""
    counts: dict[int, int] = {}
    for body in instances.values():
        names = _types(body)
        if len(names) < 1 or not names[0].endswith(b"SHAPE_REPRESENTATION") or body.startswith(b"("):
            continue
        refs = [int(ref) for ref in _REF.findall(body)]
        if len(refs) < 2:
            continue
        items = [(_types(instances.get(ref, b"")) or [b""])[0] for ref in refs[:-1]]
        if any(item not in _PLACEMENTS for item in items):
            counts[refs[-1]] = counts.get(refs[-1], 0) + 1
    return counts


def context_tolerances(instances: dict[int, bytes], reader_mm: float | None = None) -> tuple[list[ContextTolerance], list[float]]:
    r"""The declared uncertainty of each representation context that holds geometry, and every declared length uncertainty.

    Parameters
    ----------
    instances : dict of int to bytes
        The file's instances (:func:`parse_instances`).
    reader_mm : float, optional
        Millimetres per the unit the reader gives numbers in (polarcad's reader:
        the file's one length unit; OCCT's millimetres when the file has
        several); None: the uncertainties are taken as written.

    Returns
    -------
    tuple of (list of ContextTolerance, list of float)
        The geometric contexts with a length uncertainty, by label; all positive
        length uncertainties of the file, in the reader's unit.

    Examples
    --------
    >>> text = (b"DATA;\n#1=(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT($,.METRE.));\n"
    ...     b"#2=UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-06),#1,'distance_accuracy_value','');\n"
    ...     b"#3=(GEOMETRIC_REPRESENTATION_CONTEXT(3) GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((#2)) "
    ...     b"GLOBAL_UNIT_ASSIGNED_CONTEXT((#1)) REPRESENTATION_CONTEXT('',''));\n"
    ...     b"#4=ADVANCED_BREP_SHAPE_REPRESENTATION('',(#5),#3);\n#5=MANIFOLD_SOLID_BREP('',#6);\nENDSEC;")
    >>> context_tolerances(parse_instances(text), reader_mm=1000.0)
    ([ContextTolerance(context='#3', value=1e-06, representations=1)], [1e-06])
    >>> context_tolerances(parse_instances(text), reader_mm=1.0)[0][0].value
    0.001
    """
    declared = [value for label, body in instances.items() if b"UNCERTAINTY_MEASURE_WITH_UNIT" in body.upper()
                if (value := _uncertainty(label, instances, reader_mm)) is not None]  # fmt: skip
    found = []
    for label, count in sorted(_geometric_contexts(instances).items()):
        match = _UNCERTAINTY_CONTEXT.search(instances.get(label, b""))
        values = [] if match is None else [_uncertainty(int(ref), instances, reader_mm) for ref in _REF.findall(match.group(1))]
        lengths = [value for value in values if value is not None]
        if lengths:
            found.append(ContextTolerance(f"#{label}", max(lengths), count))
    return found, declared


def choose_tolerance(given: float | None, contexts: list[ContextTolerance], declared: list[float], size: float) -> tuple[float, str]:
    """The tolerance of the gap checks and where it comes from (the table of :mod:`polarcad.tools.validate`).

    Parameters
    ----------
    given : float, optional
        The caller's tolerance (``--tolerance``); it wins when given.
    contexts : list of ContextTolerance
        The geometric contexts' uncertainties (:func:`context_tolerances`).
    declared : list of float
        Every declared length uncertainty (used when no shape representation names a context).
    size : float
        The model size, for the default :data:`DEFAULT_RELATIVE` * size.

    Returns
    -------
    tuple of (float, str)
        The tolerance and the reason, as the report prints it.

    Examples
    --------
    >>> choose_tolerance(None, [ContextTolerance("#3", 0.01, 2)], [0.01], 100.0)
    (0.01, 'declared by the context #3 of the shapes')
    >>> choose_tolerance(None, [ContextTolerance("#3", 1e-6, 1), ContextTolerance("#9", 1e-5, 1)], [1e-6, 1e-5], 100.0)[1]
    'the largest declared by the 2 contexts that hold geometry (#3: 1e-06, #9: 1e-05): edges are not mapped to their context'
    >>> choose_tolerance(None, [], [], 250.0)
    (0.00025, 'the file declares none: 1e-06 of the model size 250')
    >>> choose_tolerance(2e-3, [], [], 250.0)
    (0.002, 'given')
    """
    if given is not None:
        return given, "given"
    values = sorted({context.value for context in contexts})
    if len(values) == 1:
        return values[0], f"declared by the context {', '.join(context.context for context in contexts)} of the shapes"
    if values:
        listing = ", ".join(f"{context.context}: {context.value:g}" for context in contexts)
        reason = f"the largest declared by the {len(contexts)} contexts that hold geometry ({listing})"
        return values[-1], reason + ": edges are not mapped to their context"
    if declared:
        return max(declared), "the largest uncertainty the file declares (no shape representation names a context)"
    tolerance = DEFAULT_RELATIVE * size if size > 0 and math.isfinite(size) else 1e-7
    return tolerance, f"the file declares none: {DEFAULT_RELATIVE:g} of the model size {size:g}"
