"""The record of one file of a corpus run, and the JSON Lines file that keeps them.

A record is a plain dict, JSON-ready, its keys always in the order of
:data:`FIELDS`:

==============  ==============================================================================
key             value
==============  ==============================================================================
``path``        the file as the run named it (``os.fspath`` of the expanded path)
``size``        its size in bytes (0 when it could not be read)
``sha256``      the hex SHA-256 of its bytes ("" when it could not be read)
``status``      one of :data:`STATUSES`: ``ok`` (validated, no error or warning finding;
                info findings are listed but stay ok), ``findings`` (validated, at least one
                error or warning), ``unreadable`` (not a STEP file OCCT can read, or missing),
                ``crashed`` (the process validating it died), ``timed-out`` (stopped at the
                time limit), ``out-of-memory`` (it ran out of memory under the cap)
``findings``    ``{check: {severity: count}}`` (empty when none, or when not validated)
``errors``      the number of error findings; ``warnings`` the number of warnings
``edges``       the number of curve edges checked (None when not validated)
``message``     why a file was not validated (None when it was)
``signal``      the signal that killed the process (``"SIGSEGV"``), else None
``seconds``     wall-clock seconds of this file in its worker
``polarcad``    polarcad's version; ``occt`` the OCP/OCCT version (None when unknown)
==============  ==============================================================================

Two runs of the same file with the same options give the same record apart
from ``seconds``. :class:`ResultsWriter` appends records to a JSON Lines file,
one whole line each, flushed as it is written; :func:`recorded` reads such a
file back (for ``--resume``), skipping a truncated last line.

>>> record = make_record("a.step", 10, "ab", "unreadable", message="no STEP file")
>>> list(record)[:4], record["findings"], record["edges"]
(['path', 'size', 'sha256', 'status'], {}, None)
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from pathlib import Path
from typing import IO, Any

import polarcad
from polarcad.errors import InvalidParameterError

__all__ = [
    "STATUSES",
    "VALIDATED",
    "FIELDS",
    "make_record",
    "finding_counts",
    "report_record",
    "ResultsWriter",
    "recorded",
]

STATUSES = ("ok", "findings", "unreadable", "crashed", "timed-out", "out-of-memory")
"""Every status a record can have."""

VALIDATED = ("ok", "findings")
"""The statuses of files that were validated (their findings are counted)."""

FIELDS = ("path", "size", "sha256", "status", "findings", "errors", "warnings", "edges", "message", "signal", "seconds",
          "polarcad", "occt")
"""A record's keys, in order."""


def make_record(
    path: str,
    size: int,
    sha256: str,
    status: str,
    *,
    findings: Mapping[str, Mapping[str, int]] | None = None,
    edges: int | None = None,
    message: str | None = None,
    signal: str | None = None,
    seconds: float = 0.0,
    occt: str | None = None,
) -> dict[str, Any]:
    """A record (see the module docstring); ``errors`` and ``warnings`` are counted from ``findings``.

    Raises
    ------
    InvalidParameterError
        ``status`` is not one of :data:`STATUSES`.

    Examples
    --------
    >>> record = make_record("a.step", 1, "00", "findings", findings={"c0-gap": {"error": 2}, "g1-gap": {"warning": 1}}, edges=4)
    >>> record["errors"], record["warnings"], record["signal"]
    (2, 1, None)
    >>> make_record("a.step", 1, "00", "fine")
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: expected a status among ok, findings, unreadable, crashed, timed-out, out-of-memory, got 'fine'
    """
    if status not in STATUSES:
        raise InvalidParameterError(f"expected a status among {', '.join(STATUSES)}, got {status!r}")
    counts = {check: dict(sorted(by_severity.items())) for check, by_severity in sorted((findings or {}).items())}
    return {
        "path": path,
        "size": int(size),
        "sha256": sha256,
        "status": status,
        "findings": counts,
        "errors": sum(by_severity.get("error", 0) for by_severity in counts.values()),
        "warnings": sum(by_severity.get("warning", 0) for by_severity in counts.values()),
        "edges": edges,
        "message": message,
        "signal": signal,
        "seconds": round(float(seconds), 6),
        "polarcad": polarcad.__version__,
        "occt": occt,
    }


