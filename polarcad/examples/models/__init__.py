"""Example parametric models: each module has STACK and build() -> polarcad.examples.Model.

The demo (`polarcad demo`) and the tests import them by file path; see
polarcad/examples/__init__.py for what a model returns.
"""
