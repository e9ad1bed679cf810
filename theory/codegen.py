"""Code generation: SymPy expressions -> the NumPy/math modules granf runs
(and the one Fortran module of the theory's compiled path).

Generated files are committed next to their users in ``granf/`` (and
``fortran/``); each opens with a banner naming its source. ``python -m granf.derivation.codegen
--check`` (or ``granf derive --check``) regenerates into a temporary
directory and fails on any difference, file lists included; ``--update``
rewrites them.
"""

from __future__ import annotations

import argparse
import difflib
import hashlib
import json
import sys
import tempfile
import textwrap
from collections.abc import Callable, Sequence
from functools import lru_cache
from pathlib import Path

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from . import closures, gaussian_pairs, series, sonine

__all__ = ["BANNER", "GENERATORS", "LOCK", "generate", "check", "check_lock", "write_lock", "sources_hash", "function_source", "fortran_statements", "horner_integrands", "main"]

BANNER = "# generated from {source} by theory/codegen.py (SymPy {version}) — do not edit\n"


class GenericPrinter(PythonCodePrinter):
    """Prints arithmetic that any number type can run: rationals as
    rat(p, q), square roots as sqrt(x), half-integer powers as
    halfpow(x, p) (= x**(p/2)), taken from an `ops` argument. The series
    code runs the generated formulas on exact truncated power series."""

    def _print_Rational(self, expr):
        return f"rat({expr.p}, {expr.q})"

    def _print_Half(self, expr):
        return "rat(1, 2)"

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.base, expr.exp
        if exp == sp.Rational(1, 2):
            return f"sqrt({self._print(base)})"
        if exp.is_Rational and not exp.is_Integer:
            if exp.q != 2:
                raise ValueError(f"exponent {exp} has no generic form")
            return f"halfpow({self._print(base)}, {exp.p})"
        if exp == -1:
            return f"(1/{self.parenthesize(base, 50)})"
        return f"{self.parenthesize(base, 60)}**{self._print(exp)}"


def _printer(flavour: str):
    settings = {"fully_qualified_modules": True, "inline": True, "standard": "python3"}
    return {"numpy": NumPyPrinter, "math": PythonCodePrinter, "generic": GenericPrinter}[flavour](settings)


def function_source(name: str, args: Sequence[sp.Symbol], outputs: dict[str, sp.Expr],
                    doc: str, *, flavour: str) -> str:
    """One Python function returning `outputs` (in order) as a tuple, with
    common subexpressions eliminated. flavour: 'numpy' (broadcasting), 'math'
    (Python floats, for scalar hot paths) or 'generic' (exact types, through
    an extra `ops` argument; see GenericPrinter)."""
    printer = _printer(flavour)
    names = list(outputs)
    replacements, reduced = sp.cse([outputs[k] for k in names], symbols=sp.numbered_symbols("t"),
                                   optimizations="basic", order="canonical")
    arglist = [str(a) for a in args] + (["ops"] if flavour == "generic" else [])
    lines = [f"def {name}({', '.join(arglist)}):", f'    """{doc}"""']
    if flavour == "generic":
        lines.append("    sqrt, rat, halfpow = ops.sqrt, ops.rat, ops.halfpow")
    for sym, expr in replacements:
        lines.append(f"    {sym} = {printer.doprint(expr)}")
    for k, expr in zip(names, reduced):
        lines.append(f"    {k} = {printer.doprint(expr)}")
    lines.append(f"    return ({', '.join(names)},)")
    return "\n".join(lines) + "\n"


def steps_source(name: str, args: Sequence[sp.Symbol], steps: Sequence[tuple[sp.Symbol, sp.Expr]],
                 outputs: Sequence[str], doc: str, *, flavour: str) -> str:
    """A function computing named steps in order (each in terms of the
    arguments and earlier steps) and returning the `outputs` among them."""
    printer = _printer(flavour)
    lines = [f"def {name}({', '.join(str(a) for a in args)}):", f'    """{doc}"""']
    for sym, expr in steps:
        lines.append(f"    {sym} = {printer.doprint(expr)}")
    lines.append(f"    return ({', '.join(outputs)},)")
    return "\n".join(lines) + "\n"


def _header(source: str, doc: str, imports: str) -> str:
    return BANNER.format(source=source, version=sp.__version__) + f'"""{doc}"""\n\n{imports}\n'


