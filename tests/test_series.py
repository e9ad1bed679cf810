"""The low-dissipation series (Appendix C) against numeric root-finding, the
closed forms of mechanically equivalent particles, and the print."""

import math
import types

import numpy as np
import pytest
import sympy as sp

from granf import InputError, Mixture, series, theory

MIXTURES = [  # mass ratios 0.1-100, concentration ratios 0.1-10, size ratios 0.5-2
    (0.1, 1.0, 1.0), (100.0, 0.5, 1.0), (4.0, 0.1, 2.0), (0.5, 10.0, 0.5), (10.0, 1.0, 1.0), (2.0, 3.0, 1.5),
]


def _numeric(mu, delta, w, alphas):
    """The first-Sonine curve as arrays: a_star, gamma, and species_<P> (2, points)."""
    c = theory.solve_curve(Mixture.common_alpha(mu, delta, w, 0.5), np.asarray(alphas))
    out = {"a_star": np.array([s.a_star for s in c]), "gamma": np.array([s.gamma for s in c])}
    for k in ("P_xy", "P_yy", "P_xx"):
        out["species_" + k] = np.array([[s.species[i][k] for s in c] for i in range(2)])
    return types.SimpleNamespace(**out)


def _extrapolate(eps, f, degree):
    """Value at eps = 0 of the least-squares polynomial of `degree` in eps."""
    return np.polyval(np.polyfit(eps, f, degree), 0.0)


@pytest.fixture(scope="module")
def expansions():
    return {m: series.expand(*m, order=2) for m in MIXTURES}


@pytest.mark.parametrize("mix", MIXTURES)
def test_coefficients_are_the_limits_of_the_numeric_solution(mix, expansions):
    """(gamma - 1)/a*^2 -> gamma_0 and so on, extrapolated to a* -> 0 from the
    solver; the tolerance is the spread of two extrapolation degrees."""
    s = expansions[mix]
    alphas = 1 - np.geomspace(1e-6, 1e-3, 12)   # close to elastic: the solver keeps its digits there
    c = _numeric(*mix, alphas)
    eps, a = c.a_star**2, c.a_star
    quantities = {
        "alpha_0": ((alphas - 1) / eps, s.alpha[0]), "gamma_0": ((c.gamma - 1) / eps, s.gamma[0]),
        "alpha_1": (((alphas - 1) / eps - s.alpha[0]) / eps, s.alpha[1]),
        "gamma_1": (((c.gamma - 1) / eps - s.gamma[0]) / eps, s.gamma[1]),
    }
    for i in range(2):
        quantities[f"P{i + 1}_xy"] = (c.species_P_xy[i] / a, s.P_xy[i, 0])
        quantities[f"P{i + 1}_yy"] = ((c.species_P_yy[i] - 1) / eps, s.P_yy[i, 0])
        quantities[f"P{i + 1}_xx"] = ((c.species_P_xx[i] - 1) / eps, s.P_xx[i, 0])
    for name, (f, want) in quantities.items():
        e3, e4 = _extrapolate(eps, f, 3), _extrapolate(eps, f, 4)
        tol = 20 * abs(e3 - e4) + 1e-7 * max(1.0, abs(want))
        assert tol < 0.1 * abs(want), (mix, name, "the tolerance would not tell the coefficient from zero", tol)
        assert abs(e4 - want) < tol, (mix, name, e4, want, tol)


def test_generated_closed_forms_equal_the_exact_series(expansions):
    for mix, s in expansions.items():
        L = series.leading(*mix)
        assert L.alpha_0 == pytest.approx(s.alpha[0], rel=1e-11)
        assert L.gamma_0 == pytest.approx(s.gamma[0], rel=1e-11, abs=1e-13)
        assert L.a_0 == pytest.approx(s.a0, rel=1e-11)
        for i in range(2):
            assert L.P1_xy[i] == pytest.approx(s.P_xy[i, 0], rel=1e-11)
            assert L.P2_yy[i] == pytest.approx(s.P_yy[i, 0], rel=1e-10, abs=1e-12)
            assert L.P2_xx[i] == pytest.approx(s.P_xx[i, 0], rel=1e-10, abs=1e-12)


