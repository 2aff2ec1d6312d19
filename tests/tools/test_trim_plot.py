"""``polarcad trim`` and ``polarcad plot`` with the same --from/--to/--by give the same piece (issue 12, items 2 and 4).

The plot's drawn control polygon (:class:`polarcad.tools.stepplot.StepPlot`,
read back from the matplotlib line) is compared bitwise with the control points
of the file ``trim`` writes (read back with :func:`polarcad.import_step`), for
every convention on a line, an arc, a Bezier and a B-spline edge, and on real
files of the shared corpus; a position outside the edge exits 2 with the range
in the message, unless --extrapolate.

Both commands run through :func:`polarcad.tools.cli.main` (the parser the
script uses) in this process; ``plot_step`` is wrapped to keep what it returns.
"""

from __future__ import annotations

import itertools
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

pytest.importorskip("OCP")
pytest.importorskip("matplotlib")

import polarcad
from polarcad.occt.positions import BY
from polarcad.tools import cli, stepplot
from polarcad.tools.workflows import position_text
from tests.occt import step_support as support

CORPUS = Path(__file__).resolve().parents[2] / ".." / "shared" / "corpus"
CENTRE, RADIUS, ARC = (1.0, 2.0, 0.0), 5.0, (0.52, 3.49)
BEZIER = polarcad.BezierCurve([[0.0, 0.0, 0.0], [2.0, 4.0, 0.0], [6.0, 4.0, 1.0], [8.0, 0.0, 0.0]])
SPLINE = polarcad.BSplineCurve(
    [[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [3.0, 2.0, 1.0], [4.0, 0.0, 0.0], [6.0, 1.0, 0.5]], [0.5, 0.5, 0.5, 1.25, 2.0, 2.5, 2.5, 2.5]
)
SIZE = 32.0
"""A power of two at least each test part's size: the scale of the ulps below."""
CLOSE_ULPS = 64
"""Ends compared with an exact reference: within this many ulps of SIZE (a conversion and an evaluation round)."""


def ulps(values: Any, reference: Any, scale: float = SIZE) -> float:
    """The largest distance between the two, in ulps of ``scale``."""
    return float(np.max(np.abs(np.asarray(values, dtype=float) - np.asarray(reference, dtype=float)))) / math.ulp(scale)


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A line (OCCT's: its parameter is the length), an arc on [0.52, 3.49], a Bezier and a B-spline (polarcad's)."""
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    from OCP.gp import gp_Ax2, gp_Circ, gp_Dir, gp_Lin, gp_Pnt

    folder = tmp_path_factory.mktemp("trim_plot")
    line = BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(30, 0, 0)).Edge()
    arc = BRepBuilderAPI_MakeEdge(gp_Circ(gp_Ax2(gp_Pnt(*CENTRE), gp_Dir(0, 0, 1)), RADIUS), *ARC).Edge()
    offset = BRepBuilderAPI_MakeEdge(gp_Lin(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0)), -10.0, 20.0).Edge()
    return {
        "line": support.default_writer(line, folder / "line.step"),
        "arc": support.default_writer(arc, folder / "arc.step"),
        "offset": support.default_writer(offset, folder / "offset.step"),
        "bezier": polarcad.export_step(BEZIER, folder / "bezier.step"),
        "spline": polarcad.export_step(SPLINE, folder / "spline.step"),
    }


def arc_point(angle: float) -> np.ndarray:
    return np.array([CENTRE[0] + RADIUS * math.cos(angle), CENTRE[1] + RADIUS * math.sin(angle), 0.0])


def option(value: Any) -> str:
    return position_text(value)


def trim_and_plot(
    monkeypatch: pytest.MonkeyPatch, folder: Path, source: Path, edge: int, start: Any, end: Any, by: str, *extra: str
) -> tuple[polarcad.BezierCurve | polarcad.BSplineCurve, stepplot.StepPlot]:
    """Run ``polarcad trim`` and ``polarcad plot`` with the same options: the trimmed file's curve and what plot drew."""
    pieces = [f"--edge={edge}", f"--from={option(start)}", f"--to={option(end)}", f"--by={by}", *extra]
    output = folder / "piece.step"
    assert cli.main(["-q", "trim", str(source), *pieces, "-o", str(output)]) == 0
    (written,) = polarcad.import_step(output)
    drawn: list[stepplot.StepPlot] = []
    plot_step = stepplot.plot_step

    def kept(*arguments: Any, **options: Any) -> stepplot.StepPlot:
        drawn.append(plot_step(*arguments, **options))
        return drawn[-1]

    monkeypatch.setattr(stepplot, "plot_step", kept)
    assert cli.main(["-q", "plot", str(source), *pieces, "-o", str(folder / "piece.png")]) == 0
    (plot,) = drawn
    assert (folder / "piece.png").read_bytes()[:4] == b"\x89PNG"
    return written, plot


def assert_same_piece(written: Any, plot: stepplot.StepPlot) -> None:
    """The plot's piece is the trimmed file's, bit for bit, and its drawn polygon is that piece's control points."""
    piece = plot.piece
    assert piece is not None and plot.polygon is not None and type(piece) is type(written)
    assert piece.points.tobytes() == written.points.tobytes()
    assert (piece.weights is None) == (written.weights is None)
    if piece.weights is not None:
        assert piece.weights.tobytes() == written.weights.tobytes()
    if isinstance(piece, polarcad.BSplineCurve):
        assert piece.knots.tobytes() == written.knots.tobytes()
    columns = [pair for pair in itertools.combinations(range(3), 2) if np.array_equal(plot.polygon, written.points[:, pair])]
    assert columns, (plot.polygon, written.points)


def ends(curve: Any) -> np.ndarray:
    low, high = curve.domain if isinstance(curve, polarcad.BSplineCurve) else (0.0, 1.0)
    return np.asarray(curve.evaluate(np.array([low, high])))


# --------------------------------------------------------------------------------------------- the line and the arc

LINE_CASES = [
    ("parameter", 5.0, 20.0, 5.0, 20.0),
    ("normalized", 0.25, 0.5, 7.5, 15.0),
    ("length", 5.0, 20.0, 5.0, 20.0),
    ("fraction", 0.25, 0.5, 7.5, 15.0),
    ("fraction", 0.5, 0.25, 15.0, 7.5),  # reversed
    ("point", (5.0, 0.0, 0.0), (20.0, 0.0, 0.0), 5.0, 20.0),
    ("parameter", (5.0, 0.0), (20.0, 0.0), 5.0, 20.0),  # a point is a point whatever by; x,y is z = 0
]


@pytest.mark.parametrize(("by", "start", "end", "x_start", "x_end"), LINE_CASES)
def test_a_line_of_length_30(files: dict[str, Path], tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                             by: str, start: Any, end: Any, x_start: float, x_end: float) -> None:  # fmt: skip
    written, plot = trim_and_plot(monkeypatch, tmp_path, files["line"], 0, start, end, by)
    assert_same_piece(written, plot)
    assert ulps(ends(written), [[x_start, 0.0, 0.0], [x_end, 0.0, 0.0]]) <= CLOSE_ULPS


ARC_CASES = [
    ("parameter", 1.0, 3.0, 1.0, 3.0),
    ("normalized", 0.25, 0.75, ARC[0] + 0.25 * (ARC[1] - ARC[0]), ARC[0] + 0.75 * (ARC[1] - ARC[0])),
    ("length", 2.0, 10.0, ARC[0] + 2.0 / RADIUS, ARC[0] + 10.0 / RADIUS),
    ("fraction", 0.75, 0.25, ARC[0] + 0.75 * (ARC[1] - ARC[0]), ARC[0] + 0.25 * (ARC[1] - ARC[0])),
    ("point", tuple(arc_point(1.0)), tuple(arc_point(3.0)), 1.0, 3.0),
]


@pytest.mark.parametrize(("by", "start", "end", "angle_start", "angle_end"), ARC_CASES)
def test_an_arc(files: dict[str, Path], tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                by: str, start: Any, end: Any, angle_start: float, angle_end: float) -> None:  # fmt: skip
    written, plot = trim_and_plot(monkeypatch, tmp_path, files["arc"], 0, start, end, by)
    assert_same_piece(written, plot)
    assert written.is_rational  # the file holds the exact rational piece
    assert ulps(ends(written), [arc_point(angle_start), arc_point(angle_end)]) <= CLOSE_ULPS


# --------------------------------------------------------------------------------------------- Bezier and B-spline


def test_a_bezier_edge_by_parameter_is_the_polar_form_piece(files: dict[str, Path], tmp_path: Path,
                                                          monkeypatch: pytest.MonkeyPatch) -> None:  # fmt: skip
    for by in ("parameter", "normalized"):  # the edge's range is [0, 1]: the two agree
        written, plot = trim_and_plot(monkeypatch, tmp_path, files["bezier"], 0, 0.25, 0.75, by)
        assert_same_piece(written, plot)
        assert written.points.tobytes() == BEZIER.segment(0.25, 0.75).points.tobytes()  # F[a^(d-i), b^i]
        monkeypatch.undo()


def test_a_bspline_edge_by_parameter_is_its_trim(files: dict[str, Path], tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    written, plot = trim_and_plot(monkeypatch, tmp_path, files["spline"], 0, 1.0, 2.0, "parameter")
    assert_same_piece(written, plot)
    reference = SPLINE.trim(1.0, 2.0)
    assert written.points.tobytes() == reference.points.tobytes() and written.knots.tobytes() == reference.knots.tobytes()
    monkeypatch.undo()
    written, plot = trim_and_plot(monkeypatch, tmp_path, files["spline"], 0, 0.25, 0.75, "normalized")  # [0.5, 2.5]
    assert_same_piece(written, plot)
    assert ulps(ends(written), SPLINE.evaluate(np.array([1.0, 2.0]))) <= CLOSE_ULPS


@pytest.mark.parametrize("name", ["bezier", "spline"])
def test_length_fraction_and_point_on_curved_edges(files: dict[str, Path], tmp_path: Path,
                                                   monkeypatch: pytest.MonkeyPatch, name: str) -> None:  # fmt: skip
    curve = {"bezier": BEZIER, "spline": SPLINE}[name]
    total, bound = curve.length(with_bound=True)
    by_fraction, plot = trim_and_plot(monkeypatch, tmp_path, files[name], 0, 0.25, 0.5, "fraction")
    assert_same_piece(by_fraction, plot)
    monkeypatch.undo()
    by_length, plot = trim_and_plot(monkeypatch, tmp_path, files[name], 0, 0.25 * total, 0.5 * total, "length")
    assert_same_piece(by_length, plot)
    monkeypatch.undo()
    assert ulps(ends(by_length), ends(by_fraction)) <= CLOSE_ULPS
    piece_length, piece_bound = by_fraction.length(with_bound=True)
    assert abs(piece_length - 0.25 * total) <= piece_bound + 0.75 * bound + 4 * math.ulp(total)
    low, high = curve.domain if isinstance(curve, polarcad.BSplineCurve) else (0.0, 1.0)
    inner = curve.evaluate(np.array([low + 0.3 * (high - low), low + 0.6 * (high - low)]))
    by_point, plot = trim_and_plot(monkeypatch, tmp_path, files[name], 0, tuple(inner[0]), tuple(inner[1]), "point")
    assert_same_piece(by_point, plot)
    assert ulps(ends(by_point), inner) <= CLOSE_ULPS


# --------------------------------------------------------------------------------------------- out of range


def command_result(capsys: pytest.CaptureFixture[str], *arguments: str) -> tuple[int, str]:
    """The exit code of ``polarcad ARGUMENTS`` and its error line (exactly one, no traceback)."""
    capsys.readouterr()
    code = cli.main(list(arguments))
    error = capsys.readouterr().err.strip().splitlines()
    assert code == 0 or (len(error) == 1 and "Traceback" not in error[0]), error
    return code, error[0] if error else ""


OUTSIDE = [
    ("parameter", "25", "40", "end 40.0 lies outside the edge's range [0.0, 30.0] (by='parameter'"),
    ("normalized", "0.5", "1.5", "end 1.5 lies outside the edge's range [0.0, 1.0] (by='normalized'"),
    ("length", "20", "40", "end 40.0 lies outside the edge's range [0.0, 30.0] (by='length'"),
    ("fraction", "0.5", "1.5", "end 1.5 lies outside the edge's range [0.0, 1.0] (by='fraction'"),
    ("point", "20,0,0", "40,0,0", "(40.0, 0.0, 0.0)"),
]


@pytest.mark.parametrize(("by", "start", "end", "named"), OUTSIDE)
def test_out_of_range_exits_2_naming_the_range_for_every_convention(
    files: dict[str, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str], by: str, start: str, end: str, named: str
) -> None:
    for command, output in (("trim", tmp_path / "never.step"), ("plot", tmp_path / "never.png")):
        code, error = command_result(
            capsys, command, str(files["line"]), "--edge", "0", "--from", start, "--to", end, "--by", by, "-o", str(output)
        )
        assert code == 2 and error.startswith("polarcad: error: ") and "edge 0" in error, error
        assert named in error and (by == "point" or "range" in error), error
        assert not output.exists()


def test_the_issues_arc_exits_2_and_extrapolates_on_request(files: dict[str, Path], tmp_path: Path,
                                                           capsys: pytest.CaptureFixture[str],
                                                           monkeypatch: pytest.MonkeyPatch) -> None:  # fmt: skip
    """The issue's case: an arc spanning [0.52, 3.49], --from 4 --to 6, wrote a file and exited 0."""
    output = tmp_path / "never.step"
    code, error = command_result(capsys, "trim", str(files["arc"]), "--edge", "0", "--from", "4", "--to", "6", "-o", str(output))
    assert code == 2 and "0.52" in error and "3.49" in error and "extrapolate" in error, error
    assert not output.exists()
    written, plot = trim_and_plot(monkeypatch, tmp_path, files["arc"], 0, 4.0, 6.0, "parameter", "--extrapolate")
    assert_same_piece(written, plot)
    assert ulps(ends(written), [arc_point(4.0), arc_point(6.0)]) <= CLOSE_ULPS


@pytest.mark.parametrize(("by", "start", "end", "x_start", "x_end"), [
    ("parameter", 25.0, 40.0, 25.0, 40.0),
    ("normalized", 0.5, 1.5, 15.0, 45.0),
    ("length", 20.0, 40.0, 20.0, 40.0),
    ("fraction", -0.5, 0.5, -15.0, 15.0),
])  # fmt: skip
def test_extrapolate_lets_the_piece_leave_the_edge(files: dict[str, Path], tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                  by: str, start: float, end: float, x_start: float, x_end: float) -> None:  # fmt: skip
    written, plot = trim_and_plot(monkeypatch, tmp_path, files["line"], 0, start, end, by, "--extrapolate")
    assert_same_piece(written, plot)
    assert ulps(ends(written), [[x_start, 0.0, 0.0], [x_end, 0.0, 0.0]], 64.0) <= CLOSE_ULPS


def test_extrapolate_by_length_or_fraction_extends_lines_and_circles_only(files: dict[str, Path], tmp_path: Path,
                                                                         capsys: pytest.CaptureFixture[str],
                                                                         monkeypatch: pytest.MonkeyPatch) -> None:  # fmt: skip
    """polarcad measures no arc length past a Bezier curve's or B-spline's ends: there --extrapolate takes parameters only."""
    for name in ("bezier", "spline"):
        code, error = command_result(capsys, "trim", str(files[name]), "--edge", "0", "--from", "0.5", "--to", "1.5", "--by",
                                     "fraction", "--extrapolate", "-o", str(tmp_path / "never.step"))  # fmt: skip
        assert code == 2 and "only by='parameter' or by='normalized'" in error, error
    written, plot = trim_and_plot(monkeypatch, tmp_path, files["arc"], 0, -0.25, 0.5, "fraction", "--extrapolate")
    assert_same_piece(written, plot)
    span = ARC[1] - ARC[0]
    assert ulps(ends(written), [arc_point(ARC[0] - 0.25 * span), arc_point(ARC[0] + 0.5 * span)]) <= CLOSE_ULPS


def test_a_bezier_edge_no_longer_extrapolates_silently(files: dict[str, Path], tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str],
                                                      monkeypatch: pytest.MonkeyPatch) -> None:  # fmt: skip
    """STEP's Bezier (one B-spline span on [0, 1]) is cut by its polar form: now within the edge's range only."""
    code, error = command_result(capsys, "trim", str(files["bezier"]), "--edge", "0", "--from", "0.5", "--to", "3", "-o",
                                 str(tmp_path / "never.step"))  # fmt: skip
    assert code == 2 and "range" in error and "edge 0" in error, error
    written, plot = trim_and_plot(monkeypatch, tmp_path, files["bezier"], 0, 0.5, 3.0, "parameter", "--extrapolate")
    assert_same_piece(written, plot)
    assert written.points.tobytes() == BEZIER.segment(0.5, 3.0).points.tobytes()


# --------------------------------------------------------------------------------------------- the command line's values


@pytest.mark.parametrize("spelling", ["separate", "joined"])
def test_negative_values_are_values_in_both_spellings(files: dict[str, Path], tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str], spelling: str) -> None:  # fmt: skip
    """A line on [-10, 20]: --from -5 (or --from=-5) is a value, so is -1e308 (out of range: exit 2 naming it)."""

    def values(start: str, end: str) -> list[str]:
        return ["--from", start, "--to", end] if spelling == "separate" else [f"--from={start}", f"--to={end}"]

    output = tmp_path / "piece.step"
    source = str(files["offset"])
    cases = (("-5", "10", "parameter", -5.0), ("-5,0,0", "10,0,0", "point", -5.0), ("-7.5e0", "1e1", "parameter", -7.5))
    for start, end, by, x_start in cases:
        code, error = command_result(capsys, "trim", source, "--edge", "0", *values(start, end), "--by", by, "-o", str(output))
        assert code == 0, error
        (piece,) = polarcad.import_step(output)
        assert ulps(ends(piece)[:, 0], [x_start, 10.0]) <= CLOSE_ULPS
    code, error = command_result(capsys, "trim", source, "--edge", "0", *values("-1e308", "10"), "-o", str(output))
    assert code == 2 and "range" in error and "-1e+308" in error, error
    code, error = command_result(capsys, "plot", source, *values("-1e308", "10"), "-o", str(tmp_path / "x.png"))
    assert code == 2 and "range" in error, error


