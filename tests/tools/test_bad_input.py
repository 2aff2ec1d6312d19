"""Bad input to the writers and the command line (issue 14): each test names the root cause (R..) it guards.

Outputs (``export_step``, ``-o``, ``--json``): bad paths, long names, FIFOs, devices, sockets, folders, symbolic
links, ``-o -``, an output that is the input, signals between writing and renaming, concurrent writers; the
command line: negative numbers for every option taking a value, ``--debug`` exit codes of every sub-command,
Ctrl-C during OCP's import. CLI misuse runs in-process through :func:`polarcad.tools.cli.main`, signals in a
subprocess. Hypothesis draws values with :func:`tests.hypothesis_settings.fuzz_settings` (a few derandomized
examples in ``make test``, ``$POLARCAD_FUZZ_EXAMPLES`` random ones in ``make fuzz``).
"""

from __future__ import annotations

import argparse
import os
import signal
import socket
import stat
import subprocess
import sys
import tempfile
import textwrap
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

pytest.importorskip("OCP")

import polarcad
from polarcad.errors import InvalidParameterError, StepError
from polarcad.occt import output
from polarcad.occt.step import write as step_write
from polarcad.tools import cli, cliargs
from polarcad.tools.signals import Terminated, signals_as_exceptions
from tests.hypothesis_settings import fuzz_settings

ROOT = Path(__file__).resolve().parents[2]
CURVE = polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
TRIM = ["--edge", "0", "--from", "0.25", "--to", "0.75"]


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("bad-output")


@pytest.fixture(scope="module")
def source(folder: Path) -> Path:
    return polarcad.export_step(CURVE, folder / "in.step")


def partial_files(where: Path) -> list[str]:
    return sorted(name for name in os.listdir(where) if name.endswith(output.TEMPORARY_SUFFIX) or ".partial" in name)


@pytest.fixture
def scratch() -> Iterator[Path]:
    """A short folder in /tmp (a socket's path must fit in 108 bytes); nothing may be left in it but what a test made."""
    with tempfile.TemporaryDirectory(prefix="pc-") as name:
        yield Path(name)


# --------------------------------------------------------------------------------------------- R09 deep nesting


@fuzz_settings(default=6)
@given(depth=st.integers(33, 3000), front_door=st.booleans())
def test_deeply_nested_items_are_refused_naming_the_limit(depth: int, front_door: bool) -> None:
    """R09: export_step of lists nested deeper than 32 levels is an InvalidParameterError (was RecursionError)."""
    items: object = CURVE
    for _ in range(depth):
        items = [items]
    export = polarcad.export_step if front_door else step_write.export_step
    with tempfile.TemporaryDirectory() as where, pytest.raises(InvalidParameterError, match="nested at most 32 deep"):
        export(items, Path(where) / "deep.step")


def test_nesting_up_to_the_limit_and_a_list_holding_itself() -> None:
    """R09: 32 levels are written (one curve); a list that holds itself is refused, not a RecursionError."""
    items: object = CURVE
    for _ in range(32):
        items = [items]
    looped: list[object] = [CURVE]
    looped.append(looped)
    with tempfile.TemporaryDirectory() as where:
        assert polarcad.export_step(items, Path(where) / "ok.step").read_text().count("B_SPLINE_CURVE_WITH_KNOTS") == 1
        for export in (polarcad.export_step, step_write.export_step):
            with pytest.raises(InvalidParameterError, match="holds itself"):
                export(looped, Path(where) / "loop.step")


# --------------------------------------------------------------------------------------------- R13 bad paths

BAD_PATHS = st.one_of(
    st.binary(min_size=1, max_size=20),
    st.none(),
    st.integers(),
    st.floats(allow_nan=True),
    st.just(""),
    st.text(max_size=10).map(lambda text: text + "\0" + "x.step"),
    st.lists(st.text(max_size=3), max_size=2),
)


@fuzz_settings(default=25)
@given(path=BAD_PATHS)
def test_bad_paths_are_step_errors_naming_what_came(path: object) -> None:
    """R13: a path that is not a str / os.PathLike of str, empty or with a NUL is a StepError (was ValueError/TypeError)."""
    with pytest.raises(StepError, match="path") as raised:
        polarcad.export_step(CURVE, path)  # type: ignore[arg-type]
    assert type(raised.value).__mro__[0] is StepError
    if path not in ("", None) and not isinstance(path, str):
        assert type(path).__name__ in str(raised.value)


