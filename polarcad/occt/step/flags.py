r"""The ``closed_curve`` flag of the loose B-spline curves polarcad writes: ``.F.``, so that they read back as written.

OCCT's writer sets a B-spline's ``closed_curve`` to ``.T.`` when its ends
coincide, and OCCT's reader then makes such a curve *periodic*
(``Geom_BSplineCurve::SetPeriodic``: the last pole dropped, the knots
re-laid). Unperiodized again, the curve is no longer the one written: a
``-0.0`` coordinate comes back as ``0.0``, extreme weights as ``-inf`` or not
at all (issue 14, R19). ISO 10303-42 says the flag is "for information only",
and STEP has no periodic B-spline: :func:`open_curve_flags` writes ``.F.`` in
the B-spline curves of the file's curve sets (``GEOMETRIC_CURVE_SET``,
``GEOMETRIC_SET``: the loose edges, directly or as the basis of a
``TRIMMED_CURVE``), so every control point, weight and knot reads back bit for
bit. Curves of faces are left as OCCT writes them (a face's edge may run
across a periodic curve's seam), and so is every curve of a file whose loose
edges include a periodic B-spline (:func:`has_periodic_loose_curve`: it is
meant to read back periodic).

>>> text = b"DATA;\n#1=GEOMETRIC_CURVE_SET('',(#2));\n"
>>> text += b"#2=B_SPLINE_CURVE_WITH_KNOTS('',1,(#3,#3),.UNSPECIFIED.,.T.,.F.,(2,2),(0.,1.),.UNSPECIFIED.);"
>>> open_curve_flags(text).split(b"\n")[2]
b"#2=B_SPLINE_CURVE_WITH_KNOTS('',1,(#3,#3),.UNSPECIFIED.,.F.,.F.,(2,2),(0.,1.),.UNSPECIFIED.);"
"""

from __future__ import annotations

import re
from typing import Any

from polarcad.errors import StepError
from polarcad.occt import compat
from polarcad.occt.step.tokens import held_curves, parse_instances

from OCP.BRep import BRep_Tool
from OCP.Geom import Geom_BSplineCurve, Geom_TrimmedCurve
from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
from OCP.TopExp import TopExp_Explorer

__all__ = ["open_curve_flags", "has_periodic_loose_curve", "finished"]

_INSTANCE = re.compile(rb"#(\d+)\s*=\s*((?:'(?:[^']|'')*'|[^;'])*);", re.S)
_SET = re.compile(rb"^\s*GEOMETRIC_(?:CURVE_)?SET\s*\(", re.I)
_TRIMMED = re.compile(rb"^\s*TRIMMED_CURVE\s*\(\s*'(?:[^']|'')*'\s*,\s*#(\d+)", re.I)
_REF = re.compile(rb"#(\d+)")
_FLAG = re.compile(
    rb"(B_SPLINE_CURVE(?:_WITH_KNOTS)?\s*\(\s*(?:'(?:[^']|'')*'\s*,\s*)?\d+\s*,\s*\([^)]*\)\s*,\s*\.\w+\.\s*,\s*)\.T\.", re.I
)


def open_curve_flags(text: bytes) -> bytes:
    """``text`` with ``closed_curve`` ``.F.`` in every B-spline curve of its curve sets (see the module docstring)."""
    instances = {int(match.group(1)): match for match in _INSTANCE.finditer(text)}
    targets: set[int] = set()
    for match in instances.values():
        if _SET.match(match.group(2)):
            for ref in _REF.findall(match.group(2)):
                item = instances.get(int(ref))
                trimmed = _TRIMMED.match(item.group(2)) if item is not None else None
                targets.add(int(trimmed.group(1)) if trimmed else int(ref))
    spans = sorted((instances[label].span(2) for label in targets if label in instances), reverse=True)
    for start, end in spans:  # from the end: earlier offsets stay valid
        text = text[:start] + _FLAG.sub(rb"\1.F.", text[start:end], count=1) + text[end:]
    return text


def has_periodic_loose_curve(shape: Any) -> bool:
    """Whether an edge of ``shape`` outside its faces lies on a periodic B-spline (whose flag is then kept)."""
    explorer = TopExp_Explorer(shape, TopAbs_EDGE, TopAbs_FACE)
    while explorer.More():
        curve = BRep_Tool.Curve_s(compat.as_edge(explorer.Current()), 0.0, 0.0)
        curve = curve.BasisCurve() if isinstance(curve, Geom_TrimmedCurve) else curve
        if isinstance(curve, Geom_BSplineCurve) and curve.IsPeriodic():
            return True
        explorer.Next()
    return False


def _loose_edges(shape: Any) -> int:
    """The distinct edges of ``shape`` outside its faces.

    An edge polarcad made of a curve whose points nearly coincide is marked degenerated: it counts (OCCT's writer
    leaves it out).
    """
    found = compat.shape_map()
    explorer = TopExp_Explorer(shape, TopAbs_EDGE, TopAbs_FACE)
    while explorer.More():
        found.Add(explorer.Current())
        explorer.Next()
    return int(found.Extent())


def finished(shape: Any, text: bytes) -> bytes:
    """The written file of ``shape``: loose closed curves flagged open (:func:`open_curve_flags`), every edge in it.

    Raises
    ------
    StepError
        OCCT's writer left an edge out (it writes nothing for a curve shorter than its tolerance, a
        closed curve that is nearly a point): the file would silently hold fewer curves.
    """
    expected, held = _loose_edges(shape), held_curves(parse_instances(text), edges=False)
    if held < expected:
        raise StepError(
            f"OCCT's STEP writer left out {expected - held} of the {expected} loose edges: expected every edge in the "
            "file, got none for an edge shorter than its tolerance (a curve whose points nearly coincide)"
        )
    return text if has_periodic_loose_curve(shape) else open_curve_flags(text)
