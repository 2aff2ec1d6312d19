"""Derivatives and the differential geometry of a curve, and its reparametrization.

``derivatives``, ``derivative(order)``, ``tangent``, ``normal``, ``binormal``, ``curvature``,
``torsion``, ``reparametrize``.

The methods live on a mixin that both curve classes inherit (through
:class:`polarcad.core.queries.CurveQueries`), so each is written once for Bezier and
B-spline curves, polynomial and rational.
"""

from __future__ import annotations

from polarcad.core.base import CurveBase

__all__ = ["DifferentialMixin"]


class DifferentialMixin(CurveBase):
    """The methods of :mod:`polarcad.core.differential` (a mixin of both curve classes).

    Examples
    --------
    >>> import polarcad
    >>> issubclass(polarcad.BezierCurve, DifferentialMixin)
    True
    """

    __slots__ = ()
