"""polarcad.tools.edges and ``polarcad edges``: the listing the other commands' ``--edge N`` refers to."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.tools.edges import list_edges
from tests.tools.test_cli import polarcad_command

CORPUS = Path(__file__).resolve().parents[2] / ".." / "shared" / "corpus"
EPS = 2.0**-52


@pytest.fixture(scope="module")
def listed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, list]:
    """A line, a two-span B-spline and a rational quarter circle of radius 10, as loose edges."""
    line = polarcad.BezierCurve([[0.0, 0.0, 0.0], [3.0, 4.0, 0.0]])
    spline = polarcad.BSplineCurve([[0, 0, 0], [1, 2, 0], [3, 2, 0], [4, 0, 0]], [0, 0, 0, 0.5, 1, 1, 1])
    arc = polarcad.BezierCurve([[10.0, 0.0, 0.0], [10.0, 10.0, 0.0], [0.0, 10.0, 0.0]], [1.0, math.sqrt(0.5), 1.0])
    path = polarcad.export_step([line, spline, arc], tmp_path_factory.mktemp("edges") / "edges.step")
    return path, [line, spline, arc]


@pytest.fixture(scope="module")
def box(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A 1 x 2 x 3 box: twelve line edges, some of them reversed where the file's edge map first meets them."""
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox

    return polarcad.export_step(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape(), tmp_path_factory.mktemp("box") / "box.step")


def test_rows_name_kind_degree_range_length_and_ends(listed: tuple[Path, list]) -> None:
    path, curves = listed
    listing = list_edges(path)
    assert listing.unit == "mm" and listing.skipped == 0 and [row.index for row in listing.edges] == [0, 1, 2]
    line, spline, arc = listing.edges
    assert (line.kind, line.degree, line.rational, line.orientation) == ("Bezier", 1, False, "forward")
    assert (spline.kind, spline.degree, spline.range) == ("B-spline", 2, (0.0, 1.0))
    assert (arc.kind, arc.degree, arc.rational) == ("Bezier", 2, True)
    for row, exact in [(line, 5.0), (arc, 5.0 * math.pi)]:  # closed forms, within the bound each row states
        assert abs(row.length - exact) <= row.length_bound <= 64 * EPS * exact, (row, exact)
    assert (spline.length, spline.length_bound) == curves[1].length(with_bound=True)
    assert line.start == (0.0, 0.0, 0.0) and line.end == (3.0, 4.0, 0.0)


def test_a_solid_edges_orientation_is_the_one_occt_reads(box: Path) -> None:
    from polarcad.occt import compat

    from OCP.STEPControl import STEPControl_Reader
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_REVERSED
    from OCP.TopExp import TopExp

    listing = list_edges(box)
    reader = STEPControl_Reader()
    reader.ReadFile(str(box))
    reader.TransferRoots()
    edges = compat.shape_map()  # the indexed map of shapes, named differently in OCCT 7.9 and 8.0
    TopExp.MapShapes_s(reader.OneShape(), TopAbs_EDGE, edges)
    expected = ["reversed" if edges.FindKey(k).Orientation() == TopAbs_REVERSED else "forward" for k in range(1, edges.Extent() + 1)]
    assert [row.orientation for row in listing.edges] == expected and set(expected) == {"forward", "reversed"}
    assert sorted(row.length for row in listing.edges) == [1.0] * 4 + [2.0] * 4 + [3.0] * 4
    assert {row.kind for row in listing.edges} == {"line"}


def test_the_command_prints_a_table_and_json(listed: tuple[Path, list], box: Path) -> None:
    path, _ = listed
    table = polarcad_command("edges", path)
    assert table.returncode == 0, table.stderr
    lines = table.stdout.splitlines()
    assert lines[0] == f"{path}: 3 curve edges, lengths in mm"
    assert lines[1].split()[:6] == ["edge", "kind", "degree", "rational", "range", "length"]
    assert lines[2].split()[:4] == ["0", "Bezier", "1", "no"] and " 5 " in lines[2]
    data = json.loads(polarcad_command("edges", path, "--json").stdout)
    assert data["unit"] == "mm" and [row["kind"] for row in data["edges"]] == ["Bezier", "B-spline", "Bezier"]
    assert abs(data["edges"][2]["length"] - 5 * math.pi) <= data["edges"][2]["length_bound"]
    orientations = [row["orientation"] for row in json.loads(polarcad_command("edges", box, "--json").stdout)["edges"]]
    assert "reversed" in orientations and "forward" in orientations


def test_an_unreadable_file_is_one_error_line(tmp_path: Path) -> None:
    result = polarcad_command("edges", tmp_path / "missing.step")
    assert result.returncode == 2 and result.stderr.startswith("polarcad: error: ") and "missing.step" in result.stderr


@pytest.mark.skipif(not CORPUS.is_dir(), reason="the shared corpus is not beside this clone")
def test_the_corpus_inch_file_lists_in_inches_with_every_edge_measured() -> None:
    listing = list_edges(CORPUS / "ideas_dm1.stp")
    assert listing.unit == "inch" and len(listing.edges) == 93
    lengths = np.array([row.length for row in listing.edges])
    bounds = np.array([row.length_bound for row in listing.edges])
    assert np.all(np.isfinite(lengths)) and np.all(lengths > 0) and np.all(bounds <= 1e-9 * lengths)
    assert {row.orientation for row in listing.edges} <= {"forward", "reversed"}
