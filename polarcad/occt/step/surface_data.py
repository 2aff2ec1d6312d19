"""The parent side of reading surfaces: polarcad surfaces from the reader's face records (no OCP here).

:func:`surface_from_record` builds the :class:`~polarcad.BezierSurface` or
:class:`~polarcad.BSplineSurface` of a face record's ``surface`` data, the
same float64 numbers bit for bit; :func:`file_surfaces` gives the surfaces of
a file's faces in order, and the faces left out. A B-spline surface of one
span pair on [0, 1] x [0, 1] (how OCCT writes a Bezier surface to STEP) is a
BezierSurface, as a one-span curve is a BezierCurve.

Faces on planes, cylinders, cones, spheres, tori and surfaces of revolution
or extrusion come as the exact rational B-spline surface the child made with
:func:`polarcad.occt.surface_kinds.analytic_surface` over the face's UV
bounds (native parameters; the maps are that module's). Faces polarcad does
not convert (offset surfaces, data that is not a surface's) are listed with
their OCCT type and why.

>>> data = {"kind": "bspline", "points": [[[0.0], [1.0]], [[2.0], [3.0]]], "weights": None,
...         "u_knots": [0.0, 0.0, 1.0, 1.0], "v_knots": [0.0, 0.0, 1.0, 1.0]}
>>> surface_from_record(data).degrees
(1, 1)
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from polarcad.errors import PolarcadError
from polarcad.occt.step.records import StepRecords, SurfaceData

__all__ = ["Unconverted", "surface_from_record", "file_surfaces"]


class Unconverted(NamedTuple):
    """A face of a STEP file whose surface :func:`polarcad.import_step` does not give (yet)."""

    face: int
    """The face's number (0-based, OCCT's order)."""
    type: str
    """The OCCT surface type, e.g. ``Geom_Plane``."""
    reason: str


def _is_bezier(knots: list[float], count: int) -> bool:
    degree = len(knots) - count - 1
    return knots == [0.0] * (degree + 1) + [1.0] * (degree + 1)


def surface_from_record(data: SurfaceData) -> Any:
    """The polarcad surface of a face record's ``surface`` data; one span pair on [0, 1]^2 is a BezierSurface.

    >>> data = {"kind": "bezier", "points": [[[0.0], [1.0]], [[2.0], [3.0]]], "weights": [[1.0, 2.0], [1.0, 1.0]]}
    >>> surface_from_record({**data, "u_knots": None, "v_knots": None}).weights.tolist()
    [[1.0, 2.0], [1.0, 1.0]]
    """
    from polarcad.core.bspline_surface import BSplineSurface
    from polarcad.core.surface import BezierSurface

    points = np.array(data["points"], dtype=np.float64)
    weights = None if data["weights"] is None else np.array(data["weights"], dtype=np.float64)
    u_knots, v_knots = data["u_knots"], data["v_knots"]
    if data["kind"] == "bezier" or u_knots is None or v_knots is None:
        return BezierSurface(points, weights)
    if _is_bezier(u_knots, points.shape[0]) and _is_bezier(v_knots, points.shape[1]):
        return BezierSurface(points, weights)
    return BSplineSurface(points, np.array(u_knots, dtype=np.float64), np.array(v_knots, dtype=np.float64), weights)


def file_surfaces(records: StepRecords) -> tuple[list[Any], list[Unconverted]]:
    """The polarcad surface of every face that has one, in order, and the faces left out (with why).

    A face is left out, never an error (its file's curves are read as before): its surface is of a kind
    polarcad does not convert (an offset surface), or its data is not a polarcad surface's (NaN poles, a
    weight that is not positive: the reason names the index (i, j); ``polarcad validate`` reports them).

    Examples
    --------
    >>> face = {"type": "Geom_OffsetSurface", "source": "none", "raw": None, "surface": None, "boundary": [],
    ...         "error": ("UnsupportedCurveError", "a Geom_OffsetSurface is neither polynomial nor rational")}
    >>> file_surfaces({"faces": [face]})
    ([], [Unconverted(face=0, type='Geom_OffsetSurface', reason='a Geom_OffsetSurface is neither polynomial nor rational')])
    """
    surfaces, left_out = [], []
    for index, record in enumerate(records.get("faces", [])):
        data = record["surface"]
        if data is None:
            reason = record["error"][1] if record["error"] is not None else "no surface"
            left_out.append(Unconverted(index, record["type"], reason))
            continue
        try:
            surfaces.append(surface_from_record(data))
        except PolarcadError as error:
            left_out.append(Unconverted(index, record["type"], str(error)))
    return surfaces, left_out
