"""The result of one run (the JSON contract every loop fills and every consumer reads).

A run result is a mapping with the keys of :data:`RUN_KEYS`; ``legs`` is a list of per-leg
mappings (:class:`LegResult`, with at least the keys of :data:`LEG_KEYS`).  Scenarios add their own scalar
metrics at the top level (e.g. ``cap_m``).  :func:`load_run` reads one result file and checks
it, so a damaged file (truncated, edited, from an old version) is named with its fix instead
of failing somewhere downstream; :func:`load_trace` does the same for a trace file.
"""

from __future__ import annotations

import json
import re
import shutil
import zipfile
from collections.abc import Iterable, Sequence
from dataclasses import MISSING, asdict, dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

#: Top-level keys of every run result and their JSON types.
RUN_KEYS: dict[str, type | tuple[type, ...]] = {
    "scenario": str,
    "setting": str,
    "seed": int,
    "params": dict,
    "legs": list,
    "comp_s": (int, float),
    "wall_s": (int, float),
    "versions": dict,
}



@dataclass
class LegResult:
    """The metrics of one leg (one phase of a mission), filled by the loop that flies it.

    ``cost`` is the leg's final trajectory cost (Tables 2 and 4) or, without a goal, its
    information cost; ``comp_s`` the planner CPU seconds, ``evaluations`` its cost-function
    evaluations (``optimiser_evaluations`` of them by the optimiser, the rest by the random
    search) and ``stage_evaluations`` those times the plan's stages (the compute effort
    counted, independent of the machine: docs/readings.md#compute-counted), ``replans`` and
    ``fallbacks`` (re-plans that kept the random-search start) count planner calls;
    ``min_clearance_m`` is the closest true distance to a trunk surface (to the target in the
    intercept, to the target's centre in the standoff).  The fields from ``info_cost`` on
    only exist where the mission measures them (``None`` is left out of the result).
    """

    name: str
    cost: float
    comp_s: float
    evaluations: int
    optimiser_evaluations: int
    stage_evaluations: int
    replans: int
    fallbacks: int
    reached: bool
    collisions: int
    min_clearance_m: float
    sim_time_s: float
    mean_horizon_s: float
    info_cost: float | None = None  # the flown information cost (SLAM missions)
    safety_violation_steps: int | None = None  # steps closer than r_safe to a true trunk (SLAM missions)
    # NEES of the SLAM estimate averaged over the leg's camera epochs (SLAM missions, arhc.sim.nees)
    position_nees: float | None = None  # vehicle position, 2 dof
    pose_nees: float | None = None  # pose [x, y, psi], 3 dof
    landmark_nees: float | None = None  # mapped landmarks, 2 dof each, pooled over epochs and landmarks

    def as_dict(self) -> dict[str, Any]:
        return {key: value for key, value in asdict(self).items() if value is not None}


_JSON_TYPES = {"str": str, "float": (int, float, type(None)), "int": int, "bool": bool}  # by annotation
#: Keys every leg has and their JSON types (``None`` stands for a non-finite number).
LEG_KEYS: dict[str, type | tuple[type, ...]] = {
    spec.name: _JSON_TYPES[spec.type] for spec in fields(LegResult) if spec.default is MISSING
}


#: Arrays of a trace file (``arhc run --trace``), per mission kind.  Per 20 Hz step: ``t``,
#: ``true_pose`` (and the standoff's ``aircraft2_pose``, ``target_true``); per re-plan:
#: ``replan_*``; per 2 Hz camera epoch: ``snap_t`` and the estimates at that time.
SLAM_TRACE_KEYS = (
    "t", "true_pose", "est_pose", "leg",
    "replan_t", "replan_horizon_s", "replan_plan", "replan_new_landmark",
    "snap_t", "lm_mean", "lm_cov", "info_cost", "mean_error", "cov_trace",
    "trees",
)  # fmt: skip
STANDOFF_TRACE_KEYS = (
    "t", "true_pose", "aircraft2_pose", "target_true",
    "replan_t", "replan_horizon_s",
    "snap_t", "info_cost", "horizon_s", "target_cov",
)  # fmt: skip


#: Largest seed number: the pipeline's run files are named ``seedNNNN`` (four digits).
MAX_SEED = 9999
#: Scenario names (``arhc.sim.missions.SCENARIOS``; a test keeps the two equal): the folders of
#: the pipeline's layout ``<scenario>/<setting>/seedNNNN.json`` that :func:`load_run` checks.
SCENARIO_NAMES = ("nav-fixed", "nav-mahalanobis", "nav-info", "exploration", "intercept", "standoff")
#: A run's file in the pipeline's layout: ``.../<scenario>/<setting>/seed<NNNN>.<json|npz>``.
_LAYOUT = re.compile(r"(?:^|/)(?P<scenario>[a-z][a-z-]*)/(?P<setting>[A-Za-z][A-Za-z0-9]*)/seed(?P<seed>[0-9]{4})\.(?:json|npz)$")
#: Arrays a trace carries to name its run (:func:`trace_arrays`; traces written before lack them).
TRACE_IDENTITY = ("run_scenario", "run_setting", "run_seed")


