"""Prove a change result-neutral: run the same seeds with two versions of the code and compare.

    .venv/bin/python scripts/same_results.py --base 25a4098            # seeds 0-2, every scenario
    .venv/bin/python scripts/same_results.py --base HEAD~3 --seeds 0 1 --scenarios nav-fixed

The base revision is checked out into a temporary git worktree; both trees run every
(scenario, setting, seed) through ``arhc run`` (in one process per tree, with one BLAS thread),
and the JSON results are compared key by key, ignoring the timing keys (``comp_s``,
``wall_s``, and any key ending in ``_cpu_s``).  Keys only one side has are listed apart
(``--allow-new-keys`` accepts keys the new code adds).  Exit status 1 on any difference.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import subprocess
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
from arhc import numerics  # noqa: E402
from arhc.run_result import differences  # noqa: E402

RUNNER = r"""
import json, sys
from pathlib import Path
sys.path.insert(0, sys.argv[1])
from arhc.cli import main
try:
    from arhc.sim.missions import settings
except ImportError:  # a base revision before the two wings (arhc/sim, arhc/report)
    from arhc.missions import settings
out = Path(sys.argv[2])
for scenario in json.loads(sys.argv[3]):
    for setting in settings(scenario):
        for seed in json.loads(sys.argv[4]):
            path = out / f"{scenario}.{setting}.{seed}.json"
            status = main(["run", "--scenario", scenario, "--setting", setting, "--seed", str(seed), "--out", str(path)])
            if status:
                sys.exit(f"arhc run {scenario} {setting} {seed}: exit {status}")
"""

SCENARIOS = ["nav-fixed", "nav-mahalanobis", "nav-info", "exploration", "intercept", "standoff"]


def tree_env(tree: Path) -> dict[str, str]:
    """Environment of a process importing ``arhc`` from ``tree``, with the runs' numerical
    environment (``arhc.numerics``: one thread, the same kernels), whatever ``tree`` sets itself."""
    return {**os.environ, **numerics.here(), "PYTHONPATH": str(tree)}


@contextlib.contextmanager
def base_worktree(revision: str, scratch: Path) -> Iterator[Path]:
    """``revision`` checked out in a temporary git worktree under ``scratch`` (removed afterwards)."""
    tree = scratch / "base"
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", "-q", str(tree), revision], check=True)
    try:
        yield tree
    finally:
        subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(tree)], check=True)


def run_tree(tree: Path, out: Path, scenarios: list[str], seeds: list[int]) -> None:
    out.mkdir(parents=True, exist_ok=True)
    subprocess.run([sys.executable, "-c", RUNNER, str(tree), str(out), json.dumps(scenarios), json.dumps(seeds)],
                   check=True, env=tree_env(tree), cwd=tree)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--base", required=True, help="git revision to compare the working tree with")
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--scenarios", nargs="+", default=SCENARIOS)
    parser.add_argument("--allow-new-keys", action="store_true", help="accept keys only the new code writes")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as scratch:
        with base_worktree(args.base, Path(scratch)) as base_tree:
            run_tree(base_tree, Path(scratch) / "old", args.scenarios, args.seeds)
            run_tree(ROOT, Path(scratch) / "new", args.scenarios, args.seeds)
        old_files = sorted((Path(scratch) / "old").glob("*.json"))
        failures = 0
        for old_path in old_files:
            new_path = Path(scratch) / "new" / old_path.name
            found = differences(json.loads(old_path.read_text()), json.loads(new_path.read_text()), old_path.stem,
                                allow_new=args.allow_new_keys)
            failures += bool(found)
            for line in found[:10]:
                print(line)
        print(f"{len(old_files) - failures} of {len(old_files)} runs identical to {args.base} (timing keys aside)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
