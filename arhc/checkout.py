"""A fresh clone's file times: the committed products newer than everything they were made from.

Snakemake decides what to re-run from file modification times.  ``git clone`` gives every file
the time it was written, in path order, so a committed figure under ``report/`` can be older
than the script under ``workflow/`` it was drawn by, and Snakemake then re-draws it ("code has
changed since last execution") although the commit holds both as one consistent state (the full
run writes ``report/`` and it is committed with its code).  :func:`order_fresh_checkout` gives
every tracked file unchanged since the checkout one time, the products under ``report/`` one
second more, so a fresh clone re-makes nothing that is committed.  It runs once, on a checkout
that has never run the workflow; afterwards times mean what they say (an edit or a ``touch`` of
a code file re-runs what depends on it).  Standard library only: the Snakefile calls it while
parsing.
"""

from __future__ import annotations

import os
import subprocess
import time
from pathlib import Path

#: Written once the times are set (or found meaningful): the check is not repeated.
MARKER = ".snakemake/arhc-fresh-checkout"
#: Committed products of the workflow (made after everything else of their commit).
PRODUCTS = ("report/",)


def _git(root: Path, *args: str) -> str:
    return subprocess.run(["git", "-C", str(root), *args], capture_output=True, text=True, check=True, timeout=60).stdout


def has_run(root: Path) -> bool:
    """The workflow has run in this checkout before (recorded metadata, results, or outputs of
    another configuration under output/): its times are meaningful."""
    metadata = root / ".snakemake" / "metadata"
    return (metadata.is_dir() and any(metadata.iterdir())) or (root / "results").exists() or (root / "output").exists()


def order_fresh_checkout(root: str | Path, now: float | None = None) -> int:
    """Once per checkout: tracked unchanged files at ``now - 2`` s, products at ``now - 1`` s.

    Returns the number of files whose time was set (0 when the checkout has run before, is not
    a git checkout, or was already ordered).
    """
    root = Path(root)
    marker = root / MARKER
    if marker.exists():
        return 0
    count = 0
    try:
        if not has_run(root):
            now = time.time() if now is None else now
            changed = {line[3:] for line in _git(root, "status", "--porcelain", "--untracked-files=no").splitlines()}
            for path in _git(root, "ls-files", "-z").split("\0"):
                file = root / path
                if not path or path in changed or not file.is_file() or file.is_symlink():
                    continue
                stamp = now - (1 if path.startswith(PRODUCTS) else 2)
                os.utime(file, (stamp, stamp))
                count += 1
    except (OSError, subprocess.SubprocessError):
        return 0  # not a git checkout (an archive): the times stay as they are
    marker.parent.mkdir(parents=True, exist_ok=True)
    marker.write_text(f"{count} tracked files ordered: committed products newer than their inputs\n")
    return count
