"""The demo: the seed's two examples, then the main job on every model in ``models/``.

:func:`run_demo` builds every model (a model of the other CAD stack is built
by that stack's Python in a child process, when the repository has its
environment), exports the trimmed curves each model uses to a lossless STEP
file, validates every file, and writes a report -- plots, tables, an HTML page,
the same data as JSON, and a GLB preview -- into the output folder.

>>> text = seed_examples_text()
>>> "F[0, 1] = (1, 7/2)" in text
True
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from fractions import Fraction
from pathlib import Path
from typing import Any

from polarcad.core.bezier import BezierCurve
from polarcad.errors import PolarcadError

__all__ = ["seed_curves", "seed_examples_text", "run_demo", "build_model_files"]

SEED_INTERVAL = (Fraction(1, 4), Fraction(3, 4))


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


def _point(point) -> str:
    return "(" + ", ".join(str(x) for x in point) + ")"


def seed_examples_text(a: Fraction = SEED_INTERVAL[0], b: Fraction = SEED_INTERVAL[1]) -> str:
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


def _stack_available(stack: str) -> bool:
    return stack == "any" or importlib.util.find_spec(stack) is not None


def _other_python(stack: str, root: Path) -> Path | None:
    """The Python of the repository's environment for ``stack`` (``make test`` builds it), if any."""
    variable = os.environ.get(f"POLARCAD_{stack.upper()}_PYTHON")
    candidate = Path(variable) if variable else root / ".venv" / stack / "bin" / "python"
    return candidate if candidate.exists() else None


def build_model_files(name: str, out: Path, models: Path | None = None) -> dict[str, Any]:
    """Build one model here and write ``NAME.step`` (its trimmed curves), ``NAME-part.step`` and ``NAME.json``.

    Both STEP files are lossless (:func:`polarcad.export_step`). The JSON
    holds the name, the description and the counts; the demo reads it (this
    is what the other stack's child process runs).
    """
    from polarcad.examples import load_models
    from polarcad.occt import export_step

    modules = load_models(models)
    if name not in modules:
        raise PolarcadError(f"expected a model name, one of {sorted(modules)}; got {name!r}")
    model = modules[name].build()
    out.mkdir(parents=True, exist_ok=True)
    export_step(model.curves, out / f"{name}.step")
    export_step(model.shape, out / f"{name}-part.step")
    summary: dict[str, Any] = {"name": model.name, "module": name, "description": model.description, "curves": len(model.curves)}
    if model.original is not None:
        from polarcad.tools.preview import mesh_comparison

        summary["mesh_comparison"] = mesh_comparison(model.original, model.shape)
    (out / f"{name}.json").write_text(json.dumps(summary, indent=2))
    return summary


def _build_elsewhere(name: str, stack: str, out: Path, models: Path, python: Path) -> dict[str, Any]:
    command = [str(python), "-m", "polarcad", "demo", "--model", name, "--out", str(out), "--models", str(models)]
    result = subprocess.run(command, capture_output=True, text=True, timeout=600, check=False)
    if result.returncode != 0:
        last = (result.stderr.strip().splitlines() or ["(no message)"])[-1]
        raise PolarcadError(f"the {stack} environment ({python}) could not build the {name} model: {last}")
    return json.loads((out / f"{name}.json").read_text())


