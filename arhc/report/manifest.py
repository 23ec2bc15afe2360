"""The paper's Tables 1-6 and Figures 4-13: what each shows, the scenarios behind it, its caption.

This is the one list of the paper's products.  The pipeline's targets, input functions and
wildcard constraints (``workflow/rules/*.smk``), the headings of ``report/index.md``
(:mod:`arhc.report.markdown_report`), the captions of Snakemake's HTML report and the scenarios a table is
built from (:mod:`arhc.report.aggregate`) are derived from it.  It uses the standard library only, so
the workflow imports it while parsing without loading the numerical stack.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Literal, TypeVar, get_args

#: How a figure is made: ``"example"`` draws the bearings-only example (its data from rule ``bearings_only_example``), ``"trace"`` draws
#: traced runs of its scenario, ``"cost_compute"`` draws the aggregate of its scenario.
FigureKind = Literal["example", "trace", "cost_compute"]
FIGURE_KINDS: tuple[FigureKind, ...] = get_args(FigureKind)


@dataclass(frozen=True)
class Table:
    """One of the paper's tables.

    Attributes
    ----------
    id : str
        ``"table<N>"``, the stem of its output files.
    title : str
        What the table shows (without the ``"Table N."`` label).
    scenarios : tuple of str
        The scenarios whose aggregates it is built from.
    """

    id: str
    title: str
    scenarios: tuple[str, ...]

    @property
    def heading(self) -> str:
        """Label and title, e.g. ``"Table 2. Adaptive parameters, ..."``."""
        return f"Table {int(self.id.removeprefix('table'))}. {self.title}"


@dataclass(frozen=True)
class Figure:
    """One of the paper's figures.

    Attributes
    ----------
    id : str
        ``"fig<NN>"``, the stem of its PNG (and of its module in :mod:`arhc.report.figures` unless
        ``kind`` is ``"cost_compute"``, which share :mod:`arhc.report.figures.cost_compute`).
    kind : {"example", "trace", "cost_compute"}
        How it is made (see :data:`FigureKind`).
    scenario : str or None
        The scenario it draws; ``None`` for the bearings-only example, which runs no scenario.
    title : str
        What it shows (without the ``"Figure N."`` label); a cost-vs-compute figure also
        carries it in the image.
    caption : str
        The text under it in the reports.
    """

    id: str
    kind: FigureKind
    scenario: str | None
    title: str
    caption: str

    def __post_init__(self) -> None:
        if self.kind not in FIGURE_KINDS:
            raise ValueError(f"{self.id}: kind {self.kind!r} is not one of {FIGURE_KINDS}")
        if (self.scenario is None) != (self.kind == "example"):
            raise ValueError(f"{self.id}: a {self.kind!r} figure {'has no' if self.kind == 'example' else 'needs a'} scenario")

    @property
    def heading(self) -> str:
        """Label and title, e.g. ``"Figure 6. Navigation with fixed-radius obstacles (nav-fixed)"``."""
        return f"Figure {int(self.id.removeprefix('fig'))}. {self.title}"


Product = TypeVar("Product", Table, Figure)


def _by_id(*products: Product) -> Mapping[str, Product]:
    """Read-only mapping id -> product, in the paper's order."""
    return MappingProxyType({product.id: product for product in products})


TABLES: Mapping[str, Table] = _by_id(
    Table("table1", "Weights of the ARHC objective, navigation with control and navigation costs only", ("nav-fixed",)),
    Table(
        "table2",
        "Adaptive parameters, final trajectory cost and compute per leg, navigation with fixed-radius obstacles (nav-fixed)",
        ("nav-fixed",),
    ),
    Table("table3", "Weights of the ARHC objective, navigation with information cost", ("nav-info",)),
    Table(
        "table4",
        "Navigation plus control cost with (nav-info) and without (nav-mahalanobis) information cost",
        ("nav-info", "nav-mahalanobis"),
    ),
    Table("table5", "Weights of the ARHC objective, exploration", ("exploration",)),
    Table("table6", "Target prosecution: closest approach (CAP) and trace of the final target covariance", ("intercept",)),
)

# Figures 6-8 differ only by their scenario.
_COST_COMPUTE_CAPTION = (
    "Final trajectory cost (dimensionless) versus the planner's work per leg, counted in "
    "stage-evaluations (cost-function evaluations times the plan's stages; a count, the same on "
    "every machine, where CPU seconds are not; the tables give the CPU seconds; ticks in thousands, k, "
    "and millions, M), per horizon setting, outbound (left) and return (right) legs: filled marker = "
    "mean over seeds, error bars = 95 % bootstrap confidence interval of the mean on both axes, open "
    "marker of the same colour and shape = median over seeds.  Each panel's title gives its reading "
    "and its n."
)

