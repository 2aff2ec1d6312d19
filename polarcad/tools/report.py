"""Plots (matplotlib, Agg) and the HTML / JSON reports people look at.

* :func:`plot_curve`: a curve, its control polygon and a sub-interval's polygon;
* :func:`plot_nli_triangle`: the nested-linear-interpolation triangle of the
  lecture's diagrams for a chosen parameter (or blossom arguments);
* :func:`plot_deviation`: per-edge deviations of polarcad's evaluation against
  OCCT's, in units of eps times the evaluation's scale;
* :func:`write_html` / :func:`write_json`: the report, plots embedded.

matplotlib is imported inside the functions (``pip install polarcad[report]``).
"""

from __future__ import annotations

import base64
import html
import io
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.core.bspline import BSplineCurve
from polarcad.errors import InvalidParameterError, MissingDependencyError
from polarcad.tools import jsonio

__all__ = ["plot_curve", "plot_nli_triangle", "plot_deviation", "plot_step", "save_figure", "write_html", "write_json"]

FORMATS = (".png", ".svg")


def _pyplot() -> Any:
    try:
        import matplotlib

        matplotlib.use("Agg", force=True)
        import matplotlib.pyplot as pyplot
    except ImportError:
        raise MissingDependencyError("plots need matplotlib: pip install polarcad[report]") from None
    return pyplot


def _plane(points: np.ndarray) -> tuple[int, int]:
    """The two coordinates with the largest extent (a 3D curve is drawn in its best plane)."""
    if points.shape[1] == 1:
        return 0, 0
    extent = np.ptp(np.asarray(points, dtype=np.float64), axis=0)
    first, second = sorted(np.argsort(extent)[::-1][:2].tolist())
    return first, second


