"""Small OCCT helpers shared by the modules of :mod:`polarcad.occt`: one copy of each.

OCCT's two limits are asked of OCCT once, here: :data:`MAX_DEGREE` and :data:`CONFUSION`.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from polarcad.occt import compat  # noqa: F401 - raises the clear error when OCP is absent

from OCP.BRep import BRep_Builder
from OCP.Geom import Geom_BezierCurve
from OCP.Precision import Precision
from OCP.TopoDS import TopoDS_Compound, TopoDS_Shape

__all__ = ["MAX_DEGREE", "CONFUSION", "compound", "type_name", "xyz"]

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
