"""Small OCCT helpers shared by the modules of :mod:`polarcad.occt`: one copy of each.

OCCT's limits are asked of OCCT once, here: :data:`MAX_DEGREE`, :data:`CONFUSION` and
:data:`RESOLUTION`; the limits polarcad enforces before OCCT sees a value (issue 14, measured with
OCCT 7.9 and 8.0) are :data:`MAX_COORDINATE`, :data:`MAX_OCCT_WEIGHT_RATIO` and :data:`HYPERBOLA_LIMIT`,
and OCCT's own knot-spacing rule is :func:`knot_spacing_problem`.
"""

from __future__ import annotations

import contextlib
import math
import sys
from collections.abc import Iterable, Iterator
from typing import Any

import numpy as np

from polarcad.errors import InvalidParameterError, NumericalOverflowError
from polarcad.occt import compat  # noqa: F401 - raises the clear error when OCP is absent

from OCP.BRep import BRep_Builder
from OCP.Geom import Geom_BezierCurve
from OCP.gp import gp
from OCP.Message import Message, Message_Gravity
from OCP.Precision import Precision
from OCP.TopoDS import TopoDS_Compound, TopoDS_Shape

__all__ = [
    "MAX_DEGREE",
    "CONFUSION",
    "RESOLUTION",
    "INFINITE",
    "MAX_DERIVATIVE_SCALE",
    "derivative_scale",
    "MAX_COORDINATE",
    "MAX_OCCT_WEIGHT_RATIO",
    "HYPERBOLA_LIMIT",
    "knot_spacing_problem",
    "check_flag",
    "check_point_magnitude",
    "compound",
    "type_name",
    "xyz",
    "poles",
    "weights",
    "knots",
    "multiplicities",
    "knot_vector",
    "quiet_messenger",
]

MAX_DEGREE: int = Geom_BezierCurve.MaxDegree_s()
"""OCCT's largest Bezier / B-spline degree (``Geom_BezierCurve::MaxDegree()``, 25: 26 poles per span)."""

CONFUSION: float = Precision.Confusion_s()
"""OCCT's distance below which two points are the same (``Precision::Confusion()``, 1e-7)."""

RESOLUTION: float = gp.Resolution_s()
"""OCCT's ``gp::Resolution()`` (DBL_MIN, 2.2e-308): ``Geom_BezierCurve`` and ``Geom_BSplineCurve`` refuse a weight at or below it."""

INFINITE: float = 0.5 * Precision.Infinite_s()
"""Where OCCT's parameters become infinite: ``Precision::IsInfinite(u)`` is |u| >= 0.5 ``Precision::Infinite()`` (1e100),
and ``BRepBuilderAPI_MakeEdge`` refuses such a parameter (``PointWithInfiniteParameter``): knots and edge ranges stay below."""

MAX_DERIVATIVE_SCALE: float = 1e300
"""The largest max|P| (2 d / L)^d polarcad hands to OCCT (d the degree, L the shortest knot span, P the poles).

OCCT's cache behind ``BRepAdaptor_Curve`` (``BSplCLib::BuildCache``, Bohm's algorithm) forms the
derivatives of each span, of size up to max|P| (2 d / L)^k for the k-th, before scaling them back by
L^k: measured with OCCT 7.9 and 8.0, NaN points where that product passes DBL_MAX (degree 25 with poles
of size 1: spans of 1e-20; degree 3: 1e-150); 1e300 keeps a margin below DBL_MAX (1.8e308).
"""

MAX_COORDINATE: float = 1e150
"""The largest magnitude of a pole coordinate (or an edge's end point) polarcad hands to OCCT.

OCCT forms squares of coordinates and of their differences (``gp_Pnt::SquareDistance``, ``Distance``:
the vertex tolerances, ``BRepCheck``, bounding boxes): measured with OCCT 7.9 and 8.0, a vertex
tolerance is already inf at 1e170..1e200 and ``BRepAdaptor_Curve::Value`` gives NaN from 1e290 at
degree 25 (its power-basis cache multiplies the poles by up to 3^25 = 8.5e11). 1e150 keeps those
squares below DBL_MAX (1.8e308) with a margin of 1e8, and lets every ordinary curve through.
"""

