"""The collision kernel, one collision at a time, and the driver's contracts."""

import numpy as np
import pytest
from scipy import stats

from granf import InputError, Mixture, dsmc
from granf.dsmc import RandomStreams


def test_fast_scattering_samples_the_papers_collision_kernel(rng):
    """Kernel: (g.s) s with s uniform on the sphere accepted with probability
    Theta(g.s)(g_hat.s) (Sec. IV, steps 1-2) against the kernel's
    (g - |g| n)/2, n uniform. Same distribution of (g.s) and of the direction."""
    g = np.array([0.3, -1.2, 0.7])
    gn = np.linalg.norm(g)
    n = 200_000
    fast = RandomStreams(11).scatter_impulses(g, n)
    s = rng.normal(size=(4 * n + 100_000, 3))
    s /= np.linalg.norm(s, axis=1, keepdims=True)
    c = s @ (g / gn)
    keep = rng.random(len(c)) < np.clip(c, 0, None)
    paper = (gn * c[keep])[:, None] * s[keep]
    # The paper's rule accepts 1/4 of uniform directions on average: same rate as |g|/g_max with g_max/4.
    assert abs(keep.mean() - 0.25) < 5 * np.sqrt(0.25 * 0.75 / len(c))
    ghat = g / gn
    e1 = np.cross(ghat, [1.0, 0, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(ghat, e1)
    for f in (lambda h: h @ ghat, lambda h: np.arctan2(h @ e2, h @ e1), lambda h: np.linalg.norm(h, axis=1)):
        assert stats.ks_2samp(f(fast), f(paper)).pvalue > 1e-3
    # Geometry: h = (g.s) s, so g.h = |h|^2 for every draw.
    assert np.allclose(fast @ g, (fast**2).sum(axis=1), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("mk,ml,alpha", [(1.0, 1.0, 0.8), (10.0, 1.0, 0.5), (0.3, 7.0, 1.0), (2.0, 2.0, 0.05)])
def test_each_collision_conserves_momentum_and_loses_the_hard_sphere_energy(rng, mk, ml, alpha):
    n = 5000
    vk, vl = rng.normal(size=(n, 3)), rng.normal(size=(n, 3)) * 2
    nk, nl, de_k, de_l = RandomStreams(3).collide(vk, vl, mk, ml, alpha)
    p_before, p_after = mk * vk + ml * vl, mk * nk + ml * nl
    assert np.allclose(p_after, p_before, rtol=0, atol=1e-13 * np.abs(p_before).max())
    g, g_new = vk - vl, nk - nl
    h = (vk - nk) / (ml / (mk + ml) * (1 + alpha))          # (g.s) s from Eq. (4.3)
    gs2 = (h**2).sum(axis=1)                                  # (g.s)^2
    assert np.allclose((g * h).sum(1), gs2, rtol=1e-10, atol=1e-12)            # h along s, s.g > 0
    assert np.allclose((g_new * h).sum(1), -alpha * gs2, rtol=1e-9, atol=1e-12)  # normal part reversed, times alpha
    m_red = mk * ml / (mk + ml)
    loss = -(1 - alpha**2) / 2 * m_red * gs2                  # energy lost per collision
    assert np.allclose(de_k + de_l, loss, rtol=1e-9, atol=1e-12)
    e_before = 0.5 * (mk * (vk**2).sum(1) + ml * (vl**2).sum(1))
    e_after = 0.5 * (mk * (nk**2).sum(1) + ml * (nl**2).sum(1))
    assert np.allclose(e_after - e_before, loss, rtol=1e-9, atol=1e-12)


def _short(threads, seed=5, replicas=3):
    sim = dsmc.Simulation(Mixture.common_alpha(4, 0.5, 1.3, 0.7), "shear", 3000, replicas, seed,
                          initial_temperature=0.1, threads=threads)
    m, e = sim.advance(300, sim.time_step(0.05, 0.02), 10)
    return sim, m, e


def test_same_seed_same_numbers_whatever_the_thread_count():
    a, ma, ea = _short(threads=1)
    b, mb, eb = _short(threads=2)
    assert np.array_equal(ma, mb) and np.array_equal(ea, eb)
    assert np.array_equal(a.velocities, b.velocities) and np.array_equal(a.counters, b.counters)
    c, mc, _ = _short(threads=2, seed=6)
    assert not np.array_equal(ma, mc)
    # Replica r's stream and initial state do not depend on how many replicas
    # run (the time step does: it follows the replica-averaged temperature).
    one = dsmc.Simulation(Mixture.common_alpha(4, 0.5, 1.3, 0.7), "shear", 3000, 1, 5, initial_temperature=0.1)
    three = dsmc.Simulation(Mixture.common_alpha(4, 0.5, 1.3, 0.7), "shear", 3000, 3, 5, initial_temperature=0.1)
    assert np.array_equal(one.velocities[:, :, 0], three.velocities[:, :, 0])
    assert np.array_equal(one.state[:, 0], three.state[:, 0])


def test_momentum_is_conserved_to_round_off_in_inelastic_runs():
    for flow in ("shear", "cooling", "free"):
        sim = dsmc.Simulation(Mixture(3, 2, 0.7, 0.6, 0.8, 0.7), flow, 4000, 2, 9, initial_temperature=0.2)
        scale = np.sqrt(0.2) * 4000
        assert np.abs(sim.momentum().sum(axis=1)).max() < 1e-12 * scale
        sim.advance(400, sim.time_step(0.05, 0.02), 50)
        total = sim.momentum().sum(axis=1)  # over species: collisions exchange momentum between them
        assert np.abs(total).max() < 1e-11 * scale, flow


def test_counters_are_consistent():
    sim, _, _ = _short(threads=2)
    cand, coll, exceeded = sim.counters
    assert np.all(coll > 0) and np.all(coll <= cand) and np.all(exceeded <= coll)
    assert sim.steps == 300 and sim.kernel_seconds > 0


@pytest.mark.parametrize("kwargs,match", [
    (dict(particles=3), "particles"), (dict(particles=-10), "particles"), (dict(replicas=0), "replicas"),
    (dict(seed=-4), "seed"), (dict(flow="sideways"), "flow"), (dict(engine="gpu"), "engine"),
    (dict(threads=0), "threads"), (dict(initial_temperature=float("nan")), "initial_temperature"),
])
def test_bad_simulation_arguments_raise_value_error(kwargs, match):
    with pytest.raises(ValueError, match=match):
        dsmc.Simulation(Mixture.common_alpha(2, 1, 1, 0.8), **kwargs)


def test_bad_run_arguments_and_elastic_shear():
    m = Mixture.common_alpha(2, 1, 1, 0.8)
    with pytest.raises(InputError, match="collision_step"):
        dsmc.run(m, collision_step=1.5)
    with pytest.raises(InputError, match="no steady shear state"):
        dsmc.run(Mixture.common_alpha(2, 1, 1, 1.0))
    with pytest.raises(InputError, match="dt"):
        dsmc.Simulation(m).advance(1, -1.0)


def test_simulation_has_a_readable_repr_and_as_dict():
    sim = dsmc.Simulation(Mixture.common_alpha(4, 1 / 3, 1, 0.8), "cooling", 400, 2, seed=9)
    sim.advance(5, sim.time_step(0.05, 0.02))
    assert repr(sim) == ("Simulation(cooling, mu=4, delta=0.333333, w=1, alpha=(0.8, 0.8, 0.8), N1=100, N2=300, "
                         f"replicas=2, seed=9, steps=5, time={sim.time:.4g})")
    d = sim.as_dict()
    assert (d["N1"], d["N2"], d["steps"], d["replicas"]) == (100, 300, 5, 2) and sum(d["collisions"].values()) > 0


def test_the_python_mirror_of_the_kernel_codes_agrees_with_the_kernel():
    """granf_codes' error codes and effect positions (fortran/granf_codes.f90)
    against their Python mirror in granf.dsmc.state, by name."""
    from granf import _kernel
    from granf.dsmc.state import EFFECTS, KERNEL_ERRORS
    codes, positions = _kernel.granf_api.kernel_codes()
    assert list(codes) == [0, *sorted(KERNEL_ERRORS)]
    assert [KERNEL_ERRORS[c] for c in codes[1:]] == ["particle count", "mass", "temperature", "parameter"]
    order = ("shear_updates", "thermostat_rescales", "temperature", "tensor", "energy")   # kernel_codes' order
    assert [EFFECTS[p - 1] for p in positions] == list(order)


def test_the_kernel_call_releases_the_gil():
    """While one thread is inside the kernel, another Python thread runs: its
    ticks fall inside the kernel call's interval (with the GIL held there
    would be none until the call returned). No timing threshold: only
    whether the other thread ran at all during the call."""
    import threading
    import time
    sim = dsmc.Simulation(Mixture.common_alpha(10, 1, 1, 0.75), "shear", 20_000, 1, seed=2, threads=1)
    dt = sim.time_step(0.2, 0.2)                       # coarse steps: a call of about 0.3 s
    sim.advance(20, dt, 20)                            # warm: bounds settled, code paged in
    window = {}

    def kernel():
        window["start"] = time.perf_counter()
        sim.advance(2500, dt, 2500)
        window["end"] = time.perf_counter()

    ticks = []
    t = threading.Thread(target=kernel)
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
    t.join()
    start, end = window["start"], window["end"]
    margin = 0.1 * (end - start)
    inside = [x for x in ticks if start + margin < x < end - margin]
    assert end - start > 0.05, "the call was too short to tell"
    assert len(inside) > 100, (len(inside), end - start)


@pytest.mark.parametrize("flow", ["shear", "cooling"])
def test_a_trajectory_does_not_depend_on_how_its_steps_are_split_into_kernel_calls(flow):
    """Everything a step draws and carries (generator state, unit vectors,
    the fractional candidate, the bounds, the strain of the lazy shear
    stream) lives in the Simulation between calls: 12 steps in one call, in
    two of 6 or in 3 + 9 give the same bits."""
    m = Mixture.common_alpha(4, 0.5, 1.3, 0.7)

    def run(splits):
        sim = dsmc.Simulation(m, flow, 2000, 2, 11, initial_temperature=0.1)
        dt = sim.time_step(0.05, 0.02)
        samples = [sim.advance(n, dt, 3) for n in splits]
        return sim, np.concatenate([s[0] for s in samples], axis=1), np.concatenate([s[1] for s in samples], axis=1)

    whole, m12, e12 = run([12])
    for splits in ([6, 6], [3, 9], [3, 3, 3, 3]):
        part, mp, ep = run(splits)
        assert np.array_equal(whole.velocities, part.velocities), splits
        assert np.array_equal(m12, mp) and np.array_equal(e12, ep) and np.array_equal(whole.counters, part.counters)


@pytest.mark.parametrize("flow", ["shear", "cooling"])
@pytest.mark.parametrize("measure", [dsmc.MEASURE_ALL, 0, dsmc.MEASURE_TENSOR])
def test_a_calls_last_sample_is_the_state_it_leaves(flow, measure):
    """The driver takes each chunk's temperatures from its last sample
    (stepping.run_to_steady), so a call whose steps end on a sample must
    sample the velocities it returns: the trace of m V V over 3 is T_i of
    each replica to rounding, with or without the tensor. Far from the
    steady state T moves, so an earlier sample would be off by far more."""
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    sim = dsmc.Simulation(m, flow, 4000, 3, 5, initial_temperature=2.0 if flow == "shear" else 0.5)
    dt = sim.time_step(0.05, 0.02)
    moments, _ = sim.advance(60, dt, 20, measure)
    trace = moments[:, :, :, :3].sum(axis=3) / 3          # (R, S, 2)
    now = sim.replica_temperatures()
    assert np.allclose(trace[:, -1], now, rtol=1e-13, atol=0)
    assert np.min(np.abs(trace[:, -2] / now - 1)) > 1e-4


@pytest.mark.parametrize("n_i", [2, 3, 7])
def test_like_candidate_pairs_are_two_particles_uniform_over_the_distinct_pairs(n_i):
    """The class of the pair-selection defect: a like candidate may never be
    one particle twice (k = l collides nothing and steals a candidate:
    the like collision rate falls by 1/N_i), and every ordered pair of
    distinct particles is equally likely. Drawn by the kernel's own routine."""
    picks = RandomStreams(21).candidate_pairs(n_i, n=60000)
    k, l = picks.T
    assert np.all(k != l) and k.min() == 0 == l.min() and k.max() == n_i - 1 == l.max()
    counts = np.bincount(k * n_i + l, minlength=n_i * n_i).reshape(n_i, n_i)
    off = counts[~np.eye(n_i, dtype=bool)]
    assert stats.chisquare(off).pvalue > 1e-4, counts


def test_unlike_candidate_pairs_cover_both_species_uniformly():
    picks = RandomStreams(22).candidate_pairs(3, 5, n=60000)
    k, l = picks.T
    assert set(k) == {0, 1, 2} and set(l) == {3, 4, 5, 6, 7}
    assert stats.chisquare(np.bincount(k * 5 + (l - 3))).pvalue > 1e-4


def test_a_call_that_ends_between_samples_leaves_the_sheared_velocities():
    """In shear the stored velocities are u with V = (u_x - e u_y, ...) until an
    anchor; a call whose last step is not a sample must still leave V (its
    end is an anchor). Seven steps sampled at the end only, and sampled every
    third step (the last two steps end the call between samples): the same
    trajectory, so the same temperatures to round-off, where leaving u would
    be off by the shear work of those steps (about 1e-3)."""
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    runs = []
    for every in (7, 3):
        sim = dsmc.Simulation(m, "shear", 4000, 2, seed=11)
        dt = sim.time_step(0.01, 0.02)
        sim.advance(7, dt, sample_every=every)
        runs.append(sim.temperatures())
    assert np.allclose(runs[0], runs[1], rtol=1e-9, atol=0), runs


def test_the_collision_counter_is_the_kernels_own_tally_of_collisions():
    """Each collision's energy is accounted for both particles (the energy
    effect counts 2 per collision): the collision counter must equal half of
    it, in a run whose bounds start at a third of their value (many
    candidates exceed them at first, and are accepted)."""
    from granf.dsmc.state import EFFECTS, MEASURE_ALL
    m = Mixture.common_alpha(4, 1, 1, 0.8)
    sim = dsmc.Simulation(m, "shear", 3000, 2, seed=5)
    sim.g_max *= 0.3
    dt = sim.time_step(0.01, 0.02)
    sim.advance(40, dt, sample_every=10, measure=MEASURE_ALL)
    cand, coll, exceeded = sim.counters
    assert exceeded.sum() > 20                         # the low start was felt
    assert 2 * coll.sum() == sim.effects[EFFECTS.index("energy")]
    assert np.all(coll <= cand)


def test_a_runs_counters_are_the_sum_of_its_replicas():
    """Replica r of a run is the run's replica r on its own (first_replica):
    the counters of two replicas together are those of each alone, summed."""
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    both = dsmc.Simulation(m, "shear", 2000, 2, seed=9, threads=2)
    alone = [dsmc.Simulation(m, "shear", 2000, 1, seed=9, first_replica=r) for r in (0, 1)]
    dt = both.time_step(0.01, 0.02)
    for sim in (both, *alone):
        sim.advance(30, dt, sample_every=10)
    assert np.array_equal(both.counters, alone[0].counters + alone[1].counters)
    assert np.array_equal(both.velocities[:, :, 1], alone[1].velocities[:, :, 0])


def test_a_simulation_the_machine_cannot_hold_is_refused_before_allocating():
    from granf.limits import machine_memory
    n = machine_memory() // (24 * 8) + 1              # its velocities alone: more than the whole memory / 8 replicas
    with pytest.raises(InputError, match="more than half of this machine's"):
        dsmc.Simulation(Mixture.common_alpha(10, 1, 1, 0.75), "shear", n, 8)
