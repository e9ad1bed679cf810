"""Code generation: SymPy expressions -> the NumPy/math modules granf runs.

Generated files are committed next to their users in ``granf/``; each opens
with a banner naming its source. ``python -m granf.derivation.codegen
--check`` (or ``granf derive --check``) regenerates into a temporary
directory and fails on any difference, file lists included; ``--update``
rewrites them.
"""

from __future__ import annotations

import argparse
import difflib
import sys
import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from . import sonine

__all__ = ["BANNER", "GENERATORS", "generate", "check", "function_source", "main"]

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


def function_source(name: str, args: Sequence[sp.Symbol], outputs: dict[str, sp.Expr],
                    doc: str, *, flavour: str) -> str:
    """One Python function returning `outputs` (in order) as a tuple, with
    common subexpressions eliminated. flavour: 'numpy' (broadcasting), 'math'
    (Python floats, for scalar hot paths) or 'generic' (exact types, through
    an extra `ops` argument; see GenericPrinter)."""
    settings = {"fully_qualified_modules": True, "inline": True, "standard": "python3"}
    printer = {"numpy": NumPyPrinter, "math": PythonCodePrinter, "generic": GenericPrinter}[flavour](settings)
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


def _header(source: str, doc: str, imports: str) -> str:
    return BANNER.format(source=source, version=sp.__version__) + f'"""{doc}"""\n\n{imports}\n'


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
                  "\"collision_coefficients_scalar\",\n           \"collision_coefficients_generic\", \"cooling_rates\", \"cooling_rates_scalar\"]\n")
    out += f"\nCOEFFICIENT_NAMES = {tuple(coeffs)!r}\n\n\n"
    out += function_source("collision_coefficients", args, coeffs, doc + "(NumPy, broadcasting)", flavour="numpy")
    out += "\n\n" + function_source("collision_coefficients_scalar", args, coeffs,
                                     doc + "(Python floats)", flavour="math")
    # The same formulas for exact arithmetic (the low-dissipation series).
    out += "\n\n" + function_source("collision_coefficients_generic", args, coeffs,
                                     doc + "(any number type; ops supplies sqrt, rat, halfpow)",
                                     flavour="generic")
    # The bracket search of the solver needs only the cooling rates (a7).
    zetas = {k: coeffs[k] for k in ("zeta_1", "zeta_2")}
    zdoc = "Reduced cooling rates zeta_1*, zeta_2* (Eq. a7) alone.\n    "
    out += "\n\n" + function_source("cooling_rates", args, zetas, zdoc + "(NumPy)", flavour="numpy")
    out += "\n\n" + function_source("cooling_rates_scalar", args, zetas, zdoc + "(Python floats)", flavour="math")
    return out


# Generated file (relative to the repository root) -> renderer.
GENERATORS: dict[str, Callable[[], str]] = {
    "granf/_sonine.py": render_sonine,
}


def generate(root: Path, only: Sequence[str] | None = None) -> list[Path]:
    """Write every generated file under `root`; returns the paths written."""
    written = []
    for rel, render in GENERATORS.items():
        if only and rel not in only:
            continue
        path = root / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        text = render()
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(text, encoding="utf-8")
        tmp.replace(path)  # atomic: never a half-written module
        written.append(path)
    return written


def generated_files(root: Path) -> set[str]:
    """Files under root/granf that carry the generated-file banner."""
    found = set()
    for p in (root / "granf").rglob("*.py"):
        with p.open(encoding="utf-8") as fh:
            if fh.readline().startswith("# generated from theory/"):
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
        return 0
    problems = check(root)
    for p in problems:
        print(p, file=sys.stderr)
    print("generated files up to date" if not problems else f"{len(problems)} generated file(s) stale")
    return 1 if problems else 0


if __name__ == "__main__":
    raise SystemExit(main())
