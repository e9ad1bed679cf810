"""The steady-state solver against exact results of Sec. III and the paper's Discussion."""

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from granf import InputError, Mixture, dsmc, theory


@pytest.mark.parametrize("alpha", [0.2, 0.5, 0.75, 0.9, 0.99])
def test_mechanically_equivalent_particles_closed_forms(alpha):
    """Eqs. (2.30)-(2.33), for any concentration."""
    s = theory.solve(Mixture.common_alpha(1.0, 0.37, 1.0, alpha))
    assert s.gamma == pytest.approx(1.0, abs=1e-12)
    Pyy = 2 / 3 * (2 + alpha) / (3 - alpha)
    a2 = 3 / 5 * (1 + alpha) * (3 - alpha) ** 2 / (2 + alpha) * (1 - alpha**2)
    Pxy = -5 / 3 * (2 + alpha) / ((1 + alpha) * (3 - alpha) ** 2) * math.sqrt(a2)
    assert s.P_yy == pytest.approx(Pyy, rel=1e-12)
    assert s.P_zz == pytest.approx(Pyy, rel=1e-12)
    assert s.P_xx == pytest.approx(3 - 2 * Pyy, rel=1e-12)
    assert 1 / s.T_star == pytest.approx(a2, rel=1e-12)
    assert s.P_xy == pytest.approx(Pxy, rel=1e-12)
    for sp_ in s.species:
        assert sp_.P_yy == pytest.approx(Pyy, rel=1e-12) and sp_.P_xy == pytest.approx(Pxy, rel=1e-12)


def test_paper_discussion_numbers():
    """mu = 10, delta = 1, w = 1, alpha = 0.75: two-temperature -P_xy = 0.498,
    P_yy = 0.743; single temperature at the same a*: 0.456, 0.815."""
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    two = theory.solve(m)
    assert round(-two.P_xy, 3) == 0.498 and round(two.P_yy, 3) == 0.743
    one = theory.solve(m, "single-temperature", a_star=two.a_star)
    assert round(-one.P_xy, 3) == 0.456 and round(one.P_yy, 3) == 0.815
    assert round(two.gamma, 3) == 2.945   # the paper's Fig. 3 at alpha = 0.75, mu = 10


def _balances(s):
    """Residuals of every equation the steady state must satisfy."""
    m = s.mixture
    c = theory.coefficients(m, s.gamma)
    a = s.a_star
    s1, s2 = s.species
    out = []
    for i, (si, sj) in enumerate(((s1, s2), (s2, s1))):
        n, o = str(i + 1), str(2 - i)
        G = c[f"G_{n}{n}"] + c[f"G_{n}{o}"]
        H, F = c[f"H_{n}{o}"], c[f"F_{n}{n}"] + c[f"F_{n}{o}"]
        out += [a * si.P_xy + 1.5 * si.T_over_T * si.zeta,   # (2.19)
                a * si.P_yy - (G * si.P_xy + H * sj.P_xy),                     # (2.20)
                F + G * si.P_yy + H * sj.P_yy,                                 # (2.21)
                2 * a * si.P_xy - (F + G * si.P_xx + H * sj.P_xx)]             # xx row of (2.17)
    out.append(a * s.P_xy + 1.5 * s.zeta_star)                              # (2.14)
    return np.array(out)


@given(mu=st.floats(0.05, 50), delta=st.floats(0.05, 20), w=st.floats(0.3, 3),
       a11=st.floats(0.1, 1.0), a22=st.floats(0.1, 1.0), a12=st.floats(0.1, 0.999))
@settings(max_examples=60, deadline=None)
def test_solution_satisfies_every_moment_equation(mu, delta, w, a11, a22, a12):
    s = theory.solve(Mixture(mu, delta, w, a11, a22, a12))
    assert s.gamma > 0 and s.a_star > 0
    assert np.max(np.abs(_balances(s))) < 1e-9 * max(1.0, abs(s.P_xx))


@given(mu=st.floats(0.05, 50), delta=st.floats(0.05, 20), w=st.floats(0.3, 3),
       a11=st.floats(0.1, 1.0), a22=st.floats(0.1, 1.0), a12=st.floats(0.1, 0.999))
