"""The summary of a corpus run: files by status, findings by check and severity, the slowest and the worst files.

:func:`summarize` reads the records :func:`polarcad.tools.corpus.validate_corpus` yields (or the lines of its
``--results`` JSONL file, parsed) in any order and gives a :class:`CorpusSummary`: ``to_text()`` is the table
``polarcad validate PATH...`` prints (at most 100 columns), ``to_html()`` a self-contained HTML page (or only
its ``<section>``) with the same content, ``to_dict()`` the same as JSON-ready data. The summary depends on the
records only, not on their order: ties are broken by path.

>>> records = [
...     {"path": "a.step", "status": "ok", "findings": {}, "errors": 0, "warnings": 0, "edges": 12, "seconds": 0.5},
...     {"path": "b.step", "status": "findings", "findings": {"c0-gap": {"error": 3}}, "errors": 3, "warnings": 0,
...      "edges": 40, "seconds": 1.25},
...     {"path": "c.step", "status": "crashed", "findings": {}, "errors": 0, "warnings": 0, "edges": None,
...      "seconds": 0.1, "message": "the reader process was killed by SIGSEGV", "signal": "SIGSEGV"},
... ]
>>> summary = summarize(records)
>>> summary.by_status["ok"], summary.by_status["findings"], summary.by_status["crashed"], summary.edges
(1, 1, 1, 52)
>>> summary.findings
{'c0-gap': {'error': 3, 'warning': 0, 'info': 0}}
>>> [line.path for line in summary.worst], summary.exit_code()
(['b.step'], 1)
"""

from __future__ import annotations

import html
import textwrap
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from polarcad.tools.corpus.records import STATUSES, VALIDATED

__all__ = ["NOT_VALIDATED", "SEVERITIES", "STATUSES", "TOP", "WIDTH", "CorpusSummary", "FileLine", "summarize"]

NOT_VALIDATED = tuple(status for status in STATUSES if status not in VALIDATED)
"""The statuses of a file that could not be validated: each makes ``polarcad validate`` exit 1."""

SEVERITIES = ("error", "warning", "info")
"""The severities of a finding, worst first (those of :mod:`polarcad.tools.validate`)."""

TOP = 5
"""How many of the slowest and of the worst files the summary lists."""

WIDTH = 100
"""The widest line of :meth:`CorpusSummary.to_text` (a longer path is shortened at its start, ``...``)."""

_NOT_VALIDATED_LISTED = 20
"""How many files that could not be validated the summary names (the rest are counted)."""


@dataclass(frozen=True)
class FileLine:
    """One file in a list of the summary: its path, status, seconds, error and warning counts, message."""

    path: str
    status: str
    seconds: float
    errors: int
    warnings: int
    message: str | None = None

    def to_dict(self) -> dict[str, Any]:
        """The line as JSON-ready data."""
        return {
            "path": self.path,
            "status": self.status,
            "seconds": self.seconds,
            "errors": self.errors,
            "warnings": self.warnings,
            "message": self.message,
        }


