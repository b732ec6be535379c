"""Test-suite settings: hypothesis explores new examples locally and is reproducible in CI.

With ``CI`` set (as .ci/run's environment has it), every property test draws the same
examples on every run (``derandomize``), so a submission cannot fail at random; a local
run keeps exploring and prints any failure as an ``@example`` to keep.
"""

import os

from hypothesis import settings

settings.register_profile("ci", derandomize=True, print_blob=True)
settings.register_profile("dev", print_blob=True)
settings.load_profile("ci" if os.environ.get("CI") else "dev")