@lru_cache(maxsize=None)
def render_sonine() -> str:
    """granf/_sonine.py: zeta_i*, F_ij, G_ij, H_ij of Appendices A-B."""
    coeffs = sonine.mixture_coefficients()
    m = sonine.MIXTURE_SYMBOLS
    args = [m[k] for k in ("theta_1", "theta_2", "mu_12", "x_1", "s_11", "s_22",
                           "alpha_11", "alpha_22", "alpha_12")]
    doc = ("Reduced cooling rates and collisional-moment coefficients.\n\n"
           "    theta_i = 1/(gamma_i mu_ji), mu_12 = m1/(m1+m2), x_1 = n1/n,\n"
           "    s_ii = sigma_ii/sigma_12. Returns (" + ", ".join(coeffs) + ").\n    ")
    out = _header("theory/sonine.py",
                  "First-Sonine coefficients of the binary mixture (Appendices A-B),\n"
                  "derived in theory/sonine.py from the collision integrals.",
                  "import math\n\nimport numpy\n\n__all__ = [\"COEFFICIENT_NAMES\", \"collision_coefficients\", "
                  "\"collision_coefficients_scalar\",\n           \"collision_coefficients_generic\", \"cooling_rates_small\", "
                  "\"cooling_rates_small_scalar\",\n           \"cooling_rates_small_dlog_gamma\", "
                  "\"cooling_rates_small_dlog_gamma_scalar\"]\n")
    out += f"\nCOEFFICIENT_NAMES = {tuple(coeffs)!r}\n\n\n"
    # Floating-point flavours take mu_21 and x_2 as arguments (split form):
    # 1 - mu_12 and 1 - x_1 would cancel for a heavy or abundant species 1.
    s = sonine.SMALL_SYMBOLS
    split = sonine.mixture_coefficients(split=True)
    fargs = [m["theta_1"], m["theta_2"], m["mu_12"], s["mu_21"], m["x_1"], s["x_2"], m["s_11"], m["s_22"],
             m["alpha_11"], m["alpha_22"], m["alpha_12"]]
    fdoc = ("Reduced cooling rates and collisional-moment coefficients.\n\n"
            "    theta_i = 1/(gamma_i mu_ji), mu_12 = m1/(m1+m2), mu_21 = m2/(m1+m2), x_i = n_i/n,\n"
            "    s_ii = sigma_ii/sigma_12. Returns (" + ", ".join(coeffs) + ").\n    ")
    out += function_source("collision_coefficients", fargs, split, fdoc + "(NumPy, broadcasting)", flavour="numpy")
    out += "\n\n" + function_source("collision_coefficients_scalar", fargs, split,
                                     fdoc + "(Python floats)", flavour="math")
    # The same formulas for exact arithmetic (the low-dissipation series).
    out += "\n\n" + function_source("collision_coefficients_generic", args, coeffs,
                                     doc + "(any number type; ops supplies sqrt, rat, halfpow)",
                                     flavour="generic")
    # The same cooling rates in their small quantities, for the solver near
    # alpha = 1 and near equipartition (sonine.cooling_rates_small).
    small = sonine.cooling_rates_small()
    sargs = [m["theta_1"], m["theta_2"], m["mu_12"], s["mu_21"], m["x_1"], s["x_2"], m["s_11"], m["s_22"],
             s["e_11"], s["e_22"], s["e_12"], s["d_1"], s["d_2"]]
    sdoc = ("zeta_1*, zeta_2* and the total zeta* = sum_i x_i gamma_i zeta_i* (Eq. a7) in the\n"
            "    quantities that vanish at the elastic, equipartitioned state: e_ij = 1 - alpha_ij,\n"
            "    d_1 = 1 - 1/gamma, d_2 = 1 - gamma; mu_21 and x_2 are given, not formed as 1 - mu_12,\n"
            "    1 - x_1. No cancellation: full relative accuracy as alpha -> 1.\n    ")
    out += "\n\n" + function_source("cooling_rates_small", sargs, small, sdoc + "(NumPy)", flavour="numpy")
    out += "\n\n" + function_source("cooling_rates_small_scalar", sargs, small, sdoc + "(Python floats)",
                                     flavour="math")
    # Their derivatives along log gamma (the closures' Newton Jacobian): the
    # chain through theta_1, theta_2, d_1, d_2, whose derivatives are given.
    moved = [m["theta_1"], m["theta_2"], s["d_1"], s["d_2"]]
    along = [sp.Symbol("d" + str(v), real=True) for v in moved]
    dsmall = {"d" + k: sp.Add(*(d * sp.diff(small[k], v) for d, v in zip(along, moved))) for k in list(small)[:2]}
    ddoc = ("d zeta_1*, d zeta_2* along log gamma, from the derivatives dtheta_i, dd_i of theta_i\n"
            "    and d_i (the arguments of cooling_rates_small, then those). ")
    out += "\n\n" + function_source("cooling_rates_small_dlog_gamma", sargs + along, dsmall, ddoc + "(NumPy)",
                                     flavour="numpy")
    out += "\n\n" + function_source("cooling_rates_small_dlog_gamma_scalar", sargs + along, dsmall,
                                     ddoc + "(Python floats)", flavour="math")
    return out


@lru_cache(maxsize=None)
def render_series() -> str:
    """granf/_series.py: general closed forms of the order-0 series coefficients."""
    args = [series.mass_ratio_sym, sonine.MIXTURE_SYMBOLS["x_1"], sonine.MIXTURE_SYMBOLS["s_11"],
            sonine.MIXTURE_SYMBOLS["s_22"]]
    outputs = series.LEADING_NAMES
    doc = ("alpha_0, gamma_0, a_0 (Eq. c6), P^(1)_i,xy, P^(2)_i,yy, P^(2)_i,xx for mass ratio mu = m1/m2,\n"
           "    x_1 = n1/n, s_ii = sigma_ii/sigma_12 (Appendix C, derived), built step by step as\n"
           "    theory/series.py:leading_steps builds them. Returns (" + ", ".join(outputs) + ").\n    ")
    out = _header("theory/series.py",
                  "General closed forms of the leading low-dissipation coefficients (Appendix C),\n"
                  "derived in theory/series.py from the derived steady-state equations.",
                  "import numpy\n\n__all__ = [\"LEADING_NAMES\", \"leading_coefficients\"]\n")
    out += f"\nLEADING_NAMES = {tuple(outputs)!r}\n\n\n"
    out += steps_source("leading_coefficients", args, series.leading_steps(), outputs, doc, flavour="numpy")
    return out


def _pair_outputs(same: bool) -> dict[str, sp.Expr]:
    form = closures.tensor_structure(closures.FULL, same)
    return {f"{kind}_{closures.coefficient_name(t)}": form[kind][t] for kind in ("I2", "I4") for t in form[kind]}


