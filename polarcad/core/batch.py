"""Moved to :mod:`polarcad.core.kernels.batch`; this module re-exports it for existing imports.

>>> from polarcad.core import batch, kernels
>>> batch.segments is kernels.batch.segments
True
"""

from polarcad.core.kernels.batch import MAX_FAST_DEGREE, evaluate, segments

__all__ = ["MAX_FAST_DEGREE", "evaluate", "segments"]
