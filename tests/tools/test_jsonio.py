"""polarcad.tools.jsonio: one JSON policy (NaN and infinities as null), valid JSON for everything the tools write."""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path

import numpy as np
import pytest

from polarcad.tools.jsonio import dumps, jsonable, write_json


@dataclasses.dataclass(frozen=True)
class Row:
    name: str
    value: float
    where: Path


class WithToDict:
    def to_dict(self) -> dict[str, float]:
        return {"gap": math.inf}


def test_nan_and_infinities_are_null_everywhere() -> None:
    data = {
        "float": math.nan,
        "inf": -math.inf,
        "numpy": np.float64("nan"),
        "float32": np.float32("inf"),
        "array": np.array([1.0, np.nan, np.inf]),
        "nested": [(math.nan, {"x": np.array([[np.inf]])})],
    }
    text = dumps(data)
    assert "NaN" not in text and "Infinity" not in text and '"nan"' not in text
    assert json.loads(text) == {
        "float": None,
        "inf": None,
        "numpy": None,
        "float32": None,
        "array": [1.0, None, None],
        "nested": [[None, {"x": [[None]]}]],
    }
    json.dumps(jsonable(data), allow_nan=False)  # raises ValueError if a NaN were left


def test_numpy_paths_dataclasses_and_to_dict() -> None:
    data = {
        "int": np.int64(3),
        "bool": np.bool_(False),
        "text": np.str_("edge"),
        "path": Path("out") / "r.json",
        "row": Row("a", np.float64(0.5), Path("x")),
        "report": WithToDict(),
        7: "a key that is not a string",
    }
    assert jsonable(data) == {
        "int": 3,
        "bool": False,
        "text": "edge",
        "path": str(Path("out") / "r.json"),
        "row": {"name": "a", "value": 0.5, "where": "x"},
        "report": {"gap": None},
        "7": "a key that is not a string",
    }
    assert type(jsonable(data)["int"]) is int and type(jsonable(data)["bool"]) is bool


def test_what_json_cannot_write_is_refused() -> None:
    with pytest.raises(TypeError, match="not JSON serializable"):
        dumps({"curve": object()})


def test_write_json_creates_the_folder_and_ends_with_a_newline(tmp_path: Path) -> None:
    path = write_json({"edges": np.arange(3), "worst": np.float64(np.nan)}, tmp_path / "new" / "report.json")
    text = path.read_text(encoding="utf-8")
    assert path == tmp_path / "new" / "report.json" and text.endswith("}\n") and text.startswith('{\n  "edges"')
    assert json.loads(text) == {"edges": [0, 1, 2], "worst": None}
