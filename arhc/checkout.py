"""A fresh clone's file times as its commits give them, so that committed products are up to date.

Snakemake decides what to re-run from file modification times.  ``git clone`` gives every file
the time it was written, in path order, so a committed figure under ``report/`` can be older
than the script under ``workflow/`` it was drawn by, and Snakemake then re-draws it ("code has
changed since last execution").  :func:`restore_commit_times` gives every tracked file that is
unchanged since the checkout the time of the last commit that changed it (the products under
``report/`` one second later, as they are made after the code of their commit), so a product
re-runs exactly when code or inputs were committed after it.  It runs once, on a checkout that
has never run the workflow; afterwards times mean what they say (an edit or ``touch`` re-runs).
Standard library only: the Snakefile calls it while parsing.
"""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

#: Written once the times are restored (or found meaningful): the check is not repeated.
MARKER = ".snakemake/arhc-commit-times"
#: Committed products of the workflow (made after the code of their commit).
PRODUCTS = ("report/",)


def _git(root: Path, *args: str) -> str:
    return subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True, check=True, timeout=60).stdout


def commit_times(root: Path) -> dict[str, int]:
    """Each tracked path -> the committer time (Unix seconds) of the last commit that changed it."""
    times: dict[str, int] = {}
    current = 0
    for line in _git(root, "log", "--format=%x00%ct", "--name-only", "--no-renames", "HEAD").splitlines():
        if line.startswith("\0"):
            current = int(line[1:])
        elif line and line not in times:  # the log runs newest first
            times[line] = current
    return times


def has_run(root: Path) -> bool:
    """The workflow has run here before (recorded metadata or results): its times are meaningful."""
    metadata = root / ".snakemake" / "metadata"
    return (metadata.is_dir() and any(metadata.iterdir())) or (root / "results").exists()


def restore_commit_times(root: str | Path) -> int:
    """Set the commit times (once per checkout, see the module docstring); returns the files set."""
    root = Path(root)
    marker = root / MARKER
    if marker.exists():
        return 0
    count = 0
    try:
        if not has_run(root):
            changed = {line[3:] for line in _git(root, "status", "--porcelain", "--untracked-files=no").splitlines()}
            for path, time in commit_times(root).items():
                file = root / path
                if path in changed or not file.is_file() or file.is_symlink():
                    continue
                stamp = time + (1 if path.startswith(PRODUCTS) else 0)
                os.utime(file, (stamp, stamp))
                count += 1
    except (OSError, subprocess.SubprocessError, ValueError):
        return 0  # not a git checkout (an archive): the times stay as they are
    marker.parent.mkdir(parents=True, exist_ok=True)
    marker.write_text(f"{count} files given their commit times\n")
    return count
