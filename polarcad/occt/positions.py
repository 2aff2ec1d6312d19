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

from dataclasses import dataclass
from typing import Any, Literal, NamedTuple

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve

__all__ = ["BY", "By", "ParameterMap", "EdgeCurve", "edge_curve", "parameter_map", "native_parameters"]

By = Literal["parameter", "normalized", "length", "fraction", "point"]
BY: tuple[By, ...] = ("parameter", "normalized", "length", "fraction", "point")
"""The conventions for naming a place on an edge, in every cutting call and on the command line (``--by``)."""

Curve = BezierCurve | BSplineCurve


@dataclass(frozen=True)
class ParameterMap:
    """The map between the native parameter u of an edge's OCCT curve and the parameter t of polarcad's curve of it.

    ``kind``: ``"identity"`` (B-splines), ``"affine"`` (Bezier curves, lines,
    parabolas), ``"circular"`` (circles, ellipses), ``"hyperbolic"``
    (hyperbolas). The curve is the one :func:`edge_curve` gives with the same
    ``oriented``; ``reversed`` says that it runs against its OCCT curve.
    """

    kind: Literal["identity", "affine", "circular", "hyperbolic"]
    native_range: tuple[float, float]
    """The edge's native range (first, last), first < last."""
    curve_range: tuple[float, float]
    """The domain of polarcad's curve of the edge ([0, 1] for a Bezier curve)."""
    breaks: tuple[float, ...]
    """Native parameters of the rational pieces' ends (conics), increasing; (first, last) otherwise."""
    reversed: bool

    def to_curve(self, u: Any) -> Any:
        """The curve parameter t of native parameter(s) u (float or array, same shape)."""
        raise NotImplementedError

    def to_native(self, t: Any) -> Any:
        """The native parameter u of curve parameter(s) t (float or array, same shape)."""
        raise NotImplementedError


class EdgeCurve(NamedTuple):
    """Polarcad's curve of an edge and the map of its parameter to the edge's native one."""

    curve: Curve
    map: ParameterMap

    def at_native(self, u: Any) -> np.ndarray:
        """The curve's points at native parameter(s) u: ``curve.evaluate(map.to_curve(u))``."""
        return np.asarray(self.curve.evaluate(self.map.to_curve(u)))


def edge_curve(obj: Any, *, oriented: bool = False, extrapolate: bool = False) -> EdgeCurve:
    """The exact curve of an edge on its range (:func:`~polarcad.occt.convert.from_occt`) with its :class:`ParameterMap`.

    ``oriented``: the curve runs as the edge does (reversed for ``TopAbs_REVERSED``).
    """
    raise NotImplementedError


def parameter_map(obj: Any, *, oriented: bool = False) -> ParameterMap:
    """The :class:`ParameterMap` of :func:`edge_curve`'s curve of ``obj``."""
    return edge_curve(obj, oriented=oriented).map


def native_parameters(
    obj: Any, start: Any, end: Any, *, by: By = "parameter", extrapolate: bool = False, oriented: bool = True
) -> tuple[float, float]:
    """The native parameters (a, b) of the edge's curve where the piece from ``start`` to ``end`` begins and ends.

    ``start`` and ``end`` are positions in the convention ``by`` (:data:`BY`);
    a point (a sequence of 2 or 3 numbers) is a point whatever ``by``.
    a > b when the piece runs against the curve. Out of range: see the module docstring.
    """
    raise NotImplementedError