@settings(max_examples=40, deadline=None)
def test_relabelling_species_is_a_symmetry(mu, delta, w, a11, a22, a12):
    m = Mixture(mu, delta, w, a11, a22, a12)
    s, t = theory.solve(m), theory.solve(m.swapped())
    assert t.gamma == pytest.approx(1 / s.gamma, rel=1e-9)
    for k in ("a_star", "P_xx", "P_yy", "P_xy"):
        assert getattr(t, k) == pytest.approx(getattr(s, k), rel=1e-9, abs=1e-13), k
    assert t.species[0].P_xy == pytest.approx(s.species[1].P_xy, rel=1e-9)


def test_elastic_limit():
    """As alpha -> 1: gamma -> 1, a* -> 0 as sqrt(1 - alpha), P* -> identity."""
    m = Mixture.common_alpha(3.0, 0.5, 1.5, 1.0)
    prev = None
    for eps in (1e-2, 1e-4, 1e-6):
        s = theory.solve(Mixture.common_alpha(3.0, 0.5, 1.5, 1 - eps))
        assert abs(s.gamma - 1) < 50 * eps
        assert abs(s.P_yy - 1) < 50 * eps and abs(s.P_xx - 1) < 50 * eps
        if prev is not None:  # a*^2 proportional to 1 - alpha
            assert (s.a_star / prev) ** 2 == pytest.approx(1e-2, rel=1e-2)
        prev = s.a_star
    e = theory.solve(m, a_star=0.3)  # elastic, prescribed shear rate (molecular gas)
    # Elastic gases at equipartition: P_yy* = 1 exactly in the first Sonine approximation (rows 3-4 of
    # 2.26 do not contain a*), and the energy gained by shearing goes nowhere: zeta* = 0.
    assert e.P_yy == pytest.approx(1.0, abs=1e-12) and abs(e.zeta_star) < 1e-15
    with pytest.raises(InputError, match="no steady shear state"):
        theory.solve(m)


def test_vectorised_curve_matches_scalar_solver():
    from granf.report import theory_table
    m = Mixture.common_alpha(4.0, 1 / 3, 1.0, 0.5)
    alphas = np.linspace(0.2, 0.995, 25)
    curve = theory.solve_curve(m, alphas)
    for k, a in enumerate(alphas):
        s = theory.solve(Mixture.common_alpha(4.0, 1 / 3, 1.0, a))
        assert curve[k].gamma == pytest.approx(s.gamma, rel=1e-12)
        assert curve[k].P_xy == pytest.approx(s.P_xy, rel=1e-11)
        assert curve[k].P_yy == pytest.approx(s.P_yy, rel=1e-11)
        assert theory_table(curve[k]) == theory_table(s)      # a curve's point is a whole State
    single = theory.solve_curve(m, alphas, approximation="single-temperature")
    s = theory.solve(Mixture.common_alpha(4.0, 1 / 3, 1.0, alphas[3]), "single-temperature")
    assert single[3].P_xy == pytest.approx(s.P_xy, rel=1e-12)


def test_per_pair_arrays_broadcast():
    m = Mixture(2.0, 1.0, 1.0, 0.9, 0.8, 0.7)
    c = theory.solve_curve(m, alpha_12=np.array([0.6, 0.7]))
    s = theory.solve(Mixture(2.0, 1.0, 1.0, 0.9, 0.8, 0.7))
    assert c[1].gamma == pytest.approx(s.gamma, rel=1e-12)
    assert c[0].gamma != pytest.approx(s.gamma, rel=1e-3)


def test_homogeneous_cooling_equal_cooling_rates():
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    hcs = theory.cooling(m)
    c = theory.coefficients(m, hcs.gamma)
    assert c["zeta_1"] == pytest.approx(c["zeta_2"], rel=1e-12)
    assert hcs.gamma > 1  # the heavy species is hotter
    one = theory.cooling(Mixture.common_alpha(1, 1, 1, 0.8))
    # one component in these units: zeta* = (2/3)(1 - alpha^2)
    assert one.gamma == pytest.approx(1.0, rel=1e-12)
    assert one.zeta_star == pytest.approx(2 / 3 * (1 - 0.8**2), rel=1e-12)


@pytest.mark.parametrize("kwargs,match", [
    (dict(mass_ratio=0), "mass_ratio"), (dict(concentration_ratio=-1), "concentration_ratio"),
    (dict(size_ratio=float("inf")), "size_ratio"), (dict(alpha_11=1.2), "alpha_11"),
    (dict(alpha_12=0.0), "alpha_12"), (dict(alpha_22=float("nan")), "alpha_22"),
])
def test_invalid_mixtures_raise_naming_the_parameter(kwargs, match):
    with pytest.raises(InputError, match=match):
        Mixture(**kwargs)


