"""``polarcad verify`` (issue 15): its parser, exit codes 0 / 1 / 2, the text and the JSON certificate."""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.tools import cli
from polarcad.tools.verify import add_verify_command


def _parse(*argv: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="polarcad")
    add_verify_command(parser.add_subparsers(dest="command", required=True))
    return parser.parse_args(["verify", *argv])


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("verify")
    curve = polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 2.0 / 3.0, 0.1], [2.0, 0.0, 0.0]], [1.0, 0.7, 1.0])
    good = polarcad.export_step(curve, folder / "good.step")
    altered = folder / "altered.step"
    altered.write_text(good.read_text().replace("0.6666666666666666", repr(math.nextafter(2.0 / 3.0, 1.0))))
    return {"good": good, "altered": altered, "missing": folder / "missing.step"}


def test_the_parser_takes_one_or_two_files_and_the_options() -> None:
    arguments = _parse("a.step", "b.step", "--json", "out.json", "--timeout", "7.5")
    assert (arguments.command, arguments.source, arguments.written, arguments.json, arguments.timeout) == (
        "verify", "a.step", "b.step", "out.json", 7.5
    )
    assert _parse("a.step").written is None and _parse("a.step").json is None
    with pytest.raises(SystemExit):
        _parse()


def test_certified_is_exit_0_with_the_certificate(files: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["verify", str(files["good"])]) == 0
    out = capsys.readouterr().out
    assert out.startswith("certified: polarcad's rewrite of ") and "curves: 1 of 1 bit for bit" in out


def test_not_certified_is_exit_1_naming_what_differs(files: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["verify", str(files["good"]), str(files["altered"])]) == 1
    out = capsys.readouterr().out
    assert out.startswith("NOT certified:") and "1 differ (largest 0.25 ulps, poles of edge 0 (bspline))" in out


def test_unreadable_is_exit_2_one_line_on_stderr(files: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["verify", str(files["missing"])]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.startswith("polarcad: error: no STEP file at ") and "missing.step" in captured.err
    assert cli.main(["verify", str(files["good"]), str(files["missing"])]) == 2


def test_json_to_stdout_is_the_json_alone(files: dict[str, Path], capsys: pytest.CaptureFixture[str]) -> None:
    assert cli.main(["verify", str(files["good"]), str(files["altered"]), "--json", "-"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data["ok"] is False and data["geometry"]["curves"]["differ"] == 1 and data["geometry"]["curves"]["quantity"] == "poles"


def test_json_to_a_file_and_the_text_on_stdout(files: dict[str, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    target = tmp_path / "certificate.json"
    assert cli.main(["verify", str(files["good"]), "--json", str(target)]) == 0
    assert capsys.readouterr().out.startswith("certified:")
    data = json.loads(target.read_text())
    assert data["ok"] is True and data["exact"] is True and data["topology"]["counts"]["edges"] == 1
    assert cli.main(["verify", str(files["good"]), "--json", str(tmp_path)]) == 2  # a folder: refused before any reading
    assert "polarcad: error:" in capsys.readouterr().err
