"""The SymPy derivation (theory/sonine.py): against the printed appendices,
the identity (b13), mechanically equivalent particles, and regeneration."""

import random

import sympy as sp
import pytest

from granf import series
from granf.derivation import codegen, printed, sonine

M = sonine.MIXTURE_SYMBOLS


@pytest.fixture(scope="module")
def derived():
    return sonine.mixture_coefficients()  # the whole derivation, cached for the module


def test_hemisphere_moments_are_the_known_ones():
    # int Theta (s.g)^p ds = 2 pi/(p+1); int Theta (s.g)^p s ds = 2 pi/(p+2) g.
    for p in range(1, 5):
        m0, m1, a2, b2 = sonine.hemisphere_moments(p)
        assert m0 == 2 * sp.pi / (p + 1)
        assert m1 == 2 * sp.pi / (p + 2)
        # trace: 3 a2 + b2 = m0; zz: a2 + b2 = 2 pi/(p+3)
        assert sp.simplify(3 * a2 + b2 - m0) == 0
        assert sp.simplify(a2 + b2 - 2 * sp.pi / (p + 3)) == 0


@pytest.mark.slow
def test_derived_coefficients_equal_appendices_a_and_b_as_printed(derived):
    """Eqs. (a7), (b8)-(b11) agree with the derivation symbolically
    (theory/ERRATA.md records that no disagreement was found there)."""
    pr = printed.printed_coefficients()
    assert set(pr) == set(derived)
    for name in derived:
        assert sp.simplify(derived[name] - pr[name]) == 0, name


@pytest.mark.slow
def test_identity_b13_holds_symbolically(derived):
    th1, th2, mu12, x1 = M["theta_1"], M["theta_2"], M["mu_12"], M["x_1"]
    gamma_1, gamma_2 = 1 / (th1 * (1 - mu12)), 1 / (th2 * mu12)
    d = derived
    for z, F, F_, G, G_, H, g_i, g_j in (
            ("zeta_1", "F_11", "F_12", "G_11", "G_12", "H_12", gamma_1, gamma_2),
            ("zeta_2", "F_22", "F_21", "G_22", "G_21", "H_21", gamma_2, gamma_1)):
        lhs = -g_i * d[z]
        rhs = d[F] + d[F_] + (d[G] + d[G_]) * g_i + d[H] * g_j
        assert sp.simplify(lhs - rhs) == 0, z


@pytest.mark.slow
def test_mechanically_equivalent_moment_b12(derived):
    """A^11 + A^12 = (4/15)(1+alpha)[(2+alpha) delta - (3/2)(3-alpha) P] for
    m1 = m2, sigma11 = sigma22, common alpha (then gamma = 1, theta_i = 2, P_i = P)."""
    a = sp.Symbol("alpha", positive=True)
    x1 = sp.Symbol("x_1", positive=True)
    sub = {M["theta_1"]: 2, M["theta_2"]: 2, M["mu_12"]: sp.Rational(1, 2), M["s_11"]: 1, M["s_22"]: 1,
           M["alpha_11"]: a, M["alpha_22"]: a, M["alpha_12"]: a}
    d = {k: v.subs(sub) for k, v in derived.items()}
    F = sp.simplify(d["F_11"] + d["F_12"])
    G = sp.simplify(d["G_11"] + d["G_12"] + d["H_12"])  # P_1 = P_2 = P
    assert sp.simplify(F - sp.Rational(4, 15) * (1 + a) * (2 + a)) == 0
    assert sp.simplify(G + sp.Rational(4, 15) * (1 + a) * sp.Rational(3, 2) * (3 - a)) == 0
    assert d["F_11"].free_symbols <= {a, x1}


def test_the_generated_files_are_those_the_ledger_records():
    """The fast check (the slow one below re-derives and diffs): the theory
    sources and each generated file hash to what granf derive recorded."""
    assert codegen.check_lock(codegen.source_root()) == []