def test_bad_approximation_and_a_star():
    m = Mixture.common_alpha(2, 1, 1, 0.8)
    with pytest.raises(InputError, match="approximation"):
        theory.solve(m, "three-temperature")
    with pytest.raises(InputError, match="a_star"):
        theory.solve(m, a_star=-1)



def test_results_carry_the_json_names():
    s = theory.solve(Mixture.common_alpha(10, 1, 1, 0.75))
    d = s.as_dict()
    for name in ("gamma", "a_star", "T_star", "zeta_star"):
        assert getattr(s, name) == d[name]
    assert s.species[1].T_over_T == d["species"][1]["T_over_T"]
    assert s.species[0].zeta == d["zeta_1"]
    c = theory.solve_curve(s.mixture, [0.75])
    assert c[0].gamma == pytest.approx(s.gamma, rel=1e-12)
    h = theory.cooling(Mixture.common_alpha(4, 1 / 3, 1, 0.8))
    assert h.as_dict()["gamma"] == h.gamma
    for long in ("temperature_ratio", "shear_rate", "reduced_temperature", "cooling_rate"):
        assert not hasattr(s, long), long
    with pytest.raises(AttributeError, match="no attribute 'gama'"):
        s.gama
    assert "gamma=2.945" in repr(s)


def test_a_prescribed_a_star_beyond_realizability_is_refused():
    """P_xy^2 <= P_xx P_yy for the mixture and each species (P is a second
    moment). Just below the limit the state is given and one of the three
    tensors is at equality; above it, one line naming --a-star and the limit."""
    from granf import InputError
    from granf.theory.shear import realizable_a_star_limit
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    s = theory.solve(m, "single-temperature", a_star=0.3)
    q = {"a_star": 0.3, "Pxx": s.P_xx, "Pyy": s.P_yy, "Pxy": s.P_xy,
         "species": [{"Pxx": p.P_xx, "Pyy": p.P_yy, "Pxy": p.P_xy} for p in s.species]}
    limit = realizable_a_star_limit(q)
    edge = theory.solve(m, "single-temperature", a_star=limit * (1 - 1e-12))
    tensors = [(edge.P_xx, edge.P_yy, edge.P_xy)] + [(p.P_xx, p.P_yy, p.P_xy) for p in edge.species]
    assert all(xy * xy <= xx * yy for xx, yy, xy in tensors)
    assert min(xx * yy - xy * xy for xx, yy, xy in tensors) < 1e-9      # one of them at equality
    with pytest.raises(InputError, match=f"at most {limit:.6g}"):
        theory.solve(m, "single-temperature", a_star=limit * 1.001)
    with pytest.raises(InputError, match="no distribution"):
        theory.solve(m, a_star=1e100)


def test_theory_and_dsmc_answer_with_one_state_type():
    """Every method answers with a State under the vocabulary's names:
    r[name], r.values[name], r.errors[name] and r.species[i][field], the
    theory's first-Sonine solver as much as DSMC, called directly or through
    the registry."""
    import granf
    from granf.state import State, species_key
    from granf.vocabulary import FLOWS, SPECIES_FIELDS
    m = Mixture.common_alpha(10, 1, 1, 0.75)
    results = [theory.solve(m), theory.cooling(m),
               granf.solve(m, "dsmc", "shear", particles=1000, replicas=2, measure_time=10, seed=3),
               dsmc.run(m, "cooling", particles=1000, replicas=2, measure_time=10, seed=3)]
    for r in results:
        assert type(r) is State
        top = {k for k in r.values if not k.startswith("species")}
        assert top == set(FLOWS[r.flow].quantities), r.method
        assert set(r.values) - top == {species_key(i, f) for i in (1, 2) for f in (*SPECIES_FIELDS, "a2")
                                       if r.species[i - 1].a2 is not None or f != "a2"}
        assert r["gamma"] == r.values["gamma"] == r.gamma
        assert set(r.errors) <= set(r.values)
        for i in (0, 1):
            for f in ("T_over_T", "zeta"):
                assert r.species[i][f] == getattr(r.species[i], f) > 0
    shear, _, run, _ = results
    assert shear.errors == {} and set(run.errors) >= {"gamma", "T_star", "P_xy"}
    assert shear.species[0]["P_xy"] == shear.species[0].P_xy < 0 and run.species[0]["P_xy"] < 0
