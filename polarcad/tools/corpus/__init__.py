"""Validate a corpus of STEP files, each file isolated in a process: :func:`validate_corpus`.

``polarcad validate PATH... --jobs N --results r.jsonl [--resume]`` calls it. The
files (:func:`~polarcad.tools.corpus.paths.expand_paths`: files, folders,
manifests) are validated as :func:`polarcad.tools.validate.validate_step` does,
each in an isolated validation process (:mod:`~polarcad.tools.corpus.pool`: a
hard time limit that kills the process, a memory cap, crashes recorded with
the signal's name; the run always goes on), on this machine (``jobs``
processes) or on a Dask cluster (``scheduler``,
:mod:`polarcad.tools.corpus.cluster`). Each file gives one record
(:mod:`~polarcad.tools.corpus.records`), yielded as it finishes and appended
to the JSON Lines ``results`` file at once; ``resume`` skips the files already
recorded there with the same SHA-256. The modules: ``paths`` (which files),
``records`` (the record, the results file), ``tasks`` (one file's task, what a
Dask worker runs), ``pool`` (the processes), ``worker`` (a process's main),
``cluster`` (Dask), ``summary`` (the table at the end).

>>> import tempfile, pathlib, polarcad
>>> with tempfile.TemporaryDirectory() as folder:
...     _ = polarcad.export_step(polarcad.BezierCurve([[0.0], [1.0]]), pathlib.Path(folder) / "a.step")
...     [(pathlib.Path(record["path"]).name, record["status"]) for record in validate_corpus([folder], timeout=60.0)]
[('a.step', 'ok')]
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Iterator, Mapping
from typing import Any

from polarcad.errors import InvalidParameterError
from polarcad.tools.corpus.paths import expand_paths
from polarcad.tools.corpus.records import STATUSES, ResultsWriter, recorded
from polarcad.tools.corpus.tasks import Task, make_task
from polarcad.tools.corpus.worker import VALIDATE_OPTIONS

__all__ = ["STATUSES", "OPTIONS", "corpus_options", "corpus_tasks", "validate_corpus"]

OPTIONS = ("timeout", "memory", *VALIDATE_OPTIONS)
"""The options of a corpus run (each file's task carries them)."""


def corpus_options(options: Mapping[str, Any], processes: int) -> dict[str, Any]:
    """The run's options, checked, with ``timeout`` and ``memory`` made explicit (the cap shared by ``processes``).

    Raises
    ------
    InvalidParameterError
        An unknown option, or a bad value (as :func:`~polarcad.tools.validate.validate_step` would say).

    Examples
    --------
    >>> corpus_options({"timeout": 5, "memory": None}, 2)
    {'timeout': 5.0, 'memory': None}
    >>> corpus_options({"colour": "red"}, 1)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: expected options among timeout, memory, tolerance, angle, corner_angle, ...
    """
    from polarcad.tools.corpus.pool import memory_option, timeout_option
    from polarcad.tools.validate import CORNER_ANGLE, DEVIATION_LIMIT, _checked_options

    unknown = sorted(set(options) - set(OPTIONS))
    if unknown:
        raise InvalidParameterError(f"expected options among {', '.join(OPTIONS)}, got {', '.join(unknown)}")
    _checked_options(options.get("deviation_limit", DEVIATION_LIMIT), options.get("angle"), options.get("corner_angle", CORNER_ANGLE),
                     options.get("tolerance"), options.get("select"), options.get("ignore"))
    chosen = {"timeout": timeout_option(dict(options)), "memory": memory_option(dict(options), processes)}
    return {**chosen, **{name: options[name] for name in VALIDATE_OPTIONS if name in options and options[name] is not None}}


def corpus_tasks(paths: Iterable[str | os.PathLike[str]], options: dict[str, Any], done: Mapping[tuple[str, str], Any]) -> Iterator[Task]:
    """The tasks of ``paths`` (files read and hashed one by one, as they are asked for), less those ``done`` holds.

    >>> [task.path for task in corpus_tasks(["a.step", "b.step"], {}, {("a.step", ""): {}})]
    ['b.step']
    """
    for path in paths:
        task = make_task(path, options)
        if (task.path, task.sha256) not in done:
            yield task


def validate_corpus(
    paths: Iterable[str | os.PathLike[str]],
    *,
    jobs: int = 1,
    results: str | os.PathLike[str] | None = None,
    resume: bool = False,
    scheduler: str | None = None,
    workers: int = 2,
    path_map: Mapping[str, str] | None = None,
    progress: bool = False,
    **options: Any,
) -> Iterator[dict[str, Any]]:
    """Validate every STEP file ``paths`` name, each in an isolated process: the records, as files finish.

    Parameters
    ----------
    paths : iterable of str or os.PathLike
        STEP files, folders (every ``*.step``/``*.stp`` below, any case) and
        manifests (one path a line), :func:`~polarcad.tools.corpus.paths.expand_paths`.
    jobs : int
        Validation processes at once on this machine (``scheduler`` None).
    results : str or os.PathLike, optional
        A JSON Lines file each record is appended to as it finishes (flushed).
    resume : bool
        Skip the files ``results`` already records with the same path and SHA-256.
    scheduler : str, optional
        None: this machine (``jobs`` processes); ``"local"``: a Dask
        ``LocalCluster`` of ``workers`` workers; else a Dask scheduler's address.
    workers : int
        The LocalCluster's workers (and how many share the memory default).
    path_map : mapping of str to str, optional
        Path prefixes as the cluster's workers see them (see :mod:`~polarcad.tools.corpus.cluster`).
    progress : bool
        A progress bar on stderr when it is a terminal.
    **options
        ``timeout`` (s per file, default :data:`polarcad.occt.STEP_TIMEOUT`),
        ``memory`` (bytes per process, None for no cap; default
        :func:`~polarcad.tools.corpus.pool.default_memory`) and
        :func:`~polarcad.tools.validate.validate_step`'s ``tolerance``,
        ``angle``, ``corner_angle``, ``deviation_limit``, ``strict``, ``select``, ``ignore``.

    Returns
    -------
    iterator of dict
        One record per file validated (:mod:`~polarcad.tools.corpus.records`),
        in the order they finish; the files skipped by ``resume`` give none.

    Raises
    ------
    InvalidParameterError
        A path given that does not exist, an unknown option or a bad value (raised
        at once, before any file is read). A bad file never raises: it is a record.

    Examples
    --------
    >>> validate_corpus(["/no/such.step"])
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: expected an existing STEP file, folder or manifest, got /no/such.step (it does not exist)
    """
    for count, name in ((jobs, "jobs"), (workers, "workers")):
        if isinstance(count, bool) or not isinstance(count, int) or count < 1:
            raise InvalidParameterError(f"{name} must be a whole number >= 1, got {count!r}")
    files = expand_paths(paths)
    chosen = corpus_options(options, jobs if scheduler is None else workers)
    if results is None and resume:
        raise InvalidParameterError("resume needs a results file (--results FILE.jsonl) to resume from, got none")
    done = recorded(results) if resume and results is not None else {}
    writer = None if results is None else ResultsWriter(results)
    recorded_paths = {path for path, _ in done}  # for the bar's total only (a file changed since is validated again)
    expected = sum(1 for file in files if os.fspath(file) not in recorded_paths)
    return _run(corpus_tasks(files, chosen, done), expected, writer, jobs, scheduler, workers, path_map, progress, chosen)


def _run(
    tasks: Iterator[Task], expected: int, writer: ResultsWriter | None, jobs: int, scheduler: str | None, workers: int,
    path_map: Mapping[str, str] | None, progress: bool, options: dict[str, Any],
) -> Iterator[dict[str, Any]]:
    if scheduler is None:
        from polarcad.tools.corpus.pool import Pool

        records: Iterator[dict[str, Any]] = Pool(jobs, options).map_unordered(tasks)
    else:
        from polarcad.tools.corpus.cluster import run_on_cluster

        records = run_on_cluster(tasks, scheduler, workers=workers, path_map=path_map, progress=progress)
    try:
        for record in _shown(records, max(0, expected), progress):
            if writer is not None:
                writer.write(record)
            yield record
    finally:
        close = getattr(records, "close", None)
        if close is not None:
            close()
        if writer is not None:
            writer.close()


def _shown(records: Iterator[dict[str, Any]], expected: int, progress: bool) -> Iterator[dict[str, Any]]:
    """``records`` behind a progress bar (``progress`` and a terminal) of ``expected`` files."""
    if not progress:
        yield from records
        return
    import sys

    from polarcad.tools.progress import _tqdm

    tqdm = _tqdm(sys.stderr, True)
    if tqdm is None:
        yield from records
        return
    with tqdm(total=expected, desc="validating files", unit="file", leave=False, file=sys.stderr) as shown:
        for record in records:
            shown.update(1)
            yield record