def test_a_pathlike_giving_bytes_and_an_unencodable_name_are_refused(scratch: Path) -> None:
    """R13: os.PathLike returning bytes, and a name the file system cannot encode, are StepErrors."""

    class BytesPath:
        def __fspath__(self) -> bytes:
            return b"a.step"

    with pytest.raises(StepError, match="os.PathLike"):
        polarcad.export_step(CURVE, BytesPath())  # type: ignore[arg-type]
    with pytest.raises(StepError, match="encoding"):
        polarcad.export_step(CURVE, str(scratch / "\ud800.step"))
    assert os.listdir(scratch) == []


# --------------------------------------------------------------------------------------------- R20 long names


@fuzz_settings(default=5)
@given(length=st.integers(200, 255))
def test_names_up_to_255_bytes_are_written(length: int) -> None:
    """R20: a legal name of up to 255 bytes is written (the temporary name beside it is short), nothing else left."""
    with tempfile.TemporaryDirectory() as where:
        target = Path(where) / ("n" * (length - 5) + ".step")
        polarcad.export_step(CURVE, target)
        assert target.read_bytes().endswith(b"END-ISO-10303-21;\n") and os.listdir(where) == [target.name]


def test_a_name_longer_than_the_system_allows_names_the_file(scratch: Path) -> None:
    """R20: a 256-byte name is refused before any work, the message naming the file and the system's reason."""
    target = scratch / ("n" * 251 + ".step")
    with pytest.raises(StepError, match="name too long"):
        polarcad.export_step(CURVE, target)
    assert os.listdir(scratch) == []


