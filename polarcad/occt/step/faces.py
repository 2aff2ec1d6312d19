"""polarcad surfaces as the faces :func:`polarcad.export_step` writes: the untrimmed face of the whole surface.

A :class:`~polarcad.BezierSurface` or :class:`~polarcad.BSplineSurface` is
written as the face :func:`polarcad.occt.surfaces.to_topods_face` builds
(``BRepBuilderAPI_MakeFace`` on the whole ``Geom_BezierSurface`` /
``Geom_BSplineSurface`` of :func:`polarcad.occt.surfaces.surface_to_occt`,
its poles, weights and knots bit for bit; boundary edges the exact
iso-curves; degree 1 to 25 each way, dim 2 or 3).

What OCCT's writer makes of such a face (measured with OCCT 7.9 and 8.0):
an ``ADVANCED_FACE`` in a ``SHELL_BASED_SURFACE_MODEL`` whose surface is a
``B_SPLINE_SURFACE_WITH_KNOTS`` -- a Bezier surface with its two knots
(multiplicities m + 1, n + 1) and ``.PIECEWISE_BEZIER_KNOTS.`` (STEP's Bezier
entities are not used), a rational surface the complex
``B_SPLINE_SURFACE_WITH_KNOTS`` + ``RATIONAL_B_SPLINE_SURFACE`` entity -- with
the poles, weights and knots as the surface holds them: no
reparametrization, no conversion, no normalization of the weights. Its
boundary edges are ``EDGE_CURVE`` s of ``SURFACE_CURVE`` s (a 3-d B-spline
curve and a ``PCURVE`` line each; ``SEAM_CURVE`` where the surface is closed,
none for a side that is a point). Every REAL is then the shortest exact
decimal (:mod:`polarcad.occt.step.write`), so the file's surface reads back
bit for bit (:func:`polarcad.import_step`'s ``.surfaces``; a closed surface,
which OCCT's reader makes periodic, from the file's entity:
:mod:`polarcad.occt.step.surfaces`). Measured with OCCT 7.9 and 8.0: 1250 of
1250 surfaces -- every degree pair (du, dv) in 1..25 x 1..25, Bezier and
B-spline, polynomial and rational, a -0.0 and two subnormal coordinates in
each -- read back identical by :func:`polarcad.import_step` and hold the
written numbers in OCCT's own ``STEPControl_Reader`` (tests/occt/step/test_surfaces.py
keeps 50 of them, degrees 1..25 each way, and a Hypothesis round trip of any
poles within 1e6).

>>> import polarcad
>>> from polarcad.core.surface import BezierSurface
>>> face = face_of(BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 1.0]]]))
>>> face.ShapeType().name
'TopAbs_FACE'
"""

from __future__ import annotations

from typing import Any

from polarcad.core.surface_base import SurfaceBase
from polarcad.errors import UnsupportedCurveError
from polarcad.occt.helpers import type_name
from polarcad.occt.surfaces import to_topods_face

from OCP.BRep import BRep_Builder
from OCP.TopoDS import TopoDS_Shell

__all__ = ["is_surface", "face_of", "shell_of"]


def is_surface(obj: Any) -> bool:
    """Whether ``obj`` is a polarcad surface (a :class:`~polarcad.core.surface_base.SurfaceBase`).

    >>> from polarcad.core.surface import BezierSurface
    >>> is_surface(BezierSurface([[[0.0], [1.0]]])), is_surface([[0.0]])
    (True, False)
    """
    return isinstance(obj, SurfaceBase)


def face_of(surface: Any) -> Any:
    """The untrimmed ``TopoDS_Face`` :func:`polarcad.export_step` writes for a polarcad surface (``to_topods_face``'s).

    Raises
    ------
    UnsupportedCurveError
        Not a polarcad surface.
    DegreeLimitError, DegenerateCurveError, InvalidCurveError, NumericalOverflowError
        As :func:`polarcad.occt.surfaces.to_topods_face`: a degree above 25 or 0 in a direction, a
        dimension other than 2 or 3, values OCCT cannot hold.

    Examples
    --------
    >>> from polarcad.core.surface import BezierSurface
    >>> face_of(BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0]]])).IsNull()
    False
    """
    if not is_surface(surface):
        raise UnsupportedCurveError(f"expected a polarcad BezierSurface or BSplineSurface, got {type_name(surface)}")
    return to_topods_face(surface)


def shell_of(surface: Any) -> Any:
    """The open ``TopoDS_Shell`` of the one face :func:`face_of` makes: what :func:`polarcad.export_step` writes.

    OCCT's writer writes a face and a shell of it alike (a ``SHELL_BASED_SURFACE_MODEL`` of an
    ``OPEN_SHELL``), and its reader gives back a shell: written as one, the surface's shape reads back
    as it was (``export_step(..., verify=True)`` compares the topology too).

    Examples
    --------
    >>> from polarcad.core.surface import BezierSurface
    >>> shell_of(BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0]]])).ShapeType().name
    'TopAbs_SHELL'
    """
    face = face_of(surface)
    shell = TopoDS_Shell()
    builder = BRep_Builder()
    builder.MakeShell(shell)
    builder.Add(shell, face)
    return shell
