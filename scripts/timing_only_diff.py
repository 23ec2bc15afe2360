"""Do timing numbers stay in timing files?  Perturb every timing value, rebuild the report, diff it.

Issue 27's acceptance: two clean runs of the same commit give bit-identical simulations except
the CPU and wall seconds (:func:`arhc.run_result.is_timing`), so after a second run
``git diff --stat report/`` may list only files whose contents are timing (their names say
``timing``).  This script shows it without re-simulating, on the committed report of a clone:

1. every rule that reads results and runs from the committed data is re-run (``--forcerun``;
   ``--allowed-rules`` keeps everything upstream as it is: simulations, aggregates and the
   readings, whose per-seed traces are not committed): tables and summaries, Figs 4-13,
   compare, claims, ``index.md``, ``timing.md``, ``workflow.rst`` and the HTML pages;
2. every timing value they read is multiplied by a random factor in [0.7, 1.3]: the timing
   columns of every ``report/data/**/timing.csv`` and the timing keys of the committed run
   JSONs (``report/data/{runs,traces}/**.json``, if they hold any), and step 1 is repeated;
3. each file of ``report/`` that differs between the two builds must be a timing file
   (``timing`` in its name), and so must each perturbed input.  Exit status 1 names the
   others (and a changed line of each).

Not checked: ``report/readings.md`` and ``report/data/readings/{verdicts,cells}.csv`` (rule
readings_report needs the readings' per-seed results, which a clone does not have).

The report is restored afterwards (``git checkout report/`` and removing new untracked files)
unless ``--keep``.  Needs a clean ``report/`` (it refuses otherwise).  About 2 min on 2 cores.

    python scripts/timing_only_diff.py [--seed 27] [--cores 2] [--keep]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from arhc.run_result import is_timing, is_timing_column  # noqa: E402

#: The rules that read results and write report/ (everything after aggregate and the keep copies).
DOWNSTREAM_RULES = (
    "bearings_only_example", "fig04", "table", "summary_table", "cost_compute_figure", "trace_figure",
    "compare", "claims", "report_index", "report_description", "report_pages", "table_page", "tables", "figures",
)
#: Targets: the report and every reading (the default target `all` would simulate missing seeds).
TARGETS = ("report/index.md", "report/workflow.rst", "tables", "figures", *(f"report/html/table{n}.html" for n in range(1, 7)))
#: Rules that simulate (or aggregate per-seed results, absent on a clone): must not be planned.
SIMULATING = ("simulate", "trace", "aggregate", "keep_", "simulate_reading_", "aggregate_reading",
              "reading_claims", "default_reading_claims", "readings_report")


def is_timing_file(path: str) -> bool:
    """A file whose name says its contents are timing (``*-timing.csv``, ``timing.md``...)."""
    return "timing" in Path(path).name


def perturb_json(value, rng):
    """``value`` with every timing key's number multiplied by U[0.7, 1.3] (recursively)."""
    if isinstance(value, dict):
        return {k: (v * rng.uniform(0.7, 1.3) if is_timing(k) and isinstance(v, (int, float)) else perturb_json(v, rng))
                for k, v in value.items()}
    if isinstance(value, list):
        return [perturb_json(v, rng) for v in value]
    return value


def _rewrite(path: Path, write) -> None:
    """Rewrite ``path`` keeping its modification time: Snakemake must see no newer input (that would
    plan the copies of per-seed results a clone does not have); ``--forcerun`` re-runs the readers."""
    stat = path.stat()
    write()
    os.utime(path, ns=(stat.st_atime_ns, stat.st_mtime_ns))


def perturb(rng: np.random.Generator) -> list[str]:
    """Perturb every committed timing value in place; the files changed."""
    changed = []
    for path in sorted((ROOT / "report/data").rglob("timing.csv")):
        frame = pd.read_csv(path)
        columns = [c for c in frame.columns if is_timing_column(c)]
        for column in columns:
            frame[column] = frame[column] * rng.uniform(0.7, 1.3, len(frame))
        _rewrite(path, lambda: frame.to_csv(path, index=False))
        changed.append(str(path.relative_to(ROOT)))
    for folder in ("runs", "traces"):
        for path in sorted((ROOT / "report/data" / folder).rglob("*.json")):
            old = json.loads(path.read_text())
            new = perturb_json(old, rng)
            if new != old:
                _rewrite(path, lambda: path.write_text(json.dumps(new, indent=1)))
                changed.append(str(path.relative_to(ROOT)))
    return changed


