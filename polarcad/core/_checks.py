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

import numbers
from collections.abc import Iterable, Mapping, Set
from fractions import Fraction
from typing import Any, Literal

import numpy as np

from polarcad.errors import InvalidCurveError, InvalidParameterError, NumericalOverflowError

Kind = Literal["exact", "float", "integer"]

__all__ = [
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
    "positive_weights",
    "quiet",
]


def format_number(value: Any) -> str:
    """A number as error messages and reprs show it: a Fraction as ``p/q``, anything else as its float's repr.

    >>> format_number(Fraction(1, 3)), format_number(2)
    ('1/3', '2.0')
    """
    return str(value) if isinstance(value, Fraction) else repr(float(value))


def _describe(value: Any) -> str:
    text = repr(value)
    if len(text) > 60:
        text = text[:57] + "..."
    return f"{text} ({type(value).__name__})"


def _element_kind(value: Any, what: str, index: tuple[int, ...]) -> Kind:
    if isinstance(value, (bool, np.bool_)):
        raise InvalidCurveError(f"{what} must be real numbers, got the boolean {value!r} at index {index}")
    if isinstance(value, Fraction):
        return "exact"
    if isinstance(value, numbers.Integral):
        return "integer"
    if isinstance(value, (float, np.floating)):
        return "float"
    raise InvalidCurveError(f"{what} must be real numbers (float, int or Fraction), got {_describe(value)} at index {index}")


def _expected_shape(ndim: int) -> str:
    return "a 2-d array of shape (number of points, dim)" if ndim == 2 else f"a {ndim}-d array"


def _object_array(values: Any, what: str, error: type[Exception], hint: str = "") -> np.ndarray:
    """``values`` as an object array; ragged nesting is an error (``hint`` appended), not an array of lists."""
    try:
        array = np.array(values, dtype=object)
    except ValueError as problem:
        raise error(f"{what} must be a rectangular array, got a ragged sequence ({problem}){hint}") from None
    if any(isinstance(value, (list, tuple, np.ndarray)) for value in array.flat):
        raise error(f"{what} must be a rectangular array, got a ragged sequence{hint}")
    return array


_ROWS = (list, tuple, np.ndarray)
_VECTOR_HINT = " (a build123d or CadQuery Vector is 3-d: give every point 3 coordinates)"


def _plain_point(value: Any, index: int) -> tuple[Any, bool]:
    """One control point as a tuple of numbers when it is a framework vector or another iterable: ``(point, vector)``."""
    if isinstance(value, _ROWS):
        return value, False
    to_tuple = getattr(value, "toTuple", None)
    if callable(to_tuple):  # CadQuery's Vector and Vertex
        return tuple(to_tuple()), True
    if all(hasattr(value, name) for name in ("X", "Y", "Z")):  # build123d's Vector and Vertex
        return (value.X, value.Y, value.Z), True
    if isinstance(value, (Set, Mapping)):
        raise InvalidCurveError(f"control point {index} must be an ordered sequence of numbers, got {_describe(value)}")
    if isinstance(value, Iterable) and not isinstance(value, (str, bytes)):
        return tuple(value), False
    return value, False


def plain_points(values: Any) -> tuple[Any, bool]:
    """Control points with every framework vector made a tuple: ``(points, vectors)``.

    A numeric numpy array, a list or tuple of lists, tuples or arrays, and
    anything that is not an iterable come back as they are (no per-point
    work); otherwise each point that is a vector (``toTuple()``, or
    ``X``/``Y``/``Z``) or another iterable becomes a tuple of its numbers.
    ``vectors`` tells whether any point was a vector (error messages then
    explain that vectors are 3-d).

    >>> class Vector:  # a stand-in for build123d's Vector
    ...     X, Y, Z = 1.0, 2.0, 0.0
    >>> plain_points([(0, 0, 0), Vector()])
    ([(0, 0, 0), (1.0, 2.0, 0.0)], True)
    """
    if isinstance(values, np.ndarray):
        if values.dtype.kind != "O" or values.ndim != 1:
            return values, False
        rows: Any = list(values)
    elif isinstance(values, (list, tuple)):
        if all(isinstance(row, _ROWS) for row in values):
            return values, False
        rows = values
    elif isinstance(values, Iterable) and not isinstance(values, (str, bytes, Set, Mapping)):
        rows = list(values)
    else:
        return values, False
    plain = [_plain_point(row, index) for index, row in enumerate(rows)]
    return [point for point, _ in plain], any(vector for _, vector in plain)