MAX_OCCT_WEIGHT_RATIO: float = 1e12
"""The largest ratio max(w) / min(w) of a rational curve's weights polarcad hands to OCCT.

OCCT's evaluators behind ``BRepAdaptor_Curve`` (meshing, BRepCheck, Extrema) go through a power-basis
cache; a weight below about eps = 2.2e-16 times the largest is lost there entirely, and the weight
function comes out 0: measured with OCCT 7.9 and 8.0, the adaptor gives NaN or inf from a ratio of
1e16 (degrees 1 to 5), none up to 1e14 at degrees 1 to 25; 1e12 keeps a factor 100 below that. It also
keeps every exported weight far above OCCT's own floor :data:`RESOLUTION` (the weights are normalized
by a power of two first, see :func:`polarcad.occt.convert.exportable`).
"""

HYPERBOLA_LIMIT: float = math.log(sys.float_info.max)
"""The largest native parameter |u| of a hyperbola polarcad takes (log(DBL_MAX) = 709.78...).

A hyperbola's points are (a cosh u, b sinh u): beyond it cosh and sinh overflow float64 (from 710.48)
and its pieces would be ceil(|b - a|) in number; within it there are at most 1420 pieces.
"""

_BUILDER = BRep_Builder()


def knot_spacing_problem(values: Any) -> tuple[int, float, float] | None:
    """The first two distinct knots OCCT's ``Geom_BSplineCurve`` would refuse as too close, or None.

    OCCT's rule (``CheckCurveData`` in ``Geom_BSplineCurve.cxx``): consecutive distinct knots k_i < k_(i+1)
    need k_(i+1) - k_i > Epsilon(|k_i|), the gap from |k_i| to the next larger double (``np.spacing``);
    otherwise ``Standard_ConstructionError`` "Knots interval values too close". Returns
    ``(i, k_i, k_(i+1))`` (i indexes the distinct knots) of the first pair that breaks it.

    >>> knot_spacing_problem([0.0, 0.5, 1.0]) is None
    True
    >>> knot_spacing_problem([-1.0, -1.0 + 2.0 ** -52, 1.0])  # 1 ulp above -1 is not enough: 2 ulps of |-1| needed
    (0, -1.0, -0.9999999999999998)
    """
    knots = np.unique(np.asarray(values, dtype=float))
    close = np.flatnonzero(np.diff(knots) <= np.spacing(np.abs(knots[:-1])))
    if close.size == 0:
        return None
    index = int(close[0])
    return index, float(knots[index]), float(knots[index + 1])


def derivative_scale(largest_pole: float, degree: int, shortest_span: float) -> float:
    """max|P| (2 d / L)^d, computed in logarithms (inf when it passes float64), for :data:`MAX_DERIVATIVE_SCALE`.

    >>> derivative_scale(1.0, 2, 1.0)
    16.0
    >>> derivative_scale(1.0, 25, 1e-20) > MAX_DERIVATIVE_SCALE
    True
    """
    if largest_pole == 0.0:
        return 0.0
    exponent = math.log2(largest_pole) + degree * (math.log2(2 * degree) - math.log2(shortest_span))
    return 2.0**exponent if exponent < 1023 else math.inf


def check_flag(value: Any, name: str) -> bool:
    """``value`` if it is True or False (a numpy bool too), else :class:`~polarcad.InvalidParameterError` naming it.

    >>> check_flag(True, "extrapolate")
    True
    >>> check_flag("yes", "extrapolate")
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: extrapolate must be True or False, got 'yes' (str)
    """
    if not isinstance(value, (bool, np.bool_)):
        raise InvalidParameterError(f"{name} must be True or False, got {value!r} ({type(value).__name__})")
    return bool(value)


def check_point_magnitude(point: Any, what: str) -> None:
    """Refuse a point whose coordinates are not finite or exceed :data:`MAX_COORDINATE` (before OCCT builds on it).

    >>> check_point_magnitude([1.0, 2.0, 3.0], "the piece's start")
    >>> check_point_magnitude([1e200, 0.0, 0.0], "the piece's start")
    Traceback (most recent call last):
    ...
    polarcad.errors.NumericalOverflowError: the piece's start (1e+200, 0.0, 0.0) has a coordinate of magnitude 1e+200: expected
    at most 1e+150 (polarcad.occt.helpers.MAX_COORDINATE), beyond which OCCT's distances and evaluations overflow
    """
    coordinates = [float(value) for value in point]
    largest = max(abs(value) for value in coordinates)
    if not largest <= MAX_COORDINATE:  # NaN too
        raise NumericalOverflowError(
            f"{what} {tuple(coordinates)} has a coordinate of magnitude {largest:.6g}: expected at most {MAX_COORDINATE:.6g} "
            "(polarcad.occt.helpers.MAX_COORDINATE), beyond which OCCT's distances and evaluations overflow"
        )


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


