"""Scalars at the public edge: which Python and numpy values are real numbers, and their checked conversion.

One classification for control points, weights, knots and parameters (issue 14):

* accepted, converted exactly: :class:`int` and numpy integers, :class:`fractions.Fraction`,
  finite :class:`decimal.Decimal` (exact: ``Fraction(Decimal)``), ``float`` and every numpy
  float (float16, float32, float64, longdouble: ``Fraction`` of the value, exactly), 0-d numpy
  arrays of those (read as their one number);
* refused (:class:`~polarcad.errors.PolarcadError` naming the type): ``bool``, complex numbers,
  numpy ``datetime64`` / ``timedelta64`` (a ``timedelta64`` is a numpy integer, not a number of
  a curve), NaN / infinite Decimals, masked values, strings and anything else;
* a value beyond float64's largest finite number, converted to float64, is a
  :class:`~polarcad.errors.NumericalOverflowError` naming its magnitude and the limit
  (``sys.float_info.max``, about 1.8e308), never the builtin ``OverflowError``.

Also here: the checks of plain arguments (flags, counts), the up-front memory limit of batch
results (:func:`check_batch`) and the immutable storage of a curve's arrays (:func:`immutable`).
"""

from __future__ import annotations

import math
import numbers
import os
import sys
from decimal import Decimal
from fractions import Fraction
from typing import Any, Literal

import numpy as np

from polarcad.errors import InvalidParameterError, NumericalOverflowError

__all__ = [
    "FLOAT64_MAX",
    "MAX_BATCH_BYTES",
    "as_count",
    "as_flag",
    "available_bytes",
    "batch_rows",
    "check_batch",
    "describe",
    "exact_value",
    "float_value",
    "immutable",
    "number_kind",
    "scalar",
]

FLOAT64_MAX = sys.float_info.max
"""float64's largest finite value, about 1.7976931348623157e308: the limit of every float conversion."""

MAX_BATCH_BYTES = 8 * 2**30
"""The memory a batch result may need when the machine's available memory cannot be read (8 GiB)."""

NumberKind = Literal["exact", "float", "integer"]


def describe(value: Any) -> str:
    """A value as error messages show it: its (shortened) repr and its type.

    >>> describe(1j)
    '1j (complex)'
    """
    text = repr(value)
    if len(text) > 60:
        text = text[:57] + "..."
    return f"{text} ({type(value).__name__})"


def scalar(value: Any) -> Any:
    """A 0-d numpy array as its one value (a numpy scalar or the object it holds); anything else as it is.

    A masked 0-d value stays a masked array (then :func:`number_kind` refuses it).

    >>> scalar(np.array(0.5)), scalar(2)
    (np.float64(0.5), 2)
    """
    if isinstance(value, np.ndarray) and value.ndim == 0 and not isinstance(value, np.ma.MaskedArray):
        return value[()]
    return value


def number_kind(value: Any) -> tuple[NumberKind | None, str]:
    """How a real number computes (``"exact"``, ``"float"``, ``"integer"``), or ``(None, why not)``.

    >>> number_kind(Fraction(1, 3)), number_kind(np.float32(0.5)), number_kind(np.timedelta64(1, "s"))[0]
    (('exact', ''), ('float', ''), None)
    """
    if isinstance(value, (bool, np.bool_)):
        return None, "a boolean is not a number of a curve"
    if isinstance(value, (np.datetime64, np.timedelta64)):
        return None, "numpy datetime64 and timedelta64 are dates and durations, not real numbers"
    if isinstance(value, np.ma.MaskedArray):
        return None, "a masked value means missing data"
    if isinstance(value, Fraction):
        return "exact", ""
    if isinstance(value, numbers.Integral):
        return "integer", ""
    if isinstance(value, (float, np.floating)):
        return "float", ""
    if isinstance(value, Decimal):
        return ("exact", "") if value.is_finite() else (None, "a Decimal NaN or infinity is not a finite real number")
    if isinstance(value, (complex, np.complexfloating, numbers.Complex)) and not isinstance(value, numbers.Real):
        return None, "a complex number is not a real number"
    if isinstance(value, numbers.Real):
        return "float", ""
    return None, "expected a real number (int, float, Fraction, Decimal or a numpy integer or float)"


def exact_value(value: Any) -> Fraction:
    """A real number (classified by :func:`number_kind`, finite) as the Fraction of exactly its value.

    >>> exact_value(np.float32(0.1)), exact_value(Decimal("0.25")), exact_value(np.int64(3))
    (Fraction(13421773, 134217728), Fraction(1, 4), Fraction(3, 1))
    """
    if isinstance(value, Fraction):
        return value
    if isinstance(value, numbers.Integral):
        return Fraction(int(value))
    if isinstance(value, np.longdouble) and not isinstance(value, np.float64):
        numerator, denominator = value.as_integer_ratio()
        return Fraction(numerator, denominator)
    if isinstance(value, (float, np.floating)):
        return Fraction(float(value))  # float16 and float32 widen to float64 exactly
    if isinstance(value, (Decimal, numbers.Rational)):
        return Fraction(value)
    return Fraction(float(value))


def _magnitude(value: Any) -> str:
    """About how large ``value`` is, as ``1e+N`` (for numbers too large for float64)."""
    if isinstance(value, Decimal):
        return f"1e+{value.adjusted()}"
    if isinstance(value, np.floating):
        return f"1e+{int(np.floor(np.log10(np.abs(np.longdouble(value)))))}"
    fraction = exact_value(value)
    return f"1e+{math.floor(math.log10(abs(fraction.numerator)) - math.log10(fraction.denominator))}"