@lru_cache(maxsize=None)
def render_closures() -> str:
    """granf/_closures.py: the pair coefficients and the steady-state
    residuals (with their Jacobians) of the closures beyond first Sonine."""
    cl = closures
    th_i, th_j, mu, al = cl.theta_i, cl.theta_j, cl.mu_ji, cl.alpha
    like, unlike = _pair_outputs(True), _pair_outputs(False)
    shear_names = [f"shear_{n.replace('-', '_')}{part}{suffix}" for n in cl.CLOSURES for part in ("", "_dlog_gamma")
                   for suffix in ("", "_scalar")]
    names = ["LIKE_NAMES", "UNLIKE_NAMES", "UNKNOWNS", "RESIDUALS", "pair_like", "pair_like_scalar", "pair_unlike",
             "pair_unlike_scalar", "pair_like_dtheta", "pair_like_dtheta_scalar", "pair_unlike_dtheta",
             "pair_unlike_dtheta_scalar", *shear_names, "cooling_a2", "cooling_a2_scalar"]
    out = _header("theory/closures.py",
                  f"Closures beyond first Sonine ({', '.join(cl.CLOSURES)}): the pair coefficients of\n"
                  "the collisional moments in their isotropic form and the steady-state residuals,\n"
                  "derived in theory/closures.py from the collision integrals.",
                  "import math\n\nimport numpy\n\n__all__ = [" + ", ".join(f'"{n}"' for n in names) + "]\n")
    out += f"\nLIKE_NAMES = {tuple(like)!r}\nUNLIKE_NAMES = {tuple(unlike)!r}\n"
    systems = {name: cl.shear_system(name) for name in cl.CLOSURES}
    out += "UNKNOWNS = " + repr({n: tuple(str(u) for u in cl.unknowns(n)) for n in cl.CLOSURES}) + "\n"
    out += "RESIDUALS = " + repr({n: tuple(systems[n]) for n in cl.CLOSURES}) + "\n\n\n"
    # Every closure function has a `math` twin: a single solve evaluates one
    # point per Newton step, and one point costs 1.4-1.8x less through the
    # twin than through NumPy (benchmarks/bench_scalar.py); curves take NumPy.
    for flavour, suffix in (("numpy", ""), ("math", "_scalar")):
        kind = "(NumPy, broadcasting)" if flavour == "numpy" else "(Python floats)"
        out += function_source("pair_like" + suffix, [th_i, al], like,
                               "Like pair (i, i): coefficients of I2 = sum b B(C_i, a2_i) and I4 (LIKE_NAMES).\n    "
                               + kind, flavour=flavour) + "\n\n"
        out += function_source("pair_unlike" + suffix, [th_i, th_j, mu, al], unlike,
                               "Unlike pair (i, j), mu_ji = m_j/(m_i + m_j): coefficients of I2 and I4 "
                               "(UNLIKE_NAMES).\n    " + kind, flavour=flavour) + "\n\n"
        out += function_source("pair_like_dtheta" + suffix, [th_i, al],
                               {f"d_{k}": sp.diff(v, th_i) for k, v in like.items()},
                               "d/d theta_i of pair_like's coefficients, in LIKE_NAMES' order.\n    " + kind,
                               flavour=flavour) + "\n\n"
        out += function_source("pair_unlike_dtheta" + suffix, [th_i, th_j, mu, al],
                               {**{f"di_{k}": sp.diff(v, th_i) for k, v in unlike.items()},
                                **{f"dj_{k}": sp.diff(v, th_j) for k, v in unlike.items()}},
                               "d/d theta_i, then d/d theta_j, of pair_unlike's coefficients, each in\n"
                               "    UNLIKE_NAMES' order. " + kind, flavour=flavour) + "\n\n"
    m, sm = sonine.MIXTURE_SYMBOLS, sonine.SMALL_SYMBOLS
    base = [m["theta_1"], m["theta_2"], m["x_1"], sm["x_2"], m["s_11"], m["s_22"], *cl.ZETA_SYMBOLS]
    coeffs = []
    for i in (1, 2):
        coeffs += list(cl.pair_coefficient_symbols(True, f"L{i}").values())
        coeffs += list(cl.pair_coefficient_symbols(False, f"X{i}").values())
    # log gamma moves theta_1, theta_2 (explicitly and through every pair
    # coefficient) and zeta_1, zeta_2: the solver gives their derivatives in
    # it (d-prefixed), and the chain rule is written out here, so the column
    # of the Jacobian in log gamma is exact like the others.
    along = [*(sp.Symbol("d" + str(v), real=True) for v in (m["theta_1"], m["theta_2"], *cl.ZETA_SYMBOLS))]
    dcoeffs = [sp.Symbol("d" + str(c), real=True) for c in coeffs]
    moved = [m["theta_1"], m["theta_2"], *cl.ZETA_SYMBOLS, *coeffs]
    for name, system in systems.items():
        unknowns = cl.unknowns(name)
        outputs = dict(system)
        for r_name, r in system.items():
            for u in unknowns:
                outputs[f"d{r_name}_d{u}"] = sp.diff(r, u)
        # a function of its own: the scan at fixed gamma needs only the rest
        column = {f"d{r_name}_dlog_gamma": sp.Add(*(d * sp.diff(r, v) for d, v in zip(along + dcoeffs, moved)))
                  for r_name, r in system.items()}
        fname = "shear_" + name.replace("-", "_")
        doc = (f"Residuals of the steady shear equations of {name} (RESIDUALS[{name!r}]) and their\n"
               f"    derivatives in UNKNOWNS[{name!r}], row by row; L1, X1 (L2, X2): species 1's (2's) like\n"
               "    and unlike pair coefficients, zeta_i the first-Sonine cooling rates. ")
        cdoc = (f"d/d log gamma of the residuals of {name} (RESIDUALS[{name!r}]): {fname}'s arguments,\n"
                "    then d<x>, the derivative in log gamma of theta_i, zeta_i and each pair coefficient. ")
        for flavour, suffix in (("numpy", ""), ("math", "_scalar")):
            kind = "(NumPy, broadcasting)" if flavour == "numpy" else "(Python floats)"
            out += function_source(fname + suffix, base + coeffs + list(unknowns), outputs, doc + kind,
                                   flavour=flavour) + "\n\n"
            out += function_source(fname + "_dlog_gamma" + suffix, base + coeffs + list(unknowns) + along + dcoeffs,
                                   column, cdoc + kind, flavour=flavour) + "\n\n"
    cool = cl.cooling_system()
    for flavour, suffix in (("numpy", ""), ("math", "_scalar")):
        kind = "(NumPy, broadcasting)" if flavour == "numpy" else "(Python floats)"
        out += function_source("cooling_a2" + suffix, base + coeffs, cool,
                               "Homogeneous cooling, quadratic-a2: zeta_i* = zeta_i + z_i1 a2_1 + z_i2 a2_2 and\n"
                               "    R_i4 = r_i0 + r_i1 a2_1 + r_i2 a2_2 (Q3, Q4). " + kind,
                               flavour=flavour) + ("\n\n" if suffix == "" else "")
    return out


@lru_cache(maxsize=None)
def horner_integrands() -> dict[str, sp.Expr]:
    """theory/gaussian_pairs.py's integrands in Horner's form in k, the form
    both the NumPy and the Fortran code get: it halves the operations (681 ->
    313 after common subexpressions)."""
    gp = gaussian_pairs
    return {key: sp.horner(sp.Poly(v, gp.K).as_expr(), wrt=gp.K) for key, v in gp.tilted_integrands().items()}


