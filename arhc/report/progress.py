"""An estimate of the time left, printed under Snakemake's "N of M steps (x%) done" lines.

Snakemake's console shows how many jobs are done, not when the run will end.  :class:`TimeLeft`
is a standard :mod:`logging` handler that the Snakefile adds to Snakemake's logger: on each
progress record it prints the time left at the pace so far (elapsed time per finished job times
the jobs left).  Simulation blocks dominate a run and take similar times, so the pace is a fair
guide after the first few blocks; it is labelled an estimate.
"""

from __future__ import annotations

import logging
import sys
import time
from typing import TextIO

PROGRESS = "progress"  # value of the `event` attribute of Snakemake's progress records (LogEvent.PROGRESS)


def format_duration(seconds: float) -> str:
    """``seconds`` as ``"45 s"``, ``"3.2 min"`` or ``"1.4 h"``."""
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.1f} min"
    return f"{seconds / 3600:.1f} h"


def time_left(done: int, total: int, elapsed_s: float) -> float | None:
    """Seconds left at the pace so far, or None before the first job or after the last."""
    if done <= 0 or done >= total:
        return None
    return elapsed_s / done * (total - done)


class TimeLeft(logging.Handler):
    """Print ``≈ <time> left`` after every progress record of Snakemake's logger.

    Parameters
    ----------
    stream
        Where to print (default ``sys.stderr``, where Snakemake prints its progress).
    clock
        Monotonic clock in seconds (a parameter for tests).
    """

    def __init__(self, stream: TextIO | None = None, clock=time.monotonic) -> None:
        super().__init__(level=logging.INFO)
        self.stream = stream
        self.clock = clock
        self.start = clock()

    def emit(self, record: logging.LogRecord) -> None:
        if str(getattr(record, "event", "")) != PROGRESS:
            return
        done, total = int(getattr(record, "done", 0)), int(getattr(record, "total", 0))
        elapsed = self.clock() - self.start
        left = time_left(done, total, elapsed)
        if left is None:
            return
        stream = self.stream or sys.stderr
        stream.write(f"    ≈ {format_duration(left)} left at the pace so far ({done} jobs in {format_duration(elapsed)})\n")
        stream.flush()