def test_the_command_line_writes_a_255_byte_name(source: Path, scratch: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """R20: polarcad trim -o NAME with a 255-byte name."""
    target = scratch / ("t" * 250 + ".step")
    assert cli.main(["trim", str(source), *TRIM, "-o", str(target), "-q"]) == 0, capsys.readouterr().err
    assert os.listdir(scratch) == [target.name]


# --------------------------------------------------------------------------------------------- R25 kinds of output


def _special(kind: str, where: Path) -> Path:
    """A FIFO, a character device (a node of /dev/null's numbers, made here), a socket or a folder in ``where``."""
    path = where / f"{kind}.out"
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "device":
        try:
            os.mknod(path, stat.S_IFCHR | 0o666, os.makedev(1, 3))
        except PermissionError:
            pytest.skip("making a device node needs root")
    elif kind == "socket":
        server = socket.socket(socket.AF_UNIX)
        server.bind(str(path))
        server.close()
    else:
        path.mkdir()
    return path


KINDS = {"fifo": "FIFO", "device": "character device", "socket": "socket", "folder": "folder"}


@pytest.mark.parametrize("kind", list(KINDS))
@pytest.mark.parametrize("through_link", [False, True])
def test_fifos_devices_sockets_and_folders_are_refused_before_anything_is_written(
    kind: str, through_link: bool, scratch: Path, source: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """R25: an output that is not a regular file (or a link to one) is refused, the node left as it was."""
    node = _special(kind, scratch)
    target = node
    if through_link:
        target = scratch / "link.out"
        target.symlink_to(node)
    before = os.lstat(node)
    with pytest.raises(StepError, match=KINDS[kind]):
        polarcad.export_step(CURVE, target)
    assert cli.main(["trim", str(source), *TRIM, "-o", str(target)]) == 2
    assert KINDS[kind] in capsys.readouterr().err
    assert cli.main(["validate", str(source), "--json", str(target), "-q"]) == 2
    assert KINDS[kind] in capsys.readouterr().err
    after = os.lstat(node)
    assert (after.st_mode, after.st_ino, after.st_rdev) == (before.st_mode, before.st_ino, before.st_rdev)
    assert target.is_symlink() == through_link and partial_files(scratch) == []


def test_a_symbolic_link_is_followed_and_kept(scratch: Path, source: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """R25: writing to a symbolic link replaces the file it points to (also a new one), the link kept."""
    (scratch / "real").mkdir()
    real = scratch / "real" / "piece.step"
    real.write_text("old")
    os.chmod(real, 0o640)
    link, dangling = scratch / "link.step", scratch / "dangling.step"
    link.symlink_to(real)
    dangling.symlink_to(scratch / "real" / "new.step")
    assert cli.main(["trim", str(source), *TRIM, "-o", str(link), "-q"]) == 0, capsys.readouterr().err
    assert link.is_symlink() and real.read_bytes().count(b"B_SPLINE_CURVE_WITH_KNOTS") == 1
    assert stat.S_IMODE(os.stat(real).st_mode) == 0o640  # the replaced file keeps its permission bits
    polarcad.export_step(CURVE, dangling)
    assert dangling.is_symlink() and (scratch / "real" / "new.step").read_bytes().startswith(b"ISO-10303-21;")
    assert partial_files(scratch) == [] and partial_files(scratch / "real") == []


@pytest.mark.parametrize("command", [["trim", *TRIM], ["bezierize"], ["plot"]])
def test_dash_output_is_refused_and_makes_no_file(
    command: list[str], source: Path, scratch: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """R25: ``-o -`` is refused (STEP files and pictures go to files only) and no file named '-' appears."""
    monkeypatch.chdir(scratch)
    name, *options = command
    assert cli.main([name, str(source), *options, "-o", "-"]) == 2
    assert "got '-' (stdout)" in capsys.readouterr().err
    assert os.listdir(scratch) == []


def test_json_dash_streams_the_report_to_stdout(source: Path, scratch: Path, monkeypatch: pytest.MonkeyPatch,
                                                capsys: pytest.CaptureFixture[str]) -> None:  # fmt: skip
    """R25: ``validate --json -`` writes the JSON report to stdout, and no file named '-'."""
    monkeypatch.chdir(scratch)
    assert cli.main(["validate", str(source), "--json", "-", "-q"]) == 0
    assert capsys.readouterr().out.lstrip().startswith("{") and os.listdir(scratch) == []


# --------------------------------------------------------------------------------------------- R26 output = input


@pytest.mark.parametrize(
    "command",
    [["validate", "--json", "{out}"], ["trim", *TRIM, "-o", "{out}"], ["bezierize", "-o", "{out}"], ["plot", "-o", "{out}"]],
)
@pytest.mark.parametrize("spelling", ["same", "dotted", "symlink", "hardlink"])
def test_an_output_that_is_the_input_is_refused_before_anything_is_written(
    command: list[str], spelling: str, scratch: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """R26: every command refuses an output that is its input (same path, another spelling, a link), input intact."""
    inputs = scratch / "in.step"
    polarcad.export_step(CURVE, inputs)
    before = inputs.read_bytes()
    spellings = {"same": inputs, "dotted": Path(f"{scratch}/./in.step"), "symlink": scratch / "ln.step", "hardlink": scratch / "hd.step"}
    out = spellings[spelling]
    if spelling == "symlink":
        out.symlink_to(inputs)
    elif spelling == "hardlink":
        os.link(inputs, out)
    name, *options = command
    assert cli.main([name, str(inputs), *[option.format(out=out) for option in options]]) == 2
    assert "writing it would destroy the input" in capsys.readouterr().err
    assert inputs.read_bytes() == before and partial_files(scratch) == []


# --------------------------------------------------------------------------------------------- R27, R31 signals

_SIGNAL_SCRIPT = textwrap.dedent(
    """
    import os, signal, sys, time
    import polarcad.occt.output as output
    signal.signal(signal.SIGINT, signal.default_int_handler)  # as in a terminal (a background job ignores SIGINT)
    signal.signal(signal.SIGHUP, signal.SIG_DFL)  # (nohup ignores SIGHUP)
    number = int(sys.argv[1])
    def replace(source, target):  # the signal comes between writing the temporary file and renaming it
        os.kill(os.getpid(), number)
        time.sleep(30)
    output.os.replace = replace
    from polarcad.tools.cli import main
    sys.exit(main(sys.argv[2:]))
    """
)


def test_sigterm_before_the_rename_leaves_no_temporary_file(source: Path, scratch: Path) -> None:
    """R31: SIGTERM between writing and renaming, in a real process: exit 143, no '.partial' file, no output."""
    result = subprocess.run(
        [sys.executable, "-c", _SIGNAL_SCRIPT, str(int(signal.SIGTERM)), "trim", str(source), *TRIM, "-o", str(scratch / "o.step")],
        capture_output=True, text=True, timeout=120, cwd=ROOT, check=False,
    )  # fmt: skip
    assert result.returncode == 143, result.stderr
    assert result.stderr.strip().splitlines()[-1] == "polarcad: terminated by SIGTERM" and os.listdir(scratch) == []


@pytest.mark.parametrize(("name", "raised"), [("SIGINT", KeyboardInterrupt), ("SIGHUP", Terminated)])
def test_a_signal_before_the_rename_is_an_exception_that_leaves_nothing(
    name: str, raised: type[BaseException], scratch: Path, monkeypatch: pytest.MonkeyPatch
) -> None:  # fmt: skip
    """R31: Ctrl-C or SIGHUP between writing and renaming, under the CLI's handlers: an exception, nothing left."""
    number = getattr(signal, name)
    monkeypatch.setattr(signal, "getsignal", lambda signum: signal.SIG_DFL)  # as in a terminal, even under nohup

    def replace(source: object, target: object) -> None:
        os.kill(os.getpid(), number)
        raise AssertionError(f"{name} did not end the write")

    monkeypatch.setattr(output.os, "replace", replace)
    with signals_as_exceptions() as caught, pytest.raises(raised) as ended:
        polarcad.export_step(CURVE, scratch / "out.step")
    assert caught.exit_code == 128 + number and os.listdir(scratch) == []
    if raised is Terminated:
        assert ended.value.code == 128 + number and ended.value.name == name


def test_keyboard_interrupt_inside_the_write_removes_the_temporary_file(scratch: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """R31: any exception between writing and renaming (here KeyboardInterrupt) removes the temporary file."""

    def interrupted(source: object, target: object) -> None:
        raise KeyboardInterrupt

    monkeypatch.setattr(output.os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        polarcad.export_step(CURVE, scratch / "out.step")
    assert os.listdir(scratch) == []


def test_a_writer_that_fails_inside_replacing_leaves_the_old_file_and_no_temporary(scratch: Path) -> None:
    """R31: a path-taking writer (a child process) that fails or is interrupted: the old file stays, nothing else."""
    target = scratch / "out.step"
    target.write_text("old")
    for raised in (RuntimeError("the child crashed"), KeyboardInterrupt()):
        with pytest.raises(type(raised)), output.replacing(target, "the STEP file") as temporary:
            temporary.write_text("half")
            raise raised
        assert target.read_text() == "old" and os.listdir(scratch) == ["out.step"]


_IMPORT_SCRIPT = textwrap.dedent(
    """
    import os, signal, sys, threading
    signal.signal(signal.SIGINT, signal.default_int_handler)  # as in a terminal (a background job ignores SIGINT)
    class Interrupt:  # Ctrl-C while OCP's extension initialises (pybind11 turns it into ImportError)
        def find_spec(self, name, path=None, target=None):
            if name == "OCP.OCP":
                threading.Timer(float(sys.argv[1]), os.kill, (os.getpid(), signal.SIGINT)).start()
            return None
    sys.meta_path.insert(0, Interrupt())
    from polarcad.tools.cli import main
    sys.exit(main(sys.argv[2:]))
    """
)


def test_ctrl_c_during_the_ocp_import_exits_130(source: Path, scratch: Path) -> None:
    """R27: Ctrl-C while OCP is imported (ImportError 'initialization failed') exits 130, not 2 'install polarcad[...]'."""
    result = subprocess.run(
        [sys.executable, "-c", _IMPORT_SCRIPT, "0.1", "trim", str(source), *TRIM, "-o", str(scratch / "o.step")],
        capture_output=True, text=True, timeout=120, cwd=ROOT, check=False,
    )  # fmt: skip
    assert result.returncode == 130, result.stderr  # OCP's initialisation takes over a second: the signal comes inside it
    assert result.stderr.strip() == "polarcad: interrupted" and os.listdir(scratch) == []


def test_an_error_caused_by_an_interrupt_is_the_interrupt(source: Path, monkeypatch: pytest.MonkeyPatch,
                                                          capsys: pytest.CaptureFixture[str]) -> None:  # fmt: skip
    """R27: a PolarcadError (or any error) whose cause is a KeyboardInterrupt exits 130 'interrupted'."""
    from polarcad.errors import MissingDependencyError
    from polarcad.tools import validate

    def failing(*arguments: object, **options: object) -> None:
        try:
            try:
                raise KeyboardInterrupt
            except KeyboardInterrupt as interrupt:
                raise ImportError("initialization failed") from interrupt
        except ImportError:
            raise MissingDependencyError("polarcad's OCCT functions need OCP") from None

    monkeypatch.setattr(validate, "validate_step", failing)
    for debug in ([], ["--debug"]):
        assert cli.main(["validate", str(source), *debug]) == 130
        assert capsys.readouterr().err.strip().splitlines()[-1] == "polarcad: interrupted"


# --------------------------------------------------------------------------------------------- R28 --debug


@pytest.mark.parametrize("bad", ["missing", "garbage", "folder"])
@pytest.mark.parametrize(
    "command",
    [["validate"], ["verify"], ["edges"], ["bezierize", "-o", "{out}"], ["trim", *TRIM, "-o", "{out}"], ["plot", "-o", "{out}.png"],
     ["plot", "--edge", "0", "--from", "0", "--to", "1", "-o", "{out}.svg"], ["plot", "--deviation", "-o", "{out}.png"]],
)  # fmt: skip
def test_every_command_exits_2_on_an_unreadable_file_with_and_without_debug(
    command: list[str], bad: str, scratch: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """R28: an unreadable input exits 2 (not 1, the code for findings) in every sub-command, --debug adding the traceback."""
    path = scratch / f"{bad}.step"
    if bad == "garbage":
        path.write_bytes(b"\x00 not a STEP file \xff" * 40)
    elif bad == "folder":
        path.mkdir()
    name, *options = command
    arguments = [name, str(path), *[option.format(out=scratch / "out") for option in options]]
    assert cli.main(arguments) == 2
    quiet = capsys.readouterr().err
    assert "Traceback" not in quiet and quiet.startswith("polarcad: error: ")
    assert cli.main([*arguments, "--debug"]) == 2
    loud = capsys.readouterr().err
    assert "Traceback" in loud and loud.strip().splitlines()[-1] == quiet.strip()
    assert cli.main(["--debug", *arguments]) == 2
    capsys.readouterr()


def test_demo_with_a_missing_models_folder_exits_2_with_and_without_debug(scratch: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """R28: the demo's unreadable input (its models folder) exits 2 with --debug too."""
    for debug in ([], ["--debug"]):
        assert cli.main(["demo", "--models", str(scratch / "none"), "--out", str(scratch / "out"), *debug]) == 2
        assert capsys.readouterr().err.strip().splitlines()[-1].startswith("polarcad: error: expected a folder of models")


# --------------------------------------------------------------------------------------------- R32 concurrency


def test_threads_exporting_to_one_path_each_succeed_and_leave_one_whole_file(scratch: Path) -> None:
    """R32: 6 threads exporting different curves to one path: none fails, the file is one whole file of one of them."""
    target = scratch / "shared.step"
    curves = [polarcad.BezierCurve([[0.0, 0.0], [1.0, float(k)], [2.0, 0.0]]) for k in range(6)]
    errors: list[BaseException] = []

    def export(curve: polarcad.BezierCurve) -> None:
        try:
            for _ in range(2):
                polarcad.export_step(curve, target)
        except BaseException as error:  # collected, then asserted empty
            errors.append(error)

    threads = [threading.Thread(target=export, args=(curve,)) for curve in curves]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    written = target.read_bytes()
    assert errors == [] and os.listdir(scratch) == [target.name]
    assert written.startswith(b"ISO-10303-21;") and written.count(b"ISO-10303-21;") == 2 and written.endswith(b"END-ISO-10303-21;\n")
    (back,) = polarcad.import_step(target)  # one whole file: one writer's curve
    assert back.points[:, :2].tolist() in [curve.points.tolist() for curve in curves]


_WRITER = textwrap.dedent(
    """
    import sys
    from polarcad.occt.output import write_atomically
    payload = bytes([int(sys.argv[2])]) * 1_000_000
    for _ in range(int(sys.argv[3])):
        write_atomically(sys.argv[1], payload, "the shared file")
    """
)


def test_processes_writing_one_path_never_leave_a_mixed_file(scratch: Path) -> None:
    """R32: 4 processes writing 1 MB files to one path while it is read: every read is one whole file of one writer."""
    target = scratch / "shared.bin"
    writers = [subprocess.Popen([sys.executable, "-c", _WRITER, str(target), str(k), "10"], cwd=ROOT) for k in range(4)]
    reads = 0
    while any(writer.poll() is None for writer in writers):
        if target.exists():
            data = target.read_bytes()
            assert len(data) == 1_000_000 and data.count(data[:1]) == len(data), "a file mixing two writers"
            reads += 1
    assert [writer.wait() for writer in writers] == [0] * 4
    assert target.read_bytes() in {bytes([k]) * 1_000_000 for k in range(4)} and os.listdir(scratch) == [target.name]


# --------------------------------------------------------------------------------------------- R34 negative numbers


def _valued_options() -> list[tuple[str, str, argparse.Action]]:
    """Every option of every sub-command that takes a number (type float or int), from the parser itself."""
    parser = cliargs.build_parser()
    (commands,) = [action for action in parser._actions if isinstance(action, argparse._SubParsersAction)]
    found = []
    for name, command in commands.choices.items():
        for action in command._actions:
            numeric = action.type in (float, int) or getattr(action.type, "__name__", "") == "_position"
            if action.nargs != 0 and action.option_strings and numeric:
                found.append((name, action.option_strings[-1], action))
    return found


VALUED = _valued_options()
REQUIRED = {"trim": ["IN.step", "--edge", "0", "--from", "0", "--to", "1", "-o", "o.step"], "bezierize": ["IN.step", "-o", "o.step"],
            "plot": ["IN.step", "-o", "o.png"], "edges": ["IN.step"], "validate": ["IN.step"], "verify": ["IN.step"],
            "demo": []}  # fmt: skip


def test_the_numeric_options_are_all_found() -> None:
    """R34: the list below covers --from, --to, --nli, --edge, --timeout, --tolerance and --angle."""
    names = {option for _, option, _ in VALUED}
    assert {"--from", "--to", "--nli", "--edge", "--timeout", "--tolerance", "--angle"} <= names


NEGATIVE = st.one_of(
    st.floats(max_value=-1e-300, allow_infinity=True).map(repr),
    st.floats(max_value=-1e-300, allow_infinity=False).map(lambda x: f"{x:e}"),
    st.integers(max_value=-1).map(str),
    st.sampled_from(["-inf", "-INF", "-Infinity", "-nan", "-.5", "-1e308", "-1E-5", "-0.0"]),
)


@fuzz_settings(default=40)
@given(number=NEGATIVE, which=st.sampled_from(VALUED), abbreviate=st.booleans(), joined=st.booleans())
def test_every_numeric_option_takes_negative_numbers_as_values(number: str, which: tuple[str, str, argparse.Action],
                                                               abbreviate: bool, joined: bool) -> None:  # fmt: skip
    """R34: ``--OPTION -1e308`` (or -inf, -1E-5, ...) is the option's value for every numeric option of every command."""
    command, option, action = which
    if action.type is int:
        try:
            int(number)
        except ValueError:
            number = "-7"
    given_option = option[:-1] if abbreviate and len(option) > 4 else option
    tokens = [given_option, number] if not joined else [f"{given_option}={number}"]
    parser = cliargs.build_parser()
    try:
        arguments = parser.parse_args(cliargs.joined_values([command, *REQUIRED[command], *tokens], parser))
    except SystemExit as error:  # an abbreviation argparse finds ambiguous is argparse's error, never 'expected one argument'
        pytest.fail(f"{command} {given_option} {number}: argparse refused it ({error})")
    value = getattr(arguments, action.dest)
    converted = action.type(number) if callable(action.type) else number
    assert repr(value) == repr(converted)


def test_a_negative_value_through_main_reaches_the_range_check(source: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """R34: ``trim --from -1e308`` and ``validate --tolerance -1e-3`` reach polarcad's checks (exit 2 naming them)."""
    assert cli.main(["trim", str(source), "--edge", "0", "--from", "-1e308", "--to", "0.5", "-o", "never.step"]) == 2
    assert "start -1e+308 lies outside the edge's range" in capsys.readouterr().err
    assert cli.main(["validate", str(source), "--tolerance", "-1e-3"]) == 2
    assert "tolerance" in capsys.readouterr().err and not Path("never.step").exists()
