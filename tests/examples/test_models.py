"""The example models in models/: each builds in its stack into a valid shape made with exact curves."""

from __future__ import annotations

import importlib.util

import pytest

pytest.importorskip("OCP")

import polarcad
from polarcad.examples import Model, load_models

from OCP.BRepCheck import BRepCheck_Analyzer

MODELS = load_models()


def _available(stack: str) -> bool:
    return stack == "any" or importlib.util.find_spec(stack) is not None


def test_there_are_at_least_five_models_covering_both_stacks() -> None:
    assert len(MODELS) >= 5
    assert {module.STACK for module in MODELS.values()} >= {"any", "build123d", "cadquery"}
    for module in MODELS.values():
        assert module.build.__doc__ and module.NAME


@pytest.mark.parametrize("name", sorted(MODELS))
def test_model_builds_a_valid_shape_with_exact_curves(name: str) -> None:
    module = MODELS[name]
    if not _available(module.STACK):
        pytest.skip(f"the {name} model needs {module.STACK}, absent in this environment")
    model = module.build()
    assert isinstance(model, Model) and model.name == module.NAME and model.curves
    shape = getattr(model.shape, "wrapped", model.shape)
    assert BRepCheck_Analyzer(shape).IsValid()
    for curve in model.curves:
        assert isinstance(curve, (polarcad.BezierCurve, polarcad.BSplineCurve))
        assert BRepCheck_Analyzer(polarcad.to_topods_edge(curve)).IsValid()
    if model.original is not None:
        from polarcad.tools.preview import mesh_comparison

        comparison = mesh_comparison(model.original, model.shape, samples=500)
        # the same letters, meshed twice by OCCT: only the meshes' own deflection differs
        assert comparison["hausdorff"] <= 0.01 * comparison["size"]
        assert abs(comparison["volume_difference"]) <= 0.01 * abs(comparison["volume_before"])
