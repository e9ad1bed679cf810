"""Seeds derived from a user's seed, keyed by what they are for.

numpy's SeedSequence of the seed, spawned at a child keyed by a string (its
SHA-256 as four 32-bit words): independent of the order in which the keyed
things run, and the same on every machine.

The SeedSequence hash is written out here in plain integers (O'Neill's
seed_seq_fe as numpy implements it, numpy/random/bit_generator.pyx), the
same bits as ``np.random.SeedSequence(seed, spawn_key=words)
.generate_state(1, np.uint64)``: importing numpy.random would slow every
command's start-up for this one call (tests/test_rng.py compares the two
over seeds and keys).
"""

from __future__ import annotations

import hashlib
from itertools import cycle

__all__ = ["derived_seed", "seed_sequence_state"]

_MASK32 = 0xFFFFFFFF
_POOL_SIZE = 4
_INIT_A, _MULT_A = 0x43B0D7E5, 0x931E8875
_INIT_B, _MULT_B = 0x8B51F9DD, 0x58F38DED
_MIX_MULT_L, _MIX_MULT_R = 0xCA01F9DD, 0x4973F715
_XSHIFT = 16


def _words(n: int) -> list[int]:
    """n as little-endian 32-bit words; 0 is one word."""
    if n < 0:
        raise ValueError("seed sequence entropy must be non-negative")
    out = [n & _MASK32]
    n >>= 32
    while n:
        out.append(n & _MASK32)
        n >>= 32
    return out


def _pool(entropy: int, spawn_key: tuple[int, ...]) -> list[int]:
    """The mixed entropy pool of SeedSequence(entropy, spawn_key=...)."""
    run = _words(entropy)
    spawn = [w for k in spawn_key for w in _words(k)]
    if spawn and len(run) < _POOL_SIZE:
        run += [0] * (_POOL_SIZE - len(run))
    data = run + spawn
    h = _INIT_A

    def hashmix(value: int) -> int:
        nonlocal h
        value ^= h
        h = (h * _MULT_A) & _MASK32
        value = (value * h) & _MASK32
        return value ^ (value >> _XSHIFT)

    def mix(x: int, y: int) -> int:
        r = (_MIX_MULT_L * x - _MIX_MULT_R * y) & _MASK32
        return r ^ (r >> _XSHIFT)

    pool = [hashmix(data[i] if i < len(data) else 0) for i in range(_POOL_SIZE)]
    for src in range(_POOL_SIZE):
        for dst in range(_POOL_SIZE):
            if src != dst:
                pool[dst] = mix(pool[dst], hashmix(pool[src]))
    for src in range(_POOL_SIZE, len(data)):
        for dst in range(_POOL_SIZE):
            pool[dst] = mix(pool[dst], hashmix(data[src]))
    return pool


def seed_sequence_state(entropy: int, spawn_key: tuple[int, ...] = (), n_words: int = 1) -> list[int]:
    """SeedSequence(entropy, spawn_key=spawn_key).generate_state(n_words,
    np.uint64), as Python ints."""
    h = _INIT_B
    out32 = []
    src = cycle(_pool(entropy, spawn_key))
    for _ in range(2 * n_words):
        v = next(src) ^ h
        h = (h * _MULT_B) & _MASK32
        v = (v * h) & _MASK32
        out32.append(v ^ (v >> _XSHIFT))
    return [out32[2 * k] | (out32[2 * k + 1] << 32) for k in range(n_words)]


def derived_seed(seed: int, key: str) -> int:
    """A 64-bit seed for `key`, derived from `seed`."""
    digest = hashlib.sha256(key.encode()).digest()
    words = tuple(int.from_bytes(digest[4 * k: 4 * k + 4], "little") for k in range(4))
    return seed_sequence_state(int(seed), words)[0]
