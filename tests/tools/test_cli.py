"""The ``polarcad`` command through its real entry point (``python -m polarcad``), on real files."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

pytest.importorskip("OCP")

import polarcad
from tests.occt import step_support as support

ROOT = Path(__file__).resolve().parents[2]


def polarcad_command(*arguments: str | Path, timeout: float = 180) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "polarcad", *map(str, arguments)],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=timeout,
        check=False,
        stdin=subprocess.DEVNULL,
    )


def one_error_line(result: subprocess.CompletedProcess[str]) -> str:
    """The error output is one line, without a traceback."""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in result.stderr, result.stderr
    return lines[0]


@pytest.fixture(scope="module")
def files(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    folder = tmp_path_factory.mktemp("cli")
    curves = support.wiggly_curves()
    good = polarcad.export_step(curves, folder / "good.step")
    lossy = support.default_writer(
        support.compound([polarcad.to_topods_edge(c) for c in curves]), folder / "lossy.step"
    )
    truncated = folder / "truncated.step"
    truncated.write_bytes(good.read_bytes()[:2000])
    garbage = folder / "garbage.step"
    garbage.write_bytes(b"\x00\x01 not a step file at all \xff" * 50)
    return {"good": good, "lossy": lossy, "truncated": truncated, "garbage": garbage, "folder": folder}


def test_help_lists_the_commands() -> None:
    result = polarcad_command("--help")
    assert result.returncode == 0
    for command in ("demo", "trim", "bezierize", "validate"):
        assert command in result.stdout


def test_validate_a_clean_file_exits_0_and_is_quiet_on_a_pipe(files: dict[str, Path]) -> None:
    result = polarcad_command("validate", files["good"])
    assert result.returncode == 0, result.stderr
    assert result.stdout.rstrip().endswith("verdict: clean")
    assert result.stderr == ""  # no progress bar when stderr is not a terminal


def test_validate_a_lossy_file_warns_exits_0_and_with_strict_1_and_writes_json(files: dict[str, Path]) -> None:
    report = files["folder"] / "report.json"
    # OCCT's default writer keeps 12 decimals: lossy only for a tolerance finer than its own 1e-7
    result = polarcad_command("validate", files["lossy"], "--tolerance", "1e-14", "--json", report)
    assert result.returncode == 0, result.stderr
    assert "warning [lossy-reals]" in result.stdout and "verdict: warning (0 errors, 1 warning, 0 info; exit 0)" in result.stdout
    data = json.loads(report.read_text())
    assert (data["verdict"], data["exit_code"], data["counts"]) == ("warning", 0, {"error": 0, "warning": 1, "info": 0})
    assert [(finding["check"], finding["severity"]) for finding in data["findings"]] == [("lossy-reals", "warning")]
    assert len(data["edges"]) == 3
    strict = polarcad_command("validate", files["lossy"], "--tolerance", "1e-14", "--strict")
    assert strict.returncode == 1 and "exit 1)" in strict.stdout
    assert polarcad_command("validate", files["lossy"]).returncode == 0  # its own tolerance: not lossy, clean


def test_validate_select_ignore_and_angle(files: dict[str, Path]) -> None:
    result = polarcad_command("validate", files["lossy"], "--tolerance", "1e-14", "--strict", "--ignore", "lossy-reals")
    assert result.returncode == 0 and result.stdout.rstrip().endswith("verdict: clean")
    result = polarcad_command("validate", files["lossy"], "--tolerance", "1e-14", "--strict", "--select", "c0-gap,g1-gap")
    assert result.returncode == 0, result.stdout
    result = polarcad_command("validate", files["good"], "--select", "c0-gap,kinks")
    assert result.returncode == 2
    line = one_error_line(result)
    assert "expected check names among non-finite, weights" in line and "got kinks" in line
    assert polarcad_command("validate", files["good"], "--angle", "1e-3").returncode == 0
    assert polarcad_command("validate", files["good"], "--angle", "-1").returncode == 2


@pytest.mark.parametrize(
    ("name", "message"),
    [("missing", "does not exist"), ("garbage", "is not a STEP file"), ("truncated", "is truncated or incomplete")],
)
def test_validate_an_unreadable_file_exits_2_with_one_line(files: dict[str, Path], name: str, message: str) -> None:
    path = files.get(name, files["folder"] / "missing.step")
    result = polarcad_command("validate", path)
    assert result.returncode == 2
    line = one_error_line(result)
    assert line.startswith("polarcad: error: ") and str(path) in line and message in line


def test_debug_shows_the_traceback(files: dict[str, Path]) -> None:
    result = polarcad_command("validate", files["garbage"], "--debug")
    assert result.returncode == 2 and "Traceback" in result.stderr and "StepError" in result.stderr  # 2, not 1 (findings)
    assert result.stderr.strip().splitlines()[-1].startswith("polarcad: error: ")


def test_trim_writes_the_exact_piece(files: dict[str, Path]) -> None:
    output = files["folder"] / "piece.step"
    result = polarcad_command("trim", files["good"], "--edge", "2", "--from", "0.25", "--to", "1.9", "-o", output)
    assert result.returncode == 0, result.stderr
    assert "wrote" in result.stdout and "rational degree-3 B-spline" in result.stdout
    (piece,) = polarcad.import_step(output)
    reference = support.wiggly_curves()[2].trim(0.25, 1.9)
    assert piece.points.tobytes() == reference.points.tobytes()
    assert piece.weights.tobytes() == reference.weights.tobytes() and piece.knots.tobytes() == reference.knots.tobytes()


def test_trim_errors_are_one_line(files: dict[str, Path]) -> None:
    output = files["folder"] / "never.step"
    result = polarcad_command("trim", files["good"], "--edge", "7", "--from", "0", "--to", "1", "-o", output)
    assert result.returncode == 2
    assert "expected an edge number from 0 to 2" in one_error_line(result)
    result = polarcad_command("trim", files["good"], "--edge", "0", "--from", "nan", "--to", "1", "-o", output)
    assert result.returncode == 2 and "finite" in one_error_line(result)
    assert not output.exists()
    result = polarcad_command("trim", files["good"], "--edge", "0")  # argparse: usage, then one error line
    assert result.returncode == 2 and "required" in result.stderr and "Traceback" not in result.stderr


def test_trim_takes_negative_values_through_the_script(files: dict[str, Path]) -> None:
    """``--from -1e308`` is a value in the real entry point too (argv from sys.argv): out of range, exit 2 naming it."""
    output = files["folder"] / "never.step"
    result = polarcad_command("trim", files["good"], "--edge", "2", "--from", "-1e308", "--to", "1.9", "-o", output)
    assert result.returncode == 2 and "edge 2: start -1e+308 lies outside the edge's range [0.1, 2.3]" in one_error_line(result)
    result = polarcad_command("trim", files["good"], "--edge", "2", "--from", "0.25", "--to", "-1,2,3", "--by", "parameter", "-o", output)
    assert result.returncode == 2 and "(-1.0, 2.0, 3.0)" in one_error_line(result)  # a point: not on the edge
    assert not output.exists()


def test_bezierize_writes_exact_pieces(files: dict[str, Path]) -> None:
    output = files["folder"] / "pieces.step"
    result = polarcad_command("bezierize", files["good"], "-o", output)
    assert result.returncode == 0, result.stderr
    bezier, rational, spline = support.wiggly_curves()
    expected = [bezier, rational, *spline.bezier_pieces()]
    assert f"{len(expected)} exact Bezier pieces" in result.stdout
    back = polarcad.import_step(output)
    assert all(isinstance(curve, polarcad.BezierCurve) for curve in back)
    for curve, reference in zip(back, expected, strict=True):
        assert curve.points.tobytes() == reference.points.tobytes()
    result = polarcad_command("validate", output)  # exact joins: clean, G1 where the spline was
    assert result.returncode == 0, result.stdout


def test_the_installed_script_runs() -> None:
    script = Path(sys.executable).with_name("polarcad")
    if not script.exists():
        pytest.skip(f"no installed polarcad script beside {sys.executable}")
    result = subprocess.run([str(script), "--help"], capture_output=True, text=True, check=False, timeout=60)
    assert result.returncode == 0 and "validate" in result.stdout


def test_plot_command_writes_png_and_svg(tmp_path) -> None:
    pytest.importorskip("matplotlib")
    import polarcad

    step = tmp_path / "curves.step"
    polarcad.export_step(
        [polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]]),
         polarcad.BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], [0, 0, 0, 0.5, 1, 1, 1])],
        step,
    )

    def plot(*arguments: str) -> subprocess.CompletedProcess:
        command = [sys.executable, "-m", "polarcad", "plot", str(step), *arguments]
        return subprocess.run(command, capture_output=True, text=True, check=False)

    assert plot("-o", str(tmp_path / "piece.png"), "--from", "0.2", "--to", "0.7").returncode == 0
    assert (tmp_path / "piece.png").read_bytes()[:4] == b"\x89PNG"
    assert plot("-o", str(tmp_path / "nli.svg"), "--nli", "0.3").returncode == 0
    assert "<svg" in (tmp_path / "nli.svg").read_text()
    assert plot("-o", str(tmp_path / "spline.svg"), "--edge", "1", "--from", "0.1", "--to", "0.9").returncode == 0
    assert plot("-o", str(tmp_path / "deviation.png"), "--deviation").returncode == 0
    refused = plot("-o", str(tmp_path / "x.png"), "--edge", "1", "--nli", "0.5")
    assert refused.returncode == 2 and "NLI triangle is drawn for a Bezier edge" in refused.stderr and "Traceback" not in refused.stderr
    wrong = plot("-o", str(tmp_path / "x.jpg"))
    assert wrong.returncode == 2 and "expected a .png or .svg path" in wrong.stderr
    for contradiction, named in [
        (["--deviation", "--edge", "1"], "got an edge (--edge)"),
        (["--deviation", "--from", "0.1", "--to", "0.2", "--nli", "0.5"], "got a piece (--from/--to) and an NLI parameter (--nli)"),
        (["--nli", "0.5", "--from", "0.1", "--to", "0.2"], "expected no piece (--from/--to) with it, got [0.1, 0.2]"),
    ]:
        result = plot("-o", str(tmp_path / "never.png"), *contradiction)
        assert result.returncode == 2 and named in result.stderr and "Traceback" not in result.stderr, result.stderr
    assert not (tmp_path / "never.png").exists()


def test_version_names_polarcad_and_the_packages_it_runs_on() -> None:
    result = polarcad_command("--version")
    assert result.returncode == 0, result.stderr
    line = result.stdout.strip()
    assert "\n" not in line and line.startswith(f"polarcad {polarcad.__version__} (Python ")
    assert "numpy " in line and ("build123d " in line or "cadquery " in line)


@pytest.mark.parametrize("command", [["plot", "-o", "never.png"], ["trim", "--edge", "0", "--from", "0", "--to", "1", "-o", "never.step"],
                                     ["bezierize", "-o", "never.step"], ["validate"]])  # fmt: skip
def test_every_command_takes_debug_after_its_name(files: dict[str, Path], command: list[str]) -> None:
    missing = files["folder"] / "missing.step"
    name, *options = command
    quiet = polarcad_command(name, missing, *options)
    assert quiet.returncode == 2 and "Traceback" not in quiet.stderr
    loud = polarcad_command(name, missing, *options, "--debug")
    assert loud.returncode == 2 and "Traceback" in loud.stderr and "StepError" in loud.stderr  # the same code as without


def test_demo_takes_debug_after_its_name() -> None:
    result = polarcad_command("demo", "--examples-only", "--debug")
    assert result.returncode == 0 and result.stdout.startswith("power form: degree 2"), result.stderr


@pytest.mark.parametrize(
    ("raised", "code", "message"),
    [(RuntimeError("boom"), 3, "polarcad: internal error: RuntimeError: boom (run with --debug for the traceback)"),
     (KeyboardInterrupt(), 130, "polarcad: interrupted")],
)  # fmt: skip
def test_internal_errors_exit_3_and_interrupts_130(
    files: dict[str, Path], monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str],
    raised: BaseException, code: int, message: str,
) -> None:  # fmt: skip
    from polarcad.tools import cli, validate

    def failing(*arguments: object, **options: object) -> None:
        raise raised

    monkeypatch.setattr(validate, "validate_step", failing)
    assert cli.main(["validate", str(files["good"])]) == code
    assert capsys.readouterr().err.strip() == message
    assert cli.main(["validate", str(files["good"]), "--debug"]) == code  # the same code, with the traceback first
    loud = capsys.readouterr().err
    assert loud.startswith("Traceback") and loud.strip().splitlines()[-1] == message.replace(" (run with --debug for the traceback)", "")


def test_quiet_prints_only_findings_and_verbose_the_time_of_each_step(files: dict[str, Path]) -> None:
    clean = polarcad_command("validate", files["good"], "-q")
    assert clean.returncode == 0 and clean.stdout == "" and clean.stderr == ""
    lossy = polarcad_command("-q", "validate", files["lossy"], "--tolerance", "1e-14")
    lines = lossy.stdout.splitlines()
    assert lossy.returncode == 0 and lines[0] == str(files["lossy"]) and "warning [lossy-reals]" in lines[1]
    assert "read by OCCT" not in lossy.stdout and lines[-1].startswith("verdict: warning")
    output = files["folder"] / "quiet-piece.step"
    trimmed = polarcad_command("trim", files["good"], "--edge", "2", "--from", "0.25", "--to", "1.9", "-o", output, "--quiet")
    assert trimmed.returncode == 0 and trimmed.stdout == "" and output.exists()
    verbose = polarcad_command("validate", files["good"], "--verbose")
    assert verbose.returncode == 0 and "verdict: clean" in verbose.stdout
    assert re.fullmatch(rf"validating {re.escape(files['good'].name)}: \d+\.\d\d s\n", verbose.stderr), verbose.stderr
    both = polarcad_command("-q", "validate", files["good"], "-v")
    assert both.returncode == 2 and "not allowed with argument -q/--quiet" in both.stderr
