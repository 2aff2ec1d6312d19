"""Corpus validation on a Dask cluster: the per-file tasks of :mod:`polarcad.tools.corpus.tasks`, run by Dask workers.

:func:`run_on_cluster` is what ``polarcad validate --scheduler ADDRESS|local`` and
:func:`polarcad.tools.corpus.validate_corpus` (``scheduler=``) call. Each file is one
Dask task, :func:`polarcad.tools.corpus.tasks.run_task`, which validates it in an
isolated process of the Dask worker (a fresh ``python -P``, with its own time limit
and memory cap): a file that crashes, hangs or exhausts the memory of that process
is recorded as such, and the Dask worker itself lives on (it runs no OCCT). The
records stream back as they finish, in the order they finish.

* ``"local"`` starts a :class:`distributed.LocalCluster` of ``workers`` processes
  with one thread each (no fixed ports: the scheduler and its HTTP routes on free
  ports of 127.0.0.1), and closes it at the end,
  also when the caller stops early, on an error, or on Ctrl-C;
* any other string is the address of a running scheduler (``tcp://host:8786``);
  a scheduler that does not answer within :data:`CONNECT_TIMEOUT` seconds is an
  :class:`~polarcad.InvalidParameterError` naming the address.

No shared filesystem is assumed. A task goes out with the file's path, size and
sha256 and no bytes; a worker that cannot read the path, or reads other bytes
(another sha256), answers ``need-bytes``, and the task is sent again with the
file's bytes, read here (:meth:`distributed.Client.scatter`: the bytes are data
held by a worker, not part of the task's graph, which Dask keeps small). ``path_map`` ({prefix here:
prefix on the workers}) rewrites the paths first, for clusters that mount the
corpus under another folder (:func:`map_path`). Either way a record names the
file by its path here.

At most a window of tasks is in flight (:data:`WINDOW` and :data:`PER_THREAD`
times the cluster's threads): the tasks (a generator that reads and hashes each
file) are consumed as records come back, so a corpus of a million files holds a
few dozen tasks in memory, not a million, and the first records come back at once.

``dask.distributed`` is the optional extra ``polarcad[dask]``; without it,
:func:`run_on_cluster` raises :class:`~polarcad.MissingDependencyError`.
"""

from __future__ import annotations

import hashlib
import os
import time
import uuid
from collections.abc import Iterable, Iterator, Mapping
from contextlib import contextmanager, suppress
from typing import TYPE_CHECKING, Any

from polarcad.errors import InvalidParameterError, MissingDependencyError, StepError

if TYPE_CHECKING:
    from polarcad.tools.corpus.tasks import Task

__all__ = ["CONNECT_TIMEOUT", "WINDOW", "PER_THREAD", "run_on_cluster", "map_path"]

CONNECT_TIMEOUT = 10.0
"""Seconds to wait for a scheduler given by its address before giving up."""

WINDOW = 16
"""The fewest tasks kept in flight (the cluster may have no worker yet, e.g. SLURM jobs still queued)."""

PER_THREAD = 4
"""Tasks kept in flight per worker thread of the cluster (re-counted every :data:`_RECOUNT` seconds)."""

_RECOUNT = 5.0
_DASHBOARD = "127.0.0.1:0"  # any free port, this machine only (None would still try 8787 for the scheduler's HTTP routes)
_PREFIX = "polarcad-validate"  # the tasks' key prefix: their group on Dask's dashboard


def _distributed() -> Any:
    """The ``distributed`` package, or the MissingDependencyError that names the extra."""
    try:
        import distributed
    except ImportError as error:
        raise MissingDependencyError(
            f"a Dask cluster (--scheduler, scheduler=) needs dask.distributed, which cannot be imported ({error}): "
            'pip install "polarcad[dask]" (in a clone of polarcad: pip install ".[dask]")'
        ) from None
    return distributed


def _checked_map(path_map: Mapping[str, str] | None) -> dict[str, str]:
    if path_map is None:
        return {}
    if not isinstance(path_map, Mapping):
        raise InvalidParameterError(f"path_map must be a mapping {{prefix here: prefix on the workers}}, got {path_map!r}")
    checked = {}
    for here, there in path_map.items():
        if not isinstance(here, (str, os.PathLike)) or not isinstance(there, (str, os.PathLike)) or not os.fspath(here):
            raise InvalidParameterError(f"path_map must map non-empty path prefixes to path prefixes, got {here!r}: {there!r}")
        checked[os.fspath(here)] = os.fspath(there)
    return checked


def _under(path: str, prefix: str) -> str | None:
    """The rest of ``path`` after the folder ``prefix`` ("" for the prefix itself), or None when it is not under it."""
    stripped = prefix.rstrip("/" + os.sep) or prefix[:1]
    if path in (prefix, stripped):
        return ""
    for separator in {"/", os.sep}:
        head = stripped if stripped.endswith(separator) else stripped + separator
        if path.startswith(head):
            return path[len(head) :]
    return None


