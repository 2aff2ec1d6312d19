"""Corpus validation on a Dask LocalCluster of 2 workers (skipped without dask.distributed or OCP).

One LocalCluster serves the module (started with the seeded faults enabled, so its workers' validation
processes carry them); ``"local"`` starts clusters of its own in two tests. The shared corpus's small files
join the corpus when ``../shared/corpus`` is there.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import socket
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

distributed = pytest.importorskip("distributed")
pytest.importorskip("OCP")

import polarcad
from polarcad.errors import InvalidParameterError, MissingDependencyError, StepError
from polarcad.tools.corpus import cluster as cluster_module
from polarcad.tools.corpus import corpus_options, validate_corpus
from polarcad.tools.corpus.cluster import map_path, run_on_cluster
from polarcad.tools.corpus.tasks import Task, make_task
from tests.occt import step_support as support
from tests.tools.corpus import faults

CORPUS = Path(__file__).resolve().parents[3] / ".." / "shared" / "corpus"
SHARED = ("ug19_io1.stp", "catia5_sg1.stp", "fusion_atf106_two_ellipses.step")
"""Three small files of other systems (18, 24 and 13 kB)."""

OPTIONS = {"timeout": 60.0, "tolerance": 1e-14}
"""A tolerance finer than OCCT writer's 12 digits: lossy.step has a warning."""


def timeless(records: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The records sorted by path, without their "seconds"."""
    return sorted(({key: value for key, value in record.items() if key != "seconds"} for record in records), key=lambda r: r["path"])


@pytest.fixture(scope="module")
def corpus(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A folder: polarcad's lossless export, OCCT's 12-digit one, a garbage file, and the shared corpus's small files."""
    folder = tmp_path_factory.mktemp("corpus")
    curves = support.wiggly_curves()
    polarcad.export_step(curves, folder / "good.step")
    support.default_writer(support.compound([polarcad.to_topods_edge(curve) for curve in curves]), folder / "lossy.step")
    (folder / "garbage.stp").write_bytes(b"\x00\x01 not a step file at all \xff" * 50)
    for name in SHARED:
        if (CORPUS / name).is_file():
            shutil.copyfile(CORPUS / name, folder / name)
    return folder


def files_of(folder: Path) -> list[Path]:
    return sorted(path for path in folder.iterdir() if path.suffix.lower() in (".step", ".stp"))


def tasks_of(paths: list[Path], **options: Any) -> list[Task]:
    """The tasks of ``paths`` with the run's options as validate_corpus makes them (2 processes share the memory default)."""
    chosen = corpus_options({**OPTIONS, **options}, 2)
    return [make_task(path, chosen) for path in paths]


@pytest.fixture(scope="module")
def seeded(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, Path]]:
    """The seeded crash, hang and memory files; the faults enabled for the whole module (the cluster's workers too)."""
    with faults.faults_enabled():
        yield faults.seeded_corpus(tmp_path_factory.mktemp("seeded"))


@pytest.fixture(scope="module")
def client(seeded: dict[str, Path]) -> Iterator[Any]:
    """A client of the module's LocalCluster: 2 one-thread worker processes, no dashboard."""
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address="127.0.0.1:0", worker_dashboard_address=None
        ) as cluster,
        distributed.Client(cluster, set_as_default=False) as client,
    ):
        yield client


@pytest.fixture(scope="module")
def local_records(corpus: Path, seeded: dict[str, Path]) -> list[dict[str, Any]]:
    """The records of the local process pool (``jobs=2``)."""
    return list(validate_corpus([corpus], jobs=2, **OPTIONS))


def children() -> set[int]:
    """The live processes below this one, less multiprocessing's resource tracker (started once, it lives as long as this one)."""
    import psutil

    found = set()
    for child in psutil.Process().children(recursive=True):
        try:
            if child.status() != psutil.STATUS_ZOMBIE and "resource_tracker" not in " ".join(child.cmdline()):
                found.add(child.pid)
        except psutil.NoSuchProcess:  # ended while listed
            pass
    return found


def test_a_local_cluster_gives_the_records_of_the_local_pool_and_is_closed_after(corpus: Path, local_records: list[dict[str, Any]]) -> None:
    before = children()
    records = list(run_on_cluster(iter(tasks_of(files_of(corpus))), "local", workers=2))
    assert timeless(records) == timeless(local_records)
    statuses = {Path(record["path"]).name: record["status"] for record in records}
    assert statuses["good.step"] == "ok" and statuses["garbage.stp"] == "unreadable" and statuses["lossy.step"] == "findings"
    assert len(records) == len(files_of(corpus)) >= 3
    assert children() <= before  # the cluster's worker processes (and their validation processes) are gone


