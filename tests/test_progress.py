"""The time-left estimate printed under Snakemake's progress lines."""

from __future__ import annotations

import io
import logging

from arhc.report.progress import TimeLeft, format_duration, time_left


def test_time_left_at_the_pace_so_far() -> None:
    assert time_left(10, 40, 60.0) == 180.0
    assert time_left(0, 40, 5.0) is None and time_left(40, 40, 300.0) is None
    assert [format_duration(s) for s in (45, 192, 5040, 7200)] == ["45 s", "3.2 min", "84.0 min", "2.0 h"]


def test_handler_prints_only_on_progress_records() -> None:
    stream, now = io.StringIO(), iter([0.0, 60.0, 61.0])
    handler = TimeLeft(stream, clock=lambda: next(now))
    logger = logging.getLogger("test-progress")
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)
    logger.info(None, extra={"event": "progress", "done": 10, "total": 40})
    logger.info("a job line", extra={"event": "job_info"})
    logger.info(None, extra={"event": "progress", "done": 40, "total": 40})
    assert stream.getvalue() == "    ≈ 3.0 min left at the pace so far (10 jobs in 60 s)\n"
