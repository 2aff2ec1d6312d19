"""Where on an edge: the conventions for naming a place on it, its direction, and the map of its parameters.

Every cutting call of polarcad (the adapters' ``trim``, ``polarcad trim`` and
``polarcad plot``) names the ends of a piece in one of five conventions, the
same names everywhere (:data:`BY`):

==============  ===========================================================================
``by``          a position is ...
==============  ===========================================================================
``parameter``   the native parameter u of the edge's OCCT curve (an angle on a circle);
                CadQuery's ``Edge.trim`` and ``positionAt(mode="parameter")``
``normalized``  (u - first) / (last - first) over the edge's range, 0 at the edge's start
                and 1 at its end (in the edge's direction)
``length``      the arc length from the edge's start (build123d's ``PositionMode.LENGTH``)
``fraction``    the fraction of the edge's arc length from its start: build123d's
                ``Edge.trim`` / ``position_at``, CadQuery's ``positionAt(mode="length")``
``point``       a point on the edge (within its tolerance): the closest point
==============  ===========================================================================

Direction: positions along the edge (``normalized``, ``length``, ``fraction``)
are measured from the edge's start as the framework shows it, i.e. with the
edge's orientation applied (``TopAbs_REVERSED`` runs from the curve's last
parameter to its first) unless ``oriented=False``; a native parameter names a
place whatever the orientation.

Range: a position outside the edge is an error naming the range in the
convention's own units, unless ``extrapolate=True`` (the edge's curve extends);
a closed periodic edge (a whole circle or ellipse, a periodic B-spline over one
period) wraps instead: any positions, the piece running from start to end
across the seam, at most one period long.

:class:`ParameterMap` is the map between the native parameter u and the
parameter t of polarcad's curve of the edge (:func:`polarcad.occt.convert.from_occt`):
affine for Bezier curves, lines and parabolas, the identity for B-splines,
and for circles, ellipses and hyperbolas exactly
tan((u - m) / 2) = tan(h / 2) (2 s - 1) (tanh for hyperbolas) on each rational
piece of native half-width h, middle m and local parameter s in [0, 1].
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from polarcad.core.types import BY, By
from polarcad.errors import InvalidParameterError
from polarcad.occt import convert
from polarcad.occt.helpers import check_flag, type_name
from polarcad.occt.maps import ULPS, EdgeCurve, ParameterMap, forward_map, on_range
from polarcad.occt.places import Source, into_range, past, position, source_of

from OCP.Geom import Geom_Circle, Geom_Line

__all__ = ["BY", "By", "ParameterMap", "EdgeCurve", "edge_curve", "parameter_map", "native_parameters"]

LENGTH_EPS = 256
"""A length L given for the edge's end may differ from polarcad's by its uncertainty: by='length' positions past L
by at most 4 ulp + max(the certified bound, 256 eps L) (what certified lengths of rational curves reach) are L."""


def edge_curve(obj: Any, *, oriented: bool = False, extrapolate: bool = False) -> EdgeCurve:
    """The exact curve of an edge on its range (:func:`~polarcad.occt.convert.from_occt`) with its :class:`ParameterMap`.

    ``oriented``: the curve runs as the edge does (reversed for ``TopAbs_REVERSED``).
    ``extrapolate``: as :func:`~polarcad.occt.convert.from_occt`'s.

    Examples
    --------
    >>> import math
    >>> from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    >>> from OCP.Geom import Geom_Circle
    >>> from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt
    >>> circle = Geom_Circle(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2.0)
    >>> arc = edge_curve(BRepBuilderAPI_MakeEdge(circle, 0.0, math.pi).Edge().Reversed(), oriented=True)
    >>> arc.map.kind, arc.map.reversed, arc.at_native(math.pi / 6).round(12).tolist()
    ('circular', True, [1.732050807569, 1.0, 0.0])
    """
    check_flag(oriented, "oriented")
    source = source_of(obj)
    curve = convert.from_occt(obj, extrapolate=extrapolate)
    mapping = forward_map(source, curve)
    if oriented and source.reversed:
        return EdgeCurve(curve.reverse(), dataclasses.replace(mapping, reversed=True))
    return EdgeCurve(curve, mapping)


def parameter_map(obj: Any, *, oriented: bool = False) -> ParameterMap:
    """The :class:`ParameterMap` of :func:`edge_curve`'s curve of ``obj``.

    >>> import polarcad
    >>> parameter_map(polarcad.to_topods_edge(polarcad.BezierCurve([[0.0], [4.0]]))).kind
    'affine'
    """
    return edge_curve(obj, oriented=oriented).map


_MEASURED = (Geom_Line, Geom_Circle)
"""Kinds whose arc length is closed-form (constant speed): fraction = normalized, length = fraction L."""


class _Places:
    """One edge's positions -> native parameters (its curve and length computed once, when first needed)."""

    def __init__(self, source: Source, backwards: bool, extrapolate: bool, by: By) -> None:
        self.source, self.backwards, self.extrapolate, self.by = source, backwards, extrapolate, by
        self._curve: EdgeCurve | None = None
        self._length: tuple[float, float] | None = None

    @property
    def curve(self) -> EdgeCurve:
        if self._curve is None:
            curve = convert.piece(self.source.geom, self.source.first, self.source.last, what=f"{self.source.what}'s range")
            self._curve = EdgeCurve(curve, forward_map(self.source, curve))
        return self._curve

    @property
    def length(self) -> float:
        """The edge's arc length: closed-form on lines and circles, else polarcad's certified length."""
        if self._length is None:
            source = self.source
            if isinstance(source.geom, _MEASURED):
                radius = source.geom.Radius() if isinstance(source.geom, Geom_Circle) else 1.0
                length = radius * (source.last - source.first)
                self._length = (length, LENGTH_EPS * length * 2.0**-52)
            else:
                value, bound = self.curve.curve.length(with_bound=True)
                self._length = (float(value), max(float(bound), LENGTH_EPS * float(value) * 2.0**-52))
        return self._length[0]

    def span(self, by: By) -> tuple[float, float]:
        """The range of positions in the convention ``by`` (not ``point``)."""
        if by == "parameter":
            return self.source.first, self.source.last
        return 0.0, (self.length if by == "length" else 1.0)

    def slack(self, by: By) -> float:
        """How far past an end (beyond the 4 ulps) a position is still round-off: the length's uncertainty for lengths."""
        if by != "length":
            return 0.0
        self.length  # noqa: B018 - measured once
        assert self._length is not None
        return self._length[1]

    def inside(self, value: float, name: str, by: By) -> float:
        """``value`` on its range (round-off at the ends clamped), or a clear error (unless extrapolating)."""
        low, high = self.span(by)
        result = float(on_range(np.array(value), low, high, self.slack(by)))
        if low <= result <= high:
            return result
        if not self.extrapolate:
            raise InvalidParameterError(
                f"{name} {value!r} lies outside {self.source.what}'s range [{low!r}, {high!r}] (by={by!r}, "
                f"{past(value, low, high)}); pass extrapolate=True (`--extrapolate` on the command line) "
                "to extend its curve"
            )
        if by in ("length", "fraction") and not isinstance(self.source.geom, _MEASURED):
            raise InvalidParameterError(
                f"{name} {value!r} lies outside {self.source.what}'s range [{low!r}, {high!r}] (by={by!r}): "
                f"extrapolate=True extends a {type_name(self.source.geom)} only by='parameter' or by='normalized' "
                "(polarcad measures no arc length past its ends); by='length' and 'fraction' extend lines and circles"
            )
        return value

    def _along(self, x: float) -> float:
        """The native parameter at the normalized position x of the forward curve."""
        first, last = self.source.first, self.source.last
        return first if x == 0.0 else last if x == 1.0 else first + x * (last - first)

    def native(self, value: float, by: By) -> float:
        """The native parameter of a position already on its range (or extrapolated)."""
        if by == "parameter":
            return value
        if by == "length":
            length = self.length
            value = 1.0 if value == length else value / length
            by = "fraction"
        forward = 1.0 - value if self.backwards else value
        if by == "normalized" or isinstance(self.source.geom, _MEASURED):
            return self._along(forward)
        curve, mapping = self.curve
        low, high = mapping.curve_range
        t = low if forward == 0.0 else high if forward == 1.0 else curve.parameter_at_length(forward, fraction=True)
        return float(mapping.to_native(t))

    def at_point(self, point: np.ndarray, name: str) -> float:
        curve, mapping = self.curve
        t, distance = curve.closest_point(point)
        if distance > self.source.tolerance:
            raise InvalidParameterError(
                f"{name} point {tuple(point.tolist())} lies {distance:.6g} from {self.source.what} (by='point'); "
                f"expected a point on it, within {self.source.tolerance:.3g} (the larger of the edge's "
                "BRep_Tool::Tolerance and Precision::Confusion, 1e-7); points do not extrapolate"
            )
        return float(mapping.to_native(t))


