"""The result of one run (the JSON contract every loop fills and every consumer reads).

A run result is a mapping with the keys of :data:`RUN_KEYS`; ``legs`` is a list of per-leg
mappings with (at least) the keys of :data:`LEG_KEYS`.  Scenarios add their own scalar
metrics at the top level (e.g. ``cap_m``).  :func:`load_run` reads one result file and checks
it, so a damaged file (truncated, edited, from an old version) is named with its fix instead
of failing somewhere downstream; :func:`load_trace` does the same for a trace file.
"""

from __future__ import annotations

import json
import zipfile
from collections.abc import Iterable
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

#: Keys of every leg and their JSON types (``None`` stands for a non-finite number).
LEG_KEYS: dict[str, type | tuple[type, ...]] = {
    "name": str,
    "cost": (int, float, type(None)),
    "comp_s": (int, float),
    "replans": int,
    "fallbacks": int,
    "reached": bool,
    "collisions": int,
    "min_clearance_m": (int, float, type(None)),
    "sim_time_s": (int, float),
    "mean_horizon_s": (int, float),
}


class DamagedResult(ValueError):
    """A result file that cannot be read as a complete run result (the message names it and the fix)."""


def _problem(result: Any) -> str | None:
    """What is wrong with a parsed result, or ``None``."""
    if not isinstance(result, dict):
        return "not a JSON object"
    for key, kind in RUN_KEYS.items():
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
            if key not in leg:
                return f"legs[{i}].{key} missing"
            if not isinstance(leg[key], kind) or (kind is int and isinstance(leg[key], bool)):
                return f"legs[{i}].{key} has the wrong type ({type(leg[key]).__name__})"
    return None


def load_run(path: str | Path) -> dict[str, Any]:
    """One run result from its JSON file, checked against the contract.

    Raises
    ------
    DamagedResult
        naming the file, what is wrong and the fix (delete the file and rerun the workflow,
        which re-creates exactly the missing runs).
    """
    path = Path(path)
    try:
        result = json.loads(path.read_text())
        problem = _problem(result)
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        problem = str(error)
    if problem is not None:
        raise DamagedResult(f"{path}: not a complete run result ({problem}); delete it and rerun to re-create it")
    return result


def load_trace(path: str | Path) -> dict[str, NDArray[Any]]:
    """The arrays of one trace file (``.npz``); a damaged file raises :class:`DamagedResult` naming it."""
    try:
        with np.load(path) as data:
            return {key: data[key] for key in data.files}
    except (OSError, ValueError, EOFError, zipfile.BadZipFile) as error:
        raise DamagedResult(f"{path}: not a complete trace ({error}); delete it and rerun to re-create it") from None


def load_runs(paths: Iterable[str | Path]) -> list[dict[str, Any]]:
    """Every run result of ``paths``, each checked (:func:`load_run`)."""
    return [load_run(path) for path in paths]