def test_stopping_early_closes_the_local_cluster(tmp_path: Path) -> None:
    before = children()
    missing = tasks_of([tmp_path / f"missing-{index}.step" for index in range(3)])  # records at once, no validation process
    records = run_on_cluster(iter(missing), "local", workers=1)
    first = next(records)
    assert first["status"] == "unreadable" and "No such file or directory" in first["message"]
    assert children() > before  # the cluster's processes
    records.close()
    assert children() <= before


def test_an_address_gives_the_same_records_and_nothing_is_sent_as_bytes(
    client: Any, corpus: Path, local_records: list[dict[str, Any]], monkeypatch: pytest.MonkeyPatch
) -> None:
    resent = spy_resend(monkeypatch)
    records = list(validate_corpus([corpus], scheduler=client.scheduler.address, **OPTIONS))
    assert timeless(records) == timeless(local_records) and resent == []


def spy_resend(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """The paths whose tasks are sent again with their bytes, as they are."""
    resent: list[str] = []
    original = cluster_module._Stream._resend

    def resend(self: Any, task: Any, sent: Any) -> Any:
        resent.append(task.path)
        return original(self, task, sent)

    monkeypatch.setattr(cluster_module._Stream, "_resend", resend)
    return resent


def test_workers_that_cannot_read_the_paths_get_the_bytes_and_give_the_same_records(
    client: Any, corpus: Path, local_records: list[dict[str, Any]], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    resent = spy_resend(monkeypatch)
    missing = tmp_path / "not-mounted-here"
    tasks = tasks_of(files_of(corpus))
    records = list(run_on_cluster(tasks, client.scheduler.address, path_map={os.fspath(corpus): os.fspath(missing)}))
    assert timeless(records) == timeless(local_records)
    assert sorted(resent) == sorted(task.path for task in tasks)
    assert not any(os.fspath(missing) in str(record["message"]) for record in records)


def test_a_path_map_to_another_mount_reads_there_without_bytes(
    client: Any, corpus: Path, local_records: list[dict[str, Any]], monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    resent = spy_resend(monkeypatch)
    mount = tmp_path / "mount"
    mount.symlink_to(corpus, target_is_directory=True)
    tasks = tasks_of(files_of(corpus))
    records = list(run_on_cluster(tasks, client.scheduler.address, path_map={os.fspath(corpus): os.fspath(mount)}))
    assert timeless(records) == timeless(local_records) and resent == []


def test_crashing_hanging_and_memory_hungry_files_are_recorded_and_no_dask_worker_restarts(
    client: Any, corpus: Path, seeded: dict[str, Path]
) -> None:
    workers = client.run(os.getpid)
    assert len(workers) == 2
    # the hang costs its whole time limit: a short one for it alone (the memory fault takes 2-5 s to fill 2 GiB)
    others = [seeded["crash"], seeded["memory"], corpus / "good.step"]
    tasks = [*tasks_of([seeded["hang"]], timeout=3.0, memory=2 << 30), *tasks_of(others, memory=2 << 30)]
    records = {Path(record["path"]).name: record for record in run_on_cluster(tasks, client.scheduler.address)}
    assert {name: record["status"] for name, record in records.items()} == {
        "crash.step": "crashed", "hang.step": "timed-out", "memory.step": "out-of-memory", "good.step": "ok",
    }
    assert records["crash.step"]["signal"] == "SIGSEGV" and "SIGSEGV" in records["crash.step"]["message"]
    assert records["hang.step"]["message"] == "stopped after 3 s (--timeout)" and "2 GiB" in records["memory.step"]["message"]
    assert client.run(os.getpid) == workers  # the same two Dask worker processes: none died or was restarted


def test_a_file_gone_or_changed_since_it_was_hashed(client: Any, tmp_path: Path) -> None:
    gone = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.0]]), tmp_path / "gone.step")
    changed = polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 0.0]]), tmp_path / "changed.step")
    tasks = tasks_of([gone, changed])
    gone.unlink()
    polarcad.export_step(polarcad.BezierCurve([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]), changed)  # other bytes: the worker asks for them
    mapping = {os.fspath(tmp_path / "gone.step"): os.fspath(tmp_path / "not-here.step")}
    records = {Path(record["path"]).name: record for record in run_on_cluster(tasks, client.scheduler.address, path_map=mapping)}
    assert (records["gone.step"]["status"], records["gone.step"]["sha256"]) == ("unreadable", tasks[0].sha256)
    assert records["gone.step"]["message"] == f"cannot read the STEP file {gone}: No such file or directory"
    data = changed.read_bytes()
    assert records["changed.step"]["status"] == "ok" and records["changed.step"]["sha256"] != tasks[1].sha256
    assert (records["changed.step"]["size"], records["changed.step"]["sha256"]) == (len(data), hashlib.sha256(data).hexdigest())


