"""Hard cases stay numerically stable: the first-Sonine solver over the whole
parameter space, against the 50-digit reference (granf.reference), stored
for the grid in tests/golden/reference.json (tests/golden.py) and computed
live for the random mixtures and a sample of the grid.

The stated accuracy (docs/guide/numerical-range.md): every reported quantity to
1e-13 relative over mass, concentration and size ratios in [1e-6, 1e6] and
alpha in [1e-6, 1 - 1e-12], one or two pairs elastic included. Measured worst
case on this grid: 6e-15.
"""

import itertools
import json
import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import golden
from golden import ALPHAS, DELTAS, MUS, PATTERNS, WS
from granf import InputError, Mixture, reference, theory
from granf_cli import granf

TOL = 1e-13
GOLDEN = golden.load()


def assert_matches_reference(m: Mixture, stored: bool = True):
    """The solver against the reference: the stored golden state for a grid
    point (stored=True), a fresh 50-digit solve otherwise."""
    s = theory.solve(m)
    ref = None
    if stored:
        point = (m.mass_ratio, m.concentration_ratio, m.size_ratio, *m.alphas)
        ref = reference.ReferenceState.from_strings(GOLDEN[golden.key(point)])
    errors = reference.relative_errors(s, reference=ref)
    bad = {k: v for k, v in errors.items() if not v <= TOL}
    assert not bad, (m, bad)
    return s


def assert_invariants(s):
    """Finite, positive where physics says so, and the traces to round-off."""
    m = s.mixture
    values = [s.gamma, s.a_star, s.T_star, s.P_xx, s.P_yy, s.P_zz, s.P_xy]
    values += [getattr(sp, k) for sp in s.species for k in ("T_over_T", "P_xx", "P_yy", "P_xy")]
    assert all(math.isfinite(v) for v in values), s
    assert s.gamma > 0 and s.a_star > 0 and s.P_xy < 0
    assert min(s.P_xx, s.P_yy, s.P_zz) > 0 and all(min(sp.P_xx, sp.P_yy) > 0 for sp in s.species)
    assert abs(s.P_xx + s.P_yy + s.P_zz - 3) < 1e-13
    for sp in s.species:
        assert abs(sp.P_xx + sp.P_yy + sp.P_zz - 3 * sp.T_over_T) < 1e-13 * max(1, sp.T_over_T)
    assert abs(m.x1 * s.species[0].T_over_T + m.x2 * s.species[1].T_over_T - 1) < 1e-14


def assert_relabelling_invariant(s):
    """Species 1 <-> 2 gives the same physics (the solver does not relabel)."""
    t = theory.solve(s.mixture.swapped())
    assert t.gamma * s.gamma == pytest.approx(1, rel=1e-13)
    for k in ("a_star", "P_xx", "P_yy", "P_xy"):
        assert getattr(t, k) == pytest.approx(getattr(s, k), rel=1e-13), k
    for k in ("P_xx", "P_yy", "P_xy", "T_over_T"):
        assert getattr(t.species[0], k) == pytest.approx(getattr(s.species[1], k), rel=1e-12), k


def test_the_golden_file_is_the_reference():
    """Every 40th stored state (34 of the 1347, the corners of alpha included)
    solved again at 50 digits equals the file to its 25 stored digits: a
    stale file or a changed reference fails here (`python tests/golden.py
    --check` compares them all)."""
    mixtures = golden.all_mixtures()
    assert sorted(GOLDEN) == sorted(golden.key(m) for m in mixtures)
    sample = mixtures[::40]
    assert golden.compute(sample) == {golden.key(m): GOLDEN[golden.key(m)] for m in sample}


@pytest.mark.parametrize("alpha", ALPHAS)
def test_common_alpha_grid_matches_50_digits(alpha):
    for m in golden.common_alpha_grid(alpha):
        s = assert_matches_reference(Mixture(*m))
        assert_invariants(s)
        assert_relabelling_invariant(s)


@pytest.mark.parametrize("pattern", range(len(PATTERNS)))
def test_unequal_alphas_with_elastic_pairs_match_50_digits(pattern):
    for m in golden.elastic_pairs_grid(pattern):
        assert_invariants(assert_matches_reference(Mixture(*m)))


def test_corners_of_the_documented_range_match_50_digits():
    for m in golden.corners():
        assert_invariants(assert_matches_reference(Mixture(*m)))


log_ratio = st.floats(min_value=-6, max_value=6)
restitution = st.one_of(st.floats(min_value=1e-6, max_value=1.0),
                        st.floats(min_value=-12, max_value=-1).map(lambda e: 1 - 10**e))


