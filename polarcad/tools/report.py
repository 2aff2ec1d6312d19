"""Plots (matplotlib, Agg) and the HTML / JSON reports people look at.

* :func:`plot_curve`: a curve, its control polygon and a sub-interval's polygon;
* :func:`plot_nli_triangle`: the nested-linear-interpolation triangle of the
  lecture's diagrams for a chosen parameter (or blossom arguments);
* :func:`plot_surface`: a surface shaded, its Bezier patch grid and curves
  on it (the panel model's figure);
* :func:`plot_deviation`: per-edge deviations of polarcad's evaluation against
  OCCT's, in units of eps times the evaluation's scale;
* :func:`write_html` / :func:`write_json`: the report, plots embedded.

``polarcad plot`` of a STEP file is :func:`polarcad.tools.stepplot.plot_step`
(still importable from here).

matplotlib is imported inside the functions (``pip install ".[report]" in a clone of polarcad``).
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
from polarcad.occt.output import checked_path, write_atomically
from polarcad.tools import jsonio

__all__ = ["plot_curve", "plot_nli_triangle", "plot_deviation", "render_part", "plot_surface", "save_figure", "write_html", "write_json"]

FORMATS = (".png", ".svg")


def _pyplot() -> Any:
    try:
        import matplotlib

        matplotlib.use("Agg", force=True)
        import matplotlib.pyplot as pyplot
    except ImportError:
        raise MissingDependencyError('plots need matplotlib: pip install ".[report]" in a clone of polarcad') from None
    return pyplot


def _plane(points: np.ndarray) -> tuple[int, int]:
    """The two coordinates with the largest extent (a 3D curve is drawn in its best plane)."""
    if points.shape[1] == 1:
        return 0, 0
    extent = np.ptp(np.asarray(points, dtype=np.float64), axis=0)
    first, second = sorted(np.argsort(extent)[::-1][:2].tolist())
    return first, second


_NAMES = "xyz"


def _label_axes(axes: Any, plane: tuple[int, int], dim: int) -> str:
    """Name the plotted coordinates on the axes; return the note a title carries for a projected 3D curve."""
    if dim == 1:
        axes.set_xlabel("control point index / parameter sample")
        axes.set_ylabel("x")
        return ""
    first, second = (_NAMES[k] if k < 3 else f"coordinate {k}" for k in plane)
    axes.set_xlabel(first)
    axes.set_ylabel(second)
    if dim == 2:
        return ""
    hidden = ", ".join(_NAMES[k] if k < 3 else f"coordinate {k}" for k in range(dim) if k not in plane)
    return f" (projected on the {first}-{second} plane, along {hidden})"


def _xy(points: np.ndarray, plane: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    points = np.asarray(points, dtype=np.float64)
    if points.shape[1] == 1:
        return np.arange(points.shape[0], dtype=np.float64), points[:, 0]
    return points[:, plane[0]], points[:, plane[1]]


def save_figure(figure: Any, path: str | Path) -> Path:
    """Write a figure as PNG or SVG (by the file's suffix), whole or not at all (:mod:`polarcad.occt.output`), and close it."""
    path = checked_path(path, "the plot")
    if path.suffix.lower() not in FORMATS:
        raise InvalidParameterError(f"plots are written as PNG or SVG: expected a .png or .svg path, got {path.name!r}")
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_atomically(path, figure_bytes(figure, path.suffix.lower()[1:]), "the plot")


def _samples_of(curve: BezierCurve | BSplineCurve, samples: int) -> np.ndarray:
    """The curve's points at ``samples`` parameters evenly over its domain ([0, 1] for a Bezier curve)."""
    low, high = curve.domain if isinstance(curve, BSplineCurve) else (0.0, 1.0)
    return np.asarray(curve.evaluate(np.linspace(low, high, samples)))


def plot_curve(
    curve: BezierCurve | BSplineCurve,
    interval: tuple[float, float] | None = None,
    path: str | Path | None = None,
    samples: int = 400,
    title: str | None = None,
    *,
    piece: BezierCurve | BSplineCurve | None = None,
    piece_label: str | None = None,
) -> Any:
    """The curve, its control polygon and (optionally) the polygon of a piece of it.

    The piece is the curve's own on ``interval`` (its parameters), whose
    polygon is the reparametrization property at work:
    Q_i = F[a^(d-i), b^i]; or ``piece``, a piece made elsewhere (what
    ``polarcad plot --from/--to`` draws: the child's piece, the one
    ``polarcad trim`` writes), its control points drawn as they are, labelled
    ``piece_label``. Returns the matplotlib figure (written to ``path`` when
    given, PNG or SVG).

    Examples
    --------
    >>> import polarcad, tempfile, pathlib
    >>> curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "curve.svg"
    >>> _ = plot_curve(curve, (0.25, 0.75), out)
    >>> out.read_text().startswith("<?xml")
    True
    >>> figure = plot_curve(curve, piece=curve.segment(0.0, 0.5), piece_label="the first half")
    >>> [line.get_label() for line in figure.axes[0].lines][2:]
    ['the first half', 'its control polygon']
    """
    if interval is not None and piece is not None:
        raise InvalidParameterError(f"expected an interval or a piece to draw, got both (interval {interval})")
    pyplot = _pyplot()
    curve = curve.to_float()
    values = _samples_of(curve, samples)
    plane = _plane(np.vstack([values, curve.points]))
    figure, axes = pyplot.subplots(figsize=(6.4, 4.8))
    axes.plot(*_xy(values, plane), color="#1f4e79", linewidth=2.0, label="curve")
    axes.plot(*_xy(curve.points, plane), "o--", color="#888888", linewidth=1.0, markersize=4, label="control polygon")
    if interval is not None:
        a, b = interval
        piece = curve.trim(a, b) if isinstance(curve, BSplineCurve) else curve.segment(a, b)
        piece_label = piece_label or f"piece on [{a:g}, {b:g}]"
    if piece is not None:
        piece = piece.to_float()
        axes.plot(*_xy(_samples_of(piece, samples), plane), color="#c0392b", linewidth=3.0, alpha=0.8, label=piece_label or "piece")
        axes.plot(*_xy(piece.points, plane), "s-", color="#c0392b", linewidth=1.2, markersize=5, label="its control polygon")
    axes.set_aspect("equal", adjustable="datalim")
    axes.legend(loc="best", fontsize=8)
    note = _label_axes(axes, plane, curve.dim)
    axes.set_title((title or f"degree {curve.degree} {'rational ' if curve.is_rational else ''}{type(curve).__name__}") + note, fontsize=10)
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
    _label_axes(left, plane, curve.dim)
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


def render_part(
    vertices: np.ndarray, triangles: np.ndarray, path: str | Path, title: str = "", lines: Sequence[np.ndarray] = ()
) -> Path:
    """A shaded picture of a part from its triangle mesh (offscreen, matplotlib's 3D axes), PNG or SVG.

    ``vertices`` ``(n, 3)`` and ``triangles`` ``(m, 3)`` as
    :func:`polarcad.occt.mesh.triangulate` returns them (a wireframe model has
    none: pass its curves as ``lines``, polylines ``(k, 3)``). Faces are shaded
    by the angle to one light, the view is isometric with equal axis scales,
    and the axes are named.

    >>> import tempfile, pathlib
    >>> vertices = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    >>> triangles = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    >>> render_part(vertices, triangles, pathlib.Path(tempfile.mkdtemp()) / "part.png", "a tetrahedron").exists()
    True
    """
    figure = _shaded(vertices, triangles, [(line, "#1f4e79", 1.2) for line in lines], title)
    return save_figure(figure, path)


def _shaded(
    vertices: np.ndarray, triangles: np.ndarray, lines: Sequence[tuple[np.ndarray, str, float]], title: str, opacity: float = 1.0
) -> Any:
    """A figure of a shaded triangle mesh (``opacity``) and polylines (each with its colour and width), isometric, equal scales."""
    pyplot = _pyplot()
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    vertices = np.asarray(vertices, dtype=np.float64).reshape(-1, 3)
    faces = vertices[np.asarray(triangles, dtype=np.intp).reshape(-1, 3)]
    normals = np.cross(faces[:, 1] - faces[:, 0], faces[:, 2] - faces[:, 0])
    lengths = np.linalg.norm(normals, axis=1)
    normals = normals / np.where(lengths > 0, lengths, 1.0)[:, None]
    light = np.array([0.4, -0.5, 0.75]) / np.linalg.norm([0.4, -0.5, 0.75])
    shade = 0.35 + 0.65 * np.abs(normals @ light)
    colours = np.column_stack([0.25 * shade + 0.1, 0.45 * shade + 0.1, 0.75 * shade + 0.1, np.full_like(shade, opacity)])
    figure = pyplot.figure(figsize=(5.0, 4.2))
    axes = figure.add_subplot(projection="3d")
    axes.add_collection3d(Poly3DCollection(faces, facecolors=np.clip(colours, 0, 1), edgecolors="none"))
    for line, colour, width in lines:
        axes.plot(*np.asarray(line, dtype=np.float64).T, color=colour, linewidth=width)
    every = np.vstack([vertices, *(np.asarray(line, dtype=np.float64).reshape(-1, 3) for line, _, _ in lines)])
    low, high = every.min(axis=0), every.max(axis=0)
    centre, half = (low + high) / 2, max(float(np.max(high - low)) / 2, 1e-12)
    for setter, middle in zip((axes.set_xlim, axes.set_ylim, axes.set_zlim), centre, strict=True):
        setter(middle - half, middle + half)
    axes.set_box_aspect((1, 1, 1))
    axes.view_init(elev=25, azim=-60)
    axes.set_xlabel("x")
    axes.set_ylabel("y")
    axes.set_zlabel("z")
    axes.set_title(title, fontsize=10)
    return figure


def plot_surface(
    surface: Any, path: str | Path | None = None, *, patches: Sequence[Any] = (), curves: Sequence[Any] = (), title: str = ""
) -> Any:
    r"""A surface shaded, the outlines of its Bezier ``patches`` (the patch grid) and ``curves`` (e.g. iso-curves) on it.

    ``surface``: a :class:`~polarcad.core.surface.BezierSurface` or
    :class:`~polarcad.core.bspline_surface.BSplineSurface` of dimension 3;
    each patch (a BezierSurface) is outlined by its four boundary curves in
    grey, each curve drawn in red. Returns the figure (written to ``path``
    when given, PNG or SVG).

    >>> import polarcad, tempfile, pathlib
    >>> from polarcad.core.surface import BezierSurface
    >>> saddle = BezierSurface([[[0.0, 0, 0], [0, 1, 1]], [[1, 0, 1], [1, 1, 0]]])
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "saddle.png"
    >>> _ = plot_surface(saddle, out, patches=[saddle.patch(0, 0.5, 0, 1)], curves=[saddle.iso_u(0.5)])
    >>> out.read_bytes()[:4] == b"\x89PNG"
    True
    """
    side = 41
    (u0, u1), (v0, v1) = getattr(surface, "u_domain", (0.0, 1.0)), getattr(surface, "v_domain", (0.0, 1.0))
    us, vs = np.meshgrid(np.linspace(float(u0), float(u1), side), np.linspace(float(v0), float(v1), side), indexing="ij")
    vertices = np.asarray(surface.to_float().evaluate(us.ravel(), vs.ravel()), dtype=np.float64)
    corner = (np.arange(side - 1)[:, None] * side + np.arange(side - 1)[None, :]).ravel()
    lower, upper = [corner, corner + side, corner + 1], [corner + 1, corner + side, corner + side + 1]
    triangles = np.concatenate([np.column_stack(lower), np.column_stack(upper)])
    lines = []
    for patch in patches:
        outline = (patch.iso_u(0.0), patch.iso_u(1.0), patch.iso_v(0.0), patch.iso_v(1.0))
        lines += [(_samples_of(edge.to_float(), 60), "#555555", 0.6) for edge in outline]
    lines += [(_samples_of(curve.to_float(), 200), "#c0392b", 1.6) for curve in curves]
    figure = _shaded(vertices, triangles, lines, title, opacity=0.45)  # the lines on the surface show through
    if path is not None:
        save_figure(figure, path)
    return figure


MANY_EDGES = 40
"""Past this many edges the deviation plot draws their distribution (an ECDF), not one stem per edge."""


FLOOR = 0.01
"""The deviation plot's lowest value (eps * S): 0 (bit-for-bit equal) is drawn there, as an open circle."""


def plot_deviation(rows: Sequence[dict[str, Any]], path: str | Path | None = None, bound: float | None = None) -> Any:
    """Per-edge worst deviation (in eps * S) of polarcad's evaluation against OCCT's ``Value``, with the pass limit.

    ``rows``: dictionaries with ``edge`` (index), ``kind`` and ``deviation``
    (as :func:`polarcad.tools.validate.validate_shape` reports them; None: not
    measured, left out). A logarithmic axis with FIXED limits, from
    :data:`FLOOR` to a few times the larger of the worst value and ``bound``
    (drawn dashed: the pass limit), so that equal ratios look equal whatever
    the data and the margin to the limit reads off the plot; a bit-for-bit
    equal edge (0) is an open circle on the floor. Up to :data:`MANY_EDGES`
    edges: one stem per edge; more: the ECDF of the values (the fraction of
    edges at or below each), a figure of fixed size however many edges there
    are. The title states the worst value and its share of the limit.

    >>> import tempfile, pathlib
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "deviation.png"
    >>> _ = plot_deviation([{"edge": 0, "kind": "Bezier", "deviation": 0.5}], out, bound=64.0)
    >>> out.exists()
    True
    """
    pyplot = _pyplot()
    measured = [(row["edge"], float(row["deviation"])) for row in rows if row.get("deviation") is not None]
    values = np.array([value for _, value in measured], dtype=np.float64)
    worst = float(values.max()) if values.size else 0.0
    top = 4.0 * max(worst, bound or 0.0, 1.0)
    shown = np.maximum(values, FLOOR)
    label = "deviation / (eps S)"
    if len(measured) <= MANY_EDGES:
        figure, axes = pyplot.subplots(figsize=(max(4.5, 0.22 * len(measured) + 2.5), 3.6))
        positions = np.arange(len(measured))
        exact = values == 0
        axes.vlines(positions[~exact], FLOOR, shown[~exact], color="#1f4e79", linewidth=2.0)
        axes.plot(positions[~exact], shown[~exact], "o", color="#1f4e79", markersize=4, label="edge's worst")
        if exact.any():
            axes.plot(positions[exact], shown[exact], "o", mfc="none", color="#1f4e79", markersize=5, label="0: bit for bit")
        axes.set_yscale("log")
        axes.set_ylim(FLOOR, top)
        axes.set_xticks(positions)
        axes.set_xticklabels([str(edge) for edge, _ in measured], fontsize=7, rotation=90 if len(measured) > 20 else 0)
        axes.set_xlabel("edge")
        axes.set_ylabel(label)
        draw = axes.axhline
    else:
        figure, axes = pyplot.subplots(figsize=(6.4, 3.6))
        ordered = np.sort(shown)
        axes.step(ordered, np.arange(1, ordered.size + 1) / ordered.size, where="post", color="#1f4e79", linewidth=1.5)
        axes.set_xscale("log")
        axes.set_xlim(FLOOR, top)
        axes.set_ylim(0.0, 1.02)
        axes.set_xlabel(label + f" (0 drawn at {FLOOR:g})")
        axes.set_ylabel(f"fraction of the {ordered.size} edges")
        draw = axes.axvline
    if bound is not None:
        draw(bound, color="#c0392b", linestyle="--", linewidth=1, label=f"pass limit {bound:g}")
    axes.legend(fontsize=7, loc="upper left")
    share = f" = {worst / bound:.2%} of the limit" if bound else ""
    axes.set_title(f"evaluation against OCCT, {len(measured)} edges: worst {worst:.3g}{share}", fontsize=9)
    axes.grid(True, alpha=0.3, which="both")
    if path is not None:
        save_figure(figure, path)
    return figure


def _image_tag(path: Path) -> str:
    """An ``<img>`` with the plot as a data URI (SVG too: no XML prologue or DOCTYPE lands in the page's body)."""
    kind = "svg+xml" if path.suffix.lower() == ".svg" else "png"
    encoded = base64.b64encode(path.read_bytes()).decode("ascii")
    return f'<img alt="{html.escape(path.stem)}" src="data:image/{kind};base64,{encoded}">'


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


def _paragraphs(text: str) -> str:
    return "".join(f"<p>{html.escape(paragraph.strip())}</p>" for paragraph in text.split("\n\n") if paragraph.strip())


_STYLE = (
    "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222;line-height:1.4}"
    "table{border-collapse:collapse;margin:0.5em 0 1.5em;font-size:0.85em;display:block;max-width:100%;overflow-x:auto}"
    "td,th{border:1px solid #ccc;padding:3px 6px;text-align:left}th{background:#eef}"
    "pre{background:#f6f6f6;padding:0.8em;overflow-x:auto;font-size:0.85em}"
    "img{max-width:100%;height:auto;margin:0.5em 0;display:block}details{margin:0 0 1.5em}summary{cursor:pointer}"
)


def write_html(title: str, sections: Sequence[dict[str, Any]], path: str | Path) -> Path:
    """A self-contained HTML report: for each section a heading, text, tables and embedded plots.

    A section is a dict with ``title`` and optional ``text`` (str; blank lines
    separate paragraphs), ``preformatted`` (str, shown as written, in a
    ``<pre>``), ``tables`` (mapping caption -> list of row dicts), ``details``
    (the same, each table collapsed under its caption) and ``plots`` (list of
    PNG/SVG paths, embedded as images).

    >>> import tempfile, pathlib
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "report.html"
    >>> _ = write_html("demo", [{"title": "edges", "tables": {"edges": [{"edge": 0, "ok": True}]}}], out)
    >>> "<td>True</td>" in out.read_text()
    True
    """
    parts = [
        "<!DOCTYPE html><html><head><meta charset='utf-8'><meta name='viewport' content='width=device-width'>",
        f"<title>{html.escape(title)}</title><style>{_STYLE}</style></head><body>",
        f"<h1>{html.escape(title)}</h1>",
    ]
    for section in sections:
        parts.append(f"<h2>{html.escape(section['title'])}</h2>")
        parts.append(_paragraphs(section.get("text", "")))
        if section.get("preformatted"):
            parts.append(f"<pre>{html.escape(section['preformatted'])}</pre>")
        for caption, rows in section.get("tables", {}).items():
            parts.append(f"<h3>{html.escape(caption)}</h3>{_table(rows)}")
        for caption, rows in section.get("details", {}).items():
            parts.append(f"<details><summary>{html.escape(caption)} ({len(rows)} rows)</summary>{_table(rows)}</details>")
        for plot in section.get("plots", []):
            parts.append(_image_tag(Path(plot)))
    parts.append("</body></html>")
    path = checked_path(path, "the HTML report")
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_atomically(path, "\n".join(parts), "the HTML report")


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


def __getattr__(name: str) -> Any:
    """``plot_step`` and ``StepPlot`` moved to :mod:`polarcad.tools.stepplot`; still importable from here."""
    if name in ("plot_step", "StepPlot"):
        from polarcad.tools import stepplot

        return getattr(stepplot, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
