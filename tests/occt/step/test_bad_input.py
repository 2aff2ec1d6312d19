"""Bad input to the STEP reader and its child processes (issue 14): each test names the root cause it guards.

STEP mutants are made here from files polarcad writes and from files build123d or CadQuery write (whichever
stack runs the suite); Hypothesis draws the values with :func:`tests.hypothesis_settings.fuzz_settings`
(a few derandomized examples in ``make test``, ``$POLARCAD_FUZZ_EXAMPLES`` random ones in ``make fuzz``).
"""

from __future__ import annotations

import math
import os
import re
import signal
import subprocess
import sys
import textwrap
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

pytest.importorskip("OCP")

import polarcad
from polarcad.occt.step import read, worker
from polarcad.tools import workflows
from tests.hypothesis_settings import fuzz_settings


@pytest.fixture(autouse=True)
def fresh_reader() -> Iterator[None]:
    yield
    worker.keep_reader(True)


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("bad-input")


@pytest.fixture(scope="module")
def line_file(folder: Path) -> Path:
    return polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 2.0, 3.0]]), folder / "line.step")


def running(pid: int) -> bool:
    """True while ``pid`` runs (a zombie, or no such process, is not running)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state not in ("Z", "X")


# --------------------------------------------------------------------------------------------- R12 time limits

BAD_TIMEOUTS = st.one_of(
    st.floats(min_value=read.MAX_TIMEOUT, exclude_min=True, allow_infinity=True, allow_nan=False),
    st.floats(max_value=0.0, allow_nan=False),
    st.just(math.nan),
    st.integers(min_value=10**6 + 1, max_value=10**400),
    st.sampled_from(["10", True, [1.0]]),  # None is the default (polarcad.import_step: STEP_TIMEOUT)
)


@fuzz_settings(default=20)
@given(timeout=BAD_TIMEOUTS)
def test_r12_a_timeout_out_of_range_is_refused_up_front(timeout: object, line_file: Path, folder: Path) -> None:
    """R12: import_step(timeout=1e300) raised subprocess's OverflowError; every reader and bezierize check it first."""
    for call in (
        lambda: polarcad.import_step(line_file, timeout=timeout),  # type: ignore[arg-type]
        lambda: read.read_step_records(line_file, timeout=timeout),  # type: ignore[arg-type]
        lambda: workflows.bezierize_step(line_file, folder / "out.step", timeout=timeout),  # type: ignore[arg-type]
    ):
        with pytest.raises(polarcad.InvalidParameterError, match=r"timeout must be a positive number of seconds at most 1e\+06"):
            call()


def test_r12_the_largest_timeout_is_taken(line_file: Path) -> None:
    """R12: the stated maximum itself is a valid time limit."""
    assert len(polarcad.import_step(line_file, timeout=read.MAX_TIMEOUT)) == 1


# --------------------------------------------------------------------------------------------- R29 no child


