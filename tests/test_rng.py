"""The kernel's xoshiro256** streams: bit-exact, reproducible, independent, uniform."""

import numpy as np
import pytest
from scipy import stats

from granf.dsmc import RandomStreams
from xoshiro_reference import Xoshiro256

SIGNED = lambda u: u - (1 << 64) if u >= 1 << 63 else u  # noqa: E731


@pytest.mark.parametrize("seed", [0, 1, 42, 2**63, 2**64 - 1])
def test_seeding_and_jumps_match_reference(seed):
    streams = RandomStreams(seed, replicas=3)
    ref = Xoshiro256(seed)
    for r in range(3):
        assert [int(x) for x in streams.state[:, r]] == [SIGNED(w) for w in ref.s], f"replica {r}"
        ref.jump()


def test_uniform_draws_match_reference_bit_for_bit():
    streams = RandomStreams(12345, replicas=2)
    ref = Xoshiro256(12345)
    ref.jump()  # replica 1
    got = streams.uniform(1000, replica=1)
    want = np.array([ref.uniform() for _ in range(1000)])
    assert np.array_equal(got, want)


def test_same_seed_same_stream_and_state_advances():
    a, b = RandomStreams(7, 2), RandomStreams(7, 2)
    first = a.uniform(100, 1)
    assert np.array_equal(first, b.uniform(100, 1))
    assert not np.array_equal(first, a.uniform(100, 1))  # the state moved on


def test_replicas_and_seeds_give_different_uncorrelated_streams():
    s = RandomStreams(99, 3)
    u0, u1 = s.uniform(100_000, 0), s.uniform(100_000, 1)
    u_other = RandomStreams(100, 1).uniform(100_000, 0)
    assert not np.array_equal(u0, u1)
    for other in (u1, u_other):
        r = np.corrcoef(u0, other)[0, 1]
        assert abs(r) < 5 / np.sqrt(len(u0)), r  # 5 sigma for independent streams


def _chi2_uniform(u, bins=1000):
    counts, _ = np.histogram(u, bins=bins, range=(0.0, 1.0))
    expected = len(u) / bins
    return ((counts - expected) ** 2 / expected).sum(), bins - 1


def test_uniformity_chi_square_and_ks_on_a_million_draws():
    u = RandomStreams(2026, 1).uniform(1_000_000)
    assert u.min() >= 0.0 and u.max() < 1.0
    chi2, dof = _chi2_uniform(u)
    # 5 sigma band of the chi-square statistic with 999 degrees of freedom.
    assert abs(chi2 - dof) < 5 * np.sqrt(2 * dof), chi2
    assert stats.kstest(u, "uniform").statistic < 1.95 / np.sqrt(len(u))  # p ~ 1e-3
    # The bound has power: a 3% distortion of the same numbers fails it.
    chi2_bad, _ = _chi2_uniform(u**1.03)
    assert abs(chi2_bad - dof) > 5 * np.sqrt(2 * dof)


def test_unit_vectors_are_isotropic():
    n = 400_000
    e = RandomStreams(5, 1).unit_vectors(n)
    assert e.shape == (n, 3)
    assert np.allclose(np.linalg.norm(e, axis=1), 1.0, atol=1e-14)
    # <n_k> = 0 with sd 1/sqrt(3n); <n_k n_l> = delta_kl / 3 with sd <= sqrt(4/45 / n).
    assert np.all(np.abs(e.mean(axis=0)) < 5 / np.sqrt(3 * n))
    second = e.T @ e / n
    assert np.all(np.abs(second - np.eye(3) / 3) < 5 * np.sqrt(4 / 45 / n))
    # z = cos(theta) uniform in [-1, 1] (Archimedes).
    assert stats.kstest(e[:, 2], "uniform", args=(-1, 2)).pvalue > 1e-3


def test_derived_seeds_are_numpys_seed_sequence_bit_for_bit():
    """granf.seeds writes SeedSequence out in plain integers (so a command need
    not import numpy.random): the same words as numpy's, for one- and
    multi-word seeds, empty, short and long spawn keys, one and several words."""
    import hashlib
    import random

    from granf.seeds import derived_seed, seed_sequence_state

    rng = random.Random(5)
    seeds = [0, 1, 2**32 - 1, 2**32, 2**63, 2**64 - 1, 2**100 + 7] + [rng.getrandbits(64) for _ in range(40)]
    for seed in seeds:
        for key in [(), (0,), (2**40,), tuple(rng.getrandbits(32) for _ in range(rng.randint(1, 7)))]:
            want = np.random.SeedSequence(seed, spawn_key=key).generate_state(3, np.uint64)
            assert seed_sequence_state(seed, key, 3) == [int(w) for w in want], (seed, key)
    digest = hashlib.sha256(b"pilot").digest()
    words = tuple(int.from_bytes(digest[4 * k: 4 * k + 4], "little") for k in range(4))
    assert derived_seed(9, "pilot") == int(np.random.SeedSequence(9, spawn_key=words).generate_state(1, np.uint64)[0])
