"""What :mod:`polarcad.occt.positions` reads of an edge (its curve, range, direction, tolerance) and of a position.

A position is a number (in the convention ``by`` names) or a point: a
sequence of 2 or 3 numbers (2: z = 0), a numpy array, or a framework vector
(duck-typed: ``.X .Y .Z`` as build123d's ``Vector``, ``toTuple()`` as
CadQuery's; no framework is imported).
"""

from __future__ import annotations

import math
import numbers
from typing import Any, NamedTuple

import numpy as np

from polarcad.errors import InvalidParameterError, UnsupportedCurveError
from polarcad.occt import compat, convert
from polarcad.occt.helpers import CONFUSION, type_name

from OCP.BRep import BRep_Tool
from OCP.Geom import Geom_BezierCurve, Geom_Hyperbola, Geom_Line, Geom_Parabola
from OCP.TopoDS import TopoDS_Shape

__all__ = ["Source", "source_of", "position", "into_range", "past"]


class Source(NamedTuple):
    """An edge's (or curve's) located untrimmed OCCT curve, its range and what the positions need of it."""

    geom: Any
    first: float
    last: float
    reversed: bool
    """The edge is ``TopAbs_REVERSED``: it runs from ``last`` to ``first``."""
    tolerance: float
    """How far a point may lie from the edge: max(``BRep_Tool::Tolerance``, ``Precision::Confusion`` 1e-7)."""
    closed: bool
    """A periodic curve (circle, ellipse, periodic B-spline) over one whole period: positions wrap."""
    what: str
    """``"the edge"`` or ``"the Geom_..."``: how messages name it."""


def source_of(obj: Any) -> Source:
    """The :class:`Source` of an edge, ``Geom_TrimmedCurve`` or bare curve.

    A bare curve's range: a Bezier curve's [0, 1], a B-spline's domain, a circle's or ellipse's period;
    bare lines, parabolas and hyperbolas are infinite: refused.

    >>> import polarcad
    >>> source_of(polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [4.0]])).Reversed())[1:4]
    (0.0, 1.0, True)
    """
    geom, first, last = convert.native_curve(obj)
    is_edge = isinstance(obj, TopoDS_Shape)
    what = "the edge" if is_edge else f"the {type_name(obj)}"
    if first is None or last is None:
        if isinstance(geom, (Geom_Line, Geom_Parabola, Geom_Hyperbola)):
            raise UnsupportedCurveError(
                f"a bare {type_name(geom)} is infinite: give a Geom_TrimmedCurve or an edge with a finite range"
            )
        first, last = (0.0, 1.0) if isinstance(geom, Geom_BezierCurve) else (geom.FirstParameter(), geom.LastParameter())
    tolerance = max(BRep_Tool.Tolerance_s(compat.as_edge(obj)), CONFUSION) if is_edge else CONFUSION
    closed = False
    if geom.IsPeriodic():
        period = geom.Period()
        closed = abs((last - first) - period) <= convert.DOMAIN_ULPS * math.ulp(max(abs(first), abs(last), period))
    return Source(geom, float(first), float(last), convert.is_reversed(obj), float(tolerance), closed, what)


def _number(value: Any, what: str) -> float:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise InvalidParameterError(f"{what} must be a finite real number, got {type(value).__name__} {value!r}")
    try:
        number = float(value)
    except OverflowError:
        raise InvalidParameterError(f"{what} must fit in a float64, got {value!r}") from None
    if not math.isfinite(number):
        raise InvalidParameterError(f"{what} must be a finite real number, got {number}")
    return number


def _coordinates(value: Any) -> list[Any] | None:
    if all(hasattr(value, name) for name in ("X", "Y", "Z")):
        return [item() if callable(item) else item for item in (value.X, value.Y, value.Z)]
    if callable(getattr(value, "toTuple", None)):
        return list(value.toTuple())
    if isinstance(value, np.ndarray):
        return list(value) if value.ndim == 1 else None
    if isinstance(value, (list, tuple)):
        return list(value)
    return None


def position(value: Any, name: str) -> float | np.ndarray:
    """A position: a float, or a point as an array of 3 floats; a clear error naming ``name`` otherwise.

    >>> position(0.25, "start"), position((1, 2), "end").tolist()
    (0.25, [1.0, 2.0, 0.0])
    """
    if isinstance(value, (numbers.Real, np.bool_)):
        return _number(value, name)
    coordinates = _coordinates(value)
    if coordinates is None:
        raise InvalidParameterError(
            f"{name} must be a position (a finite real number) or a point (2 or 3 numbers, or a vector with "
            f".X .Y .Z or toTuple()), got {type(value).__name__} {value!r}"
        )
    if len(coordinates) not in (2, 3):
        raise InvalidParameterError(f"{name} as a point must have 2 or 3 coordinates, got {len(coordinates)}: {value!r}")
    point = [_number(item, f"{name}'s coordinate {axis}") for axis, item in zip("xyz", coordinates, strict=False)]
    return np.array(point + [0.0] * (3 - len(point)))


def _on(value: float, low: float, high: float) -> bool:
    slack = convert.DOMAIN_ULPS * math.ulp(max(abs(low), abs(high)))
    return low - slack <= value <= high + slack


def into_range(a: float, b: float, low: float, high: float, period: float) -> tuple[float, float]:
    """(a, b) moved by the same whole number of periods so that both lie on [low, high], if that exists; else as given.

    A periodic curve's native parameter names a place modulo its period (OCCT itself moves an edge's range by
    whole periods: ``MakeEdge(circle, -0.7, 2.9)`` has the range [5.58, 9.18]).

    >>> import math
    >>> [round(value, 12) for value in into_range(-0.7, 2.9, 5.583185307179586, 9.183185307179587, 2 * math.pi)]
    [5.58318530718, 9.18318530718]
    """
    if _on(a, low, high) and _on(b, low, high):
        return a, b
    turns = math.floor((min(a, b) - low) / period)
    for shift in (turns, turns + 1, turns - 1):
        moved = a - shift * period, b - shift * period
        if _on(moved[0], low, high) and _on(moved[1], low, high):
            return moved
    return a, b


def past(value: float, low: float, high: float) -> str:
    """How far ``value`` lies outside [low, high], for messages: in ulps of the range's magnitude and as a number.

    >>> past(1.5, 0.0, 1.0)
    '0.5 past its end, 2.2518e+15 ulp of its magnitude 1.0'
    """
    scale = max(abs(low), abs(high))
    distance, side = (low - value, "start") if value < low else (value - high, "end")
    return f"{distance:.6g} past its {side}, {distance / math.ulp(scale):.6g} ulp of its magnitude {scale!r}"
