"""The package as a whole: the public API, import without CAD stacks, the command."""

from __future__ import annotations

import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import polarcad

ROOT = Path(__file__).resolve().parents[1]

BLOCK_CAD = textwrap.dedent(
    """
    import importlib.abc, sys

    class Block(importlib.abc.MetaPathFinder):
        def find_spec(self, name, path=None, target=None):
            if name.split('.')[0] in {'OCP', 'build123d', 'cadquery', 'matplotlib', 'trimesh'}:
                raise ImportError(f'{name} is blocked for this test')
            return None

    sys.meta_path.insert(0, Block())
    """
)


def test_public_api_is_re_exported() -> None:
    for name in polarcad.__all__:
        assert hasattr(polarcad, name), name
    assert {"BezierCurve", "blossom", "PolarcadError", "InvalidCurveError"} <= set(polarcad.__all__)


def test_import_polarcad_needs_no_cad_stack() -> None:
    code = BLOCK_CAD + textwrap.dedent(
        """
        import polarcad
        curve = polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
        print(curve.segment(0.25, 0.75).points.tolist())
        assert not any(name.split('.')[0] in {'OCP', 'build123d', 'cadquery'} for name in sys.modules)
        """
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=False)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[[0.5, 0.75], [1.0, 1.25], [1.5, 0.75]]"


def test_core_imports_only_numpy_and_the_standard_library() -> None:
    import ast

    allowed = set(sys.stdlib_module_names) | {"numpy", "polarcad"}
    for path in (ROOT / "polarcad" / "core").rglob("*.py"):  # kernels/ too; every import, also inside functions
        for node in ast.walk(ast.parse(path.read_text())):  # a docstring line starting with "from" is no import
            if isinstance(node, ast.Import):
                names = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                names = [node.module]
            else:
                continue
            for name in names:
                assert name.split(".")[0] in allowed, f"{path.name}:{node.lineno}: imports {name}"


def test_demo_command_prints_the_lecture_examples() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "polarcad", "demo", "--examples-only"], capture_output=True, text=True, cwd=ROOT, check=False
    )
    assert result.returncode == 0, result.stderr
    assert "P_1 = F[0, 1] = (1, 7/2)" in result.stdout  # the power-form example
    assert "P_1 = F[0, 1] = (3, 4)" in result.stdout  # the BB-form example
    assert "Q_1 = F[a, b] = (39/16, 23/8)" in result.stdout


def test_command_line_errors_are_one_line_without_traceback() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "polarcad", "no-such-command"], capture_output=True, text=True, cwd=ROOT, check=False
    )
    assert result.returncode == 2
    assert "Traceback" not in result.stderr and "invalid choice" in result.stderr


def test_the_wheel_ships_the_example_models_and_py_typed(tmp_path: Path) -> None:
    """An installed polarcad finds its models (``polarcad demo`` from any folder) and type checkers see its hints."""
    import zipfile

    source = tmp_path / "source"  # a copy: an in-tree build's stale build/ folder could leak old files into the wheel
    skipped = shutil.ignore_patterns(".venv", ".git", "build", "out", "*.egg-info", ".*cache*", ".coverage*", ".hypothesis")
    shutil.copytree(ROOT, source, symlinks=True, ignore=skipped)
    command = [sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "--disable-pip-version-check"]
    command += ["-w", str(tmp_path), str(source)]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    assert result.returncode == 0, result.stderr[-2000:]
    (wheel,) = tmp_path.glob("polarcad-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    assert "polarcad/py.typed" in names
    models = {Path(name).name for name in names if name.startswith("polarcad/examples/models/")}
    assert {"bracket.py", "cam.py", "glyph.py", "lecture_curves.py", "vase.py"} <= models
    assert not any(name.startswith(("models/", "tests/", "benchmarks/")) for name in names)