@lru_cache(maxsize=None)
def render_gaussian_pairs() -> str:
    """granf/_gaussian_pairs.py: the integrands E_u[P] of Eq. (G1), exact
    collision integrals of two anisotropic Gaussians."""
    gp = gaussian_pairs
    args = [gp.LAMBDA[a, b] for a, b in gp.LAMBDA_ENTRIES] + [gp.K]
    doc = ("E_u[P] of Eq. (G1) for h = " + ", ".join(gp.KEYS) + ": the tilted covariance's entries\n"
           "    L_ab of (V1, g) (Eq. G2; 0-2 V1, 3-5 g) and k = mu_ji (1 + alpha_ij). (NumPy, broadcasting)\n    ")
    out = _header("theory/gaussian_pairs.py",
                  "Integrands of the exact collision integrals of two anisotropic Gaussians\n"
                  "(Eqs. G1-G2), derived in theory/gaussian_pairs.py.",
                  "import numpy\n\n__all__ = [\"KEYS\", \"LAMBDA_ENTRIES\", \"COVARIANCE_DERIVATIVES\", "
                  "\"INTEGRAND_DERIVATIVES\", \"tilted_covariance\", \"tilted_integrands\",\n"
                  "           \"tilted_covariance_derivatives\", \"tilted_integrands_derivatives\"]\n")
    out += f"\nKEYS = {gp.KEYS!r}\nLAMBDA_ENTRIES = {gp.LAMBDA_ENTRIES!r}\n"
    # the (output, input) pairs the derivative functions return, in their order
    out += f"COVARIANCE_DERIVATIVES = {tuple(gp.tilted_covariance_derivatives())!r}\n"
    out += f"INTEGRAND_DERIVATIVES = {tuple(integrand_derivatives())!r}\n\n\n"
    out += function_source("tilted_covariance", [*gp.S1, *gp.SG, gp.U2], gp.tilted_covariance(),
                           "The entries L_ab of Lambda_u (Eq. G2) in the order of LAMBDA_ENTRIES, then\n"
                           "    det(I + 2u^2 Sg): S1 = (a_xx, a_yy, a_zz, a_xy), Sg = S1 + S2 likewise, u2 = 2u^2. (NumPy)\n    ",
                           flavour="numpy")
    out += "\n\n"
    horner = horner_integrands()
    out += function_source("tilted_integrands", args, horner, doc, flavour="numpy")
    out += "\n\n"
    out += function_source("tilted_covariance_derivatives", [*gp.S1, *gp.SG, gp.U2],
                           {f"d_{o}_{x}": e for (o, x), e in gp.tilted_covariance_derivatives().items()},
                           "tilted_covariance's nonzero partial derivatives, in COVARIANCE_DERIVATIVES'\n"
                           "    (output, input) order. (NumPy)\n    ", flavour="numpy")
    out += "\n\n"
    out += function_source("tilted_integrands_derivatives", args,
                           {f"d_{o}_{x}": e for (o, x), e in integrand_derivatives().items()},
                           "tilted_integrands' nonzero partial derivatives in the entries L_ab, in\n"
                           "    INTEGRAND_DERIVATIVES' (key, entry) order. (NumPy, broadcasting)\n    ", flavour="numpy")
    return out


@lru_cache(maxsize=None)
def integrand_derivatives() -> dict[tuple[str, str], sp.Expr]:
    """theory/gaussian_pairs.py's integrand derivatives nested in k,
    c_0 + k (c_1 + k (c_2 + ...)): as cheap to evaluate after common
    subexpressions as sympy's horner, which takes seconds more to form them."""
    gp = gaussian_pairs
    out = {}
    for key, v in gp.tilted_integrands_derivatives().items():
        coeffs = sp.Poly(v, gp.K).all_coeffs()         # highest power first
        nested = coeffs[0]
        for c in coeffs[1:]:
            nested = c + gp.K * nested
        out[key] = nested
    return out


def fortran_statements(outputs: dict[str, sp.Expr], target: str) -> tuple[list[str], list[str]]:
    """(declarations, statements) of Fortran computing `outputs` in order
    into target.format(n=1), target.format(n=2), ... with common
    subexpressions eliminated (the temporaries real(dp)); pi is granf_kinds'."""
    pi = sp.Symbol("pi")
    replacements, reduced = sp.cse([v.subs(sp.pi, pi) for v in outputs.values()], symbols=sp.numbered_symbols("t"),
                                   optimizations="basic", order="canonical")

    def assign(expr, lhs):
        return sp.fcode(expr, assign_to=lhs, standard=2008, source_format="free").splitlines()
    temps = [str(sym) for sym, _ in replacements]
    declarations = ["real(dp) :: " + ", ".join(temps[c:c + 16]) for c in range(0, len(temps), 16)]
    statements = [line for sym, expr in replacements for line in assign(expr, sym)]
    for n, expr in enumerate(reduced, start=1):
        statements += assign(expr, sp.Symbol(target.format(n=n)))
    return declarations, statements


@lru_cache(maxsize=None)
def render_pair_integrands_f90() -> str:
    """fortran/granf_pair_integrands.f90: the integrands of
    granf/_gaussian_pairs.py as a pure Fortran routine, for the compiled
    pair integrals of the scale-mixture closure (fortran/granf_gaussian_pairs.f90)."""
    gp = gaussian_pairs
    args = [gp.LAMBDA[a, b] for a, b in gp.LAMBDA_ENTRIES]
    horner = horner_integrands()
    declarations, statements = fortran_statements(horner, "h(i, {n})")
    names = ", ".join(str(a) for a in args)
    covariance = gp.tilted_covariance()
    cov_declarations, cov_statements = fortran_statements(covariance, "L(i, {n})")
    derivative_tables, derivative_routines = _pair_derivatives_f90(args)
    inputs = ", ".join(str(a) for a in (*gp.S1, *gp.SG))
    lines = [BANNER.format(source="theory/gaussian_pairs.py", version=sp.__version__).replace("#", "!", 1).rstrip(),
             "!> The tilted covariance Lambda_u of Eq. (G2) and the integrands E_u[P] of Eq. (G1),",
             "!> the exact collision integrals of two anisotropic Gaussians: granf/_gaussian_pairs.py's",
             "!> tilted_covariance and tilted_integrands, in Fortran.",
             "module granf_pair_integrands",
             "  use granf_kinds, only: dp, pi",
             "  implicit none",
             "  private",
             "  public :: tilted_covariance, tilted_integrands, n_keys, n_entries, tilted_covariance_derivatives, &",
             "            tilted_integrands_derivatives, n_covariance_derivatives, n_integrand_derivatives, &",
             "            covariance_output, covariance_input, integrand_key, integrand_entry",
             "",
             f"  integer, parameter :: n_keys = {len(gp.KEYS)}        ! h = " + ", ".join(gp.KEYS),
             f"  integer, parameter :: n_entries = {len(args)}    ! L_ab of Lambda_u (Eq. G2), in the order of L below",
             *derivative_tables,
             "",
             "contains",
             "",
             "  !> L(i, 1:n_entries) = (" + names + ") of Lambda_u and",
             "  !> L(i, n_entries + 1) = det(I + 2u^2 Sg) at nodes(i) = 2u^2, for S1 = s1 and Sg = sg",
             "  !> given by their entries (xx, yy, zz, xy).",
             "  pure subroutine tilted_covariance(n, s1, sg, nodes, L)",
             "    integer, intent(in) :: n",
             "    real(dp), intent(in) :: s1(4), sg(4), nodes(n)",
             "    real(dp), intent(out) :: L(n, n_entries + 1)",
             "    real(dp) :: " + inputs + ", " + str(gp.U2)]
    lines += ["    " + line for line in cov_declarations] + ["    integer :: i"]
    lines += [f"    {a} = s1({n})" for n, a in enumerate(gp.S1, start=1)]
    lines += [f"    {a} = sg({n})" for n, a in enumerate(gp.SG, start=1)]
    lines += ["    do i = 1, n", f"      {gp.U2} = nodes(i)"]
    lines += ["      " + line for line in cov_statements] + ["    end do", "  end subroutine tilted_covariance", ""]
    lines += ["  !> E_u[P_h] for h in (" + ", ".join(gp.KEYS) + ") at n points (the u-rule's nodes):",
              "  !> L(i, :) = (" + names + ")",
              "  !> (0-2 V1, 3-5 g), k = mu_ji (1 + alpha_ij). One loop over the points, so that",
              "  !> the compiler vectorises it.",
              "  pure subroutine tilted_integrands(n, L, k, h)",
              "    integer, intent(in) :: n",
              "    real(dp), intent(in) :: L(n, n_entries), k",
              "    real(dp), intent(out) :: h(n, n_keys)",
              "    real(dp) :: " + names]
    lines += ["    " + line for line in declarations] + ["    integer :: i", "    do i = 1, n"]
    lines += [f"      {a} = L(i, {n})" for n, a in enumerate(args, start=1)]
    lines += ["      " + line for line in statements] + ["    end do"]
    lines += ["  end subroutine tilted_integrands", ""]
    lines += derivative_routines
    lines += ["end module granf_pair_integrands", ""]
    return "\n".join(lines)


