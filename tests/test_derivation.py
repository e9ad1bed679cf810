"""The SymPy derivation (theory/sonine.py): against the printed appendices,
the identity (b13), mechanically equivalent particles, and regeneration."""

import sympy as sp
import pytest

from granf.derivation import codegen, printed, sonine

M = sonine.MIXTURE_SYMBOLS


@pytest.fixture(scope="module")
def derived():
    return sonine.mixture_coefficients()  # ~30 s, cached for the module


def test_hemisphere_moments_are_the_known_ones():
    # int Theta (s.g)^p ds = 2 pi/(p+1); int Theta (s.g)^p s ds = 2 pi/(p+2) g.
    for p in range(1, 5):
        m0, m1, a2, b2 = sonine.hemisphere_moments(p)
        assert m0 == 2 * sp.pi / (p + 1)
        assert m1 == 2 * sp.pi / (p + 2)
        # trace: 3 a2 + b2 = m0; zz: a2 + b2 = 2 pi/(p+3)
        assert sp.simplify(3 * a2 + b2 - m0) == 0
        assert sp.simplify(a2 + b2 - 2 * sp.pi / (p + 3)) == 0


def test_derived_coefficients_equal_appendices_a_and_b_as_printed(derived):
    """Eqs. (a7), (b8)-(b11) agree with the derivation symbolically
    (theory/ERRATA.md records that no disagreement was found there)."""
    pr = printed.printed_coefficients()
    assert set(pr) == set(derived)
    for name in derived:
        assert sp.simplify(derived[name] - pr[name]) == 0, name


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


def test_generated_code_is_up_to_date_and_file_list_matches(derived):
    problems = codegen.check(codegen.source_root())
    assert problems == [], "\n".join(problems)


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
