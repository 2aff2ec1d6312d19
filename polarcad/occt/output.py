r"""Every file polarcad writes (STEP, JSON, HTML, PNG/SVG, GLB) is written here: whole or not at all.

The rules, the same for every writer (:func:`polarcad.export_step`, ``polarcad trim -o``, ``bezierize -o``,
``plot -o``, ``validate --json``, the demo's and the report's files):

===============================  ==================================================================================
the path                         a ``str`` or an ``os.PathLike`` giving one; not empty, no NUL character, encodable
                                 by the file system (:func:`checked_path`); anything else (bytes, None, ints) is a
                                 :class:`~polarcad.StepError` naming what came, before anything is computed
a new name, or a regular file    written to a temporary file in the same folder, flushed to disk, then renamed over
                                 the name (``os.replace``: atomic): a reader sees the old file or the new one, never
                                 a part. An existing file's permission bits are kept; a new one gets ``0o666`` less
                                 the umask, as ``open`` gives
a symbolic link                  followed (all the way): the file it points to is replaced as above, the link kept
a FIFO, a device, a socket,      refused before anything is written (:class:`~polarcad.StepError` naming the kind):
a folder                         a rename would replace the node itself (as root, a device node would be destroyed)
the temporary file               ``.polarcad-<16 hex digits>.partial`` next to the target, created exclusively
                                 (``O_EXCL``): 34 bytes whatever the target's name (a 255-byte name is written), a
                                 new name for every write (threads and processes writing one path never share one:
                                 the file is always one whole file of one of them); removed on every way out
                                 (errors, ``KeyboardInterrupt``, and the signals the command line turns into
                                 exceptions)
===============================  ==================================================================================

:func:`write_atomically` writes bytes; :func:`replacing` hands a writer that needs a path (a child process) the
temporary file, and renames it in only when the writer is done. ``-`` is a file named ``-`` here: the command
line decides what ``-o -`` means (:mod:`polarcad.tools.cli`).
An output that is one of a command's inputs is refused by :func:`refuse_same_file`. This module imports the
standard library only (no OCP): the tools use it without loading OCCT.

>>> import tempfile, pathlib
>>> folder = pathlib.Path(tempfile.mkdtemp())
>>> write_atomically(folder / "a.txt", "one\n", "the text file").read_text()
'one\n'
>>> sorted(path.name for path in folder.iterdir())  # no temporary file left
['a.txt']
"""

from __future__ import annotations

import contextlib
import os
import secrets
import stat
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from polarcad.errors import InvalidParameterError, StepError

__all__ = [
    "TEMPORARY_PREFIX", "TEMPORARY_SUFFIX", "checked_path", "writable_target", "replacing", "write_atomically", "refuse_same_file",
]  # fmt: skip

TEMPORARY_PREFIX = ".polarcad-"
"""How every temporary output file's name begins (then 16 random hex digits)."""
TEMPORARY_SUFFIX = ".partial"
"""How every temporary output file's name ends."""

_KINDS = (
    (stat.S_ISDIR, "a folder"),
    (stat.S_ISFIFO, "a FIFO (named pipe)"),
    (stat.S_ISCHR, "a character device"),
    (stat.S_ISBLK, "a block device"),
    (stat.S_ISSOCK, "a socket"),
)


def checked_path(path: Any, what: str = "the output file") -> Path:
    """``path`` as a :class:`~pathlib.Path`, after checking it can name a file at all.

    Parameters
    ----------
    path : str or os.PathLike
        The path; an ``os.PathLike`` must give a ``str``.
    what : str
        What the file is, for the message (``"the STEP file"``).

    Returns
    -------
    Path
        The path.

    Raises
    ------
    StepError
        Not a str or os.PathLike of str (bytes, None, a number: named), empty, holding a NUL character,
        or not encodable by the file system.

    Examples
    --------
    >>> checked_path("out/a.step")
    PosixPath('out/a.step')
    >>> checked_path(b"a.step", "the STEP file")
    Traceback (most recent call last):
    ...
    polarcad.errors.StepError: expected the STEP file's path as a str or an os.PathLike giving a str, got bytes b'a.step'
    """
    value = path
    if isinstance(path, os.PathLike):
        try:
            value = os.fspath(path)
        except TypeError as error:
            raise StepError(f"expected {what}'s path as a str or an os.PathLike giving a str, got {error}") from None
    if not isinstance(value, str):
        shown = repr(value) if len(repr(value)) <= 80 else repr(value)[:77] + "..."
        raise StepError(f"expected {what}'s path as a str or an os.PathLike giving a str, got {type(value).__name__} {shown}")
    if not value:
        raise StepError(f"expected {what}'s path, got an empty string")
    if "\0" in value:
        raise StepError(f"expected {what}'s path without a NUL character, got {value!r}")
    try:
        os.fsencode(value)
    except UnicodeError:
        raise StepError(f"expected {what}'s path in the file system's encoding, got {value!r}") from None
    return Path(value)


