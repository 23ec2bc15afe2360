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
    Joint,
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
from .engine import ANY, DECIDES, SHOWN, Claim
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


#: The role of each measure of compute in the compute claims: the work counted in stage-evaluations
#: decides (evaluations x stages, the measure that corresponds to the paper's Matlab seconds,
#: docs/readings.md#compute-counted); cost-function evaluations are shown beside it; CPU seconds
#: are shown too, and are timing (engine.role_of): they never decide.
MEASURE_ROLES = {"stage_evaluations": DECIDES, "evaluations": SHOWN, "comp_s": SHOWN}
_MEASURE_WORDS = "; ".join(
    f"{m.words} ({'deciding' if MEASURE_ROLES[m.metric] == DECIDES else 'shown'})" for m in COMPUTE_MEASURES
)
_BETWEEN_QUOTE = (
    "As expected, the short planning horizon uses the least amount of total processing, the long horizon uses the "
    "most, and the adaptive approach falls between the two."
)
#: The same sentence restated for the other navigation scenarios: its tests there, not new claims.
_BETWEEN_RESTATED = {
    "nav-mahalanobis": "The computational times vary as expected across the different planning horizons (Sec. V.A.2)",
    "nav-info": "Like the previous two cases, the computational effort using the adaptive control horizon falls between "
    "the short and long horizons (Sec. V.A.3)",
}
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
        "cooperative-faster",
        "Fig. 4: for each criterion (D, A, E) the cooperative information velocity is at least the single-UAV one at "
        "every time.  For A and D this is an identity of the model (A: the velocity is a sum over UAVs of "
        "1/(r^2 sigma^2), which a second UAV only adds to; D: in 2-D a bearing term b b' raises det(I) by b' adj(I) b, "
        "and adj(I) = trace(I) 1 - I grows with I); for E it is a result.",
        _COOPERATIVE_QUOTE,
        "Sec. III, Fig. 4",
        Fig4Cooperative(CRITERIA),
        cause="E-optimality's velocity is the rate of the smallest eigenvalue of the information, which is not monotone "
        "in the information: the cooperative lambda_min stays above the single UAV's, but can grow more slowly at times",
    ),
    Claim(
        "information-rates-peak-at-cap",
        "Fig. 4: the D, A and E information velocity and acceleration of both cases peak within "
        "[-peak_tolerance_s, +peak_just_past_s] of the closest approach time.",
        "In every case the information velocity and acceleration peak when the vehicles are at or just past the closest approach point",
        "Sec. III, Fig. 4",
        PeakAtCap(CRITERIA, ("velocity", "acceleration"), after="peak_just_past_s"),
        headline=True,
        cause="only the A-optimality velocity peaks at CAP, and that is an identity of the model (a sum of 1/(r^2 "
        "sigma^2), largest at minimum range); the D and E velocities weigh the information already gathered and "
        "peak well after CAP, and the accelerations peak away from it",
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
    Claim(
        "compute-between-short-and-long",
        "nav-fixed, nav-mahalanobis and nav-info (the sentence is restated for the other two: "
        + "; ".join(f"“{q}”" for q in _BETWEEN_RESTATED.values())
        + "): the compute of each adaptive setting falls between Short's and Long's, on both legs; compute in "
        + _MEASURE_WORDS + ".",
        _BETWEEN_QUOTE,
        "Sec. V.A.1-3, Figs. 6-8",
        Joint(tuple((MEASURE_ROLES[m.metric], _between(scenario, m.metric)) for m in COMPUTE_MEASURES for scenario in NAVIGATION)),
        headline=True,
        cause="Short is the cheapest, as in the paper, but Adapt0-2 spend more stage-evaluations than Long: they re-plan "
        "more often than Long (run summaries: replans), which outweighs their shorter mean horizon",
    ),
    Claim(
        "long-cost-below-short",
        "nav-fixed: Long has a lower final cost than Short, on both legs.",
        "Likewise, the long horizon achieves a better (lower) final cost than the short horizon.",
        "Sec. V.A.1, Fig. 6",
        Order("nav-fixed", "cost", NAV_LEGS, (("Long", "Short"),)),
        headline=True,
        cause="on the return leg the difference is small against the spread of the return cost over forests, whose "
        "turn-around at the goal varies from run to run",
    ),
    Claim(
        "adaptive-cost-below-fixed",
        "nav-fixed: each adaptive setting has a lower final cost than Short and than Long, on both legs.",
        "Surprisingly, the adaptive horizon achieves a better final cost than either fixed horizon.",
        "Sec. V.A.1, Fig. 6, Sec. VI",
        Order("nav-fixed", "cost", NAV_LEGS, tuple(p for a in ADAPTIVE for p in ((a, "Short"), (a, "Long")))),
        headline=True,
        cause="outbound, Long is cheaper than Adapt1-3, plausibly because the leg is a near-straight flight, where the "
        "longest horizon plans the straightest path; on the return leg the differences lie within the spread over forests",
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
    Claim(
        "mahalanobis-outliers-skew",
        "Cost and compute are more skewed (mean-median gap) with Mahalanobis obstacles, with and without the "
        f"information cost, than with fixed-radius ones; compute in {_MEASURE_WORDS}.",
        "The presence of outliers due to this backtracking behavior skews the resulting distributions of computational "
        "time and final trajectory cost.",
        "Sec. V.A.2-3, Figs. 7-8",
        Joint(tuple(
            (MEASURE_ROLES[m.metric],
             SkewGap(("cost", m.metric) if MEASURE_ROLES[m.metric] == DECIDES else (m.metric,), NAV_LEGS, FOREST_SETTINGS,
                     ("nav-mahalanobis", "nav-info"), "nav-fixed"))
            for m in COMPUTE_MEASURES
        )),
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
        headline=True,
        cause="candidate cause (config/tolerances.yaml, Table 4): with the first-sight range prior from the detection "
        "geometry the Mahalanobis ellipses are small from the first epoch, so few dead ends arise and the information "
        "cost changes the navigation cost little against its spread (a wide Gaussian prior is a reading)",
    ),
    Claim(
        "exploration-info-cost-not-monotone-error-monotone",
        "Exploration: in the traced runs the information cost rises somewhere by more than monotone_rel_tol of its "
        "range while the mean landmark position error never does; over every seed the final mean landmark error is "
        "below the initial one (weaker than monotone).",
        "Surprisingly, this cost is not monotonically decreasing even though the error in the target locations is "
        "decreasing monotonically.",
        "Sec. V.B, Fig. 10",
        Joint((
            (DECIDES, TraceMonotone("exploration", "info_cost", rises=True)),
            (DECIDES, TraceMonotone("exploration", "mean_error", rises=False)),
            # Adapt1: the setting of Figs. 9-10 and the only one the main grid flies (config/config.yaml).
            (DECIDES, PairedLess("exploration", ("Adapt1",), ("explore", "final_mean_error_m"), ("explore", "initial_mean_error_m"))),
        )),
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
        "Intercept: the total |heading change| of the traced flown paths decreases from Case1 to Case2 to Case3 to "
        "Case4; Case4 has a smaller closest approach than Case1-3 (Table 6: 0.18 m vs 1.1-5.8 m); Case1 (information "
        "only) ends with a smaller trace(P_rel) of the target than Case4, which gathers no information (Table 6: 34 vs "
        "159 m^2).",
        "Increasing the navigation cost straightens the trajectory until it heads straight at the target (Case4) with no "
        "information gathering maneuvers.",
        "Sec. V.C, Fig. 11, Table 6",
        Joint((
            (DECIDES, TraceOrder("intercept", total_turn_rad, tuple(zip(INTERCEPT_CASES[1:], INTERCEPT_CASES[:-1])))),
            (DECIDES, Order("intercept", "cap_m", ("intercept",), tuple(("Case4", case) for case in INTERCEPT_CASES[:-1]))),
            (DECIDES, Order("intercept", "trace_P_final_m2", ("intercept",), (("Case1", "Case4"),))),
        )),
        headline=True,
        cause="Cases 2-4 fly nearly the same path: the information term is orders of magnitude below the navigation "
        "term for every W_nav0 > 0 (tests/test_intercept.py measures it), so Case4 cannot intercept more closely than "
        "Cases 2 and 3",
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
        headline=True,
        cause="the camera's field of view does not enter the planning (as in the paper), so only the information cost "
        "keeps the target in view; how long it does depends on the standoff geometry (radius, speed), which the paper "
        "leaves unstated and the readings sweep",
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

#: The ids of :data:`CLAIMS`: ``claims.csv`` must hold each once (``arhc.report.checked_files.read_claims``).
CLAIM_IDS = tuple(claim.id for claim in CLAIMS)