@settings(max_examples=40, deadline=None, derandomize=True)
@given(log_ratio, log_ratio, log_ratio, restitution, restitution, restitution)
def test_random_mixtures_match_50_digits(lmu, ldelta, lw, a11, a22, a12):
    if a11 == a22 == a12 == 1.0:
        return
    assert_invariants(assert_matches_reference(Mixture(10**lmu, 10**ldelta, 10**lw, a11, a22, a12), stored=False))


def _assert_curve_matches_solve(c, mixtures):
    for k, m in enumerate(mixtures):
        s = theory.solve(m)
        for field, value in (("gamma", s.gamma), ("a_star", s.a_star),
                             ("P_xy", s.P_xy), ("P_yy", s.P_yy), ("P_xx", s.P_xx)):
            assert getattr(c[k], field) == pytest.approx(value, rel=1e-12), (m, field)
        assert c[k].mixture == m


@pytest.mark.parametrize("mu", MUS)
def test_solve_curve_agrees_with_solve_at_every_grid_point(mu):
    for delta, w in itertools.product(DELTAS, WS):
        c = theory.solve_curve(Mixture.common_alpha(mu, delta, w, 0.5), np.array(ALPHAS))
        _assert_curve_matches_solve(c, [Mixture.common_alpha(mu, delta, w, a) for a in ALPHAS])


@pytest.mark.parametrize("pattern", range(len(PATTERNS)))
def test_solve_curve_agrees_with_solve_with_elastic_pairs(pattern):
    values = np.array([0.1, 0.9, 1 - 1e-12])
    a11, a22, a12 = (np.broadcast_to(np.asarray(x, dtype=float), values.shape) for x in PATTERNS[pattern](values))
    for mu, delta, w in itertools.product((1e-3, 1, 1e3), (1e-6, 1, 1e6), (0.1, 10)):
        base = Mixture(mu, delta, w, 0.5, 0.5, 0.5)
        c = theory.solve_curve(base, alpha_11=a11, alpha_22=a22, alpha_12=a12)
        _assert_curve_matches_solve(c, [Mixture(mu, delta, w, *(float(x[k]) for x in (a11, a22, a12)))
                                        for k in range(values.size)])


def test_solve_curve_raises_instead_of_returning_nan():
    m = Mixture.common_alpha(10, 1, 1, 0.5)
    with pytest.raises(InputError, match="alpha_11"):
        theory.solve_curve(m, np.array([0.5, np.nan, 0.7]))


# --- several steady states ---------------------------------------------------------------

THREE_ROOTS = Mixture(1e3, 1e-6, 1, 0.1, 0.9999, 0.5)


def test_three_steady_states_are_all_found_and_match_50_digits():
    s = theory.solve(THREE_ROOTS)
    ref = reference.steady_states(THREE_ROOTS)
    assert [round(float(r.gamma), 1) for r in ref] == [23.0, 384.6, 1498.9]
    assert len(s.details["steady_states"]) == 3
    for b, r in zip(s.details["steady_states"], ref):
        assert b.gamma == pytest.approx(float(r.gamma), rel=1e-12)
        assert b.a_star == pytest.approx(float(r.a_star), rel=1e-12)
        assert b.P_xy == pytest.approx(float(r.P_xy), rel=1e-12)
        assert b.stable == r.stable and b.selected == r.selected
    # The state reached from equipartition: the smallest gamma here, stable.
    assert [b.stable for b in s.details["steady_states"]] == [True, False, True]
    assert s.details["steady_states"][0].selected and s.gamma == s.details["steady_states"][0].gamma


def test_relabelled_three_root_mixture_selects_the_mirror_state():
    t = theory.solve(THREE_ROOTS.swapped())   # mu = 1e-3, delta = 1e6: the same three states, gamma -> 1/gamma
    assert len(t.details["steady_states"]) == 3
    assert t.gamma == pytest.approx(1 / theory.solve(THREE_ROOTS).gamma, rel=1e-12)


def test_an_ordinary_mixture_has_one_steady_state():
    s = theory.solve(Mixture.common_alpha(10, 1, 1, 0.75))
    assert len(s.details["steady_states"]) == 1


# --- the examples, from the command line ------------------------------------------

EXAMPLES = [  # (flags, mixture): a* lost most of its digits, or solve failed, before
    (["--mass-ratio", "0.01", "--concentration-ratio", "1e-6", "--size-ratio", "10", "--alpha-11", "1",
      "--alpha-22", "1", "--alpha-12", str(1 - 1e-12)], Mixture(0.01, 1e-6, 10, 1, 1, 1 - 1e-12)),
    (["--mass-ratio", "1e-3", "--concentration-ratio", "1e-3", "--size-ratio", "2", "--alpha", str(1 - 1e-12)],
     Mixture.common_alpha(1e-3, 1e-3, 2, 1 - 1e-12)),
    (["--mass-ratio", "0.01", "--concentration-ratio", "1e-6", "--size-ratio", "0.1", "--alpha-11", "0.5",
      "--alpha-22", "1", "--alpha-12", "1"], Mixture(0.01, 1e-6, 0.1, 0.5, 1, 1)),
    (["--mass-ratio", "1e3", "--concentration-ratio", "1e-6", "--size-ratio", "1", "--alpha-11", "0.1",
      "--alpha-22", "0.9999", "--alpha-12", "0.5"], THREE_ROOTS),
]




