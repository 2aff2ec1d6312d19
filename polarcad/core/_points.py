"""Control points as CAD stacks give them: framework vectors read by duck typing, points one by one or nested.

polarcad imports no framework: an object with a callable ``toTuple()`` (CadQuery's
``Vector``, ``Vertex``), one with ``X``, ``Y``, ``Z`` attributes (build123d's
``Vector``, ``Vertex``: 3-d), or any other non-string iterable of numbers is a
point. Re-exported by :mod:`polarcad.core._checks` (the one place the layers import).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Set
from typing import Any

import numpy as np

from polarcad.core._numbers import describe as _describe
from polarcad.core._numbers import number_kind, scalar
from polarcad.errors import InvalidCurveError, InvalidParameterError

__all__ = ["VECTOR_HINT", "flat_points", "is_point", "plain_points", "stack_points"]

_ROWS = (list, tuple, np.ndarray)
VECTOR_HINT = " (a build123d or CadQuery Vector is 3-d: give every point 3 coordinates)"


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
    return number_kind(scalar(value))[0] is not None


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
