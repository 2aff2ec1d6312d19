"""What every polarcad curve shares: value semantics and exact/float conversion, written once.

numpy.polynomial's ``ABCPolyBase`` is the model: the base holds the data
attributes and the behaviour that does not depend on the kind of curve, and
each subclass names what it adds. A curve is its control points, its weights
(or None), its arithmetic (float64 or exact Fractions) and the arrays a
subclass names in :attr:`CurveBase._extra_fields` (a B-spline's ``knots``).
From those alone the base gives immutability, the read-only attributes, the
homogeneous points and the projection back from them, :meth:`~CurveBase.to_exact`,
:meth:`~CurveBase.to_float`, equality, hashing, one ``repr`` formatter and
pickling (``__reduce__`` calls the constructor: points, the extra arrays,
weights, then keeps the weights bit for bit).
"""

from __future__ import annotations

from fractions import Fraction
from typing import Any, ClassVar, Self

import numpy as np

from polarcad.core import _checks
from polarcad.core._numbers import immutable
from polarcad.core.kernels.rational import homogeneous
from polarcad.errors import NumericalOverflowError

__all__ = ["CurveBase"]


def _listing(values: list[str], limit: int) -> str:
    """``[a, b, ...]``, abbreviated to the first three and the last two beyond ``limit`` entries."""
    if len(values) > limit:
        values = values[:3] + ["..."] + values[-2:]
    return "[" + ", ".join(values) + "]"


def _unpickled(cls: type[CurveBase], points: np.ndarray, weights: np.ndarray | None, extras: tuple[np.ndarray, ...]) -> CurveBase:
    """A pickled curve (or surface) rebuilt: every check of its constructor, then its own weights back bit for bit.

    The constructor scales float weights whose largest lies outside [2**-20, 2**20]
    by a power of two (the same curve, other arrays); a piece computed by polarcad
    keeps the weights its kernels gave (``segment(0, 1e7)`` of a rational curve),
    so the pickle restores those (already checked finite and positive) and the
    copy is ``==`` the original.

    >>> import pickle, polarcad
    >>> curve = polarcad.BezierCurve([[0.0], [1.0]], [1.0, 3.0]).segment(0, 1e7)
    >>> pickle.loads(pickle.dumps(curve)) == curve
    True
    """
    checked = cls(points, *extras, weights)  # type: ignore[call-arg]  # each subclass: (points, *extras, weights)
    if weights is None or checked._exact:
        return checked
    return cls._trusted(checked._points, np.array(weights, dtype=np.float64), False, *checked._extras())


