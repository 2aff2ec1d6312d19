"""The lossless STEP writer: polarcad curves and OCCT shapes out, every real with 17 significant digits.

OCCT's STEP writer rounds every real to 12 decimals (``%.12E`` or ``%.12f``
with trailing zeros cut: pi becomes ``3.14159265359``), so its round trip is
not the identity. :func:`step_bytes` transfers with ``STEPControl_Writer``
(AP214, ``STEPControl_AsIs``) and prints the model itself with a
``StepData_StepWriter`` whose float format is :data:`REAL_FORMAT`
(``%#.17G``): 17 significant digits round-trip every float64, and ``#`` keeps
the decimal point that a STEP REAL needs (``0.0000000000000000``, never
``0``). Every control point, weight and knot reads back bit for bit,
subnormals and -0.0 included.

What OCCT writes for a curve edge (a wireframe): a ``GEOMETRIC_CURVE_SET`` in a
``GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION`` holding, per edge, a
``TRIMMED_CURVE`` -- always, even for an untrimmed edge -- over the edge's
curve, trimmed by a ``CARTESIAN_POINT`` and a ``PARAMETER_VALUE`` at each end
(master representation ``.PARAMETER.``). For an untrimmed edge the two
``PARAMETER_VALUE`` are the curve's own domain ends, written with 17 digits:
exactly the first and last knot. A Bezier curve is written as a
``B_SPLINE_CURVE_WITH_KNOTS`` with ``.PIECEWISE_BEZIER_KNOTS.`` (STEP's Bezier
entities are not used), a rational curve as the complex
``B_SPLINE_CURVE_WITH_KNOTS`` + ``RATIONAL_B_SPLINE_CURVE`` entity.

An edge whose range is not its curve's whole range (arcs, lines, sub-ranges of
B-splines, as the CAD frameworks make them) would be written as the FULL curve
plus a ``TRIMMED_CURVE`` at its parameters; the writer replaces every such
loose edge (edges of an edge, a wire or a compound without faces) by
polarcad's exact piece (:func:`polarcad.occt.edges.trim_edge`), so the file
holds the piece as a curve of its own. Faces, shells and solids are written as
OCCT writes them: their face-bounded edges keep OCCT's representation. The
length unit is the one OCCT works in (``xstep.cascade.unit``, millimetres
unless changed): the numbers are written as they are, without unit conversion.
A wire is written as its edges (a STEP curve set has no wire).

This layer takes polarcad curves and ``TopoDS_Shape``; :func:`polarcad.export_step`
(:mod:`polarcad.interop`) also takes build123d and CadQuery objects.

>>> import polarcad
>>> text = step_bytes([polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0 / 3.0]])]).decode()
>>> text.count("B_SPLINE_CURVE_WITH_KNOTS"), "0.33333333333333331" in text
(1, True)
"""

from __future__ import annotations

import contextlib
import io
import os
import sys
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import InvalidParameterError, PolarcadError, StepError, UnsupportedCurveError
from polarcad.occt import compat, convert, edges
from polarcad.occt.helpers import compound, quiet_messenger, type_name

from OCP.APIHeaderSection import APIHeaderSection_MakeHeader
from OCP.BRep import BRep_Tool
from OCP.Geom import Geom_TrimmedCurve
from OCP.IFSelect import IFSelect_ReturnStatus
from OCP.Interface import Interface_Static
from OCP.StepAP214 import StepAP214_Protocol
from OCP.STEPControl import STEPControl_AsIs, STEPControl_Controller, STEPControl_Writer
from OCP.StepData import StepData_StepWriter
from OCP.TCollection import TCollection_HAsciiString
from OCP.TopAbs import TopAbs_COMPOUND, TopAbs_EDGE, TopAbs_WIRE
from OCP.TopoDS import TopoDS_Iterator, TopoDS_Shape

__all__ = ["REAL_FORMAT", "step_bytes", "export_step"]

REAL_FORMAT = "%#.17G"
"""The printf format of every STEP REAL polarcad writes: 17 significant digits, decimal point kept."""

_LOCK = threading.Lock()  # Interface_Static and the messenger are process-wide: one writer at a time

_ACCEPTED = (
    "polarcad curves (BezierCurve, BSplineCurve), build123d or CadQuery shapes, TopoDS_Shapes, "
    "CadQuery Workplanes, or a list of them"
)  # what polarcad.export_step takes; this layer sees the frameworks' objects already unwrapped


