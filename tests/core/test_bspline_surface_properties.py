"""Hypothesis properties of BSplineSurface's polar-form identities, in exact (Fraction) arithmetic: equal, not close."""

from __future__ import annotations

from fractions import Fraction as Fr

from hypothesis import assume, given
from hypothesis import strategies as st

import polarcad
from polarcad.core.bspline_surface import BSplineSurface
from tests.hypothesis_settings import fuzz_settings

PROPERTIES = fuzz_settings(20)  # derandomized in make test, many random examples in make fuzz
coordinates = st.fractions(min_value=-6, max_value=6, max_denominator=8)


@st.composite
def knot_vectors(draw, count: int, degree: int) -> list[Fr]:
    gaps = draw(st.lists(st.sampled_from([Fr(0), Fr(1, 4), Fr(1, 2), Fr(1)]), min_size=count + degree, max_size=count + degree))
    knots = [Fr(0)]
    for gap in gaps:
        knots.append(knots[-1] + gap)
    return knots


@st.composite
def exact_surfaces(draw) -> BSplineSurface:
    p, q = draw(st.integers(1, 3)), draw(st.integers(1, 3))
    m, n = draw(st.integers(p + 1, p + 3)), draw(st.integers(q + 1, q + 3))
    points = [[[draw(coordinates) for _ in range(2)] for _ in range(n)] for _ in range(m)]
    weights = None
    if draw(st.booleans()):
        weight = st.fractions(min_value=Fr(1, 2), max_value=3, max_denominator=4)
        weights = [[draw(weight) for _ in range(n)] for _ in range(m)]
    try:
        return BSplineSurface(points, draw(knot_vectors(m, p)), draw(knot_vectors(n, q)), weights)
    except polarcad.InvalidCurveError:
        assume(False)
        raise


def inside(draw, domain: tuple[Fr, Fr]) -> Fr:
    start, end = domain
    return start + (end - start) * draw(st.fractions(min_value=0, max_value=1, max_denominator=12))


def samples(surface: BSplineSurface) -> list[tuple[Fr, Fr]]:
    (u0, u1), (v0, v1) = surface.u_domain, surface.v_domain
    return [(u0 + (u1 - u0) * s, v0 + (v1 - v0) * t) for s, t in [(Fr(0), Fr(1)), (Fr(1, 3), Fr(1, 2)), (Fr(1), Fr(3, 4))]]


@PROPERTIES
@given(exact_surfaces())
def test_bezier_patches_reproduce_the_surface(surface: BSplineSurface) -> None:
    u_knots, v_knots = surface.u_knots, surface.v_knots
    u_spans = [k for k in range(surface.degree_u, len(u_knots) - surface.degree_u - 1) if u_knots[k] < u_knots[k + 1]]
    v_spans = [k for k in range(surface.degree_v, len(v_knots) - surface.degree_v - 1) if v_knots[k] < v_knots[k + 1]]
    for row, k in zip(surface.bezier_patches(), u_spans, strict=True):
        for patch, l in zip(row, v_spans, strict=True):  # noqa: E741 - the v span, as in F_kl
            piece = BSplineSurface.from_bezier(patch)
            for s, t in [(Fr(0), Fr(0)), (Fr(1, 4), Fr(2, 3)), (Fr(1), Fr(1))]:
                u = u_knots[k] + (u_knots[k + 1] - u_knots[k]) * s
                v = v_knots[l] + (v_knots[l + 1] - v_knots[l]) * t
                assert piece(s, t).tolist() == surface(u, v).tolist()


@PROPERTIES
@given(exact_surfaces(), st.data())
def test_trim_then_evaluate_is_evaluate(surface: BSplineSurface, data: st.DataObject) -> None:
    a, b = (inside(data.draw, surface.u_domain) for _ in range(2))
    c, d = (inside(data.draw, surface.v_domain) for _ in range(2))
    assume(a != b and c != d)
    piece = surface.trim(a, b, c, d)
    assert piece.u_domain == (min(a, b), max(a, b)) and piece.is_clamped
    for u, v in samples(piece):
        mirrored_u = u if a < b else a + b - u
        mirrored_v = v if c < d else c + d - v
        assert piece(u, v).tolist() == surface(mirrored_u, mirrored_v).tolist()


