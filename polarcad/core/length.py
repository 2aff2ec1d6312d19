"""Arc length with a certified error bound: ``length(a, b)`` and its inverse ``parameter_at_length``.

The methods live on a mixin that both curve classes inherit (through
:class:`polarcad.core.queries.CurveQueries`), so each is written once for Bezier and
B-spline curves, polynomial and rational.
"""

from __future__ import annotations

from polarcad.core.base import CurveBase

__all__ = ["LengthMixin"]


class LengthMixin(CurveBase):
    """The methods of :mod:`polarcad.core.length` (a mixin of both curve classes).

    Examples
    --------
    >>> import polarcad
    >>> issubclass(polarcad.BezierCurve, LengthMixin)
    True
    """

    __slots__ = ()
