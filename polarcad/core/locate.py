"""Where a point is on or nearest the curve, and the curve's tight box: ``bounding_box``, ``closest_point``, ``locate``.

The methods live on a mixin that both curve classes inherit (through
:class:`polarcad.core.queries.CurveQueries`), so each is written once for Bezier and
B-spline curves, polynomial and rational.
"""

from __future__ import annotations

from polarcad.core.base import CurveBase

__all__ = ["LocateMixin"]


class LocateMixin(CurveBase):
    """The methods of :mod:`polarcad.core.locate` (a mixin of both curve classes).

    Examples
    --------
    >>> import polarcad
    >>> issubclass(polarcad.BezierCurve, LocateMixin)
    True
    """

    __slots__ = ()
