"""OCCT meshing of shapes into plain vertex / triangle arrays (for previews and mesh comparisons)."""

from __future__ import annotations

from typing import Any

import numpy as np

from polarcad.errors import InvalidParameterError, UnsupportedCurveError
from polarcad.occt import compat

from OCP.BRep import BRep_Tool
from OCP.BRepMesh import BRepMesh_IncrementalMesh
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
    radians. Triangles are oriented outwards (reversed faces are flipped).

    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> vertices, triangles = triangulate(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape())
    >>> triangles.shape
    (12, 3)
    """
    if not isinstance(shape, TopoDS_Shape):
        raise UnsupportedCurveError(f"expected a shape to mesh, got {type(shape).__name__}")
    if not deflection > 0 or not angle > 0:
        raise InvalidParameterError(f"deflection and angle must be positive, got {deflection} and {angle}")
    BRepMesh_IncrementalMesh(shape, deflection, True, angle, True)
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
