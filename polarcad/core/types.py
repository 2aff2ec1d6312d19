"""The type aliases of polarcad's public signatures.

The README promises Fraction input (exact arithmetic); numpy's ``ArrayLike``
does not admit :class:`fractions.Fraction` in nested sequences, so these
aliases spell out what the public edge (:mod:`polarcad.core._checks`) accepts:
numpy arrays, and (nested) sequences of floats, ints, numpy numbers and
Fractions.

>>> from fractions import Fraction
>>> from polarcad.core.types import PointsLike
>>> points: PointsLike = [[Fraction(1), Fraction(1, 2)], [0, 1.5]]
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction
from typing import TypeAlias

import numpy as np

__all__ = ["IntervalsLike", "KnotsLike", "ParametersLike", "PointsLike", "Real", "Scalar", "WeightsLike"]

Real: TypeAlias = float | Fraction
"""One real number in a curve's arithmetic: float64 (a float) or exact (a Fraction); ints are floats here."""

Scalar: TypeAlias = float | int | Fraction | np.floating | np.integer
"""One real number as a user may give it."""

PointsLike: TypeAlias = np.ndarray | Sequence[Sequence[Scalar]] | Sequence[np.ndarray]
"""Control points ``(number of points, dim)``: an array, or rows of floats, ints or Fractions."""

WeightsLike: TypeAlias = np.ndarray | Sequence[Scalar]
"""One real per control point: an array, or a sequence of floats, ints or Fractions."""

KnotsLike: TypeAlias = np.ndarray | Sequence[Scalar]
"""A full knot vector ``(n + d + 2,)``: an array, or a sequence of floats, ints or Fractions."""

ParametersLike: TypeAlias = np.ndarray | Sequence[Scalar]
"""Curve parameters ``(N,)``."""

IntervalsLike: TypeAlias = np.ndarray | Sequence[Sequence[Scalar]]
"""Intervals ``(N, 2)``: rows (a, b)."""
