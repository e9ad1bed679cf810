"""Every way granf answers, behind one entry point.

A method is one registered :class:`Method`: a name (the one the CLI uses),
the flows it supports, a one-line description, whether it is a theory or a
simulation, and ``solve(mixture, flow, **options) -> State``. The CLI's
method choices, ``granf compare``'s columns, the validity scene, ``granf
cost`` and the figures read this registry, so a method registered here
appears in all of them::

    import granf
    state = granf.solve(mixture, method="scale-mixture-a2", flow="shear")
    granf.methods.names()      # sonine, single-temperature, ..., dsmc

The built-in methods (:mod:`.builtin`) are registered on first use; their
solvers are imported only when called.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from ..errors import InputError
from ..mixture import Mixture
from ..state import State
from ..vocabulary import BEST_CLOSURE

__all__ = ["Method", "register", "unregister", "get", "names", "methods", "theories", "resolve", "solve"]

KINDS = ("theory", "simulation")


@dataclass(frozen=True)
class Method:
    """One way of answering. `solve(mixture, flow, **options)` returns a
    :class:`granf.state.State`; `label` is how figures and tables name it;
    `aliases` are other names the CLI accepts for it (best); `options`
    names the options it takes (a callable giving them, for a method that
    passes them on), None for the keyword parameters of `solve`."""

    name: str
    flows: tuple[str, ...]
    description: str
    solve: Callable[..., State] = field(repr=False)
    kind: str = "theory"
    label: str = ""
    aliases: tuple[str, ...] = ()
    options: tuple[str, ...] | Callable[[], tuple[str, ...]] | None = field(default=None, repr=False)

    def accepted_options(self) -> tuple[str, ...]:
        """The names of the options `solve` takes."""
        if callable(self.options):
            return tuple(self.options())
        if self.options is not None:
            return tuple(self.options)
        import inspect
        params = list(inspect.signature(self.solve).parameters.values())[2:]
        return tuple(p.name for p in params if p.kind in (p.KEYWORD_ONLY, p.POSITIONAL_OR_KEYWORD))

    def __post_init__(self):
        if self.kind not in KINDS:
            raise ValueError(f"a method's kind is one of {', '.join(KINDS)}, got {self.kind!r}")
        if not self.flows:
            raise ValueError(f"method {self.name!r} supports no flow")

    def supports(self, flow: str) -> bool:
        return flow in self.flows


_REGISTRY: dict[str, Method] = {}
_ALIASES: dict[str, str] = {}
_loaded = False


def _load_builtin() -> None:
    global _loaded
    if not _loaded:
        _loaded = True
        from . import builtin  # noqa: F401  (registers on import)


def register(method: Method) -> Method:
    """Add `method` (a name or alias already taken raises ValueError)."""
    _load_builtin()
    for n in (method.name, *method.aliases):
        if n in _REGISTRY or n in _ALIASES:
            raise ValueError(f"a method named {n!r} is registered already")
    _REGISTRY[method.name] = method
    for a in method.aliases:
        _ALIASES[a] = method.name
    return method


def unregister(name: str) -> None:
    """Remove a method registered under `name` (toys, in tests)."""
    method = _REGISTRY.pop(name)
    for a in method.aliases:
        _ALIASES.pop(a, None)


def methods(flow: str | None = None, kind: str | None = None) -> tuple[Method, ...]:
    """The registered methods in registration order, optionally only those
    of one kind or supporting one flow."""
    _load_builtin()
    return tuple(m for m in _REGISTRY.values()
                 if (flow is None or m.supports(flow)) and (kind is None or m.kind == kind))


def names(flow: str | None = None, kind: str | None = None) -> tuple[str, ...]:
    """The methods' names (the CLI's), in registration order."""
    return tuple(m.name for m in methods(flow, kind))


def theories(flow: str | None = None) -> tuple[Method, ...]:
    return methods(flow, "theory")


def resolve(name: str, what: str = "method") -> str:
    """The registered name `name` stands for (an alias resolved); an unknown
    name raises InputError naming `what` (a flag, a parameter)."""
    _load_builtin()
    if not isinstance(name, str):
        raise InputError(f"{what} must be a method's name (a string), got {type(name).__name__}")
    if name in _REGISTRY:
        return name
    if name in _ALIASES:
        return _ALIASES[name]
    choices = ", ".join([*_REGISTRY, *_ALIASES])
    raise InputError(f"{what}: {name!r} is not a method; the methods are {choices}")


def get(name: str, what: str = "method") -> Method:
    return _REGISTRY[resolve(name, what)]


def solve(mixture: Mixture, method: str | None = None, flow: str = "shear", **options) -> State:
    """The answer of `method` for `mixture` in `flow` ("shear" or "cooling"),
    as a State; a theory's carries its calibrated model errors
    (granf.accuracy.model_error). options are the method's own (DSMC:
    granf.dsmc.run's, or tolerance= and quantities= for a sized run).

    With no method and a tolerance (and quantities, default T_star in shear,
    gamma in cooling): the cheapest method whose error meets it on every
    quantity (granf.methods.choose; the Choice in details["choice"]). With
    neither: the best closure."""
    if not isinstance(mixture, Mixture):
        raise InputError(f"mixture must be a granf.Mixture, got {type(mixture).__name__}")
    if method is None:
        if options.get("tolerance") is None:
            if options.pop("quantities", None) is not None:
                raise InputError("quantities: only with tolerance (the quantities an answer is sized for)")
            options.pop("tolerance", None)
            method = BEST_CLOSURE
        else:
            from dataclasses import replace

            from .choose import choose
            if not isinstance(flow, str):
                raise InputError(f"flow must be shear or cooling, got {flow!r}")
            quantities = options.pop("quantities", None) or (("T_star",) if flow == "shear" else ("gamma",))
            choice = choose(mixture, flow, options.pop("tolerance"), quantities, **options)
            return replace(choice.state, details={**choice.state.details, "choice": choice})
    m = get(method)
    if not isinstance(flow, str) or not m.supports(flow):
        raise InputError(f"flow: method {m.name} answers {' and '.join(m.flows)} flow, not {flow!r}")
    unknown = [k for k in options if k not in m.accepted_options()]
    if unknown:
        takes = ", ".join(m.accepted_options()) or "none"
        raise InputError(f"method {m.name} takes no option {unknown[0]!r} (its options: {takes})")
    state = m.solve(mixture, flow, **options)
    return with_model_errors(state) if m.kind == "theory" else state


def with_model_errors(state: State, refs: dict | None = None) -> State:
    """A theory's State with its calibrated model errors
    (granf.accuracy.model_error): the best closure's and the reference
    closure's states at the same mixture give the indicator (`refs`: those
    already solved, by name; the others are solved here)."""
    from dataclasses import replace

    from ..accuracy.model_error import BEST, REFERENCE, estimate
    from ..state import Error
    refs = dict(refs or {})
    refs[state.method] = state
    for name in (BEST, REFERENCE):
        if name in refs:
            continue
        try:
            refs[name] = get(name).solve(state.mixture, state.flow) if name in _REGISTRY else None
        except InputError:
            refs[name] = None
    est = estimate(state, refs[BEST], refs[REFERENCE])
    errors = dict(state.errors)
    errors.update({k: Error(v, "model") for k, v in est.errors.items()})
    details = dict(state.details)
    if not est.calibrated:
        details["calibration"] = est.why
    return replace(state, errors=errors, calibrated=est.calibrated, details=details)
