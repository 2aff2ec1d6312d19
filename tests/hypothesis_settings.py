"""Hypothesis settings of the bad-input tests: a few derandomized examples in ``make test``, many in ``make fuzz``.

``make fuzz`` sets ``POLARCAD_FUZZ_EXAMPLES`` (the number of examples per test) and the tests draw fresh
random values; without it each test runs ``default`` examples from a fixed seed, in a few seconds.
"""

from __future__ import annotations

import os

from hypothesis import HealthCheck, settings

FUZZ_VARIABLE = "POLARCAD_FUZZ_EXAMPLES"


def fuzz_settings(default: int = 25) -> settings:
    """The settings of one bad-input test: ``default`` derandomized examples, or ``$POLARCAD_FUZZ_EXAMPLES`` random ones."""
    examples = os.environ.get(FUZZ_VARIABLE)
    return settings(
        max_examples=int(examples) if examples else default,
        derandomize=not examples,
        deadline=None,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
    )
