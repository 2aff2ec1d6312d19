"""Surfaces (issue 16): polarcad's patch, trim, evaluate and Bezier extraction against OCCT's, time and accuracy.

* ``BezierSurface.patch(a, b, c, d)`` (the blossom, one NLI per direction on
  the surface seen as one curve of rows) against ``Geom_BezierSurface.Copy()``
  + ``Segment(a, b, c, d)``, and the same plus reading the poles back, from
  Python: degrees 3 x 3, 15 x 15 and 25 x 25 (OCCT's limit);
* ``BSplineSurface.trim(a, b, c, d)`` of a bicubic of 8 x 8 spans against
  ``Geom_BSplineSurface.Copy()`` + ``Segment``;
* ``BSplineSurface.evaluate`` on a 100 x 100 grid against
  ``Geom_BSplineSurface.Value(u, v)`` per point, from Python (timed on the
  first 1,000 points, scaled per point: said in the peer's name);
* ``BSplineSurface.bezier_patches()`` against
  ``GeomConvert_BSplineSurfaceToBezierSurface`` + every patch's poles read
  back into an array.

Accuracy, in each row's size column: each side's worst |error| against the
exact Fraction result (polarcad's own exact path, on the same float64 input),
in units of eps S. For a Bezier patch S_ij is the documented scale of
``BezierSurface.patch`` (the same double NLI run on |P| with weights |1 - a|,
|a| in u, then |1 - c|, |c| in v; polarcad's bound 4 (m + n)); for the
B-spline rows S is the net's size max |P_ij| (a stated global scale; the
documented bounds are per point). OCCT's ``Segment`` goes through the power
basis: its error grows with the degree (about 1e11 eps S at 25 x 25).

Each row's two sides run interleaved (:func:`benchmarks.timing.interleaved`),
best and median shown. Targets (``minimum``) only where polarcad must win on
this machine, decided from measurements (see :func:`run`); the rest are
reported.
"""

from __future__ import annotations

from collections.abc import Callable
from fractions import Fraction
from functools import cache
from typing import Any

import numpy as np

from benchmarks.timing import Row, Timing, interleaved, scaled
from polarcad.core.kernels.surface import patch_error_scale

EPS = float(np.finfo(np.float64).eps)

INTERVAL = (0.123456, 0.876543, 0.2345678, 0.7654321)
"""The patch / trim rectangle [a, b] x [c, d] (inside, not at knots)."""

REVERSED = (0.876543, 0.123456, 0.7654321, 0.2345678)
"""The same rectangle run backwards both ways (b < a, d < c)."""

EXTRAPOLATED = (-0.2345678, 1.3456789, 0.1234567, 1.2345678)
"""A rectangle reaching past [0, 1]^2 (the blossom extrapolates; OCCT's Segment accepts it too)."""


def _bezier(degree: int, seed: int) -> Any:
    from polarcad.core.surface import BezierSurface

    return BezierSurface(np.random.default_rng(seed).uniform(-1.0, 1.0, (degree + 1, degree + 1, 3)))


def _bspline(spans: int = 8, degree: int = 3, seed: int = 8) -> Any:
    from polarcad.core.bspline_surface import BSplineSurface

    rng = np.random.default_rng(seed)
    knots = [np.concatenate([[0.0] * (degree + 1), np.sort(rng.uniform(0.0, 1.0, spans - 1)), [1.0] * (degree + 1)]) for _ in range(2)]
    points = rng.normal(size=(spans + degree, spans + degree, 3))
    return BSplineSurface(points, knots[0], knots[1])


def _occt(surface: Any) -> Any:
    from polarcad.occt.surfaces import surface_to_occt

    return surface_to_occt(surface)


def _poles(geom: Any) -> np.ndarray:
    rows, columns = geom.NbUPoles(), geom.NbVPoles()
    return np.array([[geom.Pole(i, j).Coord() for j in range(1, columns + 1)] for i in range(1, rows + 1)])


def _segmented(geom: Any, *bounds: float) -> Any:
    copy = geom.Copy()
    copy.Segment(*bounds)
    return copy