def map_path(path: str, path_map: Mapping[str, str] | None) -> str:
    """The path a worker reads for the file ``path``: its longest matching prefix of ``path_map`` replaced.

    A prefix matches the path itself or a folder above it (``/data`` matches
    ``/data/a.step``, not ``/database/a.step``). A relative path is matched as
    given, then as an absolute path. No match: the path as it is (the worker
    tries it, and asks for the bytes when it cannot read it).

    Parameters
    ----------
    path : str
        A file's path here, as the corpus expanded it.
    path_map : mapping of str to str, optional
        ``{prefix here: prefix on the workers}``.

    Examples
    --------
    >>> map_path("/data/corpus/a.step", {"/data/corpus": "/mnt/corpus", "/data": "/other"})
    '/mnt/corpus/a.step'
    >>> map_path("/database/a.step", {"/data": "/mnt"})
    '/database/a.step'
    >>> map_path("/data/a.step", {"/data/": "s3fs/data"})
    's3fs/data/a.step'
    """
    mapping = _checked_map(path_map)
    candidates = [path] if os.path.isabs(path) else [path, os.path.abspath(path)]
    for candidate in candidates:
        for here in sorted(mapping, key=len, reverse=True):
            rest = _under(candidate, here)
            if rest is not None:
                there = mapping[here]
                if not rest:
                    return there
                return there + rest if there.endswith(("/", os.sep)) else there + "/" + rest
    return path


def _checked_scheduler(scheduler: object, workers: object) -> str:
    if not isinstance(scheduler, str) or not scheduler.strip():
        raise InvalidParameterError(f"scheduler must be 'local' or a Dask scheduler's address (tcp://host:8786), got {scheduler!r}")
    if scheduler == "local" and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise InvalidParameterError(f"workers must be a whole number of at least 1 for a local Dask cluster, got {workers!r}")
    return scheduler


@contextmanager
def _connected(scheduler: str, workers: int, connect_timeout: float, progress: bool) -> Iterator[Any]:
    """A client of a new LocalCluster ("local", closed at the end) or of the scheduler at ``scheduler``."""
    from polarcad.tools.progress import working

    distributed = _distributed()
    if scheduler == "local":
        with working(f"starting a local Dask cluster of {workers} workers", enabled=progress):
            try:
                cluster = distributed.LocalCluster(
                    n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=_DASHBOARD, worker_dashboard_address=None
                )
            except Exception as error:  # a worker that cannot start: Dask's RuntimeError, an OSError
                raise StepError(f"cannot start a local Dask cluster of {workers} workers: {type(error).__name__}: {error}") from None
        with cluster, distributed.Client(cluster, set_as_default=False) as client:
            yield client
        return
    with working(f"connecting to the Dask scheduler at {scheduler}", enabled=progress):
        try:
            client = distributed.Client(scheduler, timeout=connect_timeout, set_as_default=False)
        except (OSError, TimeoutError, ValueError, TypeError) as error:
            raise InvalidParameterError(
                f"expected a running Dask scheduler at {scheduler} (as `dask scheduler` prints: tcp://host:8786), "
                f"got no answer within {connect_timeout:g} s: {type(error).__name__}: {error}"
            ) from None
    with client:
        yield client


def run_on_cluster(
    tasks: Iterable[Task],
    scheduler: str,
    *,
    workers: int = 2,
    path_map: Mapping[str, str] | None = None,
    progress: bool = False,
    connect_timeout: float = CONNECT_TIMEOUT,
) -> Iterator[dict[str, Any]]:
    """Validate each task's file on a Dask cluster; the records as they finish.

    Parameters
    ----------
    tasks : iterable of Task
        The files (:func:`polarcad.tools.corpus.tasks.make_task`), consumed as
        the cluster has room for them; sent without their bytes.
    scheduler : str
        ``"local"``: a new LocalCluster of ``workers`` one-thread processes,
        closed at the end; else the address of a running scheduler.
    workers : int
        The local cluster's processes (ignored with an address).
    path_map : mapping of str to str, optional
        ``{prefix here: prefix on the workers}`` (:func:`map_path`), for workers
        that see the corpus under another folder; records keep the paths here.
    progress : bool
        Show the cluster's start (or the connection) on a terminal.
    connect_timeout : float
        Seconds to wait for the scheduler at an address.

    Returns
    -------
    iterator of dict
        One record per task (:mod:`polarcad.tools.corpus.records`), in the order
        they finish. The cluster is started (or connected to) on the first
        ``next``; closing the iterator closes it.

    Raises
    ------
    InvalidParameterError
        A bad ``scheduler``, ``workers``, ``path_map`` or ``connect_timeout`` (at
        once); no scheduler answering at the address (on the first ``next``).
    MissingDependencyError
        ``dask.distributed`` is not installed (``polarcad[dask]``; at once).
    StepError
        A local cluster that cannot start; a task that failed on a worker for
        another reason than its file (a bug, another environment there).

    Examples
    --------
    >>> run_on_cluster([], "local", workers=0)
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: workers must be a whole number of at least 1 for a local Dask cluster, got 0
    """
    scheduler = _checked_scheduler(scheduler, workers)
    mapping = _checked_map(path_map)
    if isinstance(connect_timeout, bool) or not isinstance(connect_timeout, (int, float)) or not 0 < connect_timeout < 1e6:
        raise InvalidParameterError(f"connect_timeout must be a number of seconds in (0, 1e6), got {connect_timeout!r}")
    _distributed()  # missing: said at once, not at the first record
    return _records(tasks, scheduler, workers, mapping, progress, float(connect_timeout))


