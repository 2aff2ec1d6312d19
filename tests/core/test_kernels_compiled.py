"""The optional compiled (numba) batch kernels (polarcad.core.kernels.compiled) against the exact reference and numpy.

* the compiled path, forced on (``batch.use_kernels("compiled")``, every batch
  size), within the documented bound ``4 d eps S`` of the exact Fraction
  reference (tests/reference.py) on the same generators as the numpy path's
  tests: random degrees, 2D and 3D, polynomial and rational (homogeneous
  columns), intervals inside [0, 1], reversed, extrapolated and tiny;
* segments bit-identical to the numpy kernels (the same arithmetic in the
  same order), values within the bound of both; the rows that fall back to
  the NLI (basis that could underflow, results not finite) are the NLI's;
  constant columns bit for bit;
* the switch: ``POLARCAD_KERNELS=numpy`` and ``use_kernels("numpy")`` never
  call the compiled kernels, a missing numba falls back silently, ``auto``
  keeps batches below ``COMPILED_MIN_ROWS`` on numpy (and never imports numba
  for them), ``compiled`` takes every batch, ``import polarcad`` does not import
  numba, a bad ``POLARCAD_KERNELS`` is refused at the first batch;
* no writable cache folder: the kernels are compiled without a cache and give
  the same bits; read-only and writable arrays reach one compiled version;
* the kernels run as plain Python (numba's ``py_func``) on small inputs, so
  their logic is checked and seen by coverage.

The compiled tests skip where numba is not installed (the core environment);
the plain-Python ones run everywhere. No timing here.
"""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Callable, Iterator
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings

import polarcad
from polarcad.core.kernels import batch, compiled
from polarcad.core.kernels.nli import evaluate_kernel
from polarcad.errors import InvalidParameterError, MissingDependencyError
from tests.core.test_accuracy import ANY_INTERVAL, INTERVAL_KINDS, _interval, _random_curve
from tests.core.test_kernels_batch import (
    _assert_segments_within_bound,
    _assert_values_within_bound,
    _nli_rows,
    _parameters,
    _values,
)

needs_numba = pytest.mark.skipif(not compiled.AVAILABLE, reason="numba is not installed (the extra polarcad[fast])")


def _plain(function: Callable[..., Any]) -> Callable[..., Any]:
    """The Python function under a numba dispatcher (itself where numba is absent)."""
    return getattr(function, "py_func", function)


@pytest.fixture
def compiled_on() -> Iterator[None]:
    """The compiled kernels for every float64 batch of their degrees, whatever its size."""
    pytest.importorskip("numba")
    previous = batch.use_kernels("compiled")
    yield
    batch.use_kernels(previous)


@pytest.fixture
def numpy_on() -> Iterator[None]:
    previous = batch.use_kernels("numpy")
    yield
    batch.use_kernels(previous)