def _xy(points: np.ndarray, plane: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    points = np.asarray(points, dtype=np.float64)
    if points.shape[1] == 1:
        return np.arange(points.shape[0], dtype=np.float64), points[:, 0]
    return points[:, plane[0]], points[:, plane[1]]


def save_figure(figure: Any, path: str | Path) -> Path:
    """Write a figure as PNG or SVG (by the file's suffix) and close it."""
    path = Path(path)
    if path.suffix.lower() not in FORMATS:
        raise InvalidParameterError(f"plots are written as PNG or SVG: expected a .png or .svg path, got {path.name!r}")
    path.parent.mkdir(parents=True, exist_ok=True)
    figure.savefig(path, dpi=120, bbox_inches="tight")
    _pyplot().close(figure)
    return path


def plot_curve(
    curve: BezierCurve | BSplineCurve,
    interval: tuple[float, float] | None = None,
    path: str | Path | None = None,
    samples: int = 400,
    title: str | None = None,
) -> Any:
    """The curve, its control polygon and (optionally) the polygon of its piece on ``interval``.

    The piece's polygon is the reparametrization property at work:
    Q_i = F[a^(d-i), b^i]. Returns the matplotlib figure (written to ``path``
    when given, PNG or SVG).

    Examples
    --------
    >>> import polarcad, tempfile, pathlib
    >>> curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "curve.svg"
    >>> _ = plot_curve(curve, (0.25, 0.75), out)
    >>> out.read_text().startswith("<?xml")
    True
    """
    pyplot = _pyplot()
    curve = curve.to_float()
    if isinstance(curve, BSplineCurve):
        start, end = curve.domain
        ts = np.linspace(start, end, samples)
    else:
        start, end = 0.0, 1.0
        ts = np.linspace(0.0, 1.0, samples)
    values = curve.evaluate(ts)
    plane = _plane(np.vstack([values, curve.points]))
    figure, axes = pyplot.subplots(figsize=(6.4, 4.8))
    axes.plot(*_xy(values, plane), color="#1f4e79", linewidth=2.0, label="curve")
    axes.plot(*_xy(curve.points, plane), "o--", color="#888888", linewidth=1.0, markersize=4, label="control polygon")
    if interval is not None:
        a, b = interval
        piece = curve.trim(a, b) if isinstance(curve, BSplineCurve) else curve.segment(a, b)
        if isinstance(piece, BSplineCurve):
            low, high = piece.domain
            piece_values = piece.evaluate(np.linspace(low, high, samples))
        else:
            piece_values = piece.evaluate(np.linspace(0.0, 1.0, samples))
        axes.plot(*_xy(piece_values, plane), color="#c0392b", linewidth=3.0, alpha=0.8, label=f"piece on [{a:g}, {b:g}]")
        axes.plot(*_xy(piece.points, plane), "s-", color="#c0392b", linewidth=1.2, markersize=5, label="its control polygon")
    axes.set_aspect("equal", adjustable="datalim")
    axes.legend(loc="best", fontsize=8)
    axes.set_title(title or f"degree {curve.degree} {'rational ' if curve.is_rational else ''}{type(curve).__name__}")
    axes.grid(True, alpha=0.3)
    if path is not None:
        save_figure(figure, path)
    return figure


def plot_nli_triangle(curve: BezierCurve, *us: float, path: str | Path | None = None) -> Any:
    r"""The NLI triangle of F[u_1 .. u_d] (one parameter t repeated if only one is given).

    Left: the points of every stage in the plane of the curve, each stage's
    segments joining the points it interpolates; right: the triangle as the
    lecture's diagrams draw it, column k holding F[u_1 .. u_k, 0 .. 0, 1 .. 1].

    Examples
    --------
    >>> import polarcad, tempfile, pathlib
    >>> curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "triangle.png"
    >>> _ = plot_nli_triangle(curve, 0.3, path=out)
    >>> out.read_bytes()[:4] == b"\x89PNG"
    True
    """
    if not isinstance(curve, BezierCurve):
        raise InvalidParameterError(f"the NLI triangle is drawn for a BezierCurve, got {type(curve).__name__}")
    arguments = list(us) * curve.degree if len(us) == 1 else list(us)
    table = curve.to_float().nli_table(*arguments)
    pyplot = _pyplot()
    figure, (left, right) = pyplot.subplots(1, 2, figsize=(11, 4.8), gridspec_kw={"width_ratios": [1.2, 1]})
    plane = _plane(np.vstack(table.stages))
    colours = pyplot.get_cmap("viridis")(np.linspace(0, 0.9, len(table.stages)))
    for k, (stage, colour) in enumerate(zip(table.stages, colours, strict=True)):
        x, y = _xy(stage, plane)
        left.plot(x, y, "o-" if len(stage) > 1 else "o", color=colour, markersize=6 if k else 5, label=f"stage {k}")
    ts = np.linspace(0, 1, 300)
    left.plot(*_xy(curve.to_float().evaluate(ts), plane), color="#1f4e79", linewidth=1.0, alpha=0.6)
    left.set_aspect("equal", adjustable="datalim")
    left.legend(fontsize=7, loc="best")
    left.set_title("F[" + ", ".join(f"{u:g}" for u in arguments) + "] by nested linear interpolation")
    d = curve.degree
    for k, stage in enumerate(table.stages):
        for j in range(len(stage)):
            row = 2 * j + k
            label_arguments = [f"{u:g}" for u in arguments[:k]] + ["0"] * (d - k - j) + ["1"] * j
            right.text(k, -row, "F[" + ",".join(label_arguments) + "]", ha="center", va="center", fontsize=7,
                       bbox={"boxstyle": "round", "facecolor": colours[k], "alpha": 0.25})
            if k:
                for parent in (row - 1, row + 1):
                    right.plot([k - 1 + 0.3, k - 0.3], [-parent, -row], color="#999999", linewidth=0.8)
    right.set_xlim(-0.6, d + 0.6)
    right.set_ylim(-2 * d - 1, 1)
    right.axis("off")
    right.set_title("the triangle, column k interpolates with u_k")
    if path is not None:
        save_figure(figure, path)
    return figure


def plot_deviation(rows: Sequence[dict[str, Any]], path: str | Path | None = None, bound: float | None = None) -> Any:
    """Per-edge worst deviation (in eps * scale) of polarcad's evaluation against OCCT's ``Value``.

    ``rows``: dictionaries with ``edge`` (index), ``kind`` and ``deviation``
    (as :func:`polarcad.tools.validate.validate_shape` reports them).

    >>> import tempfile, pathlib
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "deviation.png"
    >>> _ = plot_deviation([{"edge": 0, "kind": "BEZIER", "deviation": 0.5}], out)
    >>> out.exists()
    True
    """
    pyplot = _pyplot()
    figure, axes = pyplot.subplots(figsize=(max(4.0, 0.25 * len(rows) + 2), 3.6))
    values = [max(float(row.get("deviation") or 0.0), 1e-3) for row in rows]
    labels = [f"{row['edge']}" for row in rows]
    axes.bar(range(len(rows)), values, color="#1f4e79")
    axes.set_yscale("log")
    if bound is not None:
        axes.axhline(bound, color="#c0392b", linestyle="--", linewidth=1, label=f"bound {bound:g}")
        axes.legend(fontsize=8)
    axes.set_xticks(range(len(rows)))
    axes.set_xticklabels(labels, fontsize=6, rotation=90 if len(rows) > 20 else 0)
    axes.set_xlabel("edge")
    axes.set_ylabel("worst |polarcad - OCCT Value| / (eps scale)")
    axes.set_title("evaluation against OCCT, per edge")
    if path is not None:
        save_figure(figure, path)
    return figure


def _image_tag(path: Path) -> str:
    if path.suffix.lower() == ".svg":
        return path.read_text()
    encoded = base64.b64encode(path.read_bytes()).decode("ascii")
    return f'<img alt="{html.escape(path.stem)}" src="data:image/png;base64,{encoded}">'


def _table(rows: Sequence[dict[str, Any]]) -> str:
    if not rows:
        return "<p>(none)</p>"
    columns = list(dict.fromkeys(key for row in rows for key in row))
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in columns)
    body = "".join(
        "<tr>" + "".join(f"<td>{html.escape(_cell(row.get(c)))}</td>" for c in columns) + "</tr>" for row in rows
    )
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, (list, tuple)):
        return ", ".join(_cell(v) for v in value)
    return str(value)