def _kind(mode: int) -> str | None:
    """What a file that is not a regular file is (None for a regular file)."""
    return next((name for test, name in _KINDS if test(mode)), None if stat.S_ISREG(mode) else "not a regular file")


def _status(real: Path, shown: Path, what: str) -> os.stat_result | None:
    """The status of the file ``real`` (None: it does not exist yet); what is not a regular file is refused."""
    try:
        status = os.stat(real)
    except FileNotFoundError:
        return None
    except OSError as error:
        raise StepError(f"cannot write {what} {shown}: {error.strerror or error}") from None
    kind = _kind(status.st_mode)
    if kind is not None:
        link = f" (where the symbolic link leads: {real})" if str(real) != os.path.abspath(shown) else ""
        raise StepError(
            f"cannot write {what} {shown}: expected a regular file or a new name, got {kind}{link}: "
            "a new file renamed over it would replace the node itself"
        )
    return status


def writable_target(path: Any, what: str = "the output file") -> Path:
    """The file an output to ``path`` replaces: symbolic links followed, refused unless a regular file or a new name.

    Called by :func:`write_atomically` before it writes; the command line calls it first too, so that a bad
    output is refused before any work is done.

    Parameters
    ----------
    path : str or os.PathLike
        The output's path (:func:`checked_path`).
    what : str
        What the file is, for the messages.

    Returns
    -------
    Path
        The file to replace (``path`` itself unless a symbolic link leads elsewhere).

    Raises
    ------
    StepError
        A bad path (:func:`checked_path`), a FIFO, device, socket or folder (named), a folder that does not
        exist, or a path the system refuses (too long, a symbolic link loop, ...).

    Examples
    --------
    >>> writable_target("/dev/null", "the STEP file")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    polarcad.errors.StepError: cannot write the STEP file /dev/null: expected a regular file or a new name, got a character device: ...
    """
    shown = checked_path(path, what)
    real = Path(os.path.realpath(shown))
    _status(real, shown, what)
    if not real.parent.is_dir():
        raise StepError(f"cannot write {what} {shown}: the folder {real.parent} does not exist")
    return real


def _temporary(folder: Path) -> tuple[int, Path]:
    """A new, exclusively created temporary file in ``folder`` (mode 0o666 less the umask), open for writing."""
    flags = os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0) | getattr(os, "O_BINARY", 0)
    while True:
        candidate = folder / f"{TEMPORARY_PREFIX}{secrets.token_hex(8)}{TEMPORARY_SUFFIX}"
        try:
            return os.open(candidate, flags, 0o666), candidate
        except FileExistsError:  # pragma: no cover - 2**64 names: a clash is all but impossible
            continue


@contextlib.contextmanager
def _as_step_error(shown: Path, what: str) -> Iterator[None]:
    """An OSError of polarcad's own file operations as a StepError naming the file and why."""
    try:
        yield
    except StepError:
        raise
    except OSError as error:
        raise StepError(f"cannot write {what} {shown}: {error.strerror or error}") from None


