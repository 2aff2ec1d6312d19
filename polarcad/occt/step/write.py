"""The lossless STEP writer: polarcad curves, surfaces and OCCT shapes out, every REAL the shortest exact decimal.

OCCT's STEP writer rounds every real to 12 decimals (``%.12E`` or ``%.12f``
with trailing zeros cut: pi becomes ``3.14159265359``), so its round trip is
not the identity. :func:`step_bytes` transfers with ``STEPControl_Writer``
(AP214, ``STEPControl_AsIs``), prints the model itself with a
``StepData_StepWriter`` whose float format is :data:`REAL_FORMAT`
(``%#.17G``: 17 significant digits round-trip every float64, ``#`` keeps the
decimal point), then rewrites every REAL of the DATA section as the shortest
decimal that reads back to the same double (:func:`shortest_reals`: Python's
``repr`` in ISO 10303-21 form, ``0.1``, ``100.``, ``1.E-05``; strings and
comments untouched); closed loose B-splines get ``closed_curve`` ``.F.``, or
OCCT's reader would make them periodic (:mod:`polarcad.occt.step.flags`). Every
control point, weight and knot reads back bit for bit, subnormals and -0.0
included (sizes: ``benchmarks/bench_step_sizes.py``).

Units: the file declares the unit its numbers are in (``unit``, millimetres
by default; OCCT's ``write.step.unit``), and the numbers are written as they
are -- OCCT's working unit (``xstep.cascade.unit``) is set to the same unit
for the write, so OCCT rescales nothing (rescaling would round). Curves read
by :func:`polarcad.import_step` carry their file's unit (``.unit``): written
with it, they keep their size for every reader.

What OCCT writes for a curve edge (a wireframe): a ``GEOMETRIC_CURVE_SET`` in a
``GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION`` holding, per edge, a
``TRIMMED_CURVE`` -- always, even for an untrimmed edge -- over the edge's
curve, trimmed by a ``CARTESIAN_POINT`` and a ``PARAMETER_VALUE`` at each end
(master representation ``.PARAMETER.``). For an untrimmed edge the two
``PARAMETER_VALUE`` are the curve's own domain ends, written with 17 digits:
exactly the first and last knot. A Bezier curve is written as a ``B_SPLINE_CURVE_WITH_KNOTS`` with
``.PIECEWISE_BEZIER_KNOTS.`` (STEP's Bezier entities are not used), a rational curve as the complex
``B_SPLINE_CURVE_WITH_KNOTS`` + ``RATIONAL_B_SPLINE_CURVE`` entity.

An edge whose range is not its curve's whole range (arcs, lines, sub-ranges of B-splines, as the CAD
frameworks make them) would be written as the FULL curve plus a ``TRIMMED_CURVE`` at its parameters; the
writer replaces every such loose edge (edges of an edge, a wire or a compound without faces) by polarcad's
exact piece (:func:`polarcad.occt.edges.trim_edge`), so the file holds the piece as a curve of its own.
Faces, shells and solids are written as OCCT writes them (their edges keep OCCT's representation); a wire
as its edges (a STEP curve set has no wire); a polarcad surface as its untrimmed face (:mod:`~.faces`).

This layer takes polarcad curves and ``TopoDS_Shape``; :func:`polarcad.export_step`
(:mod:`polarcad.interop`) also takes build123d and CadQuery objects.

>>> import polarcad
>>> text = step_bytes([polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0 / 3.0]])]).decode()
>>> text.count("B_SPLINE_CURVE_WITH_KNOTS"), "0.3333333333333333," in text, "SI_UNIT(.MILLI.,.METRE.)" in text
(1, True, True)
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import re
import sys
import threading
from collections.abc import Iterator
from decimal import Decimal
from pathlib import Path
from typing import Any

from polarcad.core._checks import as_parameter
from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import InvalidParameterError, PolarcadError, StepError, UnsupportedCurveError
from polarcad.occt import compat, convert, edges
from polarcad.occt.helpers import compound, quiet_messenger, type_name
from polarcad.occt.output import checked_path, writable_target, write_atomically
from polarcad.occt.step import faces, flags
from polarcad.occt.step.records import LENGTH_UNITS, UNIT_NAMES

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

__all__ = ["REAL_FORMAT", "MAX_NESTING", "step_unit", "shortest_real", "shortest_reals", "step_bytes", "export_step"]

REAL_FORMAT = "%#.17G"
"""The printf format OCCT prints every REAL with first: 17 significant digits, decimal point kept (then shortened)."""

_TOKENS = re.compile(
    rb"'(?:[^']|'')*'"  # strings ('' escapes a quote): kept as they are
    rb"|/\*.*?\*/"  # comments: kept
    rb"|(?P<data>(?<![\w.#$])DATA;)"  # the DATA section begins (the header holds no REAL)
    rb"|(?P<real>(?<![\w.#$])[+-]?\d+\.\d*(?:E[+-]?\d+)?(?![\w.]))",  # a REAL as %#.17G prints it
    re.S,
)

_LOCK = threading.Lock()  # Interface_Static and the messenger are process-wide: one writer at a time

_ACCEPTED = "polarcad curves and surfaces, build123d or CadQuery shapes, TopoDS_Shapes, CadQuery Workplanes, or lists"
# what polarcad.export_step takes; this layer sees the frameworks' objects already unwrapped


# --------------------------------------------------------------------------------------------- units and reals


def step_unit(unit: str) -> str:
    """The :data:`~polarcad.occt.step.records.LENGTH_UNITS` name of a length unit, by any spelling polarcad takes.

    Parameters
    ----------
    unit : str
        ``"mm"``, ``"cm"``, ``"m"``, ``"km"``, ``"um"``, ``"inch"``, ``"foot"``, ``"mile"``, ``"mil"``, ``"microinch"``
        or a spelling of one (case-insensitive: ``"millimetre"``, ``"in"``, ``"ft"``, ...): the units OCCT's writer declares.

    Raises
    ------
    InvalidParameterError
        Not a string, or a unit OCCT's writer cannot declare.

    Examples
    --------
    >>> step_unit("Millimetre"), step_unit("in"), step_unit("M")
    ('mm', 'inch', 'm')
    """
    name = UNIT_NAMES.get(unit.strip().lower()) if isinstance(unit, str) else None
    if name is None:
        raise InvalidParameterError(
            f"expected a STEP length unit ({', '.join(LENGTH_UNITS)}, or a spelling such as 'millimetre' or 'in'), got {unit!r}"
        )
    return name


def shortest_real(value: float) -> str:
    """The shortest ISO 10303-21 REAL that reads back to ``value`` bit for bit.

    The digits of Python's ``repr`` (the shortest decimal that rounds to the
    same float64), written positionally or with an exponent, whichever is
    shorter (positional on a tie), with a decimal point in the mantissa and
    an upper-case ``E`` exponent of at least two digits, as ISO 10303-21 writes
    a REAL.

    Parameters
    ----------
    value : float
        A finite float (-0.0 and subnormals included).

    Raises
    ------
    InvalidParameterError
        NaN or an infinity (a STEP REAL has no such value).

    Examples
    --------
    >>> [shortest_real(x) for x in (0.1, 100.0, 1e-05, -2.5e16, -0.0, 5e-324, 1.0000000000000002e16)]
    ['0.1', '100.', '1.E-05', '-2.5E+16', '-0.', '5.E-324', '10000000000000002.']
    """
    number = float(value)
    if number != number or number in (float("inf"), float("-inf")):
        raise InvalidParameterError(f"a STEP REAL must be finite, got {number!r}")
    sign = "-" if math.copysign(1.0, number) < 0 else ""
    if number == 0.0:
        return f"{sign}0."
    _, digit_tuple, exponent = Decimal(repr(abs(number))).normalize().as_tuple()
    digits, power = "".join(map(str, digit_tuple)), int(exponent)  # value = digits * 10**power
    if power >= 0:
        positional = digits + "0" * power + "."
    elif -power < len(digits):
        positional = f"{digits[:power]}.{digits[power:]}"
    else:
        positional = "0." + "0" * (-power - len(digits)) + digits
    scientific = f"{digits[0]}.{digits[1:]}E{power + len(digits) - 1:+03d}"
    return sign + (positional if len(positional) <= len(scientific) else scientific)


def _shorter(match: re.Match[bytes], in_data: list[bool]) -> bytes:
    if match.group("data"):
        in_data[0] = True
    elif match.group("real") and in_data[0]:
        return shortest_real(float(match.group())).encode("ascii")
    return match.group()


def shortest_reals(text: bytes) -> bytes:
    r"""A STEP file with every REAL of its DATA section rewritten as :func:`shortest_real` of its value.

    The REALs must be exact (as ``%#.17G`` prints every double); quoted
    strings (``'...'``, ``''`` inside) and comments are left as they are, and
    so are integers, entity numbers and enumerations.

    Parameters
    ----------
    text : bytes
        An ISO 10303-21 file.

    Examples
    --------
    >>> shortest_reals(b"DATA;\n#1=A('0.50',(0.10000000000000001,100.00000000000000,-0.0000000000000000),3);")
    b"DATA;\n#1=A('0.50',(0.1,100.,-0.),3);"
    """
    in_data = [False]
    return _TOKENS.sub(lambda match: _shorter(match, in_data), text)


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
        piece = edges.trim_edge(edge, first, last, keep_kind=False)  # the exact polynomial or rational piece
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
    return isinstance(obj, (BezierCurve, BSplineCurve, TopoDS_Shape)) or faces.is_surface(obj)


MAX_NESTING = 32
"""How deep :func:`export_step`'s lists and tuples may nest (a list of items is 1 deep): deeper is refused."""


def _flatten(items: Any) -> list[Any]:
    """The items of a single item or a (nested) list or tuple of them, in order, without recursion."""
    if _is_item(items):
        return [items]
    if isinstance(items, (str, bytes)) or not hasattr(items, "__iter__"):
        raise UnsupportedCurveError(f"export_step takes {_ACCEPTED}, got {type(items).__name__}")
    flat: list[Any] = []
    stack = [iter(items)]
    while stack:
        item = next(stack[-1], _END)
        if item is _END:
            stack.pop()
        elif isinstance(item, (list, tuple)):
            if len(stack) >= MAX_NESTING:
                raise InvalidParameterError(
                    f"export_step takes lists and tuples nested at most {MAX_NESTING} deep, got deeper nesting "
                    f"after {len(flat)} items (or a list that holds itself)"
                )
            stack.append(iter(item))
        else:
            flat.append(item)  # not an item: refused with its index by _shape_of
    return flat


_END = object()


def _shape_of(item: Any, index: int) -> TopoDS_Shape:
    where = f"item {index}"
    if isinstance(item, (BezierCurve, BSplineCurve)) or faces.is_surface(item):
        try:
            return faces.shell_of(item) if faces.is_surface(item) else edges.to_topods_edge(item)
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
    header.SetDescriptionValue(1, TCollection_HAsciiString("polarcad lossless STEP: every REAL the shortest exact decimal"))
    header.Apply(model)


def _print(shape: TopoDS_Shape, name: str, unit: str, real_format: str | None = REAL_FORMAT, uncertainty: float | None = None) -> bytes:
    """Transfer ``shape`` with OCCT's writer (AP214, numbers in ``unit``, unchanged), REALs as ``real_format``.

    ``real_format`` None: OCCT's default float format (what ``STEPControl_Writer.Write`` prints; for benchmarks).
    """
    code = LENGTH_UNITS[unit][0]
    # OCCT rescales from its working unit (xstep.cascade.unit) to the file's (write.step.unit): one unit for both writes
    # every number as it is (rescaling rounds), declared. AP214; one product for all (default: one per compound member).
    settings = {"xstep.cascade.unit": code, "write.step.unit": code, "write.step.schema": "AP214IS", "write.step.assembly": "Off"}
    if uncertainty is not None:  # OCCT's "user" precision mode: the declared uncertainty is this value, in ``unit``
        settings |= {"write.precision.mode": "2", "write.precision.val": repr(uncertainty)}
    with _pinned(settings):
        writer = STEPControl_Writer()
        status = writer.Transfer(shape, STEPControl_AsIs)
        if status != IFSelect_ReturnStatus.IFSelect_RetDone:
            raise StepError(f"OCCT's STEP writer could not transfer the shapes: expected IFSelect_RetDone, got {status.name}")
        model = writer.Model()
        _header(model, name)
        step_writer = StepData_StepWriter(model)
        if real_format is not None:
            step_writer.FloatWriter().SetFormat(real_format, True)
        step_writer.SendModel(StepAP214_Protocol(), False)
        stream = io.BytesIO()
        if not step_writer.Print(stream):
            raise StepError("OCCT's StepData_StepWriter could not print the model")
    return stream.getvalue()


def step_bytes(items: Any, name: str = "polarcad", *, unit: str = "mm", uncertainty: float | None = None) -> bytes:
    """The lossless STEP file (ISO 10303-21, AP214) of ``items``, as bytes; see :func:`export_step`.

    Parameters
    ----------
    items
        As for :func:`export_step`.
    name : str
        The ``FILE_NAME`` name in the header.
    unit : str
        The length unit the numbers are in, declared as the file's unit (:func:`step_unit`).
    uncertainty : float, optional
        The length uncertainty the file declares (``UNCERTAINTY_MEASURE_WITH_UNIT``), in ``unit``;
        by default OCCT's (the average of the shapes' tolerances, or 1e-7 of the unit).

    Returns
    -------
    bytes
        The whole file.

    Examples
    --------
    >>> import polarcad
    >>> from polarcad.occt.step import step_bytes
    >>> text = step_bytes(polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0 / 3.0]]), unit="inch").decode()
    >>> text.startswith("ISO-10303-21;"), "0.3333333333333333," in text, "CONVERSION_BASED_UNIT('INCH'" in text
    (True, True, True)
    """
    name_of_unit = step_unit(unit)
    return _bytes_of(_items_shape(items), name, name_of_unit, uncertainty)


def _items_shape(items: Any) -> TopoDS_Shape:
    flat = _flatten(items)
    if not flat:
        raise InvalidParameterError(f"export_step needs at least one item ({_ACCEPTED}), got none")
    return compound(_shape_of(item, index) for index, item in enumerate(flat))


def _bytes_of(shape: TopoDS_Shape, name: str, name_of_unit: str, uncertainty: Any) -> bytes:
    with _LOCK, quiet_messenger():
        text = shortest_reals(_print(shape, name, name_of_unit, uncertainty=_uncertainty(uncertainty)))
    return flags.finished(shape, text)  # loose closed curves read back as written; no edge left out


def _uncertainty(value: Any) -> float | None:
    """A declared uncertainty: None, or a finite positive length."""
    if value is None:
        return None
    number = as_parameter(value, False, "the declared uncertainty")
    if not number > 0:
        raise InvalidParameterError(f"the declared uncertainty must be a positive length, got {number!r}")
    return float(number)


def export_step(
    items: Any, path: str | os.PathLike[str], *, unit: str = "mm", uncertainty: float | None = None, verify: bool = False
) -> Path:
    """Write ``items`` to a lossless STEP file (AP214): every REAL the shortest decimal that reads back bit for bit.

    Parameters
    ----------
    items
        A polarcad curve (:class:`~polarcad.BezierCurve` or :class:`~polarcad.BSplineCurve` of degree 1 to 25,
        written as its exact untrimmed edge, :func:`polarcad.occt.edges.to_topods_edge`), a polarcad surface
        (:class:`~polarcad.BezierSurface`, :class:`~polarcad.BSplineSurface`, degree 1 to 25 each way, written as its
        untrimmed face: :mod:`polarcad.occt.step.faces`), a ``TopoDS_Shape``, or a (nested) list or tuple mixing
        them. Loose edges whose range is not their curve's whole range are written as polarcad's exact piece (see
        the module docstring); faces, shells and solids as OCCT writes them.
        :func:`polarcad.export_step` also takes build123d and CadQuery shapes and Workplanes.
    path : str or os.PathLike
        The file (a ``str`` or an ``os.PathLike`` giving one), written whole or not at all (:mod:`polarcad.occt.output`):
        a symbolic link is followed, a FIFO, device, socket or folder refused before anything is written.
    unit : str
        The length unit the items' numbers are in (:func:`step_unit`: ``"mm"``,
        ``"cm"``, ``"m"``, ``"km"``, ``"um"``, ``"inch"``, ``"foot"``,
        ``"mile"``, ``"mil"``, ``"microinch"`` or a spelling of one). The file
        declares it and holds the numbers unchanged -- never converted, so
        nothing is rounded: a reader that converts to millimetres sees the
        items at their size. For curves of :func:`polarcad.import_step`, pass
        their ``.unit``.
    uncertainty : float, optional
        The length uncertainty the file declares, in ``unit`` (``bezierize``
        passes its source's, so the output is judged by the same tolerance);
        by default OCCT's (the average of the shapes' tolerances, or 1e-7).
    verify : bool
        After writing, read the file back in the reader's isolated process and compare it with the shapes
        (:func:`polarcad.occt.step.verify.verify_shape`); default False (no cost).

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    StepError
        ``path`` is not a str or os.PathLike of str (bytes, None, a number), is empty or holds a NUL; it names a
        FIFO, device, socket or folder; the file cannot be written (the message names it and why); or OCCT's
        writer failed.
    UnsupportedCurveError
        An item of another kind, or a null shape.
    InvalidParameterError
        No item at all, a unit OCCT's writer cannot declare, or an uncertainty that is not a positive length.
    VerificationError
        With ``verify``: the file read back is not the shapes (the message says what differs; ``.certificate``).

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.1]]), pathlib.Path(folder) / "a.step", unit="m")
    ...     text = path.read_text()
    >>> text.count("B_SPLINE_CURVE_WITH_KNOTS"), "(1.,0.1," in text, "SI_UNIT($,.METRE.)" in text
    (1, True, True)
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = export_step(polarcad.BezierCurve([[0.0], [1.0]]), pathlib.Path(folder) / "b.step", uncertainty=2e-6)
    ...     declared = path.read_text().split("UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(")[1].split(")")[0]
    >>> declared.strip()
    '2.E-06'
    """
    target = checked_path(path, "the STEP file")
    writable_target(target, "the STEP file")  # a FIFO, device or folder: refused before any work
    name_of_unit = step_unit(unit)
    shape = _items_shape(items)
    written = write_atomically(target, _bytes_of(shape, target.name, name_of_unit, uncertainty), "the STEP file")
    if verify:
        from polarcad.occt.step.verify import refusal, verify_shape

        certificate = verify_shape(shape, written)
        if not certificate.ok:
            raise refusal(certificate)
    return written
