"""Seeds derived from a user's seed, keyed by what they are for.

numpy's SeedSequence of the seed, spawned at a child keyed by a string (its
SHA-256 as four 32-bit words): independent of the order in which the keyed
things run, and the same on every machine.
"""

from __future__ import annotations

import hashlib

import numpy as np

__all__ = ["derived_seed"]


def derived_seed(seed: int, key: str) -> int:
    """A 64-bit seed for `key`, derived from `seed`."""
    digest = hashlib.sha256(key.encode()).digest()
    words = tuple(int.from_bytes(digest[4 * k: 4 * k + 4], "little") for k in range(4))
    return int(np.random.SeedSequence(seed, spawn_key=words).generate_state(1, np.uint64)[0])
