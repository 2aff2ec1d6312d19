"""The one place for the differences between OCP 7.9 (CadQuery 2.8) and OCP 8.0 (build123d 0.13).

=========================  =================================  ===============================================================
what                       OCP 7.9 (cadquery-ocp)             OCP 8.0 (cadquery-ocp-novtk)
=========================  =================================  ===============================================================
array of points            ``TColgp.TColgp_Array1OfPnt``      ``collections.Array1_gp_Pnt``
array of reals             ``TColStd_Array1OfReal``           ``collections.Array1_double``
array of integers          ``TColStd_Array1OfInteger``        ``collections.Array1_int``
shape -> edge down-cast    ``TopoDS.Edge_s``                  ``TopoDS.Edge``
shape -> face down-cast    ``TopoDS.Face_s``                  ``TopoDS.Face``
indexed map of shapes      ``TopTools_IndexedMapOfShape``     ``collections.IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher``
sequence of ASCII strings  ``TColStd_SequenceOfAsciiString``  ``collections.Sequence_TCollection_AsciiString``
=========================  =================================  ===============================================================

Importing this module without OCP raises :class:`~polarcad.MissingDependencyError`
naming the extras that bring it.
"""

from __future__ import annotations

import functools
import importlib.metadata
from collections.abc import Iterable
from typing import Any

import numpy as np

from polarcad.errors import MissingDependencyError

try:
    import OCP  # noqa: F401 - only to know that it is there
except ImportError:  # pragma: no cover - exercised in a subprocess test
    raise MissingDependencyError(
        "polarcad's OCCT functions need OCP (OpenCASCADE for Python): in a clone of polarcad, "
        'pip install ".[build123d]" (build123d 0.13, OCCT 8.0) or pip install ".[cadquery]" (CadQuery 2.8, OCCT 7.9)'
    ) from None

from OCP.gp import gp_Pnt
from OCP.TopoDS import TopoDS

try:  # OCP 8.0
    from OCP.collections import Array1_double as _RealArray
    from OCP.collections import Array1_gp_Pnt as _PointArray
    from OCP.collections import Array1_int as _IntegerArray
    from OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher as _ShapeMap
    from OCP.collections import Sequence_TCollection_AsciiString as _AsciiSequence

    OCP_MAJOR = 8
except ImportError:  # OCP 7.9
    from OCP.TColgp import TColgp_Array1OfPnt as _PointArray
    from OCP.TColStd import TColStd_Array1OfInteger as _IntegerArray
    from OCP.TColStd import TColStd_Array1OfReal as _RealArray
    from OCP.TColStd import TColStd_SequenceOfAsciiString as _AsciiSequence
    from OCP.TopTools import TopTools_IndexedMapOfShape as _ShapeMap

    OCP_MAJOR = 7

_edge_cast = getattr(TopoDS, "Edge_s", None) or TopoDS.Edge
_face_cast = getattr(TopoDS, "Face_s", None) or TopoDS.Face


@functools.cache
def ocp_version() -> str:
    """The installed OCP distribution and version, e.g. ``cadquery-ocp-novtk 8.0.1.1.0`` (read once per process).

    >>> ocp_version().split()[0] in ("cadquery-ocp-novtk", "cadquery-ocp", "OCP")
    True
    """
    for distribution in ("cadquery-ocp-novtk", "cadquery-ocp"):
        try:
            return f"{distribution} {importlib.metadata.version(distribution)}"
        except importlib.metadata.PackageNotFoundError:
            continue
    return f"OCP {OCP_MAJOR}.x"


def point_array(points: np.ndarray | list[list[float]]) -> Any:
    """A 1-based OCCT array of gp_Pnt from ``(n, 3)`` float64 points (an array, or its ``tolist()`` rows).

    ``SetValue`` copies the point into the array, so one scratch ``gp_Pnt`` (made per call: no state
    shared between threads) is moved to each point in turn: the same coordinates bit for bit in about
    40% less time than one new ``gp_Pnt`` per point (1000 points, process time, best of 9: 1.6 -> 0.9 ms
    with OCP 8.0, 1.8 -> 1.1 ms with OCP 7.9; issue 17).

    >>> point_array(np.array([[0.0, 1.0, 2.0], [3.0, 4.0, 5.0]])).Value(2).Z()
    5.0
    >>> point_array([[0.0, 1.0, 2.0], [3.0, 4.0, 5.0]]).Value(1).Y()
    1.0
    """
    rows = points.tolist() if isinstance(points, np.ndarray) else points
    array = _PointArray(1, len(rows))
    point = gp_Pnt()
    move, put = point.SetCoord, array.SetValue
    index = 1
    for x, y, z in rows:
        move(x, y, z)
        put(index, point)
        index += 1
    return array


def _filled(kind: Any, values: list[Any]) -> Any:
    array = kind(1, len(values))
    for index, value in enumerate(values, start=1):
        array.SetValue(index, value)
    return array


def real_array(values: Iterable[float]) -> Any:
    """A 1-based OCCT array of reals.

    >>> real_array([0.5, 2.0]).Value(1)
    0.5
    """
    return _filled(_RealArray, [float(value) for value in values])


def integer_array(values: Iterable[int]) -> Any:
    """A 1-based OCCT array of integers.

    >>> integer_array([3, 1, 3]).Value(3)
    3
    """
    return _filled(_IntegerArray, [int(value) for value in values])


def as_edge(shape: Any) -> Any:
    """Down-cast a TopoDS_Shape of type EDGE to TopoDS_Edge.

    >>> from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    >>> from OCP.gp import gp_Pnt
    >>> type(as_edge(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(1, 0, 0)).Shape())).__name__
    'TopoDS_Edge'
    """
    return _edge_cast(shape)


def as_face(shape: Any) -> Any:
    """Down-cast a TopoDS_Shape of type FACE to TopoDS_Face.

    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> from OCP.TopAbs import TopAbs_FACE
    >>> from OCP.TopExp import TopExp_Explorer
    >>> type(as_face(TopExp_Explorer(BRepPrimAPI_MakeBox(1.0, 1.0, 1.0).Shape(), TopAbs_FACE).Current())).__name__
    'TopoDS_Face'
    """
    return _face_cast(shape)


def shape_map() -> Any:
    """An empty indexed map of shapes (for ``TopExp.MapShapes_s``; indices are 1-based, first-seen order).

    >>> shape_map().Extent()
    0
    """
    return _ShapeMap()


def ascii_sequence() -> Any:
    """An empty sequence of ``TCollection_AsciiString`` (e.g. for ``STEPControl_Reader.FileUnits``).

    >>> ascii_sequence().Length()
    0
    """
    return _AsciiSequence()
