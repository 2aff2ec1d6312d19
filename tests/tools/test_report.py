"""polarcad.tools.report: plots written as PNG and SVG, the HTML and JSON reports."""

from __future__ import annotations

import json
from fractions import Fraction

import numpy as np
import pytest

pytest.importorskip("matplotlib")

import polarcad
from polarcad.tools.report import plot_curve, plot_deviation, plot_nli_triangle, write_html, write_json


def test_curve_plot_with_a_piece_in_png_and_svg(tmp_path) -> None:
    curve = polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 0.0, 2.0], [3.0, 0.0, 2.0], [4.0, 0.0, 0.0]])  # in the XZ plane
    figure = plot_curve(curve, (0.2, 0.9), tmp_path / "curve.png")
    assert (tmp_path / "curve.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    labels = [line.get_label() for line in figure.axes[0].lines]
    assert labels == ["curve", "control polygon", "piece on [0.2, 0.9]", "its control polygon"]
    # the piece's polygon drawn is Q_i = F[a^(d-i), b^i], in the curve's best plane (x, z)
    np.testing.assert_array_equal(figure.axes[0].lines[3].get_xdata(), curve.segment(0.2, 0.9).points[:, 0])
    np.testing.assert_array_equal(figure.axes[0].lines[3].get_ydata(), curve.segment(0.2, 0.9).points[:, 2])
    plot_curve(polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1]), (0.1, 0.8), tmp_path / "spline.svg")
    assert "<svg" in (tmp_path / "spline.svg").read_text()


def test_curve_plot_draws_a_given_piece_as_it_is(tmp_path) -> None:
    """``piece=``: a piece made elsewhere (``polarcad plot``'s, the child's) is drawn with its own control points."""
    curve = polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 0.0, 2.0], [3.0, 0.0, 2.0], [4.0, 0.0, 0.0]])
    piece = polarcad.BezierCurve([[0.5, 0.0, 0.1], [1.5, 0.0, 1.7], [2.5, 0.0, 0.3]])  # not the curve's: drawn all the same
    figure = plot_curve(curve, piece=piece, piece_label="piece from 0.1 to 0.6 (by fraction)")
    labels = [line.get_label() for line in figure.axes[0].lines]
    assert labels == ["curve", "control polygon", "piece from 0.1 to 0.6 (by fraction)", "its control polygon"]
    np.testing.assert_array_equal(figure.axes[0].lines[3].get_xydata(), piece.points[:, [0, 2]])
    with pytest.raises(polarcad.InvalidParameterError, match=r"an interval or a piece to draw, got both \(interval \(0.2, 0.9\)\)"):
        plot_curve(curve, (0.2, 0.9), piece=piece)


def test_nli_triangle_shows_every_stage(tmp_path) -> None:
    curve = polarcad.BezierCurve([[Fraction(2), Fraction(-1)], [Fraction(3), Fraction(4)], [Fraction(1), Fraction(3)]])
    figure = plot_nli_triangle(curve, 0.5, 0.25, path=tmp_path / "triangle.png")
    stage_lines = figure.axes[0].lines[:3]
    assert [len(line.get_xdata()) for line in stage_lines] == [3, 2, 1]
    texts = [text.get_text() for text in figure.axes[1].texts]
    assert texts == ["F[0,0]", "F[0,1]", "F[1,1]", "F[0.5,0]", "F[0.5,1]", "F[0.5,0.25]"]
    np.testing.assert_array_equal(stage_lines[2].get_xdata(), [float(curve.blossom(Fraction(1, 2), Fraction(1, 4))[0])])


def test_bad_plot_requests(tmp_path) -> None:
    curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0]])
    with pytest.raises(polarcad.InvalidParameterError, match=r"expected a .png or .svg path, got 'curve.jpg'"):
        plot_curve(curve, None, tmp_path / "curve.jpg")
    with pytest.raises(polarcad.InvalidParameterError, match="drawn for a BezierCurve, got BSplineCurve"):
        plot_nli_triangle(polarcad.BSplineCurve([[0.0], [1.0]], [0, 0, 1, 1]), 0.5)


def test_html_embeds_plots_and_tables_and_json_carries_the_data(tmp_path) -> None:
    rows = [{"edge": 0, "kind": "BEZIER", "deviation": 0.25}, {"edge": 1, "kind": "BSPLINE", "deviation": 3.0}]
    plot = plot_deviation(rows, tmp_path / "deviation.png", bound=100.0)
    assert plot.axes[0].get_yscale() == "log"
    section = {"title": "edges", "text": "all good", "tables": {"edges": rows}, "plots": [tmp_path / "deviation.png"]}
    page = write_html("report", [section], tmp_path / "r.html")
    text = page.read_text()
    assert "data:image/png;base64," in text and "<td>BSPLINE</td>" in text and "<td>0.25</td>" in text
    data = json.loads(write_json({"edges": rows, "worst": np.float64(3.0)}, tmp_path / "r.json").read_text())
    assert data == {"edges": rows, "worst": 3.0}


def test_a_deviation_plot_of_thousands_of_edges_stays_a_readable_size(tmp_path) -> None:
    import matplotlib.image

    from polarcad.tools.report import MANY_EDGES, plot_deviation

    rows = [{"edge": k, "kind": "Bezier", "deviation": (k % 7) * 0.1} for k in range(2625)]
    few = rows[:MANY_EDGES]
    plot_deviation(rows, tmp_path / "many.png", bound=64.0)
    height, width, _ = matplotlib.image.imread(tmp_path / "many.png").shape
    assert width <= 1000 and height <= 600  # was 61316 x 441 px: one bar per edge
    figure = plot_deviation(few, bound=64.0)
    axes = figure.axes[0]
    assert axes.get_yscale() == "log" and axes.get_ylim() == (0.01, 256.0)  # fixed limits: the data do not rescale it
    assert "worst 0.6 = 0.94% of the limit" in axes.get_title()
