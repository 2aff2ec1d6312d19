"""polarcad.tools.workflows: the trim and bezierize commands' STEP workflows."""

from __future__ import annotations

from pathlib import Path

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.tools import workflows
from tests.occt.step_support import same_bits, wiggly_curves


def test_trim_step_writes_the_exact_piece(tmp_path: Path) -> None:
    curve = wiggly_curves()[0]
    source = polarcad.export_step(curve, tmp_path / "in.step")
    piece = workflows.trim_step(source, tmp_path / "out.step", 0, 0.2, 1.3)  # a Bezier curve extrapolates
    reference = curve.segment(0.2, 1.3)
    same_bits(piece, reference.points, None)
    (back,) = polarcad.import_step(tmp_path / "out.step")
    same_bits(back, reference.points, None)
    with pytest.raises(polarcad.InvalidParameterError, match=r"expected an edge number from 0 to 0 .*got 3"):
        workflows.trim_step(source, tmp_path / "out.step", 3, 0.2, 0.4)
    with pytest.raises(polarcad.InvalidParameterError, match="non-empty interval"):
        workflows.trim_step(source, tmp_path / "out.step", 0, 0.2, 0.2)


def test_bezierize_step_writes_exact_pieces_with_exact_joins(tmp_path: Path) -> None:
    spline = wiggly_curves()[2]
    source = polarcad.export_step(spline, tmp_path / "in.step")
    assert workflows.bezierize_step(source, tmp_path / "out.step") == len(spline.bezier_pieces()) == 4
    back = polarcad.import_step(tmp_path / "out.step")
    for piece, reference in zip(back, spline.bezier_pieces(), strict=True):
        same_bits(piece, reference.points, reference.weights)
    for left, right in zip(back[:-1], back[1:], strict=True):
        assert left.points[-1].tobytes() == right.points[0].tobytes()