def _open(places: _Places, value: float | np.ndarray, name: str) -> float:
    if isinstance(value, np.ndarray):
        return places.at_point(value, name)
    return places.native(places.inside(value, name, places.by), places.by)


def _open_pair(places: _Places, start: float | np.ndarray, end: float | np.ndarray) -> tuple[float, float]:
    source = places.source
    if places.by == "parameter" and source.geom.IsPeriodic() and isinstance(start, float) and isinstance(end, float):
        moved = into_range(start, end, source.first, source.last, source.geom.Period())
        if moved != (start, end):  # the same places a whole number of periods away: as given
            return float(start), float(end)
    return _open(places, start, "start"), _open(places, end, "end")


def _wrapped(places: _Places, start: float | np.ndarray, end: float | np.ndarray) -> tuple[float, float]:
    """Native (a, b) on a closed periodic edge: any positions, the piece from start to end at most one turn long."""
    by, period = places.by, places.source.geom.Period()
    sign = -1.0 if places.backwards else 1.0
    if isinstance(start, np.ndarray) or isinstance(end, np.ndarray):  # along the edge's direction from start to end
        a, b = (_open(places, value, name) if isinstance(value, np.ndarray) else _reduced(places, value, name)
                for value, name in ((start, "start"), (end, "end")))
        if sign * (b - a) <= 0:
            b += sign * period
        return a, b
    low, high = places.span(by)
    turn = high - low
    if abs(end - start) > turn + ULPS * math.ulp(max(abs(low), abs(high))):
        raise InvalidParameterError(
            f"start {start!r} and end {end!r} (by={by!r}) are more than one turn ({turn!r}) apart: a piece of "
            f"{places.source.what} (closed, its range [{low!r}, {high!r}]) spans at most one turn"
        )
    # start moved by whole turns into [low, high) for a forward piece, (low, high] for a backward one
    turns = math.floor((start - low) / turn) if end > start else math.ceil((start - low) / turn) - 1
    start, end = start - turns * turn, end - turns * turn
    if by == "parameter":
        return start, end
    laps = math.floor((end - low) / turn)
    rest = end - laps * turn
    if laps != 0 and rest - low <= ULPS * math.ulp(max(abs(low), abs(high))) + places.slack(by):
        rest, laps = high, laps - 1  # the seam, reached from below: the range's end
    a = places.native(min(start, high), by)
    return a, places.native(min(max(rest, low), high), by) + laps * sign * period


