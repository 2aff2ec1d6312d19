"""The result types of :class:`polarcad.BezierCurve`'s batch and table methods (re-exported by :mod:`polarcad.core.bezier`).

>>> import polarcad
>>> polarcad.BezierCurve([[0.0], [2.0]]).nli_table(0.5).value
array([1.])
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from polarcad.core.types import Real

__all__ = ["NLITable", "RationalSegments"]


class RationalSegments(NamedTuple):
    """The batch result of :meth:`BezierCurve.segments` for a rational curve.

    Attributes
    ----------
    points : numpy.ndarray, shape (N, d + 1, dim)
        The projected control points of each piece.
    weights : numpy.ndarray, shape (N, d + 1)
        Their weights, all positive.
    """

    points: np.ndarray
    weights: np.ndarray


@dataclass(frozen=True)
class NLITable:
    """The whole nested-linear-interpolation triangle of a blossom evaluation.

    ``stages[0]`` is the control polygon (d + 1 points); ``stages[k]`` holds the
    d + 1 - k points after interpolating with ``parameters[k - 1]``:
    F[u_1 .. u_k, 0^(d-k-j), 1^j] for j = 0 .. d - k, as the polar-forms lecture's diagrams
    draw the table column by column. For a rational curve the stages are the
    projected points and ``weights`` holds their weights.
    """

    parameters: tuple[Real, ...]
    stages: tuple[np.ndarray, ...]
    weights: tuple[np.ndarray, ...] | None = None

    @property
    def value(self) -> np.ndarray:
        """The last point of the triangle: F[u_1, .., u_d]."""
        return self.stages[-1][0]

    def __iter__(self) -> Iterator[np.ndarray]:
        return iter(self.stages)

    def __len__(self) -> int:
        return len(self.stages)