def write_html(title: str, sections: Sequence[dict[str, Any]], path: str | Path) -> Path:
    """A self-contained HTML report: for each section a heading, text, tables and embedded plots.

    A section is a dict with ``title`` and optional ``text`` (str), ``tables``
    (mapping caption -> list of row dicts) and ``plots`` (list of PNG/SVG paths).

    >>> import tempfile, pathlib
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "report.html"
    >>> _ = write_html("demo", [{"title": "edges", "tables": {"edges": [{"edge": 0, "ok": True}]}}], out)
    >>> "<td>True</td>" in out.read_text()
    True
    """
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'>",
        f"<title>{html.escape(title)}</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222}"
        "table{border-collapse:collapse;margin:0.5em 0 1.5em;font-size:0.85em}"
        "td,th{border:1px solid #ccc;padding:3px 6px;text-align:left}th{background:#eef}"
        "img,svg{max-width:100%;height:auto;margin:0.5em 0}.verdict{font-weight:bold}</style></head><body>",
        f"<h1>{html.escape(title)}</h1>",
    ]
    for section in sections:
        parts.append(f"<h2>{html.escape(section['title'])}</h2>")
        if section.get("text"):
            parts.append(f"<p>{html.escape(section['text'])}</p>")
        for caption, rows in section.get("tables", {}).items():
            parts.append(f"<h3>{html.escape(caption)}</h3>{_table(rows)}")
        for plot in section.get("plots", []):
            parts.append(_image_tag(Path(plot)))
    parts.append("</body></html>")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(parts), encoding="utf-8")
    return path