def test_the_ledger_catches_an_edited_source_or_generated_file(tmp_path):
    import shutil
    root = codegen.source_root()
    for rel in [codegen.LOCK, *codegen.GENERATORS, *(p.relative_to(root).as_posix() for p in (root / "theory").glob("*.py"))]:
        (tmp_path / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(root / rel, tmp_path / rel)
    assert codegen.check_lock(tmp_path) == []
    target = tmp_path / "granf" / "_sonine.py"
    target.write_text(target.read_text().replace("numpy.sqrt", "numpy.cbrt", 1))
    assert any("_sonine.py: differs" in p for p in codegen.check_lock(tmp_path))
    shutil.copyfile(root / "granf" / "_sonine.py", target)
    src = tmp_path / "theory" / "sonine.py"
    src.write_text(src.read_text() + "\n# an edit\n")
    assert any("sources changed" in p for p in codegen.check_lock(tmp_path))


@pytest.mark.slow
def test_generated_code_is_up_to_date_and_file_list_matches(derived):
    problems = codegen.check(codegen.source_root())
    assert problems == [], "\n".join(problems)


@pytest.mark.slow
def test_check_detects_a_stale_or_stray_generated_file(tmp_path, derived):
    root = tmp_path
    (root / "granf").mkdir()
    codegen.generate(root)
    assert codegen.check(root) == []
    target = root / "granf" / "_sonine.py"
    target.write_text(target.read_text().replace("numpy.sqrt", "numpy.cbrt", 1))
    (root / "granf" / "_stray.py").write_text("# generated from theory/nothing.py\n")
    problems = codegen.check(root)
    assert any("_sonine.py: out of date" in p for p in problems)
    assert any("_stray.py" in p for p in problems)


def test_angular_integration_reproduces_the_integrands_of_a4_and_b2():
    """After the hemisphere integral, with G = mu_ij V1 + mu_ji V2 = V1 - mu_ji g:
    (a4): pi mu (1+alpha)[ -(mu/2)(1-alpha) g^3 - g (g.G) ]
    (b2): -(pi/2) mu (1+alpha)[ g (G_k g_l + G_l g_k) + (mu/2)(3-alpha) g g_k g_l
                                - (mu/6)(1+alpha) g^3 delta_kl ]"""
    a, r = sonine.alpha, sonine.r
    g = sp.Matrix(sonine.X)
    v1 = sonine.V1_SYMBOLS
    on_shell = {r: sp.sqrt((g.T * g)[0])}  # r is |g|

    def zero(e):
        return sp.expand(e.subs(on_shell)) == 0

    for same, mu in ((False, sonine.mu_ji), (True, sp.Rational(1, 2))):
        energy, moment = sonine.angular_integrands(same)
        G = v1 - mu * g
        gG = (g.T * G)[0]
        a4 = sp.pi * mu * (1 + a) * (-(mu / 2) * (1 - a) * r**3 - r * gG)
        assert zero(energy - a4)
        for k in range(3):
            for l in range(3):
                b2 = -(sp.pi / 2) * mu * (1 + a) * (r * (G[k] * g[l] + G[l] * g[k]) + mu / 2 * (3 - a) * r * g[k] * g[l]
                                                    - mu / 6 * (1 + a) * r**3 * (1 if k == l else 0))
                assert zero(moment[k][l] - b2), (k, l)


# --- the series of Appendix C against the derived expression trees ----------------------
# (here, not in test_series.py: they need the derivation this file builds once per worker)

@pytest.mark.slow
@pytest.mark.parametrize("mix", [(3, 0.5, 1.5), (10, 1, 1), (1, 2, 1), (8, 0.25, 3)])
def test_exact_series_through_generated_code_equals_the_derivation_tree(mix):
    """The run-time path (generated code on granf's own radical field, no
    SymPy) against the derivation's (the derived expression trees on SymPy's
    algebraic field), exactly. mu = 1 and 8 make sqrt(1 + mu) or sqrt mu
    rational or a multiple of sqrt 2, so the field has fewer generators."""
    from granf.derivation import series as S
    via_tree = S.as_sympy(S.exact_series(*(sp.Rational(str(v)) for v in mix), 2))
    via_code = series.expand(*mix, order=2, exact=True).exact_as_sympy()
    assert via_tree == via_code


@pytest.mark.slow
def test_appendix_c_as_printed_against_the_derivation():
    """Eqs. (c7)-(c13): which printed expansions agree with the derived ones,
    at random rational points (theory/ERRATA.md lists the others). Slow: it
    derives every first-Sonine coefficient (about 40 s)."""
    from granf.derivation import printed, series as S
    a0, g0 = S.alpha_0_sym, S.gamma_0_sym
    derived = S.coefficient_expansions()
    pr = printed.printed_appendix_c(a0, g0)
    M = S.M
    rng = random.Random(7)
    agree = set()
    for name in pr:
        ok = [True, True]
        for _ in range(3):
            point = {M["mu_12"]: sp.Rational(rng.randint(1, 98), 99), M["x_1"]: sp.Rational(rng.randint(1, 98), 99),
                     M["s_11"]: sp.Rational(rng.randint(50, 150), 100), M["s_22"]: sp.Rational(rng.randint(50, 150), 100),
                     a0: sp.Rational(-rng.randint(1, 99), 50), g0: sp.Rational(rng.randint(-99, 99), 50)}
            for o in range(2):
                d, p = (sp.N(x.subs(point), 40) for x in (derived[name][o], pr[name][o]))
                ok[o] &= abs(d - p) < 1e-30 * max(1, abs(d))
        if all(ok):
            agree.add(name)
    assert agree == {"F_12", "G_12", "F_21", "G_21", "G_11", "G_22", "zeta_1", "zeta_2"}
    # (c7): the gamma_0 term of F_11 has the opposite sign in the derivation
    f11 = derived["F_11"]
    point = {M["mu_12"]: sp.Rational(1, 3), M["x_1"]: sp.Rational(1, 4), M["s_11"]: 1, a0: 0, g0: 1}
    ratio = (f11[1] / f11[0]).subs(point)
    assert sp.nsimplify(ratio) == sp.Rational(3, 2) * (1 - sp.Rational(1, 4))
    # (c11): H_12 at the elastic point is (32/15) x_2 mu_12 mu_21, not (16/15) x_2 mu_12
    h = derived["H_12"][0].subs({M["mu_12"]: sp.Rational(1, 3), M["x_1"]: sp.Rational(1, 4)})
    assert sp.nsimplify(h) == sp.Rational(32, 15) * sp.Rational(3, 4) * sp.Rational(1, 3) * sp.Rational(2, 3)


@pytest.mark.slow
def test_c17_is_the_derived_shear_stress_coefficient():
    """Slow: the leading closed forms come from the whole first-Sonine derivation."""
    from granf.derivation import printed, series as S
    L = S.leading_closed_forms()
    F = {k: L["F0" + k[1:]] for k in ("F_11", "F_12", "F_22", "F_21")}
    G = {k: L["G0" + k[1:]] for k in ("G_11", "G_12", "G_22", "G_21")}
    H = {k: L["H0" + k[1:]] for k in ("H_12", "H_21")}
    p1, p2 = printed.printed_p1_xy(F, G, H)
    point = {S.mass_ratio_sym: sp.Rational(7, 2), S.M["x_1"]: sp.Rational(2, 9), S.M["s_11"]: sp.Rational(5, 4),
             S.M["s_22"]: sp.Rational(3, 4)}
    for printed_p, derived_p in ((p1, L["P1_xy_1"]), (p2, L["P1_xy_2"])):
        assert abs(sp.N((printed_p - derived_p).subs(point), 30)) < 1e-25


# --- the closures beyond first Sonine against 50-digit arithmetic ----------------------

def _closure_reference(closure, mixture, start, digits=50):
    """The steady shear state of `closure` solved at `digits` digits (mpmath)
    from the derivation's own expressions (theory/closures.py): the pair
    coefficients as derived, the cooling rates from sonine.mixture_coefficients,
    not the generated code, nor floating point."""
    import mpmath
    from granf.derivation import closures
    mpmath.mp.dps = digits
    m, sm = sonine.MIXTURE_SYMBOLS, sonine.SMALL_SYMBOLS
    system = closures.shear_system(closure)
    unknowns = closures.unknowns(closure)
    subs = {}
    for i in (1, 2):
        for same, prefix in ((True, f"L{i}"), (False, f"X{i}")):
            form = closures.tensor_structure(closures.FULL, same)
            for (kind, term), sym in closures.pair_coefficient_symbols(same, prefix).items():
                subs[sym] = form[kind][term].subs(closures.pair_substitution(i, same), simultaneous=True)
    zetas = sonine.mixture_coefficients(split=True)
    subs[closures.ZETA_SYMBOLS[0]], subs[closures.ZETA_SYMBOLS[1]] = zetas["zeta_1"], zetas["zeta_2"]
    mf = lambda x: mpmath.mpf(sp.Rational(x).limit_denominator(10**40).p) / sp.Rational(x).limit_denominator(10**40).q  # noqa: E731
    num = {m["mu_12"]: mf(mixture.mu12), sm["mu_21"]: mf(mixture.mu21), m["x_1"]: mf(mixture.x1),
           sm["x_2"]: mf(mixture.x2), m["s_11"]: mf(mixture.sigma11_over_sigma12),
           m["s_22"]: mf(mixture.sigma22_over_sigma12), m["alpha_11"]: mf(mixture.alpha_11),
           m["alpha_22"]: mf(mixture.alpha_22), m["alpha_12"]: mf(mixture.alpha_12)}
    exprs = [sp.sympify(e).subs(subs, simultaneous=True) for e in system.values()]
    fns = [sp.lambdify((m["theta_1"], m["theta_2"], *unknowns), e.subs(num), "mpmath") for e in exprs]

    def thetas(lgv):
        g2 = 1 / (num[sm["x_2"]] + num[m["x_1"]] * mpmath.exp(lgv))
        g1 = mpmath.exp(lgv) * g2
        return 1 / (g1 * num[sm["mu_21"]]), 1 / (g2 * num[m["mu_12"]])

    def F(*z):
        th1, th2 = thetas(z[-1])
        return [f(th1, th2, *z[:-1]) for f in fns]

    # mpmath's Newton differentiates numerically: it converges to ~1e-25, far
    # below the 1e-12 the double-precision solver is held to; the residual says so
    root = mpmath.findroot(F, [mpmath.mpf(v) for v in start], tol=mpmath.mpf(10) ** -30, verify=False)
    z = [root[k] for k in range(len(start))]
    assert max(abs(r) for r in F(*z)) < mpmath.mpf(10) ** -24
    return z


@pytest.mark.slow
@pytest.mark.parametrize("closure", ["quadratic", "quadratic-a2", "quadratic-a2-strict"])
@pytest.mark.parametrize("case", [(10.0, 1.0, 1.0, 0.75), (4.0, 0.1, 2.0, 0.6), (1.0, 3.0, 0.5, 1 - 1e-6)],
                         ids=["discussion", "dilute-large", "near-elastic"])
def test_closures_equal_a_50_digit_solve_of_the_derivation(derived, closure, case):
    """Every reported quantity of the float solver (generated code, Newton in double
    precision) against the derivation's equations solved at 50 digits; near
    alpha = 1 too, where the cooling rate is a small difference (the solver
    takes it from the cancellation-free first-Sonine form)."""
    import math

    from granf.mixture import Mixture
    from granf.theory.closures import steady_shear
    mixture = Mixture.common_alpha(*case)
    state = steady_shear(mixture, closure)
    z = [v for s in state.species for v in (s["P_xx"] / s["T_over_T"] - 1, s["P_yy"] / s["T_over_T"] - 1,
                                            s["P_xy"] / s["T_over_T"])]
    if "a2" in closure:
        z += [s["a2"] for s in state.species]
    z += [state.a_star, math.log(state.gamma)]
    ref = _closure_reference(closure, mixture, [float(v) for v in z])
    # the reported quantities from the 50-digit root: P_i* = gamma_i (I + C_i)
    import mpmath
    g = mpmath.exp(ref[-1])
    g2 = 1 / (mpmath.mpf(mixture.x2) + mpmath.mpf(mixture.x1) * g)
    gam = (g * g2, g2)
    want = {"gamma": g, "a_star": ref[-2], "T_star": 1 / ref[-2] ** 2}
    for i in range(2):
        cxx, cyy, cxy = ref[3 * i:3 * i + 3]
        want |= {f"{i}.P_xx": gam[i] * (1 + cxx), f"{i}.P_yy": gam[i] * (1 + cyy),
                 f"{i}.P_zz": gam[i] * (1 - cxx - cyy), f"{i}.P_xy": gam[i] * cxy,
                 f"{i}.N2": gam[i] * (-cxx - 2 * cyy)}                  # P_zz - P_yy, a small difference
        if "a2" in closure:
            want[f"{i}.a2"] = ref[6 + i]
    got = {"gamma": state.gamma, "a_star": state.a_star, "T_star": state.T_star}
    for i, sp_ in enumerate(state.species):
        got |= {f"{i}.{k}": sp_[k] for k in ("P_xx", "P_yy", "P_zz", "P_xy")}
        got[f"{i}.N2"] = sp_["P_zz"] - sp_["P_yy"]
        if "a2" in closure:
            got[f"{i}.a2"] = sp_["a2"]
    near_elastic = mixture.alpha_12 > 0.999
    for k, w in want.items():
        # P_zz - P_yy and a2 are O(1 - alpha): near elastic their absolute error
        # is that of the O(1) pressures, ~1e-16, so their relative one grows (1e-9 at 1 - alpha = 1e-6)
        small = near_elastic and (k.endswith("N2") or k.endswith("a2"))
        tol = 1e-15 if small else 1e-12 * abs(float(w))    # small: the last bits of the O(1) pressures
        assert abs(got[k] - float(w)) <= tol, (k, got[k], float(w))


def test_strict_is_quadratic_a2_truncated_by_its_own_rule():
    """granf's quadratic-a2-strict (generated from quadratic-a2's pair
    coefficients without the a2 C terms) is the closure whose trial-function
    products are truncated by Closure.keeps at order 2, a2 counting 2: one
    species (theta = 2, T* = 1/a*^2) solved from the derivation's pair integrals
    so truncated lands on granf's state. quadratic-a2's state is 1e-3 away."""
    import numpy as np
    from scipy.optimize import fsolve

    from granf.derivation import closures as c
    from granf.mixture import Mixture
    from granf.theory.closures import steady_shear
    from theory.sonine import alpha as alpha_sym, theta_i
    name, alpha = "quadratic-a2-strict", 0.7
    pm, mom = c.pair_moments(name, True), c.moments_of_trial(name)
    th, a_star = sp.Integer(2), sp.Symbol("a_star")
    sub = {theta_i: th, alpha_sym: sp.Rational(7, 10)}
    M = {k: mom["M_" + k].subs(theta_i, th) for k in c.COMPONENTS}
    stream = {"xx": 2 * M["xy"], "yy": 0, "zz": 0, "xy": M["yy"]}
    eqs = [2 * th * (a_star * stream[k] - pm[k].subs(sub) / sp.sqrt(sp.pi)) for k in c.COMPONENTS]
    eqs.append(th**2 * (4 * a_star * mom["V2VxVy"].subs(theta_i, th) - pm["V4"].subs(sub) / sp.sqrt(sp.pi)))
    state = [*sp.symbols("ci_xx ci_yy ci_xy", real=True), c.A2_I, a_star]
    f = sp.lambdify([state], eqs, "numpy")
    got = steady_shear(Mixture.common_alpha(1.0, 1.0, 1.0, alpha), name)
    s1 = got.species[0]
    start = [s1["P_xx"] - 1, s1["P_yy"] - 1, s1["P_xy"], s1["a2"], got.a_star]
    root = fsolve(lambda v: np.array(f(v), float), start, xtol=1e-14)
    assert max(abs(np.array(f(root), float))) < 1e-13
    assert root[-1] == pytest.approx(got.a_star, rel=1e-10)
    assert 1 + root[1] == pytest.approx(s1["P_yy"], rel=1e-10)
    assert root[3] == pytest.approx(s1["a2"], rel=1e-9)
    other = steady_shear(Mixture.common_alpha(1.0, 1.0, 1.0, alpha), "quadratic-a2")
    assert abs(other.a_star / got.a_star - 1) > 5e-4
