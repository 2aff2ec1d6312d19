"""Lossless STEP files: polarcad curves and OCCT shapes out, polarcad curves in.

Writing
-------
OCCT's STEP writer rounds every real to 12 decimals (``%.12E`` or ``%.12f``
with trailing zeros cut: pi becomes ``3.14159265359``), so its round trip is
not the identity. :func:`export_step` transfers with ``STEPControl_Writer``
(AP214, ``STEPControl_AsIs``) and prints the model itself with a
``StepData_StepWriter`` whose float format is ``%#.17G``: 17 significant digits
round-trip every float64, and ``#`` keeps the decimal point that a STEP REAL
needs (``0.0000000000000000``, never ``0``). Every control point, weight and
knot reads back bit for bit, subnormals and -0.0 included.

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

An edge whose range is not its curve's whole range (build123d's and CadQuery's
arcs, lines, sub-ranges of B-splines) would be written as the FULL curve plus
a ``TRIMMED_CURVE`` at its parameters; :func:`export_step` replaces every such
loose edge (edges of an edge, a wire or a compound without faces) by
polarcad's exact piece (:func:`polarcad.occt.edges.trim_edge`), so the file
holds the piece as a curve of its own. Faces, shells and solids are written as
OCCT writes them: their face-bounded edges keep OCCT's representation. The
length unit is the one OCCT works in (``xstep.cascade.unit``, millimetres
unless changed): the numbers are written as they are, without unit conversion.
A wire is written as its edges (a STEP curve set has no wire).

Reading
-------
:func:`import_step` reads the file in a child process (this Python, ``-c``,
with a time limit): OCCT's reader runs there, and a file that makes it crash,
hang or fail costs the caller a clear :class:`~polarcad.StepError`, never the
process. The child sends back plain data (lists of floats, ints, strings,
pickled): poles, weights, knots and ranges; the parent builds the curves.
Coordinates are the file's own numbers in the file's own length unit (the
reader's system unit is set to the file's, so nothing is rescaled).
Degenerated edges (a point in 3D, e.g. a cone's apex) have no curve and are
left out; the edges are numbered in the order of the list.

>>> import tempfile, pathlib, polarcad
>>> curve = polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 2.0 / 3.0, 0.1], [2.0, 0.0, 0.0]], [1.0, 0.7, 1.0])
>>> with tempfile.TemporaryDirectory() as folder:
...     path = polarcad.export_step([curve], pathlib.Path(folder) / "curve.step")
...     (back,) = polarcad.import_step(path)
>>> back.points.tobytes() == curve.points.tobytes(), back.weights.tobytes() == curve.weights.tobytes()
(True, True)
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import pickle
import subprocess
import sys
import tempfile
import threading
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

import polarcad
from polarcad import errors
from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import InvalidParameterError, PolarcadError, StepError, UnsupportedCurveError
from polarcad.occt import STEP_TIMEOUT, compat, convert, edges

from OCP.APIHeaderSection import APIHeaderSection_MakeHeader
from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.Geom import Geom_BezierCurve, Geom_BSplineCurve, Geom_Line, Geom_Parabola, Geom_TrimmedCurve
from OCP.gp import gp_Pnt, gp_Vec
from OCP.IFSelect import IFSelect_ReturnStatus
from OCP.Interface import Interface_Static
from OCP.Message import Message, Message_Gravity
from OCP.StepAP214 import StepAP214_Protocol
from OCP.STEPControl import STEPControl_AsIs, STEPControl_Controller, STEPControl_Reader, STEPControl_Writer
from OCP.StepData import StepData_StepWriter
from OCP.StepGeom import StepGeom_BSplineCurve
from OCP.TCollection import TCollection_HAsciiString
from OCP.TopAbs import TopAbs_COMPOUND, TopAbs_EDGE, TopAbs_VERTEX, TopAbs_WIRE
from OCP.TopExp import TopExp
from OCP.TopoDS import TopoDS_Compound, TopoDS_Iterator, TopoDS_Shape

__all__ = [
    "DEFAULT_TIMEOUT",
    "REAL_FORMAT",
    "export_step",
    "step_bytes",
    "import_step",
    "read_step_records",
    "curve_from_record",
    "trim_step",
    "bezierize_step",
]

Curve = BezierCurve | BSplineCurve

DEFAULT_TIMEOUT = STEP_TIMEOUT
"""Seconds the child process may take to read a file before it is stopped (:data:`polarcad.occt.STEP_TIMEOUT`)."""

REAL_FORMAT = "%#.17G"
"""The printf format of every STEP REAL polarcad writes: 17 significant digits, decimal point kept."""

_LOCK = threading.Lock()  # Interface_Static and the messenger are process-wide: one writer at a time
_BUILDER = BRep_Builder()
_PACKAGE_ROOT = str(Path(polarcad.__file__).resolve().parents[1])


# --------------------------------------------------------------------------------------------- writing


@contextlib.contextmanager
def _quiet_occt() -> Iterator[None]:
    """Silence OCCT's default messenger (its transfer statistics go to stdout) and restore it after."""
    printers = [printer for printer in Message.DefaultMessenger_s().Printers()]
    levels = [printer.GetTraceLevel() for printer in printers]
    for printer in printers:
        printer.SetTraceLevel(Message_Gravity.Message_Fail)
    try:
        yield
    finally:
        for printer, level in zip(printers, levels):
            printer.SetTraceLevel(level)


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


