"""Example parametric models: each module has STACK and build() -> polarcad.models_api.Model.

The demo (`polarcad demo`) and the tests import them by file path; see
polarcad/models_api.py for what a model returns.
"""