def units(computed: np.ndarray, exact: np.ndarray, scale: np.ndarray | float) -> float:
    """max |computed - exact| / (eps S), the differences exact (Fractions), S per entry or one number.

    >>> units(np.array([1.0 + 2.0**-52]), np.array([Fraction(1)], dtype=object), 1.0)
    1.0
    """
    scales = np.broadcast_to(np.asarray(scale, dtype=np.float64), computed.shape).ravel().tolist()
    pairs = zip(computed.ravel().tolist(), exact.ravel().tolist(), scales, strict=True)
    return max(float(abs(Fraction(x) - e) / Fraction(EPS * s)) if s else 0.0 for x, e, s in pairs)


@cache
def patch_accuracy(degree: int, rectangle: tuple[float, float, float, float] = INTERVAL) -> tuple[float, float]:
    """Worst error of polarcad's patch and OCCT's Segment on ``rectangle``, in eps S_ij (see the module docstring).

    The surface is the row's (:func:`_bezier` with seed ``degree``); computed once per process and rectangle (the
    exact 25 x 25 patch takes about 10 s).
    """
    surface = _bezier(degree, seed=degree)
    a, b, c, d = rectangle
    exact = surface.to_exact().patch(*(Fraction(t) for t in rectangle)).points
    scale = patch_error_scale(np.asarray(surface.points), a, b, c, d)
    ours = units(np.asarray(surface.patch(a, b, c, d).points), exact, scale)
    theirs = units(_poles(_segmented(_occt(surface), a, b, c, d)), exact, scale)
    return ours, theirs


def trim_accuracy(surface: Any) -> tuple[float, float]:
    """Worst error of polarcad's trim and OCCT's Segment on :data:`INTERVAL`, in eps max |P|.

    Inside the domain the de Boor weights are convex, so S <= max |P| and polarcad's bound 6 (p + q) eps S
    (:meth:`polarcad.BSplineSurface.trim`) holds in these units.
    """
    exact = surface.to_exact().trim(*(Fraction(t) for t in INTERVAL)).points
    scale = float(np.abs(surface.points).max())
    ours = units(np.asarray(surface.trim(*INTERVAL).points), exact, scale)
    theirs = units(_poles(_segmented(_occt(surface), *INTERVAL)), exact, scale)
    return ours, theirs


def _loop(function: Callable[[], object], count: int) -> Callable[[], object]:
    return lambda: [function() for _ in range(count)]


def _per_call(functions: dict[str, Callable[[], object]], count: int, repeats: int) -> dict[str, Timing]:
    timings = interleaved({name: _loop(function, count) for name, function in functions.items()}, repeats)
    return {name: scaled(timing, 1 / count) for name, timing in timings.items()}


def _against_segment(ours: Callable[[], object], geom: Any, count: int, repeats: int) -> tuple[Timing, dict[str, Timing]]:
    """Per-call timings of ``ours`` and of OCCT's Copy + Segment on :data:`INTERVAL` (and with the poles read back)."""
    functions = {
        "polarcad": ours,
        "OCCT Copy + Segment": lambda: _segmented(geom, *INTERVAL),
        "OCCT Copy + Segment + poles read back": lambda: _poles(_segmented(geom, *INTERVAL)),
    }
    timings = _per_call(functions, count, repeats)
    return timings.pop("polarcad"), timings


def _patch_row(degree: int, count: int, repeats: int) -> Row:
    surface = _bezier(degree, seed=degree)
    polarcad_time, peers = _against_segment(lambda: surface.patch(*INTERVAL), _occt(surface), count, repeats)
    ours, theirs = patch_accuracy(degree)
    size = (
        f"{degree} x {degree} (per call, {count} in a row); worst error polarcad {ours:.2g} eps S "
        f"(bound 4 (m + n) = {8 * degree}), OCCT {theirs:.2g} eps S"
    )
    return Row("BezierSurface.patch", size, polarcad_time, peers, target="reported")


def _trim_row(surface: Any, repeats: int) -> Row:
    polarcad_time, peers = _against_segment(lambda: surface.trim(*INTERVAL), _occt(surface), 20, repeats)
    ours, theirs = trim_accuracy(surface)
    size = (
        f"bicubic, 8 x 8 spans (per call, 20 in a row); worst error polarcad {ours:.2g} eps max|P| "
        f"(bound 6 (p + q) = 36), OCCT {theirs:.2g} eps max|P|"
    )
    return Row("BSplineSurface.trim", size, polarcad_time, peers, target="reported")


