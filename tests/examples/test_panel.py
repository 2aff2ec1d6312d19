"""The surface models (models/panel.py, models/turbine_blade.py): pieces join bitwise, edges are exact iso-curves, faces are valid."""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

from polarcad.examples import load_models

MODELS = load_models()
PANEL, BLADE = MODELS["panel"], MODELS["turbine_blade"]
EPS = float(np.finfo(np.float64).eps)


def _grid_exact():
    return PANEL.cut(PANEL.panel_surface().to_exact())


def _assert_joins_bitwise(grid) -> None:
    """Neighbours [i][j], [i + 1][j] and [i][j], [i][j + 1] share their edge rows of points (and weights) bit for bit."""
    for i, row in enumerate(grid):
        for j, cell in enumerate(row):
            arrays = [(cell.points, lambda other: other.points)]
            if cell.weights is not None:
                arrays.append((cell.weights, lambda other: other.weights))
            for values, of in arrays:
                if i + 1 < len(grid):
                    assert values[-1].tobytes() == of(grid[i + 1][j])[0].tobytes()
                if j + 1 < len(row):
                    assert np.ascontiguousarray(values[:, -1]).tobytes() == np.ascontiguousarray(of(row[j + 1])[:, 0]).tobytes()


def test_the_pieces_join_bitwise_and_cover_the_panel() -> None:
    grid = PANEL.cut(PANEL.panel_surface())
    assert [[piece.u_domain for piece in row] for row in grid] == [[(0.0, 0.42)] * 2, [(0.42, 0.7)] * 2, [(0.7, 1.0)] * 2]
    assert [piece.v_domain for piece in grid[0]] == [(0.0, 0.5), (0.5, 1.0)]
    assert all(piece.weights is not None for row in grid for piece in row)
    _assert_joins_bitwise(grid)


def test_the_bezier_patches_join_bitwise_inside_every_piece() -> None:
    for row in PANEL.cut(PANEL.panel_surface()):
        for piece in row:
            _assert_joins_bitwise(piece.bezier_patches())


def test_exact_pieces_are_bounded_by_the_exact_iso_curves() -> None:
    """A piece's boundary row is the panel's iso-curve at the cut, trimmed to the piece: the blossom, exactly."""
    panel = PANEL.panel_surface().to_exact()
    for row in _grid_exact():
        for piece in row:
            (u0, u1), (v0, v1) = piece.u_domain, piece.v_domain
            for index, u in ((0, u0), (-1, u1)):
                edge = panel.iso_u(u).trim(v0, v1)
                assert edge.points.tolist() == piece.points[index].tolist()
                assert edge.weights.tolist() == piece.weights[index].tolist()
            for index, v in ((0, v0), (-1, v1)):
                edge = panel.iso_v(v).trim(u0, u1)
                assert edge.points.tolist() == piece.points[:, index].tolist()
                assert edge.weights.tolist() == piece.weights[:, index].tolist()
            assert all(isinstance(x, Fraction) for x in piece.points.ravel())


def test_the_float_pieces_agree_with_the_exact_ones() -> None:
    """Every float64 homogeneous control point of every piece within trim's bound 6 (p + q) eps S of the exact piece.

    Inside the domain the de Boor weights are convex, so S <= max |(w P, w)| of the panel. Measured: 1.14 eps S.
    """
    panel = PANEL.panel_surface()
    scale = float(np.abs(panel.homogeneous_points).max())
    worst = 0.0
    for row, exact_row in zip(PANEL.cut(panel), _grid_exact(), strict=True):
        for piece, exact in zip(row, exact_row, strict=True):
            pairs = zip(piece.homogeneous_points.ravel().tolist(), exact.homogeneous_points.ravel().tolist(), strict=True)
            worst = max(worst, max(float(abs(Fraction(x) - e)) for x, e in pairs) / (EPS * scale))
    assert 0 < worst <= 6 * (3 + 3), worst


