"""The STEP reader's checks of a file before and after OCCT reads it: its ends, its tokens, its time limit, what was skipped.

:mod:`polarcad.occt.step.read` runs them (no OCP here): a file that is not
whole ISO 10303-21, holds tokens its grammar does not allow, or whose curves
OCCT's reader skipped is a clear :class:`~polarcad.StepError`; a time limit
out of range an :class:`~polarcad.InvalidParameterError`.

>>> _check_timeout(2)
2.0
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

from polarcad.core._checks import as_parameter
from polarcad.errors import InvalidParameterError, StepError
from polarcad.occt.step import tokens
from polarcad.occt.step.records import StepRecords

__all__ = ["MAX_TIMEOUT"]

MAX_TIMEOUT = 1.0e6
"""The longest time limit a STEP reader or bezierize child may be given, in seconds (about 11.6 days).

Larger values (1e300, infinity) are refused up front: the pipes' and processes' waits cannot hold them
(``threading.TIMEOUT_MAX``; ``subprocess`` raised a builtin OverflowError), and the child's own limit
(:func:`polarcad.occt.step.worker.tie_to_parent`) is an alarm in whole seconds.
"""


def _check_timeout(timeout: Any) -> float:
    """``timeout`` as seconds: a finite number > 0 and at most :data:`MAX_TIMEOUT`, else InvalidParameterError.

    >>> _check_timeout(1e300)
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: timeout must be a positive number of seconds at most 1e+06 (MAX_TIMEOUT), got 1e+300
    """
    try:
        seconds = float(as_parameter(timeout, False, "timeout"))
    except (InvalidParameterError, OverflowError, TypeError, ValueError):
        seconds = math.nan
    if not 0 < seconds <= MAX_TIMEOUT:
        raise InvalidParameterError(
            f"timeout must be a positive number of seconds at most {MAX_TIMEOUT:g} (MAX_TIMEOUT), got {timeout!r}"
        )
    return seconds



_MAGIC = b"ISO-10303-21;"
_END = b"END-ISO-10303-21;"


# --------------------------------------------------------------------------------------------- the file


def _ends(target: Path) -> tuple[bytes, bytes, int]:
    """The first and last 4096 bytes of the file and its size."""
    try:
        with target.open("rb") as stream:
            head = stream.read(4096)
            stream.seek(0, os.SEEK_END)
            size = stream.tell()
            stream.seek(max(0, size - 4096))
            return head, stream.read(), size
    except OSError as error:
        raise StepError(f"cannot read the STEP file {target}: {error.strerror or error}") from None


def _check_step_file(path: str | os.PathLike[str]) -> Path:
    """The path of a file that looks like a whole ISO 10303-21 file, or a clear StepError naming it."""
    try:
        target = Path(os.fspath(path))
    except TypeError:
        raise StepError(f"expected the path of a STEP file (str or os.PathLike), got {type(path).__name__}") from None
    if not target.exists():
        raise StepError(f"no STEP file at {target}: the file does not exist")
    if not target.is_file():
        raise StepError(f"{target} is not a file: expected a STEP file (ISO 10303-21)")
    head, tail, size = _ends(target)
    if size == 0:
        raise StepError(f"{target} is empty: expected a STEP file (ISO 10303-21)")
    start = head.lstrip(b"\xef\xbb\xbf \t\r\n")
    if not start.startswith(_MAGIC):
        raise StepError(f"{target} is not a STEP file: expected it to begin with 'ISO-10303-21;', it begins with {start[:24]!r}")
    end = tail.rstrip(b" \t\r\n\x00\x1a")
    if not end.endswith(_END):
        raise StepError(
            f"{target} is truncated or incomplete: expected it to end with 'END-ISO-10303-21;', it ends with {end[-24:]!r}"
        )
    return target


def _check_tokens(target: Path) -> bytes:
    """The file's bytes, when every token is one ISO 10303-21 allows (:func:`~polarcad.occt.step.tokens.token_errors`).

    OCCT's lexer reads ``.5`` or ``1..2`` as other numbers without a word: such a file is refused, naming
    the line and the token.
    """
    try:
        text = target.read_bytes()
    except OSError as error:
        raise StepError(f"cannot read the STEP file {target}: {error.strerror or error}") from None
    bad = tokens.token_errors(text, limit=3)
    if bad:
        listed = "; ".join(f"line {line}: {token!r}" for line, token in bad)
        raise StepError(
            f"{target} is not valid ISO 10303-21: expected tokens of its grammar (a REAL is [sign] digits '.' [digits] "
            f"[E [sign] digits], a keyword is followed by '('), got {listed} (OCCT's reader would read other numbers)"
        )
    return text


def _refuse_skipped(target: Path, text: bytes, records: StepRecords) -> None:
    """A StepError when OCCT's reader skipped a geometric entity of the file: the curves read would lack it.

    The same judgement as ``polarcad validate``'s ``occt-reader`` warnings
    (:func:`polarcad.occt.step.tokens.skipped_entities`); and, without a message, when the reader built
    fewer edges (degenerated ones included) than the file holds curves (:func:`~polarcad.occt.step.tokens.held_curves`).
    """
    instances = tokens.parse_instances(text)
    labels = tokens.entity_labels(text, records.get("entity_count"))
    types = tokens.entity_types(instances)
    skipped = [entry for entry in tokens.skipped_entities(records["messages"], labels, types) if entry[3]]
    held, built = tokens.held_curves(instances), len(records["edges"]) + records["skipped"]
    if built < held and not skipped:  # no message, yet fewer edges than the file's curve sets and EDGE_CURVEs hold
        raise StepError(
            f"{target} is damaged or holds curves OCCT's reader cannot build: expected at least {held} curve edges "
            f"(its curve sets' curves and EDGE_CURVEs), OCCT's reader built {built}"
        )
    if skipped:
        listed = "; ".join(f"{name} ({types.get(name, 'unknown type')}, {action}: {said})" for name, action, said, _ in skipped[:3])
        more = f" and {len(skipped) - 3} more" if len(skipped) > 3 else ""
        raise StepError(
            f"{target} is damaged: expected OCCT's reader to read every geometric entity, it skipped {len(skipped)}: "
            f"{listed}{more}; the curves read would lack them (`polarcad validate` lists every one)"
        )
