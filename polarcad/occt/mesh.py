"""OCCT meshing of shapes into plain vertex / triangle arrays (for previews and mesh comparisons)."""

from __future__ import annotations

from typing import Any

import numpy as np

from polarcad.core._checks import as_parameter
from polarcad.errors import InvalidParameterError, UnsupportedCurveError
from polarcad.occt import compat
from polarcad.occt.helpers import CONFUSION

from OCP.BRep import BRep_Tool
from OCP.BRepMesh import BRepMesh_IncrementalMesh
from OCP.Precision import Precision
from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED
from OCP.TopExp import TopExp_Explorer
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS_Shape

__all__ = ["triangulate"]


def triangulate(shape: Any, deflection: float = 0.01, angle: float = 0.2) -> tuple[np.ndarray, np.ndarray]:
    """Vertices ``(n, 3)`` and triangles ``(m, 3)`` of OCCT's mesh of every face of ``shape``.

    ``shape`` is a ``TopoDS_Shape`` (:func:`polarcad.interop.triangulate` also
    takes build123d and CadQuery shapes). ``deflection`` is relative to each
    edge's size (OCCT's relative mode), ``angle`` the angular deflection in
    radians. Triangles are oriented outwards (reversed faces are flipped). Both are finite reals at least
    OCCT's ``Precision::Confusion()`` (1e-7) and ``Precision::Angular()`` (1e-12), what
    ``BRepMesh_IncrementalMesh`` takes (below, it throws).

    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> vertices, triangles = triangulate(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape())
    >>> triangles.shape
    (12, 3)
    """
    if not isinstance(shape, TopoDS_Shape):
        raise UnsupportedCurveError(f"expected a shape to mesh, got {type(shape).__name__}")
    numbers = []
    for name, value, least, limit in (("deflection", deflection, CONFUSION, "Precision::Confusion()"),
                                      ("angle", angle, Precision.Angular_s(), "Precision::Angular()")):
        number = float(as_parameter(value, False, name))
        if not number >= least:  # BRepMesh_IncrementalMesh::initParameters throws Standard_NumericError below
            raise InvalidParameterError(f"{name} must be at least OCCT's {limit} ({least!r}), got {number!r}")
        numbers.append(number)
    BRepMesh_IncrementalMesh(shape, numbers[0], True, numbers[1], True)
    vertices: list[tuple[float, float, float]] = []
    triangles: list[tuple[int, int, int]] = []
    offset = 0
    explorer = TopExp_Explorer(shape, TopAbs_FACE)
    while explorer.More():
        face = compat.as_face(explorer.Current())
        location = TopLoc_Location()
        mesh = BRep_Tool.Triangulation_s(face, location)
        if mesh is not None:
            transformation = location.Transformation()
            points = [mesh.Node(i).Transformed(transformation) for i in range(1, mesh.NbNodes() + 1)]
            vertices.extend((p.X(), p.Y(), p.Z()) for p in points)
            flip = face.Orientation() == TopAbs_REVERSED
            for i in range(1, mesh.NbTriangles() + 1):
                a, b, c = (offset + corner - 1 for corner in mesh.Triangle(i).Get())
                triangles.append((a, c, b) if flip else (a, b, c))
            offset += len(points)
        explorer.Next()
    return np.array(vertices, dtype=np.float64).reshape(-1, 3), np.array(triangles, dtype=np.int64).reshape(-1, 3)
