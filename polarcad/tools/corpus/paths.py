r"""Which files a corpus run validates: STEP files, folders of them, manifests listing them.

:func:`expand_paths` turns what ``polarcad validate PATH...`` is given into the
list of files, in order, each once:

* a file whose name ends ``.step`` or ``.stp`` (any case) is itself;
* a folder stands for every such file below it, recursively, sorted;
* any other file is a *manifest*: one path a line (the first tab-separated
  field; blank lines and ``#`` comments skipped; relative paths are relative
  to the manifest's folder). A first line whose first field is neither an
  existing path nor a STEP file name is a header and skipped, so a TSV table
  with a ``local_name`` column first (``../shared/corpus/MANIFEST.tsv``) works.

A path given directly that does not exist is an :class:`~polarcad.InvalidParameterError`;
a manifest entry that does not exist is kept (the run records it "unreadable"
and goes on).

>>> import tempfile, pathlib
>>> with tempfile.TemporaryDirectory() as folder:
...     root = pathlib.Path(folder)
...     _ = (root / "b.STP").write_text("x"), (root / "sub").mkdir(), (root / "sub" / "a.step").write_text("x")
...     _ = (root / "list.tsv").write_text("name\tsize\nsub/a.step\t1\n# a comment\n\nmissing.step\n")
...     [path.relative_to(root).as_posix() for path in expand_paths([root / "list.tsv", root])]
['sub/a.step', 'missing.step', 'b.STP']
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from pathlib import Path

from polarcad.errors import InvalidParameterError

__all__ = ["STEP_SUFFIXES", "is_step_name", "expand_paths", "manifest_paths"]

STEP_SUFFIXES = (".step", ".stp")
"""The names of STEP files end so (compared in lower case)."""


def is_step_name(path: str | os.PathLike[str]) -> bool:
    """Whether ``path`` names a STEP file: its name ends ``.step`` or ``.stp``, in any case.

    >>> is_step_name("a/B.STP"), is_step_name("list.txt")
    (True, False)
    """
    return os.fspath(path).lower().endswith(STEP_SUFFIXES)


def manifest_paths(manifest: str | os.PathLike[str]) -> list[Path]:
    r"""The paths a manifest lists (see the module docstring), relative ones joined to the manifest's folder.

    Raises
    ------
    InvalidParameterError
        The manifest cannot be read, or is not text.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> with tempfile.TemporaryDirectory() as folder:
    ...     listing = pathlib.Path(folder) / "files.txt"
    ...     _ = listing.write_text("a.step\n  \n#b.step\n/abs/c.stp\textra\n")
    ...     [path.name for path in manifest_paths(listing)]
    ['a.step', 'c.stp']
    """
    source = Path(os.fspath(manifest))
    try:
        lines = source.read_text(encoding="utf-8").splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise InvalidParameterError(
            f"expected a STEP file, a folder or a manifest (one path a line) at {source}, got an unreadable file: {error}"
        ) from None
    found: list[Path] = []
    first = _first_line(lines)
    for number, line in enumerate(lines):
        field = line.split("\t", 1)[0].strip()
        if not field or field.startswith("#"):
            continue
        path = Path(field) if os.path.isabs(field) else source.parent / field
        if number == first and not path.exists() and not is_step_name(field):
            continue  # a header
        found.append(path)
    return found


def _first_line(lines: list[str]) -> int:
    """The index of the first line that is neither blank nor a comment (-1 when none is)."""
    for number, line in enumerate(lines):
        field = line.split("\t", 1)[0].strip()
        if field and not field.startswith("#"):
            return number
    return -1


def _folder_files(folder: Path) -> list[Path]:
    return sorted(path for path in folder.rglob("*") if is_step_name(path.name) and path.is_file())


def expand_paths(paths: Iterable[str | os.PathLike[str]]) -> list[Path]:
    """The STEP files that ``paths`` name: files, folders (recursively) and manifests, in order, duplicates removed.

    Parameters
    ----------
    paths : iterable of str or os.PathLike
        What the command line gives (see the module docstring).

    Returns
    -------
    list of Path
        Each file once (the first time it is named), in the order named; a
        folder's files sorted. Manifest entries that do not exist are kept.

    Raises
    ------
    InvalidParameterError
        A path given (not a manifest entry) does not exist, a folder or manifest
        given names no STEP file, or a manifest cannot be read.

    Examples
    --------
    >>> expand_paths(["/no/such/folder"])
    Traceback (most recent call last):
    ...
    polarcad.errors.InvalidParameterError: expected an existing STEP file, folder or manifest, got /no/such/folder (it does not exist)
    """
    found: dict[str, Path] = {}
    for given in paths:
        path = Path(os.fspath(given))
        if path.is_dir():
            listed = _folder_files(path)
        elif is_step_name(path.name) and path.is_file():
            listed = [path]
        elif path.is_file():
            listed = manifest_paths(path)
        else:
            raise InvalidParameterError(f"expected an existing STEP file, folder or manifest, got {path} (it does not exist)")
        if not listed:  # a wrong folder or an empty manifest must not pass as a clean corpus of no files
            what = "a folder holding STEP files (*.step, *.stp, any case)" if path.is_dir() else "a manifest naming STEP files"
            raise InvalidParameterError(f"expected {what}, got {path}, which holds none")
        for entry in listed:
            found.setdefault(os.path.normpath(os.fspath(entry)), entry)
    return list(found.values())