def _records(
    tasks: Iterable[Task], scheduler: str, workers: int, mapping: dict[str, str], progress: bool, connect_timeout: float
) -> Iterator[dict[str, Any]]:
    with _connected(scheduler, workers, connect_timeout, progress) as client:
        yield from _Stream(client, tasks, mapping).records()


class _Stream:
    """The tasks in flight on one client: submitted in a window, resent with bytes when asked, their records."""

    def __init__(self, client: Any, tasks: Iterable[Task], mapping: dict[str, str]) -> None:
        from polarcad.tools.corpus.tasks import run_task

        self.client, self.mapping, self.run_task = client, mapping, run_task
        self.pending = iter(tasks)
        self.run = uuid.uuid4().hex[:12]
        self.count = 0
        self.flying: dict[str, tuple[Task, Task, Any]] = {}  # key -> (the task, the task sent, the future)
        self.window, self.recounted = WINDOW, -float("inf")
        self.completed = _distributed().as_completed(loop=client.loop, with_results=True, raise_errors=False)

    def _refill(self) -> None:
        if time.monotonic() - self.recounted > _RECOUNT:
            self.recounted = time.monotonic()
            self.window = max(WINDOW, PER_THREAD * sum(self.client.nthreads().values()))
        while len(self.flying) < self.window:
            task = next(self.pending, None)
            if task is None:
                return
            self._submit(task, task._replace(path=map_path(task.path, self.mapping), data=None))

    def _submit(self, task: Task, sent: Task) -> None:
        self.count += 1
        key = f"{_PREFIX}-{self.run}-{self.count}"
        # a Task is a tuple: scattered alone, each field would become a future of its own
        argument = sent if sent.data is None else self.client.scatter([sent], hash=False)[0]
        future = self.client.submit(self.run_task, argument, pure=False, key=key)
        self.flying[future.key] = (task, sent if sent.data is None else sent._replace(data=b""), future)  # the bytes: not kept here
        self.completed.add(future)

    def records(self) -> Iterator[dict[str, Any]]:
        try:
            self._refill()
            for future, result in self.completed:
                task, sent, _ = self.flying.pop(future.key)
                if future.status != "finished":
                    result = self._failed(task, future)
                if result.get("status") == "need-bytes":
                    result = self._resend(task, sent)
                if result is not None:
                    yield _restored(result, task, sent)
                future.release()
                self._refill()
        finally:
            if self.flying:  # stopped early: the cluster (a shared one) forgets what is still queued
                with suppress(Exception):  # a client already cut off: nothing to cancel, and the first error stands
                    self.client.cancel([future for _, _, future in self.flying.values()])

    def _resend(self, task: Task, sent: Task) -> dict[str, Any] | None:
        """Send ``task`` again with its bytes, read here; the unreadable record when they cannot be read now."""
        from polarcad.tools.corpus.tasks import UNREADABLE_OPTION, unreadable_record

        if sent.data is not None:
            raise StepError(f"a Dask worker asked again for the bytes of {task.path}, sent with them (expected its record)")
        try:
            with open(task.path, "rb") as stream:
                data = stream.read()
        except OSError as error:  # gone since it was hashed
            reason = f"cannot read the STEP file {task.path}: {error.strerror or error}"
            return unreadable_record(task._replace(options={**task.options, UNREADABLE_OPTION: reason}))
        # changed since it was hashed: the record names the bytes validated
        task = task._replace(size=len(data), sha256=hashlib.sha256(data).hexdigest())
        self._submit(task, task._replace(data=data))
        return None

    def _failed(self, task: Task, future: Any) -> dict[str, Any]:
        if future.status != "error":
            raise StepError(f"the Dask task validating {task.path} was {future.status} (expected its record): the scheduler lost it")
        from polarcad.tools.corpus.records import make_record

        error = future.exception()
        if isinstance(error, _distributed().KilledWorker):  # the Dask workers died running it (and its retries)
            attempts = int(getattr(error, "allowed_failures", 0)) + 1
            message = f"the Dask workers running it died ({attempts} attempts, KilledWorker): their logs say why"
            return make_record(task.path, task.size, task.sha256, "crashed", message=message)
        if isinstance(error, ImportError):
            raise MissingDependencyError(
                f"a Dask worker cannot run polarcad's validation of {task.path}: {error} "
                "(expected polarcad, with OCP, importable on every worker: the same environment as here)"
            ) from None
        raise StepError(f"validating {task.path} on the Dask cluster failed on the worker: {type(error).__name__}: {error}")


def _restored(record: dict[str, Any], task: Task, sent: Task) -> dict[str, Any]:
    """The record under the path here (a worker read it under a mapped path)."""
    if sent.path != task.path:
        record = dict(record)
        record["path"] = task.path
        if isinstance(record.get("message"), str):
            record["message"] = record["message"].replace(sent.path, task.path)
    return record