def finding_counts(findings: Any) -> dict[str, dict[str, int]]:
    """``{check: {severity: count}}`` of a report's findings (objects with ``check`` and ``severity``).

    >>> from polarcad.tools.validate import Finding
    >>> finding_counts([Finding("c0-gap", "..."), Finding("c0-gap", "..."), Finding("occt-reader", "...", severity="info")])
    {'c0-gap': {'error': 2}, 'occt-reader': {'info': 1}}
    """
    counts: dict[str, dict[str, int]] = {}
    for finding in findings:
        by_severity = counts.setdefault(finding.check, {})
        by_severity[finding.severity] = by_severity.get(finding.severity, 0) + 1
    return counts


def report_record(path: str, size: int, sha256: str, report: Any, *, seconds: float, occt: str | None) -> dict[str, Any]:
    """The record of a validated file from its :class:`~polarcad.tools.validate.Report`.

    >>> import tempfile, pathlib, polarcad
    >>> from polarcad.tools.validate import validate_step
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     report = validate_step(polarcad.export_step(polarcad.BezierCurve([[0.0], [1.0]]), pathlib.Path(folder) / "a.step"))
    >>> record = report_record("a.step", 100, "00", report, seconds=0.5, occt=report.occt)
    >>> record["status"], record["edges"], record["findings"]
    ('ok', 1, {})
    """
    counts = finding_counts(report.findings)
    serious = any(severity in ("error", "warning") for by_severity in counts.values() for severity in by_severity)
    return make_record(
        path, size, sha256, "findings" if serious else "ok", findings=counts, edges=len(report.edges), seconds=seconds, occt=occt
    )


class ResultsWriter:
    r"""Appends records to a JSON Lines file: one whole line per record, flushed at once (a context manager).

    A file whose last line was cut short (a run killed while writing) gets a
    newline first, so the cut line stays alone (:func:`recorded` skips it).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     results = pathlib.Path(folder) / "r.jsonl"
    ...     _ = results.write_text('{"path": "a.st')
    ...     with ResultsWriter(results) as writer:
    ...         writer.write(make_record("b.step", 1, "00", "unreadable", message="no"))
    ...     [record["path"] for record in recorded(results).values()], results.read_text().count("\n")
    (['b.step'], 2)
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(os.fspath(path))
        try:
            self.stream: IO[str] = self.path.open("a+", encoding="utf-8")
            self.stream.seek(0, os.SEEK_END)
            if self.stream.tell() > 0:
                self.stream.seek(self.stream.tell() - 1)
                last = self.stream.read(1)
                if last != "\n":
                    self.stream.write("\n")
                    self.stream.flush()
        except (OSError, UnicodeDecodeError) as error:
            raise InvalidParameterError(f"expected a results file (JSON Lines) that can be written at {self.path}, got: {error}") from None

    def write(self, record: Mapping[str, Any]) -> None:
        """Append ``record`` as one line and flush it."""
        self.stream.write(json.dumps(dict(record), allow_nan=False) + "\n")
        self.stream.flush()

    def close(self) -> None:
        """Close the file."""
        self.stream.close()

    def __enter__(self) -> ResultsWriter:
        return self

    def __exit__(self, *exception: object) -> None:
        self.close()


def recorded(results: str | os.PathLike[str]) -> dict[tuple[str, str], dict[str, Any]]:
    r"""The records of a JSON Lines results file by ``(path, sha256)``, the last of each; {} when it does not exist.

    Lines that are not whole JSON records (a truncated last line) and records
    whose status is not one of :data:`STATUSES` (such as ``need-bytes``) are skipped.

    Examples
    --------
    >>> import tempfile, pathlib, json
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     results = pathlib.Path(folder) / "r.jsonl"
    ...     lines = [json.dumps(make_record("a.step", 1, "00", "ok")), json.dumps({"status": "need-bytes", "path": "b.step"}), '{"pa']
    ...     _ = results.write_text("\n".join(lines))
    ...     list(recorded(results))
    [('a.step', '00')]
    """
    source = Path(os.fspath(results))
    if not source.exists():
        return {}
    found: dict[tuple[str, str], dict[str, Any]] = {}
    with source.open("rb") as stream:
        for line in stream:
            try:
                record = json.loads(line)
            except ValueError:
                continue
            if isinstance(record, dict) and record.get("status") in STATUSES and isinstance(record.get("path"), str):
                found[(record["path"], str(record.get("sha256")))] = record
    return found