def run_demo(out: Path | str = "out", models: Path | str | None = None, echo: Any = print) -> int:
    """The main job on every model; returns 0 when every file validates clean, else 1.

    Writes into ``out``: per model its curves' STEP (``NAME.step``), its part
    (``NAME-part.step``), a plot of a curve with a piece's polygon, the
    deviation plot of its validation; the seed curves' plots (a piece's
    polygon and the NLI triangle); ``trimmed-curves.step`` with every model's
    curves; ``preview.glb``; ``report.html`` and ``report.json``.
    """
    from polarcad.examples import load_models, models_directory
    from polarcad.occt import export_step, import_step
    from polarcad.tools.preview import write_glb
    from polarcad.tools.report import plot_curve, plot_deviation, plot_nli_triangle, write_html, write_json
    from polarcad.tools.validate import validate_step

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    models = models_directory() if models is None else Path(models)
    root = models.parent
    echo(seed_examples_text())
    bernstein = seed_curves()["BB-form"]
    seed_plots = [out / "seed-piece.svg", out / "seed-nli-triangle.svg"]
    plot_curve(bernstein, tuple(float(x) for x in SEED_INTERVAL), seed_plots[0], title="the BB-form example and its piece on [1/4, 3/4]")
    plot_nli_triangle(bernstein, 0.5, 1 / 3, path=seed_plots[1])
    sections: list[dict[str, Any]] = [
        {"title": "The seed's examples", "text": seed_examples_text(), "plots": seed_plots},
    ]
    data: dict[str, Any] = {"models": [], "combined": None}
    all_curves = []
    worst_exit = 0
    for module_name, module in load_models(models).items():
        stack = module.STACK
        if _stack_available(stack):
            summary = build_model_files(module_name, out, models)
        else:
            python = _other_python(stack, root)
            if python is None:
                echo(f"skipped the {module_name} model: it needs {stack}, absent here and no .venv/{stack} to build it in")
                data["models"].append({"module": module_name, "skipped": f"needs {stack}"})
                continue
            summary = _build_elsewhere(module_name, stack, out, models, python)
        curves = import_step(out / f"{module_name}.step")
        all_curves.extend(curves)
        report = validate_step(out / f"{module_name}.step")
        worst_exit = max(worst_exit, report.exit_code)
        rows = [edge.to_dict() for edge in report.edges]
        plots = [out / f"{module_name}-deviation.svg", out / f"{module_name}-curve.svg"]
        plot_deviation([{"edge": r["index"], "kind": r["kind"], "deviation": r["deviation"]} for r in rows], plots[0])
        curve = max(curves, key=lambda c: c.degree)
        low, high = (0.0, 1.0) if isinstance(curve, BezierCurve) else curve.domain
        interval = (low + 0.2 * (high - low), low + 0.7 * (high - low))
        plot_curve(curve, interval, plots[1], title=f"{summary['name']}: a curve and the polygon of a piece")
        tables = {
            "edges (polarcad against OCCT's Value, in eps * scale)": [
                {k: r[k] for k in ("index", "kind", "degree", "rational", "deviation", "vertex_gaps")} for r in rows
            ],
            "findings": [f.to_dict() for f in report.findings],
        }
        if "mesh_comparison" in summary:
            tables["mesh comparison: the original part against the one rebuilt from exact Bezier pieces"] = [summary["mesh_comparison"]]
        sections.append({
            "title": f"{summary['name']} ({module_name}.py, {stack})",
            "text": f"{summary['description']}. {len(curves)} curves in {module_name}.step; validation: {report.verdict}.",
            "tables": tables,
            "plots": plots,
        })
        data["models"].append({**summary, "stack": stack, "validation": report.to_dict()})
        echo(f"{module_name}: {len(curves)} exact curves, {module_name}.step {report.verdict}")
    combined = export_step(all_curves, out / "trimmed-curves.step")
    report = validate_step(combined)
    worst_exit = max(worst_exit, report.exit_code)
    data["combined"] = report.to_dict()
    write_glb(all_curves, out / "preview.glb")
    sections.append({
        "title": "All trimmed curves, one lossless STEP file",
        "text": f"trimmed-curves.step: {len(all_curves)} curves, validation {report.verdict} "
        f"({report.reals.count} REALs, the longest with {report.reals.longest} significant digits). "
        "preview.glb shows every curve with its control polygon.",
        "tables": {"findings": [f.to_dict() for f in report.findings]},
    })
    write_html("polarcad demo", sections, out / "report.html")
    write_json(data, out / "report.json")
    echo(f"wrote {out / 'report.html'}, {out / 'report.json'}, {out / 'preview.glb'}; verdict: {'clean' if worst_exit == 0 else 'findings'}")
    return worst_exit


if __name__ == "__main__":  # pragma: no cover
    sys.exit(run_demo())
