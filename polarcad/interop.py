"""The front doors that take CAD framework objects: unwrap them, then call :mod:`polarcad.occt`.

:mod:`polarcad.occt` knows no CAD framework: it takes polarcad curves and OCCT
objects (``TopoDS_Shape``, ``Geom_Curve``). build123d and CadQuery objects wrap
an OCCT object in ``.wrapped``, and a CadQuery ``Workplane`` holds its objects
in ``.vals()``; :func:`unwrap` turns them, duck-typed, into what they wrap.
This module imports no framework and no OCP until a function needs OCCT, so
``import polarcad`` works without any CAD stack; the functions that need OCP
raise :class:`~polarcad.MissingDependencyError` naming the extras without it.

The public functions re-exported by :mod:`polarcad` (``to_occt``,
``from_occt``, ``to_topods_edge``, ``to_topods_face``, ``export_step``, ``import_step``) live here.
``to_occt`` and ``from_occt`` take surfaces and faces too (issue 16): a polarcad
surface gives a ``Geom_BezierSurface`` / ``Geom_BSplineSurface``, a face (OCCT, build123d
or CadQuery) or a ``Geom_Surface`` gives a polarcad surface (:mod:`polarcad.occt.surfaces`).

>>> class Wrapper:  # what a build123d or CadQuery shape looks like here
...     wrapped = "the OCCT shape"
>>> unwrap([Wrapper(), (Wrapper(), 3)])
['the OCCT shape', ['the OCCT shape', 3]]
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, overload

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.core.reduce import Reduced
from polarcad.core.surface_base import SurfaceBase
from polarcad.errors import InvalidParameterError
from polarcad.occt import STEP_TIMEOUT

__all__ = [
    "STEP_TIMEOUT", "MAX_NESTING", "unwrap", "to_occt", "from_occt", "to_topods_edge", "to_topods_face",
    "export_step", "import_step", "verify_step", "triangulate",
]



def _is_workplane(obj: Any) -> bool:
    return callable(getattr(obj, "vals", None))


def unwrap(obj: Any) -> Any:
    """``obj`` with every framework object replaced by the OCCT object it wraps, lists and tuples as lists.

    A build123d or CadQuery shape (anything with ``.wrapped``) gives its
    ``.wrapped``; a CadQuery ``Workplane`` (anything with a callable
    ``.vals()``) the list of its objects, unwrapped; a list or tuple the list
    of its items, unwrapped; polarcad curves, OCCT objects and anything else
    stay as they are (what :mod:`polarcad.occt` refuses, it refuses with its
    own message). A top-level iterable (not a string) is listed first.

    Parameters
    ----------
    obj
        A single object, a Workplane, or a (nested) list or tuple of them.

    Returns
    -------
    object
        The same structure, unwrapped.

    Examples
    --------
    >>> class Workplane:
    ...     def vals(self):
    ...         return [Wrapper(1), Wrapper(2)]
    >>> class Wrapper:
    ...     def __init__(self, shape):
    ...         self.wrapped = shape
    >>> unwrap(Workplane()), unwrap(Wrapper(7)), unwrap(x for x in [Wrapper(8)])
    ([1, 2], 7, [8])
    """
    return _unwrap(obj, top=True)


MAX_NESTING = 32
"""How deep :func:`unwrap`'s lists, tuples and Workplanes may nest (the STEP writer's
``polarcad.occt.step.write.MAX_NESTING``); deeper, or a list holding itself, is refused naming the limit."""


def _unwrap(obj: Any, top: bool = False, depth: int = 0) -> Any:
    if isinstance(obj, (BezierCurve, BSplineCurve, SurfaceBase)):
        return obj
    if hasattr(obj, "wrapped"):
        return obj.wrapped
    listed = _is_workplane(obj) or isinstance(obj, (list, tuple))
    if listed and depth >= MAX_NESTING:
        raise InvalidParameterError(
            f"expected lists, tuples and Workplanes nested at most {MAX_NESTING} deep, got deeper (or a list that holds itself)"
        )
    if _is_workplane(obj):
        return [_unwrap(item, depth=depth + 1) for item in obj.vals()]
    if isinstance(obj, (list, tuple)):
        return [_unwrap(item, depth=depth + 1) for item in obj]
    if top and hasattr(obj, "__iter__") and not isinstance(obj, (str, bytes, np.ndarray)):
        return [_unwrap(item, depth=depth + 1) for item in obj]
    return obj


@overload
def to_occt(curve: BezierCurve | BSplineCurve, *, degree_tolerance: None = None) -> Any: ...
@overload
def to_occt(curve: BezierCurve | BSplineCurve, *, degree_tolerance: float) -> Reduced[Any]: ...
@overload
def to_occt(curve: SurfaceBase, *, degree_tolerance: None = None) -> Any: ...
def to_occt(curve: BezierCurve | BSplineCurve | SurfaceBase, *, degree_tolerance: float | None = None) -> Any:
    """The OCCT curve or surface of a polarcad curve or surface (see :func:`polarcad.occt.convert.to_occt`).

    A curve gives a ``Geom_BezierCurve`` or ``Geom_BSplineCurve``: degree 1 to 25 (OCCT's limit), dim 1 to 3.
    ``degree_tolerance=`` (a distance): a higher degree is exported as a degree-25 C0 B-spline within it
    (:func:`polarcad.occt.edges.lean_curve`) and the result is a :class:`~polarcad.core.reduce.Reduced`
    ``(curve, bound, polarcad curve)``, the bound certified; without it degree 26 raises
    :class:`~polarcad.DegreeLimitError`. A surface gives a ``Geom_BezierSurface`` or ``Geom_BSplineSurface``
    with its poles, weights and knots bit for bit (:func:`polarcad.occt.surfaces.surface_to_occt`: degrees 1
    to 25 each way, dim 2 or 3; no ``degree_tolerance``).

    >>> import numpy as np, polarcad
    >>> polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0]])).Degree()
    1
    >>> made = polarcad.to_occt(polarcad.BezierCurve(np.random.default_rng(1).normal(size=(31, 3))), degree_tolerance=1e-9)
    >>> made.value.Degree(), made.bound <= 1e-9
    (25, True)
    >>> from polarcad.core.surface import BezierSurface
    >>> polarcad.to_occt(BezierSurface([[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]])).NbUPoles()
    2
    """
    from polarcad.occt import convert, edges

    if isinstance(curve, SurfaceBase):
        from polarcad.occt import surfaces

        if degree_tolerance is not None:
            raise InvalidParameterError(
                f"degree_tolerance is for curves: a surface is exported at its own degrees (at most 25 each way), got "
                f"degree_tolerance={degree_tolerance!r} with a {type(curve).__name__}"
            )
        return surfaces.surface_to_occt(curve)  # type: ignore[arg-type]  # SurfaceBase's two classes
    if degree_tolerance is None:
        return convert.to_occt(curve)
    lean, bound = edges.lean_curve(curve, degree_tolerance)
    return Reduced(convert.to_occt(lean), bound, lean)


def from_occt(obj: Any, extrapolate: bool = False, oriented: bool = False, *, bounds: Any = None) -> Any:
    """The polarcad curve of an OCCT curve or edge, or the surface of a face or OCCT surface (framework objects unwrapped).

    Curves and edges (see :func:`polarcad.occt.convert.from_occt`): the curve on its range.
    ``extrapolate``: let a range more than 4 ulps past a B-spline's domain extend its first or last span.
    ``oriented``: a ``TopAbs_REVERSED`` edge gives its curve reversed (running from the edge's start as the
    frameworks show it); the default runs as the edge's geometry does.

    Faces and ``Geom_Surface`` (see :func:`polarcad.occt.surfaces.surface_from_occt`): a Bezier or B-spline
    surface bit for bit, an analytic one as an exact rational B-spline surface over native parameters; a face
    over its UV bounds, or ``bounds=(u0, u1, v0, v1)``; ``extrapolate`` lets a B-spline's bounds pass its
    domain. ``oriented`` and ``bounds`` apply to one kind each (edges, surfaces).

    >>> import polarcad
    >>> polarcad.from_occt(polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0]]))).points.tolist()
    [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
    >>> from polarcad.core.surface import BezierSurface
    >>> polarcad.from_occt(polarcad.to_occt(BezierSurface([[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]]))).degrees
    (1, 1)
    """
    from polarcad.occt import convert, surfaces

    unwrapped = _unwrap(obj)
    if surfaces.is_surface_source(unwrapped):
        if oriented:
            raise InvalidParameterError("oriented=True is for edges: a face gives its surface as its geometry runs")
        return surfaces.surface_from_occt(unwrapped, bounds, extrapolate=extrapolate)
    if bounds is not None:
        raise InvalidParameterError(f"bounds=(u0, u1, v0, v1) are for faces and surfaces, got them with {type(unwrapped).__name__}")
    return convert.from_occt(unwrapped, extrapolate=extrapolate, oriented=oriented)


@overload
def to_topods_edge(curve: BezierCurve | BSplineCurve, *, degree_tolerance: None = None) -> Any: ...
@overload
def to_topods_edge(curve: BezierCurve | BSplineCurve, *, degree_tolerance: float) -> Reduced[Any]: ...
def to_topods_edge(curve: BezierCurve | BSplineCurve, *, degree_tolerance: float | None = None) -> Any:
    """An exact, untrimmed ``TopoDS_Edge`` (see :func:`polarcad.occt.edges.to_topods_edge`).

    Degree 1 to 25; ends farther apart than ``Precision::Confusion`` (1e-7) or equal.
    ``degree_tolerance=``: as :func:`to_occt`'s, the result a ``Reduced(edge, bound, curve)``.

    >>> import polarcad
    >>> polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [1.0]])).IsNull()
    False
    """
    from polarcad.occt import edges

    if degree_tolerance is None:
        return edges.to_topods_edge(curve)
    return edges.to_topods_edge(curve, degree_tolerance=degree_tolerance)


def to_topods_face(surface: SurfaceBase) -> Any:
    """An untrimmed ``TopoDS_Face`` on the whole surface, its edges the exact iso-curves (:func:`polarcad.occt.surfaces.to_topods_face`).

    >>> from polarcad.core.surface import BezierSurface
    >>> to_topods_face(BezierSurface([[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]])).IsNull()
    False
    """
    from polarcad.occt import surfaces

    return surfaces.to_topods_face(surface)  # type: ignore[arg-type]  # SurfaceBase's two classes


def export_step(items: Any, path: str | os.PathLike[str], *, unit: str = "mm", verify: bool = False) -> Path:
    """Write curves and shapes to a lossless STEP file (see :func:`polarcad.occt.step.write.export_step`).

    ``items``: polarcad curves, build123d or CadQuery shapes, CadQuery
    Workplanes, ``TopoDS_Shape``, or a (nested) list of them (:func:`unwrap`);
    ``unit``: the length unit their numbers are in, declared by the file;
    ``verify``: read the file back in the reader's isolated process and raise
    :class:`~polarcad.VerificationError` unless it is the shapes written.

    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     polarcad.export_step(polarcad.BezierCurve([[0.0], [1.0]]), pathlib.Path(folder) / "a.step").name
    'a.step'
    """
    from polarcad.occt import step

    return step.export_step(unwrap(items), path, unit=unit, verify=verify)


def verify_step(source: str | os.PathLike[str], written: str | os.PathLike[str] | None = None, *, timeout: float | None = None) -> Any:
    """The round-trip certificate of a STEP file (see :func:`polarcad.occt.step.verify.verify_step`).

    ``written`` None: ``source`` is rewritten by polarcad and read back; else the two files are compared.
    ``timeout``: seconds per read (default :data:`STEP_TIMEOUT`).

    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     polarcad.verify_step(polarcad.export_step(polarcad.BezierCurve([[0.0], [1.0]]), pathlib.Path(folder) / "a.step")).ok
    True
    """
    from polarcad.occt.step import verify

    return verify.verify_step(source, written, timeout=STEP_TIMEOUT if timeout is None else timeout)


def import_step(path: str | os.PathLike[str], *, timeout: float | None = None) -> list[BezierCurve | BSplineCurve]:
    """The polarcad curve of every edge of a STEP file, in order (see :func:`polarcad.occt.step.read.import_step`).

    ``timeout``: seconds the reader may take (None: :data:`polarcad.occt.STEP_TIMEOUT`). The list is a
    :class:`~polarcad.occt.step.read.StepCurves`: ``.unit`` names the unit of its numbers.

    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0], [1.0]]), pathlib.Path(folder) / "a.step")
    ...     polarcad.import_step(path)[0].points.tolist()
    [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]
    """
    from polarcad.occt import step

    return step.import_step(path, timeout=STEP_TIMEOUT if timeout is None else timeout)


def triangulate(shape: Any, deflection: float = 0.01, angle: float = 0.2) -> tuple[np.ndarray, np.ndarray]:
    """OCCT's mesh of a shape or framework shape (see :func:`polarcad.occt.mesh.triangulate`).

    >>> from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox
    >>> triangulate(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape())[1].shape
    (12, 3)
    """
    from polarcad.occt import mesh

    return mesh.triangulate(_unwrap(shape), deflection, angle)