def test_r29_a_child_that_cannot_be_started_is_a_step_error(tmp_path: Path, line_file: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """R29: a Python that cannot be executed (PermissionError) was exit 3 'internal error'; now a StepError naming it."""
    python = tmp_path / "python"
    python.write_text("not a program\n")
    python.chmod(0o600)
    worker.close_reader()
    monkeypatch.setattr(sys, "executable", str(python))
    with pytest.raises(polarcad.StepError, match=r"cannot start OCCT's reader .*(Permission denied|Exec format)"):
        polarcad.import_step(line_file)
    with pytest.raises(polarcad.StepError, match=r"cannot read .*cannot start OCCT's reader"):
        workflows.bezierize_step(line_file, tmp_path / "out.step")  # its check of the file runs the reader first
    with pytest.raises(polarcad.StepError, match=r"cannot start bezierize's child process .*(Permission denied|Exec format)"):
        workflows._run_rebuild(line_file, tmp_path / "out.step", 10.0)
    monkeypatch.undo()
    worker.close_reader()


def test_r29_a_working_folder_that_is_gone_does_not_stop_the_reader(
    tmp_path: Path, line_file: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """R29: the child's environment read os.getcwd(), which fails when the working folder was removed."""
    gone = tmp_path / "gone"
    gone.mkdir()
    worker.close_reader()
    monkeypatch.chdir(gone)
    gone.rmdir()
    assert os.path.isabs(line_file)
    assert len(polarcad.import_step(line_file)) == 1
    monkeypatch.undo()
    worker.close_reader()


# --------------------------------------------------------------------------------------------- R30 the child dies with its parent

_PARENT = textwrap.dedent(
    """
    import sys, threading, time
    from pathlib import Path
    from polarcad.occt.step import worker
    threading.Thread(target=lambda: worker.ask(Path("nap.step"), ("sleep", 60.0), 120.0), daemon=True).start()
    while worker._worker is None or worker._worker.process.poll() is not None:
        time.sleep(0.01)
    print(worker._worker.process.pid, flush=True)
    time.sleep(60)
    """
)


@pytest.mark.parametrize("how", [signal.SIGKILL, signal.SIGTERM, signal.SIGHUP])
def test_r30_the_reader_child_dies_with_its_parent(how: int, tmp_path: Path) -> None:
    """R30: after SIGTERM/SIGKILL of the parent the reader child ran on; now it is gone within a second, no temporary left."""
    private = tmp_path / "tmp"
    private.mkdir()
    environment = {**worker.environment(), "TMPDIR": str(private)}
    with subprocess.Popen([sys.executable, "-c", _PARENT], stdout=subprocess.PIPE, env=environment) as parent:
        assert parent.stdout is not None
        child = int(parent.stdout.readline())
        time.sleep(0.3)  # the worker is inside its request (started by a thread that is not the main one)
        assert running(child)
        parent.send_signal(how)
        parent.wait(timeout=10)
        deadline = time.monotonic() + 1.0
        while running(child) and time.monotonic() < deadline:
            time.sleep(0.02)
        assert not running(child), f"the reader child {child} still runs 1 s after its parent got signal {how}"
    assert list(private.iterdir()) == []


def test_r30_the_reader_child_has_a_time_limit_of_its_own() -> None:
    """R30: the time limit lived in the parent only; the worker now stops itself 1 s past a request's limit."""
    with subprocess.Popen(worker.command(), stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=worker.environment()) as child:
        assert child.stdin is not None
        start = time.monotonic()
        worker.write_message(child.stdin, ("timed", 0.2, ("sleep", 60.0)))
        code = child.wait(timeout=30)
        assert code == -signal.SIGALRM
        assert time.monotonic() - start < 20  # 1.2 s after the request, plus the start of Python and OCP
        child.stdin.close()


def test_r30_the_bezierize_child_is_tied_to_its_parent() -> None:
    """R30: bezierize's child (``workflows._run_rebuild``) runs tied: it dies with its parent and has its own limit."""
    script = "import time; time.sleep(60)"
    command = worker.tied_command("runpy", 0.2, [])  # the command's shape: run_tied(module, seconds)
    assert command[:3] == [sys.executable, "-P", "-c"] and "run_tied('runpy', 0.2)" in command[3]
    tied = [sys.executable, "-c", f"from polarcad.occt.step.worker import tie_to_parent; tie_to_parent(seconds=0.2); {script}"]
    start = time.monotonic()
    assert subprocess.run(tied, env=worker.environment(), timeout=30).returncode == -signal.SIGALRM
    assert time.monotonic() - start < 10


# --------------------------------------------------------------------------------------------- seeds and mutants

SEED_CURVES = [
    polarcad.BezierCurve([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [3.0, 1.0, 5.0]]),
    polarcad.BSplineCurve([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [3.0, 2.0, 0.0], [4.0, 0.0, 0.0]], [0, 0, 0, 0.5, 1, 1, 1]),
    polarcad.BezierCurve([[5.0, 0.0, 0.0], [6.0, 2.0, 0.0]], [1.0, 2.0]),
    polarcad.BezierCurve([[0.0, 0.0, 1.0], [1.0, 2.0, 1.0], [3.0, 1.0, 1.0], [4.0, 4.0, 4.0]]),
]


def framework_text(folder: Path) -> bytes:
    """A STEP file written by the stack's framework (build123d or CadQuery): a box, its faces and edges."""
    path = folder / "framework.step"
    try:
        import build123d

        build123d.export_step(build123d.Box(1.0, 2.0, 3.0), str(path))
    except ImportError:
        import cadquery

        cadquery.exporters.export(cadquery.Workplane().box(1.0, 2.0, 3.0), str(path))
    return path.read_bytes()


@pytest.fixture(scope="module")
def seeds(folder: Path) -> dict[str, bytes]:
    return {"polarcad": polarcad.export_step(SEED_CURVES, folder / "seed.step").read_bytes(), "framework": framework_text(folder)}


def point_reals(text: bytes) -> list[tuple[int, int]]:
    """The spans of the REAL tokens of the file's CARTESIAN_POINTs."""
    found = []
    for point in re.finditer(rb"CARTESIAN_POINT\s*\(\s*'[^']*'\s*,\s*\(([^)]*)\)", text):
        offset = point.start(1)
        found += [(offset + real.start(), offset + real.end()) for real in re.finditer(rb"[+-]?\d+\.\d*(?:E[+-]?\d+)?", point.group(1))]
    return found


def with_token(text: bytes, index: int, token: bytes) -> bytes:
    """``text`` with its ``index``-th coordinate (modulo their number) replaced by ``token``."""
    reals = point_reals(text)
    start, end = reals[index % len(reals)]
    return text[:start] + token + text[end:]


def counted(path: Path) -> int | None:
    """The curves import_step returns, or None when it refuses the file with a PolarcadError."""
    try:
        return len(polarcad.import_step(path))
    except polarcad.PolarcadError:
        return None


# --------------------------------------------------------------------------------------------- R22 invalid REAL tokens

DIGITS = st.integers(min_value=0, max_value=999).map(str)
INVALID_REALS = st.one_of(
    st.sampled_from(["E5", ".5", "-INF", "INF", "NAN", "+NAN", "1..2", "1E5", "1.E", "1.5.2", "-.5", "1.E+", "0x10"]),
    st.builds(lambda d: f".{d}", DIGITS),
    st.builds(lambda a, b: f"{a}..{b}", DIGITS, DIGITS),
    st.builds(lambda a, b: f"{a}E{b}", DIGITS, DIGITS),
    st.builds(lambda a, b: f"{a}.{b}.{a}", DIGITS, DIGITS),
    st.builds(lambda s, d: f"{s}E{d}", st.sampled_from(["", "+", "-"]), DIGITS),
)


@fuzz_settings(default=8)
@given(token=INVALID_REALS, index=st.integers(min_value=0, max_value=10**6), seed=st.sampled_from(["polarcad", "framework"]))
def test_r22_an_invalid_real_token_is_refused_naming_line_and_token(
    token: str, index: int, seed: str, seeds: dict[str, bytes], tmp_path_factory: pytest.TempPathFactory
) -> None:
    """R22: OCCT's lexer read ``.5``, ``1..2``, ``E5``, ``INF`` as other numbers; import_step refuses, naming line and token."""
    text = with_token(seeds[seed], index, token.encode())
    path = tmp_path_factory.mktemp("r22") / "mutant.step"
    path.write_bytes(text)
    with pytest.raises(polarcad.StepError, match=r"is not valid ISO 10303-21: .*got line \d+: '") as raised:
        polarcad.import_step(path)
    found = re.search(r"got line (\d+): '([^']*)'", str(raised.value))
    assert found is not None and found.group(2) == token
    assert token.encode() in text.split(b"\n")[int(found.group(1)) - 1]
    from polarcad.tools.validate import validate_step

    report = validate_step(path)
    assert report.exit_code == 1 and {finding.check for finding in report.findings} & {"syntax", "non-finite"}


def test_r22_valid_reals_of_every_form_are_read_as_written(tmp_path: Path) -> None:
    """R22: the grammar's own forms (``1.``, ``-0.``, ``1.E-05``, ``+2.5E+16``) stay accepted, bit for bit."""
    curve = polarcad.BezierCurve([[1.0, -0.0, 1e-05], [2.5e16, 5e-324, -3.0]])
    path = polarcad.export_step(curve, tmp_path / "forms.step")
    text = path.read_bytes().replace(b"2.5E+16", b"+2.5E+16")
    path.write_bytes(text)
    (back,) = polarcad.import_step(path)
    assert back.points.tobytes() == curve.points.tobytes()


# --------------------------------------------------------------------------------------------- R21 damaged files

LINE_MUTATIONS = st.tuples(st.sampled_from(["drop", "dup", "swap"]), st.integers(0, 10**6), st.integers(1, 8))


def mutated(text: bytes, kind: str, where: int, size: int) -> bytes:
    """``text`` with lines of its DATA section dropped (``size`` of them), one duplicated, or two swapped."""
    lines = text.split(b"\n")
    first = next(index for index, line in enumerate(lines) if line.strip() == b"DATA;") + 1
    last = max(index for index, line in enumerate(lines) if line.strip() == b"ENDSEC;")
    at = first + where % max(1, last - first - 1)
    if kind == "drop":
        del lines[at : min(at + size, last)]
    elif kind == "dup":
        lines.insert(at, lines[at])
    else:
        other = first + (where // 7 + size) % max(1, last - first)
        lines[at], lines[other] = lines[other], lines[at]
    return b"\n".join(lines)


def held(text: bytes) -> int:
    """The curves a file holds: the items of its curve sets and its EDGE_CURVEs (as import_step counts them)."""
    from polarcad.occt.step.tokens import parse_instances

    count = 0
    for body in parse_instances(text).values():
        if re.match(rb"GEOMETRIC_CURVE_SET\s*\(", body):
            count += len(re.findall(rb"#\d+", body))
        elif re.match(rb"EDGE_CURVE\s*\(", body):
            count += 1
    return count


@fuzz_settings(default=10)
@given(mutation=LINE_MUTATIONS, seed=st.sampled_from(["polarcad", "framework"]))
def test_r21_a_damaged_file_gives_every_curve_it_holds_or_an_error(
    mutation: tuple[str, int, int], seed: str, seeds: dict[str, bytes], tmp_path_factory: pytest.TempPathFactory
) -> None:
    """R21: import_step returned fewer curves than the file holds (OCCT skipped entities) with no error."""
    text = mutated(seeds[seed], *mutation)
    path = tmp_path_factory.mktemp("r21") / "mutant.step"
    path.write_bytes(text)
    found = counted(path)
    assert found is None or found == held(text), f"import_step gave {found} curves of the {held(text)} the file holds"


def test_r21_bezierize_refuses_a_file_whose_curves_occt_skipped(seeds: dict[str, bytes], tmp_path: Path) -> None:
    """R21: bezierize wrote a file lacking the curves OCCT skipped, with exit 0; now a StepError naming them."""
    lines = seeds["polarcad"].split(b"\n")
    point = next(index for index, line in enumerate(lines) if b"B_SPLINE_CURVE_WITH_KNOTS" in line)
    point = next(index for index in range(point, len(lines)) if b"CARTESIAN_POINT" in lines[index])
    path = tmp_path / "damaged.step"
    path.write_bytes(b"\n".join(lines[:point] + lines[point + 2 :]))  # a control point's entity is gone
    with pytest.raises(polarcad.StepError, match=r"damaged: expected OCCT's reader to read every geometric entity, it skipped"):
        polarcad.import_step(path)
    with pytest.raises(polarcad.StepError, match=r"damaged: .* it skipped .*#\d+"):
        workflows.bezierize_step(path, tmp_path / "out.step")
    assert not (tmp_path / "out.step").exists()


# --------------------------------------------------------------------------------------------- R23, R24 the validator's reader


@fuzz_settings(default=5)
@given(mutation=LINE_MUTATIONS)
def test_r23_r24_validate_reports_a_damaged_file_never_a_python_error(
    mutation: tuple[str, int, int], seeds: dict[str, bytes], tmp_path_factory: pytest.TempPathFactory
) -> None:
    """R23, R24: validate said "OCCT's STEP reader failed: AttributeError" (polarcad's bug) or exited 3 (ValueError)."""
    from polarcad.tools.validate import validate_step

    path = tmp_path_factory.mktemp("r23") / "mutant.step"
    path.write_bytes(mutated(seeds["polarcad"], *mutation))
    try:
        validate_step(path)
    except polarcad.PolarcadError as error:
        assert "AttributeError" not in str(error) and "polarcad's STEP reader code failed" not in str(error)


def test_r23_a_missing_control_point_is_a_finding_naming_the_entity(seeds: dict[str, bytes], tmp_path: Path) -> None:
    """R23: a B-spline whose control point entity is gone: a finding naming the B-spline, not an AttributeError."""
    from polarcad.tools.validate import validate_step

    lines = seeds["polarcad"].split(b"\n")
    spline = next(index for index, line in enumerate(lines) if b"B_SPLINE_CURVE_WITH_KNOTS" in line)
    label = lines[spline].split(b"=")[0].strip().decode()
    point = next(index for index in range(spline, len(lines)) if b"CARTESIAN_POINT" in lines[index])
    path = tmp_path / "no-point.step"
    path.write_bytes(b"\n".join(lines[:point] + lines[point + 2 :]))
    report = validate_step(path)
    unreadable = [finding for finding in report.findings if finding.check == "unreadable" and finding.entity == label]
    assert unreadable and "expected a CARTESIAN_POINT for every control point" in unreadable[0].message
    assert report.exit_code == 1


def test_r24_control_points_of_two_dimensions_are_a_finding(seeds: dict[str, bytes], tmp_path: Path) -> None:
    """R24: a 2D control point in a 3D B-spline made numpy raise ValueError (exit 3); now an ``unreadable`` finding."""
    from polarcad.tools.validate import validate_step

    text = seeds["polarcad"]
    spline = text.index(b"B_SPLINE_CURVE_WITH_KNOTS")
    point = re.compile(rb"CARTESIAN_POINT\('',\(([^,)]*),([^,)]*),([^)]*)\)\)").search(text, spline)
    assert point is not None
    path = tmp_path / "two-dimensions.step"
    path.write_bytes(text[: point.start()] + b"CARTESIAN_POINT('',(" + point.group(1) + b"," + point.group(2) + b"))" + text[point.end() :])
    report = validate_step(path)
    assert any(finding.check == "unreadable" and "one dimension" in finding.message for finding in report.findings)
    with pytest.raises(polarcad.StepError, match="damaged"):
        polarcad.import_step(path)


# --------------------------------------------------------------------------------------------- R19 the round trip of polarcad's files

COORDINATES = st.one_of(
    st.sampled_from([0.0, -0.0, 1.0, -1.0, 5e-324, -5e-324, 1.0 / 3.0]),
    st.floats(min_value=-1e6, max_value=1e6, allow_nan=False, allow_subnormal=True),
)
WEIGHTS = st.floats(min_value=1e-5, max_value=1e5, allow_nan=False)


@st.composite
def closed_curves(draw: st.DrawFn) -> polarcad.BezierCurve | polarcad.BSplineCurve:
    """A Bezier curve or a B-spline whose first and last control points are the same (-0.0 often among them)."""
    count = draw(st.integers(min_value=3, max_value=7))
    points = [draw(st.lists(COORDINATES, min_size=3, max_size=3)) for _ in range(count - 1)]
    points.append(list(points[0]))
    weights = draw(st.one_of(st.none(), st.lists(WEIGHTS, min_size=count, max_size=count)))
    if draw(st.booleans()):
        return polarcad.BezierCurve(points, weights)
    degree = draw(st.integers(min_value=2, max_value=count - 1))
    size = count - degree - 1
    inner = sorted(draw(st.lists(st.floats(min_value=0.05, max_value=0.95), min_size=size, max_size=size, unique=True)))
    return polarcad.BSplineCurve(points, [0.0] * (degree + 1) + inner + [1.0] * (degree + 1), weights)


@fuzz_settings(default=10)
@given(curve=closed_curves())
def test_r19_closed_curves_round_trip_bit_for_bit(
    curve: polarcad.BezierCurve | polarcad.BSplineCurve, tmp_path_factory: pytest.TempPathFactory
) -> None:
    """R19: closed curves came back periodic: -0.0 lost, extreme weights -inf, or dropped without an error."""
    path = tmp_path_factory.mktemp("r19") / "closed.step"
    try:
        polarcad.export_step(curve, path)
    except polarcad.PolarcadError:
        return  # not a curve export_step accepts (e.g. knots too close for OCCT): nothing to read back
    (back,) = polarcad.import_step(path)
    degree = curve.degree
    one_span = isinstance(curve, polarcad.BSplineCurve) and curve.knots.tolist() == [0.0] * (degree + 1) + [1.0] * (degree + 1)
    assert type(back) is (polarcad.BezierCurve if one_span else type(curve))  # STEP's Bezier: one span on [0, 1]
    assert back.points.tobytes() == curve.points.tobytes()
    assert (back.weights is None) == (curve.weights is None)
    if curve.weights is not None:
        assert back.weights.tobytes() == curve.weights.tobytes()
    if isinstance(back, polarcad.BSplineCurve):
        assert back.knots.tobytes() == curve.knots.tobytes()


def test_r19_closed_flags_are_kept_for_faces_and_periodic_loose_curves(seeds: dict[str, bytes]) -> None:
    """R19: only the loose curves' closed_curve flags are .F. (a face's edge may cross a periodic curve's seam)."""
    from polarcad.occt.step.flags import open_curve_flags

    framework = seeds["framework"]
    assert open_curve_flags(framework) == framework  # a box: no curve set, nothing changed
    assert b".UNSPECIFIED.,.T.," not in seeds["polarcad"]


def children(pid: int) -> list[int]:
    """The running child processes of ``pid`` (Linux /proc)."""
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid and fields[0] not in ("Z", "X"):
            found.append(int(stat.parent.name))
    return found


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")
@pytest.mark.parametrize(
    ("command", "how"),
    [("validate", signal.SIGKILL), ("validate", signal.SIGTERM), ("validate", signal.SIGHUP), ("bezierize", signal.SIGKILL)],
)
def test_r30_the_cli_s_children_die_with_it_and_leave_no_temporary(command: str, how: int, tmp_path: Path, line_file: Path) -> None:
    """R30: after SIGTERM/SIGKILL of ``polarcad`` its reader child ran on, SIGHUP left the temporary folder."""
    private = tmp_path / "tmp"
    private.mkdir()
    arguments = [str(line_file)] + (["-o", str(tmp_path / "out.step")] if command == "bezierize" else [])
    environment = {**worker.environment(), "TMPDIR": str(private)}
    environment.pop(worker.PARENT_VARIABLE)
    with subprocess.Popen([sys.executable, "-m", "polarcad", command, *arguments], env=environment, stderr=subprocess.DEVNULL) as cli:
        deadline = time.monotonic() + 60
        while not (found := children(cli.pid)) and cli.poll() is None and time.monotonic() < deadline:
            time.sleep(0.005)
        assert found, "the command ended before it started a child"
        time.sleep(0.2)
        cli.send_signal(how)
        cli.wait(timeout=30)
    deadline = time.monotonic() + 1.0
    while any(running(child) for child in found) and time.monotonic() < deadline:
        time.sleep(0.02)
    assert not [child for child in found if running(child)], f"children {found} still run 1 s after signal {how}"
    assert list(private.iterdir()) == []