def _type_name(obj: Any) -> str:
    try:
        return obj.DynamicType().Name()
    except AttributeError:
        return type(obj).__name__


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
    compound = TopoDS_Compound()  # a wire whose edges changed becomes its edges: a STEP curve set has no wire
    _BUILDER.MakeCompound(compound)
    for child in children:
        _BUILDER.Add(compound, child)
    return compound, True


_ACCEPTED = (
    "polarcad curves (BezierCurve, BSplineCurve), build123d or CadQuery shapes, TopoDS_Shapes, "
    "CadQuery Workplanes, or a list of them"
)


def _is_item(obj: Any) -> bool:
    return isinstance(obj, (BezierCurve, BSplineCurve, TopoDS_Shape)) or hasattr(obj, "wrapped")


def _flatten(items: Any, depth: int = 0) -> list[Any]:
    """The items of a single item, a CadQuery Workplane (its objects) or a (nested) list of them."""
    if _is_item(items):
        return [items]
    if hasattr(items, "vals") and callable(items.vals):
        return list(items.vals())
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
    shape = getattr(item, "wrapped", item)
    if not isinstance(shape, TopoDS_Shape):
        raise UnsupportedCurveError(f"export_step takes {_ACCEPTED}, got {_type_name(item)} at index {index}")
    if shape.IsNull():
        raise UnsupportedCurveError(f"export_step needs non-null shapes, got a null shape at index {index}")
    return _lossless(shape, where)[0]


def step_bytes(items: Any, name: str = "polarcad") -> bytes:
    """The lossless STEP file (ISO 10303-21, AP214) of ``items``, as bytes; see :func:`export_step`.

    Parameters
    ----------
    items
        As for :func:`export_step`.
    name : str
        The ``FILE_NAME`` name in the header.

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
    shapes = [_shape_of(item, index) for index, item in enumerate(flat)]
    compound = TopoDS_Compound()
    _BUILDER.MakeCompound(compound)
    for shape in shapes:
        _BUILDER.Add(compound, shape)
    with _LOCK, _quiet_occt():
        STEPControl_Controller.Init_s()
        unit = Interface_Static.CVal_s("xstep.cascade.unit") or "MM"
        # AP214 as asked; the file's unit is OCCT's working unit, so no coordinate is rescaled (rescaling rounds);
        # one product for everything (the default makes one per compound member).
        with _pinned({"write.step.schema": "AP214IS", "write.step.unit": unit, "write.step.assembly": "Off"}):
            writer = STEPControl_Writer()
            status = writer.Transfer(compound, STEPControl_AsIs)
            if status != IFSelect_ReturnStatus.IFSelect_RetDone:
                raise StepError(
                    f"OCCT's STEP writer could not transfer the shapes: expected IFSelect_RetDone, got {status.name}"
                )
            model = writer.Model()
            header = APIHeaderSection_MakeHeader(model)
            header.SetName(TCollection_HAsciiString(name.encode("ascii", "replace").decode("ascii")))
            header.SetOriginatingSystem(TCollection_HAsciiString(f"polarcad {polarcad.__version__}"))
            header.SetDescriptionValue(
                1, TCollection_HAsciiString(f"polarcad lossless STEP: every REAL written as {REAL_FORMAT}")
            )
            header.Apply(model)
            step_writer = StepData_StepWriter(model)
            step_writer.FloatWriter().SetFormat(REAL_FORMAT, True)
            step_writer.SendModel(StepAP214_Protocol(), False)
            stream = io.BytesIO()
            if not step_writer.Print(stream):
                raise StepError("OCCT's StepData_StepWriter could not print the model")
    return stream.getvalue()


def export_step(items: Any, path: str | os.PathLike[str]) -> Path:
    """Write ``items`` to a lossless STEP file (AP214): every real with 17 significant digits.

    Parameters
    ----------
    items
        A polarcad curve (:class:`~polarcad.BezierCurve` or
        :class:`~polarcad.BSplineCurve`, written as its exact untrimmed edge,
        :func:`polarcad.occt.edges.to_topods_edge`), a build123d or CadQuery
        shape (anything with a ``.wrapped`` ``TopoDS_Shape``), a CadQuery
        Workplane (its objects), a ``TopoDS_Shape``, or a list mixing them.
        Loose edges whose range is not their curve's whole range are written
        as polarcad's exact piece (see the module docstring); faces, shells and
        solids as OCCT writes them.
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
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.1]]), pathlib.Path(folder) / "a.step")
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


