"""The errors polarcad raises.

Every error is a :class:`PolarcadError`; each narrow subclass is also the
builtin exception a Python user would naturally catch (``ValueError`` for bad
input, ``OverflowError`` for results that do not fit in float64, ...). Every
message says what was expected and what was given.

>>> import polarcad
>>> try:
...     polarcad.BezierCurve([[0.0, 0.0], [float("nan"), 1.0]])
... except polarcad.InvalidCurveError as error:
...     print(error)
control points must be finite, got nan at index (1, 0)
>>> issubclass(polarcad.InvalidCurveError, ValueError)
True
"""

from __future__ import annotations

__all__ = [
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
]


class PolarcadError(Exception):
    """Base class of every error polarcad raises."""


class InvalidCurveError(PolarcadError, ValueError):
    """Control points, weights, coefficients or knots that do not make a curve."""


class InvalidParameterError(PolarcadError, ValueError):
    """A parameter, interval or blossom argument list that is not acceptable."""


class NumericalOverflowError(PolarcadError, OverflowError):
    """A float64 result that overflowed to infinity (or became NaN)."""


class UnsupportedOperationError(PolarcadError, NotImplementedError):
    """An operation that polarcad does not (yet) support for this kind of curve."""


class MissingDependencyError(PolarcadError, ImportError):
    """An optional dependency (a CAD stack, matplotlib, ...) is not installed."""


class DegenerateCurveError(InvalidCurveError):
    """A curve that cannot be an edge: a single point, or all control points equal."""


class DegreeLimitError(PolarcadError, ValueError):
    """A degree above what OCCT accepts (25 for Bezier and B-spline curves)."""


class UnsupportedCurveError(PolarcadError, TypeError):
    """An object that is not (or does not hold) a curve kind polarcad converts."""


class OcctError(PolarcadError, RuntimeError):
    """OCCT refused an operation that polarcad checked beforehand (a bug to report)."""


class StepError(PolarcadError, OSError):
    """A STEP file that could not be read or written: missing, not ISO 10303-21, truncated, or OCCT failed on it.

    The message names the file.
    """


class VerificationError(StepError):
    """A STEP file that did not certify: read back, it is not the shape written (``export_step(..., verify=True)``).

    The message says what did not match, with the numbers; ``certificate`` is the whole
    :class:`~polarcad.occt.step.verify.Certificate` (None when none was made).

    >>> VerificationError("2 faces written, 1 read back").certificate is None
    True
    """

    def __init__(self, message: str, certificate: object = None) -> None:
        super().__init__(message)
        self.certificate = certificate
