"""Input checks at the public edge: conversion of user values to polarcad's arrays.

The one array convention (see the README): control points are ``(n + 1, dim)``
arrays; batches add a leading axis. Float curves hold read-only ``float64``
arrays, exact curves read-only ``object`` arrays of :class:`fractions.Fraction`.

The arithmetic of a curve is decided by its points and weights together:

* any :class:`~fractions.Fraction` and no float  -> exact (Fractions everywhere);
* otherwise (floats, ints, numpy numbers)        -> float64;
* Fractions mixed with floats                    -> an error (never mixed silently).

Control points may also be given as the vectors of a CAD framework, without
polarcad importing it (duck typing, :func:`plain_points`): an object with a
callable ``toTuple()`` (CadQuery's ``Vector``, ``Vertex``), one with ``X``,
``Y``, ``Z`` attributes (build123d's ``Vector``, ``Vertex``: 3-d), or any
other non-string iterable of numbers. numpy arrays are taken as they are.
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import Any, Literal

import numpy as np

from polarcad.core._numbers import batch_rows, describe, exact_value, float_value, immutable, number_kind, scalar
from polarcad.core._points import VECTOR_HINT as _VECTOR_HINT
from polarcad.core._points import flat_points, is_point, plain_points, stack_points
from polarcad.errors import InvalidCurveError, InvalidParameterError, NumericalOverflowError

Kind = Literal["exact", "float", "integer"]

__all__ = [
    "batch_rows",
    "describe",
    "as_array",
    "plain_points",
    "stack_points",
    "flat_points",
    "is_point",
    "unit_piece",
    "curve_arrays",
    "format_number",
    "split_homogeneous",
    "combine_kinds",
    "convert",
    "check_finite",
    "as_parameter",
    "as_parameters",
    "check_result",
    "frozen",
    "float_array",
    "MAX_WEIGHT_RATIO",
    "normalized_weights",
    "positive_weights",
    "quiet",
]


def format_number(value: Any) -> str:
    """A number as error messages and reprs show it: a Fraction as ``p/q``, anything else as its float's repr.

    >>> format_number(Fraction(1, 3)), format_number(2)
    ('1/3', '2.0')
    """
    return str(value) if isinstance(value, Fraction) else repr(float(value))


_describe = describe

MAX_NESTING = 2
"""How much deeper than its expected ndim an input may nest before it is refused unread (numpy stops at 32 or 64)."""


def _element_kind(value: Any, what: str, index: tuple[int, ...]) -> Kind:
    if isinstance(value, (bool, np.bool_)):
        raise InvalidCurveError(f"{what} must be real numbers, got the boolean {value!r} at index {index}")
    kind, why = number_kind(value)
    if kind is None or (kind == "float" and not isinstance(value, (float, np.floating))):
        why = why or "expected float, int, Fraction or Decimal"
        raise InvalidCurveError(
            f"{what} must be real numbers (float, int, Fraction or Decimal), got {_describe(value)} at index {index}: {why}"
        )
    return kind


def _expected_shape(ndim: int) -> str:
    return "a 2-d array of shape (number of points, dim)" if ndim == 2 else f"a {ndim}-d array"


def refuse_masked(values: Any, what: str, error: type[Exception]) -> Any:
    """A masked array with no masked entry as its plain data; one with masked entries (missing data) is an error.

    >>> refuse_masked(np.ma.array([1.0, 2.0], mask=[False, True]), "knots", InvalidCurveError)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidCurveError: knots are a numpy masked array with 1 masked entry: a mask means missing data, ...
    """
    if isinstance(values, np.ma.MaskedArray):
        masked = int(np.ma.getmaskarray(values).sum())
        if masked:
            raise error(
                f"{what} are a numpy masked array with {masked} masked entr{'y' if masked == 1 else 'ies'}: a mask means "
                "missing data, and a curve needs every value (fill or drop the masked entries first)"
            )
        return np.asarray(values.data)
    if isinstance(values, (list, tuple)):
        for row in values:
            if isinstance(row, np.ma.MaskedArray):
                refuse_masked(row, what, error)
    return values


def _check_nesting(values: Any, what: str, error: type[Exception], ndim: int) -> None:
    """Refuse (before numpy reads it) nesting deeper than ``ndim`` + :data:`MAX_NESTING`, following first members."""
    depth, current = 0, values
    while isinstance(current, (list, tuple, np.ndarray)) and depth <= ndim + MAX_NESTING:
        if isinstance(current, np.ndarray):
            depth += current.ndim
            break
        if not len(current):
            break
        current, depth = current[0], depth + 1
    if depth > ndim + MAX_NESTING:
        raise error(f"{what} must be {_expected_shape(ndim)}, got sequences nested more than {ndim + MAX_NESTING} deep")


def _object_array(values: Any, what: str, error: type[Exception], hint: str = "", ndim: int = 1) -> np.ndarray:
    """``values`` as an object array; ragged nesting is an error (``hint`` appended), not an array of lists.

    0-d numpy arrays among the values are read as their numbers.
    """
    values = refuse_masked(values, what, error)
    _check_nesting(values, what, error, ndim)
    try:
        array = np.array(values, dtype=object)
    except ValueError as problem:
        raise error(f"{what} must be a rectangular array, got a ragged sequence ({problem}){hint}") from None
    except (RuntimeError, RecursionError):
        raise error(f"{what} must be {_expected_shape(ndim)}, got sequences nested too deep for numpy") from None
    if array.ndim > ndim + MAX_NESTING:
        raise error(f"{what} must be {_expected_shape(ndim)}, got an array of shape {array.shape}")
    for index, value in np.ndenumerate(array):
        if isinstance(value, np.ndarray) and value.ndim == 0:
            if isinstance(value, np.ma.MaskedArray):
                raise error(f"{what} hold a masked value at index {index}: a mask means missing data")
            array[index] = value[()]
        elif isinstance(value, (list, tuple, np.ndarray)):
            raise error(f"{what} must be a rectangular array, got a ragged sequence{hint}")
    return array


def unit_piece(start: Any, end: Any, extrapolate: Any = False) -> tuple[float, float]:
    """The piece [start, end] of a Bezier curve's parameter range [0, 1], checked: ``(start, end)`` as floats.

    Ends outside [0, 1] are refused unless ``extrapolate`` (then the
    polynomial extends); ``start > end`` is the reversed piece.

    >>> unit_piece(0.75, 0.25)
    (0.75, 0.25)
    >>> unit_piece(0.5, 3)
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: end 3.0 lies outside the Bezier curve's parameter range [0, 1];
    pass extrapolate=True to extend the curve
    """
    if not isinstance(extrapolate, (bool, np.bool_)):
        raise InvalidParameterError(f"extrapolate must be True or False, got {_describe(extrapolate)}")
    ends = float(as_parameter(start, False, "start")), float(as_parameter(end, False, "end"))
    for name, value in zip(("start", "end"), ends, strict=True):
        if not extrapolate and not 0.0 <= value <= 1.0:
            raise InvalidParameterError(
                f"{name} {value!r} lies outside the Bezier curve's parameter range [0, 1]; "
                "pass extrapolate=True to extend the curve"
            )
    return ends


quiet = np.errstate(over="ignore", invalid="ignore", divide="ignore")
"""Decorator: float overflow is reported by :func:`check_result`, not as a numpy warning."""


def as_array(values: Any, what: str, ndim: int) -> tuple[np.ndarray, Kind]:
    """Turn ``values`` into an array of ``ndim`` dimensions and tell its kind.

    The array is float64 for numeric numpy input and an object array otherwise;
    it is not yet converted to the curve's arithmetic (see :func:`convert`).
    With ``ndim == 2`` (points), framework vectors are read (:func:`plain_points`).
    Masked arrays with masked entries, nesting deeper than ``ndim`` (+ a little),
    dates and durations, complex numbers and booleans are refused.
    """
    values = refuse_masked(values, what, InvalidCurveError)
    if isinstance(values, np.ndarray) and values.dtype.kind in "fiu":  # the fast path: no per-point work
        array = values
        kind: Kind = "float" if values.dtype.kind == "f" else "integer"
    else:
        vectors = False
        if ndim == 2:
            values, vectors = plain_points(values)
        if isinstance(values, np.ndarray) and values.dtype.kind not in "O":
            raise InvalidCurveError(f"{what} must be real numbers, got an array of dtype {values.dtype}")
        array = _object_array(values, what, InvalidCurveError, _VECTOR_HINT if vectors else "", ndim)
        if array.ndim != ndim:
            raise InvalidCurveError(f"{what} must be {_expected_shape(ndim)}, got an array of shape {array.shape}")
        kinds = {_element_kind(value, what, index) for index, value in np.ndenumerate(array)}
        if "exact" in kinds and "float" in kinds:
            raise InvalidCurveError(
                f"{what} mix Fractions and floats; give all of them as Fractions (exact arithmetic) "
                "or all as floats (float64 arithmetic)"
            )
        kind = "exact" if "exact" in kinds else ("float" if "float" in kinds else "integer")
    if array.ndim != ndim:
        raise InvalidCurveError(f"{what} must be {_expected_shape(ndim)}, got an array of shape {array.shape}")
    if array.size == 0:
        raise InvalidCurveError(f"{what} must not be empty, got an array of shape {array.shape}")
    return array, kind


def curve_arrays(
    points: Any, weights: Any, what: str = "a curve", **extras: Any
) -> tuple[np.ndarray, np.ndarray | None, bool, tuple[np.ndarray, ...]]:
    """Checked control points, weights and extra 1-d arrays in one arithmetic: ``(points, weights, exact, extras)``.

    The check of every curve constructor and of :func:`polarcad.blossom`:
    points ``(n + 1, dim)``, finite; each extra array (a B-spline's knots,
    given by keyword, named by it) 1-d and finite; weights (optional) one per
    point, finite and positive; Fractions and floats not mixed. ``what`` names
    the curve in the weight-count message ("a curve", "a B-spline").

    >>> points, weights, exact, (knots,) = curve_arrays([[0, 1], [2, 3]], None, knots=[0, 0, 1, 1])
    >>> points.dtype, weights, exact, knots.tolist()
    (dtype('float64'), None, False, [0.0, 0.0, 1.0, 1.0])
    """
    array, kind = as_array(points, "control points", 2)
    kinds = [kind]
    extra_arrays = []
    for name, values in extras.items():
        extra_array, extra_kind = as_array(values, name, 1)
        extra_arrays.append(extra_array)
        kinds.append(extra_kind)
    weight_array = None
    if weights is not None:
        weight_array, weight_kind = as_array(weights, "weights", 1)
        kinds.append(weight_kind)
        if weight_array.shape[0] != array.shape[0]:
            raise InvalidCurveError(
                f"{what} with {array.shape[0]} control points needs {array.shape[0]} weights, got {weight_array.shape[0]}"
            )
    exact = combine_kinds(*kinds) == "exact"
    converted = convert(array, exact, "control points")
    check_finite(converted, "control points")
    converted_extras = []
    for name, extra_array in zip(extras, extra_arrays, strict=True):
        converted_extras.append(convert(extra_array, exact, name))
        check_finite(converted_extras[-1], name)
    converted_weights = None if weight_array is None else positive_weights(weight_array, exact)
    return converted, converted_weights, exact, tuple(converted_extras)


def split_homogeneous(values: np.ndarray, hint: str = "") -> tuple[np.ndarray, np.ndarray]:
    """Project homogeneous NLI results ``(..., dim + 1)`` to ``(points, weights)``; a zero weight is an error.

    ``hint`` is appended to the error message (what the caller expected).

    >>> split_homogeneous(np.array([[2.0, 4.0, 2.0]]))
    (array([[1., 2.]]), array([2.]))
    """
    weights = values[..., -1]
    if not bool(np.all(weights != 0)):
        raise InvalidParameterError(
            f"the rational curve has no point there: its weight function is 0 at the given parameters{hint}"
        )
    return values[..., :-1] / weights[..., None], weights


def combine_kinds(*kinds: Kind) -> Literal["exact", "float"]:
    """The arithmetic for values of the given kinds (see the module docstring)."""
    if "exact" in kinds and "float" in kinds:
        raise InvalidCurveError(
            "points and weights mix Fractions and floats; give all of them as Fractions (exact arithmetic) "
            "or all as floats (float64 arithmetic)"
        )
    return "exact" if "exact" in kinds else "float"


def convert(array: np.ndarray, exact: bool, what: str = "a value") -> np.ndarray:
    """A read-only array in the given arithmetic (Fractions or float64), never memory the caller can still write.

    Every number converts exactly to a Fraction; to float64 with rounding, and
    a number beyond float64's range is a :class:`NumericalOverflowError`
    naming it (``what`` names the array). A float64 result is written once,
    straight into immutable memory (:func:`polarcad.core._numbers.immutable`,
    which a curve then keeps as it is: one copy of a long curve's arrays, not two).

    >>> values = np.array([0.5, 2.0])
    >>> converted = convert(values, False)
    >>> values[0] = 7.0
    >>> converted.tolist(), converted.flags.writeable
    ([0.5, 2.0], False)
    """
    if exact:
        result = np.empty(array.shape, dtype=object)
        for index, value in np.ndenumerate(array):
            result[index] = exact_value(value)
        return frozen(result)
    if array.dtype == object or (array.dtype.kind == "f" and array.dtype.itemsize > 8):
        return frozen(float_array(array, what))
    return immutable(np.asarray(array, dtype=np.float64))


def float_array(array: np.ndarray, what: str) -> np.ndarray:
    """``array`` (numbers of any kind: Fractions, big ints, longdouble) rounded to float64, or an overflow error naming the first too large.

    >>> float_array(np.array([Fraction(1, 4), 10 ** 400], dtype=object), "the knots")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    polarcad.errors.NumericalOverflowError: the knots[1] is about 1e+400 (int), beyond float64's largest finite value ...
    """
    try:
        with np.errstate(over="ignore", invalid="ignore"):
            result = np.array(array, dtype=np.float64)
        trouble = np.isinf(result) & (np.isfinite(array) if array.dtype != object else True)
    except (OverflowError, TypeError):
        trouble = np.ones(array.shape, dtype=bool)
        result = np.zeros(array.shape)
    if bool(np.any(trouble)):
        for index in zip(*np.nonzero(trouble), strict=True):
            value = array[index]
            label = f"{what}[{', '.join(str(int(i)) for i in index)}]"
            if isinstance(value, (float, np.floating)) and not np.isfinite(value):
                result[index] = float(value)  # inf stays inf: the finiteness check names it
                continue
            result[index] = float_value(value, label)
    return result


MAX_WEIGHT_RATIO = 2**512
"""The largest ratio max/min of a float64 curve's weights (about 1.3e154).

A rational curve is unchanged when all its weights are scaled by one factor, so
polarcad scales float weights by a power of two (exact) whenever the largest
lies outside [2**-20, 2**20]: the largest then lies in [1, 2). With the ratio at
most 2**512 the smallest weight is at least 2**-532, a normal float64 (full
precision, its reciprocal finite, far above OCCT's weight resolution), and the
homogeneous coordinates w_i P_i stay normal numbers for every coordinate
|P_i| >= 2**-490 (about 3e-148): the documented error bounds hold there.
Beyond that ratio the homogeneous coordinates underflow and the points come
out wrong, so such weights are refused. Exact curves take any ratio; their
:meth:`~polarcad.BezierCurve.to_float` applies the rule.
"""

_KEEP_WEIGHTS = (2.0**-20, 2.0**20)


def normalized_weights(weights: np.ndarray, what: str = "weights") -> np.ndarray:
    """Positive finite float64 weights scaled by a power of two (exactly) so their largest lies in [1, 2), if needed.

    Weights whose largest lies in [2**-20, 2**20] come back as they are; a ratio
    max/min above :data:`MAX_WEIGHT_RATIO` is an :class:`InvalidCurveError`.

    >>> normalized_weights(np.array([2.0 ** -1000, 2.0 ** -999])).tolist()
    [0.5, 1.0]
    >>> normalized_weights(np.array([1.0, 5e-324]))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidCurveError: weights must have a ratio largest / smallest of at most 2**512 (...), got 1.0 / 5e-324
    """
    largest, smallest = float(weights.max()), float(weights.min())
    _, top = math.frexp(largest)
    _, bottom = math.frexp(smallest)
    if top - bottom > 512 or (top - bottom == 512 and largest / 2.0**top > smallest / 2.0**bottom):
        raise InvalidCurveError(
            f"{what} must have a ratio largest / smallest of at most 2**512 (about 1.3e154, MAX_WEIGHT_RATIO: beyond it "
            f"the homogeneous coordinates w_i P_i underflow float64), got {largest!r} / {smallest!r}"
        )
    if _KEEP_WEIGHTS[0] <= largest <= _KEEP_WEIGHTS[1]:
        return weights
    return np.ldexp(weights, 1 - top)


def positive_weights(array: np.ndarray, exact: bool) -> np.ndarray:
    """Weights in the curve's arithmetic, checked finite and positive (an error names the first bad one).

    Float weights are normalized (:func:`normalized_weights`): the same curve.
    """
    weights = convert(array, exact, "weights")
    check_finite(weights, "weights")
    positive = (weights > 0).astype(bool)
    if not positive.all():  # the index only when there is a bad one (flatnonzero costs ~5 us a curve)
        bad = np.flatnonzero(~positive)
        value = weights[bad[0]]
        shown = str(value) if isinstance(value, Fraction) else repr(float(value))
        raise InvalidCurveError(f"weights must be positive, got {shown} at index {bad[0]}")
    return weights if exact else frozen(normalized_weights(weights))


def frozen(array: np.ndarray) -> np.ndarray:
    """Mark ``array`` read-only and return it."""
    array.setflags(write=False)
    return array


def check_finite(array: np.ndarray, what: str, error: type[Exception] = InvalidCurveError) -> None:
    """Raise ``error`` naming the first non-finite entry of a float array."""
    if array.dtype == object:
        return
    finite = np.isfinite(array)
    if not finite.all():
        index = tuple(int(i) for i in np.argwhere(~finite)[0])
        raise error(f"{what} must be finite, got {array[index]} at index {index if len(index) > 1 else index[0]}")


def as_parameter(value: Any, exact: bool, what: str = "parameter") -> float | Fraction:
    """One real parameter in the curve's arithmetic: the check every layer's parameters go through.

    Accepted: ints, Fractions, finite Decimals, floats, numpy integers and floats
    of every width, 0-d arrays of those. On an exact curve the value converts
    exactly (0.1 becomes 3602879701896397/36028797018963968, a float32 or a
    longdouble its exact value); on a float curve it rounds to the nearest
    float64, and a value beyond float64's range is a :class:`NumericalOverflowError`.
    Refused (:class:`InvalidParameterError`): booleans, complex numbers, numpy
    datetime64 / timedelta64, NaN and infinities (float or Decimal), anything else.

    >>> as_parameter(np.float32(0.5), True), as_parameter(np.array(2), False)
    (Fraction(1, 2), 2.0)
    >>> as_parameter(1 + 0j, False, "the interval start a")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: the interval start a must be a finite real number, got (1+0j) (complex): ...
    """
    value = scalar(value)
    kind, why = number_kind(value)
    if kind is None:
        raise InvalidParameterError(f"{what} must be a finite real number, got {_describe(value)}: {why}")
    if isinstance(value, (float, np.floating)) and not np.isfinite(value):
        raise InvalidParameterError(f"{what} must be a finite real number, got {float(value)}")
    if exact:
        return exact_value(value)
    return float_value(value, what)


def as_parameters(values: Any, exact: bool, what: str = "parameters", ndim: int = 1) -> np.ndarray:
    """An array of parameters (float64, or Fractions on an exact curve)."""
    values = refuse_masked(values, what, InvalidParameterError)
    if isinstance(values, np.ndarray) and values.dtype.kind not in "fiuO":
        raise InvalidParameterError(f"{what} must be real numbers, got an array of dtype {values.dtype}")
    if isinstance(values, np.ndarray) and values.dtype.kind in "fiu" and not exact:
        array = convert(values, False, what) if values.dtype.itemsize > 8 else np.asarray(values, dtype=np.float64)
        if array.ndim != ndim:
            raise InvalidParameterError(f"{what} must be a {ndim}-d array, got an array of shape {array.shape}")
        check_finite(array, what, InvalidParameterError)
        return array
    objects = _object_array(values, what, InvalidParameterError, ndim=ndim)
    if objects.ndim != ndim:
        raise InvalidParameterError(f"{what} must be a {ndim}-d array, got an array of shape {objects.shape}")
    result = np.empty(objects.shape, dtype=object if exact else np.float64)
    for index, value in np.ndenumerate(objects):
        label = f"{what}[{', '.join(map(str, index))}]"
        result[index] = as_parameter(value, exact, label)
    return result


def check_result(array: np.ndarray, what: str) -> np.ndarray:
    """Raise :class:`NumericalOverflowError` if a float result is not finite."""
    if array.dtype != object and not np.isfinite(array).all():
        raise NumericalOverflowError(
            f"{what} overflowed: expected finite float64 values, got inf or nan "
            "(the curve's coordinates or the parameters are too large; use smaller values or exact Fractions)"
        )
    return array
