"""A twisted turbine-blade skin: a Bezier surface lofted through sections, trimmed spanwise, cut into an exact patch grid (any stack).

The blade's suction side is one polynomial Bezier surface of degrees 5 (chordwise, u) x 4 (spanwise,
v), lofted through five sections that shrink and twist by :data:`TWIST` degrees from root to tip
(units mm). It is trimmed to the span between the root fillet and the tip (v in :data:`SPAN`,
:meth:`polarcad.BezierSurface.patch`: F[0^(5-i) 1^i ; c^(4-j) d^j]) and cut by
:meth:`~polarcad.BezierSurface.patches` into a 3 x 2 grid (chordwise at :data:`U_BREAKS`, spanwise
at :data:`V_BREAKS`), neighbours sharing their edges bit for bit, each patch an exact face
(:func:`polarcad.occt.surfaces.to_topods_face`). The model's curves are the trimmed skin's
iso-curves along every cut and edge: exact Bezier curves of degree 4 (across) and 5 (along).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from polarcad.examples import Model

STACK = "any"
NAME = "turbine_blade"

TWIST = 40.0
"""Degrees the sections turn from root to tip, about the span axis (z)."""

SPAN = (0.1, 0.9)
"""The trimmed span (v): above the root fillet, below the tip."""

U_BREAKS = (0.0, 0.3, 0.65, 1.0)
V_BREAKS = (0.0, 0.5, 1.0)


def blade_points(height: float = 300.0, root_chord: float = 120.0, tip_chord: float = 70.0) -> np.ndarray:
    """The control net ``(6, 5, 3)``: five sections (a cambered, thick suction side each), shrinking and twisting.

    >>> blade_points().shape
    (6, 5, 3)
    """
    s = np.linspace(0.0, 1.0, 6)  # chordwise
    hump = np.array([0.0, 0.09, 0.12, 0.1, 0.05, 0.0])  # thickness plus camber, as a share of the chord
    sections = []
    for t in np.linspace(0.0, 1.0, 5):  # spanwise
        chord = root_chord + (tip_chord - root_chord) * t
        x, y = chord * (s - 0.3), chord * hump
        angle = math.radians(TWIST * t)
        turned = np.column_stack([x * math.cos(angle) - y * math.sin(angle), x * math.sin(angle) + y * math.cos(angle)])
        sections.append(np.column_stack([turned, np.full(6, height * t)]))
    return np.stack(sections, axis=1)


def blade_surface() -> Any:
    """The blade's suction side as a :class:`polarcad.BezierSurface` of degrees (5, 4).

    >>> blade_surface().degrees
    (5, 4)
    """
    from polarcad.core.surface import BezierSurface

    return BezierSurface(blade_points())


def trimmed(blade: Any) -> Any:
    """The skin between the root fillet and the tip: the patch [0, 1] x :data:`SPAN`, reparametrized to [0, 1]^2.

    >>> exact = blade_surface().to_exact()
    >>> bool((trimmed(exact).points[0, 0] == exact(0, SPAN[0])).all())  # its corner F[0^5 ; c^4] is S(0, c), exactly
    True
    """
    return blade.patch(0, 1, *SPAN)


def grid(skin: Any) -> tuple[tuple[Any, ...], ...]:
    """The 3 x 2 grid of exact patches of the trimmed ``skin`` at :data:`U_BREAKS` x :data:`V_BREAKS`.

    >>> [len(row) for row in grid(trimmed(blade_surface()))]
    [2, 2, 2]
    """
    return skin.patches(U_BREAKS, V_BREAKS)


def iso_curves(skin: Any) -> list[Any]:
    """The trimmed skin's iso-curves along every break (u: degree 4 across, v: degree 5 along).

    >>> [curve.degree for curve in iso_curves(trimmed(blade_surface()))]
    [4, 4, 4, 4, 5, 5, 5]
    """
    return [skin.iso_u(u) for u in U_BREAKS] + [skin.iso_v(v) for v in V_BREAKS]


def build() -> Model:
    """The trimmed blade skin's 3 x 2 exact faces (a compound) and its iso-curves."""
    from polarcad.examples import Model
    from polarcad.occt.helpers import compound
    from polarcad.occt.surfaces import to_topods_face

    blade = blade_surface()
    skin = trimmed(blade)
    cells = grid(skin)
    faces = [to_topods_face(cell) for row in cells for cell in row]
    return Model(
        name=NAME,
        description=(
            f"a twisted blade skin (Bezier, degrees 5 x 4, {TWIST:g} degrees of twist) trimmed to the span v in {SPAN}, "
            f"cut at u = {U_BREAKS[1:-1]}, v = {V_BREAKS[1:-1]} into {len(faces)} exact patches, each a face"
        ),
        curves=iso_curves(skin),
        shape=compound(faces),
        extra={"surface": skin, "pieces": cells, "patches": [cell for row in cells for cell in row]},
    )