def type_name(obj: Any) -> str:
    """OCCT's dynamic type name of ``obj`` (``Geom_Circle``), or its Python type name.

    >>> from OCP.Geom import Geom_Line
    >>> from OCP.gp import gp_Dir, gp_Pnt
    >>> type_name(Geom_Line(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0))), type_name(3)
    ('Geom_Line', 'int')
    """
    try:
        return str(obj.DynamicType().Name())
    except AttributeError:
        return type(obj).__name__


def xyz(point: Any) -> list[float]:
    """The coordinates of a ``gp_Pnt``, ``gp_Vec``, ``gp_Dir`` or ``gp_XYZ`` as a list of three floats.

    >>> from OCP.gp import gp_Pnt
    >>> xyz(gp_Pnt(1.0, 2.0, 3.0))
    [1.0, 2.0, 3.0]
    """
    return [point.X(), point.Y(), point.Z()]


def poles(geom: Any) -> list[list[float]]:
    """The poles of a ``Geom_BezierCurve`` or ``Geom_BSplineCurve``, as OCCT holds them (nothing checked).

    >>> import polarcad
    >>> poles(polarcad.to_occt(polarcad.BezierCurve([[0.0, 1.0], [2.0, 3.0]])))
    [[0.0, 1.0, 0.0], [2.0, 3.0, 0.0]]
    """
    return [xyz(geom.Pole(i)) for i in range(1, geom.NbPoles() + 1)]


def weights(geom: Any) -> list[float] | None:
    """The weights of a rational ``Geom_BezierCurve`` or ``Geom_BSplineCurve``; None for a polynomial one.

    >>> import polarcad
    >>> weights(polarcad.to_occt(polarcad.BezierCurve([[0.0], [1.0], [2.0]], [1.0, 0.5, 1.0])))
    [1.0, 0.5, 1.0]
    """
    return [geom.Weight(i) for i in range(1, geom.NbPoles() + 1)] if geom.IsRational() else None


def knots(geom: Any) -> list[float]:
    """The distinct knots of a ``Geom_BSplineCurve``, in order.

    >>> import polarcad
    >>> knots(polarcad.to_occt(polarcad.BSplineCurve([[0], [1], [3], [4]], [0, 0, 0, 0.5, 1, 1, 1])))
    [0.0, 0.5, 1.0]
    """
    return [geom.Knot(i) for i in range(1, geom.NbKnots() + 1)]


def multiplicities(geom: Any) -> list[int]:
    """The multiplicity of each distinct knot of a ``Geom_BSplineCurve``.

    >>> import polarcad
    >>> multiplicities(polarcad.to_occt(polarcad.BSplineCurve([[0], [1], [3], [4]], [0, 0, 0, 0.5, 1, 1, 1])))
    [3, 1, 3]
    """
    return [geom.Multiplicity(i) for i in range(1, geom.NbKnots() + 1)]


def knot_vector(geom: Any) -> list[float]:
    """The full knot vector of a ``Geom_BSplineCurve``: every knot repeated by its multiplicity.

    >>> import polarcad
    >>> knot_vector(polarcad.to_occt(polarcad.BSplineCurve([[0], [1], [3], [4]], [0, 0, 0, 0.5, 1, 1, 1])))
    [0.0, 0.0, 0.0, 0.5, 1.0, 1.0, 1.0]
    """
    return [knot for knot, count in zip(knots(geom), multiplicities(geom), strict=True) for _ in range(count)]


@contextlib.contextmanager
def quiet_messenger() -> Iterator[None]:
    """Silence OCCT's default messenger (its transfer statistics go to stdout) and restore it after.

    >>> with quiet_messenger():
    ...     pass
    """
    printers = list(Message.DefaultMessenger_s().Printers())
    levels = [printer.GetTraceLevel() for printer in printers]
    for printer in printers:
        printer.SetTraceLevel(Message_Gravity.Message_Fail)
    try:
        yield
    finally:
        for printer, level in zip(printers, levels, strict=True):
            printer.SetTraceLevel(level)
