"""Write the point lists of the extended shear map (extended.toml) and the
cooling map (../validity-cooling/cooling.toml): families of mixtures, each
sampled in alpha, zipped one mixture per column; and of the held-out maps
(held-out.toml, ../validity-cooling/held-out.toml): mixtures drawn at random
inside the calibrated ranges, unequal alphas, which the calibration never sees.

    python docs/validity-extended/make_maps.py
"""

from pathlib import Path

A8 = (0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95)
A4 = (0.4, 0.6, 0.8, 0.95)
A6 = (0.5, 0.6, 0.7, 0.8, 0.9, 0.95)
# (alpha_11, alpha_22, alpha_12): one restitution coefficient apart from the others, each way round
UNEQUAL = ((0.9, 0.5, 0.7), (0.5, 0.9, 0.7), (0.7, 0.7, 0.5), (0.7, 0.7, 0.9),
           (0.95, 0.6, 0.8), (0.6, 0.95, 0.8), (0.5, 0.5, 0.9), (0.9, 0.9, 0.5))


def equal(mu, delta, w, alphas):
    return [(mu, delta, w, a, a, a) for a in alphas]


def unequal(mu, delta, w):
    return [(mu, delta, w, *a) for a in UNEQUAL]


SHEAR = [
    # alpha down to 0.3, mass ratios both sides of 1
    *equal(0.25, 1, 1, A8), *equal(1, 1, 1, A8), *equal(2, 1, 1, A8), *equal(4, 1, 1, A8), *equal(10, 1, 1, A8),
    # concentration ratios on both sides
    *equal(4, 0.1, 1, A4), *equal(4, 1 / 3, 1, A4), *equal(4, 3, 1, A4), *equal(4, 10, 1, A4),
    # size ratios with the mass ratio (mu = w^3) and against it
    *equal(8, 1, 2, A4), *equal(0.125, 1, 0.5, A4), *equal(1, 1, 2, A4), *equal(2, 1, 0.5, A4),
    *unequal(1, 1, 1), *unequal(4, 1, 1),
    # the tracer limits: a scarce heavy species, a scarce light one
    *equal(10, 0.01, 1, (0.6, 0.75, 0.9)), *equal(10, 0.03, 1, (0.6, 0.75, 0.9)), *equal(0.1, 0.01, 1, (0.6, 0.9)),
    # the second set: other ratios and their combinations, every alpha
    *equal(0.5, 1, 1, A8), *equal(3, 0.5, 1, A8), *equal(0.2, 3, 1, A8), *equal(3.375, 1, 1.5, A8),
    *equal(0.3, 1, 1.5, A8), *equal(2, 0.2, 0.8, A8), *equal(7, 2, 1.2, A8),
    *unequal(10, 1, 1), *unequal(0.25, 1, 2),
    *equal(5, 0.05, 1, A6), *equal(0.2, 0.05, 1, A6),
]

COOLING = [
    # one species (van Noije and Ernst's a2(alpha)), then mass ratios both sides of 1
    *equal(1, 1, 1, A8), *equal(0.5, 1, 1, A8), *equal(2, 1, 1, A8), *equal(4, 1, 1, A8), *equal(10, 1, 1, A8),
    # concentration and size ratios, alone and together
    *equal(4, 0.2, 1, A8), *equal(4, 5, 1, A8), *equal(4, 10, 1, A8), *equal(8, 1, 2, A8), *equal(2, 1, 0.5, A8),
    *equal(0.3, 3, 1.5, A8),
    *unequal(1, 1, 1), *unequal(4, 1, 1),
    # the tracer limits
    *equal(10, 0.01, 1, A4), *equal(0.1, 0.01, 1, A4),
]



def drawn(n: int, seed: int):
    """n mixtures drawn uniformly in log mu (0.1-10), log delta (0.1-10),
    log w (0.5-2) and each alpha_ij (0.45-0.95), rounded to three digits."""
    import numpy as np
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        mu, delta = (float(f"{10 ** rng.uniform(-1, 1):.3g}") for _ in range(2))
        w = float(f"{2 ** rng.uniform(-1, 1):.3g}")
        out.append((mu, delta, w, *(round(float(rng.uniform(0.45, 0.95)), 3) for _ in range(3))))
    return out


HELD_OUT_SHEAR = drawn(32, 11)
HELD_OUT_COOLING = drawn(32, 12)

_KEYS = ("mass_ratio", "concentration_ratio", "size_ratio", "alpha_11", "alpha_22", "alpha_12")


def lists(points) -> str:
    out = []
    for k, key in enumerate(_KEYS):
        values = [repr(float(p[k])) if p[k] != int(p[k]) else str(int(p[k])) for p in points]
        rows = [", ".join(values[i:i + 8]) for i in range(0, len(values), 8)]
        out.append(f"{key} = [\n" + "".join(f"    {r},\n" for r in rows) + "]")
    return "\n".join(out)


def main() -> None:
    here = Path(__file__).parent
    cooling = here.parent / "validity-cooling"
    for path, points in ((here / "extended.toml", SHEAR), (cooling / "cooling.toml", COOLING),
                         (here / "held-out.toml", HELD_OUT_SHEAR), (cooling / "held-out.toml", HELD_OUT_COOLING)):
        text = path.read_text()
        head, rest = text.split("[mixture]\nzip = true\n", 1)
        tail = rest[rest.index("\n[flow]"):]
        path.write_text(f"{head}[mixture]\nzip = true\n{lists(points)}\n{tail}")
        print(f"{path}: {len(points)} mixtures")


if __name__ == "__main__":
    main()
