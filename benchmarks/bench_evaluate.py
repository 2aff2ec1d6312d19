"""A curve at many parameters: polarcad.BezierCurve.evaluate against OCCT, dhermes' bezier and geomdl.

Same curve, same parameters (uniform in [0, 1], fixed seed), one run:

* OCCT: ``Geom_BezierCurve.Value(t).Coord()`` per parameter, from Python, into
  an ``(N, 3)`` array; timed on the first ``occt_count`` parameters and scaled
  per parameter to N (said in the peer's name);
* ``bezier.Curve.evaluate_multi`` (dhermes' ``bezier``, compiled Fortran;
  nodes in Fortran order ``(3, d + 1)``), on all N parameters; its result is
  ``(3, N)``, which is what is timed (no transpose);
* geomdl (pure Python): the Bezier curve as a clamped B-spline
  (``geomdl.BSpline.Curve``, knots 0^(d+1) 1^(d+1)), ``evaluate_list`` on the
  first ``geomdl_count`` parameters, scaled per parameter to N.

Every peer's values are checked against polarcad's before timing.

Both float64 kernels run in the same run, as in :mod:`benchmarks.bench_segments`:
the numpy kernels (the row without a suffix, ``batch.use_kernels("numpy")``)
and, where numba is installed (the extra ``polarcad[fast]``) and the degree is
one the compiled evaluate kernel takes (1 .. ``batch.MAX_COMPILED_EVALUATE_DEGREE``),
the compiled kernels (the row "compiled (numba)", with the numpy kernels as
one more peer; target at degree 3: >= 2x faster). Its size column says how
long its first call in this process took (loading the cached machine code, or
compiling it once per machine). The two kernels sum the basis products in
different orders, so their values may differ in the last bits: each is within
4 d eps S of the exact value (tests/core/test_kernels_compiled.py checks both
against the exact reference), so here they are checked to agree within
8 d eps S, S = sum_i C(d, i) (1 - t)^(d-i) t^i |P_i| (t in [0, 1]).
"""

from __future__ import annotations

import numpy as np

import polarcad
from benchmarks.bench_segments import compiled_available, first_call, kernels
from benchmarks.timing import Row, Timing, best_and_median, scaled
from polarcad.core.kernels import batch

EPS = 2.0**-52


def _occt_values(original, parameters: list[float]) -> np.ndarray:
    out = np.empty((len(parameters), 3))
    for row, t in enumerate(parameters):
        out[row] = original.Value(t).Coord()
    return out


def _agree(points: np.ndarray, parameters: np.ndarray, first: np.ndarray, second: np.ndarray) -> bool:
    """Whether two float64 values of the curve at t in [0, 1] are within 8 d eps S(t) of each other (both within 4 d eps S)."""
    degree = points.shape[0] - 1
    with kernels("numpy"):
        scale = polarcad.BezierCurve(np.abs(points)).evaluate(parameters)  # S(t), to within (1 + 4 d eps): below the margin
    return bool(np.all(np.abs(first - second) <= 8 * degree * EPS * scale * (1 + 8 * degree * EPS)))


def _case(degree: int, count: int, occt_count: int, geomdl_count: int, repeats: int, seed: int) -> list[Row]:
    import bezier
    from geomdl import BSpline

    from polarcad.occt import compat

    from OCP.Geom import Geom_BezierCurve

    rng = np.random.default_rng(seed)
    points = rng.uniform(-1, 1, (degree + 1, 3))
    parameters = rng.uniform(0, 1, count)
    curve = polarcad.BezierCurve(points)
    original = Geom_BezierCurve(compat.point_array(points))
    occt_parameters = parameters[:occt_count].tolist()
    dhermes = bezier.Curve(np.asfortranarray(points.T), degree=degree)
    spline = BSpline.Curve()
    spline.degree = degree
    spline.ctrlpts = points.tolist()
    spline.knotvector = [0.0] * (degree + 1) + [1.0] * (degree + 1)
    geomdl_parameters = parameters[:geomdl_count].tolist()

    with kernels("numpy"):
        ours = curve.evaluate(parameters)
    assert np.allclose(_occt_values(original, occt_parameters), ours[:occt_count], rtol=0, atol=1e-9)
    assert np.allclose(dhermes.evaluate_multi(parameters).T, ours, rtol=0, atol=1e-9)
    assert np.allclose(np.array(spline.evaluate_list(geomdl_parameters)), ours[:geomdl_count], rtol=0, atol=1e-9)

    few = max(3, repeats // 2)
    peers: dict[str, Timing] = {
        f"OCCT Value (timed on {occt_count:,}, scaled)": scaled(
            best_and_median(lambda: _occt_values(original, occt_parameters), few), count / occt_count
        ),
        "bezier (dhermes) evaluate_multi": best_and_median(lambda: dhermes.evaluate_multi(parameters), repeats),
        f"geomdl evaluate_list (timed on {geomdl_count:,}, scaled)": scaled(
            best_and_median(lambda: spline.evaluate_list(geomdl_parameters), few), count / geomdl_count
        ),
    }
    names = list(peers)
    targets = {names[0]: ">= 10x faster", names[2]: "report"}
    minimum = {names[0]: 10.0}
    if degree == 3:
        targets[names[1]], minimum[names[1]] = "within 2x (ratio >= 0.5x)", 0.5
    else:
        targets[names[1]] = "report"
    with kernels("numpy"):
        polarcad_time = best_and_median(lambda: curve.evaluate(parameters), repeats)
    rows = [Row(f"evaluate, degree {degree}, 3D", f"{count:,} parameters", polarcad_time, dict(peers), targets=targets, minimum=minimum)]
    if degree <= batch.MAX_COMPILED_EVALUATE_DEGREE and compiled_available():
        with kernels("compiled"):
            first = first_call(lambda: curve.evaluate(parameters))
            assert _agree(points, parameters, curve.evaluate(parameters), ours), "compiled and numpy kernels disagree"
            compiled_time = best_and_median(lambda: curve.evaluate(parameters), repeats)
        numpy_name = "polarcad numpy kernels (row above)"
        peers[numpy_name] = polarcad_time
        targets = {**targets, numpy_name: ">= 2x faster" if degree == 3 else "report"}
        minimum = {**minimum, numpy_name: 2.0} if degree == 3 else dict(minimum)
        rows.append(
            Row(
                f"evaluate, degree {degree}, 3D, compiled (numba)",
                f"{count:,} parameters (first call {first * 1e3:.0f} ms)",
                compiled_time,
                peers,
                targets=targets,
                minimum=minimum,
            )
        )
    return rows


def run(repeats: int = 7) -> list[Row]:
    return [
        *_case(3, 1_000_000, 100_000, 10_000, repeats, seed=30),
        *_case(25, 1_000_000, 100_000, 1_000, repeats, seed=31),
    ]
