"""The layout of granf/ as the design fixes it, read from the source (every
import statement, at module level or inside a function): imports run one
way (no cycle between granf's modules) and a name another module needs is
public (no underscore name imported or reached across modules)."""

import ast
import json
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1] / "granf"
# Private *modules* are imported by name (the extension and the generated
# code: granf._kernel, granf._theory_kernel, granf._sonine, granf._series); their names are not.
PRIVATE_MODULES = {"granf._kernel", "granf._theory_kernel", "granf._sonine", "granf._series", "granf.__main__"}


def _module_name(path: Path) -> str:
    rel = path.relative_to(ROOT.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES = {_module_name(p): p for p in ROOT.rglob("*.py") if "derivation" not in p.parts}


def _resolve(module: str, is_package: bool, node: ast.ImportFrom) -> str:
    if node.level == 0:
        return node.module or ""
    base = module.split(".")
    if not is_package:
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _imports(name: str):
    """(imported module, imported names) for every import in module `name`."""
    path = MODULES[name]
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, ()
        elif isinstance(node, ast.ImportFrom):
            target = _resolve(name, path.name == "__init__.py", node)
            for a in node.names:
                sub = f"{target}.{a.name}"
                if sub in MODULES or sub in PRIVATE_MODULES:
                    yield sub, ()                 # `from . import module`
                else:
                    yield target, (a.name,)


def _graph():
    graph = {m: set() for m in MODULES}
    for m in MODULES:
        for target, _ in _imports(m):
            # importing granf.a.b runs granf.a's __init__ too; the edge that matters is to the module itself
            if target in MODULES and target != m and not m.startswith(target + "."):
                graph[m].add(target)
    return graph


def _cycles(graph):
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_source_tree_is_read():
    assert {"granf.dsmc.state", "granf.series.solve", "granf.cli"} <= MODULES.keys()


def test_no_import_cycle_in_granf():
    """A package's __init__ may re-export its modules; no other module may
    import, directly or through others, a module that imports it back."""
    graph = _graph()
    for m in graph:            # __init__ re-exports are the package's face, not a dependency of its rooms
        graph[m] = {t for t in graph[m] if not (t in MODULES and MODULES[t].name == "__init__.py"
                                                and m.startswith(t + "."))}
    assert _cycles(graph) == []


def test_no_underscore_name_crosses_a_module_boundary():
    crossing = []
    for m in MODULES:
        for target, names in _imports(m):
            if not target.startswith("granf") or target == m:
                continue
            for n in names:
                if n.startswith("_") and not n.startswith("__"):
                    crossing.append(f"{m} imports {target}.{n}")
    assert crossing == []


def test_the_checks_see_what_they_guard():
    """The two checks above see a planted defect (a cycle, a private name)."""
    fake = {"granf.a": {"granf.b"}, "granf.b": {"granf.c"}, "granf.c": {"granf.a"}, "granf.d": {"granf.a"}}
    assert _cycles(fake) == [["granf.a", "granf.b", "granf.c"]]
    tree = ast.parse("from .b import _hidden, shown")
    node = tree.body[0]
    assert _resolve("granf.x.a", False, node) == "granf.x.b"
    assert [a.name for a in node.names if a.name.startswith("_")] == ["_hidden"]


def _json_writers(tree: ast.AST) -> list[int]:
    """Lines calling json.dump or json.dumps."""
    return [n.lineno for n in ast.walk(tree) if isinstance(n, ast.Call) and isinstance(n.func, ast.Attribute)
            and n.func.attr in ("dump", "dumps") and isinstance(n.func.value, ast.Name) and n.func.value.id == "json"]


def test_json_is_written_by_granf_jsonio_alone():
    """The class of "--json writes NaN tokens": one writer, strict (a
    non-finite float is null), and no module writing JSON another way."""
    elsewhere = {m: lines for m, path in MODULES.items() if m != "granf.jsonio"
                 for lines in [_json_writers(ast.parse(path.read_text()))] if lines}
    assert elsewhere == {}
    assert _json_writers(ast.parse("import json\njson.dumps({})\n")) == [2]      # the check sees one
    from granf.jsonio import dumps
    assert json.loads(dumps({"x": float("nan"), "y": [np.float64("inf"), np.int64(3)]})) == {"x": None, "y": [None, 3]}


# --- comments say why, not when --------------------------------------------------------------

import re  # noqa: E402

_REPO = ROOT.parent
_HISTORY = [re.compile(p) for p in (r"\b20\d\d-\d\d-\d\d\b", r"\bissues? ?#?\d+", r"\(was\b", r"\bwas \d")]
# A measured time in the code's own words (benchmarks/ print theirs, with the command, when run).
_TIMING = re.compile(r"\b\d+(\.\d+)? ?(ms|us|µs|ns)\b|~\d+(\.\d+)? ?s\b|\babout \d+(\.\d+)? ?s\b|\d+ s here\b")


def _comment_text(path: Path) -> list[tuple[int, str]]:
    """The comments and docstrings of a Python or Fortran file, by line."""
    if path.suffix == ".f90":
        return [(n, line.split("!", 1)[1]) for n, line in enumerate(path.read_text().splitlines(), 1) if "!" in line]
    import io
    import tokenize
    out = []
    for tok in tokenize.generate_tokens(io.StringIO(path.read_text()).readline):
        if tok.type == tokenize.COMMENT or (tok.type == tokenize.STRING and tok.string.lstrip("rbuf").startswith(('"""', "'''"))):
            out += [(tok.start[0] + k, line) for k, line in enumerate(tok.string.splitlines())]
    return out


def _sources(*folders: str) -> list[Path]:
    generated = set(json.loads((_REPO / "theory" / "generated.lock.json").read_text())["files"])
    return [p for f in folders for p in sorted((_REPO / f).rglob("*")) if p.suffix in (".py", ".f90")
            and p.relative_to(_REPO).as_posix() not in generated]


def test_comments_carry_no_dates_issue_numbers_or_history():
    found = [f"{p.relative_to(_REPO)}:{n}: {text.strip()}" for p in _sources("granf", "theory", "fortran", "benchmarks")
             for n, text in _comment_text(p) if any(r.search(text) for r in _HISTORY)]
    assert found == [], "\n".join(found)


def test_comments_carry_no_timings():
    found = [f"{p.relative_to(_REPO)}:{n}: {text.strip()}" for p in _sources("granf", "theory", "fortran")
             for n, text in _comment_text(p) if _TIMING.search(text)]
    assert found == [], "\n".join(found)


def _fortran_procedures(text: str):
    """(name, dummy arguments) of every subroutine and function, continuation lines joined."""
    import re
    joined = re.sub(r"&[ \t]*(!.*)?\n[ \t]*&?", " ", text)
    for m in re.finditer(r"^[ \t]*(?:(?:pure|elemental|recursive|impure)[ \t]+)*(subroutine|function)[ \t]+(\w+)"
                         r"[ \t]*\(([^)]*)\)", joined, flags=re.M | re.I):
        yield m.group(2), [a.strip() for a in m.group(3).split(",") if a.strip()]


def test_no_fortran_procedure_takes_more_than_ten_arguments():
    """The kernel's and the theory's entry points take derived types or
    grouped arrays (stdlib's style), never long argument lists."""
    sources = sorted((_REPO / "fortran").glob("*.f90")) + sorted((_REPO / "tests" / "fortran").glob("*.f90"))
    seen = {name: args for p in sources for name, args in _fortran_procedures(p.read_text())}
    assert "dsmc_advance" in seen and "advance_replica" in seen and len(seen) > 20     # the parser sees them
    long = {name: len(args) for name, args in seen.items() if len(args) > 10}
    assert long == {}