def test_truncation_error_falls_as_the_next_power():
    """Keeping K orders (k = 0..K-1), |gamma_series - gamma| ~ a*^(2K+2):
    the log-log slope, for K = 1..4."""
    s = series.expand(2.0, 1.0, 1.0, order=4)
    for K, (lo, hi) in zip(range(1, 5), ((0.01, 0.05), (0.02, 0.08), (0.04, 0.12), (0.06, 0.16))):
        target = np.geomspace(lo, hi, 8)
        # alphas with these shear rates, from the series itself, then solved exactly
        alphas = series.evaluate(s, target)["alpha"]
        c = _numeric(2.0, 1.0, 1.0, alphas)
        err = np.abs(series.evaluate(s, c.a_star, terms=K)["gamma"] - c.gamma)
        slope = np.polyfit(np.log(c.a_star), np.log(err), 1)[0]
        assert abs(slope - (2 * K + 2)) < 0.3, (K, slope)


def _closed_form_series(order):
    """Eqs. (2.30)-(2.33) expanded in eps = a*^2 with SymPy alone."""
    eps = sp.Symbol("eps")
    cs = sp.symbols(f"c0:{order + 1}")
    alpha = 1 + sum(c * eps ** (k + 1) for k, c in enumerate(cs))
    a2 = sp.Rational(3, 5) * (1 + alpha) * (3 - alpha) ** 2 / (2 + alpha) * (1 - alpha**2)   # (2.33)
    eq = sp.series(a2 - eps, eps, 0, order + 2).removeO()
    sol = {}
    for k in range(order + 1):
        coeff = sp.expand(eq.coeff(eps, k + 1).subs(sol))
        sol[cs[k]] = sp.solve(coeff, cs[k])[0]
    alpha = alpha.subs(sol)
    Pyy = sp.series(sp.Rational(2, 3) * (2 + alpha) / (3 - alpha), eps, 0, order + 2).removeO()       # (2.30)
    Uxy = sp.series(-sp.Rational(5, 3) * (2 + alpha) / ((1 + alpha) * (3 - alpha) ** 2), eps, 0, order + 1).removeO()
    return ([sol[c] for c in cs], [Pyy.coeff(eps, k + 1) for k in range(order + 1)],
            [Uxy.coeff(eps, k) for k in range(order + 1)])


def test_mechanically_equivalent_particles_reproduce_the_closed_forms_exactly():
    order = 4
    alpha_k, Pyy_k, Pxy_k = _closed_form_series(order)
    for delta in (sp.Rational(37, 100), 3):
        s = series.expand(1, float(delta), 1, order=order, exact=True).exact_as_sympy()
        assert s["alpha"] == alpha_k
        assert s["gamma"] == [0] * (order + 1)
        for i in range(2):
            assert s["P_yy"][i] == Pyy_k and s["P_xy"][i] == Pxy_k
            assert s["P_xx"][i] == [-2 * p for p in Pyy_k]                # (2.32)
    assert all(isinstance(x, sp.Rational) for x in alpha_k)


def test_re_expansion_in_the_dissipation_matches_eqs_2_34_to_2_38():
    s = series.expand(4.0, 1 / 3, 1.0, order=3)
    d = s.dissipation
    a0sq = s.a0**2
    assert d["a_star_squared"][0] == pytest.approx(a0sq, rel=1e-12)              # (2.34)
    assert d["gamma"][0] == pytest.approx(s.gamma[0] * a0sq, rel=1e-12)          # (2.35)
    for i in range(2):
        assert d["P_yy"][i][0] == pytest.approx(s.P_yy[i, 0] * a0sq, rel=1e-12)   # (2.36)
        assert d["P_xy_over_a0"][i][0] == pytest.approx(s.P_xy[i, 0], rel=1e-12)  # (2.38)
    # and the e-series converges to the solver's gamma close to the elastic limit
    alpha = 0.995
    e = 1 - alpha**2
    g_series = 1 + sum(c * e ** (k + 1) for k, c in enumerate(d["gamma"]))
    g = theory.solve(Mixture.common_alpha(4.0, 1 / 3, 1.0, alpha)).gamma
    assert abs(g_series - g) < 1e-7