@pytest.mark.parametrize("flags,mixture", EXAMPLES)
def test_theory_json_of_the_hard_examples_matches_50_digits(flags, mixture):
    out = granf("theory", *flags, "--json")
    assert out.returncode == 0, out.stderr
    d = json.loads(out.stdout)
    ref = reference.solve(mixture).as_floats()
    assert d["gamma"] == pytest.approx(ref["gamma"], rel=1e-11)
    assert d["a_star"] == pytest.approx(ref["a_star"], rel=1e-6)
    assert d["P_xy"] == pytest.approx(ref["P_xy"], rel=1e-6)
    assert ("steady_states" in d) == (mixture is THREE_ROOTS)
    if mixture is THREE_ROOTS:
        assert len(d["steady_states"]) == 3
        assert {"gamma", "a_star", "T_star", "P_xy", "P_yy", "P_xx"} <= set(d["steady_states"][0])


def test_theory_text_says_when_there_are_several_states():
    out = granf("theory", *EXAMPLES[-1][0])
    assert out.returncode == 0 and "3 steady states" in out.stdout


def test_check_precision_reports_the_digits_against_the_reference():
    out = granf("theory", "--check-precision", "--json")
    d = json.loads(out.stdout)
    assert d["reference_digits"] == 50
    assert set(d["relative_error"]) >= {"gamma", "a_star", "P_xy", "species_2.P_xy"}
    assert max(d["relative_error"].values()) < 1e-13


# --- overflow-range input: one line naming the flag at fault ---------------------------------

BAD = [
    (["theory", "--mass-ratio", "1e308"], "--mass-ratio"),
    (["theory", "--mass-ratio", "1e-300"], "--mass-ratio"),
    (["theory", "--mass-ratio", "1e15"], "--mass-ratio"),
    (["theory", "--concentration-ratio", "1e300"], "--concentration-ratio"),
    (["theory", "--size-ratio", "1e-9"], "--size-ratio"),
    (["theory", "--a-star", "1e308"], "--a-star"),
    (["theory", "--a-star", "1e-308"], "--a-star"),
    (["series", "--mass-ratio", "1e-308"], "--mass-ratio"),
    (["series", "--mass-ratio", "1e308"], "--mass-ratio"),
    (["series", "--mass-ratio", "1e308", "--json"], "--mass-ratio"),
    (["dsmc", "--concentration-ratio", "1e300"], "--concentration-ratio"),
    (["series", "--digits", "5"], "--digits"),
    (["series", "--exact", "--arithmetic", "float"], "--arithmetic"),
]


@pytest.mark.parametrize("argv,flag", BAD)
def test_overflow_range_input_is_one_line_naming_the_flag(argv, flag):
    out = granf(*argv)
    assert out.returncode == 2, (argv, out.stdout, out.stderr)
    assert out.stdout == "" and out.stderr.count("\n") == 1 and "Traceback" not in out.stderr
    assert out.stderr.startswith(f"granf {argv[0]}: error: {flag} "), out.stderr


def test_the_precision_check_sees_a_defect_in_the_fast_solver(monkeypatch):
    """The class of "a precision check that compares the solver with
    itself": the 50-digit reference takes no path of the double-precision
    solver, so a defect planted there (the small-quantity cooling rates
    off by 1e-7) shows in the check, and the reference itself is unmoved."""
    from granf import _sonine
    m = Mixture.common_alpha(3.7, 0.8, 1.2, 0.77)
    ref = reference.solve(m)
    clean = max(reference.relative_errors(theory.solve(m), reference=ref).values())
    assert clean < 1e-13
    for name in ("cooling_rates_small", "cooling_rates_small_scalar"):
        original = getattr(_sonine, name)
        monkeypatch.setattr(_sonine, name, lambda *a, _f=original: tuple(np.asarray(z) * (1 + 1e-7) for z in _f(*a)))
    planted = reference.relative_errors(theory.solve(m), reference=ref)
    assert planted["gamma"] > 1e-9 or planted["a_star"] > 1e-9, planted
    again = reference.solve(m)
    assert float(again.gamma) == float(ref.gamma) and float(again.a_star) == float(ref.a_star)