def test_the_surface_figure_is_drawn(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    from polarcad.tools.report import plot_surface

    panel = PANEL.panel_surface()
    patches = [patch for strip in panel.bezier_patches() for patch in strip]
    figure_path = tmp_path / "panel.png"
    plot_surface(panel, figure_path, patches=patches, curves=PANEL.iso_curves(panel), title="panel")
    assert figure_path.read_bytes()[:4] == b"\x89PNG"


@pytest.fixture(scope="module", params=["panel", "turbine_blade"])
def model(request):
    pytest.importorskip("OCP")
    return MODELS[request.param].build()


def test_the_faces_are_valid(model) -> None:
    from polarcad.occt import compat

    from OCP.BRepCheck import BRepCheck_Analyzer
    from OCP.TopAbs import TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer

    assert BRepCheck_Analyzer(model.shape).IsValid()
    explorer, faces = TopExp_Explorer(model.shape, TopAbs_FACE), 0
    while explorer.More():
        assert BRepCheck_Analyzer(compat.as_face(explorer.Current())).IsValid()
        faces += 1
        explorer.Next()
    assert faces == 6 == sum(len(row) for row in model.extra["pieces"])
    assert len(model.curves) == 7


def test_every_face_is_edged_by_its_pieces_boundary_rows(model) -> None:
    """Each face's four edges carry its piece's boundary rows bit for bit (the exact iso-curves, tested above)."""
    import polarcad

    from OCP.TopAbs import TopAbs_EDGE, TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer

    pieces = [piece for row in model.extra["pieces"] for piece in row]
    faces = TopExp_Explorer(model.shape, TopAbs_FACE)
    for piece in pieces:
        sides = (piece.points[0], piece.points[-1], piece.points[:, 0], piece.points[:, -1])
        rows = {np.ascontiguousarray(side).tobytes() for side in sides}
        edges, found = TopExp_Explorer(faces.Current(), TopAbs_EDGE), set()
        while edges.More():
            found.add(np.ascontiguousarray(polarcad.from_occt(edges.Current()).points).tobytes())
            edges.Next()
        assert found == rows
        faces.Next()
    assert not faces.More()


def test_the_faces_go_to_step_and_back(model, tmp_path: Path) -> None:
    import polarcad

    path = polarcad.export_step(model.shape, tmp_path / "faces.step")
    text = path.read_text()
    assert text.count("ADVANCED_FACE") == 6 and "B_SPLINE_SURFACE_WITH_KNOTS" in text
    pieces = [piece for row in model.extra["pieces"] for piece in row]
    surfaces = polarcad.import_step(path).surfaces  # the faces' surfaces, bit for bit
    assert len(surfaces) == len(pieces) and all(read == piece for read, piece in zip(surfaces, pieces, strict=True))
    assert all(read.points.tobytes() == piece.points.tobytes() for read, piece in zip(surfaces, pieces, strict=True))
    curves = polarcad.export_step(model.curves, tmp_path / "curves.step")
    for read, curve in zip(polarcad.import_step(curves), model.curves, strict=True):
        exported = polarcad.from_occt(polarcad.to_occt(curve))  # OCCT drops weights that are all equal (the edges' rows)
        assert read.points.tobytes() == exported.points.tobytes() == curve.points.tobytes()
        assert (read.weights is None) == (exported.weights is None)
        if read.weights is not None:
            assert read.weights.tobytes() == curve.weights.tobytes()


def test_the_panel_is_rational_bicubic_with_its_iso_curves() -> None:
    panel = PANEL.panel_surface()
    assert panel.degrees == (3, 3) and panel.is_rational
    assert all(curve.is_rational and curve.degree == 3 for curve in PANEL.iso_curves(panel))


def test_the_blade_grid_joins_bitwise() -> None:
    _assert_joins_bitwise(BLADE.grid(BLADE.trimmed(BLADE.blade_surface())))


def _blade_cells_directly(blade):
    """Each cell as ONE patch of the untrimmed blade: v mapped through the trim, c + (d - c) v (exact for Fractions)."""
    c, d = (Fraction(t) for t in BLADE.SPAN)
    us = [Fraction(u) for u in BLADE.U_BREAKS]
    vs = [c + (d - c) * Fraction(v) for v in BLADE.V_BREAKS]
    return [[blade.patch(us[i], us[i + 1], vs[j], vs[j + 1]) for j in range(len(vs) - 1)] for i in range(len(us) - 1)]


def test_a_patch_of_the_trimmed_blade_is_a_patch_of_the_blade_exactly() -> None:
    """Reparametrizing twice is reparametrizing once: F[..] of the trim at the cell's corners, in Fractions."""
    blade = BLADE.blade_surface().to_exact()
    cells = BLADE.grid(BLADE.trimmed(blade))
    for row, direct_row in zip(cells, _blade_cells_directly(blade), strict=True):
        for cell, direct in zip(row, direct_row, strict=True):
            assert cell.points.tolist() == direct.points.tolist()


def test_the_float_blade_cells_are_within_two_patch_bounds_of_the_exact_ones() -> None:
    """Two patches in a row, every interval inside [0, 1]: each within 4 (m + n) eps max |P| (convex NLI), so 8 (m + n) in all.

    Measured: 0.30 eps max |P|.
    """
    blade = BLADE.blade_surface()
    scale = float(np.abs(blade.points).max())
    exact = _blade_cells_directly(blade.to_exact())
    worst = 0.0
    for row, exact_row in zip(BLADE.grid(BLADE.trimmed(blade)), exact, strict=True):
        for cell, reference in zip(row, exact_row, strict=True):
            pairs = zip(cell.points.ravel().tolist(), reference.points.ravel().tolist(), strict=True)
            worst = max(worst, max(float(abs(Fraction(x) - e)) for x, e in pairs) / (EPS * scale))
    assert 0 < worst <= 8 * (5 + 4), worst
