"""Lean representations: ``reduce_degree`` with a certified deviation bound and (B-splines) ``remove_knot`` with the achieved deviation.

The methods live on a mixin that both curve classes inherit (through
:class:`polarcad.core.queries.CurveQueries`), so each is written once for Bezier and
B-spline curves, polynomial and rational.
"""

from __future__ import annotations

from polarcad.core.base import CurveBase

__all__ = ["ReduceMixin"]


class ReduceMixin(CurveBase):
    """The methods of :mod:`polarcad.core.reduce` (a mixin of both curve classes).

    Examples
    --------
    >>> import polarcad
    >>> issubclass(polarcad.BezierCurve, ReduceMixin)
    True
    """

    __slots__ = ()