# --------------------------------------------------------------------------------------------- reading: parent


_MAGIC = b"ISO-10303-21;"
_END = b"END-ISO-10303-21;"


def _check_step_file(path: str | os.PathLike[str]) -> Path:
    """The path of a file that looks like a whole ISO 10303-21 file, or a clear StepError naming it."""
    try:
        target = Path(os.fspath(path))
    except TypeError:
        raise StepError(f"expected the path of a STEP file (str or os.PathLike), got {type(path).__name__}") from None
    if not target.exists():
        raise StepError(f"no STEP file at {target}: the file does not exist")
    if not target.is_file():
        raise StepError(f"{target} is not a file: expected a STEP file (ISO 10303-21)")
    try:
        with target.open("rb") as stream:
            head = stream.read(4096)
            stream.seek(0, os.SEEK_END)
            size = stream.tell()
            stream.seek(max(0, size - 4096))
            tail = stream.read()
    except OSError as error:
        raise StepError(f"cannot read the STEP file {target}: {error.strerror or error}") from None
    if size == 0:
        raise StepError(f"{target} is empty: expected a STEP file (ISO 10303-21)")
    start = head.lstrip(b"\xef\xbb\xbf \t\r\n")
    if not start.startswith(_MAGIC):
        raise StepError(
            f"{target} is not a STEP file: expected it to begin with 'ISO-10303-21;', it begins with {start[:24]!r}"
        )
    end = tail.rstrip(b" \t\r\n\x00\x1a")
    if not end.endswith(_END):
        raise StepError(
            f"{target} is truncated or incomplete: expected it to end with 'END-ISO-10303-21;', "
            f"it ends with {end[-24:]!r}"
        )
    return target


def _error_class(name: str) -> type[PolarcadError]:
    kind = getattr(errors, name, None)
    if isinstance(kind, type) and issubclass(kind, PolarcadError):
        return kind
    return StepError


def _run_child(path: Path, request: dict[str, Any], timeout: float) -> dict[str, Any]:
    """Run the reader in a child Python with a time limit; its data, or a clear error naming ``path``."""
    if not (
        isinstance(timeout, (int, float)) and not isinstance(timeout, bool) and timeout > 0 and math.isfinite(timeout)
    ):
        raise InvalidParameterError(f"timeout must be a positive number of seconds, got {timeout!r}")
    if not sys.executable:
        raise StepError(f"cannot read {path}: no Python executable to run OCCT's reader in (sys.executable is empty)")
    with tempfile.TemporaryDirectory(prefix="polarcad-step-") as folder:
        request_file, result_file = Path(folder) / "request.pickle", Path(folder) / "result.pickle"
        request_file.write_bytes(pickle.dumps(request))
        environment = dict(os.environ)
        environment["PYTHONPATH"] = os.pathsep.join(filter(None, [_PACKAGE_ROOT, environment.get("PYTHONPATH")]))
        command = [
            sys.executable,
            "-c",
            "import sys; from polarcad.occt.step import _child_main; sys.exit(_child_main(sys.argv[1:]))",
            str(path),
            str(request_file),
            str(result_file),
        ]
        try:
            finished = subprocess.run(
                command,
                stdin=subprocess.DEVNULL,
                stdout=subprocess.DEVNULL,
                stderr=subprocess.PIPE,
                env=environment,
                timeout=timeout,
                check=False,
            )
        except subprocess.TimeoutExpired:
            raise StepError(
                f"reading {path} took longer than {timeout:g} s: OCCT's STEP reader was stopped "
                "(a malformed file, or a larger one than the time limit allows: raise timeout)"
            ) from None
        if not result_file.exists():
            code = finished.returncode
            how = f"signal {-code}" if code < 0 else f"exit status {code}"
            last = finished.stderr.decode(errors="replace").strip().splitlines()[-1:] or ["no message"]
            raise StepError(f"OCCT's STEP reader crashed on {path} ({how}): {last[0][:300]}")
        result = pickle.loads(result_file.read_bytes())
    if result["status"] != "ok":
        raise _error_class(result["class"])(f"{path}: {result['message']}")
    return result["data"]


