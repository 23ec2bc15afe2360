"""The paper's missions as named scenarios (Sec. V): presets, parameters and one-run entry point.

``run_scenario(scenario, setting, seed)`` builds the ground truth and the closed loop of one run and
returns the result object of the JSON contract (see README).  Parameters the paper does not
state have documented defaults in ``PARAMS`` (with the rule each value must satisfy) and can be overridden (config/config.yaml).
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass
from typing import Any, Callable

import numpy as np
from threadpoolctl import threadpool_limits

from arhc import __version__
from arhc.run_result import MAX_SEED
from . import horizon, parameters, schedule
from .costs import Weights
from .parameters import ANY_REAL, FLIGHT_TIME, NON_NEGATIVE, POINT, POSITIVE, Choice, Count, Interval, Param, Spec
from .planner import BACKENDS, warm_up
from .sensors import Camera
from .schedule import ScheduleOptions
from .simulation import ClosedLoop, Leg, LoopConfig, GroundTruth
from . import standoff_tracking as standoff_mission
from .standoff_tracking import STANDOFF_HORIZON, STANDOFF_PARAMS, StandoffParams, run_standoff
from .world import make_forest, seed_streams

NAV_SETTINGS = tuple(horizon.TABLE2)

#: The re-plan schedule of the SLAM missions, where Sec. IV-V leave it open (readings swept in
#: config `readings`, docs/readings.md#re-plan-schedule): parameter -> ScheduleOptions field.
_SCHEDULE_FIELDS = {
    "control_horizon_rounding": "control_rounding",
    "trigger_clock": "trigger_clock",
    "fixed_horizon_triggers": "fixed_triggers",
    "replan_trigger": "trigger",
    "uncertainty_rate_landmarks": "rate_landmarks",
    "eq34_form": "eq34",
}
_SCHEDULE: dict[str, Param] = {
    # T_c counted in 20 Hz steps, or in whole 0.5 s planner stages (nearest / up, at least one)
    "control_horizon_rounding": Param("stage-nearest", Choice(horizon.CONTROL_ROUNDING)),
    # a trigger re-plan starts a new control horizon, or keeps the running one
    "trigger_clock": Param("restart", Choice(schedule.TRIGGER_CLOCK)),
    # Short and Long re-plan on a trigger too, or only at the end of their control horizon
    "fixed_horizon_triggers": Param("replan", Choice(schedule.FIXED_TRIGGERS)),
    # a never-seen landmark triggers (Sec. IV), or any landmark entering the view
    "replan_trigger": Param("new-landmark", Choice(schedule.TRIGGERS)),
    # eq. 35's uncertainty rate averaged over the landmarks in view, or over every mapped one
    "uncertainty_rate_landmarks": Param("in-view", Choice(schedule.RATE_LANDMARKS)),
    # eq. 34 as read (docs/readings.md#adaptive-horizon-eq-34-table-2), or exactly as printed
    "eq34_form": Param("as-read", Choice(schedule.EQ34_FORMS)),
}

#: Bearing noise of the camera (eq. 4's v_k).  Sec. V: "the bearing measurement noise variance is
#: sigma_v = 0.01 rad".  The symbol sigma and the unit rad read as a standard deviation, sigma =
#: 0.01 rad (the default); the word "variance" reads as sigma^2 = 0.01 rad^2, sigma = 0.1 rad (the
#: reading `bearing-variance`, config readings).  Eq. 32's E[v^2] = sigma_theta^2 uses sigma as a
#: standard deviation too.  The filter, the first-sight prior and the planner's information use it.
BEARING_SIGMA = Param(0.01, POSITIVE)

#: The size of a forest, bounded (with the reason) so that a typo cannot start a run that fills the memory.
TREES = Count(0, 2000, "the SLAM carries 2 states per mapped tree: 2000 trees make a 4003 x 4003 covariance")

#: Shared parameters of the forest missions.  Values marked "assumed" are not in the paper.
_FOREST: dict[str, Param] = {
    "n_trees": Param(100, TREES),
    "x_range_m": Param([0.0, 300.0], Interval()),
    "y_range_m": Param([-100.0, 100.0], Interval()),
    "start_m": Param([0.0, -15.0], POINT),
    "start_heading_rad": Param(0.0, ANY_REAL),  # assumed: facing +x, towards the goal side of the forest
    "min_tree_spacing_m": Param(8.0, NON_NEGATIVE),  # assumed: 2 r_safe, so safety discs do not merge into walls
    "clear_radius_m": Param(10.0, NON_NEGATIVE),  # assumed: no tree within 10 m of start or goal
    "trunk_radius_m": Param(0.5, NON_NEGATIVE),  # assumed: a collision is a true distance below it
    "r_safe_m": Param(4.0, POSITIVE),
    "n_sigma": Param(3.0, POSITIVE),
    "backend": Param("sqp", Choice(BACKENDS)),
    "random_candidates": Param(128, Count(0, 10_000, "the search evaluates every candidate at each re-plan: 10^4 take seconds")),  # assumed: random sequences of the initial-guess search (ref. 10 gives no size)
    # assumed: the search also holds a lattice of manoeuvres and swerve-then-pursue sequences
    # ("structured"); "random" is the plain random search of the paper's text
    "initial_search": Param("structured", Choice(("structured", "random"))),
    # assumed: range prior of a tree at first sight (the paper does not say how landmarks are
    # initialised): from the detection geometry (arhc.sim.slam), or N(first_sight_range_m, first_sight_sigma_m^2)
    "first_sight_prior": Param("detection-geometry", Choice(("detection-geometry", "gaussian"))),
    "first_sight_range_m": Param(42.5, POSITIVE),  # gaussian only
    "first_sight_sigma_m": Param(5.0, POSITIVE),  # gaussian only
    # detection-geometry only: least sigma of the range prior [m]; 0 keeps the admissible band's
    # own (~1.4 m).  The reading range-floor-5 floors it at the band's width, 5 m, as the paper's
    # "the estimates of new obstacles are always highly uncertain" suggests; not the default
    # (docs/readings.md#first-sight-prior-and-bearing-noise says why)
    "first_sight_sigma_floor_m": Param(0.0, NON_NEGATIVE),
    "bearing_sigma_rad": BEARING_SIGMA,
    **_SCHEDULE,
}
_SAFETY = Param("fixed", Choice(("fixed", "mahalanobis")))


def _weights(w_u0: float, w_nav0: float, w_info0: float) -> dict[str, Param]:
    """Cost weights of a forest mission (eqs. 6-11); W_goal = W_nav0 and W_safe = 1e10 as in Table 1."""
    values = {"w_u0": w_u0, "w_nav0": w_nav0, "w_goal": w_nav0, "w_safe": 1e10, "w_info0": w_info0}
    return {key: Param(value, NON_NEGATIVE) for key, value in values.items()}


PARAMS: dict[str, Spec] = {
    "nav-fixed": {
        **_FOREST,
        "goal_m": Param([270.0, 0.0], POINT),
        "goal_radius_m": Param(4.0, POSITIVE),
        "leg_time_limit_s": Param(120.0, FLIGHT_TIME),  # assumed: > 4x the straight-line flight time
        "safety": _SAFETY,
        "weights": _weights(0.5, 0.0037, 0.0),  # Table 1
    },
    "exploration": {
        **_FOREST,
        "n_trees": Param(50, TREES),
        "duration_s": Param(90.0, FLIGHT_TIME),  # assumed: the paper does not state the exploration time
        "prior_sigma2_m2": Param(40.0, POSITIVE),  # P0 = 40 I m^2 and offsets ~ N(0, P0) (Sec. V.B)
        "safety": _SAFETY,
        "weights": _weights(0.0, 0.0, 2e-5),  # Table 5
    },
    "intercept": {
        "start_m": Param([0.0, -15.0], POINT),
        "start_heading_rad": Param(0.0, ANY_REAL),
        "target_m": Param([100.0, 50.0], POINT),  # true target position (Sec. V.C)
        "target_prior_sigma2_m2": Param(40.0, POSITIVE),  # assumed: estimate offset and P0 as in exploration
        "target_prior_offset": Param("drawn", Choice(("drawn", "none"))),  # assumed: estimate offset ~ N(0, P0), or at the truth
        "camera_range_m": Param(110.0, POSITIVE),
        "bearing_sigma_rad": BEARING_SIGMA,
        "duration_s": Param(13.0, FLIGHT_TIME),
        "goal_radius_m": Param(4.0, POSITIVE),  # assumed: terminal set around the target estimate, as the navigation goal region
        "backend": _FOREST["backend"],
        **_SCHEDULE,
    },
    "standoff": STANDOFF_PARAMS,
}
PARAMS["nav-mahalanobis"] = {**PARAMS["nav-fixed"], "safety": Param("mahalanobis", _SAFETY.rule)}
PARAMS["nav-info"] = {**PARAMS["nav-mahalanobis"], "weights": _weights(0.5, 0.0037, 2e-5)}  # Table 3

#: Table 6: (W_info0, W_nav0) of the intercept cases; all use w = (0.3, 1.0, -1.0).
INTERCEPT_CASES = {"Case1": (2e-5, 0.0), "Case2": (2e-5, 3.7e-7), "Case3": (2e-5, 3.7e-5), "Case4": (2e-5, 3.7e-3)}
INTERCEPT_HORIZON = horizon.HorizonSetting("intercept", 0.3, 1.0, -1.0)


def settings(scenario: str) -> list[str]:
    """Setting names valid for ``scenario``."""
    check_scenario(scenario)
    return list(SCENARIOS[scenario].settings)


def check_scenario(scenario: str) -> None:
    if scenario not in SCENARIOS:
        raise ValueError(f"unknown scenario {scenario!r}; choose one of {sorted(SCENARIOS)}")


def resolve_params(scenario: str, params: dict[str, Any] | None) -> dict[str, Any]:
    """Defaults overridden by ``params``, every value checked (``parameters.resolve``).

    Raises ``ParameterError`` (a ``ValueError``) naming the key, the value and what is allowed.
    """
    check_scenario(scenario)
    return parameters.resolve(SCENARIOS[scenario].params, params, f"scenario {scenario!r}")


# -- builders ------------------------------------------------------------------------------
def _forest_truth(p: dict[str, Any], rng: np.random.Generator, keep_clear: list[list[float]]) -> GroundTruth:
    forest = make_forest(
        rng,
        n_trees=int(p["n_trees"]),
        x_range=tuple(p["x_range_m"]),
        y_range=tuple(p["y_range_m"]),
        keep_clear=keep_clear,
        clear_radius=p["clear_radius_m"],
        min_spacing=p["min_tree_spacing_m"],
        trunk_radius=p["trunk_radius_m"],
    )
    return GroundTruth(forest.positions, forest.trunk_radius)


def _loop(p: dict[str, Any], setting: horizon.HorizonSetting, legs: tuple[Leg, ...], **kw: Any) -> LoopConfig:
    w = p["weights"]
    kw.setdefault("camera", Camera(sigma=p["bearing_sigma_rad"]))
    if p.get("first_sight_prior") == "gaussian":
        kw.update(range_prior=(p["first_sight_range_m"], p["first_sight_sigma_m"]), detection_geometry=False)
    elif "first_sight_sigma_floor_m" in p:
        kw.update(range_sigma_floor=p["first_sight_sigma_floor_m"])
    if "control_horizon_rounding" in p:
        kw.update(schedule=ScheduleOptions(**{field: p[key] for key, field in _SCHEDULE_FIELDS.items()}))
    if "random_candidates" in p:
        kw.update(n_candidates=p["random_candidates"], structured_search=p["initial_search"] == "structured")
    return LoopConfig(
        legs=legs,
        start_pose=(p["start_m"][0], p["start_m"][1], p["start_heading_rad"]),
        setting=setting,
        weights=Weights(**w),
        backend=p["backend"],
        cost_weights=(w["w_u0"], w["w_nav0"]),
        # the flown information cost is reported even where the planner ignores it (w_info0 = 0)
        info_weight=w["w_info0"] if w["w_info0"] > 0 else LoopConfig.info_weight,
        **kw,
    )


def build_navigation(p: dict[str, Any], setting: str, rngs: dict[str, np.random.Generator]) -> tuple[LoopConfig, GroundTruth]:
    """Forest there-and-back (Sec. V.A): outbound to the goal region, then back to the start."""
    start, goal = p["start_m"], p["goal_m"]
    truth = _forest_truth(p, rngs["forest"], [start, goal])
    legs = (
        Leg("there", tuple(goal), p["leg_time_limit_s"], p["goal_radius_m"]),
        Leg("back", tuple(start), p["leg_time_limit_s"], p["goal_radius_m"]),
    )
    return _loop(p, horizon.TABLE2[setting], legs, safety=p["safety"], r_safe=p["r_safe_m"], n_sigma=p["n_sigma"]), truth


def build_exploration(p: dict[str, Any], setting: str, rngs: dict[str, np.random.Generator]) -> tuple[LoopConfig, GroundTruth]:
    """Exploration (Sec. V.B): prior map offset by N(0, P0), safety + information costs only."""
    truth = _forest_truth(p, rngs["forest"], [p["start_m"]])
    s2 = p["prior_sigma2_m2"]
    n = len(truth.landmarks)
    truth.prior_means = truth.landmarks + rngs["prior"].normal(0.0, math.sqrt(s2), size=(n, 2))
    truth.prior_covs = np.broadcast_to(s2 * np.eye(2), (n, 2, 2)).copy()
    legs = (Leg("explore", None, p["duration_s"]),)
    return _loop(p, horizon.TABLE2[setting], legs, safety=p["safety"], r_safe=p["r_safe_m"], n_sigma=p["n_sigma"]), truth


def build_intercept(p: dict[str, Any], setting: str, rngs: dict[str, np.random.Generator]) -> tuple[LoopConfig, GroundTruth]:
    """Target intercept (Sec. V.C): goal = current target estimate, no safety cost on it."""
    w_info0, w_nav0 = INTERCEPT_CASES[setting]
    s2 = p["target_prior_sigma2_m2"]
    target = np.asarray(p["target_m"], dtype=float)
    offset = rngs["prior"].normal(0.0, math.sqrt(s2), size=2)  # estimate offset ~ N(0, P0), drawn either way
    prior = target + (offset if p["target_prior_offset"] == "drawn" else 0.0)
    truth = GroundTruth(target[None, :], trunk_radius=0.0, prior_means=prior[None, :], prior_covs=s2 * np.eye(2)[None])
    # Table 6 lists only W_info0 and W_nav0: no control cost (as in Table 5), no safety on the target
    q = {**p, "weights": {"w_u0": 0.0, "w_nav0": w_nav0, "w_goal": w_nav0, "w_safe": 0.0, "w_info0": w_info0}}
    # the target region is the planner's terminal set (as the navigation goal region): without
    # it the squared-distance cost makes a 10 m-radius vehicle orbit the target instead of
    # flying through it; the run still lasts duration_s (CAP over the whole run)
    legs = (Leg("intercept", None, p["duration_s"], p["goal_radius_m"], goal_landmark=0, stop_at_goal=False),)
    camera = Camera(max_range=p["camera_range_m"], sigma=p["bearing_sigma_rad"])
    return _loop(q, INTERCEPT_HORIZON, legs, camera=camera), truth


# -- simulations: a scenario's parameters and setting -> its result fields and trace ---------
Simulate = Callable[[dict[str, Any], str, dict[str, np.random.Generator], bool], tuple[dict[str, Any], dict[str, Any]]]
Metrics = Callable[[ClosedLoop, GroundTruth, list[dict[str, Any]]], dict[str, Any]]


def _no_metrics(loop: ClosedLoop, truth: GroundTruth, legs: list[dict[str, Any]]) -> dict[str, Any]:
    return {}


def _exploration_metrics(loop: ClosedLoop, truth: GroundTruth, legs: list[dict[str, Any]]) -> dict[str, Any]:
    legs[0]["cost"] = legs[0]["info_cost"]  # no goal: the mission's cost is its information cost
    slam = loop.slam
    err = np.linalg.norm(slam.landmark_positions() - truth.landmarks[slam.landmark_ids], axis=1)
    prior_err = np.linalg.norm(truth.prior_means - truth.landmarks, axis=1)
    return {
        "final_mean_error_m": float(err.mean()),
        "initial_mean_error_m": float(prior_err.mean()),
        "final_cov_trace_m2": float(np.mean(np.trace(slam.landmark_covariances(), axis1=1, axis2=2))),
        "final_info_cost": loop.information_cost(),
    }


def _intercept_metrics(loop: ClosedLoop, truth: GroundTruth, legs: list[dict[str, Any]]) -> dict[str, Any]:
    return {
        # trunk radius 0: the leg's minimum clearance is the closest approach to the true target
        "cap_m": legs[0]["min_clearance_m"],
        "trace_P_final_m2": float(np.trace(loop.slam.p_rel()[0])),
    }


def closed_loop(build: Callable[..., tuple[LoopConfig, GroundTruth]], metrics: Metrics = _no_metrics) -> Simulate:
    """The simulation of a SLAM mission: ``build`` its loop and truth, fly it, add ``metrics``."""

    def simulate(p: dict[str, Any], setting: str, rngs: dict[str, np.random.Generator], record: bool):
        config, truth = build(p, setting, rngs)
        loop = ClosedLoop(config, truth, rngs, record=record)
        legs = loop.run()
        vehicle = {"speed_mps": config.speed, "dt_s": config.dt}
        fields = {"params": {**p, "weights": asdict(config.weights), "horizon": asdict(config.setting), "vehicle": vehicle}, "legs": legs}
        return {**fields, **metrics(loop, truth, legs)}, (loop.trace() if record else {})

    return simulate


def standoff(p: dict[str, Any], setting: str, rngs: dict[str, np.random.Generator], record: bool):
    """The simulation of the cooperative standoff mission (no SLAM: ``arhc.sim.standoff_tracking``)."""
    standoff_mission.warm_up()  # its compiled plan kernels: loaded before any re-plan is timed
    metrics, trace = run_standoff(StandoffParams(**p), rngs["planner"], record=record)
    return {"params": {**p, "horizon": asdict(STANDOFF_HORIZON)}, **metrics}, trace


@dataclass(frozen=True)
class Scenario:
    """A named mission of Sec. V: its parameters, its settings and how to simulate one run."""

    name: str
    family: str  # scenarios of one family share forests and noise seed by seed (paired comparison)
    params: Spec
    settings: tuple[str, ...]
    simulate: Simulate


SCENARIOS: dict[str, Scenario] = {
    scenario.name: scenario
    for scenario in (
        Scenario("nav-fixed", "forest", PARAMS["nav-fixed"], NAV_SETTINGS, closed_loop(build_navigation)),
        Scenario("nav-mahalanobis", "forest", PARAMS["nav-mahalanobis"], NAV_SETTINGS, closed_loop(build_navigation)),
        Scenario("nav-info", "forest", PARAMS["nav-info"], NAV_SETTINGS, closed_loop(build_navigation)),
        Scenario("exploration", "exploration", PARAMS["exploration"], NAV_SETTINGS,
                 closed_loop(build_exploration, _exploration_metrics)),
        Scenario("intercept", "intercept", PARAMS["intercept"], tuple(INTERCEPT_CASES),
                 closed_loop(build_intercept, _intercept_metrics)),
        Scenario("standoff", "standoff", PARAMS["standoff"], ("Adapt",), standoff),
    )
}


@dataclass(frozen=True)
class Run:
    """What one run produces: the result object (JSON contract) and, if recorded, its trace arrays."""

    result: dict[str, Any]
    trace: dict[str, Any] | None


def run_scenario(
    scenario: str,
    setting: str,
    seed: int,
    params: dict[str, Any] | None = None,
    record: bool = False,
) -> Run:
    """Run one (scenario, setting, seed); with ``record`` also return the trace for the figures.

    Every input is checked before any work (a ``ValueError`` names what is wrong), and the
    numerical libraries run single-threaded, so the same seed gives the same bits in the CLI,
    in the pipeline and under any ``OPENBLAS_NUM_THREADS``.
    """
    check_scenario(scenario)
    if setting not in settings(scenario):
        raise ValueError(f"unknown setting {setting!r} for scenario {scenario!r}; choose one of {settings(scenario)}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed <= MAX_SEED:
        raise ValueError(f"seed must be an integer from 0 to {MAX_SEED} (the pipeline's run files are named seedNNNN), got {seed!r}")
    p = resolve_params(scenario, params)
    threadpool_limits(1)  # multi-threaded BLAS sums in another order: other bits, other runs
    warm_up(p.get("backend", "sqp"))  # keep one-off kernel loading out of the measured compute
    wall0 = time.perf_counter()
    rngs = seed_streams(SCENARIOS[scenario].family, int(seed))
    fields, trace = SCENARIOS[scenario].simulate(p, setting, rngs, record)
    result: dict[str, Any] = {"scenario": scenario, "setting": setting, "seed": int(seed), **fields}
    result["comp_s"] = float(sum(leg["comp_s"] for leg in result["legs"]))
    result["versions"] = {"arhc": __version__, "numpy": np.__version__}
    result["wall_s"] = time.perf_counter() - wall0
    return Run(result, trace if record else None)