def _reduced(places: _Places, value: float, name: str) -> float:
    low, high = places.span(places.by)
    return places.native(low + (value - low) % (high - low), places.by)


def native_parameters(
    obj: Any, start: Any, end: Any, *, by: By = "parameter", extrapolate: bool = False, oriented: bool = True
) -> tuple[float, float]:
    """The native parameters (a, b) of the edge's curve where the piece from ``start`` to ``end`` begins and ends.

    ``start`` and ``end`` are positions in the convention ``by`` (:data:`BY`);
    a point (a sequence of 2 or 3 numbers, a numpy array, an object with
    ``.X .Y .Z`` or ``toTuple()``) is a point whatever ``by``.
    a > b when the piece runs against the curve. ``oriented``: positions along
    the edge (normalized, length, fraction) start at the edge's start as it is
    oriented (``TopAbs_REVERSED``: its curve's last parameter); False: at its
    curve's first parameter.

    Arc length: closed-form on lines and circles (fraction = normalized; length
    = fraction of R (last - first)), otherwise polarcad's certified arc length
    of the exact curve (:meth:`~polarcad.BezierCurve.length`,
    ``parameter_at_length``) mapped by :class:`ParameterMap`. Points: the
    closest point of the exact curve, refused farther than the edge's
    tolerance (max(``BRep_Tool::Tolerance``, 1e-7)).

    Range: each position must lie on the edge ([first, last] for parameters,
    [0, 1] normalized and fraction, [0, L] length); within 4 ulps of the range's
    magnitude past an end it is put on the end (round-off), farther out it is
    an error naming the range unless ``extrapolate``; native parameters of a
    periodic curve a whole number of periods off the range are moved onto it (parameter and normalized
    on every kind; length and fraction on lines and circles only; points never).
    A closed periodic edge (a whole circle or ellipse, a periodic B-spline over
    one period) wraps: any positions at most one turn apart, the piece runs
    from start to end across the seam if need be (b past ``last``), in the
    direction of end - start (a backward piece from the seam's far side, such
    as fraction 1.0 to 0.25, starts at ``last`` on a forward edge); a piece
    named by a point runs from start in the edge's direction.

    Raises
    ------
    InvalidParameterError
        An unknown ``by``; a start or end not a finite number or point (naming
        which), or a number with ``by="point"``; start and end at the same
        place; a position off the edge.
    UnsupportedCurveError
        Not an edge or curve polarcad converts.

    Examples
    --------
    >>> import polarcad
    >>> line = polarcad.to_topods_edge(polarcad.BezierCurve([[0.0, 0.0], [10.0, 0.0]]))
    >>> native_parameters(line, 0.25, 0.75, by="fraction"), native_parameters(line, (2, 0), (5, 0))
    ((0.25, 0.75), (0.2, 0.5))
    >>> native_parameters(line.Reversed(), 0.25, 1.0, by="normalized")
    (0.75, 0.0)
    """
    if by not in BY:
        raise InvalidParameterError(f"by must be one of {', '.join(map(repr, BY))}, got {by!r}")
    check_flag(extrapolate, "extrapolate")
    check_flag(oriented, "oriented")
    first_value, second_value = position(start, "start"), position(end, "end")
    for name, found in (("start", first_value), ("end", second_value)):
        if by == "point" and not isinstance(found, np.ndarray):
            raise InvalidParameterError(
                f"by='point' takes points (2 or 3 numbers, or a framework vector), got {name} = {found!r}; "
                f"a number is a position in one of {', '.join(map(repr, BY[:4]))}"
            )
    source = source_of(obj)
    places = _Places(source, bool(oriented) and source.reversed, bool(extrapolate), by)
    if source.closed:
        a, b = _wrapped(places, first_value, second_value)
    else:
        a, b = _open_pair(places, first_value, second_value)
    if a == b:
        raise InvalidParameterError(
            f"start {start!r} and end {end!r} (by={by!r}) name the same place of {source.what} (native parameter "
            f"{a!r}): a piece needs two different ends"
        )
    return float(a), float(b)
