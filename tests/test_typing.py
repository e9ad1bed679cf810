"""py.typed means what it says: the package type-checks under mypy (its
configuration in pyproject.toml), and every function and method that the
public API exports (the __all__ of granf and of its subpackages) is
annotated, parameters and return."""

import importlib
import inspect
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PUBLIC = ("granf", "granf.theory", "granf.dsmc", "granf.series", "granf.scenes", "granf.accuracy",
          "granf.reference", "granf.mixture")


def _functions(obj, qual):
    if inspect.isfunction(obj):
        yield qual, obj
    elif inspect.isclass(obj) and obj.__module__.startswith("granf"):
        for k, v in vars(obj).items():
            if k.startswith("_"):
                continue
            v = v.__func__ if isinstance(v, (classmethod, staticmethod)) else v
            if inspect.isfunction(v):
                yield f"{qual}.{k}", v


def unannotated(functions) -> list[str]:
    out = []
    for qual, f in functions:
        sig = inspect.signature(f)
        params = [p for p in sig.parameters.values()
                  if p.name not in ("self", "cls") and p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]
        if sig.return_annotation is inspect.Signature.empty or any(p.annotation is p.empty for p in params):
            out.append(qual)
    return out


def public_functions():
    for name in PUBLIC:
        mod = importlib.import_module(name)
        for attr in mod.__all__:
            yield from _functions(getattr(mod, attr), f"{name}.{attr}")


def test_the_public_api_is_annotated():
    functions = list(public_functions())
    assert len(functions) > 80                  # the API is read, not an empty list
    assert unannotated(functions) == []


def test_the_annotation_check_sees_a_bare_parameter():
    def typed(x: int) -> int:
        return x

    def bare(x) -> int:
        return x

    def no_return(x: int):
        return x

    assert unannotated([("typed", typed), ("bare", bare), ("no_return", no_return)]) == ["bare", "no_return"]


@pytest.mark.slow
def test_the_package_type_checks(tmp_path):
    api = pytest.importorskip("mypy.api")
    out, err, status = api.run(["--config-file", str(ROOT / "pyproject.toml"), "--cache-dir", str(tmp_path),
                                str(ROOT / "granf")])
    assert status == 0, out + err