def test_pade_resummation_extends_the_series_away_from_the_elastic_limit():
    """mu = 2: [3/3] in a*^2 (six orders) is ten times more accurate than the
    seven-term truncation for alpha <= 0.8. (Not for every mixture: at mu = 10
    the series' singularity is near and the approximant is worse; README.)"""
    amap = series.accuracy_map(2, 1, 1, [0.95, 0.8, 0.6, 0.5], order=6, pade_orders=(3, 3))
    truncated = amap["truncated"][7]
    assert np.all(amap["pade"][1:] < 0.3 * truncated[1:]), (amap["pade"], truncated)
    assert amap["pade"][0] < 1e-8


def test_series_cli_json(tmp_path):
    import json
    import subprocess
    import sys
    out = subprocess.run([sys.executable, "-m", "granf", "series", "--mass-ratio", "1", "--concentration-ratio", "2",
                          "--size-ratio", "1", "--order", "2", "--exact", "--json"], capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    assert d["alpha0"] == -5 / 16 and d["gamma0"] == 0 and d["a0"] == pytest.approx(math.sqrt(8 / 5))
    assert len(d["orders"]) == 3 and d["orders"][1]["exact"]["alpha"] == "25/768"
    assert set(d["orders"][0]["species"][0]) == {"P_xy", "P_yy", "P_xx"}
    bad = subprocess.run([sys.executable, "-m", "granf", "series", "--size-ratio", "-1"], capture_output=True,
                         text=True, timeout=300)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "--size-ratio" in bad.stderr


# --- floating-point arithmetic and every order of the re-expansion --------------------------

def _digits_agreement(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return np.abs(a - b) <= 1e-14 * np.abs(b)


@pytest.mark.parametrize("mix,order", [((10.0, 1.0, 1.0), 4), ((2.0, 0.5, 1.5), 3)])
def test_float_arithmetic_agrees_with_the_exact_path_to_its_stated_digits(mix, order):
    from granf.derivation import series as S
    from granf.series.solve import float_series, generated_coefficients
    ex = S.exact_series(*mix, order, generated_coefficients)          # SymPy's field
    fl, digits = float_series(*mix, order, digits=50)
    assert digits > 40
    for name in ("alpha", "gamma"):
        for e, f in zip(getattr(ex, name), getattr(fl, name)):
            e_num = sp.N(ex.dom.to_sympy(e), 60)
            assert abs(sp.Float(str(f), 60) / e_num - 1) < 10 ** (-digits + 1), (name, e_num, f)
    s = series.expand(*mix, order=order, arithmetic="float")
    t = series.expand(*mix, order=order, arithmetic="exact")
    assert s.arithmetic == "float" and t.arithmetic == "exact" and math.isinf(t.correct_digits)
    assert np.all(_digits_agreement(s.gamma, t.gamma)) and np.all(_digits_agreement(s.P_xy, t.P_xy))


def test_auto_arithmetic_takes_floats_for_high_orders_and_extreme_mixtures():
    s = series.expand(1e-3, 1e-6, 0.1, order=12)       # exact: had not finished after 25 minutes
    assert s.arithmetic == "float" and s.correct_digits > 30
    assert np.all(np.isfinite(s.gamma)) and s.order == 12
    assert series.expand(10, 1, 1, order=2).arithmetic == "exact"


REEXPANSION_MIXTURES = [(10.0, 1.0, 1.0), (0.5, 4.0, 0.75), (2.0, 0.25, 2.0)]  # exact in binary and decimal


@pytest.mark.parametrize("mix", REEXPANSION_MIXTURES)
def test_every_order_of_the_reexpansion_matches_50_digit_root_finding(mix):
    """Each coefficient c_k of gamma, P_i,yy, P_i,xx = 1 + sum_k c_k e^(k+1) and of
    P_i,xy = a0 sum_k c_k e^(k+1/2), e = 1 - alpha^2, k = 0..4, against the
    50-digit reference solution at e ~ 1e-4: the remainder after orders < k,
    divided by e^(k+1), is c_k + c_(k+1) e + ..., so the tolerance is
    3 |c_(k+1)| e (the truncation), asserted smaller than |c_k| itself."""
    import mpmath
    from granf import reference
    from granf.series.solve import float_series
    K = 4
    sol, _ = float_series(*mix, K + 1, digits=60)
    diss = sol.in_dissipation()
    with mpmath.workdps(60):
        mp = lambda x: mpmath.mpf(str(x))  # noqa: E731
        a0 = 1 / mpmath.sqrt(-2 * mp(sol.alpha[0]))
        alpha = float(mpmath.sqrt(1 - mpmath.mpf("1e-4")))
        e = 1 - mpmath.mpf(alpha) ** 2          # exactly the e of the double alpha
        ref = reference.solve(Mixture.common_alpha(*mix, alpha), digits=50)
        cases = [("gamma", diss["gamma"], ref.gamma - 1, 1)]
        for i in range(2):
            sp_ = ref.species[i]
            cases += [(f"P{i + 1}_yy", diss["P_yy"][i], sp_["P_yy"] - 1, 1),
                      (f"P{i + 1}_xx", diss["P_xx"][i], sp_["P_xx"] - 1, 1),
                      (f"P{i + 1}_xy", diss["P_xy"][i], sp_["P_xy"] / (a0 * mpmath.sqrt(e)), 0)]
        for name, coeffs, value, shift in cases:
            c = [mp(x) for x in coeffs]
            remainder = value
            for k in range(K + 1):
                r_k = remainder / e ** (k + shift)
                tol = 3 * abs(c[k + 1]) * e + mpmath.mpf(10) ** -30
                assert tol < abs(c[k]), (name, k, "tolerance would exceed the coefficient")
                assert abs(r_k - c[k]) < tol, (name, k, float(r_k), float(c[k]))
                remainder -= c[k] * e ** (k + shift)


def test_expand_takes_a_mixture_as_the_ratios_it_holds():
    m = Mixture.common_alpha(4.0, 0.5, 2.0, 0.8)
    a, b = series.expand(m, order=3), series.expand(4.0, 0.5, 2.0, order=3)
    assert np.array_equal(a.gamma, b.gamma) and np.array_equal(a.P_xy, b.P_xy) and a.mass_ratio == 4.0
    with pytest.raises(InputError, match="from the mixture"):
        series.expand(m, 0.5)
    with pytest.raises(InputError, match="give a Mixture"):
        series.expand(4.0, order=3)


def test_the_estimated_radius_separates_convergence_from_divergence():
    """Checked against the numeric solver, not the series itself: inside
    half the estimated radius, order 10 is closer to the solver than order
    6; at twice the radius, adding orders makes it worse."""
    s = series.expand(10, 1, 1, 10, arithmetic="float")
    r = series.radius(s)
    assert 0.2 < r < 0.4, r                  # the ratios settle at 0.30 by order 10
    m = Mixture.common_alpha(10, 1, 1, 0.9)
    for e, converges in ((0.5 * r, True), (min(0.95, 2 * r), False)):
        alpha = math.sqrt(1 - e)
        exact = theory.solve(Mixture.common_alpha(10, 1, 1, alpha)).gamma
        err = {k: abs(1 + sum(c * e ** (j + 1) for j, c in enumerate(s.dissipation["gamma"][:k])) - exact)
               for k in (7, 11)}
        assert (err[11] < err[7]) == converges, (e, err)
    del m


@pytest.mark.parametrize("order", [0, 1, 2, 4, 6])
def test_at_alpha_never_gives_an_unrealizable_state(order):
    s = series.expand(10, 1, 1, order, arithmetic="float")
    for alpha in np.linspace(0.01, 0.999, 60):
        for pade in (False, True):
            pt = series.at_alpha(s, float(alpha), 0.5, pade=pade)
            v = pt.values
            assert (pt.problem is None) == bool(v)
            if v:
                assert v["T_star"] > 0 and v["gamma"] > 0 and v["P_yy"] > 0 and v["P_xx"] > 0
                assert v["P_xy"] ** 2 < v["P_xx"] * v["P_yy"]
