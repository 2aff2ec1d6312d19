"""The questions CAD asks of a curve, one mixin per kind of question, inherited by both curve classes.

=========================================  =====================================================
module                                     methods
=========================================  =====================================================
:mod:`polarcad.core.differential`          derivatives, derivative, tangent, normal, binormal,
                                           curvature, torsion, reparametrize
:mod:`polarcad.core.length`                length, parameter_at_length
:mod:`polarcad.core.locate`                bounding_box, closest_point, locate
:mod:`polarcad.core.intersect`             self_intersections (and the function ``intersect``)
:mod:`polarcad.core.reduce`                reduce_degree, remove_knot
=========================================  =====================================================

Each method is written once over :func:`polarcad.core.pieces.bezier_spans` (a
Bezier curve is one span on [0, 1]; a B-spline its Bezier pieces over their
knot intervals) unless a B-spline has a better way of its own.
"""

from __future__ import annotations

from polarcad.core.differential import DifferentialMixin
from polarcad.core.intersect import IntersectMixin
from polarcad.core.length import LengthMixin
from polarcad.core.locate import LocateMixin
from polarcad.core.reduce import ReduceMixin

__all__ = ["CurveQueries"]


class CurveQueries(DifferentialMixin, LengthMixin, LocateMixin, IntersectMixin, ReduceMixin):
    """The base of :class:`~polarcad.BezierCurve` and :class:`~polarcad.BSplineCurve`: value semantics plus the queries.

    Examples
    --------
    >>> import polarcad
    >>> issubclass(polarcad.BSplineCurve, CurveQueries)
    True
    """

    __slots__ = ()
