"""A car-body-like hood panel: a rational bicubic B-spline surface cut along design lines into exact faces (any stack).

The panel is a clamped rational bicubic (7 x 7 control points, 4 x 4 spans,
units mm): u runs from the windscreen to the nose, v across the car. It is cut
along two design lines in u (u = 0.42, 0.7, not knots) and the centre line in v
(v = 0.5) into a 3 x 2 grid of pieces (:meth:`polarcad.BSplineSurface.split_u`
/ ``split_v``: the same surface over native parameters, joins bitwise equal),
each piece a face whose boundary edges are its exact iso-curves
(:func:`polarcad.occt.surfaces.to_topods_face`); every piece's Bezier patches
(``bezier_patches``) are the panel's exact patch grid. The model's curves are
the panel's iso-curves at the cut lines and the edges (``iso_u`` / ``iso_v``):
exact rational B-spline curves, written to STEP losslessly by the demo.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from polarcad.examples import Model

STACK = "any"
NAME = "panel"

U_CUTS = (0.42, 0.7)
"""The design lines across the car (u), between the knots 0.3, 0.55, 0.8."""

V_CUTS = (0.5,)
"""The centre line (v): a knot of the panel."""

U_KNOTS = (0.0, 0.0, 0.0, 0.0, 0.3, 0.55, 0.8, 1.0, 1.0, 1.0, 1.0)
V_KNOTS = (0.0, 0.0, 0.0, 0.0, 0.25, 0.5, 0.75, 1.0, 1.0, 1.0, 1.0)


def panel_arrays(length: float = 900.0, width: float = 1400.0, crown: float = 60.0, drop: float = 140.0) -> tuple[np.ndarray, np.ndarray]:
    """The control net ``(7, 7, 3)`` and weights ``(7, 7)`` of the hood: crowned across, falling towards the nose.

    >>> points, weights = panel_arrays()
    >>> points.shape, weights.shape, float(weights.max())
    ((7, 7, 3), (7, 7), 1.25)
    """
    s = np.linspace(0.0, 1.0, 7)
    x = length * s
    y = width * (s - 0.5)
    across = 1.0 - (2.0 * y / width) ** 2  # 1 on the centre line, 0 at the sides
    along = drop * s**2  # the nose drops
    z = crown * (0.6 + 0.4 * np.sin(np.pi * s))[:, None] * across[None, :] - along[:, None]
    points = np.stack(np.broadcast_arrays(x[:, None], y[None, :], z), axis=-1).astype(np.float64)
    weights = np.ones((7, 7))
    weights[2:5, 2:5] = 1.25  # a rational bulge over the middle of the hood
    return points, weights


def panel_surface() -> Any:
    """The hood as a :class:`polarcad.BSplineSurface` (rational bicubic, 4 x 4 spans).

    >>> panel = panel_surface()
    >>> panel.degrees, panel.is_rational, panel.u_domain
    ((3, 3), True, (0.0, 1.0))
    """
    from polarcad.core.bspline_surface import BSplineSurface

    points, weights = panel_arrays()
    return BSplineSurface(points, U_KNOTS, V_KNOTS, weights=weights)


def cut(panel: Any) -> list[list[Any]]:
    """The grid of pieces [i][j] of ``panel`` between the design lines (:data:`U_CUTS`, :data:`V_CUTS`).

    >>> grid = cut(panel_surface())
    >>> len(grid), len(grid[0]), grid[1][0].u_domain
    (3, 2, (0.42, 0.7))
    """
    return [list(strip.split_v(*V_CUTS)) for strip in panel.split_u(*U_CUTS)]


def iso_curves(panel: Any) -> list[Any]:
    """The panel's iso-curves along every cut line and edge: u = 0, cuts, 1 (curves in v), then v = 0, cuts, 1.

    >>> [curve.degree for curve in iso_curves(panel_surface())]
    [3, 3, 3, 3, 3, 3, 3]
    """
    us = (panel.u_domain[0], *U_CUTS, panel.u_domain[1])
    vs = (panel.v_domain[0], *V_CUTS, panel.v_domain[1])
    return [panel.iso_u(u) for u in us] + [panel.iso_v(v) for v in vs]


def build() -> Model:
    """The hood's 3 x 2 faces (a compound), the panel's iso-curves, and its exact Bezier patch grid."""
    from polarcad.examples import Model
    from polarcad.occt.helpers import compound
    from polarcad.occt.surfaces import to_topods_face

    panel = panel_surface()
    grid = cut(panel)
    faces = [to_topods_face(piece) for row in grid for piece in row]
    patches = [patch for row in grid for piece in row for strip in piece.bezier_patches() for patch in strip]
    count = len(patches)
    return Model(
        name=NAME,
        description=(
            f"a rational bicubic hood panel (7 x 7 control points, 4 x 4 spans) cut along u = {U_CUTS} and v = {V_CUTS} "
            f"into {len(faces)} exact faces ({count} Bezier patches), edged by its exact iso-curves"
        ),
        curves=iso_curves(panel),
        shape=compound(faces),
        extra={"surface": panel, "pieces": grid, "patches": patches},
    )
