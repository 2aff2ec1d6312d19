"""One JSON writer for the tools: the validator's report, the demo's files, the report's data.

The policy, the same for every file polarcad writes:

* NaN and the infinities become ``null``: JSON has no such numbers (Python's
  ``NaN`` / ``Infinity`` tokens are not JSON, and a string ``"nan"`` would put
  text where readers expect a number). ``null`` reads as "no measurement", which
  is what a NaN deviation or gap means in a report; it is also what JavaScript's
  ``JSON.stringify`` writes for them. The output always passes
  ``json.dumps(..., allow_nan=False)``.
* numpy scalars become Python numbers (then the rule above), numpy arrays,
  tuples and lists become lists, :class:`pathlib.Path` values strings, mapping
  keys strings; an object with a ``to_dict()`` method (the validator's reports)
  becomes that dict, any other dataclass instance the dict of its fields.
* Anything else is handed to :mod:`json` as it is (which raises ``TypeError``
  for what it cannot write).

>>> import numpy as np

from polarcad.occt.output import checked_path, write_atomically
>>> dumps({"gap": float("nan"), "worst": np.float32("inf"), "edges": np.arange(2)}, indent=None)
'{"gap": null, "worst": null, "edges": [0, 1]}'
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
from collections.abc import Mapping
from pathlib import Path, PurePath
from typing import Any

import numpy as np

from polarcad.occt.output import checked_path, write_atomically

__all__ = ["jsonable", "dumps", "write_json"]


def jsonable(value: Any) -> Any:
    """``value`` as plain JSON data under the module's policy (NaN and infinities as None).

    Parameters
    ----------
    value : Any
        Numbers, strings, None, mappings, sequences, numpy values, paths,
        dataclasses or objects with ``to_dict()``, nested in any way.

    Returns
    -------
    Any
        Dicts with string keys, lists, finite floats, ints, bools, strings and None
        (other values are returned unchanged).

    Examples
    --------
    >>> import numpy as np, pathlib
    >>> jsonable({1: (np.float64(0.5), float("-inf")), "path": pathlib.PurePosixPath("a/b.json"), "ok": np.bool_(True)})
    {'1': [0.5, None], 'path': 'a/b.json', 'ok': True}
    """
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if value is None or isinstance(value, (str, int)):
        return value
    if isinstance(value, Mapping):
        return {str(key): jsonable(item) for key, item in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [jsonable(item) for item in value]
    if isinstance(value, PurePath):
        return str(value)
    if callable(getattr(value, "to_dict", None)):
        return jsonable(value.to_dict())
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {item.name: jsonable(getattr(value, item.name)) for item in dataclasses.fields(value)}
    return value


def dumps(value: Any, *, indent: int | None = 2) -> str:
    """The JSON text of ``value`` (see :func:`jsonable`); never writes ``NaN`` or ``Infinity``.

    Parameters
    ----------
    value : Any
        What to write.
    indent : int, optional
        Spaces per level (None: one line).

    Returns
    -------
    str
        The JSON text, without a final newline.

    Examples
    --------
    >>> dumps([1.0, float("nan")], indent=None)
    '[1.0, null]'
    """
    return json.dumps(jsonable(value), indent=indent, allow_nan=False)


def write_json(value: Any, path: str | os.PathLike[str]) -> Path:
    """Write ``value`` as JSON (indented, UTF-8, a final newline) to ``path``, creating its folder.

    Parameters
    ----------
    value : Any
        What to write (see :func:`jsonable`).
    path : str or os.PathLike
        The file, written whole or not at all (:func:`polarcad.occt.output.write_atomically`: a symbolic link
        followed, a FIFO, device or folder refused).

    Returns
    -------
    Path
        The file written.

    Examples
    --------
    >>> import tempfile, pathlib, json
    >>> out = write_json({"deviation": float("nan")}, pathlib.Path(tempfile.mkdtemp()) / "new" / "r.json")
    >>> json.loads(out.read_text())
    {'deviation': None}
    """
    target = checked_path(path, "the JSON file")
    target.parent.mkdir(parents=True, exist_ok=True)
    return write_atomically(target, dumps(value) + "\n", "the JSON file")
