"""Test set-up: import pqh from the build tree, locate the CLI, fix the Hypothesis profile.

PQH_BUILD_DIR (default build/default) is the CMake build directory: its python/ folder holds the
importable package and its tools/pqh the command line the grasp test compares against. Set
PQH_TEST_INSTALLED=1 to test the pqh that `import pqh` finds instead (an installed one).

Hypothesis profiles (PQH_HYPOTHESIS_PROFILE): `ci` (the default) is derandomised, so every run draws
the same examples and the suite cannot turn red by luck; `campaign` draws 50 times as many random
examples, from PQH_HYPOTHESIS_SEED (or --hypothesis-seed) or else a random seed, which the run prints
in its header; PQH_HYPOTHESIS_SEED=N reruns it.
"""

import os
import pathlib
import random
import sys

from hypothesis import HealthCheck, settings
from hypothesis.database import DirectoryBasedExampleDatabase

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("PQH_BUILD_DIR", ROOT / "build" / "default"))
CLI = BUILD / "tools" / "pqh"

if os.environ.get("PQH_TEST_INSTALLED") != "1":
    sys.path.insert(0, str(BUILD / "python"))

_SLOW = [HealthCheck.too_slow, HealthCheck.filter_too_much, HealthCheck.data_too_large]
settings.register_profile("ci", derandomize=True, database=None, max_examples=100, deadline=None,
                          suppress_health_check=_SLOW, print_blob=True)
# The campaign's failures are kept in the build tree and replayed first by the next campaign.
settings.register_profile("campaign", max_examples=1500, deadline=None, suppress_health_check=_SLOW,
                          print_blob=True, database=DirectoryBasedExampleDatabase(str(BUILD / "hypothesis")))
PROFILE = os.environ.get("PQH_HYPOTHESIS_PROFILE", "ci")
settings.load_profile(PROFILE)
SEED = None


def pytest_configure(config):
    global SEED
    if PROFILE == "ci":
        return
    from hypothesis import core

    given = config.getoption("hypothesis_seed", default=None)
    SEED = int(given) if given is not None else int(os.environ.get("PQH_HYPOTHESIS_SEED", random.randrange(2**32)))
    core.global_force_seed = SEED


def pytest_report_header(config):
    import pqh

    seed = "derandomized" if SEED is None else f"seed {SEED} (rerun: PQH_HYPOTHESIS_SEED={SEED})"
    return [f"pqh from {pathlib.Path(pqh.__file__).parent}; CLI {CLI}",
            f"Hypothesis profile {PROFILE!r}, {seed}"]


def comparable(fields, drop=()):
    """A result dict with NaN made comparable (NaN != NaN) and the keys in `drop` left out."""
    import math

    return {key: ("NaN" if isinstance(value, float) and math.isnan(value) else value)
            for key, value in fields.items() if key not in drop}
