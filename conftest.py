"""Test-run configuration shared by the suite and the doctests."""

from __future__ import annotations

import doctest
import importlib.util
import os
import re
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "polarcad",
    deadline=None,
    max_examples=150,
    suppress_health_check=[HealthCheck.too_slow],
    # On CI every run draws the same examples, so main stays green for a reason.
    derandomize=bool(os.environ.get("CI")),
)
settings.load_profile("polarcad")


def _available(module: str) -> bool:
    return importlib.util.find_spec(module) is not None


# Modules whose doctests need a CAD stack that this environment may not have.
collect_ignore = []
if not _available("build123d"):
    collect_ignore.append("polarcad/build123d.py")
if not _available("cadquery"):
    collect_ignore.append("polarcad/cadquery.py")
if not _available("OCP"):
    collect_ignore += ["polarcad/occt", "polarcad/tools/validate", "polarcad/tools/preview.py", "polarcad/tools/demo.py"]
if not _available("matplotlib"):
    collect_ignore.append("polarcad/tools/report.py")


def pytest_configure(config):
    """`make test` names the stack it runs in; fail loudly if it is missing."""
    expected = os.environ.get("POLARCAD_EXPECT_STACK")
    if expected == "none":  # the numpy-only run: a CAD stack here would hide a hard dependency
        if _available("OCP"):
            raise RuntimeError("POLARCAD_EXPECT_STACK=none but OCP is importable: this run must prove the core needs no CAD stack")
        return
    if expected and not _available(expected):
        raise RuntimeError(
            f"POLARCAD_EXPECT_STACK={expected} but {expected} is not importable here: "
            "the stack's tests would be skipped instead of run"
        )


# --------------------------------------------------------------------------- README examples
# Each ```python block of the README is one test, run as a reader would copy it: blocks with
# `>>>` prompts as doctests, the others as scripts. A block that imports a package this
# environment lacks (OCP, build123d, cadquery) is skipped with that reason, so the README
# passes in the numpy-only environment as in each stack's.
_README = Path(__file__).resolve().parent / "README.md"
_BLOCK = re.compile(r"^```python\n(.*?)^```", re.S | re.M)
_NEEDS = re.compile(r"^(?:>>> )?(?:from|import) (OCP|build123d|cadquery)\b", re.M)


class ReadmeExampleError(Exception):
    """A README example whose output differs from what the README shows, or that raised."""


class ReadmeExample(pytest.Item):
    """One code block of the README."""

    def __init__(self, *, source: str, line: int, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.source, self.line = source, line
        self.needs = sorted(set(_NEEDS.findall(source)))

    def runtest(self) -> None:
        missing = [module for module in self.needs if not _available(module)]
        if missing:
            pytest.skip(f"the README example at line {self.line} needs {', '.join(missing)}")
        if ">>>" not in self.source:
            exec(compile(self.source, f"README.md, line {self.line}", "exec"), {"__name__": "__readme__"})
            return
        test = doctest.DocTestParser().get_doctest(self.source, {}, f"README.md:{self.line}", str(_README), self.line)
        runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
        report: list[str] = []
        runner.run(test, out=report.append)
        if runner.failures:
            raise ReadmeExampleError("".join(report))

    def repr_failure(self, excinfo: pytest.ExceptionInfo[BaseException], style: Any = None) -> str:
        if isinstance(excinfo.value, ReadmeExampleError):
            return str(excinfo.value)
        return super().repr_failure(excinfo)

    def reportinfo(self) -> tuple[Path, int, str]:
        return self.path, self.line, f"README.md example at line {self.line}"


class Readme(pytest.File):
    """The README's examples, one item per block."""

    def collect(self) -> Any:
        text = self.path.read_text()
        for match in _BLOCK.finditer(text):
            line = text.count("\n", 0, match.start()) + 2
            yield ReadmeExample.from_parent(self, name=f"line {line}", source=match.group(1), line=line)


def pytest_collect_file(file_path: Path, parent: pytest.Collector) -> pytest.Collector | None:
    if file_path == _README:
        return Readme.from_parent(parent, path=file_path)
    return None
