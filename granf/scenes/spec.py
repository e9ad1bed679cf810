"""A validated scene as typed, frozen values: what the planner, the runner,
the figures and the CLI read (granf.scenes.schema validates the TOML and
builds these; the defaults are granf/scenes/defaults.toml).

Every field is a key of the scene file with the same name; sweeps are
tuples of floats, lists are tuples, an optional table is None when absent.
"""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["Mark", "MixtureSweep", "Observe", "TheoryMethod", "SeriesMethod", "DSMCMethod", "Methods", "Panel", "Figure",
           "Output", "SceneSpec"]


@dataclass(frozen=True)
class MixtureSweep:
    """[mixture]: each swept parameter's values (a fixed one is one value)."""

    values: dict[str, tuple[float, ...]]
    zip: bool = False


@dataclass(frozen=True)
class Observe:
    """[observe]: the quantities (the vocabulary's names, species.<field>),
    the per-sample series of a DSMC run, and the velocity distribution."""

    quantities: tuple[str, ...]
    time_series: tuple[str, ...] = ()
    distribution: bool = False


@dataclass(frozen=True)
class TheoryMethod:
    """[methods.theory]: the approximations of first Sonine; same_a_star:
    every one at the two-temperature steady a* (the paper's Discussion);
    closures: the closures drawn (sonine: the approximations; quadratic,
    quadratic-a2, quadratic-a2-strict, scale-mixture-a2: granf.theory.closures,
    two-temperature; best resolved)."""

    approximations: tuple[str, ...]
    same_a_star: bool = False
    closures: tuple[str, ...] = ("sonine",)


@dataclass(frozen=True)
class SeriesMethod:
    """[methods.series]: the order of the low-dissipation series, and its
    Pade resummation."""

    order: int
    pade: bool = False


@dataclass(frozen=True)
class DSMCMethod:
    """[methods.dsmc]: how each DSMC point runs. collision_step None: the
    flow's default; threads 0: all cores; tolerance 0: off, else the runs
    are sized to it. sweeps: DSMC points that replace the mixture's.
    seed_per_task: each task's streams from the scene's seed and the task
    (unchanged when points are added); false: every task runs with `seed`
    itself, the seed `granf dsmc --seed` means (granf compare)."""

    particles: int
    replicas: int
    seed: int
    measure_time: float
    initial_temperature: tuple[float, ...]
    collision_step: float | None = None
    threads: int = 0
    allow_coarse: bool = False
    tolerance: float = 0.0
    sweeps: dict[str, tuple[float, ...]] = field(default_factory=dict)
    seed_per_task: bool = True
    start: str = "closure"


@dataclass(frozen=True)
class Methods:
    """[methods.*]: the methods asked for (None: not asked)."""

    theory: TheoryMethod | None = None
    series: SeriesMethod | None = None
    dsmc: DSMCMethod | None = None

    def names(self) -> tuple[str, ...]:
        return tuple(n for n in ("theory", "series", "dsmc") if getattr(self, n) is not None)


@dataclass(frozen=True)
class Mark:
    """A value printed elsewhere (the paper's text), drawn as a cross on a panel."""

    x: float
    value: float
    label: str


@dataclass(frozen=True)
class Panel:
    y: str
    log_y: bool = False
    marks: tuple[Mark, ...] = ()


@dataclass(frozen=True)
class Figure:
    """[output.figure]: x is one of schema.FIGURE_X. kind "curves": the
    panels against x; "validity": every theory's relative error against the
    DSMC point of the same mixture (granf.scenes.validity; x and panels unused)."""

    x: str
    panels: tuple[Panel, ...]
    format: str = "svg"
    log_x: bool = False
    title: str = ""
    caption: str = ""
    kind: str = "curves"
    styles: tuple[str, ...] = ()    # per curve, in the sweep's order: line style then marker ("-o", "--^")


@dataclass(frozen=True)
class Output:
    folder: str
    table: bool = True
    figure: Figure | None = None


@dataclass(frozen=True)
class SceneSpec:
    """A whole validated scene."""

    description: str
    mixture: MixtureSweep
    flow: str
    observe: Observe
    methods: Methods
    output: Output