def read_step_records(
    path: str | os.PathLike[str],
    *,
    samples: bool = False,
    entities: bool = False,
    timeout: float = DEFAULT_TIMEOUT,
) -> dict[str, Any]:
    """What OCCT reads from a STEP file, as plain data: one record per curve edge, in order.

    Each edge record holds the OCCT curve kind (``type``), the edge's range,
    the untrimmed curve's raw poles, weights, knots and multiplicities as OCCT
    holds them (NaN included: nothing is checked), polarcad's exact piece on
    the range (``curve``: kind, points, weights, knots) or the error that
    refused it (``error``: class name and message), both vertices (index,
    point, tolerance), the curve's ``Geom_Curve::Value`` and derivative
    (``D1``) at both ends and, with ``samples``, (polarcad parameter, native
    parameter, Geom value, Geom derivative) at sample points. ``entities`` adds every B-spline curve
    entity of the file as parsed (before any transfer: OCCT drops curves it
    cannot hold, e.g. with a negative weight). ``messages`` lists what OCCT's
    reader reported (model entity number, stage, fails, warnings).

    Raises
    ------
    StepError
        Missing, empty, not ISO 10303-21, truncated, unparsable, or the reader
        crashed or took longer than ``timeout`` seconds.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> from polarcad.occt.step import read_step_records
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.5], [2.0, 0.0]]), pathlib.Path(folder) / "a.step")
    ...     records = read_step_records(path)
    >>> [(edge["type"], edge["range"]) for edge in records["edges"]]
    [('Geom_BSplineCurve', [0.0, 1.0])]
    """
    target = _check_step_file(path)
    return _run_child(target, {"samples": bool(samples), "entities": bool(entities)}, timeout)


def curve_from_record(data: dict[str, Any]) -> Curve:
    """The polarcad curve of a record's ``curve`` data; one B-spline span on [0, 1] (STEP's Bezier) is a BezierCurve.

    >>> curve_from_record({"kind": "bspline", "points": [[0.0], [1.0]], "weights": None, "knots": [0.0, 0.0, 1.0, 1.0]})
    BezierCurve(degree=1, dim=1, polynomial, float64, points=[[0.0], [1.0]])
    """
    points, weights, knots = data["points"], data["weights"], data["knots"]
    if data["kind"] == "bezier":
        return BezierCurve(points, weights)
    degree = len(knots) - len(points) - 1
    if knots == [0.0] * (degree + 1) + [1.0] * (degree + 1):
        return BezierCurve(points, weights)
    return BSplineCurve(points, knots, weights)


def _curves(path: Path, records: dict[str, Any]) -> list[Curve]:
    curves = []
    for index, record in enumerate(records["edges"]):
        if record["error"] is not None:
            name, message = record["error"]
            raise _error_class(name)(f"{path}: edge {index} ({record['type']}) is not a polarcad curve: {message}")
        curves.append(curve_from_record(record["curve"]))
    return curves


def import_step(path: str | os.PathLike[str], *, timeout: float = DEFAULT_TIMEOUT) -> list[Curve]:
    """The polarcad curve of every edge of a STEP file, in order, each exactly on its edge's range.

    Each curve is :func:`polarcad.occt.convert.from_occt` of the edge OCCT's
    reader builds (the exact piece over the edge's range: a B-spline's
    ``segment``, a conic's rational B-spline); an edge over its B-spline's
    whole domain gives that B-spline bit for bit, and a B-spline of one span
    on [0, 1] -- how STEP stores a Bezier curve -- gives a
    :class:`~polarcad.BezierCurve`. Order: the file's roots in order, each
    root's edges in OCCT's exploration order, each edge once; degenerated
    edges (no curve) are left out. Coordinates are the file's numbers in its
    own length unit. The file is read in a child process (see the module
    docstring).

    Parameters
    ----------
    path : str or os.PathLike
        The STEP file.
    timeout : float
        Seconds the reader may take before it is stopped.

    Returns
    -------
    list of BezierCurve or BSplineCurve
        3D curves (dim 3).

    Raises
    ------
    StepError
        Missing, empty, not ISO 10303-21, truncated or unparsable file, a
        reader crash or time-out; the message names the path.
    InvalidCurveError, UnsupportedCurveError
        An edge whose curve is not a polarcad curve (NaN poles, an offset
        curve, ...): the message names the path and the edge.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> spline = polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1])
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     path = polarcad.export_step([spline], pathlib.Path(folder) / "spline.step")
    ...     polarcad.import_step(path)[0].knots.tolist()
    [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]
    >>> try:
    ...     polarcad.import_step("/no/such/file.step")
    ... except polarcad.StepError as error:
    ...     print(error)
    no STEP file at /no/such/file.step: the file does not exist
    """
    target = _check_step_file(path)
    return _curves(target, _run_child(target, {"samples": False, "entities": False}, timeout))


