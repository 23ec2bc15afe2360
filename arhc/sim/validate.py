"""Check parameter overrides of scenarios in a process of their own: ``python -m arhc.sim.validate``.

The workflow checks every scenario's ``params`` (and every reading's overrides) while parsing,
so that a bad key stops it before any job.  The check resolves the overrides against the
scenarios' declarations (:func:`arhc.sim.missions.resolve_params`), which loads the numerical
stack; this module runs it in a child process so that parsing the workflow loads none of it.

Input (stdin): a JSON list of ``[label, scenario, overrides]``.  Output (stdout): a JSON list
of ``[label, message]``, one per failing entry (empty when all are valid).
"""

from __future__ import annotations

import json
import subprocess
import sys
from collections.abc import Iterable, Mapping
from typing import Any


def problems(entries: Iterable[tuple[str, str, Mapping[str, Any] | None]]) -> list[tuple[str, str]]:
    """``(label, message)`` of every entry whose overrides do not resolve (in this process)."""
    from arhc.sim.missions import resolve_params

    found = []
    for label, scenario, overrides in entries:
        try:
            resolve_params(scenario, dict(overrides) if overrides is not None else None)
        except ValueError as error:
            found.append((label, str(error)))
    return found


def problems_in_child(entries: Iterable[tuple[str, str, Mapping[str, Any] | None]]) -> list[tuple[str, str]]:
    """:func:`problems` computed by ``python -m arhc.sim.validate`` (this interpreter, same path)."""
    run = subprocess.run(
        [sys.executable, "-m", "arhc.sim.validate"], input=json.dumps(list(entries)), capture_output=True, text=True
    )
    if run.returncode:
        raise RuntimeError(f"python -m arhc.sim.validate failed:\n{run.stderr}")
    return [tuple(entry) for entry in json.loads(run.stdout)]


if __name__ == "__main__":
    print(json.dumps(problems(json.load(sys.stdin))))
