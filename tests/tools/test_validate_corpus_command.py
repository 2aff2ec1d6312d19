"""``polarcad validate PATH...`` on a corpus: its options, their errors, exit codes, results, summary, HTML, resume.

The parser and the exit codes are tested in this process (``cli.main``, ``validate_corpus`` replaced where no
file needs reading); the run itself through the real entry point (``python -m polarcad``) on a small corpus:
files polarcad writes here, one that is no STEP file, and a manifest naming a missing file and three small files
of ``../shared/corpus`` (left out, not failed, without the shared folder).
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from polarcad.tools import cli
from polarcad.tools.cliargs import build_parser, joined_values
from tests.tools.html_cells import html_cells

ROOT = Path(__file__).resolve().parents[2]
CORPUS = ROOT / ".." / "shared" / "corpus"
SHARED = ("catia5_sg1.stp", "ug19_io1.stp", "fusion_atf106_two_ellipses.step")
"""Three of the smallest shared files (CATIA V5, NX, Fusion 360)."""


def parsed(*arguments: str) -> Any:
    parser = build_parser()
    return parser.parse_args(joined_values(["validate", *arguments], parser))


def test_the_parser_reads_every_corpus_option() -> None:
    options = parsed(
        "a", "b.stp", "--jobs", "3", "--results", "r.jsonl", "--resume", "--scheduler", "tcp://host:8786", "--workers", "4",
        "--path-map", "/here=/there", "--path-map", "/data=/mnt/data", "--memory", "512M", "--html", "s.html",
        "--timeout", "30", "--tolerance", "1e-3", "--angle", "0.5", "--strict", "--select", "c0-gap", "--ignore", "g1-gap",
    )  # fmt: skip
    assert options.inputs == ["a", "b.stp"] and options.jobs == 3 and options.results == "r.jsonl" and options.resume
    assert options.scheduler == "tcp://host:8786" and options.workers == 4 and options.html == "s.html"
    assert options.path_map == [("/here", "/there"), ("/data", "/mnt/data")] and options.memory == 512 << 20
    assert options.timeout == 30 and options.tolerance == 1e-3 and options.angle == 0.5 and options.strict
    assert (options.select, options.ignore) == ("c0-gap", "g1-gap")
    assert parsed("a", "--memory", "none").memory is None and not hasattr(parsed("a"), "memory")  # absent: polarcad's default
    assert parsed("a", "--memory", "4GiB").memory == 4 << 30 and parsed("a", "--memory", "2GB").memory == 2 * 10**9
    plain = parsed("a.step")
    assert (plain.jobs, plain.results, plain.resume, plain.scheduler, plain.workers, plain.path_map, plain.html) == (None,) * 2 + (
        False,
    ) + (None,) * 4


@pytest.mark.parametrize(
    ("arguments", "message"),
    [(["--jobs", "0"], "argument --jobs: expected a whole number of at least 1, got 0"),
     (["--jobs", "two"], "argument --jobs: expected a whole number of at least 1, got 'two'"),
     (["--workers", "-1"], "argument --workers: expected a whole number of at least 1, got -1"),
     (["--memory", "lots"], "argument --memory: expected a memory size such as 4GiB, 512M, 2GB or none, got 'lots'"),
     (["--memory", "-1G"], "argument --memory: expected a memory size such as 4GiB, 512M, 2GB or none, got '-1G'"),
     (["--memory", "5iB"], "argument --memory: expected a memory size such as 4GiB, 512M, 2GB or none, got '5iB'"),
     (["--path-map", "/here"], "argument --path-map: expected FROM=TO (a path prefix here = the same folder on the workers), "
                               "got '/here'"),
     (["--path-map", "=/there"], "argument --path-map: expected FROM=TO"),
     (["--timeout", "soon"], "argument --timeout: invalid float value: 'soon'"),
     (["--resume"], "--resume needs --results FILE.jsonl"),
     (["--workers", "2"], "--workers N needs --scheduler local"),
     (["--workers", "2", "--scheduler", "tcp://host:8786"], "--workers N needs --scheduler local"),
     (["--path-map", "/a=/b"], "--path-map needs --scheduler"),
     (["--jobs", "2", "--scheduler", "local"], "--jobs N and --scheduler do not go together"),
     (["--memory", "1M"], "memory must be None (no cap) or a whole number of bytes >= 268435456, got 1048576")],
)  # fmt: skip
def test_bad_values_and_contradictions_exit_2_with_the_message(
    arguments: list[str], message: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import polarcad.tools.corpus as corpus

    folder = tmp_path / "corpus"
    folder.mkdir()
    if message.startswith("memory must be"):  # the library's own check, before any process starts
        monkeypatch.setattr(corpus, "validate_corpus", _validate_corpus_checking_memory)
    else:
        monkeypatch.setattr(corpus, "validate_corpus", _never)
    assert cli.main(["validate", str(folder), *arguments]) == 2
    error = capsys.readouterr().err
    assert message in error and "Traceback" not in error, error


def _never(*arguments: Any, **options: Any) -> Any:
    raise AssertionError("validate_corpus ran despite a usage error")


def _validate_corpus_checking_memory(paths: Any, **options: Any) -> Any:
    from polarcad.tools.corpus.pool import memory_option

    memory_option(options)
    raise AssertionError("the memory cap should have been refused")


def test_a_path_that_does_not_exist_exits_2_naming_it(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    missing = tmp_path / "no-such-folder"
    assert cli.main(["validate", str(missing), str(tmp_path), "--jobs", "1"]) == 2
    error = capsys.readouterr().err
    assert str(missing) in error and error.startswith("polarcad: error: expected an existing STEP file, folder or manifest")


def test_outputs_are_checked_before_any_work(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    import polarcad.tools.corpus as corpus

    monkeypatch.setattr(corpus, "validate_corpus", _never)
    step = tmp_path / "a.step"
    step.write_text("ISO-10303-21;")
    assert cli.main(["validate", str(tmp_path), str(step), "--html", str(step)]) == 2
    assert "the HTML summary (--html)" in capsys.readouterr().err
    assert cli.main(["validate", str(tmp_path), "--results", str(tmp_path / "missing-folder" / "r.jsonl")]) == 2
    assert "does not exist" in capsys.readouterr().err


def record(path: str, status: str, errors: int = 0, warnings: int = 0) -> dict[str, Any]:
    findings = ({"c0-gap": {"error": errors}} if errors else {}) | ({"g1-gap": {"warning": warnings}} if warnings else {})
    return {
        "path": path, "size": 1, "sha256": "00", "status": status, "findings": findings, "errors": errors,
        "warnings": warnings, "edges": 1, "message": None, "signal": None, "seconds": 0.5, "polarcad": "0", "occt": None,
    }  # fmt: skip


@pytest.mark.parametrize(
    ("records", "strict", "code"),
    [([record("a.step", "ok"), record("b.step", "ok")], False, 0),
     ([record("a.step", "ok"), record("b.step", "findings", warnings=1)], False, 0),
     ([record("a.step", "ok"), record("b.step", "findings", warnings=1)], True, 1),
     ([record("a.step", "findings", errors=2)], False, 1),
     ([record("a.step", "ok"), record("b.step", "crashed")], False, 1),
     ([record("a.step", "unreadable")], False, 1)],
)  # fmt: skip
def test_the_exit_code_of_a_corpus(
    records: list[dict[str, Any]], strict: bool, code: int, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:  # fmt: skip
    import polarcad.tools.corpus as corpus

    asked: dict[str, Any] = {}

    def fake(paths: Any, **options: Any) -> Any:
        asked.update(options, paths=paths)
        return iter(records)

    monkeypatch.setattr(corpus, "validate_corpus", fake)
    assert cli.main(["validate", str(tmp_path), *(["--strict"] if strict else [])]) == code
    out = capsys.readouterr().out
    assert out.startswith(f"{len(records)} file") and "files by status" in out
    assert asked["paths"] == [str(tmp_path)] and asked["strict"] is strict and asked["jobs"] == 1 and "memory" not in asked
    assert cli.main(["-q", "validate", str(tmp_path), *(["--strict"] if strict else [])]) == code
    quiet = capsys.readouterr().out
    assert quiet.count("\n") == sum(r["status"] != "ok" for r in records) and "files by status" not in quiet


def test_one_step_file_is_the_single_file_report_and_anything_else_a_corpus() -> None:
    def corpus_run(*arguments: str) -> bool:
        return cli._corpus_run(parsed(*arguments))

    assert not corpus_run("part.step") and not corpus_run("PART.STP") and not corpus_run("part.step", "--timeout", "5")
    assert not corpus_run("part.step", "--json", "-", "--strict", "--tolerance", "1e-3")
    assert corpus_run("a.step", "b.step") and corpus_run("folder") and corpus_run("MANIFEST.tsv")
    for option in (["--jobs", "1"], ["--results", "r.jsonl"], ["--resume"], ["--scheduler", "local"], ["--workers", "2"],
                   ["--path-map", "a=b"], ["--memory", "none"], ["--html", "s.html"]):  # fmt: skip
        assert corpus_run("part.step", *option), option


# --------------------------------------------------------------------------- the run, end to end (OCCT)


def polarcad_command(*arguments: str | Path, cwd: Path = ROOT) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "polarcad", *map(str, arguments)],
        capture_output=True, text=True, cwd=cwd, timeout=600, check=False, stdin=subprocess.DEVNULL,
    )  # fmt: skip


@pytest.fixture(scope="module")
def small_corpus(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    """A folder of files polarcad writes (and one that is no STEP file), and a manifest of three shared files."""
    pytest.importorskip("OCP")
    import polarcad
    from tests.occt import step_support as support

    root = tmp_path_factory.mktemp("corpus")
    folder = root / "written"
    (folder / "deeper").mkdir(parents=True)
    curves = support.wiggly_curves()
    polarcad.export_step(curves, folder / "wiggly.step")
    polarcad.export_step(curves[:2], folder / "deeper" / "TWO.STP")
    (folder / "garbage.step").write_bytes(b"\x00\x01 not a step file at all \xff" * 50)
    (folder / "notes.txt").write_text("not a STEP file: a folder's other files are left out\n")
    shared = [CORPUS / name for name in SHARED if (CORPUS / name).is_file()]
    manifest = root / "MANIFEST.tsv"  # a header line, a missing entry (an unreadable record), the shared files
    lines = ["local_name\tnote", "missing.step\tnot there"] + [f"{path.resolve()}\tshared" for path in shared]
    manifest.write_text("\n".join(lines) + "\n")
    return {"root": root, "inputs": [str(folder), str(manifest)], "files": 4 + len(shared)}


@pytest.fixture(scope="module")
def first_run(small_corpus: dict[str, Any]) -> dict[str, Any]:
    root = small_corpus["root"]
    result = polarcad_command("validate", *small_corpus["inputs"], "--jobs", "2", "--results", root / "r.jsonl",
                              "--html", root / "s.html", "--resume")  # fmt: skip
    return {"result": result, "lines": (root / "r.jsonl").read_text().splitlines()}


def _without_seconds(records: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    return {record["path"]: {key: value for key, value in record.items() if key != "seconds"} for record in records}


def test_the_run_writes_one_record_per_file_equal_to_validate_corpus(small_corpus: dict[str, Any], first_run: dict[str, Any]) -> None:
    from polarcad.tools.corpus import validate_corpus

    result = first_run["result"]
    assert result.returncode == 1, result.stderr  # garbage.step is unreadable: not validated
    records = [json.loads(line) for line in first_run["lines"]]
    assert len(records) == small_corpus["files"] and len({r["path"] for r in records}) == len(records)
    statuses = {Path(r["path"]).name: r["status"] for r in records}
    assert statuses.pop("garbage.step") == statuses.pop("missing.step") == "unreadable", statuses
    assert set(statuses.values()) == {"ok"}, statuses
    expected = list(validate_corpus(small_corpus["inputs"], jobs=1))
    assert _without_seconds(records) == _without_seconds(expected)
    assert all(list(r) == list(e) for r, e in zip(sorted(records, key=str), sorted(expected, key=str), strict=True))


def test_the_summary_counts_match_the_records(small_corpus: dict[str, Any], first_run: dict[str, Any]) -> None:
    from polarcad.tools.corpus.summary import summarize

    records = [json.loads(line) for line in first_run["lines"]]
    out = first_run["result"].stdout
    files = small_corpus["files"]
    assert out.splitlines()[0].startswith(f"{files} files: {files - 2} ok, 0 with findings, 2 not validated; ")
    assert out == summarize(records).to_text()
    assert re.search(r"\n  unreadable +2\n", out) and "garbage.step" in out.split("not validated (2)")[1]
    assert "expected it to begin with 'ISO-10303-21;'" in " ".join(out.split("garbage.step")[-1].split())  # its message, wrapped
    page = (small_corpus["root"] / "s.html").read_text()
    cells = _cells(page)
    assert page.startswith("<!DOCTYPE html>") and cells[cells.index("ok") + 1] == str(files - 2)
    assert cells[cells.index("unreadable") + 1] == "2" and page == summarize(records).to_html()


def test_resume_runs_nothing_the_second_time(small_corpus: dict[str, Any], first_run: dict[str, Any]) -> None:
    root = small_corpus["root"]
    again = polarcad_command("validate", *small_corpus["inputs"], "--results", root / "r.jsonl", "--resume", "--jobs", "2")
    assert again.returncode == 1 and again.stdout == first_run["result"].stdout, again.stderr  # the whole corpus, as recorded
    assert (root / "r.jsonl").read_text().splitlines() == first_run["lines"]  # nothing run, nothing appended
    clean = [
        str(path)
        for path in sorted((root / "written").rglob("*"))
        if path.suffix.lower() in (".step", ".stp") and "garbage" not in path.name
    ]
    resumed = polarcad_command("validate", *clean, "--results", root / "r.jsonl", "--resume", "-q")
    assert resumed.returncode == 0 and resumed.stdout == "" and resumed.stderr == ""


def _cells(page: str) -> list[str]:
    return html_cells(page).cells


def test_a_local_dask_cluster_gives_the_same_records(small_corpus: dict[str, Any], first_run: dict[str, Any]) -> None:
    pytest.importorskip("dask.distributed")
    root = small_corpus["root"]
    result = polarcad_command("validate", *small_corpus["inputs"], "--scheduler", "local", "--workers", "2",
                              "--results", root / "cluster.jsonl")  # fmt: skip
    assert result.returncode == 1, result.stderr
    records = [json.loads(line) for line in (root / "cluster.jsonl").read_text().splitlines()]
    assert _without_seconds(records) == _without_seconds([json.loads(line) for line in first_run["lines"]])
    assert result.stdout.splitlines()[0].split("; ")[0] == first_run["result"].stdout.splitlines()[0].split("; ")[0]


def test_seeded_crash_hang_and_memory_are_recorded_and_the_run_goes_on(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:  # fmt: skip
    pytest.importorskip("OCP")
    import polarcad
    from tests.tools.corpus.faults import faults_enabled, seeded_corpus

    seeded_corpus(tmp_path / "corpus")
    polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]), tmp_path / "corpus" / "arc.step")
    results = tmp_path / "r.jsonl"
    with faults_enabled():
        code = cli.main(
            ["validate", str(tmp_path / "corpus"), "--jobs", "2", "--timeout", "6", "--memory", "2GiB", "--results", str(results)]
        )
    out = capsys.readouterr().out
    statuses = {Path(record["path"]).name: record["status"] for record in map(json.loads, results.read_text().splitlines())}
    assert statuses == {"arc.step": "ok", "crash.step": "crashed", "hang.step": "timed-out", "memory.step": "out-of-memory"}
    assert code == 1 and out.startswith("4 files: 1 ok, 0 with findings, 3 not validated; ")
    listed = out.split("not validated (3)")[1]
    assert "crashed: " in listed and "SIGSEGV" in listed and "stopped after 6 s (--timeout)" in listed and "out-of-memory: " in listed


def test_verbose_says_how_long_the_corpus_took(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    import polarcad.tools.corpus as corpus

    monkeypatch.setattr(corpus, "validate_corpus", lambda paths, **options: iter([record("a.step", "ok")]))
    assert cli.main(["validate", str(tmp_path), "--verbose"]) == 0
    assert re.fullmatch(r"validating the corpus: \d+\.\d\d s\n", capsys.readouterr().err)
    assert cli.main(["validate", str(tmp_path)]) == 0 and capsys.readouterr().err == ""


def test_json_gives_the_summary_as_data(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    import polarcad.tools.corpus as corpus
    from polarcad.tools.corpus.summary import summarize

    records = [record("a.step", "ok"), record("b.step", "findings", errors=2)]
    monkeypatch.setattr(corpus, "validate_corpus", lambda paths, **options: iter(records))
    assert cli.main(["validate", str(tmp_path), "--json", "-"]) == 1
    assert json.loads(capsys.readouterr().out) == summarize(records).to_dict()  # stdout holds the JSON only
    assert cli.main(["validate", str(tmp_path), "--json", str(tmp_path / "s.json")]) == 1
    assert capsys.readouterr().out == summarize(records).to_text()
    assert json.loads((tmp_path / "s.json").read_text())["by_status"]["findings"] == 1