class FailedFuture:
    """A Dask future that ended with ``error`` (or in another state than finished)."""

    def __init__(self, error: BaseException | None, status: str = "error") -> None:
        self.error, self.status = error, status

    def exception(self) -> BaseException | None:
        return self.error


def test_a_task_that_fails_on_the_cluster() -> None:
    task = tasks_of([Path("/data/a.step")])[0]._replace(size=10, sha256="ab")
    stream = object.__new__(cluster_module._Stream)
    killed = stream._failed(task, FailedFuture(distributed.KilledWorker("key", None, 2)))
    assert (killed["status"], killed["path"], killed["sha256"], killed["signal"]) == ("crashed", "/data/a.step", "ab", None)
    assert killed["message"] == "the Dask workers running it died (3 attempts, KilledWorker): their logs say why"
    with pytest.raises(MissingDependencyError, match="expected polarcad, with OCP, importable on every worker"):
        stream._failed(task, FailedFuture(ModuleNotFoundError("No module named 'polarcad'")))
    with pytest.raises(StepError, match=r"validating /data/a.step on the Dask cluster failed on the worker: RuntimeError: bug"):
        stream._failed(task, FailedFuture(RuntimeError("bug")))
    with pytest.raises(StepError, match="was cancelled"):
        stream._failed(task, FailedFuture(None, "cancelled"))


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


def test_an_address_with_no_scheduler_fails_fast_naming_it() -> None:
    address = f"tcp://127.0.0.1:{free_port()}"
    records = run_on_cluster([], address, connect_timeout=1.0)
    with pytest.raises(InvalidParameterError, match=f"expected a running Dask scheduler at {address}"):
        next(records)


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        (("", {}), "scheduler must be 'local' or a Dask scheduler's address"),
        (("local", {"workers": 0}), "workers must be a whole number of at least 1"),
        (("local", {"workers": True}), "workers must be a whole number of at least 1"),
        (("local", {"path_map": ["/a"]}), "path_map must be a mapping"),
        (("local", {"path_map": {"": "/b"}}), "path_map must map non-empty path prefixes"),
        (("local", {"connect_timeout": 0.0}), "connect_timeout must be a number of seconds"),
        (("local", {"connect_timeout": float("nan")}), "connect_timeout must be a number of seconds"),
    ],
)
def test_bad_arguments_are_refused_at_once(arguments: tuple[str, dict[str, Any]], message: str) -> None:
    scheduler, keywords = arguments
    with pytest.raises(InvalidParameterError, match=message):
        run_on_cluster([], scheduler, **keywords)


def test_without_distributed_the_error_names_the_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "distributed", None)
    with pytest.raises(MissingDependencyError, match=r"polarcad\[dask\]"):
        run_on_cluster([], "local")


@pytest.mark.parametrize(
    ("path", "mapping", "expected"),
    [
        ("/data/a.step", {"/data": "/mnt"}, "/mnt/a.step"),
        ("/data/sub/a.step", {"/data": "/mnt", "/data/sub": "/other"}, "/other/a.step"),
        ("/data", {"/data/": "/mnt/"}, "/mnt/"),
        ("/database/a.step", {"/data": "/mnt"}, "/database/a.step"),
        ("/data/a.step", {}, "/data/a.step"),
        ("/data/a.step", None, "/data/a.step"),
        ("/data/a.step", {"/": "/mnt"}, "/mnt/data/a.step"),
    ],
)
def test_map_path_replaces_the_longest_whole_folder_prefix(path: str, mapping: dict[str, str] | None, expected: str) -> None:
    assert map_path(path, mapping) == expected


def test_map_path_matches_a_relative_path_as_absolute_too(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    assert map_path("corpus/a.step", {os.fspath(tmp_path / "corpus"): "/mnt/corpus"}) == "/mnt/corpus/a.step"
    assert map_path("corpus/a.step", {"corpus": "/mnt/corpus"}) == "/mnt/corpus/a.step"