class DamagedResult(ValueError):
    """A result file that cannot be read as a complete run result (the message names it and the fix)."""


class MisplacedResult(DamagedResult):
    """A complete result (or trace) under the name of another run (the message names it and the fix)."""


def identity_of(path: str | Path) -> tuple[str, str, int] | None:
    """``(scenario, setting, seed)`` a path names in the pipeline's layout, or ``None`` elsewhere."""
    match = _LAYOUT.search(Path(path).as_posix())
    if match is None or match["scenario"] not in SCENARIO_NAMES:
        return None
    return match["scenario"], match["setting"], int(match["seed"])


def _misplaced(path: Path, found: tuple[Any, Any, Any], named: tuple[str, str, int], what: str) -> MisplacedResult:
    return MisplacedResult(
        f"{path}: holds the {what} of {found[0]} {found[1]} seed {found[2]}, but its name is that of "
        f"{named[0]} {named[1]} seed {named[2]} (a file copied or moved by hand?); delete it and rerun to re-create it"
    )


def _problem(result: Any, timing: bool = True) -> str | None:
    """What is wrong with a parsed result, or ``None``; without ``timing``, timing keys may be missing
    (a committed copy, :func:`without_timing`)."""
    if not isinstance(result, dict):
        return "not a JSON object"
    for key, kind in RUN_KEYS.items():
        if key not in result and not timing and is_timing(key):
            continue
        if key not in result:
            return f"key {key!r} missing"
        if not isinstance(result[key], kind) or (kind is int and isinstance(result[key], bool)):
            return f"key {key!r} has the wrong type ({type(result[key]).__name__})"
    if not result["legs"]:
        return "no legs"
    for i, leg in enumerate(result["legs"]):
        if not isinstance(leg, dict):
            return f"legs[{i}] is not an object"
        for key, kind in LEG_KEYS.items():
            if key not in leg and not timing and is_timing(key):
                continue
            if key not in leg:
                return f"legs[{i}].{key} missing"
            if not isinstance(leg[key], kind) or (kind is int and isinstance(leg[key], bool)):
                return f"legs[{i}].{key} has the wrong type ({type(leg[key]).__name__})"
    return None


def load_run(path: str | Path, timing: bool = True) -> dict[str, Any]:
    """One run result from its JSON file, checked against the contract; without ``timing``, a result
    without its timing keys is complete too (the committed copies, :func:`without_timing`).

    Raises
    ------
    DamagedResult
        naming the file, what is wrong and the fix (delete the file and rerun the workflow,
        which re-creates exactly the missing runs).
    """
    path = Path(path)
    try:
        result = json.loads(path.read_text())
        problem = _problem(result, timing)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        problem = str(error)
    if problem is not None:
        raise DamagedResult(f"{path}: not a complete run result ({problem}); delete it and rerun to re-create it")
    named = identity_of(path)
    found = (result["scenario"], result["setting"], result["seed"])
    if named is not None and found != named:
        raise _misplaced(path, found, named, "result")
    return result


def trace_arrays(trace: dict[str, Any], scenario: str, setting: str, seed: int) -> dict[str, Any]:
    """The arrays of a run's trace file: ``trace`` and the run's identity (:data:`TRACE_IDENTITY`),
    so that :func:`load_traced_run` can tell a trace filed under another run's name."""
    return {**trace, "run_scenario": np.array(scenario), "run_setting": np.array(setting), "run_seed": np.array(seed)}


