"""The DSMC algorithm of :mod:`granf.dsmc` in plain vectorised NumPy.

The independent cross-check of the Fortran kernel in the tests and the
baseline of the benchmark: what a careful Python user would write. Within a
collision stage candidates are drawn without repetition (a random subset of
distinct particles), so one stage updates all its pairs at once; the kernel
draws them with repetition, one at a time. Both sample the same collision
kernel to O(dt).
"""

from __future__ import annotations

import numpy as np

__all__ = ["NumpyEngine"]


class NumpyEngine:
    def __init__(self, seed: int, replicas: int):
        # Independent PCG64 streams per replica (NumPy's own SeedSequence spawning).
        self.generators = [np.random.default_rng(s) for s in np.random.SeedSequence(seed).spawn(replicas)]

    @staticmethod
    def _stage(rng, v, first_i, n_i, first_j, n_j, same, m_i, m_j, alpha, rate, dt, g_max, carry):
        expected = (0.5 * n_i if same else n_i) * rate * g_max * dt + carry
        count = int(expected)
        carry = expected - count
        count = min(count, n_i // 2) if same else min(count, n_i, n_j)
        if count == 0:
            return g_max, carry, 0, 0, 0, 0.0, 0.0
        if same:
            pick = rng.choice(n_i, size=2 * count, replace=False)
            k, l = first_i + pick[:count], first_i + pick[count:]
        else:
            k = first_i + rng.choice(n_i, size=count, replace=False)
            l = first_j + rng.choice(n_j, size=count, replace=False)
        g = v[k] - v[l]
        gn = np.sqrt((g * g).sum(axis=1))
        exceeded = gn > g_max
        accept = exceeded | (rng.random(count) * g_max < gn)
        g_max = max(g_max, float(gn.max()))
        k, l, g, gn = k[accept], l[accept], g[accept], gn[accept]
        z = 2 * rng.random(len(gn)) - 1
        phi = 2 * np.pi * rng.random(len(gn))
        rho = np.sqrt(1 - z * z)
        e = np.stack([rho * np.cos(phi), rho * np.sin(phi), z], axis=1)
        h = 0.5 * (g - gn[:, None] * e)
        vk, vl = v[k], v[l]
        vk_new = vk - m_j / (m_i + m_j) * (1 + alpha) * h
        vl_new = vl + m_i / (m_i + m_j) * (1 + alpha) * h
        v[k], v[l] = vk_new, vl_new
        de_k = 0.5 * m_i * ((vk_new**2).sum() - (vk**2).sum())
        de_l = 0.5 * m_j * ((vl_new**2).sum() - (vl**2).sum())
        return g_max, carry, count, int(accept.sum()), int(exceeded.sum()), de_k, de_l

    def advance(self, n1, n2, velocities, g_max, carry, masses, restitution, rates, shear_rate, dt,
                nsteps, sample_every, flow, nsamples):
        R = velocities.shape[2]
        moments = np.zeros((6, 2, nsamples, R), order="F")
        energy = np.zeros((2, nsamples, R), order="F")
        counters = np.zeros((3, 3, R), dtype=np.int64)
        m1, m2 = masses
        for r in range(R):
            rng = self.generators[r]
            v = velocities[:, :, r].T  # (N, 3) view: updated in place
            e_target = 0.5 * m1 * (v[:n1] ** 2).sum() + 0.5 * m2 * (v[n1:] ** 2).sum()
            de = np.zeros(2)
            sample = 0
            whole = True
            for step in range(1, nsteps + 1):
                if flow == 1:  # Strang splitting, as the kernel
                    v[:, 0] -= (0.5 if whole else 1.0) * shear_rate * dt * v[:, 1]
                de_step = np.zeros(2)
                for p, (fi, ni, fj, nj, same, mi, mj, si, sj) in enumerate((
                        (0, n1, 0, n1, True, m1, m1, 0, 0), (n1, n2, n1, n2, True, m2, m2, 1, 1),
                        (0, n1, n1, n2, False, m1, m2, 0, 1))):
                    g_max[p, r], carry[p, r], nc, na, nx, dk, dl = self._stage(
                        rng, v, fi, ni, fj, nj, same, mi, mj, restitution[p], rates[p], dt, g_max[p, r], carry[p, r])
                    counters[:, p, r] += (nc, na, nx)
                    de_step[si] += dk
                    de_step[sj] += dl
                de += de_step
                if flow == 2:  # thermostat about the mean velocity, as the kernel
                    mass = np.where(np.arange(len(v)) < n1, m1, m2)[:, None]
                    v -= (mass * v).sum(axis=0) / mass.sum()
                    v *= np.sqrt(e_target / (0.5 * (mass * v**2).sum()))
                whole = step % sample_every == 0 or step == nsteps
                if whole and flow == 1:
                    v[:, 0] -= 0.5 * shear_rate * dt * v[:, 1]
                if step % sample_every == 0:
                    for i, (sl, m) in enumerate(((slice(0, n1), m1), (slice(n1, None), m2))):
                        w = v[sl]
                        moments[:, i, sample, r] = m * np.array([
                            (w[:, 0] ** 2).mean(), (w[:, 1] ** 2).mean(), (w[:, 2] ** 2).mean(),
                            (w[:, 0] * w[:, 1]).mean(), (w[:, 0] * w[:, 2]).mean(), (w[:, 1] * w[:, 2]).mean()])
                    energy[:, sample, r] = de / np.array([n1, n2])
                    de[:] = 0.0
                    sample += 1
        return moments, energy, counters
