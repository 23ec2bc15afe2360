"""The catalogue of the paper's claims (Sec. III-VI): each quote, its source and the comparison that tests it.

It changes whenever the paper is re-read; the engine (:mod:`.engine`) and the comparisons
(:mod:`.comparisons`) do not.
"""

from __future__ import annotations

from arhc.report.statistics import COMPUTE_MEASURES

from .comparisons import (
    CrossScenario,
    Fig4Cooperative,
    Fig4NeverFalls,
    Fig4VelocityFalls,
    LegEffectRatio,
    Order,
    PairedLess,
    PeakAtCap,
    SkewGap,
    Threshold,
    TraceChange,
    TraceLateVsEarly,
    TraceMonotone,
    TraceNegative,
    TraceOrder,
)
from .engine import ANY, Claim
from .trace_metrics import aircraft_error, horizon_change_out_of_view, relative_error, target_error, total_turn_rad

NAV_LEGS = ("there", "back")
FIXED = ("Short", "Long")
ADAPTIVE = ("Adapt0", "Adapt1", "Adapt2", "Adapt3")
NAVIGATION = ("nav-fixed", "nav-mahalanobis", "nav-info")
FOREST_SETTINGS = (*FIXED, *ADAPTIVE)
INTERCEPT_CASES = ("Case1", "Case2", "Case3", "Case4")
CRITERIA = ("D", "A", "E")


def _between(scenario: str, metric: str = "comp_s") -> Order:
    return Order(scenario, metric, NAV_LEGS, tuple(p for a in ADAPTIVE for p in (("Short", a), (a, "Long"))))


_BETWEEN_QUOTES = {  # scenario -> (quote, source)
    "nav-fixed": (
        ("As expected, the short planning horizon uses the least amount of total processing, the long horizon uses the "
         "most, and the adaptive approach falls between the two."),
        "Sec. V.A.1, Fig. 6",
    ),
    "nav-mahalanobis": ("The computational times vary as expected across the different planning horizons", "Sec. V.A.2, Fig. 7"),
    "nav-info": (
        ("Like the previous two cases, the computational effort using the adaptive control horizon falls between the "
         "short and long horizons."),
        "Sec. V.A.3, Fig. 8",
    ),
}  # fmt: skip
_COOPERATIVE_QUOTE = (
    "Likewise, for a given optimality criterion information is gained at a faster rate for cooperative estimation "
    "compared to the single-vehicle case."
)
_NOT_ALWAYS_BETTER = tuple(p for a in ADAPTIVE for p in (("Short", a), ("Long", a)))  # fixed cost < adaptive cost

