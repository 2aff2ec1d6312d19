"""Small OCCT helpers shared by the modules of :mod:`polarcad.occt`: one copy of each."""

from __future__ import annotations

from collections.abc import Iterable

from polarcad.occt import compat  # noqa: F401 - raises the clear error when OCP is absent

from OCP.BRep import BRep_Builder
from OCP.TopoDS import TopoDS_Compound, TopoDS_Shape

__all__ = ["compound"]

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
