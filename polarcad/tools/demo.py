"""The demo: the lecture's two example curves, then every example model through polarcad's workflow.

:func:`run_demo` prints the two curves of the polar-forms lecture (their control
points and a piece's polygon, exactly), then builds every model of
:mod:`polarcad.examples` (a model of the other CAD stack is built by that
stack's Python in a child process, when one can be found), exports the trimmed
curves each model uses to a lossless STEP file, validates every file, and writes
a report -- plots, tables, an HTML page, the same data as JSON, and a GLB
preview -- into the output folder.

The other stack's Python is, in this order: the ``POLARCAD_<STACK>_PYTHON``
environment variable (e.g. ``POLARCAD_CADQUERY_PYTHON=/opt/cq/bin/python``);
``.venv/<stack>/bin/python`` in the current folder; the same next to the
package's source folder (a clone with ``make test``'s environments). None found:
the model is skipped with a line saying so.

>>> other_stack_python("no-such-stack") is None
True
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from polarcad.core.bezier import BezierCurve
from polarcad.errors import PolarcadError
from polarcad.examples.lecture import LECTURE_INTERVAL, lecture_curves, lecture_text
from polarcad.tools.jsonio import write_json

__all__ = ["run_demo", "build_model_files", "other_stack_python"]

Echo = Callable[[str], Any]


def _stack_available(stack: str) -> bool:
    return stack == "any" or importlib.util.find_spec(stack) is not None


def other_stack_python(stack: str) -> Path | None:
    """The Python of an environment that has ``stack`` (see the module docstring), or None.

    >>> other_stack_python("no-such-stack") is None
    True
    """
    variable = os.environ.get(f"POLARCAD_{stack.upper()}_PYTHON")
    if variable:
        return Path(variable) if Path(variable).exists() else None
    source_root = Path(__file__).resolve().parents[2]
    for root in (Path.cwd(), source_root):
        candidate = root / ".venv" / stack / "bin" / "python"
        if candidate.exists():
            return candidate
    return None


def build_model_files(name: str, out: Path, models: Path | None = None) -> dict[str, Any]:
    """Build one model here and write ``NAME.step`` (its trimmed curves), ``NAME-part.step`` and ``NAME.json``.

    Both STEP files are lossless (:func:`polarcad.export_step`). The JSON
    holds the name, the description and the counts; the demo reads it (this
    is what the other stack's child process runs).
    """
    from polarcad.examples import load_models
    from polarcad.interop import export_step

    modules = load_models(models)
    if name not in modules:
        raise PolarcadError(f"expected a model name, one of {sorted(modules)}; got {name!r}")
    model = modules[name].build()
    out.mkdir(parents=True, exist_ok=True)
    export_step(model.curves, out / f"{name}.step")
    export_step(model.shape, out / f"{name}-part.step")
    _render(model, out / f"{name}-view.png")
    summary: dict[str, Any] = {"name": model.name, "module": name, "description": model.description, "curves": len(model.curves)}
    if "surface" in model.extra:
        summary["surface"] = _surface_summary(model, out, name)
    if model.original is not None:
        from polarcad.tools.preview import mesh_comparison

        summary["mesh_comparison"] = mesh_comparison(model.original, model.shape)
    write_json(summary, out / f"{name}.json")
    return summary


def _render(model: Any, path: Path) -> None:
    """A shaded picture of the model's part (OCCT's mesh, drawn offscreen), for the report."""
    from polarcad.interop import triangulate
    from polarcad.tools.report import render_part

    vertices, triangles = triangulate(model.shape)
    lines = []
    if not len(triangles):  # a wireframe model: its curves
        for curve in model.curves:
            ts = np.linspace(*((0.0, 1.0) if isinstance(curve, BezierCurve) else curve.domain), 200)
            points = np.asarray(curve.to_float().evaluate(ts), dtype=np.float64)
            lines.append(np.column_stack([points, np.zeros((len(points), 3 - points.shape[1]))]) if points.shape[1] < 3 else points)
    render_part(vertices, triangles, path, title=model.name, lines=lines)


def _surface_summary(model: Any, out: Path, name: str) -> dict[str, Any]:
    """A surface model's figure (the surface, its Bezier patch grid, its curves) and its faces checked, for the report.

    The faces in ``NAME-part.step`` are read back (:func:`polarcad.import_step`'s ``.surfaces``) and compared with
    the model's pieces (``extra["pieces"]``, a grid), and the file validated with every check, face-boundary included.
    """
    from polarcad.interop import import_step
    from polarcad.tools.report import plot_surface
    from polarcad.tools.validate import CHECKS, validate_step

    surface, patches = model.extra["surface"], list(model.extra.get("patches", ()))
    title = f"{model.name}: {len(patches)} exact Bezier patches (grey), {len(model.curves)} iso-curves (red)"
    plot_surface(surface, out / f"{name}-surface.png", patches=patches, curves=model.curves, title=title)
    faces = [piece for row in model.extra.get("pieces", ()) for piece in row]
    read = import_step(out / f"{name}-part.step").surfaces
    same = len(read) == len(faces) and all(back == piece for back, piece in zip(read, faces, strict=False))
    report = validate_step(out / f"{name}-part.step", select=list(CHECKS))
    return {
        "degrees": list(surface.degrees),
        "rational": surface.is_rational,
        "patches": len(patches),
        "faces": len(faces),
        "faces_read_back_bit_for_bit": same,
        "faces_validation": report.verdict,
        "exit_code": max(report.exit_code, 0 if same else 1),
    }


DEVIATION_MEANING = (
    "Each edge's deviation is the largest |polarcad(t) - OCCT's Geom Value(t)| over sampled parameters t, in units of "
    "eps * S: eps = 2^-52 (the spacing of float64 numbers near 1) and S the evaluation's error scale at t (the sum of "
    "|B_i(t) P_i|, the curve's size there). The pass limit is {limit:g} eps * S: below it the two evaluations agree to "
    "round-off; above it, one of them is wrong. 0 means bit-for-bit equal."
)


def _deviation_summary(rows: list[dict[str, Any]], limit: float) -> tuple[str, list[dict[str, Any]]]:
    """One sentence on the edges' deviations (how many exact, median, worst and its share of the limit) and the worst rows."""
    measured = sorted((r for r in rows if r["deviation"] is not None), key=lambda r: r["deviation"], reverse=True)
    if not measured:
        return "No deviation was measured.", []
    values = [r["deviation"] for r in measured]
    exact = sum(value == 0 for value in values)
    median = sorted(values)[len(values) // 2]
    sentence = (
        f"{len(values)} edges measured: {exact} bit-for-bit equal to OCCT, median {median:.3g}, worst {values[0]:.3g} eps * S "
        f"(edge {measured[0]['index']}), {values[0] / limit:.1%} of the pass limit {limit:g}."
    )
    return sentence, measured[:5]


def _build_elsewhere(name: str, stack: str, out: Path, models: Path | None, python: Path) -> dict[str, Any]:
    command = [str(python), "-m", "polarcad", "demo", "--model", name, "--out", str(out)]
    if models is not None:
        command += ["--models", str(models)]
    result = subprocess.run(command, capture_output=True, text=True, timeout=600, check=False)
    if result.returncode != 0:
        last = (result.stderr.strip().splitlines() or ["(no message)"])[-1]
        raise PolarcadError(f"the {stack} environment ({python}) could not build the {name} model: {last}")
    return json.loads((out / f"{name}.json").read_text())


def _lecture_section(out: Path) -> dict[str, Any]:
    from polarcad.tools.report import plot_curve, plot_nli_triangle

    bernstein = lecture_curves()["BB-form"]
    plots = [out / "lecture-piece.svg", out / "lecture-nli-triangle.svg"]
    interval = (float(LECTURE_INTERVAL[0]), float(LECTURE_INTERVAL[1]))
    plot_curve(bernstein, interval, plots[0], title="the BB-form example and its piece on [1/4, 3/4]")
    plot_nli_triangle(bernstein, 0.5, 1 / 3, path=plots[1])
    text = (
        "The two curves of the polar-forms lecture, computed exactly (Fractions): the power form and its polar form, "
        "then the BB-form and the control polygon of its piece on [1/4, 3/4]."
    )
    return {"title": "The lecture's two examples", "text": text, "preformatted": lecture_text(), "plots": plots}


def _model_summary(module_name: str, stack: str, out: Path, models: Path | None, echo: Echo) -> dict[str, Any] | None:
    """Build one model here or in the other stack's environment; None (and a line) when neither can."""
    if _stack_available(stack):
        return build_model_files(module_name, out, models)
    python = other_stack_python(stack)
    if python is None:
        echo(
            f"skipped the {module_name} model: it needs {stack}, which is not installed here, and no {stack} "
            f"environment was found (set POLARCAD_{stack.upper()}_PYTHON to its Python)"
        )
        return None
    return _build_elsewhere(module_name, stack, out, models, python)


def _faces_text(summary: dict[str, Any], module_name: str) -> str:
    """A surface model's sentence on its faces (empty for the others)."""
    if "surface" not in summary:
        return ""
    faces = summary["surface"]
    back = "read back bit for bit" if faces["faces_read_back_bit_for_bit"] else "NOT read back as written"
    verdict = faces["faces_validation"]
    return f" {faces['faces']} faces in {module_name}-part.step, their surfaces {back}; validation with face-boundary: {verdict}."


def _model_section(module_name: str, stack: str, summary: dict[str, Any], out: Path) -> tuple[dict[str, Any], Any, list[Any]]:
    """Re-import, validate and plot one model's curves: its report section, its validation, its curves."""
    from polarcad.occt import import_step
    from polarcad.tools.report import plot_curve, plot_deviation
    from polarcad.tools.validate import validate_step
    from polarcad.tools.validate.edges import DEVIATION_LIMIT

    curves = import_step(out / f"{module_name}.step")
    report = validate_step(out / f"{module_name}.step")
    rows = [edge.to_dict() for edge in report.edges]
    plots = [out / f"{module_name}-deviation.svg", out / f"{module_name}-curve.svg"]
    plot_deviation([{"edge": r["index"], "kind": r["kind"], "deviation": r["deviation"]} for r in rows], plots[0], bound=DEVIATION_LIMIT)
    curve = max(curves, key=lambda c: c.degree)
    low, high = (0.0, 1.0) if isinstance(curve, BezierCurve) else curve.domain
    interval = (low + 0.2 * (high - low), low + 0.7 * (high - low))
    plot_curve(curve, interval, plots[1], title=f"{summary['name']}: a curve and the polygon of a piece")
    if (out / f"{module_name}-view.png").exists():
        plots.insert(0, out / f"{module_name}-view.png")
    if "surface" in summary and (out / f"{module_name}-surface.png").exists():
        plots.insert(1, out / f"{module_name}-surface.png")
    columns = ("index", "kind", "degree", "rational", "deviation", "vertex_gaps")
    sentence, worst = _deviation_summary(rows, DEVIATION_LIMIT)
    tables = {
        "the edges farthest from OCCT (deviation in eps * S)": [{k: r[k] for k in columns} for r in worst],
        "findings": [f.to_dict() for f in report.findings],
    }
    if "mesh_comparison" in summary:
        tables["mesh comparison: the original part against the one rebuilt from exact Bezier pieces"] = [summary["mesh_comparison"]]
    section = {
        "title": f"{summary['name']} ({module_name}.py, {stack})",
        "text": f"{summary['description']}. {len(curves)} curves in {module_name}.step; validation: {report.verdict}."
        f"{_faces_text(summary, module_name)}\n\n"
        f"{sentence} {DEVIATION_MEANING.format(limit=DEVIATION_LIMIT)}",
        "tables": tables,
        "details": {"every edge": [{k: r[k] for k in columns} for r in rows]},
        "plots": plots,
    }
    return section, report, curves


def run_demo(out: Path | str = "out", models: Path | str | None = None, echo: Echo = print) -> int:
    """Run the demo (see the module docstring); return 0 when every file validates clean, else 1.

    Writes into ``out``: per model its curves' STEP (``NAME.step``), its part
    (``NAME-part.step``), a plot of a curve with a piece's polygon, the
    deviation plot of its validation (a surface model also the figure of its
    surface, Bezier patch grid and iso-curves, ``NAME-surface.png``, and its
    faces read back and validated; a difference or finding makes the exit code 1); the lecture curves' plots (a piece's
    polygon and the NLI triangle); ``trimmed-curves.step`` with every model's
    curves; ``preview.glb``; ``report.html`` and ``report.json``.
    """
    from polarcad.examples import load_models
    from polarcad.interop import export_step
    from polarcad.tools.preview import write_glb
    from polarcad.tools.report import write_html
    from polarcad.tools.validate import validate_step

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    models = None if models is None else Path(models)
    echo(lecture_text())
    sections = [_lecture_section(out)]
    data: dict[str, Any] = {"models": [], "combined": None}
    all_curves: list[Any] = []
    by_model: dict[str, list[Any]] = {}
    worst_exit = 0
    for module_name, module in load_models(models).items():
        summary = _model_summary(module_name, module.STACK, out, models, echo)
        if summary is None:
            data["models"].append({"module": module_name, "skipped": f"needs {module.STACK}"})
            continue
        section, report, curves = _model_section(module_name, module.STACK, summary, out)
        sections.append(section)
        all_curves.extend(curves)
        by_model[summary["name"]] = curves
        worst_exit = max(worst_exit, report.exit_code, summary.get("surface", {}).get("exit_code", 0))
        data["models"].append({**summary, "stack": module.STACK, "validation": report.to_dict()})
        echo(f"{module_name}: {len(curves)} exact curves, {module_name}.step {report.verdict}")
    combined = validate_step(export_step(all_curves, out / "trimmed-curves.step"))
    worst_exit = max(worst_exit, combined.exit_code)
    data["combined"] = combined.to_dict()
    write_glb(by_model, out / "preview.glb")  # the models side by side, in millimetres scaled to glTF's metres
    sections.append({
        "title": "All trimmed curves, one lossless STEP file",
        "text": f"trimmed-curves.step: {len(all_curves)} curves, validation {combined.verdict} "
        f"({combined.reals.count} REALs, the longest with {combined.reals.longest} significant digits). "
        "preview.glb shows every model's curves with their control polygons, the models side by side, in metres.",
        "tables": {"findings": [f.to_dict() for f in combined.findings]},
    })
    write_html("polarcad demo", sections, out / "report.html")
    write_json(data, out / "report.json")
    verdict = "clean" if worst_exit == 0 else "findings"
    echo(f"wrote {out / 'report.html'}, {out / 'report.json'}, {out / 'preview.glb'}; verdict: {verdict}")
    return worst_exit


if __name__ == "__main__":  # pragma: no cover
    sys.exit(run_demo())