@dataclass(frozen=True)
class CorpusSummary:
    """What :func:`summarize` found in a corpus run's records (see the module docstring)."""

    files: int
    edges: int
    seconds: float
    """The files' own seconds, summed (not the wall clock of a parallel run)."""
    by_status: dict[str, int]
    """Every status of :data:`STATUSES` (zeros included), then any other status met, with its count of files."""
    findings: dict[str, dict[str, int]]
    """Per check (sorted by name): the number of findings of each severity, summed over the files."""
    files_by_check: dict[str, int]
    """Per check: how many files have at least one finding of it."""
    slowest: tuple[FileLine, ...]
    worst: tuple[FileLine, ...]
    """The :data:`TOP` files with the most errors, then the most warnings (files without either are not listed)."""
    flagged: tuple[FileLine, ...]
    """Every file with an error or a warning, worst first (``worst`` is its start)."""
    not_validated: tuple[FileLine, ...]
    """The files that could not be validated (unreadable, crashed, timed out, out of memory), by path."""

    def exit_code(self, strict: bool = False) -> int:
        """``polarcad validate``'s code for a corpus: 1 for an error (``strict``: or a warning) or a file not validated.

        Else 0 (bad usage, 2, is the command's).

        >>> summarize([{"path": "a.step", "status": "findings", "findings": {"g1-gap": {"warning": 1}},
        ...             "errors": 0, "warnings": 1, "edges": 2, "seconds": 0.1}]).exit_code(strict=True)
        1
        """
        failed = any(self.by_status.get(status, 0) for status in NOT_VALIDATED)
        flagged = any(line.errors or (strict and line.warnings) for line in self.flagged)
        return 1 if failed or flagged else 0

    def to_dict(self) -> dict[str, Any]:
        """Everything, JSON-ready.

        >>> sorted(summarize([]).to_dict())
        ['by_status', 'edges', 'files', 'files_by_check', 'findings', 'flagged', 'not_validated', 'seconds', 'slowest', 'worst']
        """
        return {
            "files": self.files,
            "edges": self.edges,
            "seconds": self.seconds,
            "by_status": dict(self.by_status),
            "findings": {check: dict(counts) for check, counts in self.findings.items()},
            "files_by_check": dict(self.files_by_check),
            "slowest": [line.to_dict() for line in self.slowest],
            "worst": [line.to_dict() for line in self.worst],
            "flagged": [line.to_dict() for line in self.flagged],
            "not_validated": [line.to_dict() for line in self.not_validated],
        }

    def to_text(self, quiet: bool = False) -> str:
        """The summary as plain tables for a terminal, no line longer than :data:`WIDTH` columns.

        ``quiet``: only one line per file that has an error or warning or was not validated (nothing when
        every file is ok), what ``polarcad validate --quiet`` prints.

        >>> print(summarize([{"path": "a.step", "status": "ok", "findings": {}, "errors": 0, "warnings": 0,
        ...                   "edges": 3, "seconds": 0.25}]).to_text())  # doctest: +ELLIPSIS
        1 file: 1 ok, 0 with findings, 0 not validated; 3 edges, 0.25 s of validation
        <BLANKLINE>
        files by status
          ok                  1
          findings            0
        ...
        slowest files                                                                 seconds  status
          a.step                                                                         0.25  ok
        <BLANKLINE>
        worst files: none (no errors or warnings)
        <BLANKLINE>
        >>> summarize([]).to_text(quiet=True)
        ''
        """
        if quiet:
            return "".join(_quiet_line(line) + "\n" for line in (*self.flagged, *self.not_validated))
        sections = [
            [self._headline()],
            self._status_lines(),
            self._check_lines(),
            _file_lines("slowest files", self.slowest, "seconds", lambda line: f"{line.seconds:.2f}"),
            _file_lines("worst files", self.worst, "errors  warnings", lambda line: f"{line.errors:6d}  {line.warnings:8d}"),
            self._not_validated_lines(),
        ]
        return "\n".join("\n".join(section) + "\n" for section in sections if section)

    def _headline(self) -> str:
        noun = "file" if self.files == 1 else "files"
        failed = sum(self.by_status.get(status, 0) for status in NOT_VALIDATED)
        return (
            f"{self.files} {noun}: {self.by_status.get('ok', 0)} ok, {self.by_status.get('findings', 0)} with findings, "
            f"{failed} not validated; {self.edges} edges, {self.seconds:.2f} s of validation"
        )

    def _status_lines(self) -> list[str]:
        return ["files by status", *(f"  {status:<16}{count:>4}" for status, count in self.by_status.items())]

    def _check_lines(self) -> list[str]:
        if not self.findings:
            return ["findings by check: none"]
        lines = [f"findings by check {'':<12}{'error':>8}{'warning':>9}{'info':>8}{'files':>8}"]
        for check, counts in self.findings.items():
            cells = f"{counts['error']:>8}{counts['warning']:>9}{counts['info']:>8}{self.files_by_check[check]:>8}"
            lines.append(f"  {check:<28}{cells}")
        return lines

    def _not_validated_lines(self) -> list[str]:
        if not self.not_validated:
            return []
        lines = [f"not validated ({len(self.not_validated)})"]
        for line in self.not_validated[:_NOT_VALIDATED_LISTED]:
            lines.append(_fitted(f"  {line.status}: ", line.path, ""))
            if line.message:
                lines += textwrap.wrap(line.message, WIDTH, initial_indent="      ", subsequent_indent="      ", max_lines=3)
        if len(self.not_validated) > _NOT_VALIDATED_LISTED:
            lines.append(f"  ... and {len(self.not_validated) - _NOT_VALIDATED_LISTED} more (see the results file)")
        return lines

    def to_html(self, standalone: bool = True) -> str:
        """The summary as HTML: a whole page with its own style (``standalone``), else one ``<section>``.

        Every path and message is escaped; the page loads nothing (no script, font or image).

        >>> page = summarize([{"path": "<a>.step", "status": "ok", "findings": {}, "errors": 0, "warnings": 0,
        ...                    "edges": 3, "seconds": 0.25}]).to_html()
        >>> page.startswith("<!DOCTYPE html>"), "&lt;a&gt;.step" in page, "<a>.step" in page
        (True, True, False)
        """
        section = _html_section(self, self._headline())
        if not standalone:
            return section
        return (
            '<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
            '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
            f"<title>polarcad validate: {html.escape(self._headline())}</title>\n<style>{_STYLE}</style>\n"
            f"</head>\n<body>\n{section}</body>\n</html>\n"
        )


