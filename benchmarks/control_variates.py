"""Control variates for DSMC's P_xy* from exact steady-state balances:
do they cut the work to a given error? Not a speed benchmark: a measurement,
over seeds, of the scatter they leave, like the error bars' calibration.

Two balances whose mean is known in the steady state:

* energy: a* P_xy* + (3/2) zeta* = 0 (the viscous heating against the
  collisional loss; granf's `energy_balance`, which needs the energy effect);
* stationarity: T*(end) - T*(start) = 0 over the averaging window.

For each, P_cv = mean(P_xy*) - beta mean(X), beta = Cov/Var of the two (over
batch means for the energy balance), fitted on half of the seeds and applied
to the other (Lavenberg & Welch, Manage. Sci. 27 (1981) 322).
The work to a given error scales as (scatter of P_cv / scatter of P)^2, times
what the variate costs to measure (the energy effect's kernel time).

Why little is expected: per sample interval the balance is an identity of the
kernel (heating = temperature change + loss), so mean(X) over a window of W
reduced times is the boundary term (T_end - T_start)/W, whose variance falls as
1/W^2 while that of mean(P_xy*) falls as 1/W; the batch means of X and P_xy*
correlate (0.7), their window means hardly do.

Run: python benchmarks/control_variates.py [--seeds 32] [--json out.json]
"""

import argparse
import statistics

import numpy as np

from granf import Mixture, dsmc

from _common import report

MIXTURE = Mixture(10, 1, 1, 0.75, 0.75, 0.75)
N, R, T = 5000, 4, 200.0


def series(seed, energy):
    r = dsmc.run(MIXTURE, particles=N, replicas=R, measure_time=T, seed=seed, time_series=True,
                 measure={"tensor": True, "energy": energy})
    ts = {k: np.asarray(v, dtype=float) for k, v in r.details["time_series"].items()}
    keep = ts["reduced_time"] >= ts["reduced_time"][-1] - r.details["counters"]["measured_reduced_time"]
    return {k: v[keep] for k, v in ts.items()}, r.details["counters"]["kernel_seconds"]


def batches(x, n=20):
    return x[: len(x) // n * n].reshape(n, -1).mean(axis=1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=32)
    ap.add_argument("--json")
    args = ap.parse_args()
    runs, kernel_on, kernel_off = [], [], []
    for seed in range(1, args.seeds + 1):
        s, k = series(seed, True)
        runs.append(s)
        kernel_on.append(k)
        kernel_off.append(series(seed, False)[1])
    p = np.array([s["P_xy"].mean() for s in runs])
    variates = {
        "energy balance a* P_xy* + 3/2 zeta*": [s["a_star"] * s["P_xy"] + 1.5 * s["zeta_star"] for s in runs],
        "stationarity T*(end) - T*(start)": [np.full(2, s["T_star"][-40:].mean() - s["T_star"][:40].mean())
                                             for s in runs],
    }
    rows = [("plain mean of P_xy*", f"scatter over {args.seeds} seeds {p.std(ddof=1):.3g} "
                                    f"({p.std(ddof=1) / abs(p.mean()):.3%})")]
    payload = {"plain_scatter": p.std(ddof=1)}
    cost = statistics.median(kernel_on) / statistics.median(kernel_off)
    half = args.seeds // 2
    for name, xs in variates.items():
        x = np.array([v.mean() for v in xs])
        # beta fitted on one half of the seeds and applied to the other (both
        # ways): fitted and judged on the same seeds, a regression flatters itself
        pc, corr = np.empty_like(p), []
        for fit, use in ((slice(0, half), slice(half, None)), (slice(half, None), slice(0, half))):
            if name.startswith("energy"):     # from batch means (the window means are too few)
                pb = np.concatenate([batches(s["P_xy"]) for s in runs[fit]])
                xb = np.concatenate([batches(v) for v in xs[fit]])
            else:
                pb, xb = p[fit], x[fit]
            beta = np.cov(pb, xb)[0, 1] / xb.var(ddof=1)
            corr.append(np.corrcoef(pb, xb)[0, 1])
            pc[use] = p[use] - beta * x[use]
        ratio = pc.std(ddof=1) / p.std(ddof=1)
        extra = cost if name.startswith("energy") else 1.0
        rows.append((f"with {name}", f"scatter ratio {ratio:.3f} (correlation {np.mean(corr):.2f}, beta out of "
                                     f"sample); work to equal error x {ratio ** 2 * extra:.2f}"
                                     + (f" (energy effect: kernel x {cost:.2f})" if extra != 1.0 else "")))
        payload[name] = {"scatter_ratio": ratio, "correlation": float(np.mean(corr)), "work_ratio": ratio ** 2 * extra}
    report(f"control variates for P_xy*: mu = 10, alpha = 0.75, N = {N}, R = {R}, {T:g} reduced times", rows,
           payload, args.json)


if __name__ == "__main__":
    main()
