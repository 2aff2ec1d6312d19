"""What every polarcad curve shares: immutability and the control-point attributes."""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["CurveValue"]


class CurveValue:
    """Base of the curve classes: read-only attributes over ``_points``, ``_weights``, ``_exact``."""

    __slots__ = ()

    _points: np.ndarray
    _weights: np.ndarray | None
    _exact: bool

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"{type(self).__name__} is immutable: cannot set {name!r}")

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"{type(self).__name__} is immutable: cannot delete {name!r}")

    @property
    def dim(self) -> int:
        """The dimension of the space the curve lives in."""
        return self._points.shape[1]

    @property
    def points(self) -> np.ndarray:
        """The control points, a read-only ``(number of points, dim)`` array."""
        return self._points

    @property
    def weights(self) -> np.ndarray | None:
        """The weights (read-only, one per control point), or None for a polynomial curve."""
        return self._weights

    @property
    def is_rational(self) -> bool:
        """True when the curve has weights."""
        return self._weights is not None

    @property
    def is_exact(self) -> bool:
        """True when the curve computes with Fractions."""
        return self._exact
