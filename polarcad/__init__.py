"""polarcad: exact control polygons of any piece of a curve, through its polar form.

The public API is re-exported here; importing polarcad imports no CAD package
(OCP, build123d and CadQuery are loaded by the functions that need them).

>>> import polarcad
>>> curve = polarcad.BezierCurve([[2.0, -1.0], [3.0, 4.0], [1.0, 3.0]])
>>> curve.segment(0.5, 1.0).points
array([[2.25, 2.5 ],
       [2.  , 3.5 ],
       [1.  , 3.  ]])

Surfaces are values of the same kind: ``BezierSurface(points, weights=None)`` and
``BSplineSurface(points, u_knots, v_knots, weights=None)``, points ``(m + 1, n + 1, dim)``
with the u index first, exact with Fractions and float64 backward stable (each bound
next to its method). ``patch(a, b, c, d)`` has the control points
F[a^(m-i) b^i ; c^(n-j) d^j] (one reversed interval flips the normal S_u x S_v);
``iso_u`` / ``iso_v`` are exact curves; ``to_occt`` / ``from_occt`` take surfaces and
faces (analytic and periodic faces come back as exact B-splines over their native
parameters) and ``to_topods_face`` makes a valid face edged by the exact iso-curves.

>>> panel = polarcad.BezierSurface([[[0.0, 0.0, 0.0], [0.0, 1.0, 1.0]], [[1.0, 0.0, 1.0], [1.0, 1.0, 0.0]]])
>>> panel.patch(0.5, 1.0, 0.0, 0.5).points[0].tolist()
[[0.5, 0.0, 0.5], [0.5, 0.5, 0.5]]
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