@contextlib.contextmanager
def replacing(path: Any, what: str = "the output file") -> Iterator[Path]:
    """A new empty temporary file beside ``path``'s target: renamed over it when the block ends, removed if it raises.

    For a writer that needs a path rather than bytes (a child process writing the output): the block writes the
    temporary file, and it becomes the output only when the block ends without an exception (it is flushed to
    disk first). :func:`write_atomically` is this with bytes.

    Parameters
    ----------
    path : str or os.PathLike
        The output (:func:`writable_target`: checked before the block runs).
    what : str
        What the file is, for the messages.

    Yields
    ------
    Path
        The temporary file (``.polarcad-<16 hex digits>.partial`` in the target's folder).

    Raises
    ------
    StepError
        A path :func:`writable_target` refuses, or the rename failed (the message names the file and why).

    Examples
    --------
    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> with replacing(folder / "out.txt", "the text file") as temporary:
    ...     _ = temporary.write_text("whole")
    ...     temporary.name.startswith(".polarcad-"), (folder / "out.txt").exists()
    (True, False)
    >>> (folder / "out.txt").read_text(), len(list(folder.iterdir()))
    ('whole', 1)
    """
    shown = checked_path(path, what)
    real = writable_target(shown, what)
    temporary: Path | None = None
    try:
        with _as_step_error(shown, what):
            descriptor, temporary = _temporary(real.parent)
            os.close(descriptor)
        yield temporary
        with _as_step_error(shown, what):
            with open(temporary, "rb+") as stream:  # on disk before it is renamed in
                os.fsync(stream.fileno())
            existing = _status(real, shown, what)  # again: what is there now (never rename over a FIFO put there meanwhile)
            if existing is not None:
                os.chmod(temporary, stat.S_IMODE(existing.st_mode))
            os.replace(temporary, real)
            temporary = None
    finally:
        if temporary is not None:
            with contextlib.suppress(OSError):
                os.unlink(temporary)


def write_atomically(path: Any, data: bytes | str, what: str = "the output file", *, encoding: str = "utf-8") -> Path:
    """Write ``data`` to ``path`` whole or not at all (the rules of the module docstring).

    Parameters
    ----------
    path : str or os.PathLike
        The file: a new name, a regular file (replaced) or a symbolic link (the file it points to is replaced).
    data : bytes or str
        The contents (a str is encoded with ``encoding``).
    what : str
        What the file is, for the messages (``"the STEP file"``, ``"the JSON report"``).
    encoding : str
        The encoding of a str.

    Returns
    -------
    Path
        ``path``, as a Path.

    Raises
    ------
    StepError
        A path :func:`writable_target` refuses, or the write failed (the message names the file and why);
        nothing is left behind.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> (folder / "real.json").write_text("old")
    3
    >>> (folder / "link.json").symlink_to(folder / "real.json")
    >>> _ = write_atomically(folder / "link.json", b"new", "the JSON report")
    >>> (folder / "real.json").read_text(), (folder / "link.json").is_symlink()
    ('new', True)
    """
    shown = checked_path(path, what)
    payload = data.encode(encoding) if isinstance(data, str) else bytes(data)
    with replacing(shown, what) as temporary, _as_step_error(shown, what), open(temporary, "wb") as stream:
        stream.write(payload)
    return shown


def _same(first: Path, second: Path) -> bool:
    try:
        return os.path.samefile(first, second)
    except OSError:  # one of them does not exist (yet): the same name, links resolved, is the same file
        return os.path.realpath(first) == os.path.realpath(second)


def refuse_same_file(output: Any, inputs: Any, what: str = "the output file") -> None:
    """Refuse an output that is one of the inputs (the same file by ``os.path.samefile``, or the same resolved path).

    Parameters
    ----------
    output : str or os.PathLike
        The output's path.
    inputs : iterable of str or os.PathLike
        The paths read.
    what : str
        What the output is, for the message (``"the JSON report (--json)"``).

    Raises
    ------
    InvalidParameterError
        ``output`` is one of ``inputs`` (named): writing it would destroy the input.

    Examples
    --------
    >>> refuse_same_file("b.step", ["a.step"])
    >>> refuse_same_file("./a.step", ["a.step"], "the JSON report (--json)")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: expected the JSON report (--json) to be another file than the input a.step, ...
    """
    target = checked_path(output, what)
    for source in inputs:
        if source is not None and _same(target, Path(os.fspath(source))):
            raise InvalidParameterError(
                f"expected {what} to be another file than the input {os.fspath(source)}, got the same file "
                f"({os.fspath(output)}): writing it would destroy the input"
            )
