r"""The text of a STEP file: its tokens (ISO 10303-21's grammar), instances, labels, and what the reader skipped.

One tokenizer for the reader and the validator; no OCP is imported here.

OCCT's STEP lexer is lenient: ``.5``, ``1..2`` are read as other numbers
without a word, ``E5``, ``INF``, ``NAN``, ``1E5`` with a message only.
:func:`token_errors` checks every token of the exchange structure against
ISO 10303-21's grammar (section 6.4: a REAL is ``[sign] digits "." [digits]
[E [sign] digits]``, an INTEGER ``[sign] digits``, an entity name ``#digits``,
an enumeration ``.NAME.``, a keyword ``NAME`` followed by ``(``, strings,
binaries, ``$``, ``*`` and the punctuation ``( ) , = ;``): :func:`polarcad.import_step`
refuses a file with an invalid token (a :class:`~polarcad.StepError` naming
the line and the token), ``polarcad validate`` reports it.

:func:`skipped_entities` says which geometric entities OCCT's reader could not
read or transfer (from its messages): ``import_step`` refuses such a file,
``validate`` reports them as ``occt-reader`` warnings.

>>> token_errors(b"ISO-10303-21;\nDATA;\n#1=CARTESIAN_POINT('',(0.,.5,1..2));\nENDSEC;\nEND-ISO-10303-21;\n")
[(3, '.5'), (3, '1..2')]
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from polarcad.occt.step.records import MessageRecord

__all__ = [
    "token_errors",
    "parse_instances",
    "entity_types",
    "entity_labels",
    "data_section",
    "NON_GEOMETRIC",
    "is_geometric",
    "skipped_entities",
    "held_curves",
]

_TOKENS = (
    rb"(?P<comment>/\*.*?\*/)"
    rb"|(?P<string>'(?:[^']|'')*')"
    rb'|(?P<binary>"[0-9A-Fa-f]*")'
    rb"|(?P<name>#\d+)(?![\w.])"
    rb"|(?P<enum>\.[A-Za-z_][A-Za-z0-9_]*\.)"
    rb"|(?P<real>[+-]?\d+\.\d*(?:[eE][+-]?\d+)?)(?![\w.])"
    rb"|(?P<integer>[+-]?\d+)(?![\w.])"
    rb"|(?P<keyword>!?[A-Za-z_][A-Za-z0-9_]*)(?=\s*\()"
    rb"|(?P<section>(?:HEADER|DATA|ENDSEC))(?=\s*[;(])"
    rb"|(?P<mark>[(),=;$*])"
)
"""The valid tokens of ISO 10303-21 (module docstring), in the order the lexer tries them."""
_LEXER = re.compile(
    rb"\s*(?:" + _TOKENS + rb"|(?P<bad>[^\s(),=;]+)"  # anything else (every character but white space is matched by some token)
    rb")",
    re.S,
)
_VALID = re.compile(rb"(?:\s*(?>" + re.sub(rb"\(\?P<\w+>", b"(", _TOKENS) + rb"))*\s*", re.S)
"""A text of valid tokens only: each token atomic, so it takes the same alternative as :data:`_LEXER` at each place
(the fast answer of :func:`token_errors` for a valid file; the lexer's loop runs only when it fails)."""
_MAGIC = b"ISO-10303-21;"
_END = b"END-ISO-10303-21;"


def token_errors(text: bytes, limit: int = 10) -> list[tuple[int, str]]:
    r"""The tokens of a STEP file that ISO 10303-21's grammar does not allow: (line, token), at most ``limit``.

    Checked: everything between ``ISO-10303-21;`` and the last ``END-ISO-10303-21;``
    (see the module docstring); strings and comments are tokens of their own,
    whatever they hold.

    Examples
    --------
    >>> token_errors(b"ISO-10303-21;\nDATA;\n#1=A(1.E5,-INF,E5,$,#5,'1..2',1E5);\nENDSEC;\nEND-ISO-10303-21;")
    [(3, '-INF'), (3, 'E5'), (3, '1E5')]
    """
    start = text.find(_MAGIC)
    start = 0 if start < 0 else start + len(_MAGIC)
    end = text.rfind(_END)
    end = len(text) if end < start else end
    found: list[tuple[int, str]] = []
    if _VALID.fullmatch(text, start, end):  # every token valid: the same answer without a match object per token
        return found
    for match in _LEXER.finditer(text, start, end):
        if match.lastgroup == "bad":
            line = text.count(b"\n", 0, match.start("bad")) + 1
            found.append((line, match.group("bad").decode("latin-1")[:40]))
            if len(found) >= limit:
                break
    return found


# --------------------------------------------------------------------------------------------- instances and labels

_INSTANCE = re.compile(rb"#(\d+)\s*=\s*((?:'(?:[^']|'')*'|/\*.*?\*/|[^;'/]++|/(?!\*))*);", re.S)
"""An instance: a run of other characters is taken whole (possessive: the same matches as one character at a time,
since only ``'``, ``/`` and ``;`` end a run, without trying every split of it when an instance has no ``;``)."""
_STRING = re.compile(rb"'(?:[^']|'')*'|/\*.*?\*/", re.S)
_NAME = re.compile(rb"([A-Za-z_][A-Za-z0-9_]*)\s*\(")
_IDS = re.compile(rb"(?:^|;)\s*#(\d+)\s*=", re.M)


def data_section(text: bytes) -> bytes:
    r"""The file from its ``DATA;`` on (the whole text without one).

    >>> data_section(b"HEADER;ENDSEC;DATA;#1=A();")
    b'DATA;#1=A();'
    """
    start = text.find(b"DATA;")
    return text[start:] if start >= 0 else text


def parse_instances(text: bytes) -> dict[int, bytes]:
    r"""The DATA section's instances, ``#N`` to their text after ``=`` (strings and comments blanked to ``''``).

    Examples
    --------
    >>> parse_instances(b"DATA;\n#1=CARTESIAN_POINT('a;b',(0.,1.,2.));\n#2 = (A() B(#1));\nENDSEC;")
    {1: b"CARTESIAN_POINT('',(0.,1.,2.))", 2: b'(A() B(#1))'}
    """
    found = {}
    for match in _INSTANCE.finditer(data_section(text)):
        body = match.group(2)
        found[int(match.group(1))] = (_STRING.sub(b"''", body) if b"'" in body or b"/*" in body else body).strip()
    return found


def entity_types(instances: Mapping[int, bytes]) -> dict[str, str]:
    """``#N`` to the instance's entity type (the types of a complex instance joined by spaces).

    >>> entity_types({1: b"CARTESIAN_POINT('',(0.,0.,0.))", 2: b"(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.MILLI.,.METRE.))"})
    {'#1': 'CARTESIAN_POINT', '#2': 'LENGTH_UNIT NAMED_UNIT SI_UNIT'}
    """
    found = {}
    for label, body in instances.items():
        if body.startswith(b"("):  # a complex instance: every type
            kept = [name.upper() for name in _NAME.findall(body)]
        else:  # the first type only (one search, not every nested name)
            first = _NAME.search(body)
            kept = [] if first is None else [first.group(1).upper()]
        found[f"#{label}"] = " ".join(name.decode("ascii") for name in kept)
    return found


def entity_labels(text: bytes, count: int | None) -> list[str] | None:
    r"""The ``#N`` labels of the DATA section in order, when there are as many as OCCT's model has entities.

    Examples
    --------
    >>> entity_labels(b"DATA;\n#10=A();\n#12=B();\nENDSEC;", 2)
    ['10', '12']
    >>> entity_labels(b"DATA;\n#10=A();\nENDSEC;", 2) is None
    True
    """
    ids = [match.group(1).decode() for match in _IDS.finditer(data_section(text))]
    return ids if count is not None and len(ids) == count else None


# --------------------------------------------------------------------------------------------- what the reader skipped

NON_GEOMETRIC = (
    "STYLE", "STYLED", "COLOUR", "COLOR", "FONT", "TEXT", "PRESENTATION", "DRAUGHTING", "ANNOTATION", "DIMENSION",
    "TOLERANCE", "DATUM", "PROPERTY", "LAYER", "INVISIBILITY", "CAMERA", "VIEW", "PRODUCT", "APPROVAL",
    "PERSON", "ORGANIZATION", "DATE", "DOCUMENT", "SECURITY", "CLASSIFICATION", "DESCRIPTIVE", "ATTRIBUTE",
    "SHAPE_ASPECT", "FILL_AREA", "SYMBOL", "MARKER", "PRE_DEFINED", "MEASURE_REPRESENTATION_ITEM", "GROUP",
)  # fmt: skip
"""Words of an entity's type (whole words: ``SHAPE_REPRESENTATION`` is no ``PRESENTATION``) that mark it as no
geometry: styles, fonts, presentation, PMI, product data."""
_SAID = ("FONT", "STYLE", "COLOUR", "COLOR", "PRESENTATION", "LAYER")
"""Words in the reader's message (the parameter it names) that mark it as about no geometry."""


def is_geometric(entity_type: str, said: str = "") -> bool:
    """Whether a reader message is about geometry: neither the entity's type nor the message names a non-geometric thing.

    >>> is_geometric("B_SPLINE_CURVE_WITH_KNOTS"), is_geometric("SURFACE_STYLE_USAGE"), is_geometric("", "Parameter n0.6 (font)")
    (True, False, False)
    >>> is_geometric("GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION"), is_geometric("STYLED_ITEM")
    (True, False)
    """
    kind, text = "_" + re.sub(r"[\s_]+", "_", entity_type.upper()) + "_", said.upper()
    return not any(f"_{word}_" in kind for word in NON_GEOMETRIC) and not any(word in text for word in _SAID)


def entity_name(number: int, labels: Sequence[str] | None) -> str:
    """``#label`` of OCCT's entity ``number`` (1-based), or ``number N`` without labels for it.

    >>> entity_name(2, ["10", "12"]), entity_name(3, ["10", "12"]), entity_name(2, None)
    ('#12', 'number 3', 'number 2')
    """
    return f"#{labels[number - 1]}" if labels and 0 < number <= len(labels) else f"number {number}"


def skipped_entities(
    messages: Sequence[MessageRecord], labels: Sequence[str] | None, types: Mapping[str, str] | None = None
) -> list[tuple[str, str, str, bool]]:
    """What OCCT's reader could not read or transfer: (entity name, "parse" or "transfer", what it said, geometric).

    Every failure it reported, and every entity it dropped in transfer ("not mapped to TopoDS"; transfer
    warnings are otherwise healing notes). ``geometric`` (:func:`is_geometric`, the type from ``types``:
    ``#label`` to the entity's type): a curve or a shape may be missing from what was read.

    Examples
    --------
    >>> warnings = ["Missing seam-edge added", "Entity not mapped to TopoDS "]
    >>> messages = [{"number": 2, "stage": "transfer", "fails": [], "warnings": warnings}]
    >>> skipped_entities(messages, ["1", "5"], {"#5": "B_SPLINE_CURVE_WITH_KNOTS"})
    [('#5', 'transfer', 'Entity not mapped to TopoDS', True)]
    """
    found = []
    for message in messages:
        dropped = [text for text in message["warnings"] if "not mapped" in text] if message["stage"] == "transfer" else []
        texts = message["fails"] + dropped
        if not texts:
            continue
        said = "; ".join(text.strip() for text in texts)
        name = entity_name(message["number"], labels)
        action = "parse" if message["stage"] == "load" else "transfer"
        found.append((name, action, said, is_geometric((types or {}).get(name, ""), said)))
    return found


_SETS = re.compile(rb"GEOMETRIC_(?:CURVE_)?SET\s*\(", re.I)
_EDGE = re.compile(rb"EDGE_CURVE\s*\(", re.I)
_CURVES = ("CURVE", "LINE", "CIRCLE", "ELLIPSE", "PARABOLA", "HYPERBOLA", "POLYLINE")


def held_curves(instances: Mapping[int, bytes], edges: bool = True) -> int:
    """The curves a file holds, as the reader makes edges of them: the curves of its curve sets, and its EDGE_CURVEs.

    OCCT's reader makes at least one edge of each (a composite curve or a polyline: one per segment);
    ``edges`` False: the curve sets' curves only (the loose edges).

    >>> held_curves(parse_instances(b"DATA;#1=GEOMETRIC_CURVE_SET('',(#2,#3));#2=LINE('',#4,#5);#3=CARTESIAN_POINT('',(0.,0.));"))
    1
    """
    count = 0
    for body in instances.values():
        if _SETS.match(body):
            refs = [instances.get(int(ref), b"") for ref in re.findall(rb"#(\d+)", body)]
            count += sum(1 for ref in refs if any(word in (ref.split(b"(")[0].upper().decode("latin-1")) for word in _CURVES))
        elif edges and _EDGE.match(body):
            count += 1
    return count
