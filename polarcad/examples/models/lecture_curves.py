"""The lecture's two quadratics (power form and BB-form) and a piece of each, as exact edges."""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from polarcad.examples import Model

from fractions import Fraction

STACK = "any"
NAME = "lecture curves"


def build(a: Fraction = Fraction(1, 4), b: Fraction = Fraction(3, 4)) -> Model:
    """Both lecture curves whole, and their pieces on [a, b] (exact arithmetic, exported in float64)."""
    from polarcad.examples import Model, compound
    from polarcad.examples.lecture import lecture_curves

    curves = []
    for curve in lecture_curves().values():
        curves += [curve, curve.segment(a, b)]
    return Model(
        name=NAME,
        description="gamma(t) = (1,3) + (0,1)t + (-1,2)t^2 and the BB-form quadratic (2,-1), (3,4), (1,3), "
        f"each with its piece on [{a}, {b}] (Q_i = F[a^(2-i), b^i])",
        curves=curves,
        shape=compound(curves),
    )