def load_trace(path: str | Path) -> dict[str, NDArray[Any]]:
    """The arrays of one trace file (``.npz``); a damaged file raises :class:`DamagedResult` naming it,
    a trace whose identity (:func:`trace_arrays`) is not the run its path names :class:`MisplacedResult`."""
    try:
        with np.load(path) as data:
            arrays = {key: data[key] for key in data.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as error:
        raise DamagedResult(f"{path}: not a complete trace ({error}); delete it and rerun to re-create it") from None
    if "t" not in arrays or arrays["t"].ndim != 1 or len(arrays["t"]) == 0:
        raise DamagedResult(f"{path}: not a complete trace (no time series 't'); delete it and rerun to re-create it")
    named = identity_of(path)
    if named is not None and all(key in arrays for key in TRACE_IDENTITY):
        found = tuple(arrays[key].item() for key in TRACE_IDENTITY)
        if found != named:
            raise _misplaced(Path(path), found, named, "trace")
    return arrays


def load_traced_run(trace: str | Path, result: str | Path) -> tuple[dict[str, NDArray[Any]], dict[str, Any]]:
    """A trace and the result JSON of the same run, each checked, and checked against each other.

    The one loader of traced runs (figures, claims); the result may be a committed copy without
    its timing keys (:func:`without_timing`).  A trace names its run
    (:func:`trace_arrays`); one written before it did is matched by its flight time instead: the
    time of its last step is the flown time of the result's legs (within two 20 Hz steps).

    Raises
    ------
    DamagedResult
        naming the file and the fix (delete it and rerun); :class:`MisplacedResult` when the
        trace is another run's.
    """
    arrays, run = load_trace(trace), load_run(result, timing=False)
    found = (run["scenario"], run["setting"], run["seed"])
    if all(key in arrays for key in TRACE_IDENTITY):
        traced = tuple(arrays[key].item() for key in TRACE_IDENTITY)
        if traced != found:
            raise _misplaced(Path(trace), traced, found, "trace")
        return arrays, run
    flown = sum(float(leg["sim_time_s"]) for leg in run["legs"])
    last = float(arrays["t"][-1])
    if not abs(last - flown) <= 0.1 + 1e-6 * flown:
        raise MisplacedResult(
            f"{trace}: its flight ends at {last:.2f} s, but {result} flew {flown:.2f} s: the trace is not that "
            "run's (a file copied or moved by hand?); delete both and rerun to re-create them"
        )
    return arrays, run


def is_timing(key: str) -> bool:
    """Keys that measure time on this machine (``comp_s``, ``wall_s``, ``*_cpu_s``): not results."""
    return key in ("comp_s", "wall_s") or key.endswith("_cpu_s")


def is_timing_column(column: str) -> bool:
    """A legs-frame column or summary metric that measures time: a timing key, or its run total
    (``run_comp_s``)."""
    return is_timing(str(column).removeprefix("run_"))


def differences(old: Any, new: Any, where: str = "", allow_new: bool = False) -> list[str]:
    """Every difference between two run results (JSON values), timing keys aside.

    ``allow_new`` accepts keys only ``new`` has (results that record more than before).
    """
    if isinstance(old, dict) and isinstance(new, dict):
        out = []
        for key in sorted(set(old) | set(new)):
            if is_timing(key) or (allow_new and key not in old):
                continue
            if key not in old or key not in new:
                out.append(f"{where}.{key}: only in the {'new' if key in new else 'old'} result".lstrip("."))
            else:
                out += differences(old[key], new[key], f"{where}.{key}", allow_new)
        return out
    if isinstance(old, list) and isinstance(new, list):
        if len(old) != len(new):
            return [f"{where}: lengths {len(old)} and {len(new)}".lstrip(".")]
        return [d for i, (a, b) in enumerate(zip(old, new)) for d in differences(a, b, f"{where}[{i}]", allow_new)]
    return [] if old == new else [f"{where}: {old!r} != {new!r}".lstrip(".")]


def load_runs(paths: Iterable[str | Path]) -> list[dict[str, Any]]:
    """Every run result of ``paths``, each checked (:func:`load_run`)."""
    return [load_run(path) for path in paths]


def without_timing(value: Any) -> Any:
    """A run result (any JSON value) without its timing keys (:func:`is_timing`), at every level.

    The committed copies of traced runs (``report/data/{runs,traces}``) are kept so: two runs of
    the same seeds give bit-identical results apart from these keys, so the copies do not change.
    """
    if isinstance(value, dict):
        return {key: without_timing(item) for key, item in value.items() if not is_timing(key)}
    if isinstance(value, list):
        return [without_timing(item) for item in value]
    return value


def keep_without_timing(sources: Sequence[str | Path], copies: Sequence[str | Path]) -> None:
    """Copy each of ``sources`` to the same place in ``copies``: a run result's JSON checked and
    :func:`without_timing`, any other file (a trace) as it is."""
    from arhc.atomic import json_writer, write_atomic  # noqa: PLC0415 (only this command writes)

    if len(sources) != len(copies):
        raise ValueError(f"{len(sources)} sources but {len(copies)} copies")
    for source, copy in zip(sources, copies, strict=True):
        if str(source).endswith(".json"):
            write_atomic(copy, json_writer(without_timing(load_run(source, timing=False))))
        else:
            shutil.copyfile(source, copy)


def main(argv: list[str] | None = None) -> int:
    """``python -m arhc.run_result keep SOURCE... COPY...``: :func:`keep_without_timing` (the first half
    of the paths are the sources, the second half their copies; workflow/rules/keep.smk)."""
    import argparse  # noqa: PLC0415

    parser = argparse.ArgumentParser(prog="python -m arhc.run_result", description=main.__doc__)
    parser.add_argument("command", choices=["keep"])
    parser.add_argument("paths", nargs="+", help="the sources, then as many copies")
    args = parser.parse_args(argv)
    if len(args.paths) % 2:
        parser.error(f"an even number of paths (sources, then copies), not {len(args.paths)}")
    half = len(args.paths) // 2
    keep_without_timing(args.paths[:half], args.paths[half:])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
