"""The lecture's two quadratics (power form and BB-form) and a piece of each, as exact edges."""

from __future__ import annotations

from fractions import Fraction

STACK = "any"
NAME = "seed curves"


def build(a: Fraction = Fraction(1, 4), b: Fraction = Fraction(3, 4)):
    """Both seed curves whole, and their pieces on [a, b] (exact arithmetic, exported in float64)."""
    from polarcad.examples import Model, compound
    from polarcad.tools.demo import seed_curves

    curves = []
    for curve in seed_curves().values():
        curves += [curve, curve.segment(a, b)]
    return Model(
        name=NAME,
        description="gamma(t) = (1,3) + (0,1)t + (-1,2)t^2 and the BB-form quadratic (2,-1), (3,4), (1,3), "
        f"each with its piece on [{a}, {b}] (Q_i = F[a^(2-i), b^i])",
        curves=curves,
        shape=compound(curves),
    )
