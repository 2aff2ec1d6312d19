"""The ``stack`` fixture: every shared adapter test runs once per CAD stack (the absent one skips)."""

from __future__ import annotations

import pytest

from tests.adapters.stacks import NAMES, StackUnderTest, load


@pytest.fixture(params=NAMES)
def stack(request: pytest.FixtureRequest) -> StackUnderTest:
    return load(request.param)