def float_value(value: Any, what: str) -> float:
    """A finite real number (see :func:`number_kind`) rounded to the nearest float64, or an overflow error.

    >>> float_value(Fraction(1, 3), "x")
    0.3333333333333333
    >>> float_value(10 ** 400, "the knot")
    Traceback (most recent call last):
    ...
    polarcad.errors.NumericalOverflowError: the knot is about 1e+400 (int), beyond float64's largest finite value 1.7976931348623157e+308
    """
    try:
        result = float(value)
    except OverflowError:
        result = math.inf
    if math.isinf(result):
        raise NumericalOverflowError(
            f"{what} is about {_magnitude(value)} ({type(value).__name__}), beyond float64's largest finite value {FLOAT64_MAX!r}"
        )
    return result


def as_flag(value: Any, what: str) -> bool:
    """A True/False argument, checked (``bool`` or ``numpy.bool_``).

    >>> as_flag(np.True_, "extrapolate")
    True
    """
    if not isinstance(value, (bool, np.bool_)):
        raise InvalidParameterError(f"{what} must be True or False, got {describe(value)}")
    return bool(value)


def as_count(value: Any, what: str, least: int = 0, most: int | None = None, limit_name: str = "") -> int:
    """A whole-number argument, checked: a Python or numpy integer (not a bool) in ``[least, most]``.

    ``limit_name`` names the limit ``most`` in the message.

    >>> as_count(np.uint8(3), "times")
    3
    >>> as_count("x", "max_depth")
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: max_depth must be a non-negative integer, got 'x' (str)
    """
    value = scalar(value)
    expected = {0: "a non-negative integer", 1: "a positive integer"}.get(least, f"an integer >= {least}")
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)) or isinstance(value, np.timedelta64):
        raise InvalidParameterError(f"{what} must be {expected}, got {describe(value)}")
    number = int(value)
    if number < least:
        raise InvalidParameterError(f"{what} must be {expected}, got {number}")
    if most is not None and number > most:
        raise InvalidParameterError(f"{what} must be at most {most}{f' ({limit_name})' if limit_name else ''}, got {number}")
    return number


def available_bytes() -> int:
    """The memory a batch result may take: the machine's available memory (Linux ``MemAvailable``), else :data:`MAX_BATCH_BYTES`.

    >>> available_bytes() > 0
    True
    """
    try:
        with open("/proc/meminfo", encoding="ascii") as meminfo:
            for line in meminfo:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    try:
        return int(os.sysconf("SC_AVPHYS_PAGES")) * int(os.sysconf("SC_PAGE_SIZE"))
    except (AttributeError, ValueError, OSError):
        return MAX_BATCH_BYTES


def batch_rows(values: Any) -> int:
    """How many rows a batch argument has, read from its shape or length (nothing is converted).

    >>> batch_rows(np.broadcast_to(np.zeros(2), (10 ** 9, 2))), batch_rows([[0, 1]]), batch_rows(None)
    (1000000000, 1, 1)
    """
    shape = getattr(values, "shape", None)
    if isinstance(shape, tuple):
        return int(shape[0]) if shape else 1
    try:
        return len(values)
    except TypeError:
        return 1


SMALL_BATCH_BYTES = 1 << 26
"""A batch needing at most this (64 MiB) is not checked against the available memory (the check would cost more than
the work of a small batch)."""


def check_batch(rows: int, bytes_per_row: int, what: str) -> None:
    """Refuse up front a batch whose result (and work arrays) would need more memory than :func:`available_bytes`.

    >>> check_batch(10, 64, "the segments")
    >>> check_batch(10 ** 15, 64, "the segments")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: the segments of 1000000000000000 rows would need about 6.4e+16 bytes, more than ...
    """
    needed = rows * bytes_per_row
    if needed <= SMALL_BATCH_BYTES:  # every machine has that much: no need to ask (reading /proc costs ~50 us a call)
        return
    limit = available_bytes()
    if needed > limit:
        raise InvalidParameterError(
            f"{what} of {rows} rows would need about {float(needed):.2g} bytes, more than the {float(limit):.2g} bytes "
            "of memory available (the limit of a batch: the machine's available memory); give fewer rows at a time"
        )


def immutable(array: np.ndarray) -> np.ndarray:
    """``array``'s values in memory nobody can write: no ``setflags(write=True)`` turns them writable.

    A numeric array becomes a view of a ``bytes`` object (numpy refuses to make
    that writable); an object array (Fractions) a read-only view of a read-only
    array, so the view itself cannot be made writable.

    >>> frozen = immutable(np.array([1.0, 2.0]))
    >>> frozen.setflags(write=True)
    Traceback (most recent call last):
    ...
    ValueError: cannot set WRITEABLE flag to True of this array
    """
    if array.dtype == object:
        if isinstance(array.base, np.ndarray) and not array.flags.writeable and not array.base.flags.writeable:
            return array
        owner = np.array(array, dtype=object, copy=True)
        owner.setflags(write=False)
        view = owner.view()
        view.setflags(write=False)
        return view
    if isinstance(array.base, bytes) or (isinstance(array.base, np.ndarray) and isinstance(array.base.base, bytes)):
        return array
    contiguous = np.ascontiguousarray(array)
    return np.frombuffer(contiguous.tobytes(), dtype=contiguous.dtype).reshape(contiguous.shape)
