"""polarcad: exact control polygons of any piece of a curve, through its polar form.

The public API is re-exported here; importing polarcad imports no CAD package
(OCP, build123d and CadQuery are loaded by the functions that need them).

>>> import polarcad
>>> curve = polarcad.BezierCurve([[2.0, -1.0], [3.0, 4.0], [1.0, 3.0]])
>>> curve.segment(0.5, 1.0).points
array([[2.25, 2.5 ],
       [2.  , 3.5 ],
       [1.  , 3.  ]])
"""

from polarcad.core import (
    BezierCurve,
    BezierSurface,
    BSplineCurve,
    BSplineSurface,
    Intersection,
    NLITable,
    PointsLike,
    RationalSegments,
    Reduced,
    blossom,
    intersect,
    join,
)
from polarcad.errors import (
    DegenerateCurveError,
    DegreeLimitError,
    InvalidCurveError,
    InvalidParameterError,
    MissingDependencyError,
    NumericalOverflowError,
    OcctError,
    PolarcadError,
    StepError,
    UnsupportedCurveError,
    UnsupportedOperationError,
    VerificationError,
)
from polarcad.interop import export_step, from_occt, import_step, to_occt, to_topods_edge, to_topods_face, verify_step

__version__ = "0.1.0"

__all__ = [
    "BezierCurve",
    "BSplineCurve",
    "BezierSurface",
    "BSplineSurface",
    "NLITable",
    "RationalSegments",
    "PointsLike",
    "blossom",
    "intersect",
    "Intersection",
    "join",
    "Reduced",
    "to_occt",
    "from_occt",
    "to_topods_edge",
    "to_topods_face",
    "export_step",
    "import_step",
    "verify_step",
    "PolarcadError",
    "InvalidCurveError",
    "InvalidParameterError",
    "NumericalOverflowError",
    "UnsupportedOperationError",
    "MissingDependencyError",
    "DegenerateCurveError",
    "DegreeLimitError",
    "UnsupportedCurveError",
    "OcctError",
    "StepError",
    "VerificationError",
    "__version__",
]