def _pair_derivatives_f90(entries) -> tuple[list[str], list[str]]:
    """The Fortran of tilted_covariance_derivatives and
    tilted_integrands_derivatives, with the tables that say which (output,
    input) each column is: the compiled chain rule of the pair integrals'
    Jacobian (fortran/granf_gaussian_pairs.f90)."""
    gp = gaussian_pairs
    cov = gp.tilted_covariance_derivatives()
    outputs = list(gp.tilted_covariance())
    inputs = [str(x) for x in gp.COVARIANCE_INPUTS]
    integ = integrand_derivatives()
    names = [str(a) for a in entries]

    def table(name, values):
        body = ", ".join(str(v) for v in values)
        wrapped = textwrap.wrap(body, 100)
        return [f"  integer, parameter :: {name}({len(values)}) = [ &"] + [
            f"    {w}{' &' if k < len(wrapped) - 1 else ' ]'}" for k, w in enumerate(wrapped)]
    cov_decl, cov_stmt = fortran_statements({f"d{k}": v for k, v in enumerate(cov.values())}, "D(i, {n})")
    int_decl, int_stmt = fortran_statements({f"d{k}": v for k, v in enumerate(integ.values())}, "dh(i, {n})")
    tables = [f"  !> The columns of tilted_covariance_derivatives: output (1-{len(outputs) - 1} the L of",
              f"  !> tilted_covariance, {len(outputs)} det) and input (1-4 s1, 5-8 sg, 9 the node 2u^2).",
              f"  integer, parameter :: n_covariance_derivatives = {len(cov)}"]
    tables += table("covariance_output", [outputs.index(o) + 1 for o, _ in cov])
    tables += table("covariance_input", [inputs.index(x) + 1 for _, x in cov])
    tables += ["  !> The columns of tilted_integrands_derivatives: key (1-5) and entry of L (1-13).",
               f"  integer, parameter :: n_integrand_derivatives = {len(integ)}"]
    tables += table("integrand_key", [gp.KEYS.index(key) + 1 for key, _ in integ])
    tables += table("integrand_entry", [names.index(e) + 1 for _, e in integ])
    lines = ["  !> D(i, c): the c-th nonzero partial derivative of tilted_covariance's outputs at nodes(i)",
              "  !> (covariance_output, covariance_input).",
              "  pure subroutine tilted_covariance_derivatives(n, s1, sg, nodes, D)",
              "    integer, intent(in) :: n",
              "    real(dp), intent(in) :: s1(4), sg(4), nodes(n)",
              "    real(dp), intent(out) :: D(n, n_covariance_derivatives)",
              "    real(dp) :: " + ", ".join(inputs)]
    lines += ["    " + line for line in cov_decl] + ["    integer :: i"]
    lines += [f"    {a} = s1({n})" for n, a in enumerate(gp.S1, start=1)]
    lines += [f"    {a} = sg({n})" for n, a in enumerate(gp.SG, start=1)]
    lines += ["    do i = 1, n", f"      {gp.U2} = nodes(i)"]
    lines += ["      " + line for line in cov_stmt] + ["    end do", "  end subroutine tilted_covariance_derivatives", ""]
    lines += ["  !> dh(i, c): the c-th nonzero partial derivative of tilted_integrands at the point L(i, :)",
              "  !> (integrand_key, integrand_entry).",
              "  pure subroutine tilted_integrands_derivatives(n, L, k, dh)",
              "    integer, intent(in) :: n",
              "    real(dp), intent(in) :: L(n, n_entries), k",
              "    real(dp), intent(out) :: dh(n, n_integrand_derivatives)",
              "    real(dp) :: " + ", ".join(names)]
    lines += ["    " + line for line in int_decl] + ["    integer :: i", "    do i = 1, n"]
    lines += [f"      {a} = L(i, {n})" for n, a in enumerate(entries, start=1)]
    lines += ["      " + line for line in int_stmt] + ["    end do", "  end subroutine tilted_integrands_derivatives", ""]
    return tables, lines