# --------------------------------------------------------------------------------------------- lossless edges


@contextlib.contextmanager
def _pinned(settings: dict[str, str]) -> Iterator[None]:
    """Set OCCT's process-wide ``Interface_Static`` parameters for one write, and restore them after."""
    STEPControl_Controller.Init_s()
    saved = {name: Interface_Static.CVal_s(name) for name in settings}
    try:
        for name, value in settings.items():
            Interface_Static.SetCVal_s(name, value)
        yield
    finally:
        for name, value in saved.items():
            Interface_Static.SetCVal_s(name, value)


def _is_full_range(edge: Any) -> bool:
    """True when the edge spans its untrimmed curve's whole range (and does not store a Geom_TrimmedCurve)."""
    geom, first, last = convert.native_curve(edge)
    stored = BRep_Tool.Curve_s(edge, 0.0, 0.0)
    if isinstance(stored, Geom_TrimmedCurve):
        return False
    return (first, last) == (geom.FirstParameter(), geom.LastParameter())


def _untrimmed(shape: TopoDS_Shape, where: str) -> tuple[TopoDS_Shape, bool]:
    """A loose edge as polarcad's exact untrimmed piece (its orientation kept), and whether it changed."""
    edge = compat.as_edge(shape)
    if BRep_Tool.Degenerated_s(edge):
        return shape, False
    try:
        full = _is_full_range(edge)
    except UnsupportedCurveError:  # offset curves and other kinds polarcad does not convert: as OCCT writes them
        return shape, False
    except PolarcadError as error:
        raise type(error)(f"{where}: {error}") from None
    if full:
        return shape, False
    first, last = BRep_Tool.Range_s(edge)
    try:
        piece = edges.trim_edge(edge, first, last)
    except PolarcadError as error:
        raise type(error)(f"{where}: the edge on [{first!r}, {last!r}] has no exact untrimmed piece: {error}") from None
    return piece.Oriented(shape.Orientation()), True


def _lossless(shape: TopoDS_Shape, where: str) -> tuple[TopoDS_Shape, bool]:
    """``shape`` with every loose trimmed edge replaced by its exact piece, and whether anything changed."""
    kind = shape.ShapeType()
    if kind == TopAbs_EDGE:
        return _untrimmed(shape, where)
    if kind not in (TopAbs_WIRE, TopAbs_COMPOUND):
        return shape, False  # vertices as they are; faces, shells and solids as OCCT writes them
    children, changed = [], False
    iterator = TopoDS_Iterator(shape)
    while iterator.More():
        child, child_changed = _lossless(iterator.Value(), where)
        children.append(child)
        changed = changed or child_changed
        iterator.Next()
    if not changed:
        return shape, False
    return compound(children), True  # a wire whose edges changed becomes its edges: a STEP curve set has no wire


# --------------------------------------------------------------------------------------------- items


def _is_item(obj: Any) -> bool:
    return isinstance(obj, (BezierCurve, BSplineCurve, TopoDS_Shape))


def _flatten(items: Any, depth: int = 0) -> list[Any]:
    """The items of a single item or a (nested) list or tuple of them."""
    if _is_item(items):
        return [items]
    if depth > 0 and not isinstance(items, (list, tuple)):
        return [items]  # refused with its index by _shape_of
    if isinstance(items, (str, bytes)) or not hasattr(items, "__iter__"):
        raise UnsupportedCurveError(f"export_step takes {_ACCEPTED}, got {type(items).__name__}")
    return [flat for item in items for flat in _flatten(item, depth + 1)]


def _shape_of(item: Any, index: int) -> TopoDS_Shape:
    where = f"item {index}"
    if isinstance(item, (BezierCurve, BSplineCurve)):
        try:
            return edges.to_topods_edge(item)
        except PolarcadError as error:
            raise type(error)(f"{where}: {error}") from None
    if not isinstance(item, TopoDS_Shape):
        raise UnsupportedCurveError(f"export_step takes {_ACCEPTED}, got {type_name(item)} at index {index}")
    if item.IsNull():
        raise UnsupportedCurveError(f"export_step needs non-null shapes, got a null shape at index {index}")
    return _lossless(item, where)[0]


# --------------------------------------------------------------------------------------------- the file


def _version() -> str:
    # The package root is imported before any of its modules: read its version without importing the layer above.
    return str(getattr(sys.modules.get("polarcad"), "__version__", "unknown"))