def _evaluate_row(surface: Any, repeats: int, side: int = 100, timed: int = 1000) -> Row:
    geom = _occt(surface)
    grid = np.linspace(0.0, 1.0, side)
    us, vs = (axis.ravel() for axis in np.meshgrid(grid, grid, indexing="ij"))
    pairs = list(zip(us.tolist(), vs.tolist(), strict=True))[:timed]

    def occt_values() -> np.ndarray:
        return np.array([geom.Value(u, v).Coord() for u, v in pairs])

    ours = np.asarray(surface.evaluate(us, vs))
    scale = float(np.abs(surface.points).max())
    difference = float(np.max(np.abs(ours[:timed] - occt_values()))) / (EPS * scale)
    name = f"OCCT Value(u, v) per point (timed on {timed:,}, scaled)"
    timings = interleaved({"polarcad": lambda: surface.evaluate(us, vs), name: occt_values}, repeats)
    size = f"bicubic, 8 x 8 spans, {side * side:,} points; largest |polarcad - OCCT| {difference:.2g} eps max|P|"
    return Row("BSplineSurface.evaluate", size, timings["polarcad"], {name: scaled(timings[name], side * side / timed)}, target="reported")


def _patches_row(surface: Any, repeats: int) -> Row:
    from OCP.GeomConvert import GeomConvert_BSplineSurfaceToBezierSurface

    geom = _occt(surface)

    def occt_patches() -> list[np.ndarray]:
        converter = GeomConvert_BSplineSurfaceToBezierSurface(geom)
        return [_poles(converter.Patch(i, j)) for i in range(1, converter.NbUPatches() + 1) for j in range(1, converter.NbVPatches() + 1)]

    ours = [patch.points for row in surface.bezier_patches() for patch in row]
    theirs = occt_patches()
    scale = float(np.abs(surface.points).max())
    difference = max(float(np.max(np.abs(np.asarray(p) - q))) for p, q in zip(ours, theirs, strict=True)) / (EPS * scale)
    name = "GeomConvert_BSplineSurfaceToBezierSurface + poles"
    timings = interleaved({"polarcad": surface.bezier_patches, name: occt_patches}, repeats)
    size = f"bicubic, 8 x 8 spans ({len(ours)} patches); largest |polarcad - OCCT| {difference:.2g} eps max|P|"
    return Row(
        "BSplineSurface.bezier_patches", size, timings["polarcad"], {name: timings[name]}, target="faster than OCCT", minimum={name: 1.0}
    )


def accuracy() -> tuple[str, bool]:
    """The patch accuracy in one line, and whether polarcad kept its bound 4 (m + n) everywhere.

    The patch rows' rectangle inside [0, 1]^2 at degrees 3, 15 and 25, and at degrees 15 and 25 the same
    rectangle reversed both ways (:data:`REVERSED`) and one reaching past the square (:data:`EXTRAPOLATED`).
    """
    cases = {f"{d} x {d}": (d, INTERVAL) for d in (3, 15, 25)}
    for d in (15, 25):
        cases |= {f"{d} x {d} reversed": (d, REVERSED), f"{d} x {d} extrapolated": (d, EXTRAPOLATED)}
    errors = {name: (d, *patch_accuracy(d, rectangle)) for name, (d, rectangle) in cases.items()}
    figures = ", ".join(f"{name}: {ours:.2g} ({8 * d}) / {theirs:.2g}" for name, (d, ours, theirs) in errors.items())
    text = f"surface patch accuracy, worst |error| / (eps S_ij), polarcad (its bound) / OCCT Segment: {figures}"
    return text, all(ours <= 8 * d for d, ours, _ in errors.values())


def run(repeats: int = 7) -> list[Row]:
    """Every row (see the module docstring), one run, both sides interleaved.

    Targets, decided from measurements on this machine (issue 16): ``bezier_patches`` must beat
    GeomConvert + reading the poles (2.0x faster in both stacks). The patch and trim rows lose on
    time to OCCT's compiled Copy + Segment (numpy calls per NLI stage against one C++ call; about
    40x at 3 x 3 on a quiet machine) and win on accuracy at high degree (OCCT's power basis);
    evaluate is 1.4-1.6x faster than OCCT's Value loop on a quiet machine but fell to 0.5-0.8x
    under load: those are reported.
    """
    surface = _bspline()
    return [
        _patch_row(3, 50, repeats),
        _patch_row(15, 20, repeats),
        _patch_row(25, 10, repeats),
        _trim_row(surface, repeats),
        _evaluate_row(surface, repeats),
        _patches_row(surface, repeats),
    ]
