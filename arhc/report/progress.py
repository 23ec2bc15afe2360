"""An estimate of the time left, printed under Snakemake's "N of M steps (x%) done" lines.

Snakemake's console shows how many jobs are done, not when the run will end.  :class:`TimeLeft`
is a standard :mod:`logging` handler that the Snakefile adds to Snakemake's logger: on each
progress record it prints the time left at the pace so far (elapsed time per finished job times
the jobs left).  Simulation blocks dominate a run and take similar times, so the pace is a fair
guide after the first few blocks; it is labelled an estimate.  :class:`FailedJobs` prints every
failed job's rule, wildcards, error and log, also when the profile quiets the rule blocks.
"""

from __future__ import annotations

import logging
import re
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any, TextIO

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


JOB_ERROR = "job_error"  # the `event` of Snakemake's record of a failed job (LogEvent.JOB_ERROR)


def first_error_line(log: str | Path, limit: int = 400) -> str | None:
    """The line of a job's log that says what went wrong: the last exception line of a Python
    traceback (``DamagedResult: <file>: ...; delete it and rerun``), else the last non-empty line."""
    try:
        lines = [line.strip() for line in Path(log).read_text(errors="replace").splitlines() if line.strip()]
    except OSError:
        return None
    if not lines:
        return None
    errors = [line for line in lines if _EXCEPTION_LINE.match(line)]
    line = errors[-1] if errors else lines[-1]
    return line if len(line) <= limit else line[: limit - 3] + "..."


_EXCEPTION_LINE = re.compile(r"^([A-Za-z_][\w.]*)?(Error|Exception|Result|File|Interrupt|Exit)\b.*?:")


class FailedJobs(logging.Handler):
    """Print every failed job on the console in three lines, whatever Snakemake's ``quiet`` hides:
    its rule and wildcards, the first line of its error (from its log) and its log file.

    Snakemake prints a failed job's rule block only when rules are not quiet (the default profile
    quiets them), and then the error lives in the log alone.

    Parameters
    ----------
    wildcards_of
        ``(rule, outputs) -> {name: value}``: the wildcards of the job (the Snakefile matches its
        outputs against the rule's patterns); ``None`` prints none.
    stream
        Where to print (default ``sys.stderr``).
    """

    def __init__(self, wildcards_of: Callable[[str, Sequence[str]], Mapping[str, str]] | None = None,
                 stream: TextIO | None = None) -> None:
        super().__init__(level=logging.ERROR)
        self.wildcards_of = wildcards_of
        self.stream = stream

    @classmethod
    def of(cls, workflow: Any) -> FailedJobs:
        """The handler of a Snakemake ``workflow``: a job's wildcards are its first output matched
        against its rule's patterns."""

        def wildcards_of(rule: str, outputs: Sequence[str]) -> Mapping[str, str]:
            try:
                return dict(workflow.get_rule(rule).get_wildcards(outputs[0].split(" (")[0])) if outputs else {}
            except Exception:  # a rule without outputs or wildcards: print none
                return {}

        return cls(wildcards_of)

    def emit(self, record: logging.LogRecord) -> None:
        if str(getattr(record, "event", "")) != JOB_ERROR:
            return
        try:
            rule = str(getattr(record, "rule_name", "?"))
            outputs = [str(path) for path in getattr(record, "output", None) or []]
            logs = [str(path) for path in getattr(record, "log", None) or []]
            wildcards = self.wildcards_of(rule, outputs) if self.wildcards_of is not None else {}
            error = next((line for line in map(first_error_line, logs) if line), None)
            shown = ", ".join(f"{name}={value}" for name, value in wildcards.items()) or "none"
            lines = [
                f"FAILED: rule {rule} (wildcards: {shown})",
                f"    error: {error or 'none in its log (killed by a signal? see the lines above)'}",
                f"    log: {', '.join(logs) or 'none'}",
            ]
            stream = self.stream or sys.stderr
            stream.write("\n".join(lines) + "\n")
            stream.flush()
        except Exception:  # the console line must never hide the failure itself
            self.handleError(record)