def _is_real(value: Any) -> bool:
    return isinstance(value, (numbers.Real, Fraction)) and not isinstance(value, (bool, np.bool_))


def _stack_point(value: Any, what: str, index: int) -> tuple[float, float, float]:
    point, _ = _plain_point(value, index)
    if not isinstance(point, _ROWS) or not all(_is_real(number) for number in point) or len(point) not in (2, 3):
        raise InvalidCurveError(f"{what} {index} must be a point: a Vector, a Vertex or 2 or 3 real numbers, got {_describe(value)}")
    try:
        coordinates = tuple(float(number) for number in point) + (0.0,) * (3 - len(point))
    except OverflowError:
        raise InvalidCurveError(f"{what} {index} must fit in float64, got {_describe(value)}") from None
    if not all(np.isfinite(coordinates)):
        raise InvalidCurveError(f"{what} {index} must be finite, got {coordinates}")
    return coordinates  # type: ignore[return-value]  # three floats, by the padding above


def stack_points(values: Any, what: str = "control point") -> list[tuple[float, float, float]]:
    """Control points the way a CAD stack takes them, as 3-d float tuples (2-d points get z = 0).

    Each point is a framework's vector or vertex (read by duck typing, see
    :func:`plain_points`) or 2 or 3 real numbers, like build123d's and
    CadQuery's ``VectorLike``; at least 2 points (degree 1 or more). ``what``
    names a point in the messages ("BezierSegment's control point").

    >>> stack_points([(0, 0), [1, 2, 3]])
    [(0.0, 0.0, 0.0), (1.0, 2.0, 3.0)]
    >>> stack_points([(0, 0), (1, 2, 3, 4)])
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidCurveError: control point 1 must be a point: a Vector, a Vertex or 2 or 3 real numbers, got (1, 2, 3, 4) (tuple)
    """
    if isinstance(values, (str, bytes, Set, Mapping)) or not isinstance(values, Iterable):
        raise InvalidCurveError(f"the control points must be a sequence of points, got {_describe(values)}")
    points = [_stack_point(value, what, index) for index, value in enumerate(values)]
    if len(points) < 2:
        raise InvalidCurveError(f"a Bezier curve needs at least 2 control points (degree 1 or more), got {len(points)}")
    return points


def _is_vector(value: Any) -> bool:
    return callable(getattr(value, "toTuple", None)) or all(hasattr(value, name) for name in ("X", "Y", "Z"))


def is_point(value: Any) -> bool:
    """Whether ``value`` is one point: a framework's vector or vertex, or a non-empty sequence of real numbers.

    >>> is_point((0, 1)), is_point([(0, 1), (2, 3)]), is_point(0.5)
    (True, False, False)
    """
    if _is_vector(value):
        return True
    if not isinstance(value, _ROWS) or len(value) == 0:
        return False
    return all(_is_real(member) for member in value)