def _latex_sections():
    """(title, [(label, latex)]) for Appendices A, B and C."""
    like, unlike = sonine.species_coefficients(True), sonine.species_coefficients(False)
    tex = sp.latex
    a = [("pair (i,i), contribution to \\zeta_i^*", tex(like.zeta)),
         ("pair (i,j), contribution to \\zeta_i^*", tex(unlike.zeta))]
    b = [(f"pair (i,i), {n}_{{ii}}", tex(getattr(like, n))) for n in ("F", "G")]
    b += [(f"pair (i,j), {n}_{{ij}}", tex(getattr(unlike, n))) for n in ("F", "G", "H")]
    forms = series.leading_closed_forms()
    c = [(k, tex(forms[k])) for k in forms if k[:2] in ("F0", "G0", "H0", "A_", "B_") or k[:3] in ("dF2", "dG2", "dH2")]
    c += [("structure", r"\alpha_0=\frac{2}{3}\frac{B_1P^{(1)}_{2,xy}-B_2P^{(1)}_{1,xy}}{A_1B_2-A_2B_1},\quad "
                        r"\gamma_0=\frac{2}{3}\frac{A_2P^{(1)}_{1,xy}-A_1P^{(1)}_{2,xy}}{A_1B_2-A_2B_1},\quad "
                        r"P^{(1)}=-K_0^{-2}F_0,\quad P^{(2)}_{yy}=-K_0^{-1}(\delta K\,P^{(0)}_{yy}+\delta F)")]
    sol = series.exact_series(10, 1, 1, 1)
    ex = series.as_sympy(sol)
    per = []
    for k in range(2):
        per.append((f"k = {k}: alpha_{k}", tex(ex["alpha"][k])))
        per.append((f"k = {k}: gamma_{k}", tex(ex["gamma"][k])))
        for i in range(2):
            per.append((f"k = {k}: P_{{{i + 1},xy}}", tex(ex["P_xy"][i][k])))
    notes = {"A": "Eq. (a7), per collision pair; zeta_i^* is the sum over partners j. theta_i = 1/(gamma_i mu_ji), "
                  "M_ji the mixture mass fraction m_j/(m_1+m_2) (M_ij = 1 - M_ji), mu_ji the collision-rule one, "
                  "x_j the partner's "
                  "molar fraction, s_ij = sigma_ij/sigma_12.",
             "B": "Eqs. (b6)-(b11): A_kl^ij = F delta_kl + G P_i,kl* + H P_j,kl*, with C_i = P_i*/gamma_i - I.",
             "C": "Order-0 building blocks at alpha = 1 + alpha_0 a*^2, gamma = 1 + gamma_0 a*^2 (derived "
                  "counterparts of Eqs. c7-c13; mu = m1/m2), and how they combine.",
             "C per order": "Exact coefficients for mu = 10, delta = 1, w = 1 (the paper's Sec. VI mixture), "
                            "orders k = 0, 1: alpha = 1 + alpha_0 a*^2 + alpha_1 a*^4 + ..."}
    return [("Appendix A: cooling rates", notes["A"], a), ("Appendix B: collisional moments", notes["B"], b),
            ("Appendix C: low-dissipation series, general", notes["C"], c),
            ("Appendix C: low-dissipation series, per order", notes["C per order"], per)]


@lru_cache(maxsize=None)
def render_formulas_tex() -> str:
    lines = [BANNER.format(source="theory/sonine.py and theory/series.py", version=sp.__version__).replace("#", "%", 1),
             "% The paper's appendix formulas, regenerated from the derivation (granf derive).",
             r"\documentclass{article}", r"\usepackage{amsmath}", r"\allowdisplaybreaks", r"\begin{document}"]
    for title, note, rows in _latex_sections():
        lines += [f"\\section*{{{title}}}", note.replace("_", r"\_").replace("^", r"\^{}"), ""]
        for label, body in rows:
            lines += [f"% {label}", r"\begin{equation*}", body, r"\end{equation*}"]
    lines.append(r"\end{document}")
    return "\n".join(lines) + "\n"


@lru_cache(maxsize=None)
def render_formulas_md() -> str:
    lines = ["<!-- " + BANNER.format(source="theory/sonine.py and theory/series.py", version=sp.__version__)
             .strip().lstrip("# ") + " -->", "", "# Appendix formulas, regenerated from the derivation", "",
             "The same formulas as `formulas.tex`, written by `granf derive`.", ""]
    for title, note, rows in _latex_sections():
        lines += [f"## {title}", "", note, ""]
        for label, body in rows:
            lines += [f"**{label}**", "", "$$", body, "$$", ""]
    return "\n".join(lines)


def _md_banner(source: str) -> str:
    """The generated-file banner as a Markdown comment (its first line)."""
    return "<!-- " + BANNER.format(source=source, version=sp.__version__).strip().lstrip("# ") + " -->"


@lru_cache(maxsize=None)
def render_closures_md() -> str:
    """docs/formulas/closures.md: the closures' equations and their pair
    coefficients, from theory/closures.py."""
    cl = closures
    tex = sp.latex
    lines = [_md_banner("theory/closures.py"), "", "# Closures beyond first Sonine, regenerated from the derivation", "",
             "Written by `granf derive` from `theory/closures.py`; the module docstring gives the choices and "
             "the literature. Reduced units of the paper: velocities in $v_0$, $f_i$ normalised to one, "
             "$\\theta_i = 1/(\\gamma_i \\mu_{ji})$, $C_i = P_i^*/\\gamma_i - I$, $a^* = a/\\nu$.", "",
             "## The closures", ""]
    for c in cl.CLOSURES.values():
        lines += [f"- **{c.name}**: {c.doc}."]
    lines += ["", "Trial function of species $i$ (quadratic-a2; quadratic without the last term), "
              "$q = \\theta_i V\\cdot C_i\\cdot V$:", "", "$$",
              "f_i = f_{i,M}\\Big[1 + q + \\tfrac{1}{2}q^2 - \\theta_i V\\cdot C_i^2\\cdot V + "
              "\\tfrac{1}{4}\\mathrm{tr}\\,C_i^2 + a_{2,i} S_2(\\theta_i V^2)\\Big],\\qquad "
              "S_2(x) = " + tex(cl.sonine_s2(sp.Symbol("x"))), "$$", "",
              "Its moments (the streaming closure of Q2 is the last):", ""]
    for k, v in cl.moments_of_trial("quadratic-a2").items():
        lines += [f"**{k}**", "", "$$", tex(v), "$$", ""]
    lines += ["## The equations", "",
              "Steady simple shear, species $i$, with $M_i = \\langle VV\\rangle_i = (I + C_i)/(2\\theta_i)$:",
              "", "$$", "a^*(\\delta_{kx}M_{i,yl} + \\delta_{lx}M_{i,yk}) = \\pi^{-1/2}\\sum_j x_j s_{ij}^2 "
              "I_2^{ij,kl} \\quad (Q1), \\qquad 4a^*\\langle V^2V_xV_y\\rangle_i = \\pi^{-1/2}\\sum_j x_j "
              "s_{ij}^2 I_4^{ij} \\quad (Q2)", "$$", "",
              "Homogeneous cooling ($C_i = 0$; the second linearised in the $a_2$'s):", "", "$$",
              "-\\zeta^*\\langle V^2\\rangle_i = \\pi^{-1/2}\\sum_j x_j s_{ij}^2\\,\\mathrm{tr}\\,I_2^{ij} "
              "\\quad (Q3), \\qquad -2\\zeta^*\\langle V^4\\rangle_i = \\pi^{-1/2}\\sum_j x_j s_{ij}^2 "
              "I_4^{ij} \\quad (Q4)", "$$", "",
              "$I_2^{ij}$ and $I_4^{ij}$ are the pair integrals of the weak form (a3) with "
              "$h = V_kV_l$ and $h = V^4$. Their isotropic form, identified term by term and checked in every "
              "component (theory/closures.py:structure_residual):", "", "$$",
              "I_2^{ij} = \\sum_k b_k B_k,\\quad B_k \\in \\{I, C_i, C_j, C_i^2, C_j^2, C_iC_j + C_jC_i, "
              "I\\,\\mathrm{tr}C_i^2, I\\,\\mathrm{tr}C_j^2, I\\,\\mathrm{tr}C_iC_j, a_{2,i}I, a_{2,j}I, "
              "a_{2,i}C_i, a_{2,j}C_i, a_{2,i}C_j, a_{2,j}C_j\\}, \\qquad I_4^{ij} = \\sum_k d_k S_k", "$$", ""]
    for same, title in ((True, "like pair (i, i)"), (False, "unlike pair (i, j)")):
        form = cl.tensor_structure(cl.FULL, same)
        lines += [f"## Coefficients, {title}", "",
                  "$\\theta_i$, $\\theta_j$ the pair's widths, $\\mu_{ji} = m_j/(m_i + m_j)$, "
                  "$\\alpha_{ij}$ its restitution coefficient." if not same else
                  "One species on both particles: $\\mu = 1/2$.", ""]
        for kind in ("I2", "I4"):
            for term, value in form[kind].items():
                lines += [f"**{kind}: {term}**", "", "$$", tex(value), "$$", ""]
    return "\n".join(lines)