def write_json(data: Any, path: str | Path) -> Path:
    """The report's data as JSON: numpy values converted, NaN and infinities as null (:mod:`polarcad.tools.jsonio`).

    >>> import tempfile, pathlib, json
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "report.json"
    >>> _ = write_json({"gap": float("nan"), "edges": np.arange(2)}, out)
    >>> json.loads(out.read_text())
    {'gap': None, 'edges': [0, 1]}
    """
    return jsonio.write_json(data, path)


def figure_bytes(figure: Any, format: str = "png") -> bytes:
    """The figure's bytes (PNG or SVG), closing it."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format=format, dpi=120, bbox_inches="tight")
    _pyplot().close(figure)
    return buffer.getvalue()


def _check_plot_choices(edge: int | None, interval: tuple[float, float] | None, nli: float | None, deviation: bool) -> None:
    """Refuse the combinations of :func:`plot_step`'s choices that contradict each other, naming both."""
    if deviation:
        choices = (("an edge (--edge)", edge), ("a piece (--from/--to)", interval), ("an NLI parameter (--nli)", nli))
        given = " and ".join(name for name, value in choices if value is not None)
        if given:
            raise InvalidParameterError(f"the deviation plot (--deviation) shows every edge: expected no other choice with it, got {given}")
    if nli is not None and interval is not None:
        raise InvalidParameterError(
            "the NLI triangle (--nli) is drawn over the whole edge: expected no piece (--from/--to) with it, "
            f"got [{interval[0]}, {interval[1]}]"
        )


def plot_step(
    path: str | Path,
    output: str | Path,
    edge: int | None = None,
    interval: tuple[float, float] | None = None,
    nli: float | None = None,
    deviation: bool = False,
) -> Path:
    """Plot from a STEP file (what ``polarcad plot`` runs): one edge's curve, its NLI triangle, or every edge's deviation.

    ``interval`` is in the edge's curve parameters as polarcad reads it
    (:func:`polarcad.import_step`: a Bezier piece on [0, 1], a B-spline on its
    domain); ``nli`` draws the NLI triangle at that parameter instead (Bezier
    edges); ``deviation`` plots :func:`polarcad.tools.validate.validate_step`'s
    per-edge deviations. PNG or SVG by the suffix of ``output``. ``edge``
    defaults to 0; contradictory choices are refused (``deviation`` plots every
    edge, so it takes no edge, interval or ``nli``; ``nli`` draws the whole
    edge, so it takes no interval).
    """
    output = Path(output)
    if output.suffix.lower() not in FORMATS:
        raise InvalidParameterError(f"plots are written as PNG or SVG: expected a .png or .svg path, got {output.name!r}")
    _check_plot_choices(edge, interval, nli, deviation)
    edge = 0 if edge is None else edge
    if deviation:
        from polarcad.tools.validate import validate_step

        report = validate_step(path)
        rows = [{"edge": e.index, "kind": e.kind, "deviation": e.deviation} for e in report.edges]
        plot_deviation(rows, output)
        return output
    from polarcad.occt import import_step

    curves = import_step(path)
    if not 0 <= edge < len(curves):
        raise InvalidParameterError(f"expected an edge number 0 .. {len(curves) - 1} of {path}, got {edge}")
    curve = curves[edge]
    if nli is not None:
        if not isinstance(curve, BezierCurve):
            raise InvalidParameterError(
                f"the NLI triangle is drawn for a Bezier edge, got a B-spline at edge {edge} (polarcad bezierize first)"
            )
        plot_nli_triangle(curve, nli, path=output)
    else:
        plot_curve(curve, interval, output, title=f"{Path(path).name}, edge {edge}")
    return output