def _check_parameter(value: Any, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise InvalidParameterError(f"{name} must be a finite real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise InvalidParameterError(f"{name} must be a finite real number, got {value}")
    return value


def trim_step(
    source: str | os.PathLike[str],
    target: str | os.PathLike[str],
    edge: int,
    a: float,
    b: float,
    *,
    timeout: float = DEFAULT_TIMEOUT,
) -> Curve:
    """Write the exact piece of edge ``edge`` of ``source`` over its curve's native parameters [a, b] to ``target``.

    ``edge`` numbers the curve edges as :func:`import_step` lists them (from
    0); [a, b] is in the parameters of the edge's untrimmed curve, whatever the
    edge's own range (a > b: the reversed piece), as
    :func:`polarcad.occt.edges.trim_edge` takes them. The output file holds
    the piece alone, written losslessly.

    Returns
    -------
    BezierCurve or BSplineCurve
        The piece written.

    Raises
    ------
    StepError
        ``source`` cannot be read or ``target`` cannot be written.
    InvalidParameterError
        No such edge, or a, b not finite, equal, or outside a B-spline's domain.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> from polarcad.occt.step import trim_step
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     source = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [2.0, 2.0], [4.0, 0.0]]), pathlib.Path(folder) / "in.step")
    ...     piece = trim_step(source, pathlib.Path(folder) / "out.step", 0, 0.25, 0.75)
    >>> piece.points[:, :2].tolist()
    [[1.0, 0.75], [2.0, 1.25], [3.0, 0.75]]
    >>> type(piece).__name__
    'BezierCurve'
    """
    if isinstance(edge, bool) or not isinstance(edge, (int, np.integer)) or edge < 0:
        raise InvalidParameterError(f"the edge number must be an integer >= 0, got {edge!r}")
    start, end = _check_parameter(a, "the piece's start a"), _check_parameter(b, "the piece's end b")
    if start == end:
        raise InvalidParameterError(f"a piece needs a non-empty interval (a != b), got a = b = {start}")
    path = _check_step_file(source)
    data = _run_child(path, {"samples": False, "entities": False, "trim": [int(edge), start, end]}, timeout)
    piece = curve_from_record(data["trim"])
    export_step([piece], target)
    return piece


def bezierize_step(
    source: str | os.PathLike[str], target: str | os.PathLike[str], *, timeout: float = DEFAULT_TIMEOUT
) -> int:
    """Write every curve edge of ``source`` as its exact Bezier pieces to ``target``; return the number of pieces.

    Each edge's curve (:func:`import_step`) is cut at its knots
    (:meth:`polarcad.BSplineCurve.bezier_pieces`, joins bitwise equal), as
    :func:`polarcad.occt.edges.bezier_topods_edges` does, and consecutive
    pieces share their join vertex. The output is a wireframe of the pieces
    (faces are not kept), written losslessly.

    Examples
    --------
    >>> import tempfile, pathlib, polarcad
    >>> from polarcad.occt.step import bezierize_step
    >>> spline = polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1])
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     source = polarcad.export_step(spline, pathlib.Path(folder) / "in.step")
    ...     bezierize_step(source, pathlib.Path(folder) / "out.step")
    2
    """
    curves = import_step(source, timeout=timeout)
    if not curves:
        raise StepError(f"{Path(os.fspath(source))} has no curve edge to cut into Bezier pieces")
    shapes, count = [], 0
    for curve in curves:
        pieces = [curve] if isinstance(curve, BezierCurve) else list(curve.bezier_pieces())
        shapes.extend(edges.to_topods_edges(pieces))
        count += len(pieces)
    export_step(shapes, target)
    return count


# --------------------------------------------------------------------------------------------- reading: child


_LENGTH_UNITS_MM = {
    "millimetre": 1.0,
    "millimeter": 1.0,
    "metre": 1000.0,
    "meter": 1000.0,
    "centimetre": 10.0,
    "centimeter": 10.0,
    "decimetre": 100.0,
    "decimeter": 100.0,
    "kilometre": 1.0e6,
    "kilometer": 1.0e6,
    "micrometre": 1.0e-3,
    "micrometer": 1.0e-3,
    "micron": 1.0e-3,
    "nanometre": 1.0e-6,
    "nanometer": 1.0e-6,
    "inch": 25.4,
    "foot": 304.8,
    "feet": 304.8,
    "yard": 914.4,
    "mile": 1609344.0,
    "mil": 0.0254,
}


def _file_unit_mm(reader: STEPControl_Reader) -> float | None:
    """The file's one length unit in millimetres, or None (unknown, several, or none declared)."""
    lengths, angles, solid_angles = compat.ascii_sequence(), compat.ascii_sequence(), compat.ascii_sequence()
    reader.FileUnits(lengths, angles, solid_angles)
    names = {lengths.Value(i).ToCString().strip().lower() for i in range(1, lengths.Length() + 1)}
    factors = {_LENGTH_UNITS_MM.get(name) for name in names}
    if len(factors) != 1 or None in factors:
        return None
    return factors.pop()


def _xyz(point: Any) -> list[float]:
    return [point.X(), point.Y(), point.Z()]


def _curve_data(curve: Curve) -> dict[str, Any]:
    return {
        "kind": "bezier" if isinstance(curve, BezierCurve) else "bspline",
        "points": np.asarray(curve.points, dtype=float).tolist(),
        "weights": None if curve.weights is None else np.asarray(curve.weights, dtype=float).tolist(),
        "knots": None if isinstance(curve, BezierCurve) else np.asarray(curve.knots, dtype=float).tolist(),
    }


def _raw_geom(geom: Any) -> dict[str, Any]:
    """Poles, weights, knots as OCCT holds them: read directly, nothing checked (NaN stays NaN)."""
    if not isinstance(geom, (Geom_BezierCurve, Geom_BSplineCurve)):
        return {
            "degree": None,
            "poles": None,
            "weights": None,
            "knots": None,
            "multiplicities": None,
            "periodic": False,
        }
    count = geom.NbPoles()
    raw = {
        "degree": geom.Degree(),
        "poles": [_xyz(geom.Pole(i)) for i in range(1, count + 1)],
        "weights": [geom.Weight(i) for i in range(1, count + 1)] if geom.IsRational() else None,
        "knots": None,
        "multiplicities": None,
        "periodic": False,
    }
    if isinstance(geom, Geom_BSplineCurve):
        raw["knots"] = [geom.Knot(i) for i in range(1, geom.NbKnots() + 1)]
        raw["multiplicities"] = [geom.Multiplicity(i) for i in range(1, geom.NbKnots() + 1)]
        raw["periodic"] = bool(geom.IsPeriodic())
    return raw


def _as_is(geom: Geom_BSplineCurve) -> BSplineCurve:
    """The polarcad B-spline with OCCT's poles, weights and knots, bit for bit."""
    count = geom.NbPoles()
    points = [_xyz(geom.Pole(i)) for i in range(1, count + 1)]
    weights = [geom.Weight(i) for i in range(1, count + 1)] if geom.IsRational() else None
    knots = [geom.Knot(i) for i in range(1, geom.NbKnots() + 1) for _ in range(geom.Multiplicity(i))]
    return BSplineCurve(points, knots, weights)


def _whole(geom: Any, first: float, last: float) -> bool:
    return (
        isinstance(geom, Geom_BSplineCurve)
        and not geom.IsPeriodic()
        and (first, last) == (geom.FirstParameter(), geom.LastParameter())
    )


def _edge_curve(edge: Any) -> Curve:
    """Polarcad's exact curve of the edge on its range; a B-spline edge over its whole domain is the B-spline itself."""
    geom, first, last = convert.native_curve(edge)
    if _whole(geom, first, last):  # as is: a rational B-spline's segment over its own domain recomputes w * P / w
        return _as_is(geom)
    return convert.from_occt(edge)


def _trimmed_curve(edge: Any, a: float, b: float) -> Curve:
    """The exact piece of the edge's untrimmed curve over native [a, b], as trim_edge makes it.

    A B-spline of one span on [0, 1] (how STEP stores a Bezier curve) is cut as the Bezier curve it is: by its
    polar form, F[a^(d-i), b^i], extrapolating freely, as polarcad.occt.edges.segment_edge does.
    """
    geom, _, _ = convert.native_curve(edge)
    if isinstance(geom, Geom_BSplineCurve) and not geom.IsPeriodic():
        spline = _as_is(geom)
        if spline.domain == (0.0, 1.0) and len(spline.spans) == 1:
            bezier = BezierCurve(spline.points, spline.weights)
            return _edge_curve(edges.segment_edge(bezier, a, b))
    return _edge_curve(edges.trim_edge(edge, a, b))


def _value_and_derivative(geom: Any, u: float) -> tuple[list[float], list[float]]:
    """``Geom_Curve::Value`` (accurate) and the derivative of ``Geom_Curve::D1``.

    D1's point is not used: at degree 25 it is 1e-6 off where Value is exact to round-off (measured).
    """
    nan = [math.nan] * 3
    try:
        value = _xyz(geom.Value(u))
    except Exception:
        return nan, nan
    point, vector = gp_Pnt(), gp_Vec()
    try:
        geom.D1(u, point, vector)
    except Exception:
        return value, nan
    return value, [vector.X(), vector.Y(), vector.Z()]


_AFFINE = (Geom_BezierCurve, Geom_Line, Geom_Parabola)


def _sample_parameters(geom: Any, first: float, last: float, curve: Curve) -> list[tuple[float, float]]:
    """(polarcad parameter, native parameter) pairs where the piece and the OCCT curve are the same point.

    Bezier curves, lines and parabolas map affinely onto [0, 1]; B-splines keep
    the native parameter (max(8, degree + 1) samples per span); circles,
    ellipses and hyperbolas agree with it at the knots and the middle of every
    piece (see polarcad.occt.convert).
    """
    if isinstance(geom, _AFFINE):
        count = max(9, 2 * curve.degree + 3)
        return [(s, (1.0 - s) * first + s * last) for s in (k / (count - 1) for k in range(count))]
    breaks = sorted(set(np.asarray(curve.knots, dtype=float).tolist()))
    if isinstance(geom, Geom_BSplineCurve):
        count = max(8, curve.degree + 1)  # per span
        inner = [left + (right - left) * k / count for left, right in zip(breaks, breaks[1:]) for k in range(1, count)]
    else:
        inner = [(left + right) / 2 for left, right in zip(breaks, breaks[1:])]
    return [(u, u) for u in sorted(breaks + inner)]


def _edge_record(edge: Any, vertices: Any, samples: bool) -> dict[str, Any] | None:
    if BRep_Tool.Degenerated_s(edge):
        return None
    stored = BRep_Tool.Curve_s(edge, 0.0, 0.0)
    if stored is None:
        return None
    geom, first, last = convert.native_curve(edge)
    record: dict[str, Any] = {
        "type": _type_name(geom),
        "range": [first, last],
        "reversed": edge.Orientation().name.endswith("REVERSED"),
        "raw": _raw_geom(geom),
        "curve": None,
        "error": None,
        "vertices": [],
        "ends": [],
        "samples": [],
    }
    curve = None
    try:
        curve = _edge_curve(edge)
        record["curve"] = _curve_data(curve)
    except PolarcadError as error:
        record["error"] = [type(error).__name__, str(error)]
    for vertex, parameter in ((TopExp.FirstVertex_s(edge), first), (TopExp.LastVertex_s(edge), last)):
        value, derivative = _value_and_derivative(geom, parameter)
        record["ends"].append({"parameter": parameter, "value": value, "derivative": derivative})
        if vertex.IsNull():
            record["vertices"].append(None)
        else:
            record["vertices"].append(
                {
                    "index": vertices.FindIndex(vertex),
                    "point": _xyz(BRep_Tool.Pnt_s(vertex)),
                    "tolerance": BRep_Tool.Tolerance_s(vertex),
                }
            )
    if samples and curve is not None:
        for s, u in _sample_parameters(geom, first, last, curve):
            value, derivative = _value_and_derivative(geom, u)
            record["samples"].append([s, u, value, derivative])
    return record


def _entity_records(model: Any) -> list[dict[str, Any]]:
    """Every B-spline curve entity as parsed: degree, control points, weights (before any transfer)."""
    records = []
    for number in range(1, model.NbEntities() + 1):
        entity = model.Value(number)
        if not isinstance(entity, StepGeom_BSplineCurve):
            continue
        points = []
        for i in range(1, entity.NbControlPointsList() + 1):
            point = entity.ControlPointsListValue(i)
            points.append([point.CoordinatesValue(k) for k in range(1, point.NbCoordinates() + 1)])
        weights = None  # a rational curve is a complex entity holding a RATIONAL_B_SPLINE_CURVE, or one itself
        rational = entity.RationalBSplineCurve() if hasattr(entity, "RationalBSplineCurve") else entity
        if rational is not None and hasattr(rational, "NbWeightsData"):
            weights = [rational.WeightsDataValue(i) for i in range(1, rational.NbWeightsData() + 1)]
        records.append(
            {
                "number": number,
                "type": _type_name(entity),
                "degree": entity.Degree(),
                "points": points,
                "weights": weights,
            }
        )
    return records


def _messages(check_list: Any, stage: str) -> list[dict[str, Any]]:
    found = []
    check_list.Start()
    while check_list.More():
        check = check_list.Value()
        fails = [check.CFail(i) for i in range(1, check.NbFails() + 1)]
        warnings = [check.CWarning(i) for i in range(1, check.NbWarnings() + 1)]
        if fails or warnings:
            found.append({"number": check_list.Number(), "stage": stage, "fails": fails, "warnings": warnings})
        check_list.Next()
    return found


def _read_in_child(path: str, request: dict[str, Any]) -> dict[str, Any]:
    for printer in Message.DefaultMessenger_s().Printers():
        printer.SetTraceLevel(Message_Gravity.Message_Fail)
    reader = STEPControl_Reader()
    status = reader.ReadFile(path)
    if status != IFSelect_ReturnStatus.IFSelect_RetDone:
        raise StepError(f"OCCT's STEP reader could not parse the file ({status.name}): it is not valid ISO 10303-21")
    messages = _messages(reader.WS().ModelCheckList(False), "load")
    unit = _file_unit_mm(reader)
    if unit is not None:  # read the file's own numbers: no rescaling to millimetres
        reader.SetSystemLengthUnit(unit)
    reader.TransferRoots()
    messages += _messages(reader.WS().TransferReader().TransientProcess().CheckList(False), "transfer")
    compound = TopoDS_Compound()
    _BUILDER.MakeCompound(compound)
    for index in range(1, reader.NbShapes() + 1):
        _BUILDER.Add(compound, reader.Shape(index))
    edge_map, vertex_map = compat.shape_map(), compat.shape_map()
    TopExp.MapShapes_s(compound, TopAbs_EDGE, edge_map)
    TopExp.MapShapes_s(compound, TopAbs_VERTEX, vertex_map)
    records, shapes, skipped = [], [], 0
    for index in range(1, edge_map.Extent() + 1):
        edge = compat.as_edge(edge_map.FindKey(index))
        record = _edge_record(edge, vertex_map, request["samples"])
        if record is None:
            skipped += 1
            continue
        records.append(record)
        shapes.append(edge)
    data: dict[str, Any] = {
        "occt": compat.ocp_version(),
        "roots": reader.NbShapes(),
        "unit_mm": unit,
        "edges": records,
        "skipped": skipped,
        "messages": messages,
        "entity_count": reader.StepModel().NbEntities(),
        "entities": _entity_records(reader.StepModel()) if request["entities"] else None,
    }
    if "trim" in request:
        number, a, b = request["trim"]
        if not 0 <= number < len(shapes):
            raise InvalidParameterError(
                f"expected an edge number from 0 to {len(shapes) - 1} (the file has {len(shapes)} curve edges), got {number}"
                if shapes
                else f"the file has no curve edge, got edge number {number}"
            )
        data["trim"] = _curve_data(_trimmed_curve(shapes[number], a, b))
    return data


def _child_main(arguments: Sequence[str]) -> int:
    """The child process: read ``path`` as asked, write the pickled result; 0 when a result was written."""
    path, request_file, result_file = arguments
    try:
        result = {"status": "ok", "data": _read_in_child(path, pickle.loads(Path(request_file).read_bytes()))}
    except PolarcadError as error:
        result = {"status": "error", "class": type(error).__name__, "message": str(error)}
    except Exception as error:
        message = f"OCCT's STEP reader failed: {type(error).__name__}: {error}"
        result = {"status": "error", "class": "StepError", "message": message}
    partial = Path(result_file).with_suffix(".partial")
    partial.write_bytes(pickle.dumps(result))
    os.replace(partial, result_file)
    return 0