def _both(function: Callable[[], np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """``function()`` on the compiled kernels and on numpy (the caller has turned the compiled ones on)."""
    first = function()
    previous = batch.use_kernels("numpy")
    try:
        return first, function()
    finally:
        batch.use_kernels(previous)


def _intervals(rng: np.random.Generator, per_kind: int = 2) -> np.ndarray:
    return np.array([_interval(rng, kind) for kind in INTERVAL_KINDS for _ in range(per_kind)])


# --------------------------------------------------------------------------- segments against the exact reference
@pytest.mark.parametrize("degree", [*range(1, 11), 13, 17, 25, batch.MAX_COMPILED_DEGREE])
def test_compiled_segments_within_the_bound_and_the_numpy_bits(compiled_on: None, degree: int) -> None:
    rng = np.random.default_rng(17000 + degree)
    intervals = _intervals(rng, per_kind=1 if degree > 10 else 2)
    for dim in (2, 3):
        for rational in (False, True):
            values = _values(_random_curve(rng, degree, dim, rational))
            ours, numpy_rows = _both(lambda values=values, iv=intervals: batch.segments(values, iv[:, 0], iv[:, 1]))
            assert ours.shape == (len(intervals), degree + 1, values.shape[1]) and ours.flags.c_contiguous
            np.testing.assert_array_equal(ours, numpy_rows)
            if degree <= 25:
                _assert_segments_within_bound(values, intervals, ours)


@settings(max_examples=25, deadline=None)
@given(**ANY_INTERVAL)
def test_compiled_segments_bound_on_any_interval(degree: int, seed: int, a: float, b: float, rational: bool) -> None:
    pytest.importorskip("numba")
    values = _values(_random_curve(np.random.default_rng(seed), degree, 3, rational))
    intervals = np.full((8, 2), [a, b])
    previous = batch.use_kernels("compiled")
    try:
        ours, numpy_rows = _both(lambda: batch.segments(values, intervals[:, 0], intervals[:, 1]))
    finally:
        batch.use_kernels(previous)
    np.testing.assert_array_equal(ours, numpy_rows)
    _assert_segments_within_bound(values, intervals[:1], ours[:1])


@needs_numba
def test_compiled_segments_many_rows_are_the_numpy_rows() -> None:
    """The default (automatic) choice on a batch of COMPILED_MIN_ROWS: the compiled kernels, the numpy bits."""
    rng = np.random.default_rng(23)
    for degree in (1, 2, 3, 4, 25):
        values = rng.normal(size=(degree + 1, 3))
        intervals = rng.uniform(-0.5, 1.5, (batch.COMPILED_MIN_ROWS, 2))
        ours, numpy_rows = _both(lambda values=values, iv=intervals: batch.segments(values, iv[:, 0], iv[:, 1]))
        np.testing.assert_array_equal(ours, numpy_rows)


# --------------------------------------------------------------------------- evaluate against the exact reference
@pytest.mark.parametrize("rational", [False, True], ids=["polynomial", "rational"])
@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("degree", range(1, batch.MAX_COMPILED_EVALUATE_DEGREE + 1))
def test_compiled_evaluate_within_the_bound(compiled_on: None, degree: int, dim: int, rational: bool) -> None:
    rng = np.random.default_rng(19000 + 100 * degree + 10 * dim + rational)
    values = _values(_random_curve(rng, degree, dim, rational))
    ts = _parameters(rng)
    ours, numpy_rows = _both(lambda: batch.evaluate(values, ts))
    assert ours.shape == (len(ts), values.shape[1]) and ours.flags.c_contiguous
    _assert_values_within_bound(values, ts, ours)
    _assert_values_within_bound(values, ts, numpy_rows)
    np.testing.assert_array_equal(ours[-3], values[0])  # t = 0 and t = 1: the end points exactly
    np.testing.assert_array_equal(ours[-2], values[-1])


def test_the_evaluate_bound_check_can_fail_on_the_compiled_path() -> None:
    """A value pushed by a few times the bound is rejected by the same checker."""
    rng = np.random.default_rng(3)
    values = rng.uniform(-1, 1, (4, 3))
    ts = np.array([0.3, 0.7])
    out, bad = np.empty((2, 3)), np.empty(2, dtype=np.intp)
    _plain(compiled.evaluate_cubic)(np.ascontiguousarray(batch._binomials(3)[3] * values), ts, 2.0**-333, out, bad)
    _assert_values_within_bound(values, ts, out)
    with pytest.raises(AssertionError):
        _assert_values_within_bound(values, ts, out + 12 * 12 * 2.0**-52 * np.abs(values).sum(axis=0))


# --------------------------------------------------------------------------- fallback rows, constants
def test_compiled_rows_where_the_basis_could_underflow_go_to_the_nli(compiled_on: None) -> None:
    for degree in (3, 25):
        values = np.zeros((degree + 1, 2))
        values[-1] = [1e300, -3e299]
        values[-2] = [1.0, 2.0]
        tiny = 1e-20 if degree == 25 else 1e-120  # below 2**(-1000 / d), and F[b^d] still representable
        intervals = np.array([[0.5, tiny], [tiny, tiny / 10], [0.3, 1.0 - 2.0**-53], [-0.5, -tiny / 10], [0.25, 0.75]])
        result = batch.segments(values, intervals[:, 0], intervals[:, 1])
        _assert_segments_within_bound(values, intervals, result)
        risky = [0, 1, 2, 3] if degree == 25 else [0, 1, 3]  # 1 - b = 2**-53 is risky only above degree 18
        np.testing.assert_array_equal(result[risky], _nli_rows(values, intervals[risky]))
        assert result[0, -1, 0] != 0
        ts = np.array([1e-120, 1.0 - 2.0**-53, 2.0**-400, 0.5])
        if degree <= batch.MAX_COMPILED_EVALUATE_DEGREE:
            values[0] = [1e-300, 2.0]
            found = batch.evaluate(values, ts)
            _assert_values_within_bound(values, ts, found)
            np.testing.assert_array_equal(found[[0, 2]], [evaluate_kernel(values, t) for t in ts[[0, 2]]])


def test_compiled_rows_where_the_basis_overflows_go_to_the_nli(compiled_on: None) -> None:
    rng = np.random.default_rng(4)
    for degree in (3, 25):
        values = rng.uniform(-1, 1, (degree + 1, 3)) * 1e-300
        far = 1e103 if degree == 3 else 1e15
        intervals = np.array([[0.5, far], [-far / 5, 0.0], [0.1, 0.9]])
        result = batch.segments(values, intervals[:, 0], intervals[:, 1])
        assert np.isfinite(result).all()
        np.testing.assert_array_equal(result[0], _nli_rows(values, intervals[:1])[0])
        _assert_segments_within_bound(values, intervals, result)
    tiny = rng.uniform(-1, 1, (4, 3)) * 1e-300
    ts = np.array([3e103, -4e103])
    result = batch.evaluate(tiny, ts)
    assert np.isfinite(result).all()
    np.testing.assert_array_equal(result, [evaluate_kernel(tiny, t) for t in ts])


def test_compiled_nan_and_inf_rows_are_the_numpy_paths(compiled_on: None) -> None:
    """Rows that are not finite go to the NLI, as on the numpy path: the same values, nan for nan."""
    for degree in (1, 2, 3, 6):
        values = np.arange(3.0 * (degree + 1)).reshape(degree + 1, 3)
        values[degree // 2, 1] = np.inf
        values[-1, 2] = np.nan
        intervals = np.array([[0.0, 1.0], [0.2, 0.4], [-1.0, 2.0], [1.0, 0.0]])
        ours, numpy_rows = _both(lambda values=values, iv=intervals: batch.segments(values, iv[:, 0], iv[:, 1]))
        np.testing.assert_array_equal(ours, numpy_rows)
        assert np.isnan(ours[:, :, 2]).any()
        overflow = np.array([[1e308], [-1e308], [1e308], [-1e308]])[: degree + 1] if degree <= 3 else None
        if overflow is not None:
            wide = np.array([[0.0, 1.0], [-10.0, 10.0]])
            ours, numpy_rows = _both(lambda overflow=overflow, iv=wide: batch.segments(overflow, iv[:, 0], iv[:, 1]))
            np.testing.assert_array_equal(ours, numpy_rows)
            assert not np.isfinite(ours[1]).all()
        if degree <= batch.MAX_COMPILED_EVALUATE_DEGREE:
            ts = np.array([0.0, 0.5, 2.0])
            ours, numpy_rows = _both(lambda values=values, ts=ts: batch.evaluate(values, ts))
            np.testing.assert_array_equal(ours, numpy_rows)


@pytest.mark.parametrize("degree", [1, 2, 3, 7, 25])
def test_compiled_constant_coordinates_bit_for_bit(compiled_on: None, degree: int) -> None:
    rng = np.random.default_rng(degree + 60)
    intervals = rng.uniform(-1, 2, (300, 2))
    values = np.column_stack([rng.uniform(-1, 1, (degree + 1, 2)), np.full(degree + 1, -2.0 / 3.0)])
    pieces = batch.segments(values, intervals[:, 0], intervals[:, 1])
    assert (pieces[:, :, 2] == -2.0 / 3.0).all()
    _assert_segments_within_bound(values, intervals[:5], pieces[:5])
    ones = np.ones((degree + 1, 1))
    ts = rng.uniform(-3, 4, 2000)
    assert (batch.evaluate(ones, ts) == 1.0).all()
    rational = polarcad.BezierCurve(np.full((degree + 1, 2), 1.0), weights=np.full(degree + 1, 2.0))
    assert (rational.segments(intervals).weights == 2.0).all()


# --------------------------------------------------------------------------- the switch
def test_use_kernels_checks_its_argument() -> None:
    with pytest.raises(InvalidParameterError, match="expected one of auto, numpy, compiled, got 'fortran'"):
        batch.use_kernels("fortran")
    previous = batch.use_kernels("numpy")
    assert batch.use_kernels(previous) == "numpy"


def test_numpy_choice_never_calls_the_compiled_kernels(numpy_on: None, monkeypatch: pytest.MonkeyPatch) -> None:
    def refuse(*args: object) -> int:
        raise AssertionError("the compiled kernel was called")

    monkeypatch.setattr(compiled, "segments", refuse)
    monkeypatch.setattr(compiled, "evaluate", refuse)
    values = np.random.default_rng(1).normal(size=(4, 3))
    assert batch.segments(values, np.zeros(5000), np.ones(5000)).shape == (5000, 4, 3)
    assert batch.evaluate(values, np.linspace(0, 1, 5000)).shape == (5000, 3)
    batch.use_kernels("auto")  # auto: small batches and high degrees stay on numpy too
    small = batch.COMPILED_MIN_ROWS - 1
    assert batch.segments(values, np.zeros(small), np.ones(small)).shape[0] == small
    assert batch.evaluate(values, np.linspace(0, 1, small)).shape[0] == small
    many = batch.COMPILED_MIN_ROWS
    high = np.random.default_rng(2).normal(size=(batch.MAX_COMPILED_DEGREE + 2, 2))
    assert batch.segments(high, np.zeros(many), np.ones(many)).shape == (many, batch.MAX_COMPILED_DEGREE + 2, 2)
    wide = np.random.default_rng(2).normal(size=(batch.MAX_COMPILED_EVALUATE_DEGREE + 2, 2))
    assert batch.evaluate(wide, np.linspace(0, 1, many)).shape == (many, 2)


def _count_calls(monkeypatch: pytest.MonkeyPatch) -> dict[str, int]:
    """Count the calls of the compiled module's two entry points (they still run)."""
    calls = {"segments": 0, "evaluate": 0}
    for name in calls:
        original = getattr(compiled, name)

        def counted(*args: Any, name: str = name, original: Callable[..., int] = original) -> int:
            calls[name] += 1
            return original(*args)

        monkeypatch.setattr(compiled, name, counted)
    return calls


@needs_numba
def test_auto_takes_the_compiled_kernels_from_compiled_min_rows_on(monkeypatch: pytest.MonkeyPatch) -> None:
    calls = _count_calls(monkeypatch)
    previous = batch.use_kernels("auto")
    try:
        values = np.random.default_rng(5).normal(size=(4, 3))
        for rows, expected in ((batch.COMPILED_MIN_ROWS - 1, 0), (batch.COMPILED_MIN_ROWS, 1)):
            batch.segments(values, np.zeros(rows), np.full(rows, 0.5))
            batch.evaluate(values, np.linspace(0, 1, rows))
            assert calls == {"segments": expected, "evaluate": expected}
    finally:
        batch.use_kernels(previous)


@needs_numba
def test_the_compiled_choice_takes_every_batch_however_small(compiled_on: None, monkeypatch: pytest.MonkeyPatch) -> None:
    calls = _count_calls(monkeypatch)
    values = np.random.default_rng(6).normal(size=(3, 2))
    ours = batch.segments(values, np.array([0.25]), np.array([0.5]))
    batch.evaluate(values, np.array([0.5]))
    assert calls == {"segments": 1, "evaluate": 1}
    np.testing.assert_array_equal(ours, _nli_free_numpy(values, np.array([[0.25, 0.5]])))


def test_a_missing_numba_falls_back_to_numpy_silently(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(compiled, "AVAILABLE", False)
    previous = batch.use_kernels("auto")
    try:
        values = np.random.default_rng(3).normal(size=(4, 2))
        intervals = np.random.default_rng(4).uniform(0, 1, (50, 2))
        assert batch._compiled_kernels(3, 50, batch.MAX_COMPILED_DEGREE) is None
        np.testing.assert_array_equal(batch.segments(values, intervals[:, 0], intervals[:, 1]), _nli_free_numpy(values, intervals))
        with pytest.raises(MissingDependencyError, match="expected numba"):
            batch.use_kernels("compiled")
        assert batch.use_kernels("auto") == "auto"  # a refused choice leaves the previous one
    finally:
        batch.use_kernels(previous)


def test_the_compiled_choice_without_numba_is_refused_at_the_first_batch(monkeypatch: pytest.MonkeyPatch) -> None:
    """POLARCAD_KERNELS=compiled where numba is missing: import works, the first batch says what to install."""
    monkeypatch.setattr(compiled, "AVAILABLE", False)
    monkeypatch.setattr(batch, "_kernels", "compiled")  # as POLARCAD_KERNELS=compiled sets it at import
    values = np.random.default_rng(7).normal(size=(4, 2))
    with pytest.raises(MissingDependencyError, match=r"expected numba \(pip install polarcad\[fast\]\), got no module named numba"):
        batch.segments(values, np.zeros(3), np.ones(3))
    with pytest.raises(MissingDependencyError, match="expected numba"):
        batch.evaluate(values, np.zeros(3))
    high = batch.MAX_COMPILED_DEGREE + 2  # points: above the compiled degrees, numpy
    assert batch.segments(np.zeros((high, 2)), np.zeros(3), np.ones(3)).shape == (3, high, 2)


def test_a_bad_environment_choice_is_refused_at_the_first_batch_not_at_import() -> None:
    code = (
        "import numpy as np, polarcad; from polarcad.core.kernels import batch; from polarcad.errors import InvalidParameterError\n"
        "try:\n    batch.segments(np.ones((4, 3)), np.zeros(2), np.ones(2))\n"
        "except InvalidParameterError as error:\n    print(error)"
    )
    assert _run(code, POLARCAD_KERNELS="fortran") == "POLARCAD_KERNELS: expected one of auto, numpy, compiled, got 'fortran'"


@needs_numba
def test_without_a_writable_cache_folder_the_kernels_compile_uncached() -> None:
    """A read-only installation and no writable user cache: numba refuses cache=True; the kernels compile without it."""
    code = (
        "import numba.core.caching as caching\n"
        "def refuse(self):\n    raise PermissionError(13, 'read-only', self.get_cache_path())\n"
        "caching._CacheLocator.ensure_cache_path = refuse\n"
        "import numpy as np\nfrom polarcad.core.kernels import batch, compiled\n"
        "batch.use_kernels('compiled')\n"
        "values = np.arange(12.0).reshape(4, 3) ** 2\na, b = np.linspace(-1, 1, 9), np.linspace(2, 0, 9)\n"
        "ours = batch.segments(values, a, b)\nbatch.use_kernels('numpy')\n"
        "print(type(compiled.segments_cubic._cache).__name__, np.array_equal(ours, batch.segments(values, a, b)))"
    )
    assert _run(code) == "NullCache True"


@needs_numba
def test_each_kernel_is_compiled_once_whatever_the_arrays_flags() -> None:
    """Read-only arrays (a curve's frozen points, frozen parameters) and writable ones reach one machine-code version."""
    code = (
        "import numpy as np, polarcad\nfrom polarcad.core.kernels import batch, compiled\nbatch.use_kernels('compiled')\n"
        "frozen = np.linspace(0.1, 0.9, 9)\nfrozen.setflags(write=False)\n"
        "for degree in (1, 2, 3, 5):\n"
        "    points = np.arange(3.0 * (degree + 1)).reshape(degree + 1, 3) ** 2\n"
        "    curve = polarcad.BezierCurve(points)\n"
        "    curve.segments(np.stack([frozen / 2, frozen], axis=1)); curve.evaluate(frozen)\n"
        "    batch.segments(points, frozen / 2, frozen); batch.segments(points, frozen, frozen)\n"
        "    batch.evaluate(points, frozen); batch.evaluate(points.copy(), frozen.copy())\n"
        "names = ['segments_linear', 'segments_quadratic', 'segments_cubic', 'segments_rows', "
        "'evaluate_linear', 'evaluate_quadratic', 'evaluate_cubic']\n"
        "print(' '.join(str(len(getattr(compiled, name).signatures)) for name in names))"
    )
    assert _run(code) == "1 1 1 1 1 1 1"


def _nli_free_numpy(values: np.ndarray, intervals: np.ndarray) -> np.ndarray:
    previous = batch.use_kernels("numpy")
    try:
        return batch.segments(values, intervals[:, 0], intervals[:, 1])
    finally:
        batch.use_kernels(previous)


def _run(code: str, **env: str) -> str:
    environment = {name: value for name, value in os.environ.items() if name != "POLARCAD_KERNELS"} | env
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=environment, check=True, timeout=300)
    return done.stdout.strip()


def test_the_environment_variable_forces_numpy_and_import_polarcad_does_not_import_numba() -> None:
    """Small batches under auto never import numba; a batch of COMPILED_MIN_ROWS does (where installed); numpy never."""
    code = (
        "import sys, numpy as np, polarcad; from polarcad.core.kernels import batch; "
        "before = 'numba' in sys.modules; "
        "batch.segments(np.ones((4, 3)) * np.arange(4.0)[:, None], np.zeros(1000), np.ones(1000) / 2); "
        "batch.evaluate(np.arange(4.0)[:, None], np.linspace(0, 1, 1000)); "
        "small = 'numba' in sys.modules; n = batch.COMPILED_MIN_ROWS; "
        "batch.segments(np.ones((4, 3)) * np.arange(4.0)[:, None], np.zeros(n), np.ones(n) / 2); "
        "print(before, small, batch._kernels, 'numba' in sys.modules)"
    )
    assert _run(code, POLARCAD_KERNELS="NumPy") == "False False numpy False"
    before, small, choice, after = _run(code).split()
    assert (before, small, choice) == ("False", "False", "auto")
    assert after == str(compiled.AVAILABLE)  # numba is imported at the first batch that uses it, not before


# --------------------------------------------------------------------------- the kernels as plain Python (logic and coverage)
def test_powers_in_plain_python_are_the_numpy_powers() -> None:
    for count in (1, 2, 3, 4, 5, 8, 9, 26):
        for x in (0.3, -1.7, 1.0 - 2.0**-30):
            mine = np.empty(count)
            _plain(compiled.powers)(x, mine)
            np.testing.assert_array_equal(mine, batch._powers(np.array([x]), np.empty((count, 1)))[:, 0])


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 7])
def test_segment_kernels_in_plain_python(degree: int) -> None:
    """Every row and every fallback flag of the Python functions: the numpy kernel's bits, the right bad rows."""
    rng = np.random.default_rng(degree + 300)
    values = np.ascontiguousarray(rng.uniform(-1, 1, (degree + 1, 2)))
    a = np.array([0.2, -0.5, 0.7, 0.1, 0.4, 0.9])
    b = np.array([0.6, 1.5, 0.1, 1e-305, 1.0, 0.0])
    threshold = 2.0 ** (-1000.0 / degree)
    out, bad = np.empty((6, degree + 1, 2)), np.empty(6, dtype=np.intp)
    count = _plain(compiled.segments_rows)(values, batch._binomial_matrix(degree), a, b, threshold, out, bad)
    assert bad[:count].tolist() == [3]  # b = 1e-305 < 2**-1000: the basis could underflow
    reference = _nli_free_numpy(values, np.stack([a, b], axis=1))
    np.testing.assert_array_equal(np.delete(out, 3, axis=0), np.delete(reference, 3, axis=0))
    if degree <= 3:
        unrolled = {1: compiled.segments_linear, 2: compiled.segments_quadratic, 3: compiled.segments_cubic}[degree]
        again, flags = np.empty_like(out), np.empty(6, dtype=np.intp)
        assert _plain(unrolled)(values, a, b, threshold, again, flags) == 1 and flags[0] == 3
        np.testing.assert_array_equal(again, out)
    broken = values.copy()
    broken[0, 0] = np.inf
    with np.errstate(invalid="ignore"):  # inf * 0.0 is the check's nan
        assert _plain(compiled.segments_rows)(broken, batch._binomial_matrix(degree), a[:3], b[:3], threshold, out, bad) == 3
    plain_dispatch = compiled.segments(values, batch._binomial_matrix(degree), a, b, threshold, np.empty_like(out), bad)
    assert plain_dispatch == 1


@pytest.mark.parametrize("degree", [4, 9, 25])
def test_segments_rows_over_several_blocks_in_plain_python(degree: int) -> None:
    """Two full blocks and a partial one: every row the numpy kernel's bits, the risky rows flagged by their own index."""
    rows = 2 * compiled.SEGMENT_BLOCK + 3
    rng = np.random.default_rng(degree + 500)
    values = np.ascontiguousarray(rng.uniform(-1, 1, (degree + 1, 3)))
    a, b = rng.uniform(-0.5, 1.5, rows), rng.uniform(-0.5, 1.5, rows)
    risky = [5, compiled.SEGMENT_BLOCK, rows - 1]  # in the first, second and last (partial) block
    b[risky] = [1e-305, 1.0 - 2.0**-53, -1e-300]
    out, bad = np.empty((rows, degree + 1, 3)), np.empty(rows, dtype=np.intp)
    count = _plain(compiled.segments_rows)(values, batch._binomial_matrix(degree), a, b, 2.0 ** (-1000.0 / degree), out, bad)
    expected = [5, rows - 1] if degree < 19 else risky  # 1 - b = 2**-53 is risky only above degree 18
    assert bad[:count].tolist() == expected
    reference = _nli_free_numpy(values, np.stack([a, b], axis=1))
    np.testing.assert_array_equal(np.delete(out, expected, axis=0), np.delete(reference, expected, axis=0))


@pytest.mark.parametrize("degree", [1, 2, 3, 5])
def test_evaluate_kernels_in_plain_python(degree: int) -> None:
    rng = np.random.default_rng(degree + 400)
    values = np.ascontiguousarray(rng.uniform(-1, 1, (degree + 1, 3)))
    scaled = np.ascontiguousarray(batch._binomials(degree)[degree] * values)
    ts = np.array([0.0, 1.0, 0.25, -0.5, 1.5, 1e-305])
    threshold = 2.0 ** (-1000.0 / degree)
    out, bad = np.empty((6, 3)), np.empty(6, dtype=np.intp)
    assert _plain(compiled.evaluate_rows)(scaled, ts, threshold, out, bad) == 1 and bad[0] == 5
    _assert_values_within_bound(values, ts[:5], out[:5])
    np.testing.assert_array_equal(out[:2], values[[0, -1]])
    if degree <= 3:
        unrolled = {1: compiled.evaluate_linear, 2: compiled.evaluate_quadratic, 3: compiled.evaluate_cubic}[degree]
        again = np.empty_like(out)
        assert _plain(unrolled)(scaled, ts, threshold, again, bad) == 1 and bad[0] == 5
        _assert_values_within_bound(values, ts[:5], again[:5])
        scaled_bad = scaled.copy()
        scaled_bad[1, 2] = np.nan
        with np.errstate(invalid="ignore"):
            assert _plain(unrolled)(scaled_bad, ts[2:4], threshold, again, bad) == 2
    assert compiled.evaluate(scaled, ts, threshold, np.empty_like(out), bad) == 1