def _header(model: Any, name: str) -> None:
    header = APIHeaderSection_MakeHeader(model)
    header.SetName(TCollection_HAsciiString(name.encode("ascii", "replace").decode("ascii")))
    header.SetOriginatingSystem(TCollection_HAsciiString(f"polarcad {_version()}"))
    header.SetDescriptionValue(1, TCollection_HAsciiString(f"polarcad lossless STEP: every REAL written as {REAL_FORMAT}"))
    header.Apply(model)


def _print(shape: TopoDS_Shape, name: str) -> bytes:
    """Transfer ``shape`` with OCCT's writer (AP214, in OCCT's working unit) and print it with 17 digits."""
    STEPControl_Controller.Init_s()
    unit = Interface_Static.CVal_s("xstep.cascade.unit") or "MM"
    # AP214 as asked; the file's unit is OCCT's working unit, so no coordinate is rescaled (rescaling rounds);
    # one product for everything (the default makes one per compound member).
    with _pinned({"write.step.schema": "AP214IS", "write.step.unit": unit, "write.step.assembly": "Off"}):
        writer = STEPControl_Writer()
        status = writer.Transfer(shape, STEPControl_AsIs)
        if status != IFSelect_ReturnStatus.IFSelect_RetDone:
            raise StepError(f"OCCT's STEP writer could not transfer the shapes: expected IFSelect_RetDone, got {status.name}")
        model = writer.Model()
        _header(model, name)
        step_writer = StepData_StepWriter(model)
        step_writer.FloatWriter().SetFormat(REAL_FORMAT, True)
        step_writer.SendModel(StepAP214_Protocol(), False)
        stream = io.BytesIO()
        if not step_writer.Print(stream):
            raise StepError("OCCT's StepData_StepWriter could not print the model")
    return stream.getvalue()


def step_bytes(items: Any, name: str = "polarcad") -> bytes:
    """The lossless STEP file (ISO 10303-21, AP214) of ``items``, as bytes; see :func:`export_step`.

    Parameters
    ----------
    items
        As for :func:`export_step`.
    name : str
        The ``FILE_NAME`` name in the header.

    Returns
    -------
    bytes
        The whole file.

    Examples
    --------
    >>> import polarcad
    >>> from polarcad.occt.step import step_bytes
    >>> text = step_bytes(polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0 / 3.0]])).decode()
    >>> text.startswith("ISO-10303-21;"), "0.33333333333333331" in text
    (True, True)
    """
    flat = _flatten(items)
    if not flat:
        raise InvalidParameterError(f"export_step needs at least one item ({_ACCEPTED}), got none")
    shape = compound(_shape_of(item, index) for index, item in enumerate(flat))
    with _LOCK, quiet_messenger():
        return _print(shape, name)


def export_step(items: Any, path: str | os.PathLike[str]) -> Path:
    """Write ``items`` to a lossless STEP file (AP214): every real with 17 significant digits.

    Parameters
    ----------
    items
        A polarcad curve (:class:`~polarcad.BezierCurve` or
        :class:`~polarcad.BSplineCurve` of degree 1 to 25, written as its
        exact untrimmed edge, :func:`polarcad.occt.edges.to_topods_edge`), a
        ``TopoDS_Shape``, or a (nested) list or tuple mixing them.
        Loose edges whose range is not their curve's whole range are written
        as polarcad's exact piece (see the module docstring); faces, shells and
        solids as OCCT writes them. :func:`polarcad.export_step` also takes
        build123d and CadQuery shapes and Workplanes.
    path : str or os.PathLike
        The file to write (replaced if it exists; written whole or not at all).

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    StepError
        The file cannot be written (the message names it), or OCCT's writer failed.
    UnsupportedCurveError
        An item of another kind, or a null shape.
    InvalidParameterError
        No item at all.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.1]]), pathlib.Path(folder) / "a.step")
    ...     path.read_text().count("B_SPLINE_CURVE_WITH_KNOTS")
    1
    """
    target = Path(os.fspath(path))
    data = step_bytes(items, name=target.name)
    temporary = target.with_name(f".{target.name}.{os.getpid()}.partial")
    try:
        temporary.write_bytes(data)
        os.replace(temporary, target)
    except OSError as error:
        with contextlib.suppress(OSError):
            temporary.unlink()
        raise StepError(f"cannot write the STEP file {target}: {error.strerror or error}") from None
    return target