def render_scale_mixture_md() -> str:
    """docs/formulas/scale-mixture.md: the scale-mixture-a2 closure's trial
    function, equations and exact pair integrands, from theory/gaussian_pairs.py."""
    gp = gaussian_pairs
    tex = sp.latex
    lines = [_md_banner("theory/gaussian_pairs.py"), "", "# scale-mixture-a2: exact Gaussian pairs, regenerated from the derivation", "",
             "Written by `granf derive` from `theory/gaussian_pairs.py` (the derivation) and solved by "
             "`granf/theory/scale_mixture.py`; the choices and the measurements are in "
             "`docs/guide/closures.md`. Units as in [the closures' formulas](closures.md).", "",
             "## Trial function", "",
             "Species $i$ is a scale mixture of two anisotropic Gaussians with one anisotropy $C_i$, "
             "$M_i = (I + C_i)/(2\\theta_i)$: a share $w_i$ with covariance $(1 + e_a) M_i$, the rest "
             "with $(1 + e_b) M_i$. The two points are the Gauss quadrature of the inverse-gamma law for "
             "the temperature with mean 1 and variance $a_{2,i}$:", "", "$$",
             "e_{a,b} = \\tfrac{1}{2}\\big(r \\pm \\sqrt{r^2 + 4a_{2,i}}\\big),\\quad "
             "r = \\frac{4a_{2,i}}{1 - a_{2,i}},\\quad w_i = \\frac{-e_b}{\\sqrt{r^2 + 4a_{2,i}}},"
             "\\qquad \\langle V^4\\rangle_i = (1 + a_{2,i})\\,\\frac{15 + 2\\,\\mathrm{tr}\\,C_i^2}"
             "{4\\theta_i^2}", "$$", "",
             "For $a_{2,i} < 0$ the nodes are a complex-conjugate pair and the moments the analytic "
             "continuation (real). The equations are (Q1), (Q2) of [the closures](closures.md), with every "
             "pair integral summed over the four populations' pairs; in homogeneous cooling (Q3) and (Q4) "
             "not linearised.", "",
             "## The pair integrals, exact in the anisotropy", "",
             "For two Gaussians with covariances $S_1$, $S_2$, $S_g = S_1 + S_2$, and "
             "$k = \\mu_{ji}(1 + \\alpha_{ij})$:", "", "$$",
             "I[h] = \\frac{2}{\\sqrt{\\pi}}\\int_0^\\infty du\\,\\det(I + 2u^2S_g)^{-1/2}\\,"
             "E_u[P_h] \\quad (G1),\\qquad \\Lambda_u = \\begin{pmatrix}S_1 & S_1\\\\ S_1 & S_g"
             "\\end{pmatrix} - \\begin{pmatrix}S_1\\\\ S_g\\end{pmatrix} 2u^2(I + 2u^2S_g)^{-1}"
             "\\begin{pmatrix}S_1 & S_g\\end{pmatrix} \\quad (G2)", "$$", "",
             "$P_h = |g| \\int d\\sigma\\,\\Theta(\\sigma\\cdot g)(\\sigma\\cdot g)[h(V_1'') - h(V_1)]$ "
             "is a polynomial in $(V_1, g)$, and $E_u$ its mean over them jointly Gaussian with covariance "
             "$\\Lambda_u$ (indices 0-2: $V_1$, 3-5: $g$), by Isserlis' theorem:", ""]
    for key, value in gp.tilted_integrands().items():
        terms = len(sp.Add.make_args(value))
        lines += [f"**E_u[P] for h = {'V^4' if key == 'V4' else 'V_' + key[0] + ' V_' + key[1]}** ({terms} terms)",
                  "", "$$", tex(sp.collect(value, gp.K)), "$$", ""]
    return "\n".join(lines)


# Generated file (relative to the repository root) -> renderer.
GENERATORS: dict[str, Callable[[], str]] = {
    "granf/_sonine.py": render_sonine,
    "granf/_series.py": render_series,
    "granf/_closures.py": render_closures,
    "granf/_gaussian_pairs.py": render_gaussian_pairs,
    "fortran/granf_pair_integrands.f90": render_pair_integrands_f90,
    "docs/formulas/closures.md": render_closures_md,
    "docs/formulas/scale-mixture.md": render_scale_mixture_md,
    "docs/formulas/formulas.tex": render_formulas_tex,
    "docs/formulas/formulas.md": render_formulas_md,
}


