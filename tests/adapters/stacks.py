"""Each CAD stack as the shared adapter suite sees it: how to build, ask and check the stack's edges.

A stack whose package this environment lacks is skipped with a reason (the suite
runs in .venv/build123d and in .venv/cadquery; each has one of the two stacks).
"""

from __future__ import annotations

import subprocess
import sys
import textwrap
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest

NAMES = ["build123d", "cadquery"]
ROOT = Path(__file__).resolve().parents[2]

_BLOCK = """
import importlib.abc, sys

class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split('.')[0] in {blocked!r}:
            raise ImportError(f'{{name}} is blocked for this test')
        return None

sys.meta_path.insert(0, Block())
"""


def run_without(blocked: set[str], code: str) -> subprocess.CompletedProcess[str]:
    """Run ``code`` in a new Python in which the packages ``blocked`` cannot be imported, as if absent."""
    source = _BLOCK.format(blocked=blocked) + textwrap.dedent(code)
    return subprocess.run([sys.executable, "-c", source], capture_output=True, text=True, cwd=ROOT, check=False)


@dataclass(frozen=True)
class StackUnderTest:
    """The adapter module of one stack and the stack's own idioms for what the tests ask of an edge."""

    name: str
    module: ModuleType
    Edge: type
    edge_name: str
    kind: Callable[[Any], str]
    start: Callable[[Any], tuple[float, float, float]]
    is_valid: Callable[[Any], bool]
    bezier: Callable[[Sequence[Sequence[float]]], Any]
    real_edges: Callable[[], dict[str, list[Any]]]
    trim_by: str
    """What the framework's own ``Edge.trim`` takes, the default ``by`` of the adapter's ``trim``."""
    modes: dict[str, str]
    """The framework's own names of conventions the adapter's ``trim`` takes as ``mode=`` (CadQuery's positionAt)."""


def _build123d() -> StackUnderTest:
    import build123d as bd

    import polarcad.build123d

    def real_edges() -> dict[str, list[Any]]:
        glyphs = bd.Text("polarcad", 10).edges()
        filleted = bd.fillet(bd.Box(10, 10, 10).edges(), 2).edges()
        spline = bd.Edge.make_spline([(0, 0), (1, 2), (3, 1), (4, 3), (6, 0)])
        periodic = bd.Edge.make_spline([(0, 0), (2, 1), (3, 3), (1, 4), (-1, 2)], periodic=True)
        circles = [e for e in filleted if e.geom_type.name == "CIRCLE"][:4]
        conics = [bd.Edge.make_circle(3), bd.Edge.make_ellipse(3, 1.5), bd.Edge.make_circle(2, start_angle=30, end_angle=200)]
        return {
            "glyph outlines": list(glyphs)[::3],
            "fillet edges": circles + [e for e in filleted if e.geom_type.name == "LINE"][:2],
            "splines": [spline, periodic],
            "circles and ellipses": conics,
        }

    return StackUnderTest(
        name="build123d",
        module=polarcad.build123d,
        Edge=bd.Edge,
        edge_name="build123d.Edge",
        kind=lambda edge: edge.geom_type.name,
        start=lambda edge: tuple(edge.start_point()),
        is_valid=lambda edge: edge.is_valid,
        bezier=lambda points: bd.Edge.make_bezier(*map(tuple, points)),
        real_edges=real_edges,
        trim_by="fraction",
        modes={},
    )


def _cadquery() -> StackUnderTest:
    import cadquery as cq

    import polarcad.cadquery

    def real_edges() -> dict[str, list[Any]]:
        glyphs = cq.Workplane().text("polarcad", 10, 1).edges().vals()
        filleted = cq.Workplane().box(10, 10, 10).edges().fillet(2).edges().vals()
        spline = cq.Edge.makeSpline([cq.Vector(*p) for p in [(0, 0, 0), (1, 2, 0), (3, 1, 0), (4, 3, 0), (6, 0, 0)]])
        periodic = cq.Edge.makeSpline([cq.Vector(*p) for p in [(0, 0, 0), (2, 1, 0), (3, 3, 0), (1, 4, 0), (-1, 2, 0)]], periodic=True)
        return {
            "glyph outlines": glyphs[::9],
            "fillet edges": [e for e in filleted if e.geomType() == "CIRCLE"][:4] + [e for e in filleted if e.geomType() == "LINE"][:2],
            "splines": [spline, periodic],
            "circles and ellipses": [cq.Edge.makeCircle(3), cq.Edge.makeEllipse(3, 1.5), cq.Edge.makeCircle(2, angle1=30, angle2=200)],
        }

    return StackUnderTest(
        name="cadquery",
        module=polarcad.cadquery,
        Edge=cq.Edge,
        edge_name="cadquery.Edge",
        kind=lambda edge: edge.geomType(),
        start=lambda edge: edge.startPoint().toTuple(),
        is_valid=lambda edge: edge.isValid(),
        bezier=lambda points: cq.Edge.makeBezier([cq.Vector(*point, *[0.0] * (3 - len(point))) for point in points]),
        real_edges=real_edges,
        trim_by="parameter",
        modes={"parameter": "parameter", "length": "fraction"},
    )


_LOADERS = {"build123d": _build123d, "cadquery": _cadquery}


def load(name: str) -> StackUnderTest:
    """The stack ``name``, or a skip saying why it is absent here."""
    pytest.importorskip(name, reason=f"{name} is not installed here: the {name} stack's adapter tests run in .venv/{name}")
    return _LOADERS[name]()
