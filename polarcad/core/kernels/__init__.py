"""Stateless array kernels under the curve classes: no input checks, no stability promise.

Like dhermes/bezier's ``hazmat``: these functions take arrays polarcad has
already checked (see :mod:`polarcad.core._checks`) and return arrays; they do
not validate shapes, dtypes or finiteness, and their names and signatures may
change in any release. Use :class:`polarcad.BezierCurve`,
:class:`polarcad.BSplineCurve` and :func:`polarcad.blossom` unless you need the
raw arrays and accept that.

What is promised is the mathematics: each kernel documents its accuracy bound
next to its code, and runs unchanged on float64 arrays and on object arrays of
:class:`fractions.Fraction` (exact arithmetic).

Modules
-------
nli
    Bezier polar forms by nested linear interpolation: blossoms, segments,
    values, the running-error scale, power-basis matrices, degree elevation.
batch
    Many intervals or parameters of one Bezier curve at once (O(d^2) segments).
rational
    Homogeneous points and the signs of a rational piece's weights.
knots
    The knot-vector check (vectorised), the span table and span lookup.
deboor
    B-splines: de Boor-Ramshaw stages, span blossoms, Boehm insertion, trims,
    elevation of exact curves, Bezier extraction.
elevation
    Degree elevation of clamped B-splines by convex blossoms (float64, with
    its proved bound, and exact); the Bezier formula on all pieces at once.
batch, compiled
    (see above) and the optional numba kernels of the batch functions
    (extra ``polarcad[fast]``), chosen by :func:`batch.use_kernels`.
derivatives, frames
    Derivatives of any order (hodographs, de Boor difference stages, the
    quotient rule), derivative curves; tangent, normal, binormal, curvature,
    torsion.
roots, roots_small, extrema
    Real roots of Bernstein polynomials (subdivision, enclosures, the one
    Bernstein product); the same in Python floats for a few polynomials; the
    span equations of the tight box and the closest point.
quadrature, arclength
    Certified arc length (Gauss-Legendre on a Bernstein ellipse, the
    chord/polygon bracket) and its inverse.
clipping
    Subdivision of curve pairs for intersections.
reduction
    Degree reduction and knot removal with certified deviations.

>>> import numpy as np
>>> from polarcad.core import kernels
>>> kernels.nli.segment_kernel(np.array([[0.0], [1.0], [4.0]]), 0.0, 0.5)[:, 0]
array([0. , 0.5, 1.5])
"""

from polarcad.core.kernels import batch, deboor, knots, nli, rational

__all__ = ["batch", "deboor", "knots", "nli", "rational"]
