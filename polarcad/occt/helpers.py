"""Small OCCT helpers shared by the modules of :mod:`polarcad.occt`: one copy of each.

OCCT's two limits are asked of OCCT once, here: :data:`MAX_DEGREE` and :data:`CONFUSION`.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterable, Iterator
from typing import Any

from polarcad.occt import compat  # noqa: F401 - raises the clear error when OCP is absent

from OCP.BRep import BRep_Builder
from OCP.Geom import Geom_BezierCurve
from OCP.Message import Message, Message_Gravity
from OCP.Precision import Precision
from OCP.TopoDS import TopoDS_Compound, TopoDS_Shape

__all__ = [
    "MAX_DEGREE",
    "CONFUSION",
    "compound",
    "type_name",
    "xyz",
    "poles",
    "weights",
    "knots",
    "multiplicities",
    "knot_vector",
    "quiet_messenger",
]

MAX_DEGREE: int = Geom_BezierCurve.MaxDegree_s()
"""OCCT's largest Bezier / B-spline degree (``Geom_BezierCurve::MaxDegree()``, 25: 26 poles per span)."""

CONFUSION: float = Precision.Confusion_s()
"""OCCT's distance below which two points are the same (``Precision::Confusion()``, 1e-7)."""

_BUILDER = BRep_Builder()


def compound(shapes: Iterable[TopoDS_Shape]) -> TopoDS_Compound:
    """One ``TopoDS_Compound`` holding ``shapes`` in order.

    >>> from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
    >>> from OCP.gp import gp_Pnt
    >>> from OCP.TopoDS import TopoDS_Iterator
    >>> result = compound([BRepBuilderAPI_MakeVertex(gp_Pnt(0, 0, 0)).Vertex()])
    >>> TopoDS_Iterator(result).More()
    True
    """
    result = TopoDS_Compound()
    _BUILDER.MakeCompound(result)
    for shape in shapes:
        _BUILDER.Add(result, shape)
    return result


def type_name(obj: Any) -> str:
    """OCCT's dynamic type name of ``obj`` (``Geom_Circle``), or its Python type name.

    >>> from OCP.Geom import Geom_Line
    >>> from OCP.gp import gp_Dir, gp_Pnt
    >>> type_name(Geom_Line(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0))), type_name(3)
    ('Geom_Line', 'int')
    """
    try:
        return str(obj.DynamicType().Name())
    except AttributeError:
        return type(obj).__name__


def xyz(point: Any) -> list[float]:
    """The coordinates of a ``gp_Pnt``, ``gp_Vec``, ``gp_Dir`` or ``gp_XYZ`` as a list of three floats.

    >>> from OCP.gp import gp_Pnt
    >>> xyz(gp_Pnt(1.0, 2.0, 3.0))
    [1.0, 2.0, 3.0]
    """
    return [point.X(), point.Y(), point.Z()]


def poles(geom: Any) -> list[list[float]]:
    """The poles of a ``Geom_BezierCurve`` or ``Geom_BSplineCurve``, as OCCT holds them (nothing checked).

    >>> import polarcad
    >>> poles(polarcad.to_occt(polarcad.BezierCurve([[0.0, 1.0], [2.0, 3.0]])))
    [[0.0, 1.0, 0.0], [2.0, 3.0, 0.0]]
    """
    return [xyz(geom.Pole(i)) for i in range(1, geom.NbPoles() + 1)]


def weights(geom: Any) -> list[float] | None:
    """The weights of a rational ``Geom_BezierCurve`` or ``Geom_BSplineCurve``; None for a polynomial one.

    >>> import polarcad
    >>> weights(polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0], [2.0]], [1.0, 0.5, 1.0])))
    [1.0, 0.5, 1.0]
    """
    return [geom.Weight(i) for i in range(1, geom.NbPoles() + 1)] if geom.IsRational() else None


def knots(geom: Any) -> list[float]:
    """The distinct knots of a ``Geom_BSplineCurve``, in order.

    >>> import polarcad
    >>> knots(polarcad.to_occt(polarcad.BSplineCurve([[0], [1], [3], [4]], [0, 0, 0, 0.5, 1, 1, 1])))
    [0.0, 0.5, 1.0]
    """
    return [geom.Knot(i) for i in range(1, geom.NbKnots() + 1)]


def multiplicities(geom: Any) -> list[int]:
    """The multiplicity of each distinct knot of a ``Geom_BSplineCurve``.

    >>> import polarcad
    >>> multiplicities(polarcad.to_occt(polarcad.BSplineCurve([[0], [1], [3], [4]], [0, 0, 0, 0.5, 1, 1, 1])))
    [3, 1, 3]
    """
    return [geom.Multiplicity(i) for i in range(1, geom.NbKnots() + 1)]


def knot_vector(geom: Any) -> list[float]:
    """The full knot vector of a ``Geom_BSplineCurve``: every knot repeated by its multiplicity.

    >>> import polarcad
    >>> knot_vector(polarcad.to_occt(polarcad.BSplineCurve([[0], [1], [3], [4]], [0, 0, 0, 0.5, 1, 1, 1])))
    [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]
    """
    return [knot for knot, count in zip(knots(geom), multiplicities(geom), strict=True) for _ in range(count)]


@contextlib.contextmanager
def quiet_messenger() -> Iterator[None]:
    """Silence OCCT's default messenger (its transfer statistics go to stdout) and restore it after.

    >>> with quiet_messenger():
    ...     pass
    """
    printers = list(Message.DefaultMessenger_s().Printers())
    levels = [printer.GetTraceLevel() for printer in printers]
    for printer in printers:
        printer.SetTraceLevel(Message_Gravity.Message_Fail)
    try:
        yield
    finally:
        for printer, level in zip(printers, levels, strict=True):
            printer.SetTraceLevel(level)
