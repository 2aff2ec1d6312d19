"""Test-run configuration shared by the suite and the doctests."""

from __future__ import annotations

import importlib.util
import os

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
    collect_ignore += ["polarcad/occt", "polarcad/tools/validate.py", "polarcad/tools/preview.py", "polarcad/tools/demo.py", "polarcad/examples"]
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
