"""Vectorised kernels: one curve, many parameters or many intervals at once.

Layout: the NLI runs on arrays shaped ``(d + 1, k, N)`` (control point index,
coordinate, batch), so every stage is a few whole-array numpy operations and
there is no Python loop over the N parameters or intervals; results are
returned as C-contiguous ``(N, ...)`` arrays. The same elementwise operations
as the single-parameter kernels run, so each row has the same bits as the
scalar call and the same accuracy bound (:mod:`polarcad.core.blossom`).
"""

from __future__ import annotations

import numpy as np

from polarcad.core import blossom as _blossom

__all__ = ["evaluate", "segments"]


def evaluate(values: np.ndarray, parameters: np.ndarray) -> np.ndarray:
    """De Casteljau at every parameter: ``(d + 1, k)`` values, ``(N,)`` -> ``(N, k)``."""
    result = _blossom.evaluate_kernel(values[:, :, None], parameters)
    return np.ascontiguousarray(np.moveaxis(np.broadcast_to(result, (values.shape[1], parameters.shape[0])), -1, 0))


def segments(values: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """Q_i = F[a^(d-i), b^i] per interval: ``(d + 1, k)``, ``(N,)``, ``(N,)`` -> ``(N, d + 1, k)``."""
    count = starts.shape[0]
    result = _blossom.segment_kernel(values[:, :, None], starts, ends)
    result = np.broadcast_to(result, (values.shape[0], values.shape[1], count))
    return np.ascontiguousarray(np.moveaxis(result, -1, 0))