@PROPERTIES
@given(exact_surfaces(), st.data())
def test_knot_insertion_keeps_the_surface(surface: BSplineSurface, data: st.DataObject) -> None:
    u, v = inside(data.draw, surface.u_domain), inside(data.draw, surface.v_domain)
    try:
        refined = surface.insert_knot_u(u).insert_knot_v(v)
    except polarcad.InvalidParameterError:
        return  # the multiplicity limit: refused, as documented
    assert refined.points.shape[:2] == (surface.points.shape[0] + 1, surface.points.shape[1] + 1)
    for x, y in samples(surface):
        assert refined(x, y).tolist() == surface(x, y).tolist()


@PROPERTIES
@given(exact_surfaces(), st.data())
def test_iso_curves_are_the_surface_along_the_line(surface: BSplineSurface, data: st.DataObject) -> None:
    u0, v0 = inside(data.draw, surface.u_domain), inside(data.draw, surface.v_domain)
    along_v, along_u = surface.iso_u(u0), surface.iso_v(v0)
    assert (along_v.degree, along_u.degree) == (surface.degree_v, surface.degree_u)
    for u, v in samples(surface):
        assert along_v(v).tolist() == surface(u0, v).tolist()
        assert along_u(u).tolist() == surface(u, v0).tolist()


@PROPERTIES
@given(exact_surfaces())
def test_transpose_and_reversal_identities(surface: BSplineSurface) -> None:
    (u0, u1), (v0, v1) = surface.u_domain, surface.v_domain
    assert surface.transpose().transpose() == surface
    assert surface.reverse_u().reverse_u() == surface and surface.reverse_v().reverse_v() == surface
    assert surface.reverse_u().transpose() == surface.transpose().reverse_v()
    for u, v in samples(surface):
        value = surface(u, v).tolist()
        assert surface.transpose()(v, u).tolist() == value
        assert surface.reverse_u()(u0 + u1 - u, v).tolist() == value
        assert surface.reverse_v()(u, v0 + v1 - v).tolist() == value


@PROPERTIES
@given(exact_surfaces(), st.integers(0, 1), st.integers(0, 1))
def test_elevation_keeps_the_surface(surface: BSplineSurface, times_u: int, times_v: int) -> None:
    raised = surface.elevate(times_u, times_v)
    assert raised.degrees == (surface.degree_u + times_u, surface.degree_v + times_v)
    for u, v in samples(surface):
        assert raised(u, v).tolist() == surface(u, v).tolist()


@PROPERTIES
@given(exact_surfaces(), st.data())
def test_a_patch_is_the_surface_reparametrized(surface: BSplineSurface, data: st.DataObject) -> None:
    u_knots, v_knots = surface.u_knots, surface.v_knots
    k = data.draw(st.sampled_from([k for k in range(surface.degree_u, len(u_knots) - surface.degree_u - 1) if u_knots[k] < u_knots[k + 1]]))
    l = data.draw(st.sampled_from([k for k in range(surface.degree_v, len(v_knots) - surface.degree_v - 1) if v_knots[k] < v_knots[k + 1]]))  # noqa: E741
    a, b = (u_knots[k] + (u_knots[k + 1] - u_knots[k]) * data.draw(st.fractions(0, 1, max_denominator=6)) for _ in range(2))
    c, d = (v_knots[l] + (v_knots[l + 1] - v_knots[l]) * data.draw(st.fractions(0, 1, max_denominator=6)) for _ in range(2))
    patch = BSplineSurface.from_bezier(surface.patch(a, b, c, d))
    for s, t in [(Fr(0), Fr(1)), (Fr(1, 2), Fr(1, 3))]:
        assert patch(s, t).tolist() == surface(a + (b - a) * s, c + (d - c) * t).tolist()


@PROPERTIES
@given(exact_surfaces(), st.integers(0, 2), st.integers(0, 2))
def test_exact_elevation_is_the_curves_cross_span_elevation(surface: BSplineSurface, times_u: int, times_v: int) -> None:
    """The Bezier-formula / convex-blossom route of BSplineSurface.elevate gives the control points and knots of
    BSplineCurve.elevate on each direction view (the cross-span blossoms of deboor.elevate_once), exactly."""
    u_step = None if times_u == 0 else (lambda curve: curve.elevate(times_u))
    v_step = None if times_v == 0 else (lambda curve: curve.elevate(times_v))
    assert surface.elevate(times_u, times_v) == surface._through(u_step, v_step, "the curves' elevation")
