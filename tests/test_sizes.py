"""The house rules on size, held by CI: modules of about 500 lines, functions of about 60 lines of code.

A module may be longer when its docstring says why ("Longer than 500 lines because ..."), a
function when its docstring does ("Longer than 60 lines because ...", e.g. a documented kernel).
Lines of code: neither blank, nor comment-only, nor the docstring.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "polarcad"
SOURCES = sorted(PACKAGE.rglob("*.py"))
MODULE_LINES, FUNCTION_LINES = 500, 60


def _code_lines(source: list[str], node: ast.AST) -> int:
    body = node.body
    docstring = ast.get_docstring(node) is not None
    first = body[1].lineno if docstring and len(body) > 1 else body[0].lineno
    if docstring and len(body) == 1:
        return 0
    lines = source[first - 1 : node.end_lineno]
    return sum(1 for line in lines if line.strip() and not line.strip().startswith("#"))


def _functions(tree: ast.Module) -> list[ast.FunctionDef | ast.AsyncFunctionDef]:
    return [node for node in ast.walk(tree) if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))]


@pytest.mark.parametrize("path", SOURCES, ids=lambda path: str(path.relative_to(PACKAGE.parent)))
def test_module_and_function_sizes(path: Path) -> None:
    text = path.read_text()
    tree = ast.parse(text)
    lines = text.splitlines()
    if len(lines) > MODULE_LINES:
        assert "Longer than 500 lines because" in (ast.get_docstring(tree) or ""), f"{len(lines)} lines, no reason given"
    long = []
    for function in _functions(tree):
        count = _code_lines(lines, function)
        if count > FUNCTION_LINES and "Longer than 60 lines because" not in (ast.get_docstring(function) or ""):
            long.append(f"{function.name} (line {function.lineno}): {count} lines of code")
    assert long == []


def test_the_counter_counts_code_only() -> None:
    source = 'def f():\n    """Doc."""\n    # a comment\n\n    x = 1\n    return x\n'
    function = _functions(ast.parse(source))[0]
    assert _code_lines(source.splitlines(), function) == 2
