import os

import numpy as np
import pytest

# Under pytest-xdist each worker gets one core: a DSMC run there defaults to
# one thread (two workers x two OpenMP threads on two cores only contend).
# Results do not depend on the thread count (tests/test_dsmc_kernel.py runs
# the same seed on 1, 2 and 3 threads with `threads=` given explicitly).
if os.environ.get("PYTEST_XDIST_WORKER"):
    os.environ.setdefault("GRANF_THREADS", "1")


@pytest.fixture
def rng():
    """A NumPy generator for test-side randomness (never the kernel's)."""
    return np.random.default_rng(20261212)