FIGURES: Mapping[str, Figure] = _by_id(
    Figure(
        "fig04",
        "example",
        None,
        "Information, its velocity and acceleration in the bearings-only example",
        "Information (D-, A- and E-optimality, eqs. 29-31), information velocity and acceleration "
        "versus time in the bearings-only tracking example (two UAVs at 10 m/s, static target at "
        "(500, 500) m, 360 degree field of view), for UAV 1 alone and for both UAVs; open circles "
        "mark the closest approach point.",
    ),
    Figure(
        "fig05",
        "trace",
        "nav-fixed",
        "Snapshots of one navigation run (fixed-radius obstacles)",
        "Six snapshots: true trees (grey), estimated trees with 3-sigma ellipses, flown and estimated "
        "paths, current plan and camera field of view; each title gives the horizon T_h of the last "
        "re-plan.  The strip below draws every re-plan's horizon (return leg shaded; dashed: the "
        "snapshots) and counts per leg the re-plans a newly seen tree forces to the shortest horizon.  "
        "With Adapt1's w3 = -0.1 the horizon is the longest, w2 r_sense/u = 1.0 x 50 m / 10 m/s = 5.0 s, "
        "except at those re-plans (w1 r_sense/u = 1.5 s): eq. 35 would need the trees' uncertainty to "
        "fall by 1 m/s to shorten it by 0.05 s.  So most snapshots show 5.0 s, and the paper's short "
        "outbound and long return horizon shows only as more re-plans at a new tree outbound than on "
        "the return leg (the strip's title).",
    ),
    Figure("fig06", "cost_compute", "nav-fixed", "Navigation with fixed-radius obstacles (nav-fixed)", _COST_COMPUTE_CAPTION),
    Figure(
        "fig07",
        "cost_compute",
        "nav-mahalanobis",
        "Navigation with variable-size (Mahalanobis) obstacles (nav-mahalanobis)",
        _COST_COMPUTE_CAPTION,
    ),
    Figure(
        "fig08",
        "cost_compute",
        "nav-info",
        "Navigation with information cost, Mahalanobis obstacles (nav-info)",
        _COST_COMPUTE_CAPTION
        + "  It looks like Fig. 7: nav-info is nav-mahalanobis with the information cost added, and "
        "under the default first-sight range prior that cost is orders of magnitude below the "
        "navigation cost, so it changes few plans.  The figure's title gives, per row, how far the "
        "legs are from the same seeds' legs without it (Fig. 7): the median relative difference of "
        "the final cost and the share of legs with the same planner work.",
    ),
    Figure(
        "fig09",
        "trace",
        "exploration",
        "Snapshots of one exploration run",
        "Prior and current tree estimates with 3-sigma ellipses, true trees, flown path and camera "
        "field of view.",
    ),
    Figure(
        "fig10",
        "trace",
        "exploration",
        "Information cost versus time in one exploration run",
        "Drawn with the mean landmark position error for comparison: the paper notes the cost is not "
        "monotone although the error decreases.",
    ),
    Figure(
        "fig11",
        "trace",
        "intercept",
        "Intercept paths of Case1-Case4",
        "Flown paths of the target intercept for Case1-Case4 (increasing navigation weight), with "
        "the true target and each case's closest approach point; the inset zooms on the target. "
        "Cases 2-4 nearly coincide: with the paper's weights the information cost per stage "
        "(at most W_info0 times the smallest eigenvalue of P_rel) is orders of magnitude below the "
        "navigation cost once the target has been seen, so every W_nav0 > 0 flies at the target.",
    ),
    Figure(
        "fig12",
        "trace",
        "standoff",
        "Snapshots of the cooperative standoff run",
        "Four snapshots, each of the same size and scale: paths of both aircraft (triangle: now) and "
        "of the moving target (square: now), the cameras' fields of view (wedges), the standoff "
        "circle (dotted) and the target's 3-sigma position ellipse (smaller than the square once the "
        "target is tracked); positions in metres.",
    ),
    Figure(
        "fig13",
        "trace",
        "standoff",
        "Information cost and planning horizon versus time in the cooperative standoff run",
        "Information cost (top, logarithmic) and planning horizon (bottom) of the traced run; shaded: "
        "the target is in neither camera's view.  Dots: the horizon of every re-plan, triangles those "
        "at the shortest horizon, w1 r_sense/u = 0.5333 x 100 m / 20 m/s = 2.7 s (2.5 s in 0.5 s "
        "stages); the line: the horizon in force.  The horizon falls to the shortest at the re-plans "
        "that the target's coming into a camera's view triggers (Sec. IV's trigger (a); the title "
        "counts them) and otherwise stays near the longest, w2 r_sense/u = 13.3 s: the "
        "information-velocity term shortens it by a few seconds only while the initial uncertainty "
        "falls, and not while the target is out of view (its uncertainty grows too slowly there).  "
        "So the paper's short start and long steady state show, and its horizon shrinking when the "
        "target leaves the views shows as a short re-plan when it comes back.",
    ),
)


def figures_of_kind(kind: FigureKind) -> dict[str, Figure]:
    """The figures made in one way, by id, in the paper's order."""
    return {name: figure for name, figure in FIGURES.items() if figure.kind == kind}
