"""The demo's content: the seed's two example curves, their polar forms at work.

>>> text = seed_examples_text()
>>> "F[0, 1] = (1, 7/2)" in text
True
"""

from __future__ import annotations

from fractions import Fraction

from polarcad.core.bezier import BezierCurve

__all__ = ["seed_curves", "seed_examples_text"]


def seed_curves() -> dict[str, BezierCurve]:
    """The seed's two quadratics, exactly (Fractions).

    ``power form``: gamma(t) = (1, 3) + (0, 1) t + (-1, 2) t^2;
    ``BB-form``: gamma(t) = (1-t)^2 (2, -1) + 2 (1-t) t (3, 4) + t^2 (1, 3).

    >>> sorted(seed_curves())
    ['BB-form', 'power form']
    """
    one = Fraction(1)
    power = BezierCurve.from_power([[one, 3 * one], [0 * one, one], [-one, 2 * one]])
    bernstein = BezierCurve([[2 * one, -one], [3 * one, 4 * one], [one, 3 * one]])
    return {"power form": power, "BB-form": bernstein}


def _point(point) -> str:  # noqa: ANN001 - a row of Fractions
    return "(" + ", ".join(str(x) for x in point) + ")"


def seed_examples_text(a: Fraction = Fraction(1, 4), b: Fraction = Fraction(3, 4)) -> str:
    """A plain-text account of both seed curves and their piece on [a, b].

    Control points by the control point property P_i = F[0^(d-i), 1^i], and the
    piece's polygon by the reparametrization property Q_i = F[a^(d-i), b^i],
    all in exact arithmetic.
    """
    lines = []
    for name, curve in seed_curves().items():
        d = curve.degree
        lines.append(f"{name}: degree {d}")
        if name == "power form":
            lines.append("  gamma(t) = (1, 3) + (0, 1) t + (-1, 2) t^2")
            lines.append("  F[u1, u2] = (1, 3) + (0, 1) (u1 + u2) / 2 + (-1, 2) u1 u2")
        else:
            lines.append("  gamma(t) = (1-t)^2 (2, -1) + 2 (1-t) t (3, 4) + t^2 (1, 3)")
        for i in range(d + 1):
            arguments = [0] * (d - i) + [1] * i
            lines.append(f"  P_{i} = F[{', '.join(map(str, arguments))}] = {_point(curve.blossom(*arguments))}")
        piece = curve.segment(a, b)
        lines.append(f"  piece on [{a}, {b}], Q_i = F[a^(d-i), b^i]:")
        for i, point in enumerate(piece.points):
            arguments = ["a"] * (d - i) + ["b"] * i
            lines.append(f"    Q_{i} = F[{', '.join(arguments)}] = {_point(point)}")
        middle = (a + b) / 2
        lines.append(f"  check: gamma({middle}) = {_point(curve(middle))} = piece(1/2) = {_point(piece(Fraction(1, 2)))}")
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"
