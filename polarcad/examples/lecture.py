"""The two example curves of the polar-forms lecture, exactly, and a plain-text account of them.

The lecture (Ramshaw's polar forms, taught as nested linear interpolation) works
two quadratics by hand: one in power form, one in BB-form. polarcad's demo
prints their control points by the control point property P_i = F[0^(d-i), 1^i]
and the polygon of a piece by the reparametrization property
Q_i = F[a^(d-i), b^i], in exact arithmetic.

>>> text = lecture_text()
>>> "F[0, 1] = (1, 7/2)" in text
True
"""

from __future__ import annotations

from collections.abc import Iterable
from fractions import Fraction

from polarcad.core.bezier import BezierCurve

__all__ = ["LECTURE_INTERVAL", "lecture_curves", "lecture_text"]

LECTURE_INTERVAL = (Fraction(1, 4), Fraction(3, 4))
"""The piece [a, b] the demo cuts from both curves."""


def lecture_curves() -> dict[str, BezierCurve]:
    """The lecture's two quadratics, exactly (Fractions).

    ``power form``: gamma(t) = (1, 3) + (0, 1) t + (-1, 2) t^2;
    ``BB-form``: gamma(t) = (1-t)^2 (2, -1) + 2 (1-t) t (3, 4) + t^2 (1, 3).

    >>> sorted(lecture_curves())
    ['BB-form', 'power form']
    """
    one = Fraction(1)
    power = BezierCurve.from_power([[one, 3 * one], [0 * one, one], [-one, 2 * one]])
    bernstein = BezierCurve([[2 * one, -one], [3 * one, 4 * one], [one, 3 * one]])
    return {"power form": power, "BB-form": bernstein}


def _point(point: Iterable[Fraction]) -> str:
    return "(" + ", ".join(str(x) for x in point) + ")"


def _curve_text(name: str, curve: BezierCurve, a: Fraction, b: Fraction) -> list[str]:
    d = curve.degree
    lines = [f"{name}: degree {d}"]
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
        names = ["a"] * (d - i) + ["b"] * i
        lines.append(f"    Q_{i} = F[{', '.join(names)}] = {_point(point)}")
    middle = (a + b) / 2
    lines.append(f"  check: gamma({middle}) = {_point(curve(middle))} = piece(1/2) = {_point(piece(Fraction(1, 2)))}")
    return lines


def lecture_text(a: Fraction = LECTURE_INTERVAL[0], b: Fraction = LECTURE_INTERVAL[1]) -> str:
    """A plain-text account of both lecture curves and their piece on [a, b].

    Control points by the control point property P_i = F[0^(d-i), 1^i], and the
    piece's polygon by the reparametrization property Q_i = F[a^(d-i), b^i],
    all in exact arithmetic.

    >>> print(lecture_text().splitlines()[3])
      P_0 = F[0, 0] = (1, 3)
    """
    lines: list[str] = []
    for name, curve in lecture_curves().items():
        lines += _curve_text(name, curve, a, b) + [""]
    return "\n".join(lines).rstrip() + "\n"