class CurveBase:
    """Base of the curve classes: immutable values over ``_points``, ``_weights``, ``_exact`` and the extra arrays.

    A subclass sets ``__slots__`` (holding ``_points``, ``_weights``,
    ``_exact``, one ``_<name>`` per extra field and its caches),
    ``_extra_fields`` (constructor order, between points and weights),
    ``_caches`` (slots reset to None by :meth:`_trusted`), ``_repr_limit`` and
    ``_no_point_hint``, and defines ``degree``.

    Examples
    --------
    >>> import polarcad
    >>> curve = polarcad.BezierCurve([[0.5], [0.25]])
    >>> curve.to_exact().to_float() == curve
    True
    """

    __slots__ = ()

    _points: np.ndarray
    _weights: np.ndarray | None
    _exact: bool
    _extra_fields: ClassVar[tuple[str, ...]] = ()
    _caches: ClassVar[tuple[str, ...]] = ()
    _repr_limit: ClassVar[int] = 6
    _no_point_hint: ClassVar[str] = ""

    # ------------------------------------------------------------------ construction
    @classmethod
    def _trusted(cls, points: np.ndarray, weights: np.ndarray | None, exact: bool, *extras: np.ndarray) -> Self:
        """A curve from arrays polarcad computed itself (already checked): no copy, the arrays are frozen."""
        curve = object.__new__(cls)
        curve._assign(points, weights, exact, *extras)
        return curve

    def _assign(self, points: np.ndarray, weights: np.ndarray | None, exact: bool, *extras: np.ndarray) -> None:
        """Set the arrays of a new curve, the extra fields in order, and empty its caches.

        Each array is stored in memory nobody can make writable
        (:func:`polarcad.core._numbers.immutable`: ``curve.points.setflags(write=True)``
        raises). On the hot path of every operation (``bezier_pieces`` makes one
        curve per span): no loop runs for a class without extra fields or caches.
        """
        setter = object.__setattr__
        setter(self, "_points", immutable(points))
        setter(self, "_weights", None if weights is None else immutable(weights))
        setter(self, "_exact", exact)
        if extras or self._caches:
            for name, array in zip(self._extra_fields, extras, strict=True):
                setter(self, f"_{name}", immutable(array))
            for name in self._caches:
                setter(self, name, None)

    def _extras(self) -> tuple[np.ndarray, ...]:
        return tuple(getattr(self, f"_{name}") for name in self._extra_fields)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"{type(self).__name__} is immutable: cannot set {name!r}")

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"{type(self).__name__} is immutable: cannot delete {name!r}")

    # ------------------------------------------------------------------ attributes
    @property
    def degree(self) -> int:
        """The polynomial degree d (each subclass says how it follows from its arrays)."""
        raise NotImplementedError

    @property
    def dim(self) -> int:
        """The dimension of the space the curve lives in."""
        return self._points.shape[1]

    @property
    def points(self) -> np.ndarray:
        """The control points, a read-only ``(number of points, dim)`` array."""
        return self._points

    @property
    def weights(self) -> np.ndarray | None:
        """The weights (read-only, one per control point), or None for a polynomial curve."""
        return self._weights

    @property
    def is_rational(self) -> bool:
        """True when the curve has weights."""
        return self._weights is not None

    @property
    def is_exact(self) -> bool:
        """True when the curve computes with Fractions."""
        return self._exact

    @property
    def homogeneous_points(self) -> np.ndarray:
        """(w_i P_i, w_i) as a ``(number of points, dim + 1)`` array; (P_i, 1) for a polynomial curve.

        >>> import polarcad
        >>> polarcad.BezierCurve([[1.0, 2.0], [3.0, 4.0]], weights=[2.0, 1.0]).homogeneous_points
        array([[2., 4., 2.],
               [3., 4., 1.]])
        """
        return _checks.frozen(homogeneous(self._points, self._weights, self._exact))

    def _values(self) -> np.ndarray:
        """The array the kernels run on: the points, or the homogeneous points."""
        return self.homogeneous_points if self._weights is not None else self._points

    def _project(self, values: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
        """Split kernel results (..., dim or dim + 1) into points and weights; a zero weight is an error."""
        if self._weights is None:
            return values, None
        return _checks.split_homogeneous(values, self._no_point_hint)

    # ------------------------------------------------------------------ conversions
    def to_exact(self) -> Self:
        """The same curve in exact arithmetic (each float converted exactly).

        >>> import polarcad
        >>> polarcad.BezierCurve([[0.5], [0.25]]).to_exact().points[:, 0].tolist()
        [Fraction(1, 2), Fraction(1, 4)]
        """
        if self._exact:
            return self
        exact = np.vectorize(Fraction, otypes=[object])
        weights = None if self._weights is None else exact(self._weights)
        return self._trusted(exact(self._points), weights, True, *(exact(array) for array in self._extras()))

    def to_float(self) -> Self:
        """The same curve in float64 (each Fraction rounded to nearest).

        The weights are first scaled exactly by a power of two as a float curve's
        are (:func:`polarcad.core._checks.normalized_weights`: the same curve),
        so tiny or huge Fraction weights keep their precision. A value beyond
        float64's range is a :class:`~polarcad.NumericalOverflowError` naming it.

        >>> import polarcad
        >>> from fractions import Fraction
        >>> polarcad.BezierCurve([[Fraction(1, 3)], [Fraction(1)]]).to_float().points[:, 0]
        array([0.33333333, 1.        ])
        >>> polarcad.BezierCurve([[Fraction(0)], [Fraction(1)]], [Fraction(1, 2**1400)] * 2).to_float().weights
        array([1., 1.])
        """
        if not self._exact:
            return self
        points = _checks.float_array(self._points, "the float64 points")
        weights = None
        if self._weights is not None:
            largest = max(self._weights)
            scale = Fraction(1)
            if not 2**-20 <= largest <= 2**20:  # as normalized_weights scales: exactly, the largest into [1, 2)
                exponent = largest.numerator.bit_length() - largest.denominator.bit_length()
                scale = Fraction(2) ** -exponent
            scaled = np.array([w * scale for w in self._weights], dtype=object)
            weights = _checks.normalized_weights(_checks.float_array(scaled, "the float64 weights"))
            if not bool((weights > 0).all()):
                raise NumericalOverflowError(
                    f"the float64 weights underflowed to 0: the weights' ratio largest / smallest exceeds 2**512 "
                    f"(MAX_WEIGHT_RATIO), got {largest} / {min(self._weights)}"
                )
        extras = [_checks.float_array(array, f"the float64 {name}") for name, array in zip(self._extra_fields, self._extras(), strict=True)]
        return self._trusted(points, weights, False, *extras)

    # ------------------------------------------------------------------ value semantics
    def __eq__(self, other: object) -> bool:
        if not isinstance(other, type(self)):
            return NotImplemented
        if self._exact != other._exact or self._points.shape != other._points.shape:
            return False
        if (self._weights is None) != (other._weights is None):
            return False
        mine, theirs = self._extras(), other._extras()
        if any(a.shape != b.shape for a, b in zip(mine, theirs, strict=True)):
            return False
        same = bool(np.array_equal(self._points, other._points))
        same = same and all(bool(np.array_equal(a, b)) for a, b in zip(mine, theirs, strict=True))
        if self._weights is None or other._weights is None:
            return same
        return same and bool(np.array_equal(self._weights, other._weights))

    def __hash__(self) -> int:
        weights = None if self._weights is None else tuple(self._weights.tolist())
        extras = tuple(tuple(array.tolist()) for array in self._extras())
        return hash((self._exact, self._points.shape, tuple(self._points.ravel().tolist()), extras, weights))

    def __repr__(self) -> str:
        kind = "rational" if self._weights is not None else "polynomial"
        arithmetic = "exact" if self._exact else "float64"
        limit = self._repr_limit
        rows = [f"[{', '.join(_checks.format_number(x) for x in row)}]" for row in self._points]
        fields = [f"points={_listing(rows, limit)}"]
        for name, array in zip(self._extra_fields, self._extras(), strict=True):
            fields.append(f"{name}={_listing([_checks.format_number(x) for x in array], limit)}")
        if self._weights is not None:
            fields.append(f"weights={_listing([_checks.format_number(w) for w in self._weights], limit)}")
        return f"{type(self).__name__}(degree={self.degree}, dim={self.dim}, {kind}, {arithmetic}, {', '.join(fields)})"

    def __reduce__(self) -> tuple[Any, ...]:
        """Pickled through the checked constructor, the weights kept as they are (:func:`_unpickled`)."""
        return (_unpickled, (type(self), self._points, self._weights, self._extras()))
