"""Where two curves meet, and where one crosses itself: :func:`intersect` and ``self_intersections``.

``self_intersections`` lives on a mixin that both curve classes inherit (through
:class:`polarcad.core.queries.CurveQueries`), so it is written once for Bezier and
B-spline curves, polynomial and rational.
"""

from __future__ import annotations

from polarcad.core.base import CurveBase

__all__ = ["IntersectMixin"]


class IntersectMixin(CurveBase):
    """The methods of :mod:`polarcad.core.intersect` (a mixin of both curve classes).

    Examples
    --------
    >>> import polarcad
    >>> issubclass(polarcad.BezierCurve, IntersectMixin)
    True
    """

    __slots__ = ()
