"""The mathematical core: numpy and the standard library only, no CAD package.

The curve and surface classes and :func:`blossom` check their input and call the
stateless array functions of :mod:`polarcad.core.kernels` (no checks, no
stability promise); :mod:`polarcad.core.types` names what the public
signatures accept (``PointsLike`` admits Fractions).
"""

from polarcad.core.bezier import BezierCurve, NLITable, RationalSegments
from polarcad.core.blossom import blossom
from polarcad.core.bspline import BSplineCurve
from polarcad.core.bspline_surface import BSplineSurface
from polarcad.core.compose import join
from polarcad.core.intersect import Intersection, intersect
from polarcad.core.reduce import Reduced
from polarcad.core.surface import BezierSurface
from polarcad.core.types import PointsLike

__all__ = [
    "BSplineCurve",
    "BSplineSurface",
    "BezierCurve",
    "BezierSurface",
    "Intersection",
    "NLITable",
    "PointsLike",
    "RationalSegments",
    "Reduced",
    "blossom",
    "intersect",
    "join",
]
