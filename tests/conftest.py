import numpy as np
import pytest


@pytest.fixture
def rng():
    """A NumPy generator for test-side randomness (never the kernel's)."""
    return np.random.default_rng(20261212)