def snakemake(*args: str, cores: int) -> subprocess.CompletedProcess:
    # --allowed-rules: every other rule's outputs are taken as they are (the committed copies), so
    # re-running claims does not plan the readings (their per-seed traces are not committed)
    command = ["snakemake", "--cores", str(cores), *TARGETS, "--allowed-rules", *DOWNSTREAM_RULES,
               "--forcerun", *DOWNSTREAM_RULES, *args]
    return subprocess.run(command, cwd=ROOT, capture_output=True, text=True)


def planned_rules(cores: int) -> list[str]:
    """The rules of the dry run's jobs."""
    dry = snakemake("-n", "--quiet", "rules", cores=cores)
    if dry.returncode != 0:
        sys.exit(f"dry run failed:\n{dry.stdout}\n{dry.stderr}")
    rules = []
    for line in (dry.stdout + dry.stderr).splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[1].isdigit() and parts[0] not in ("total", "job"):
            rules.append(parts[0])
    return rules


def git(*args: str) -> str:
    return subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True, check=True).stdout


def restore() -> None:
    git("checkout", "--", "report/")
    for path in git("ls-files", "--others", "--exclude-standard", "report/").split():
        (ROOT / path).unlink()


def snapshot(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder`` (relative to the repository) and its bytes."""
    return {str(p.relative_to(ROOT)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def rebuild(cores: int) -> None:
    """Re-run every downstream rule (refusing if a simulation would be planned)."""
    rules = planned_rules(cores)
    simulating = sorted({r for r in rules if r in SIMULATING or r.startswith(SIMULATING[3:5])})
    if simulating:
        sys.exit(f"refusing: the dry run plans {simulating} (would re-simulate or re-aggregate)")
    run = snakemake(cores=cores)
    if run.returncode != 0:
        sys.exit(f"snakemake failed:\n{run.stdout[-4000:]}\n{run.stderr[-4000:]}")
    print(f"re-ran {len(rules)} jobs of {', '.join(sorted(set(rules)))}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=27, help="seed of the random factors (default 27)")
    parser.add_argument("--cores", type=int, default=2, help="Snakemake cores (default 2)")
    parser.add_argument("--keep", action="store_true", help="keep the rebuilt report (default: restore it)")
    options = parser.parse_args()
    if git("status", "--porcelain", "--", "report/").strip():
        sys.exit("report/ has uncommitted changes: commit or restore them first (this script restores report/)")
    try:
        rebuild(options.cores)  # run 1: this commit's report from the committed data
        first = snapshot(ROOT / "report")
        perturbed = perturb(np.random.default_rng(options.seed))
        print(f"perturbed the timing of {len(perturbed)} files (factors in [0.7, 1.3], seed {options.seed})")
        rebuild(options.cores)  # run 2: the same, on another machine's timing
        second = snapshot(ROOT / "report")
        changed = sorted(p for p in first.keys() | second.keys() if first.get(p) != second.get(p) and p not in perturbed)
        # a committed copy that holds timing (a run JSON, say) would change between two runs too
        mixed = [p for p in changed + perturbed if not is_timing_file(p)]
        print(f"changed by the perturbation: {len(perturbed)} perturbed inputs, then {len(changed)} files rebuilt:")
        for path in changed:
            print(f"  {'NOT TIMING ' if path in mixed else ''}{path}")
            if path in mixed and path in first and path in second:
                old, new = first[path].decode(errors="replace").splitlines(), second[path].decode(errors="replace").splitlines()
                lines = [f"    -{a[:150]}\n    +{b[:150]}" for a, b in zip(old, new) if a != b][:3]
                print(*lines, sep="\n")
        for path in perturbed:
            if path in mixed:
                print(f"  NOT TIMING (a committed input holding timing) {path}")
        print(f"{len(mixed)} files that are not timing files changed" + (": FAIL" if mixed else ": only timing files changed"))
        return 1 if mixed else 0
    finally:
        if not options.keep:
            restore()


if __name__ == "__main__":
    sys.exit(main())