# Files whose renderers share a cached derivation, derived in one process;
# the groups run side by side (one process a core).
GROUPS = (("granf/_closures.py", "docs/formulas/closures.md"),
          ("granf/_sonine.py", "granf/_series.py", "docs/formulas/formulas.tex", "docs/formulas/formulas.md"),
          ("granf/_gaussian_pairs.py", "fortran/granf_pair_integrands.f90", "docs/formulas/scale-mixture.md"))


def _render_group(rels: Sequence[str]) -> dict[str, str]:
    return {rel: GENERATORS[rel]() for rel in rels}


def generate(root: Path, only: Sequence[str] | None = None, progress: Callable[[str], None] | None = None,
             workers: int | None = None) -> list[Path]:
    """Write every generated file under `root`; returns the paths written.
    progress(rel) is called as each file's derivation starts. The groups of
    GROUPS are derived in `workers` processes (default: one a core, at most
    one a group); the files are the same whatever the number."""
    import os
    from concurrent.futures import ProcessPoolExecutor
    assert sorted(r for g in GROUPS for r in g) == sorted(GENERATORS), "GROUPS must hold every generated file"
    groups = [[r for r in g if not only or r in only] for g in GROUPS]
    groups = [g for g in groups if g]
    n = min(len(groups), workers or os.cpu_count() or 1)
    for g in groups:
        for rel in g:
            if progress is not None:
                progress(rel)
    if n <= 1:
        rendered = [_render_group(g) for g in groups]
    else:
        with ProcessPoolExecutor(max_workers=n) as pool:
            rendered = list(pool.map(_render_group, groups))
    written = []
    for texts in rendered:
        for rel, text in texts.items():
            path = root / rel
            path.parent.mkdir(parents=True, exist_ok=True)
            tmp = path.with_name(path.name + ".tmp")
            tmp.write_text(text, encoding="utf-8")
            tmp.replace(path)  # atomic: never a half-written module
            written.append(path)
    return written


GENERATED_PLACES = (("granf", "*.py"), ("fortran", "*.f90"), ("docs/formulas", "*"))
# The generated files' ledger: the hash of the derivation's sources and of each
# file it wrote, so a stale or hand-edited file is caught without re-deriving.
LOCK = "theory/generated.lock.json"


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def sources_hash(root: Path) -> str:
    """One hash over every derivation source (theory/*.py, by name)."""
    h = hashlib.sha256()
    for p in sorted((root / "theory").glob("*.py")):
        h.update(p.name.encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()


def lock_contents(root: Path) -> dict:
    """The ledger of the files generated under `root` from its theory/."""
    return {"sympy": sp.__version__, "sources": sources_hash(root),
            "files": {rel: _sha256((root / rel).read_bytes()) for rel in sorted(GENERATORS)}}


def write_lock(root: Path) -> Path:
    path = root / LOCK
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(lock_contents(root), indent=1) + "\n", encoding="utf-8")
    tmp.replace(path)
    return path


def check_lock(root: Path) -> list[str]:
    """Without re-deriving: the theory sources and every generated file are
    those the ledger recorded when `granf derive` last wrote them."""
    path = root / LOCK
    if not path.exists():
        return [f"{LOCK}: missing (run granf derive)"]
    recorded = json.loads(path.read_text(encoding="utf-8"))
    problems = []
    if recorded.get("sources") != sources_hash(root):
        problems.append("theory/: the derivation's sources changed since the generated files were written "
                        "(run granf derive)")
    files = recorded.get("files", {})
    for rel in sorted(set(GENERATORS) | set(files)):
        if rel not in GENERATORS:
            problems.append(f"{rel}: in {LOCK} but no generator writes it")
        elif rel not in files:
            problems.append(f"{rel}: not in {LOCK} (run granf derive)")
        elif not (root / rel).exists():
            problems.append(f"{rel}: missing (run granf derive)")
        elif _sha256((root / rel).read_bytes()) != files[rel]:
            problems.append(f"{rel}: differs from what granf derive wrote (edited by hand?)")
    for rel in sorted(generated_files(root) - set(GENERATORS)):
        problems.append(f"{rel}: carries the generated banner but no generator writes it")
    return problems


def generated_files(root: Path) -> set[str]:
    """Files in the generated places that carry the generated-file banner."""
    found = set()
    for folder, pattern in GENERATED_PLACES:
        base = root / folder
        if not base.is_dir():
            continue
        for p in base.rglob(pattern):
            if p.is_file():
                with p.open(encoding="utf-8") as fh:
                    if "generated from theory/" in fh.readline():
                        found.add(p.relative_to(root).as_posix())
    return found


def check(root: Path) -> list[str]:
    """Regenerate into a temporary directory; return the problems found."""
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        generate(Path(tmp))
        fresh = generated_files(Path(tmp))
        committed = generated_files(root)
        for rel in sorted(committed - fresh):
            problems.append(f"{rel}: carries the generated banner but no generator writes it")
        for rel in sorted(fresh):
            new = (Path(tmp) / rel).read_text(encoding="utf-8")
            old_path = root / rel
            if not old_path.exists():
                problems.append(f"{rel}: missing (run with --update)")
                continue
            old = old_path.read_text(encoding="utf-8")
            if old != new:
                diff = difflib.unified_diff(old.splitlines(), new.splitlines(), rel, rel + " (regenerated)", lineterm="", n=1)
                problems.append(f"{rel}: out of date\n" + "\n".join(list(diff)[:40]))
    if (root / "theory").is_dir():     # a source checkout: its ledger must agree too
        problems += [p for p in check_lock(root) if "generated banner" not in p]
    return problems


def source_root() -> Path:
    """The repository checkout this package was built from."""
    root = Path(__file__).resolve().parents[1]
    if not (root / "meson.build").exists() or not (root / "theory").is_dir():
        raise FileNotFoundError("regenerating needs a granf source checkout (theory/ and meson.build)")
    return root


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="granf-codegen", description=__doc__.splitlines()[0])
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--update", action="store_true", help="rewrite the committed generated files")
    mode.add_argument("--check", action="store_true", help="fail if a committed generated file is stale")
    args = parser.parse_args(argv)
    root = source_root()
    if args.update:
        for p in generate(root):
            print(f"wrote {p.relative_to(root)}")
        print(f"wrote {write_lock(root).relative_to(root)}")
        return 0
    problems = check(root)
    for p in problems:
        print(p, file=sys.stderr)
    print("generated files up to date" if not problems else f"{len(problems)} generated file(s) stale")
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main())