_STYLE = """
body { font-family: system-ui, sans-serif; margin: 2em; color: #222; max-width: 70em; }
table { border-collapse: collapse; margin: 0.5em 0 1.5em; }
th, td { border-bottom: 1px solid #ddd; padding: 0.25em 0.75em; text-align: left; }
td.number, th.number { text-align: right; font-variant-numeric: tabular-nums; }
td.path { font-family: ui-monospace, monospace; overflow-wrap: anywhere; }
tr.bad td { color: #a00; }
"""


def _html_table(caption: str, header: list[str], rows: list[list[Any]], bad: list[bool] | None = None) -> str:
    """A ``<table>``: its caption, header and rows, every cell escaped; numbers right-aligned, paths monospace."""
    numbers = [isinstance(value, (int, float)) for value in rows[0]] if rows else [False] * len(header)
    kinds = ["number" if number else ("path" if name in ("file", "message") else "") for number, name in zip(numbers, header, strict=True)]
    classes = [f' class="{kind}"' if kind else "" for kind in kinds]
    head = "".join(f"<th{classes[k]}>{html.escape(name)}</th>" for k, name in enumerate(header))
    body = []
    for index, row in enumerate(rows):
        marked = ' class="bad"' if bad is not None and bad[index] else ""
        cells = "".join(f"<td{classes[k]}>{html.escape(_cell_text(value))}</td>" for k, value in enumerate(row))
        body.append(f"<tr{marked}>{cells}</tr>")
    return f"<table>\n<caption>{html.escape(caption)}</caption>\n<tr>{head}</tr>\n" + "\n".join(body) + "\n</table>\n"


def _cell_text(value: Any) -> str:
    """A table cell's text: a float with two decimals (seconds), anything else as it is."""
    return f"{value:.2f}" if isinstance(value, float) else str(value)


def _html_section(summary: CorpusSummary, headline: str) -> str:
    """The ``<section>`` of :meth:`CorpusSummary.to_html`: the headline, then one table per part of the summary."""
    parts = [f'<section class="polarcad-corpus">\n<h1>polarcad validate</h1>\n<p>{html.escape(headline)}</p>\n']
    statuses = list(summary.by_status.items())
    parts.append(_html_table("files by status", ["status", "files"], [[s, c] for s, c in statuses],
                             [status != "ok" and count > 0 for status, count in statuses]))  # fmt: skip
    checks = [[check, *(counts[s] for s in SEVERITIES), summary.files_by_check[check]] for check, counts in summary.findings.items()]
    parts.append(
        _html_table("findings by check", ["check", *SEVERITIES, "files"], checks) if checks else "<p>findings by check: none</p>\n"
    )
    slowest = [[line.path, line.seconds, line.status] for line in summary.slowest]
    parts.append(_html_table(f"the {TOP} slowest files", ["file", "seconds", "status"], slowest))
    worst = [[line.path, line.errors, line.warnings, line.status] for line in summary.worst]
    parts.append(_html_table(f"the {TOP} worst files", ["file", "errors", "warnings", "status"], worst) if worst
                 else "<p>worst files: none (no errors or warnings)</p>\n")  # fmt: skip
    if summary.not_validated:
        failed = [[line.path, line.status, line.message or ""] for line in summary.not_validated]
        parts.append(_html_table("files not validated", ["file", "status", "message"], failed, [True] * len(failed)))
    return "".join(parts) + "</section>\n"


def _fitted(prefix: str, text: str, suffix: str, width: int = WIDTH) -> str:
    """``prefix + text + suffix`` within ``width`` columns: ``text`` shortened at its start (``...``) if needed."""
    room = width - len(prefix) - len(suffix)
    if len(text) > room:
        text = "..." + text[len(text) - max(room - 3, 1) :]
    return f"{prefix}{text}{suffix}"


