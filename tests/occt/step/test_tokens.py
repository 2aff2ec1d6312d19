"""The STEP tokenizer's fast answer for valid files is the lexer's answer, for any text (issue 17: import_step's cost)."""

from __future__ import annotations

import re
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from polarcad.occt.step import tokens
from tests.hypothesis_settings import fuzz_settings

CORPUS = Path(__file__).resolve().parents[3] / ".." / "shared" / "corpus"

PIECES = [
    "#12", "=", "(", ")", ",", ";", "$", "*", "'a''b'", "'x;y'", "'", "/* c; */", "/*", "*/", "/", '"0F"', '"', ".T.",
    ".5", "1..2", "1.", "1.5E-3", "-2.", "+3", "1E5", "E5", "INF", "NAN", "CARTESIAN_POINT", "B_SPLINE_CURVE_WITH_KNOTS",
    "HEADER", "DATA", "ENDSEC", "!USER", " ", "\n", "\t", "#", "#1.5", "..", "x", "12abc", "-", "é",
]


def lexer_only(text: bytes, limit: int = 10) -> list[tuple[int, str]]:
    """token_errors without its fast path: the lexer's loop over every token."""
    start = text.find(tokens._MAGIC)
    start = 0 if start < 0 else start + len(tokens._MAGIC)
    end = text.rfind(tokens._END)
    end = len(text) if end < start else end
    found = []
    for match in tokens._LEXER.finditer(text, start, end):
        if match.lastgroup == "bad":
            found.append((text.count(b"\n", 0, match.start("bad")) + 1, match.group("bad").decode("latin-1")[:40]))
            if len(found) >= limit:
                break
    return found


@fuzz_settings(300)
@given(st.lists(st.sampled_from(PIECES), max_size=40), st.booleans())
def test_the_fast_answer_is_the_lexers_for_any_text(pieces: list[str], framed: bool) -> None:
    body = "".join(pieces).encode()
    text = b"ISO-10303-21;\n" + body + b"\nEND-ISO-10303-21;\n" if framed else body
    assert tokens.token_errors(text, limit=3) == lexer_only(text, limit=3)


@pytest.mark.parametrize(
    "text",
    [
        b"ISO-10303-21;\nDATA;\n#1=CARTESIAN_POINT('',(0.,1.5,-2.E3));\nENDSEC;\nEND-ISO-10303-21;\n",
        b"ISO-10303-21;\nDATA;\n#1=A('it''s; fine',/* ; */.T.,$,*,\"0F\");\nENDSEC;\nEND-ISO-10303-21;\n",
        b"ISO-10303-21;\nDATA;\n#1=CARTESIAN_POINT('',(0.,.5,1..2));\nENDSEC;\nEND-ISO-10303-21;\n",
        b"ISO-10303-21;\nDATA;\n#1=A('unterminated);\nENDSEC;\nEND-ISO-10303-21;\n",
        b"ISO-10303-21;\nDATA;\n#1=A(1E5,NAN);\n/* open comment\nEND-ISO-10303-21;\n",
    ],
)
def test_valid_and_invalid_files_get_the_lexers_answer(text: bytes) -> None:
    assert tokens.token_errors(text) == lexer_only(text)


@pytest.mark.skipif(not CORPUS.is_dir(), reason="the shared corpus (../shared/corpus next to the clone) is absent")
def test_every_corpus_file_gets_the_lexers_answer() -> None:
    files = sorted(path for path in CORPUS.iterdir() if path.suffix.lower() in (".step", ".stp"))
    assert files
    for path in files:
        text = path.read_bytes()
        assert tokens.token_errors(text) == lexer_only(text), path.name


OLD_INSTANCE = re.compile(rb"#(\d+)\s*=\s*((?:'(?:[^']|'')*'|/\*.*?\*/|[^;'/]|/(?!\*))*);", re.S)


def instances_one_character_at_a_time(text: bytes) -> dict[int, bytes]:
    """parse_instances as it was: the instance pattern one character at a time, every body through the blanking."""
    return {int(m.group(1)): tokens._STRING.sub(b"''", m.group(2)).strip() for m in OLD_INSTANCE.finditer(tokens.data_section(text))}


def types_from_every_name(instances: dict[int, bytes]) -> dict[str, str]:
    """entity_types as it was: every name found, the first kept for a simple instance."""
    found = {}
    for label, body in instances.items():
        names = [name.upper() for name in tokens._NAME.findall(body)]
        kept = names if body.startswith(b"(") else names[:1]
        found[f"#{label}"] = " ".join(name.decode("ascii") for name in kept)
    return found


INSTANCE_PIECES = [*PIECES, "#1=", "#2 = ", "#3=(", "A(", "B (", "'a;b'", "/* ; */", "DATA;", "(LENGTH_UNIT()", "SI_UNIT(.MILLI.)"]


@fuzz_settings(300)
@given(st.lists(st.sampled_from(INSTANCE_PIECES), max_size=60))
def test_instances_and_types_are_what_the_plain_patterns_give(pieces: list[str]) -> None:
    text = "".join(pieces).encode()
    instances = tokens.parse_instances(text)
    assert instances == instances_one_character_at_a_time(text)
    assert tokens.entity_types(instances) == types_from_every_name(instances)


@pytest.mark.skipif(not CORPUS.is_dir(), reason="the shared corpus (../shared/corpus next to the clone) is absent")
def test_every_corpus_files_instances_and_types_are_what_the_plain_patterns_give() -> None:
    for path in sorted(path for path in CORPUS.iterdir() if path.suffix.lower() in (".step", ".stp")):
        text = path.read_bytes()
        instances = tokens.parse_instances(text)
        assert instances == instances_one_character_at_a_time(text), path.name
        assert tokens.entity_types(instances) == types_from_every_name(instances), path.name