def test_bad_values_and_choices_are_one_line_errors(files: dict[str, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    source, output = str(files["line"]), str(tmp_path / "never.step")
    assert cli.main(["trim", source, "--edge", "0", "--from", "abc", "--to", "1", "-o", output]) == 2
    assert "expected a number or a point x,y,z, got 'abc'" in capsys.readouterr().err
    assert cli.main(["trim", source, "--edge", "0", "--from", "1,2,3,4", "--to", "1", "-o", output]) == 2
    assert "2 or 3 coordinates" in capsys.readouterr().err
    assert cli.main(["trim", source, "--edge", "0", "--from", "1", "--to", "2", "--by", "angle", "-o", output]) == 2
    assert "invalid choice: 'angle'" in capsys.readouterr().err
    code, error = command_result(capsys, "plot", source, "--by", "fraction", "-o", str(tmp_path / "x.png"))
    assert code == 2 and "expected a piece (--from/--to) with them" in error, error
    code, error = command_result(capsys, "plot", source, "--from", "1", "-o", str(tmp_path / "x.png"))
    assert code == 2 and "both --from and --to" in error, error
    assert not Path(output).exists() and not (tmp_path / "x.png").exists()


def test_help_says_what_each_convention_means(capsys: pytest.CaptureFixture[str]) -> None:
    for command in ("trim", "plot"):
        assert cli.main([command, "--help"]) == 0
        text = capsys.readouterr().out
        for name in BY:
            assert f"\n  {name} " in text, (command, name)
        assert "--extrapolate" in text and "--from=-1e308" in text


# --------------------------------------------------------------------------------------------- real files


def corpus_cases() -> list[tuple[str, int]]:
    """(file, edge): an arc and a line of a CATIA file, a closed rational B-spline and a Bezier line of an I-DEAS one."""
    return [("catia5_sg1.stp", 0), ("catia5_sg1.stp", 1), ("ideas_dm1.stp", 0), ("ideas_dm1.stp", 1)]


@pytest.mark.skipif(not CORPUS.is_dir(), reason="the shared corpus (../shared/corpus next to the clone) is absent")
@pytest.mark.parametrize(("name", "edge"), corpus_cases())
@pytest.mark.parametrize("by", BY)
def test_corpus_edges_trim_and_plot_agree(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, name: str, edge: int, by: str) -> None:
    from polarcad.tools.edges import list_edges

    source = CORPUS / name
    row = list_edges(source).edges[edge]
    first, last = row.range
    curve = polarcad.import_step(source)[edge]
    low, high = curve.domain if isinstance(curve, polarcad.BSplineCurve) else (0.0, 1.0)
    assert row.length is not None
    start, end = {
        "parameter": (first + 0.2 * (last - first), first + 0.7 * (last - first)),
        "normalized": (0.2, 0.7),
        "length": (0.2 * row.length, 0.7 * row.length),
        "fraction": (0.7, 0.2),
        "point": tuple(tuple(point) for point in curve.evaluate(np.array([low + 0.2 * (high - low), low + 0.7 * (high - low)]))),
    }[by]
    written, plot = trim_and_plot(monkeypatch, tmp_path, source, edge, start, end, by)
    assert_same_piece(written, plot)
    assert plot.curve is not None and plot.curve.points.tobytes() == curve.points.tobytes()  # the edge as import_step lists it
