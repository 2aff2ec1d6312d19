"""The mathematical core: numpy and the standard library only, no CAD package."""

from polarcad.core.bezier import BezierCurve, NLITable, RationalSegments
from polarcad.core.blossom import blossom
from polarcad.core.bspline import BSplineCurve

__all__ = ["BSplineCurve", "BezierCurve", "NLITable", "RationalSegments", "blossom"]