def flat_points(items: Iterable[Any], number_message: str) -> list[Any]:
    """Points given one by one or in (nested) sequences, as one list (build123d's ``flatten_sequence`` way).

    A point is a vector (:func:`plain_points` reads it) or a sequence with
    numbers in it (a tuple, a list, an array: unlike ``flatten_sequence``, a
    list ``[1, 2]`` is a point too; :func:`stack_points` checks it); any
    other iterable is flattened into its items. A bare number among the points raises
    :class:`~polarcad.errors.InvalidParameterError` with ``number_message``,
    formatted with the number (``{number}``).

    >>> flat_points([(0, 0), [[1, 2], (2, 0)]], "{number}")
    [(0, 0), [1, 2], (2, 0)]
    >>> flat_points([[(0, 0), (1, 2)], (2, 0), 0.25], "got the number {number} among the points")
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: got the number 0.25 among the points
    """
    flat: list[Any] = []
    for item in items:
        if _is_real(item):
            raise InvalidParameterError(number_message.format(number=item))
        if _is_vector(item) or isinstance(item, (str, bytes, Set, Mapping)) or not isinstance(item, Iterable):
            flat.append(item)
            continue
        members = tuple(item)
        if any(_is_real(member) or isinstance(member, (bool, np.bool_)) for member in members):  # a point, good or bad
            flat.append(item if isinstance(item, _ROWS) else members)
        else:
            flat.extend(flat_points(members, number_message))
    return flat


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
    """
    if isinstance(values, np.ndarray) and values.dtype.kind in "fiu":  # the fast path: no per-point work
        array = values
        kind: Kind = "float" if values.dtype.kind == "f" else "integer"
    else:
        vectors = False
        if ndim == 2:
            values, vectors = plain_points(values)
        if isinstance(values, np.ndarray) and values.dtype.kind not in "O":
            raise InvalidCurveError(f"{what} must be real numbers, got an array of dtype {values.dtype}")
        array = _object_array(values, what, InvalidCurveError, _VECTOR_HINT if vectors else "")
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
    converted = convert(array, exact)
    check_finite(converted, "control points")
    converted_extras = []
    for name, extra_array in zip(extras, extra_arrays, strict=True):
        converted_extras.append(convert(extra_array, exact))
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


def convert(array: np.ndarray, exact: bool) -> np.ndarray:
    """A new read-only array in the given arithmetic (Fractions or float64)."""
    if exact:
        result = np.empty(array.shape, dtype=object)
        for index, value in np.ndenumerate(array):
            result[index] = value if isinstance(value, Fraction) else Fraction(int(value))
    else:
        result = np.array(array, dtype=np.float64)
    return frozen(result)


def positive_weights(array: np.ndarray, exact: bool) -> np.ndarray:
    """Weights in the curve's arithmetic, checked finite and positive (an error names the first bad one)."""
    weights = convert(array, exact)
    check_finite(weights, "weights")
    bad = np.flatnonzero(~(weights > 0).astype(bool))
    if bad.size:
        value = weights[bad[0]]
        shown = str(value) if isinstance(value, Fraction) else repr(float(value))
        raise InvalidCurveError(f"weights must be positive, got {shown} at index {bad[0]}")
    return weights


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
    """One real parameter in the curve's arithmetic.

    On an exact curve a float is converted with ``Fraction(x)``, which is exact
    (0.1 becomes 3602879701896397/36028797018963968); on a float curve a
    Fraction is rounded to the nearest float64.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (numbers.Real, Fraction)):
        raise InvalidParameterError(f"{what} must be a finite real number, got {_describe(value)}")
    if isinstance(value, (float, np.floating)) and not np.isfinite(value):
        raise InvalidParameterError(f"{what} must be a finite real number, got {float(value)}")
    if exact:
        number: Any = value  # a numbers.Real: Fraction() takes what it takes, and says so otherwise
        return number if isinstance(number, Fraction) else Fraction(number)
    try:
        result = float(value)
    except OverflowError:
        raise InvalidParameterError(f"{what} must fit in a float64, got {_describe(value)}") from None
    return result


def as_parameters(values: Any, exact: bool, what: str = "parameters", ndim: int = 1) -> np.ndarray:
    """An array of parameters (float64, or Fractions on an exact curve)."""
    if isinstance(values, np.ndarray) and values.dtype.kind in "fiu" and not exact:
        array = np.asarray(values, dtype=np.float64)
        if array.ndim != ndim:
            raise InvalidParameterError(f"{what} must be a {ndim}-d array, got an array of shape {array.shape}")
        check_finite(array, what, InvalidParameterError)
        return array
    objects = _object_array(values, what, InvalidParameterError)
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
