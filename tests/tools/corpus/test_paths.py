"""expand_paths: files, folders (recursive, any case), manifests (headers, comments, relative paths), duplicates, errors."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from polarcad.errors import InvalidParameterError
from polarcad.tools.corpus.paths import expand_paths, is_step_name, manifest_paths

CORPUS = Path(__file__).resolve().parents[3] / ".." / "shared" / "corpus"


def _touch(path: Path) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("ISO-10303-21;\n")
    return path


def test_a_folder_is_every_step_file_below_it_sorted_in_any_case(tmp_path: Path) -> None:
    names = ["b/deep/x.STEP", "a.stp", "c.Stp", "b/y.step", "notes.txt", "b/z.step.bak"]
    for name in names:
        _touch(tmp_path / name)
    found = [path.relative_to(tmp_path).as_posix() for path in expand_paths([tmp_path])]
    assert found == ["a.stp", "b/deep/x.STEP", "b/y.step", "c.Stp"]


def test_a_manifest_skips_its_header_comments_and_blank_lines_and_resolves_relative_paths(tmp_path: Path) -> None:
    first, second = _touch(tmp_path / "data" / "one.step"), _touch(tmp_path / "two.stp")
    manifest = tmp_path / "data" / "list.tsv"
    manifest.write_text(f"local_name\tsize\n\n# a comment\none.step\t10\n{second}\textra\nlost.step\n")
    assert expand_paths([manifest]) == [first, second, tmp_path / "data" / "lost.step"]


def test_a_first_line_that_names_a_step_file_is_no_header(tmp_path: Path) -> None:
    manifest = tmp_path / "list.txt"
    manifest.write_text("missing.step\nother.stp\n")
    assert [path.name for path in manifest_paths(manifest)] == ["missing.step", "other.stp"]


def test_duplicates_are_removed_the_first_kept_in_order(tmp_path: Path) -> None:
    one, two = _touch(tmp_path / "one.step"), _touch(tmp_path / "two.step")
    manifest = tmp_path / "list.txt"
    manifest.write_text("two.step\n./one.step\n")
    assert expand_paths([two, manifest, tmp_path, one]) == [two, tmp_path / "one.step"]
    assert is_step_name(one)


def test_a_missing_path_given_is_an_error_naming_it(tmp_path: Path) -> None:
    with pytest.raises(InvalidParameterError, match="lost.step"):
        expand_paths([tmp_path / "lost.step"])


def test_a_manifest_that_is_not_text_is_an_error_naming_it(tmp_path: Path) -> None:
    manifest = tmp_path / "binary.bin"
    manifest.write_bytes(b"\xff\xfe\x00")
    with pytest.raises(InvalidParameterError, match="binary.bin"):
        expand_paths([manifest])


@pytest.mark.skipif(not (CORPUS / "MANIFEST.tsv").is_file(), reason=f"no shared corpus at {CORPUS}")
def test_the_shared_corpus_manifest_lists_its_19_files() -> None:
    listed = expand_paths([CORPUS / "MANIFEST.tsv"])
    assert len(listed) == 19 and all(path.is_file() for path in listed)
    assert sorted(path.name for path in listed) == sorted(path.name for path in expand_paths([CORPUS]))


def test_a_folder_or_manifest_naming_no_step_file_is_refused(tmp_path: Path) -> None:
    """A wrong folder (no STEP file below it) or an empty manifest is an error, not a clean corpus of no files."""
    (tmp_path / "empty").mkdir()
    (tmp_path / "empty" / "notes.txt").write_text("no STEP here")
    manifest = tmp_path / "list.txt"
    manifest.write_text("# nothing listed\n\n")
    for given, what in ((tmp_path / "empty", "a folder holding STEP files"), (manifest, "a manifest naming STEP files")):
        with pytest.raises(InvalidParameterError, match=f"expected {what}.*, got {re.escape(str(given))}, which holds none"):
            expand_paths([given])