def _file_lines(title: str, lines: tuple[FileLine, ...], header: str, cells: Any) -> list[str]:
    """A titled list of files: path (shortened at its start to fit), the cells, the status."""
    if not lines:
        what = "no errors or warnings" if title == "worst files" else "no files"
        return [f"{title}: none ({what})"]
    status = max(len(line.status) for line in lines)
    room = WIDTH - 2 - 2 - len(header) - 2 - max(status, len("status"))
    path_width = max(min(room, max(len(line.path) for line in lines)), len(title) - 2)
    result = [f"{title:<{path_width + 2}}  {header}  status"]
    for line in lines:
        path = _fitted("", line.path, "", path_width)
        result.append(f"  {path:<{path_width}}  {cells(line):>{len(header)}}  {line.status}")
    return result


def _quiet_line(line: FileLine) -> str:
    """One file's line under ``--quiet``: its path, status and counts or message."""
    if line.status in NOT_VALIDATED:
        return f"{line.path}: {line.status}" + (f" ({line.message})" if line.message else "")
    return f"{line.path}: {_counted(line.errors, 'error')}, {_counted(line.warnings, 'warning')}"


def _counted(count: int, noun: str) -> str:
    return f"{count} {noun}" if count == 1 else f"{count} {noun}s"


def _line(record: Mapping[str, Any]) -> FileLine:
    return FileLine(
        path=str(record["path"]),
        status=str(record["status"]),
        seconds=float(record.get("seconds") or 0.0),
        errors=int(record.get("errors") or 0),
        warnings=int(record.get("warnings") or 0),
        message=record.get("message"),
    )


def _finding_counts(records: list[Mapping[str, Any]]) -> tuple[dict[str, dict[str, int]], dict[str, int]]:
    """Findings per check and severity (summed) and files per check, checks sorted by name."""
    counts: dict[str, dict[str, int]] = {}
    files: dict[str, int] = {}
    for record in records:
        for check, severities in (record.get("findings") or {}).items():
            totals = counts.setdefault(check, dict.fromkeys(SEVERITIES, 0))
            for severity, count in severities.items():
                totals[severity] = totals.get(severity, 0) + int(count)
            files[check] = files.get(check, 0) + 1
    ordered = sorted(counts)
    return {check: counts[check] for check in ordered}, {check: files[check] for check in ordered}


def summarize(records: Iterable[Mapping[str, Any]]) -> CorpusSummary:
    """The summary of a corpus run's records (any order; see :class:`CorpusSummary`).

    Parameters
    ----------
    records : iterable of dict
        The records of :func:`polarcad.tools.corpus.validate_corpus` (the ``--results`` lines, parsed). A
        ``"need-bytes"`` answer is no record and is refused.

    Returns
    -------
    CorpusSummary
        Counts by status and by check, the :data:`TOP` slowest and worst files, the files not validated.

    Raises
    ------
    InvalidParameterError
        A record without a path or status, or with a status that is no record's (``"need-bytes"``).

    Examples
    --------
    >>> summarize([{"path": "a.step", "status": "timed-out", "seconds": 60.0, "message": "stopped after 60 s"}]).not_validated[0].status
    'timed-out'
    >>> summarize([{"path": "a.step"}])
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: expected a corpus record with a path and a status, got keys ['path']
    """
    kept = [_checked(record) for record in records]
    lines = sorted((_line(record) for record in kept), key=lambda line: line.path)
    by_status = dict.fromkeys(STATUSES, 0)
    for line in lines:
        by_status[line.status] = by_status.get(line.status, 0) + 1
    findings, files_by_check = _finding_counts(kept)
    flagged = tuple(sorted((line for line in lines if line.errors or line.warnings), key=lambda line: (-line.errors, -line.warnings)))
    return CorpusSummary(
        files=len(lines),
        edges=sum(int(record.get("edges") or 0) for record in kept),
        seconds=sum(line.seconds for line in lines),
        by_status=by_status,
        findings=findings,
        files_by_check=files_by_check,
        slowest=tuple(sorted(lines, key=lambda line: -line.seconds)[:TOP]),
        worst=flagged[:TOP],
        flagged=flagged,
        not_validated=tuple(line for line in lines if line.status in NOT_VALIDATED),
    )


def _checked(record: Mapping[str, Any]) -> Mapping[str, Any]:
    """``record`` when it is a corpus record (a path and a status that is no protocol answer), else an error."""
    from polarcad.errors import InvalidParameterError

    if not isinstance(record, Mapping) or "path" not in record or "status" not in record:
        keys = sorted(record) if isinstance(record, Mapping) else type(record).__name__
        raise InvalidParameterError(f"expected a corpus record with a path and a status, got keys {keys}")
    if record["status"] == "need-bytes":
        raise InvalidParameterError(
            f"expected a corpus record, got a 'need-bytes' answer for {record['path']} (resend the task with its bytes)"
        )
    return record
