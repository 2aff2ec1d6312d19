"""The type aliases of polarcad's public signatures.

The README promises Fraction input (exact arithmetic); numpy's ``ArrayLike``
does not admit :class:`fractions.Fraction` in nested sequences, so these
aliases spell out what the public edge (:mod:`polarcad.core._checks`) accepts:
numpy arrays, and (nested) sequences of floats, ints, numpy numbers and
Fractions; a control point may also be a CAD framework's vector
(:class:`TupleVector`: CadQuery; :class:`XYZVector`: build123d), read without
importing the framework.

>>> from fractions import Fraction
>>> from polarcad.core.types import PointsLike
>>> points: PointsLike = [[Fraction(1), Fraction(1, 2)], [0, 1.5]]
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from decimal import Decimal
from fractions import Fraction
from typing import Literal, Protocol, TypeAlias

import numpy as np

__all__ = [
    "BY",
    "By",
    "IntervalsLike",
    "KnotsLike",
    "ParametersLike",
    "PointLike",
    "PointsLike",
    "Real",
    "Scalar",
    "TupleVector",
    "WeightsLike",
    "XYZVector",
]

Real: TypeAlias = float | Fraction
"""One real number in a curve's arithmetic: float64 (a float) or exact (a Fraction); ints are floats here."""

Scalar: TypeAlias = float | int | Fraction | Decimal | np.floating | np.integer
"""One real number as a user may give it (see :mod:`polarcad.core._numbers`: finite Decimals and numpy floats of every width
convert exactly; booleans, complex numbers, datetime64 / timedelta64 are refused)."""



class TupleVector(Protocol):
    """A vector that gives its coordinates by ``toTuple()`` (CadQuery's ``Vector`` and ``Vertex``)."""

    def toTuple(self) -> tuple[float, ...]:
        """The coordinates."""


class XYZVector(Protocol):
    """A 3-d vector with ``X``, ``Y``, ``Z`` attributes (build123d's ``Vector`` and ``Vertex``)."""

    @property
    def X(self) -> float:
        """The first coordinate."""

    @property
    def Y(self) -> float:
        """The second coordinate."""

    @property
    def Z(self) -> float:
        """The third coordinate."""


PointLike: TypeAlias = np.ndarray | Sequence[Scalar] | Iterable[Scalar] | TupleVector | XYZVector
"""One control point: a row of floats, ints or Fractions, an array, or a framework's vector (3-d)."""

PointsLike: TypeAlias = np.ndarray | Sequence[PointLike] | Iterable[PointLike]
"""Control points ``(number of points, dim)``: an array, or rows of floats, ints or Fractions, or vectors."""

WeightsLike: TypeAlias = np.ndarray | Sequence[Scalar]
"""One real per control point: an array, or a sequence of floats, ints or Fractions."""

KnotsLike: TypeAlias = np.ndarray | Sequence[Scalar]
"""A full knot vector ``(n + d + 2,)``: an array, or a sequence of floats, ints or Fractions."""

ParametersLike: TypeAlias = np.ndarray | Sequence[Scalar]
"""Curve parameters ``(N,)``."""

IntervalsLike: TypeAlias = np.ndarray | Sequence[Sequence[Scalar]]
"""Intervals ``(N, 2)``: rows (a, b)."""


By: TypeAlias = Literal["parameter", "normalized", "length", "fraction", "point"]
"""How a place on an edge is named (``by=`` of every cutting call, ``--by`` on the command line): see :mod:`polarcad.occt.positions`."""

BY: tuple[By, ...] = ("parameter", "normalized", "length", "fraction", "point")
"""The conventions for naming a place on an edge, the one list (the adapters, the occt layer and the CLI read it here,
where no OCP is imported).

>>> BY[-1]
'point'
"""
