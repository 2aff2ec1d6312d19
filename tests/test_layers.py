"""The import-layer contract, by parsing every import of the package (function-level ones too).

import-linter (``make check``) enforces the same contracts; this test holds them in every
environment the suite runs in, the numpy-only one included.

- ``polarcad.core`` imports only the standard library, numpy, ``polarcad.errors`` and itself;
- OCP is imported only inside ``polarcad.occt`` (an ``if TYPE_CHECKING:`` import, for annotations, is not an import);
- ``polarcad.occt`` imports, of polarcad, only ``errors``, ``core`` and itself (not the package root);
- build123d and CadQuery are imported only by their adapter (and the example models);
- the adapters import no tool, and not each other.
"""

from __future__ import annotations

import ast
import sys
from collections.abc import Callable
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "polarcad"
STDLIB = set(sys.stdlib_module_names)


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _type_checking_nodes(tree: ast.Module) -> set[int]:
    """The ids of the nodes under ``if TYPE_CHECKING:`` (annotations only, never imported at run time)."""
    inside: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            inside |= {id(child) for statement in node.body for child in ast.walk(statement)}
    return inside


def _imports(path: Path) -> list[tuple[int, str]]:
    """Every module ``path`` imports at run time (absolute names), with its line."""
    tree = ast.parse(path.read_text(), str(path))
    package = _module_name(path).split(".")
    if path.name != "__init__.py":
        package = package[:-1]
    skipped = _type_checking_nodes(tree)
    found = []
    for node in ast.walk(tree):
        if id(node) in skipped:
            continue
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = package[: len(package) - node.level + 1] if node.level else []
            module = ".".join([*base, node.module] if node.module else base)
            for alias in node.names:  # `from polarcad import errors` imports polarcad.errors, not the root's names
                submodule = f"{module}.{alias.name}"
                found.append((node.lineno, submodule if (PACKAGE.parent / submodule.replace(".", "/")).with_suffix(".py").exists()
                              or (PACKAGE.parent / submodule.replace(".", "/")).is_dir() else module))
    return found


MODULES = {_module_name(path): path for path in sorted(PACKAGE.rglob("*.py"))}


def _violations(prefix: str, allowed: Callable[[str], bool]) -> list[str]:
    lines = []
    for name, path in MODULES.items():
        if name == prefix or name.startswith(prefix + "."):
            for line, imported in _imports(path):
                if not allowed(imported):
                    lines.append(f"{path.relative_to(PACKAGE.parent)}:{line} imports {imported}")
    return lines


def _top(name: str) -> str:
    return name.split(".")[0]


def _within(name: str, *packages: str) -> bool:
    return any(name == package or name.startswith(package + ".") for package in packages)


def test_the_parser_sees_function_level_imports() -> None:
    assert "polarcad.occt.edges" in {m for _, m in _imports(MODULES["polarcad.examples"])}  # inside compound()


def test_core_imports_only_the_standard_library_numpy_and_itself() -> None:
    def allowed(name: str) -> bool:
        return _top(name) in STDLIB or _top(name) == "numpy" or _within(name, "polarcad.core", "polarcad.errors")

    assert _violations("polarcad.core", allowed) == []


def test_only_occt_imports_ocp() -> None:
    lines = []
    for name, path in MODULES.items():
        if not _within(name, "polarcad.occt"):
            lines += [f"{name}:{line} imports {m}" for line, m in _imports(path) if _top(m) == "OCP"]
    assert lines == []


def test_occt_imports_of_polarcad_only_errors_core_and_itself() -> None:
    def allowed(name: str) -> bool:
        return _top(name) != "polarcad" or _within(name, "polarcad.errors", "polarcad.core", "polarcad.occt")

    assert _violations("polarcad.occt", allowed) == []
    frameworks = [v for v in _violations("polarcad.occt", lambda n: _top(n) not in {"build123d", "cadquery"})]
    assert frameworks == []


@pytest.mark.parametrize(("adapter", "other"), [("build123d", "cadquery"), ("cadquery", "build123d")])
def test_each_framework_is_imported_only_by_its_adapter(adapter: str, other: str) -> None:
    lines = []
    for name, path in MODULES.items():
        if name == f"polarcad.{adapter}" or _within(name, "polarcad.examples.models"):
            continue
        lines += [f"{name}:{line} imports {m}" for line, m in _imports(path) if _top(m) == adapter]
    assert lines == []
    assert _violations(f"polarcad.{adapter}", lambda n: not _within(n, f"polarcad.{other}", "polarcad.tools")) == []
