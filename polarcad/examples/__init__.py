"""The example models: what a model returns, and how the demo and the tests find them.

A model is a module in ``polarcad/examples/models/`` (the repository's top-level
``models/`` is the same folder) with ``STACK`` ("any", "build123d" or
"cadquery"), ``NAME`` and ``build()`` returning a :class:`Model`. The models ship
inside the package, so an installed polarcad finds them too.
"""

from __future__ import annotations

import importlib.util
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import Any

from polarcad.errors import PolarcadError

__all__ = ["Model", "compound", "models_directory", "load_models"]


@dataclass
class Model:
    """A built model: its name, a sentence, the exact curves it uses, and its shape.

    ``shape`` is a build123d / CadQuery shape or a ``TopoDS_Shape``;
    ``original``, when given, is the shape before its curves were replaced by
    exact Bezier pieces (the demo compares the two meshes).
    """

    name: str
    description: str
    curves: list[Any]
    shape: Any
    original: Any = None
    extra: dict[str, Any] = field(default_factory=dict)


def compound(curves: list[Any]) -> Any:
    """A ``TopoDS_Compound`` of the exact edges of ``curves`` (needs OCP)."""
    from polarcad.occt.edges import to_topods_edge
    from polarcad.occt.helpers import compound as make_compound

    return make_compound(to_topods_edge(curve) for curve in curves)


def models_directory() -> Path:
    """The folder of the example models, shipped inside the package.

    >>> models_directory().name
    'models'
    """
    return Path(__file__).resolve().parent / "models"


def load_models(directory: Path | None = None) -> dict[str, ModuleType]:
    """Every model module in ``directory``, by file name, sorted.

    >>> sorted(load_models())[:2]
    ['bracket', 'cam']
    """
    directory = models_directory() if directory is None else Path(directory)
    if not directory.is_dir():
        raise PolarcadError(f"expected a folder of models at {directory}, found none")
    modules = {}
    for path in sorted(directory.glob("*.py")):
        if path.name.startswith("_"):
            continue
        spec = importlib.util.spec_from_file_location(f"polarcad_models.{path.stem}", path)
        if spec is None or spec.loader is None:
            raise PolarcadError(f"expected a Python model module at {path}, but it cannot be loaded")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        modules[path.stem] = module
    return modules
