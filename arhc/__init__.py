"""ARHC: adaptive receding-horizon control for bearings-only vision-based navigation.

A reproduction of Frew, Langelaan & Joo, "Adaptive Planning Horizon Based on Information
Velocity for Vision-Based Navigation".  Two wings over a small shared base:

* :mod:`arhc.sim`: everything ``arhc run`` needs (models, SLAM, information, costs, planner,
  horizon, re-plan schedule, missions);
* :mod:`arhc.report`: everything that reads results (manifest, aggregation and statistics,
  tolerances, bounds, claims, readings, reports, figures);
* the base: :mod:`arhc.numerics` (threads and kernels), :mod:`arhc.run_result` (the result
  contract), :mod:`arhc.atomic` (atomic outputs) and :mod:`arhc.cli`.

``arhc.sim`` never imports ``arhc.report`` (tests/test_imports.py).
"""

__version__ = "0.1.0"