#: The claims of the paper, in the order of the text.
CLAIMS: tuple[Claim, ...] = (
    Claim(
        "information-never-decreases",
        "Fig. 4: the D, A and E information of the single-UAV and cooperative cases never decreases.",
        "As expected, information increases throughout the simulation (i.e. the information velocity is always positive)",
        "Sec. III, Fig. 4",
        Fig4NeverFalls(CRITERIA),
        identity="static target, Q = 0: eq. 23 adds a positive semi-definite bearing term each step, and det, trace and "
        "lambda_min never decrease when one is added",
    ),
    Claim(
        "cooperative-faster/A",
        "Fig. 4: the cooperative A-optimality velocity is at least the single-UAV one at every time.",
        _COOPERATIVE_QUOTE,
        "Sec. III, Fig. 4",
        Fig4Cooperative(("A",)),
        identity="the A-velocity is the sum over UAVs of 1/(r^2 sigma^2): the second UAV only adds to it",
    ),
    Claim(
        "cooperative-faster/D",
        "Fig. 4: the cooperative D-optimality velocity is at least the single-UAV one at every time.",
        _COOPERATIVE_QUOTE,
        "Sec. III, Fig. 4",
        Fig4Cooperative(("D",)),
        identity="in 2-D a bearing term b b' raises det(I) by b' adj(I) b, and adj(I) = trace(I) 1 - I grows with I: "
        "more information (a second UAV) never slows it",
    ),
    Claim(
        "cooperative-faster/E",
        "Fig. 4: the cooperative E-optimality velocity is at least the single-UAV one at every time.",
        _COOPERATIVE_QUOTE,
        "Sec. III, Fig. 4",
        Fig4Cooperative(("E",)),
    ),
    Claim(
        "information-rates-peak-at-cap",
        "Fig. 4: the D, A and E information velocity and acceleration of both cases peak within "
        "[-peak_tolerance_s, +peak_just_past_s] of the closest approach time.",
        "In every case the information velocity and acceleration peak when the vehicles are at or just past the closest approach point",
        "Sec. III, Fig. 4",
        PeakAtCap(CRITERIA, ("velocity", "acceleration"), after="peak_just_past_s"),
    ),
    Claim(
        "information-velocity-falls",
        "Fig. 4: the D, A and E information velocity of both cases ends (150 s) below its peak; "
        "'flattens' has no measure in the paper and is not tested beyond this.",
        "In all cases the information velocity decreases after some point and the information metric flattens.",
        "Sec. III, Fig. 4",
        Fig4VelocityFalls(CRITERIA),
    ),
    Claim(
        "a-optimality-peaks-at-cap",
        "Fig. 4: the A-optimality information velocity peaks within peak_tolerance_s of the closest approach time.",
        "the A-optimality criterion is intuitively the most appealing, since information velocity peaks at CAP",
        "Sec. III, Fig. 4",
        PeakAtCap(("A",)),
        identity="the A-velocity is the sum over UAVs of 1/(r^2 sigma^2): it peaks at minimum range, whatever the prior",
    ),
    *(
        Claim(
            f"compute-between-short-and-long/{scenario}{suffix}",
            f"{scenario}: the compute of each adaptive setting falls between Short and Long, on both legs; compute "
            f"in {words}.",
            quote,
            source,
            _between(scenario, metric),
        )
        for scenario, (quote, source) in _BETWEEN_QUOTES.items()
        for metric, _, suffix, words in COMPUTE_MEASURES
    ),
    Claim(
        "long-cost-below-short",
        "nav-fixed: Long has a lower final cost than Short, on both legs.",
        "Likewise, the long horizon achieves a better (lower) final cost than the short horizon.",
        "Sec. V.A.1, Fig. 6",
        Order("nav-fixed", "cost", NAV_LEGS, (("Long", "Short"),)),
    ),
    Claim(
        "adaptive-cost-below-fixed",
        "nav-fixed: each adaptive setting has a lower final cost than Short and than Long, on both legs.",
        "Surprisingly, the adaptive horizon achieves a better final cost than either fixed horizon.",
        "Sec. V.A.1, Fig. 6, Sec. VI",
        Order("nav-fixed", "cost", NAV_LEGS, tuple(p for a in ADAPTIVE for p in ((a, "Short"), (a, "Long")))),
    ),
    Claim(
        "adaptive-effect-tenfold-on-return",
        "nav-fixed: the cost reduction of the adaptive settings (mean of Adapt0-3) from the fixed ones (mean of Short, "
        "Long) is positive on the return leg and at least order_of_magnitude times the outbound one.",
        "The adaptive horizon also has an order of magnitude better effect on the return leg compared to the outbound case",
        "Sec. V.A.1, Fig. 6",
        LegEffectRatio("nav-fixed", "cost", FIXED, ADAPTIVE, "there", "back", "order_of_magnitude", "table2",
                       {"there": "cost_there", "back": "cost_back"}),
    ),
    Claim(
        "adaptive-horizon-longer-on-return",
        "nav-fixed: the mean planning horizon of Adapt1-3 is longer on the return leg than outbound.",
        "On the return leg the uncertainty is constant (and low) so the planning horizon lengthens.",
        "Sec. V.A.1, Fig. 5",
        PairedLess("nav-fixed", ("Adapt1", "Adapt2", "Adapt3"), ("there", "mean_horizon_s"), ("back", "mean_horizon_s")),
    ),
    Claim(
        "adapt3-return-anomaly",
        "nav-fixed return leg: Adapt3 has a higher final cost than each other setting (Table 2: 69,109 vs 65,953-68,902).",
        "The Adapt3 case on the return leg gives the only anamolous result for this scenario.",
        "Sec. V.A.1, Table 2",
        Order("nav-fixed", "cost", ("back",), tuple((s, "Adapt3") for s in FOREST_SETTINGS if s != "Adapt3")),
    ),
    Claim(
        "mahalanobis-degrades-cost",
        "The final cost with Mahalanobis obstacles is higher than with fixed-radius ones (mean over settings, each leg).",
        "Thus the planner backtracks before moving forward, causing performance to degrade.",
        "Sec. V.A.2, Fig. 7",
        CrossScenario("cost", NAV_LEGS, FOREST_SETTINGS, "nav-mahalanobis", "nav-fixed"),
    ),
    # One claim per compute measure, as for compute-between-short-and-long: judged on CPU seconds
    # alone, this verdict moved between two runs whose results agreed to the bit.
    *(
        Claim(
            f"mahalanobis-outliers-skew{suffix}",
            "Cost and compute are more skewed (mean-median gap) with Mahalanobis obstacles, with and without the "
            f"information cost, than with fixed-radius ones; compute in {words}.",
            "The presence of outliers due to this backtracking behavior skews the resulting distributions of computational "
            "time and final trajectory cost.",
            "Sec. V.A.2-3, Figs. 7-8",
            SkewGap(("cost", metric), NAV_LEGS, FOREST_SETTINGS, ("nav-mahalanobis", "nav-info"), "nav-fixed"),
        )
        for metric, _, suffix, words in COMPUTE_MEASURES
    ),
    Claim(
        "mahalanobis-adaptive-not-always-better",
        "nav-mahalanobis: for some adaptive setting, leg and fixed horizon the fixed horizon has the lower final cost.",
        "the trajectory cost distributions do not always show improved performance for the adaptive cases",
        "Sec. V.A.2, Fig. 7",
        Order("nav-mahalanobis", "cost", NAV_LEGS, _NOT_ALWAYS_BETTER),
        quantifier=ANY,
    ),
    Claim(
        "info-adaptive-not-always-better",
        "nav-info: for some adaptive setting, leg and fixed horizon the fixed horizon has the lower final cost.",
        "the adaptive horizon does not always perform better than the fixed cases",
        "Sec. V.A.3, Fig. 8",
        Order("nav-info", "cost", NAV_LEGS, _NOT_ALWAYS_BETTER),
        quantifier=ANY,
    ),
    Claim(
        "info-cost-degrades-navigation",
        "The navigation + control cost with the information cost (nav-info) is higher than without it "
        "(nav-mahalanobis), mean over settings, each leg.",
        "Table 4 shows that the navigation performance (navigation plus control costs only) degrades when the information "
        "cost is included.",
        "Sec. V.A.3, Table 4",
        CrossScenario("cost", NAV_LEGS, FOREST_SETTINGS, "nav-info", "nav-mahalanobis"),
    ),
    Claim(
        "exploration-error-monotone",
        "Exploration traces: the mean landmark position error never rises by more than monotone_rel_tol of its range.",
        "even though the error in the target locations is decreasing monotonically",
        "Sec. V.B, Fig. 10",
        TraceMonotone("exploration", "mean_error", rises=False),
    ),
    Claim(
        "exploration-error-decreases",
        "Exploration: the final mean landmark error is below the initial one, each setting (weaker than monotone).",
        "even though the error in the target locations is decreasing monotonically",
        "Sec. V.B, Fig. 10",
        PairedLess("exploration", FOREST_SETTINGS, ("explore", "final_mean_error_m"), ("explore", "initial_mean_error_m")),
    ),
    Claim(
        "exploration-info-cost-non-monotone",
        "Exploration traces: the information cost rises somewhere by more than monotone_rel_tol of its range.",
        "Surprisingly, this cost is not monotonically decreasing",
        "Sec. V.B, Fig. 10",
        TraceMonotone("exploration", "info_cost", rises=True),
    ),
    Claim(
        "intercept-case1-intercepts",
        "Intercept Case1: the median closest approach is below intercept_cap_m.",
        "the information cost only (Case1) still results in interception of the target",
        "Sec. V.C, Table 6",
        Threshold("intercept", "Case1", "intercept", "cap_m", "median", "intercept_cap_m", below=True),
    ),
    Claim(
        "intercept-navigation-weight-straightens",
        "Intercept traces: the total |heading change| of the flown path decreases from Case1 to Case2 to Case3 to Case4.",
        "Increasing the navigation cost straightens the trajectory until it heads straight at the target (Case4)",
        "Sec. V.C, Fig. 11",
        TraceOrder("intercept", total_turn_rad, tuple(zip(INTERCEPT_CASES[1:], INTERCEPT_CASES[:-1]))),
    ),
    Claim(
        "intercept-case4-smallest-cap",
        "Intercept: Case4 has a smaller closest approach than Case1, Case2 and Case3 (Table 6: 0.18 m vs 1.1-5.8 m).",
        "until it heads straight at the target (Case4)",
        "Sec. V.C, Table 6",
        Order("intercept", "cap_m", ("intercept",), tuple(("Case4", case) for case in INTERCEPT_CASES[:-1])),
    ),
    Claim(
        "intercept-case1-lower-covariance",
        "Intercept: Case1 (information only) ends with a smaller trace(P_rel) of the target than Case4 (Table 6: 34 vs 159 m^2).",
        "(Case4) with no information gathering maneuvers",
        "Sec. V.C, Table 6",
        Order("intercept", "trace_P_final_m2", ("intercept",), (("Case1", "Case4"),)),
    ),
    Claim(
        "intercept-absolute-errors-diverge",
        "Intercept traces: the absolute position errors of the aircraft and of the target estimate end above where they started.",
        "this configuration causes the absolute position errors of the aircraft and target to diverge relatively quickly",
        "Sec. V.C",
        TraceChange("intercept", (aircraft_error, target_error), increases=True),
    ),
    Claim(
        "intercept-relative-error-reduced",
        "Intercept traces: the error of the estimated target-minus-aircraft position ends below where it started.",
        "the relative position errors are still reduced by the SLAM filter during the run",
        "Sec. V.C",
        TraceChange("intercept", (relative_error,), increases=False),
    ),
    Claim(
        "standoff-target-in-view",
        "Standoff: the mean fraction of camera epochs with the target in view of either aircraft is above in_view_majority.",
        "use of the information cost still keeps the target in view most of the time",
        "Sec. V.D, Fig. 12",
        Threshold("standoff", "Adapt", "standoff", "in_view_fraction", "mean", "in_view_majority", below=False),
    ),
    Claim(
        "standoff-horizon-short-early-long-late",
        "Standoff traces: the planning horizon is longer in the last early_late_fraction of the run than in the first.",
        "The initial uncertainty decreases quickly so the planning horizon is short at the beginning of the run.",
        "Sec. V.D, Fig. 13",
        TraceLateVsEarly("standoff", "horizon_s", "snap_t"),
    ),
    Claim(
        "standoff-info-cost-non-monotone",
        "Standoff traces: the information cost rises somewhere by more than monotone_rel_tol of its range.",
        "so the information cost does not monotonically decrease",
        "Sec. V.D, Fig. 13",
        TraceMonotone("standoff", "info_cost", rises=True),
    ),
    Claim(
        "standoff-horizon-shrinks-out-of-view",
        "Standoff traces: while the target is out of view of both aircraft the planning horizon is shorter than at the "
        "last in-view epoch before (mean over such episodes).",
        "Because the uncertainty grows when the target leaves the field of view, the planning horizon will shrink when this happens.",
        "Sec. V.D, Fig. 13",
        TraceNegative("standoff", horizon_change_out_of_view),
    ),
)
